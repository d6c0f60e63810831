# Service FB WH_DIVERTER: a conveyor segment with a divert. It has a third
# photocell PC_DIVERT at the divert point, DIVERT_AT cm from its start: an SU
# going straight on (to TO_1) leaves at the end of the segment, one going to
# TO_2 is pushed out sideways at the divert point, which is also what it adds
# to the length of such a path.
name: WH_DIVERTER
extends: WH_NODE
comment: "A diverter of the warehouse: two exits (cyber-physical component)."
dfb: {name: PTMAP, type: WH_MAP, parameter: map, comment: the location map the node joins}
inputs:
  - {name: PC_DIVERT, type: BOOL, comment: photocell at the divert point}
data:
  - {name: DIVERT_AT, type: INT, initial: 50, comment: distance of the divert point from the start (cm)}
outputs:
  - {name: DIVERT, type: BOOL, comment: divert set towards TO_2}
methods:
  - name: Arrived
    return: BOOL
    comment: An incoming SU is taken over at the divert photocell (it may leave from there).
    body: Arrived := PC_DIVERT OR PC_END;
  - name: Cost
    return: DINT
    comment: Straight on the whole segment, towards TO_2 only up to the divert point.
    inputs: [{name: UP, type: INT}, {name: DOWN, type: INT}]
    body: |
      IF DOWN <> 0 AND DOWN = TO_2 THEN
        Cost := DIVERT_AT;
      ELSE
        Cost := LENGTH;
      END_IF;
  - name: Traditional
    comment: As a conveyor; an SU for TO_2 stops at the divert photocell and leaves from there.
    body: |
      SUPER^.Traditional();
      DIVERT := OCCUPIED AND NEXT_ID <> 0 AND NEXT_ID = TO_2;
      IF DIVERT THEN
        READY_TO_DELIVER := RUNNING AND OCCUPIED AND PC_DIVERT AND NOT DELIVERING;
        NEXT_2 := READY_TO_DELIVER;
        MOTOR := RUNNING AND (DELIVERING OR NOT PC_DIVERT);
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
