(* A Petri-net transition: its enabling arcs (preset), its firing arcs (the
   marking change), and a candidate flag that says whether it must be evaluated
   in this scan. Candidate flags are what makes a scan's work proportional to
   what changed: a transition is evaluated only after an input place gained
   tokens, its signal or guard rose, a switch released it, or it just fired. *)
FUNCTION_BLOCK PN_TRANSITION
VAR_INPUT
    CANDIDATE : BOOL; (* evaluate in this scan (for a rising transition: its edge came) *)
END_VAR
VAR_OUTPUT
    OVERFLOW : BOOL; (* latched: a firing was refused because a marking would overflow *)
END_VAR
VAR
    INPUTS : POINTER TO PN_ARC; (* enabling arcs *)
    CHANGES : POINTER TO PN_ARC; (* firing arcs *)
    PGROUP : POINTER TO BOOL; (* group flag of the coordination program *)
    PPHASE : POINTER TO BOOL; (* phase flag of the coordination program *)
END_VAR
(* The body is empty: the coordination program calls the methods. *)
METHOD clearArcs
VAR_INPUT
    GROUP_FLAG : POINTER TO BOOL;
    PHASE_FLAG : POINTER TO BOOL;
    ARMED : BOOL; (* initial candidate flag *)
END_VAR
(* Empties both arc lists before they are built (again, after an online change), and connects the
   transition to the group and phase flags it raises when it becomes a candidate. *)
INPUTS := 0;
CHANGES := 0;
PGROUP := GROUP_FLAG;
PPHASE := PHASE_FLAG;
CANDIDATE := ARMED;
OVERFLOW := FALSE;
END_METHOD
METHOD addEnablingArc
VAR_INPUT
    PARC : POINTER TO PN_ARC; (* storage for the new list node *)
    PPLACE : POINTER TO PN_PLACE;
    WEIGHT : PN_MARKING;
    PGATE : POINTER TO BOOL; (* 0: the arc always restricts *)
END_VAR
(* Adds an enabling arc (a place of the preset), also at run time. *)
PARC^.PLACE := PPLACE;
PARC^.WEIGHT := WEIGHT;
PARC^.GATE := PGATE;
PARC^.NEXT := INPUTS;
INPUTS := PARC;
END_METHOD
METHOD addFiringArc
VAR_INPUT
    PARC : POINTER TO PN_ARC;
    PPLACE : POINTER TO PN_PLACE;
    DELTA : PN_MARKING;
END_VAR
(* Adds a firing arc: firing adds DELTA tokens to the place. *)
PARC^.PLACE := PPLACE;
PARC^.WEIGHT := DELTA;
PARC^.GATE := 0;
PARC^.NEXT := CHANGES;
CHANGES := PARC;
END_METHOD
METHOD markCandidate
(* Called by an input place that gained tokens, or after a firing. *)
CANDIDATE := TRUE;
PGROUP^ := TRUE;
PPHASE^ := TRUE;
END_METHOD
METHOD enabled : BOOL
VAR
    A : POINTER TO PN_ARC;
END_VAR
(* Enabled in the current marking: every enabling arc has its weight, except
   arcs of a switched-off monitor place. *)
enabled := TRUE;
A := INPUTS;
WHILE A <> 0 DO
    IF A^.PLACE^.MARKING < A^.WEIGHT THEN
        IF A^.GATE = 0 THEN
            enabled := FALSE;
            RETURN;
        ELSIF A^.GATE^ THEN
            enabled := FALSE;
            RETURN;
        END_IF
    END_IF
    A := A^.NEXT;
END_WHILE
END_METHOD
METHOD fire : BOOL
VAR
    A : POINTER TO PN_ARC;
END_VAR
(* m := m - Pre + Post as one step; refused (FALSE, OVERFLOW latched) when a
   marking would overflow its type. *)
A := CHANGES;
WHILE A <> 0 DO
    IF NOT A^.PLACE^.canAdd(DELTA := A^.WEIGHT) THEN
        OVERFLOW := TRUE;
        fire := FALSE;
        RETURN;
    END_IF
    A := A^.NEXT;
END_WHILE
A := CHANGES;
WHILE A <> 0 DO
    A^.PLACE^.changeMarking(DELTA := A^.WEIGHT);
    A := A^.NEXT;
END_WHILE
fire := TRUE;
END_METHOD
END_FUNCTION_BLOCK
