<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="" productName="pn2plc" productVersion="pn2plc 0.1.0" creationDateTime="2000-01-01T00:00:00" />
  <contentHeader name="cell.project">
    <coordinateInfo>
      <fbd>
        <scaling x="1" y="1" />
      </fbd>
      <ld>
        <scaling x="1" y="1" />
      </ld>
      <sfc>
        <scaling x="1" y="1" />
      </sfc>
    </coordinateInfo>
  </contentHeader>
  <types>
    <dataTypes>
      <dataType name="CELL_MARKING">
        <baseType>
          <struct>
            <variable name="idle">
              <type>
                <DINT />
              </type>
              <initialValue>
                <simpleValue value="2" />
              </initialValue>
            </variable>
            <variable name="busy">
              <type>
                <DINT />
              </type>
            </variable>
            <variable name="done">
              <type>
                <DINT />
              </type>
            </variable>
            <variable name="stock">
              <type>
                <DINT />
              </type>
            </variable>
            <variable name="mon_cap">
              <type>
                <DINT />
              </type>
              <initialValue>
                <simpleValue value="1" />
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> monitor of cap</p>
              </documentation>
            </variable>
            <variable name="mon_power">
              <type>
                <DINT />
              </type>
              <initialValue>
                <simpleValue value="1" />
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> monitor of power</p>
              </documentation>
            </variable>
          </struct>
        </baseType>
        <documentation>
          <p xmlns="http://www.w3.org/1999/xhtml">marking of each place of cell, by name</p>
        </documentation>
      </dataType>
      <dataType name="CELL_FAULTS">
        <baseType>
          <struct>
            <variable name="finish">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="refill">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> a level event: never TRUE</p>
              </documentation>
            </variable>
          </struct>
        </baseType>
        <documentation>
          <p xmlns="http://www.w3.org/1999/xhtml">one flag per uncontrollable transition: TRUE for one scan when its rising event found it disabled</p>
        </documentation>
      </dataType>
    </dataTypes>
    <pous>
      <pou name="CELL_COORDINATION" pouType="program">
        <interface>
          <inputVars>
            <variable name="ENABLE">
              <type>
                <BOOL />
              </type>
              <initialValue>
                <simpleValue value="TRUE" />
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> FALSE: no request fires (TRUE when not connected)</p>
              </documentation>
            </variable>
            <variable name="RESET">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> rising edge: the coordination starts again from the initial marking</p>
              </documentation>
            </variable>
            <variable name="ACK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> rising edge: clears the latched faults</p>
              </documentation>
            </variable>
            <variable name="LOW">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="GO">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="POWER">
              <type>
                <BOOL />
              </type>
            </variable>
          </inputVars>
          <outputVars retain="true">
            <variable name="Marking">
              <type>
                <derived name="CELL_MARKING" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> the marking, one member per place</p>
              </documentation>
            </variable>
          </outputVars>
          <outputVars>
            <variable name="FaultsLatched">
              <type>
                <derived name="CELL_FAULTS" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> TRUE from a fault until a rising edge of ACK</p>
              </documentation>
            </variable>
            <variable name="FAULT_ACTIVE">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> some fault is latched</p>
              </documentation>
            </variable>
            <variable name="FAULT_COUNT">
              <type>
                <UDINT />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> faults since the last cold start or RESET</p>
              </documentation>
            </variable>
            <variable name="deliver">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of deliver</p>
              </documentation>
            </variable>
            <variable name="Faults">
              <type>
                <derived name="CELL_FAULTS" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> TRUE for one scan: a rising event found its transition disabled</p>
              </documentation>
            </variable>
            <variable name="RESET_REFUSED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> TRUE for one scan: RESET came while a service ran</p>
              </documentation>
            </variable>
            <variable name="OVERFLOW">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> latched: a firing was refused, a marking would overflow</p>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="start">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of start</p>
              </documentation>
            </variable>
            <variable name="PN_STARTED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> FALSE in the first scan after a start (not retained)</p>
              </documentation>
            </variable>
            <variable name="PN_PULSED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> a one-scan output is TRUE: end it in the next scan</p>
              </documentation>
            </variable>
            <variable name="PN_MEM_RESET">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> value of RESET in the previous scan</p>
              </documentation>
            </variable>
            <variable name="PN_MEM_ACK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> value of ACK in the previous scan</p>
              </documentation>
            </variable>
            <variable name="PN_MEM_ENABLE">
              <type>
                <BOOL />
              </type>
              <initialValue>
                <simpleValue value="TRUE" />
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> value of ENABLE in the previous scan</p>
              </documentation>
            </variable>
            <variable name="PN_M0">
              <type>
                <derived name="CELL_MARKING" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> the initial marking (its members' initial values): what RESET restores</p>
              </documentation>
            </variable>
            <variable name="PN_CAND">
              <type>
                <array>
                  <dimension lower="1" upper="5" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="TRUE" /></value>
                  <value><simpleValue value="FALSE" /></value>
                  <value repetitionValue="3"><simpleValue value="TRUE" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> candidate flags: evaluate this transition in this scan</p>
              </documentation>
            </variable>
            <variable name="PN_ANY_U">
              <type>
                <BOOL />
              </type>
              <initialValue>
                <simpleValue value="TRUE" />
              </initialValue>
            </variable>
            <variable name="PN_CG_U">
              <type>
                <array>
                  <dimension lower="1" upper="1" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="TRUE" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_ANY_T">
              <type>
                <BOOL />
              </type>
              <initialValue>
                <simpleValue value="TRUE" />
              </initialValue>
            </variable>
            <variable name="PN_CG_T">
              <type>
                <array>
                  <dimension lower="1" upper="1" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="TRUE" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_ANY_C">
              <type>
                <BOOL />
              </type>
              <initialValue>
                <simpleValue value="TRUE" />
              </initialValue>
            </variable>
            <variable name="PN_CG_C">
              <type>
                <array>
                  <dimension lower="1" upper="1" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="TRUE" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_MEM">
              <type>
                <array>
                  <dimension lower="1" upper="4" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> value of each watched input in the previous scan</p>
              </documentation>
            </variable>
            <variable name="PN_TMR_1">
              <type>
                <derived name="TON" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> on-delay of cool</p>
              </documentation>
            </variable>
            <variable name="PN_TIMING">
              <type>
                <array>
                  <dimension lower="1" upper="1" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> timer running</p>
              </documentation>
            </variable>
            <variable name="PN_NO_FAULTS">
              <type>
                <derived name="CELL_FAULTS" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> all FALSE: ends the pulses of Faults, and clears the latches, in one assignment</p>
              </documentation>
            </variable>
            <variable name="PN_K">
              <type>
                <DINT />
              </type>
            </variable>
          </localVars>
          <localVars retain="true">
            <variable name="AX1">
              <type>
                <derived name="AXIS" />
              </type>
            </variable>
            <variable name="DRV1">
              <type>
                <derived name="DRIVE" />
              </type>
              <initialValue>
                <structValue>
                  <value member="SPEED">
                    <simpleValue value="1500" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="PN_REQ_LAST">
              <type>
                <array>
                  <dimension lower="1" upper="1" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> each request pin's value at the FB's last call: TRUE holds its next request back</p>
              </documentation>
            </variable>
          </localVars>
          <localVars constant="true">
            <variable name="PN_T_ARMED">
              <type>
                <array>
                  <dimension lower="1" upper="5" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="TRUE" /></value>
                  <value><simpleValue value="FALSE" /></value>
                  <value repetitionValue="3"><simpleValue value="TRUE" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> candidate flags of a start: every transition but the rising listeners</p>
              </documentation>
            </variable>
          </localVars>
          <documentation>
            <p xmlns="http://www.w3.org/1999/xhtml">Generated by pn2plc 0.1.0 - do not edit, regenerate from the net.
   Net: cell
   Input: (not from a file)
   Target: plcopen; style: flat; alloc: static
   Scan contract: events, uncontrollable phase, timed phase, one-pass controllable phase, FB calls (SEMANTICS.md).
   Call CELL_COORDINATION once per cycle from exactly one cyclic task, and from nowhere else:
   every call is one scan. Timed transitions run on TON: a delay is accurate to one task cycle.
   Faults: on_fault hold: no request fires while a fault is latched (until ACK).
   Retain markings: a warm start keeps the marking and the bound FB instances.
   RESET: refused while a service runs (RESET_REFUSED).
   Requests: a request pin is FALSE at one FB call at least between two requests (the next request waits a scan), so an FB that detects its rising edge sees each one.
   External FB types: not generated; the project must provide them with at least these pins.
     FUNCTION_BLOCK DRIVE (instances DRV1)
       VAR_INPUT REQ_RUN : BOOL - request: TRUE in the scan its transition fires, FALSE for at least one call
           before the next (start)
       VAR_INPUT PTAXIS : REF_TO AXIS - pointer to the bound instance, assigned by the program every scan (DRV1:
           AX1)
       VAR_INPUT SPEED : ANY_INT - parameter, set by the instance's initialiser (DRV1: 1500)
       VAR_OUTPUT RUNOK : BOOL - completion: fires its transition (finish: rising edge)
       VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0 the program keeps calling the FB and RESET waits
           (unless generated with --reset-while-running)
     FUNCTION_BLOCK AXIS (instances AX1)
       (no pins used: declared only)</p>
          </documentation>
        </interface>
        <body>
          <ST>
            <p xmlns="http://www.w3.org/1999/xhtml">(* pointer bindings of the FB instances, every scan (portable compilers lack reference initialisers) *)
DRV1.PTAXIS := REF(AX1);
(* 0. first scan after a start (cold or warm): every edge memory takes its signal's value, so a signal already TRUE is no event *)
IF NOT PN_STARTED THEN
    PN_STARTED := TRUE;
    PN_MEM[1] := DRV1.RUNOK;
    PN_MEM[2] := LOW;
    PN_MEM[3] := GO;
    PN_MEM[4] := POWER;
    PN_MEM_ACK := ACK;
    PN_MEM_RESET := RESET;
    PN_MEM_ENABLE := ENABLE;
END_IF;
(* 0. Faults and RESET_REFUSED are TRUE for one scan only *)
IF PN_PULSED THEN
    PN_PULSED := FALSE;
    RESET_REFUSED := FALSE;
    Faults := PN_NO_FAULTS;
END_IF;
(* 0. control inputs: RESET re-initialises the coordination unless a service is running (RESET_REFUSED), ACK clears the latched faults, ENABLE rising makes the requests candidates again *)
IF (RESET &lt;&gt; PN_MEM_RESET) OR (ACK &lt;&gt; PN_MEM_ACK) OR (ENABLE &lt;&gt; PN_MEM_ENABLE) THEN
    IF RESET &lt;&gt; PN_MEM_RESET THEN
        PN_MEM_RESET := RESET;
        IF RESET THEN
            IF (DRV1.NSERVICES &gt; 0) THEN
                RESET_REFUSED := TRUE;
                PN_PULSED := TRUE;
            ELSE
                Marking := PN_M0;
                FaultsLatched := PN_NO_FAULTS;
                FAULT_ACTIVE := FALSE;
                FAULT_COUNT := 0;
                OVERFLOW := FALSE;
                PN_TMR_1(IN := FALSE);
                PN_TIMING[1] := FALSE;
                PN_MEM[1] := DRV1.RUNOK;
                PN_MEM[2] := LOW;
                PN_MEM[3] := GO;
                PN_MEM[4] := POWER;
                PN_MEM_ACK := ACK;
                PN_MEM_RESET := RESET;
                PN_MEM_ENABLE := ENABLE;
                FOR PN_K := 1 TO 5 DO
                    IF PN_T_ARMED[PN_K] THEN
                        PN_CAND[PN_K] := TRUE;
                    END_IF;
                END_FOR;
                PN_ANY_U := TRUE;
                PN_CG_U[1] := TRUE;
                PN_ANY_T := TRUE;
                PN_CG_T[1] := TRUE;
                PN_ANY_C := TRUE;
                PN_CG_C[1] := TRUE;
            END_IF;
        END_IF;
    END_IF;
    IF ACK &lt;&gt; PN_MEM_ACK THEN
        PN_MEM_ACK := ACK;
        IF ACK AND FAULT_ACTIVE THEN
            FaultsLatched := PN_NO_FAULTS;
            FAULT_ACTIVE := FALSE;
            FOR PN_K := 1 TO 5 DO
                IF PN_T_ARMED[PN_K] THEN
                    PN_CAND[PN_K] := TRUE;
                END_IF;
            END_FOR;
            PN_ANY_U := TRUE;
            PN_CG_U[1] := TRUE;
            PN_ANY_T := TRUE;
            PN_CG_T[1] := TRUE;
            PN_ANY_C := TRUE;
            PN_CG_C[1] := TRUE;
        END_IF;
    END_IF;
    IF ENABLE &lt;&gt; PN_MEM_ENABLE THEN
        PN_MEM_ENABLE := ENABLE;
        IF ENABLE THEN
            FOR PN_K := 1 TO 5 DO
                IF PN_T_ARMED[PN_K] THEN
                    PN_CAND[PN_K] := TRUE;
                END_IF;
            END_FOR;
            PN_ANY_U := TRUE;
            PN_CG_U[1] := TRUE;
            PN_ANY_T := TRUE;
            PN_CG_T[1] := TRUE;
            PN_ANY_C := TRUE;
            PN_CG_C[1] := TRUE;
        END_IF;
    END_IF;
END_IF;
(* 1. events: a changed signal, guard or switch marks the transitions it may fire *)
IF (DRV1.RUNOK &lt;&gt; PN_MEM[1]) OR (LOW &lt;&gt; PN_MEM[2]) OR (GO &lt;&gt; PN_MEM[3]) OR (POWER &lt;&gt; PN_MEM[4]) THEN
    IF DRV1.RUNOK &lt;&gt; PN_MEM[1] THEN
        PN_MEM[1] := DRV1.RUNOK;
        IF DRV1.RUNOK THEN
            PN_CAND[2] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF LOW &lt;&gt; PN_MEM[2] THEN
        PN_MEM[2] := LOW;
        IF LOW THEN
            PN_CAND[4] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF GO &lt;&gt; PN_MEM[3] THEN
        PN_MEM[3] := GO;
        IF GO THEN
            PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
        END_IF;
    END_IF;
    IF POWER &lt;&gt; PN_MEM[4] THEN
        PN_MEM[4] := POWER;
        IF NOT POWER THEN
            PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
        END_IF;
    END_IF;
END_IF;
(* 2. uncontrollable phase: triggered and enabled fires; a rising edge that finds the transition disabled is a FAULT *)
IF PN_ANY_U THEN
    PN_ANY_U := FALSE;
    IF PN_CG_U[1] THEN
        PN_CG_U[1] := FALSE;
        (* t2 finish [uncontrollable, priority 1, rising DRV1.RUNOK]: pre busy*1; post done*1, mon_cap*1 *)
        IF PN_CAND[2] THEN
            PN_CAND[2] := FALSE;
            IF (Marking.busy &gt;= 1) THEN
                IF (Marking.done &gt; 2147483646) OR (Marking.mon_cap &gt; 2147483646) THEN
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                ELSE
                    Marking.busy := Marking.busy - 1;
                    Marking.done := Marking.done + 1;
                    Marking.mon_cap := Marking.mon_cap + 1;
                    PN_CAND[3] := TRUE; PN_CAND[5] := TRUE; PN_CAND[1] := TRUE; PN_CG_T[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_T := TRUE; PN_ANY_C := TRUE;
                END_IF;
            ELSE
                Faults.finish := TRUE;
                FaultsLatched.finish := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t4 refill [uncontrollable, priority 3, level LOW]: pre stock*2; post idle*1 *)
        IF PN_CAND[4] THEN
            PN_CAND[4] := FALSE;
            IF LOW AND (Marking.stock &gt;= 2) THEN
                IF (Marking.idle &gt; 2147483646) THEN
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                ELSE
                    Marking.idle := Marking.idle + 1;
                    Marking.stock := Marking.stock - 2;
                    PN_CAND[4] := TRUE; PN_CAND[1] := TRUE; PN_CG_U[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_U := TRUE; PN_ANY_C := TRUE;
                END_IF;
            END_IF;
        END_IF;
    END_IF;
END_IF;
(* 3. timed phase: on-delay timer per transition, IN := enabled *)
IF PN_ANY_T THEN
    PN_ANY_T := FALSE;
    IF PN_CG_T[1] THEN
        PN_CG_T[1] := FALSE;
        (* t3 cool [timed, priority 2, delay T#50ms]: pre done*1; post idle*1, mon_power*1 *)
        IF PN_CAND[3] OR PN_TIMING[1] THEN
            PN_CAND[3] := FALSE;
            PN_TIMING[1] := (Marking.done &gt;= 1);
            PN_TMR_1(IN := PN_TIMING[1], PT := T#50ms);
            IF PN_TMR_1.Q THEN
                PN_TMR_1(IN := FALSE, PT := T#50ms);
                PN_TIMING[1] := FALSE;
                IF (Marking.idle &gt; 2147483646) OR (Marking.mon_power &gt; 2147483646) THEN
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                ELSE
                    Marking.idle := Marking.idle + 1;
                    Marking.done := Marking.done - 1;
                    Marking.mon_power := Marking.mon_power + 1;
                    PN_CAND[3] := TRUE; PN_CAND[1] := TRUE; PN_CG_T[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_T := TRUE; PN_ANY_C := TRUE;
                END_IF;
            END_IF;
            IF PN_TIMING[1] THEN
                PN_CG_T[1] := TRUE; PN_ANY_T := TRUE;
            END_IF;
        END_IF;
    END_IF;
END_IF;
(* 4. controllable phase: one pass in priority order; a firing pulses its request *)
IF PN_ANY_C THEN
    PN_ANY_C := FALSE;
    IF PN_CG_C[1] THEN
        PN_CG_C[1] := FALSE;
        (* t5 deliver [controllable, priority -1]: pre done*1; post stock*3, mon_power*1 *)
        IF PN_CAND[5] THEN
            PN_CAND[5] := FALSE;
            deliver := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND (Marking.done &gt;= 1) THEN
                IF (Marking.stock &gt; 2147483644) OR (Marking.mon_power &gt; 2147483646) THEN
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                ELSE
                    Marking.done := Marking.done - 1;
                    Marking.stock := Marking.stock + 3;
                    Marking.mon_power := Marking.mon_power + 1;
                    deliver := TRUE;
                    PN_CAND[5] := TRUE; PN_CAND[4] := TRUE; PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_C := TRUE; PN_ANY_U := TRUE;
                END_IF;
            END_IF;
        END_IF;
        (* t1 start [controllable, priority 0, guard GO]: pre idle*1, mon_cap*1, mon_power*1; post busy*1 *)
        IF PN_CAND[1] THEN
            PN_CAND[1] := FALSE;
            start := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[1] AND GO AND (Marking.idle &gt;= 1) AND (Marking.mon_cap &gt;= 1) AND ((Marking.mon_power &gt;= 1) OR NOT POWER) THEN
                IF (Marking.busy &gt; 2147483646) OR (Marking.mon_power &lt; -2147483646) THEN
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                ELSE
                    Marking.idle := Marking.idle - 1;
                    Marking.busy := Marking.busy + 1;
                    Marking.mon_cap := Marking.mon_cap - 1;
                    Marking.mon_power := Marking.mon_power - 1;
                    start := TRUE;
                    PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
                END_IF;
            END_IF;
        END_IF;
    END_IF;
END_IF;
(* 5. FB calls: a service FB runs when a request pin is TRUE, in the call after (the pin FALSE, so the next request is an edge of its own) and while a service is running *)
IF start OR PN_REQ_LAST[1] OR (DRV1.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[1] THEN
        PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[1] := start;
    DRV1(REQ_RUN := PN_REQ_LAST[1]);
END_IF;</p>
          </ST>
        </body>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations>
      <configuration name="PN_CONFIGURATION">
        <resource name="PN_RESOURCE">
          <task name="PN_TASK" interval="T#10ms" priority="0">
            <pouInstance name="PN_PROGRAM" typeName="CELL_COORDINATION" />
          </task>
        </resource>
      </configuration>
    </configurations>
  </instances>
</project>
