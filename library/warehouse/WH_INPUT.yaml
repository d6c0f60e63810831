# Service FB WH_INPUT: the input point of the warehouse (A1 in the thesis),
# with an RFID reader that identifies each arriving SU and reads its weight and
# form factor. SEARCH is the distributed path search of section 6.2.3: it sends
# a storage request to each candidate location the management system gives in
# CAND_1..CAND_8, collects the path answers that come back until the network
# is quiet, and picks the shortest (ties: the smallest sequence of node
# numbers). The chosen path becomes the SU's route.
name: WH_INPUT
extends: WH_NODE
comment: "The input point of the warehouse: RFID reader, path search (cyber-physical component)."
dfb: {name: PTMAP, type: WH_MAP, parameter: map, comment: the location map the node joins}
inputs:
  - {name: RFID_ID, type: DINT, comment: RFID reader - the SU in front of it (0 none)}
  - {name: RFID_WEIGHT, type: REAL, comment: RFID reader - its weight (kg)}
  - {name: RFID_FORM, type: INT, comment: RFID reader - its form factor class}
  - {name: CAND_1, type: INT, comment: candidate storage locations from the management system (0 none)}
  - {name: CAND_2, type: INT}
  - {name: CAND_3, type: INT}
  - {name: CAND_4, type: INT}
  - {name: CAND_5, type: INT}
  - {name: CAND_6, type: INT}
  - {name: CAND_7, type: INT}
  - {name: CAND_8, type: INT}
outputs:
  - {name: PATHS, type: INT, comment: path answers received in the last search}
  - {name: COMPLETE, type: BOOL, comment: the last search lost no message and kept every answer}
  - {name: BEST_TARGET, type: INT, comment: the storage location of the shortest path (0 none)}
  - {name: BEST_LEN, type: DINT, comment: its length (cm)}
  - {name: BEST_HOPS, type: INT, comment: its number of nodes}
  - {name: BEST, type: "ARRAY[1..24] OF INT", comment: "its nodes, this input point first"}
  - {name: BEST_TIES, type: INT, comment: paths as short as the chosen one (the chosen one included)}
  - {name: SEARCH_MESSAGES, type: DINT, comment: messages the last search sent}
  - {name: SEARCH_SCANS, type: DINT, comment: scans from the storage requests to the quiet network}
  - {name: SEARCHES, type: DINT, comment: searches completed since start}
  - {name: NO_ROUTE, type: BOOL, comment: "the SU here found no path RETRY_SCANS scans ago: search again"}
data:
  - {name: RETRY_SCANS, type: DINT, initial: 500, comment: scans to wait before searching again for an SU that found no path}
