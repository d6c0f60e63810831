# Service FB WH_STORAGE: a conveyor segment used as a storage location. It
# answers a storage request of the input point while it is running and empty:
# it starts the path answer with itself, which its upstream neighbours carry
# back to the input point. A stored SU stays tracked here until it is taken
# away (both photocells clear).
name: WH_STORAGE
extends: WH_NODE
comment: "A storage location of the warehouse (cyber-physical component)."
dfb: {name: PTMAP, type: WH_MAP, parameter: map, comment: the location map the node joins}
outputs:
  - {name: STORED, type: DINT, comment: SUs stored here since start}
  - {name: RETRIEVED, type: BOOL, comment: TRUE for one scan when a stored SU has been taken away}
  - {name: BOOKED, type: BOOL, comment: "chosen as the destination of an SU on its way: no other SU is stored here"}
methods:
  - name: Book
    comment: An SU on its way will be stored here - answer no storage request until it has arrived.
    body: BOOKED := TRUE;
  - name: OnStorageRequest
    comment: Answer a storage request while running and free - start the path answer with this location.
    body: |
      IF OCCUPIED OR RESERVED OR BOOKED THEN
        LOCMAP^.NoteDropped();
        RETURN;
      END_IF;
      MSG_HOPS := 1;
      MSG_PATH[1] := ID;
      MSG_LEN := 0;
      THIS^.Forward(0);
  - name: Traditional
    comment: As a conveyor; a stored SU is released when it has been taken away (both photocells clear).
    body: |
      RETRIEVED := FALSE;
      IF RESERVED AND PC_END AND FEEDER <> 0 THEN
        STORED := STORED + 1;
      END_IF;
      SUPER^.Traditional();
      IF OCCUPIED THEN
        BOOKED := FALSE;
      END_IF;
      IF OCCUPIED AND NOT PC_START AND NOT PC_END AND NOT DELIVERING THEN
        THIS^.Release();
        RETRIEVED := TRUE;
      END_IF;
locals:
  - {name: JOINED, type: BOOL}
  - {name: STARTED, type: BOOL}
init:
  comment: Join the location map under this node's number.
  steps:
    - {name: INIT_JOIN, action: "JOINED := THIS^.Register(PTMAP);"}
  transitions:
    - {from: INIT_JOIN, to: DONE, when: JOINED}
services:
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
