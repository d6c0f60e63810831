# Service FB WH_ELEVATOR: a vertical lift with a roller conveyor on its car.
# CAR_LEVEL is the level the car is at (its position encoder), LIFT_UP and
# LIFT_DOWN the vertical motor. Carrying an SU from node UP to node DOWN means
# driving the car to UP's level, taking the SU, driving to DOWN's level and
# delivering it: the path cost is the car's LENGTH plus PITCH cm per level
# travelled, so where the car stands changes which path is shortest.
name: WH_ELEVATOR
extends: WH_NODE
comment: "An elevator of the warehouse: levels and a vertical motor (cyber-physical component)."
dfb: {name: PTMAP, type: WH_MAP, parameter: map, comment: the location map the node joins}
inputs:
  - {name: CAR_LEVEL, type: INT, initial: 1, comment: the level the car is at (0 between levels)}
data:
  - {name: PITCH, type: INT, initial: 100, comment: path cost of one level of vertical travel (cm)}
outputs:
  - {name: LIFT_UP, type: BOOL, comment: vertical motor up}
  - {name: LIFT_DOWN, type: BOOL, comment: vertical motor down}
  - {name: TARGET_LEVEL, type: INT, comment: the level the car is driving to}
methods:
  - name: Cost
    return: DINT
    comment: Drive to UP's level, take the SU, drive to DOWN's level - LENGTH plus PITCH per level travelled.
    inputs: [{name: UP, type: INT}, {name: DOWN, type: INT}]
    locals: [{name: CAR, type: INT}, {name: LUP, type: INT}, {name: LDOWN, type: INT}]
    body: |
      CAR := THIS^.AT_LEVEL; (* between two levels: the last one the car passed *)
      LUP := CAR;
      LDOWN := CAR;
      IF UP <> 0 THEN
        LUP := LOCMAP^.Level(UP);
      END_IF;
      IF DOWN <> 0 THEN
        LDOWN := LOCMAP^.Level(DOWN);
      END_IF;
      Cost := LENGTH + PITCH * (ABS(CAR - LUP) + ABS(LUP - LDOWN));
  - name: Traditional
    comment: As a conveyor whose belt only runs at the right level; the car drives to the feeder, then to the next node.
    body: |
      IF CAR_LEVEL <> 0 THEN
        LAST_LEVEL := CAR_LEVEL;
      END_IF;
      CAR_TARGET := CAR_LEVEL;
      IF RESERVED AND FEEDER <> 0 THEN
        CAR_TARGET := FEEDER^.AT_LEVEL;
      ELSIF OCCUPIED AND NEXT_ID <> 0 THEN
        CAR_TARGET := LOCMAP^.Level(NEXT_ID);
      END_IF;
      TARGET_LEVEL := CAR_TARGET;
      IF CAR_LEVEL <> 0 THEN (* between two levels the car goes on the way it went, also after a stop *)
        GOING_UP := CAR_TARGET > CAR_LEVEL;
        GOING_DOWN := CAR_TARGET < CAR_LEVEL;
      END_IF;
      LIFT_UP := RUNNING AND GOING_UP;
      LIFT_DOWN := RUNNING AND GOING_DOWN;
      SUPER^.Traditional();
      IF CAR_LEVEL <> CAR_TARGET THEN
        MOTOR := FALSE; (* the belt of the car waits until it is level with the other node *)
        READY_TO_DELIVER := FALSE;
        NEXT_1 := FALSE;
        NEXT_2 := FALSE;
        NEXT_3 := FALSE;
        NEXT_4 := FALSE;
        NEXT_5 := FALSE;
        NEXT_6 := FALSE;
      END_IF;
properties:
  - name: AT_LEVEL
    type: INT
    comment: The level the car is at; between two levels the last one it passed (its layout LEVEL before any).
    get: |
      IF CAR_LEVEL <> 0 THEN
        AT_LEVEL := CAR_LEVEL;
      ELSIF LAST_LEVEL <> 0 THEN
        AT_LEVEL := LAST_LEVEL;
      ELSE
        AT_LEVEL := LEVEL;
      END_IF;
locals:
  - {name: JOINED, type: BOOL}
  - {name: STARTED, type: BOOL}
  - {name: CAR_TARGET, type: INT}
  - {name: LAST_LEVEL, type: INT, comment: the last level the car was at (0 before the first scan)}
  - {name: GOING_UP, type: BOOL}
  - {name: GOING_DOWN, type: BOOL}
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