methods:
  - name: Traditional
    comment: An SU arriving from outside is identified by the RFID reader and tracked from here on.
    body: |
      IF NOT OCCUPIED AND NOT RESERVED AND PC_END AND RFID_ID <> 0 THEN
        OCCUPIED := TRUE;
        SU_ID := RFID_ID;
        SU_WEIGHT := RFID_WEIGHT;
        SU_FORM := RFID_FORM;
        ROUTE_HOPS := 0;
        ROUTE_POS := 0;
        NEXT_ID := 0;
      END_IF;
      SUPER^.Traditional();
      NO_ROUTE := FALSE;
      IF OCCUPIED AND BEST_HOPS = 0 AND SEARCHES > 0 AND LOCMAP <> 0 THEN
        NO_ROUTE := LOCMAP^.SCAN - PICK_SCAN >= RETRY_SCANS;
      END_IF;
  - name: StartSearch
    comment: Forget the last answers and route and send one storage request to every candidate (a candidate given twice gets one).
    locals:
      - {name: K, type: INT}
      - {name: J, type: INT}
      - {name: CAND, type: INT}
      - {name: FRESH, type: BOOL}
      - {name: ASKED, type: "ARRAY[1..8] OF INT", comment: the candidates already sent a request}
      - {name: NOPATH, type: "ARRAY[1..24] OF INT"}
    body: |
      FOR K := 1 TO BEST_HOPS DO
        PTMAP^.NodeAt(BEST[K])^.Unplan();
      END_FOR;
      PATHS := 0;
      ANS_OVERFLOW := FALSE;
      BEST_TARGET := 0;
      BEST_LEN := 0;
      BEST_HOPS := 0;
      BEST_TIES := 0;
      FOR K := 1 TO 24 DO
        BEST[K] := 0;
      END_FOR;
      SENT_AT_START := PTMAP^.SENT;
      LOST_AT_START := PTMAP^.LOST;
      SCAN_AT_START := PTMAP^.SCAN;
      FOR K := 1 TO 8 DO
        CASE K OF
          1: CAND := CAND_1;
          2: CAND := CAND_2;
          3: CAND := CAND_3;
          4: CAND := CAND_4;
          5: CAND := CAND_5;
          6: CAND := CAND_6;
          7: CAND := CAND_7;
        ELSE
          CAND := CAND_8;
        END_CASE;
        FRESH := CAND <> 0 AND CAND <> ID;
        FOR J := 1 TO K - 1 DO
          IF ASKED[J] = CAND THEN
            FRESH := FALSE;
          END_IF;
        END_FOR;
        ASKED[K] := CAND;
        IF FRESH THEN
          PTMAP^.Send(DEST := CAND, KIND := 1, SENDER := ID, DIST := 0, HOPS := 0, PATH := NOPATH);
        END_IF;
      END_FOR;
  - name: OnPath
    comment: A path answer arrived - keep it (this input point first), or note that there was no room.
    locals: [{name: K, type: INT}]
    body: |
      IF PATHS >= 64 OR MSG_HOPS >= 24 THEN
        ANS_OVERFLOW := TRUE;
        RETURN;
      END_IF;
      PATHS := PATHS + 1;
      ANS_HOPS[PATHS] := MSG_HOPS + 1;
      ANS_LEN[PATHS] := MSG_LEN + THIS^.Cost(0, MSG_PATH[MSG_HOPS]);
      ANS_PATH[PATHS, 1] := ID;
      FOR K := 1 TO 23 DO
        IF K <= MSG_HOPS THEN
          ANS_PATH[PATHS, K + 1] := MSG_PATH[MSG_HOPS + 1 - K];
        ELSE
          ANS_PATH[PATHS, K + 1] := 0;
        END_IF;
      END_FOR;
  - name: Before
    return: BOOL
    comment: Answer A is shorter than answer B, or as long and its node numbers come first.
    inputs: [{name: A, type: INT}, {name: B, type: INT}]
    locals: [{name: K, type: INT}]
    body: |
      IF ANS_LEN[A] <> ANS_LEN[B] THEN
        Before := ANS_LEN[A] < ANS_LEN[B];
        RETURN;
      END_IF;
      FOR K := 1 TO 24 DO
        IF ANS_PATH[A, K] <> ANS_PATH[B, K] THEN
          Before := ANS_PATH[A, K] < ANS_PATH[B, K];
          RETURN;
        END_IF;
      END_FOR;
      Before := FALSE;
  - name: PickShortest
    comment: Choose the shortest answer; it becomes the route of the SU waiting here, and its nodes show it (PLAN_k).
    locals: [{name: K, type: INT}, {name: CHOSEN, type: INT}]
    body: |
      CHOSEN := 0;
      FOR K := 1 TO PATHS DO
        IF CHOSEN = 0 THEN
          CHOSEN := K;
        ELSIF THIS^.Before(K, CHOSEN) THEN
          CHOSEN := K;
        END_IF;
      END_FOR;
      SEARCH_MESSAGES := PTMAP^.SENT - SENT_AT_START;
      SEARCH_SCANS := PTMAP^.SCAN - SCAN_AT_START;
      COMPLETE := NOT ANS_OVERFLOW AND PTMAP^.LOST = LOST_AT_START;
      SEARCHES := SEARCHES + 1;
      PICK_SCAN := PTMAP^.SCAN;
      IF CHOSEN = 0 THEN
        RETURN;
      END_IF;
      BEST_LEN := ANS_LEN[CHOSEN];
      BEST_HOPS := ANS_HOPS[CHOSEN];
      BEST_TARGET := ANS_PATH[CHOSEN, BEST_HOPS];
      FOR K := 1 TO 24 DO
        BEST[K] := ANS_PATH[CHOSEN, K];
      END_FOR;
      FOR K := 1 TO PATHS DO
        IF ANS_LEN[K] = BEST_LEN THEN
          BEST_TIES := BEST_TIES + 1;
        END_IF;
      END_FOR;
      IF OCCUPIED THEN
        PTMAP^.NodeAt(BEST_TARGET)^.Book();
        FOR K := 1 TO BEST_HOPS DO
          IF K < BEST_HOPS THEN
            PTMAP^.NodeAt(BEST[K])^.Plan(BEST[K + 1]);
          ELSE
            PTMAP^.NodeAt(BEST[K])^.Plan(0);
          END_IF;
        END_FOR;
        FOR K := 1 TO 24 DO
          ROUTE[K] := BEST[K];
        END_FOR;
        ROUTE_HOPS := BEST_HOPS;
        ROUTE_POS := 1;
        IF BEST_HOPS >= 2 THEN
          NEXT_ID := BEST[2];
        END_IF;
      END_IF;
  - name: AnswerAt
    return: INT
    comment: Node K of answer N (for an HMI or a test bench).
    inputs: [{name: N, type: INT}, {name: K, type: INT}]
    body: AnswerAt := ANS_PATH[N, K];
