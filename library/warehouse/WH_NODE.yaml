# DFB WH_NODE: the cyber part of one physical node of an automated warehouse
# (thesis section 6.2.2): a conveyor segment with a photocell at its start and
# one at its end and a motor drive. It carries the tracking data of the stock
# unit (SU) on it, says whether it is ready to receive or deliver one, sets its
# own speed, and takes part in the distributed path search of section 6.2.3.
#
# Path search messages. A message is (KIND, SENDER, STAMP, DIST, HOPS, PATH):
# KIND 1 is a storage request from the input point to a candidate location,
# KIND 2 a path answer travelling back towards the input point; PATH holds the
# nodes visited so far, the candidate location first, DIST the sum of their
# segment costs. Each node owns a bounded mailbox of 32 messages (BOX_*); the
# location map (WH_MAP) calls Cycle once per scan, and Cycle handles at most
# one message that arrived in an earlier scan: a message moves one hop per scan.
# A running node appends itself and forwards the answer to each upstream
# neighbour (FROM_1..FROM_6) that is not already on the path, so a path never
# visits a node twice; a node that is out of order (RUNNING = FALSE) drops
# every message it takes.
#
# Units: lengths and costs in centimetres, speeds in m/s, accelerations in
# m/s2, weights in kg, energy cost in EUR/kWh.
name: WH_NODE
comment: Cyber-physical component of one warehouse node (conveyor segment).
inputs:
  - {name: PC_START, type: BOOL, comment: photocell at the start of the segment (TRUE while an SU covers it)}
  - {name: PC_END, type: BOOL, comment: photocell at the end of the segment}
  - {name: RUNNING, type: BOOL, initial: TRUE, comment: FALSE while the node is out of order}
  - {name: ENERGY_COST, type: REAL, initial: 0.0, comment: current energy cost (EUR/kWh)}
