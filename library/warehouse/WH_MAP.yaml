# DFB WH_MAP: the warehouse location map, the one centralised part of the
# cyber-physical warehouse (thesis section 6.2.2: "just the warehouse location
# map must be centralized"). Nodes join it with their number (their INIT
# service calls WH_NODE.Register); it is the medium their messages travel on
# and the task that gives every node one Cycle per scan, in node-number order.
#
# Message accounting, for the search's termination and its cost: SENT counts
# every message put into a mailbox, IN_FLIGHT the messages sent and not yet
# taken out of a mailbox, DROPPED those taken by a node that had nothing to do
# with them (out of order, or a storage request to a node that is no storage
# location), LOST those that found no mailbox (an unknown node, or a full
# mailbox) and the answers a node could not extend (their path already holds
# 24 nodes). The network is QUIET when nothing is in flight: every answer that
# will ever reach the input point has reached it.
name: WH_MAP
comment: Location map of the warehouse nodes - directory, message medium and scan of the nodes.
outputs:
  - {name: SCAN, type: DINT, comment: scans since start (message time stamps)}
  - {name: NODE_COUNT, type: INT, comment: nodes registered}
  - {name: SENT, type: DINT, comment: messages put into a mailbox since start}
  - {name: IN_FLIGHT, type: DINT, comment: messages in mailboxes}
  - {name: DROPPED, type: DINT, comment: messages taken by a node that discarded them}
  - {name: LOST, type: DINT, comment: "messages that found no mailbox (unknown node, full mailbox) or a full path"}
locals:
  - {name: NODES, type: "ARRAY[1..64] OF POINTER TO WH_NODE", comment: node number -> its FB}
  - {name: I, type: INT}
methods:
  - name: Join
    return: BOOL
    comment: Register NODE under number ID (1..64); FALSE when the number is out of range or taken by another node (a node may join again).
    inputs: [{name: ID, type: INT}, {name: NODE, type: POINTER TO WH_NODE}]
    body: |
      Join := FALSE;
      IF ID < 1 OR ID > 64 THEN
        RETURN;
      END_IF;
      IF NODES[ID] <> 0 AND NODES[ID] <> NODE THEN
        RETURN;
      END_IF;
      IF NODES[ID] = 0 THEN
        NODE_COUNT := NODE_COUNT + 1;
      END_IF;
      NODES[ID] := NODE;
      Join := TRUE;
  - name: NodeAt
    return: POINTER TO WH_NODE
    comment: The node registered under ID (0 when there is none).
    inputs: [{name: ID, type: INT}]
    body: |
      IF ID < 1 OR ID > 64 THEN
        NodeAt := 0;
      ELSE
        NodeAt := NODES[ID];
      END_IF;
  - name: Level
    return: INT
    comment: The level of node ID (0 when unknown).
    inputs: [{name: ID, type: INT}]
    body: |
      IF ID < 1 OR ID > 64 THEN
        Level := 0;
      ELSIF NODES[ID] = 0 THEN
        Level := 0;
      ELSE
        Level := NODES[ID]^.AT_LEVEL;
      END_IF;
  - name: Send
    return: BOOL
    comment: Put a message into the mailbox of node DEST, stamped with this scan; FALSE when it is lost.
    inputs:
      - {name: DEST, type: INT}
      - {name: KIND, type: INT}
      - {name: SENDER, type: INT}
      - {name: DIST, type: DINT}
      - {name: HOPS, type: INT}
      - {name: PATH, type: "ARRAY[1..24] OF INT"}
    body: |
      Send := FALSE;
      IF DEST >= 1 AND DEST <= 64 THEN
        IF NODES[DEST] <> 0 THEN
          Send := NODES[DEST]^.Post(KIND := KIND, SENDER := SENDER, STAMP := SCAN, DIST := DIST, HOPS := HOPS,
                                    PATH := PATH);
        END_IF;
      END_IF;
      IF Send THEN
        SENT := SENT + 1;
        IN_FLIGHT := IN_FLIGHT + 1;
      ELSE
        LOST := LOST + 1;
      END_IF;
  - name: NoteTaken
    comment: A node took a message out of its mailbox.
    body: IN_FLIGHT := IN_FLIGHT - 1;
  - name: NoteDropped
    comment: A node discarded the message it took.
    body: DROPPED := DROPPED + 1;
  - name: NoteLost
    comment: A node could not pass on an answer that should go on (its path is full).
    body: LOST := LOST + 1;
properties:
  - name: QUIET
    type: BOOL
    comment: No message is in flight.
    get: QUIET := IN_FLIGHT = 0;
body: |
  (* One scan of the network: every registered node handles its photocells,
     motor and speed, and at most one message that arrived in an earlier scan. *)
  SCAN := SCAN + 1;
  FOR I := 1 TO 64 DO
    IF NODES[I] <> 0 THEN
      NODES[I]^.Cycle(ADR(THIS^));
    END_IF;
  END_FOR;