locals:
  - {name: JOINED, type: BOOL}
  - {name: STARTED, type: BOOL}
  - {name: ANS_PATH, type: "ARRAY[1..64, 1..24] OF INT", comment: "the path answers, this input point first"}
  - {name: ANS_LEN, type: "ARRAY[1..64] OF DINT"}
  - {name: ANS_HOPS, type: "ARRAY[1..64] OF INT"}
  - {name: ANS_OVERFLOW, type: BOOL}
  - {name: SENT_AT_START, type: DINT}
  - {name: LOST_AT_START, type: DINT}
  - {name: SCAN_AT_START, type: DINT}
  - {name: PICK_SCAN, type: DINT}
init:
  comment: Join the location map under this node's number.
  steps:
    - {name: INIT_JOIN, action: "JOINED := THIS^.Register(PTMAP);"}
  transitions:
    - {from: INIT_JOIN, to: DONE, when: JOINED}
services:
  - name: SEARCH
    comment: Distributed path search for the SU waiting here.
    steps:
      - {name: SR_SEND, action: THIS^.StartSearch();, comment: storage requests to the candidates}
      - {name: SR_WAIT, comment: the answers come back hop by hop}
      - {name: SR_PICK, action: THIS^.PickShortest();}
    transitions:
      - {from: SR_SEND, to: SR_WAIT}
      - {from: SR_WAIT, to: SR_PICK, when: PTMAP^.QUIET}
      - {from: SR_PICK, to: DONE}
  - name: DELIVER1
    comment: Hand the SU over to downstream neighbour TO_1 (its route's next node) until its tracking data has moved there.
    on_suspend: THIS^.StopDelivery();
    steps:
      - {name: D1_START, action: "STARTED := THIS^.DeliverTo(1);", comment: reserve TO_1 and run both belts}
      - {name: D1_MOVE, comment: the SU travels onto TO_1}
    transitions:
      - {from: D1_START, to: D1_MOVE, when: STARTED}
      - {from: D1_MOVE, to: DONE, when: THIS^.DELIVERED}
  - name: DELIVER2
    comment: Hand the SU over to downstream neighbour TO_2 (its route's next node) until its tracking data has moved there.
    on_suspend: THIS^.StopDelivery();
    steps:
      - {name: D2_START, action: "STARTED := THIS^.DeliverTo(2);", comment: reserve TO_2 and run both belts}
      - {name: D2_MOVE, comment: the SU travels onto TO_2}
    transitions:
      - {from: D2_START, to: D2_MOVE, when: STARTED}
      - {from: D2_MOVE, to: DONE, when: THIS^.DELIVERED}
  - name: DELIVER3
    comment: Hand the SU over to downstream neighbour TO_3 (its route's next node) until its tracking data has moved there.
    on_suspend: THIS^.StopDelivery();
    steps:
      - {name: D3_START, action: "STARTED := THIS^.DeliverTo(3);", comment: reserve TO_3 and run both belts}
      - {name: D3_MOVE, comment: the SU travels onto TO_3}
    transitions:
      - {from: D3_START, to: D3_MOVE, when: STARTED}
      - {from: D3_MOVE, to: DONE, when: THIS^.DELIVERED}
  - name: DELIVER4
    comment: Hand the SU over to downstream neighbour TO_4 (its route's next node) until its tracking data has moved there.
    on_suspend: THIS^.StopDelivery();
    steps:
      - {name: D4_START, action: "STARTED := THIS^.DeliverTo(4);", comment: reserve TO_4 and run both belts}
      - {name: D4_MOVE, comment: the SU travels onto TO_4}
    transitions:
      - {from: D4_START, to: D4_MOVE, when: STARTED}
      - {from: D4_MOVE, to: DONE, when: THIS^.DELIVERED}
  - name: DELIVER5
    comment: Hand the SU over to downstream neighbour TO_5 (its route's next node) until its tracking data has moved there.
    on_suspend: THIS^.StopDelivery();
    steps:
      - {name: D5_START, action: "STARTED := THIS^.DeliverTo(5);", comment: reserve TO_5 and run both belts}
      - {name: D5_MOVE, comment: the SU travels onto TO_5}
    transitions:
      - {from: D5_START, to: D5_MOVE, when: STARTED}
      - {from: D5_MOVE, to: DONE, when: THIS^.DELIVERED}
  - name: DELIVER6
    comment: Hand the SU over to downstream neighbour TO_6 (its route's next node) until its tracking data has moved there.
    on_suspend: THIS^.StopDelivery();
    steps:
      - {name: D6_START, action: "STARTED := THIS^.DeliverTo(6);", comment: reserve TO_6 and run both belts}
      - {name: D6_MOVE, comment: the SU travels onto TO_6}
    transitions:
      - {from: D6_START, to: D6_MOVE, when: STARTED}
      - {from: D6_MOVE, to: DONE, when: THIS^.DELIVERED}
