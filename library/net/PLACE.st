(* A Petri-net place: its marking and the transitions that consume from it.
   PN_MARKING is the marking type the generator chose for the net (INT or DINT). *)
FUNCTION_BLOCK PN_PLACE
VAR_OUTPUT
    MARKING : PN_MARKING; (* current number of tokens *)
END_VAR
VAR
    MAX_TOKENS : PN_MARKING; (* largest marking the type can hold *)
    CONSUMERS : POINTER TO PN_LINK; (* transitions with this place in their preset *)
END_VAR
(* The body is empty: places change only through their methods. *)
METHOD setInitialMarking
VAR_INPUT
    M0 : PN_MARKING;
    MAX_MARKING : PN_MARKING;
END_VAR
MARKING := M0;
MAX_TOKENS := MAX_MARKING;
END_METHOD
METHOD clearConsumers
(* Empties the consumer list before it is built (again, after an online change). *)
CONSUMERS := 0;
END_METHOD
METHOD addConsumer
VAR_INPUT
    PLINK : POINTER TO PN_LINK; (* storage for the new list node *)
    PTRANS : POINTER TO PN_TRANSITION;
END_VAR
(* Adds a consumer (a transition with this place in its preset). *)
PLINK^.TRANS := PTRANS;
PLINK^.NEXT := CONSUMERS;
CONSUMERS := PLINK;
END_METHOD
METHOD canAdd : BOOL
VAR_INPUT
    DELTA : PN_MARKING;
END_VAR
(* FALSE when adding DELTA tokens would overflow the marking type. *)
canAdd := (DELTA <= 0) OR (MARKING <= MAX_TOKENS - DELTA);
END_METHOD
METHOD changeMarking
VAR_INPUT
    DELTA : PN_MARKING;
END_VAR
VAR
    L : POINTER TO PN_LINK;
END_VAR
(* Adds DELTA tokens; when tokens were added, every consumer may have become
   enabled and is marked for evaluation. *)
MARKING := MARKING + DELTA;
IF DELTA > 0 THEN
    L := CONSUMERS;
    WHILE L <> 0 DO
        L^.TRANS^.markCandidate();
        L := L^.NEXT;
    END_WHILE
END_IF
END_METHOD
END_FUNCTION_BLOCK
