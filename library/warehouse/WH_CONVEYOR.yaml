# Service FB WH_CONVEYOR: a plain conveyor segment (a WH_NODE) as the
# coordination net drives it: INIT joins the location map, DELIVER<k> hands the
# SU on this segment over to downstream neighbour TO_<k>.
name: WH_CONVEYOR
extends: WH_NODE
comment: "A conveyor segment of the warehouse (cyber-physical component)."
dfb: {name: PTMAP, type: WH_MAP, parameter: map, comment: the location map the node joins}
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