data:
  - {name: ID, type: INT, comment: node number in the location map (1..64)}
  - {name: LENGTH, type: INT, initial: 100, comment: segment length (cm)}
  - {name: LEVEL, type: INT, initial: 1, comment: level of the segment (an elevator's current level)}
  - {name: FROM_1, type: INT, initial: 0, comment: "upstream neighbours (nodes that can deliver an SU here; 0 none)"}
  - {name: FROM_2, type: INT, initial: 0}
  - {name: FROM_3, type: INT, initial: 0}
  - {name: FROM_4, type: INT, initial: 0}
  - {name: FROM_5, type: INT, initial: 0}
  - {name: FROM_6, type: INT, initial: 0}
  - {name: TO_1, type: INT, initial: 0, comment: "downstream neighbours (nodes this one can deliver an SU to; 0 none)"}
  - {name: TO_2, type: INT, initial: 0}
  - {name: TO_3, type: INT, initial: 0}
  - {name: TO_4, type: INT, initial: 0}
  - {name: TO_5, type: INT, initial: 0}
  - {name: TO_6, type: INT, initial: 0}
  - {name: V_NOM, type: REAL, initial: 0.5, comment: "nominal belt speed (m/s), used while energy is cheap"}
  - {name: V_ECO, type: REAL, initial: 0.2, comment: belt speed while energy is expensive (m/s)}
  - {name: A_NOM, type: REAL, initial: 0.5, comment: acceleration at the nominal speed (m/s2)}
  - {name: COST_LOW, type: REAL, initial: 0.10, comment: at or below this energy cost the belt runs at V_NOM}
  - {name: COST_HIGH, type: REAL, initial: 0.30, comment: at or above this energy cost the belt runs at V_ECO}
outputs:
  - {name: MOTOR, type: BOOL, comment: motor drive on}
  - {name: SPEED, type: REAL, comment: speed set point (m/s)}
  - {name: ACCEL, type: REAL, comment: acceleration set point (m/s2)}
  - {name: READY_TO_RECEIVE, type: BOOL, comment: "running, empty and not reserved: an SU may enter"}
  - {name: READY_TO_DELIVER, type: BOOL, comment: an SU waits at the end photocell}
  - {name: OCCUPIED, type: BOOL, comment: the tracking data of an SU is on this node}
  - {name: SU_ID, type: DINT, comment: tracking data - the SU on this node (0 none)}
  - {name: SU_WEIGHT, type: REAL, comment: tracking data - its weight (kg)}
  - {name: SU_FORM, type: INT, comment: "tracking data - its form factor class (1 compact, 2 tall, 3 fragile)"}
  - {name: NEXT_ID, type: INT, comment: the next node on the SU's route (0 none)}
  - {name: OUTLET, type: INT, comment: "the exit the transfer drives the SU to: k of TO_k (0 none)"}
  - {name: NEXT_1, type: BOOL, comment: the SU waits at the end photocell and its route goes on to TO_1}
  - {name: NEXT_2, type: BOOL}
  - {name: NEXT_3, type: BOOL}
  - {name: NEXT_4, type: BOOL}
  - {name: NEXT_5, type: BOOL}
  - {name: NEXT_6, type: BOOL}
  - {name: PLAN_1, type: BOOL, comment: "the route the input point chose last goes on from here to TO_1 (it is not reserved yet)"}
  - {name: PLAN_2, type: BOOL}
  - {name: PLAN_3, type: BOOL}
  - {name: PLAN_4, type: BOOL}
  - {name: PLAN_5, type: BOOL}
  - {name: PLAN_6, type: BOOL}
  - {name: PLAN_END, type: BOOL, comment: the route the input point chose last ends here}
locals:
  - {name: LOCMAP, type: POINTER TO WH_MAP, comment: the location map this node is registered with}
  - {name: FEEDER, type: POINTER TO WH_NODE, comment: the upstream node delivering the SU this node is reserved for}
  - {name: RESERVED, type: BOOL, comment: an SU is on its way to this node}
  - {name: DELIVERING, type: BOOL, comment: the downstream node is taking the SU over}
  - {name: ROUTE, type: "ARRAY[1..24] OF INT", comment: "tracking data - the SU's route, input point first"}
  - {name: ROUTE_HOPS, type: INT}
  - {name: ROUTE_POS, type: INT, comment: index of this node in ROUTE}
  - {name: BOX_KIND, type: "ARRAY[1..32] OF INT"}
  - {name: BOX_FROM, type: "ARRAY[1..32] OF INT"}
  - {name: BOX_STAMP, type: "ARRAY[1..32] OF DINT"}
  - {name: BOX_LEN, type: "ARRAY[1..32] OF DINT"}
  - {name: BOX_HOPS, type: "ARRAY[1..32] OF INT"}
  - {name: BOX_PATH, type: "ARRAY[1..32, 1..24] OF INT"}
  - {name: BOX_HEAD, type: INT, initial: 1}
  - {name: BOX_COUNT, type: INT}
  - {name: MSG_KIND, type: INT, comment: the message being handled}
  - {name: MSG_FROM, type: INT}
  - {name: MSG_LEN, type: DINT}
  - {name: MSG_HOPS, type: INT}
  - {name: MSG_PATH, type: "ARRAY[1..24] OF INT"}
methods:
  - name: Post
    return: BOOL
    comment: Put a message into the mailbox; FALSE (and nothing stored) when the mailbox is full.
    inputs:
      - {name: KIND, type: INT}
      - {name: SENDER, type: INT}
      - {name: STAMP, type: DINT}
      - {name: DIST, type: DINT}
      - {name: HOPS, type: INT}
      - {name: PATH, type: "ARRAY[1..24] OF INT"}
    locals:
      - {name: SLOT, type: INT}
      - {name: K, type: INT}
    body: |
      IF BOX_COUNT >= 32 THEN
        Post := FALSE;
        RETURN;
      END_IF;
      SLOT := (BOX_HEAD - 1 + BOX_COUNT) MOD 32 + 1;
      BOX_KIND[SLOT] := KIND;
      BOX_FROM[SLOT] := SENDER;
      BOX_STAMP[SLOT] := STAMP;
      BOX_LEN[SLOT] := DIST;
      BOX_HOPS[SLOT] := HOPS;
      FOR K := 1 TO 24 DO
        BOX_PATH[SLOT, K] := PATH[K];
      END_FOR;
      BOX_COUNT := BOX_COUNT + 1;
      Post := TRUE;
  - name: Cycle
    comment: One scan of the node, called by the location map - traditional functions, then one mailbox step.
    inputs: [{name: MAP, type: POINTER TO WH_MAP}]
    locals: [{name: K, type: INT}]
    body: |
      LOCMAP := MAP;
      THIS^.Traditional();
      IF BOX_COUNT = 0 THEN
        RETURN;
      END_IF;
      IF BOX_STAMP[BOX_HEAD] >= MAP^.SCAN THEN
        RETURN; (* posted in this scan: it is handled in the next one *)
      END_IF;
      MSG_KIND := BOX_KIND[BOX_HEAD];
      MSG_FROM := BOX_FROM[BOX_HEAD];
      MSG_LEN := BOX_LEN[BOX_HEAD];
      MSG_HOPS := BOX_HOPS[BOX_HEAD];
      FOR K := 1 TO 24 DO
        MSG_PATH[K] := BOX_PATH[BOX_HEAD, K];
      END_FOR;
      BOX_HEAD := BOX_HEAD MOD 32 + 1;
      BOX_COUNT := BOX_COUNT - 1;
      MAP^.NoteTaken();
      IF NOT RUNNING THEN
        MAP^.NoteDropped();
        RETURN;
      END_IF;
      IF MSG_KIND = 1 THEN
        THIS^.OnStorageRequest();
      ELSE
        THIS^.OnPath();
      END_IF;
  - name: OnStorageRequest
    comment: A storage request reached a node that is not a storage location - it has nothing to answer.
    body: |
      LOCMAP^.NoteDropped();
  - name: OnPath
    comment: A path answer passes through - add this node and send it on upstream (never to a node already on the path).
    locals: [{name: K, type: INT}]
    body: |
      IF THIS^.OnPathAlready(ID) THEN
        LOCMAP^.NoteDropped();
        RETURN;
      END_IF;
      IF MSG_HOPS >= 24 THEN
        LOCMAP^.NoteLost(); (* a path of more than 24 nodes cannot be carried: the search is incomplete *)
        RETURN;
      END_IF;
      MSG_HOPS := MSG_HOPS + 1;
      MSG_PATH[MSG_HOPS] := ID;
      THIS^.Forward(MSG_PATH[MSG_HOPS - 1]);
  - name: OnPathAlready
    return: BOOL
    comment: TRUE when NODE is on the path of the message being handled.
    inputs: [{name: NODE, type: INT}]
    locals: [{name: K, type: INT}]
    body: |
      OnPathAlready := FALSE;
      FOR K := 1 TO MSG_HOPS DO
        IF MSG_PATH[K] = NODE THEN
          OnPathAlready := TRUE;
        END_IF;
      END_FOR;
  - name: Forward
    comment: Send the message (this node already on its path) to every upstream neighbour not on the path.
    inputs: [{name: DOWN, type: INT, comment: the node the SU goes to after this one (0 none)}]
    locals: [{name: UP, type: INT}, {name: K, type: INT}]
    body: |
      FOR K := 1 TO 6 DO
        CASE K OF
          1: UP := FROM_1;
          2: UP := FROM_2;
          3: UP := FROM_3;
          4: UP := FROM_4;
          5: UP := FROM_5;
        ELSE
          UP := FROM_6;
        END_CASE;
        IF UP <> 0 AND NOT THIS^.OnPathAlready(UP) THEN
          LOCMAP^.Send(DEST := UP, KIND := 2, SENDER := ID, DIST := MSG_LEN + THIS^.Cost(UP, DOWN),
                      HOPS := MSG_HOPS, PATH := MSG_PATH);
        END_IF;
      END_FOR;
  - name: Cost
    return: DINT
    comment: What carrying an SU over this node adds to a path, coming from UP and going on to DOWN (cm).
    inputs: [{name: UP, type: INT}, {name: DOWN, type: INT}]
    body: |
      Cost := LENGTH;
  - name: SafeSpeed
    return: REAL
    comment: "The highest speed that does not damage the SU (m/s): by form factor, lower for heavy SUs."
    inputs: [{name: WEIGHT, type: REAL}, {name: FORM, type: INT}]
    locals: [{name: V, type: REAL}]
    body: |
      CASE FORM OF
        1: V := 1.0;
        2: V := 0.6;
      ELSE
        V := 0.35; (* fragile, or an unknown form factor *)
      END_CASE;
      IF WEIGHT > 20.0 THEN
        V := V * 20.0 / WEIGHT;
      END_IF;
      SafeSpeed := V;
  - name: EnergySpeed
    return: REAL
    comment: The speed the energy cost allows - V_NOM when cheap, V_ECO when expensive, linear in between.
    inputs: [{name: COST, type: REAL}]
    body: |
      IF COST <= COST_LOW OR COST_HIGH <= COST_LOW THEN
        EnergySpeed := V_NOM;
      ELSIF COST >= COST_HIGH THEN
        EnergySpeed := V_ECO;
      ELSE
        EnergySpeed := V_NOM + (V_ECO - V_NOM) * (COST - COST_LOW) / (COST_HIGH - COST_LOW);
      END_IF;
  - name: SetSpeed
    comment: Speed and acceleration for the SU carried (or about to be carried) and the current energy cost.
    locals: [{name: V, type: REAL}]
    body: |
      V := THIS^.EnergySpeed(ENERGY_COST);
      IF OCCUPIED OR RESERVED THEN
        V := MIN(V, THIS^.SafeSpeed(SU_WEIGHT, SU_FORM));
      END_IF;
      SPEED := V;
      IF V_NOM > 0.0 THEN
        ACCEL := A_NOM * V / V_NOM;
      ELSE
        ACCEL := 0.0;
      END_IF;
  - name: Traditional
    comment: Arrival of the SU this node is reserved for, readiness, the motor, the speed (every scan).
    body: |
      IF RESERVED AND THIS^.Arrived() AND FEEDER <> 0 THEN
        THIS^.TakeOver(FEEDER); (* the SU covers the arrival photocell: its tracking data moves here *)
      END_IF;
      READY_TO_RECEIVE := RUNNING AND NOT OCCUPIED AND NOT RESERVED AND NOT PC_START AND NOT PC_END;
      READY_TO_DELIVER := RUNNING AND OCCUPIED AND PC_END AND NOT DELIVERING;
      NEXT_1 := READY_TO_DELIVER AND NEXT_ID <> 0 AND TO_1 = NEXT_ID;
      NEXT_2 := READY_TO_DELIVER AND NEXT_ID <> 0 AND TO_2 = NEXT_ID;
      NEXT_3 := READY_TO_DELIVER AND NEXT_ID <> 0 AND TO_3 = NEXT_ID;
      NEXT_4 := READY_TO_DELIVER AND NEXT_ID <> 0 AND TO_4 = NEXT_ID;
      NEXT_5 := READY_TO_DELIVER AND NEXT_ID <> 0 AND TO_5 = NEXT_ID;
      NEXT_6 := READY_TO_DELIVER AND NEXT_ID <> 0 AND TO_6 = NEXT_ID;
      THIS^.SetSpeed();
      (* the belt runs while an SU comes in or is taken over by the next node *)
      MOTOR := RUNNING AND (RESERVED OR DELIVERING OR (OCCUPIED AND NOT PC_END));
  - name: Arrived
    return: BOOL
    comment: The incoming SU has reached the point where this node takes it over (the end photocell).
    body: Arrived := PC_END;
  - name: Plan
    comment: "Mark this node as on the route the input point chose, going on to node NEXT (0: the route ends here)."
    inputs: [{name: NEXT, type: INT}]
    body: |
      PLAN_1 := NEXT <> 0 AND TO_1 = NEXT;
      PLAN_2 := NEXT <> 0 AND TO_2 = NEXT;
      PLAN_3 := NEXT <> 0 AND TO_3 = NEXT;
      PLAN_4 := NEXT <> 0 AND TO_4 = NEXT;
      PLAN_5 := NEXT <> 0 AND TO_5 = NEXT;
      PLAN_6 := NEXT <> 0 AND TO_6 = NEXT;
      PLAN_END := NEXT = 0;
  - name: Unplan
    comment: The input point forgets its last route (a new search starts).
    body: |
      PLAN_1 := FALSE;
      PLAN_2 := FALSE;
      PLAN_3 := FALSE;
      PLAN_4 := FALSE;
      PLAN_5 := FALSE;
      PLAN_6 := FALSE;
      PLAN_END := FALSE;
  - name: Book
    comment: The input point chose this node as the destination of an SU (only storage locations keep it).
    body: ;
  - name: Reserve
    return: BOOL
    comment: Reserve this node for the SU tracked on node UP and start the transfer; FALSE when not ready to receive.
    inputs: [{name: UP, type: POINTER TO WH_NODE}]
    body: |
      IF NOT READY_TO_RECEIVE THEN
        Reserve := FALSE;
        RETURN;
      END_IF;
      RESERVED := TRUE;
      READY_TO_RECEIVE := FALSE;
      FEEDER := UP;
      SU_WEIGHT := UP^.SU_WEIGHT; (* the speed is set for the incoming SU from now on *)
      SU_FORM := UP^.SU_FORM;
      UP^.StartDelivery();
      Reserve := TRUE;
  - name: DeliverTo
    return: BOOL
    comment: Start handing the SU over to downstream neighbour K (1..6) - only the next node of its route, and only when that node is ready to receive.
    inputs: [{name: K, type: INT}]
    locals: [{name: DEST, type: INT}, {name: NODE, type: POINTER TO WH_NODE}]
    body: |
      CASE K OF
        1: DEST := TO_1;
        2: DEST := TO_2;
        3: DEST := TO_3;
        4: DEST := TO_4;
        5: DEST := TO_5;
        6: DEST := TO_6;
      ELSE
        DEST := 0;
      END_CASE;
      DeliverTo := FALSE;
      IF DEST = 0 OR DEST <> NEXT_ID OR NOT READY_TO_DELIVER OR LOCMAP = 0 THEN
        RETURN;
      END_IF;
      NODE := LOCMAP^.NodeAt(DEST);
      IF NODE <> 0 THEN
        DeliverTo := NODE^.Reserve(ADR(THIS^));
      END_IF;
      IF DeliverTo THEN
        OUTLET := K;
      END_IF;
  - name: StartDelivery
    comment: The downstream node takes the SU over - run the belt until it has left.
    body: DELIVERING := TRUE;
  - name: StopDelivery
    comment: Stop a hand-over (suspension) - both belts stop, the SU stays tracked where it is.
    body: |
      DELIVERING := FALSE;
      OUTLET := 0;
  - name: TakeOver
    comment: The SU has reached this node - shift its tracking data here from node UP.
    inputs: [{name: UP, type: POINTER TO WH_NODE}]
    locals: [{name: K, type: INT}]
    body: |
      SU_ID := UP^.SU_ID;
      SU_WEIGHT := UP^.SU_WEIGHT;
      SU_FORM := UP^.SU_FORM;
      ROUTE_HOPS := UP^.RouteHops();
      FOR K := 1 TO 24 DO
        ROUTE[K] := UP^.RouteAt(K);
      END_FOR;
      ROUTE_POS := UP^.RoutePos() + 1;
      IF ROUTE_POS < ROUTE_HOPS THEN
        NEXT_ID := ROUTE[ROUTE_POS + 1];
      ELSE
        NEXT_ID := 0;
      END_IF;
      OCCUPIED := TRUE;
      RESERVED := FALSE;
      FEEDER := 0;
      UP^.Release();
  - name: Release
    comment: The SU has left - clear the tracking data.
    body: |
      OCCUPIED := FALSE;
      DELIVERING := FALSE;
      OUTLET := 0;
      SU_ID := 0;
      SU_WEIGHT := 0.0;
      SU_FORM := 0;
      NEXT_ID := 0;
      ROUTE_HOPS := 0;
      ROUTE_POS := 0;
  - name: RouteAt
    return: INT
    inputs: [{name: K, type: INT}]
    body: RouteAt := ROUTE[K];
  - name: RouteHops
    return: INT
    body: RouteHops := ROUTE_HOPS;
  - name: RoutePos
    return: INT
    body: RoutePos := ROUTE_POS;
  - name: Register
    return: BOOL
    comment: Join the location map MAP (the INIT service of the concrete node types calls it).
    inputs: [{name: MAP, type: POINTER TO WH_MAP}]
    body: |
      LOCMAP := MAP;
      Register := MAP^.Join(ID, ADR(THIS^));
properties:
  - name: DELIVERED
    type: BOOL
    comment: The hand-over started by DeliverTo is complete (the SU's tracking data has left this node).
    get: DELIVERED := NOT OCCUPIED AND NOT DELIVERING;
  - name: AT_LEVEL
    type: INT
    comment: The level of this node.
    get: AT_LEVEL := LEVEL;
  - name: QUEUED
    type: INT
    comment: Messages waiting in the mailbox.
    get: QUEUED := BOX_COUNT;
body: |
  (* The location map calls Cycle once per scan; the FB call itself does nothing more. *)
  ;
