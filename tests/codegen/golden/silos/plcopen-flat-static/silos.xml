<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="" productName="pn2plc" productVersion="pn2plc 0.1.0" creationDateTime="2000-01-01T00:00:00" />
  <contentHeader name="silos.project">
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
      <dataType name="SILOS_MARKING">
        <baseType>
          <struct>
            <variable name="S1_ready">
              <type>
                <INT />
              </type>
              <initialValue>
                <simpleValue value="1" />
              </initialValue>
            </variable>
            <variable name="S1_filling">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S1_full">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S4_filling">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S1_emptying">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S4_filled">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S1_emptied">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S4_heating">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S4_hot">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S4_mixing">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S4_mixed">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S4_emptying">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S2_ready">
              <type>
                <INT />
              </type>
              <initialValue>
                <simpleValue value="1" />
              </initialValue>
            </variable>
            <variable name="S2_filling">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S2_full">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S2_heating">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S2_hot">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S3_filling">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S2_emptying">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S3_filled">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S2_emptied">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S3_mixing">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S3_mixed">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="S3_emptying">
              <type>
                <INT />
              </type>
            </variable>
            <variable name="mon_pipe">
              <type>
                <INT />
              </type>
              <initialValue>
                <simpleValue value="1" />
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> monitor of pipe</p>
              </documentation>
            </variable>
            <variable name="mon_power">
              <type>
                <INT />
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
          <p xmlns="http://www.w3.org/1999/xhtml">marking of each place of silos, by name</p>
        </documentation>
      </dataType>
      <dataType name="SILOS_FAULTS">
        <baseType>
          <struct>
            <variable name="END_FIL1">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_EMP1">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_FIL4">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_HEA4">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_MIX4">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_EMP4">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_FIL2">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_HEA2">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_EMP2">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_FIL3">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_MIX3">
              <type>
                <BOOL />
              </type>
            </variable>
            <variable name="END_EMP3">
              <type>
                <BOOL />
              </type>
            </variable>
          </struct>
        </baseType>
        <documentation>
          <p xmlns="http://www.w3.org/1999/xhtml">one flag per uncontrollable transition: TRUE for one scan when its rising event found it disabled</p>
        </documentation>
      </dataType>
    </dataTypes>
    <pous>
      <pou name="SILOS_COORDINATION" pouType="program">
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
            <variable name="POWER">
              <type>
                <BOOL />
              </type>
            </variable>
          </inputVars>
          <outputVars retain="true">
            <variable name="Marking">
              <type>
                <derived name="SILOS_MARKING" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> the marking, one member per place</p>
              </documentation>
            </variable>
          </outputVars>
          <outputVars>
            <variable name="FaultsLatched">
              <type>
                <derived name="SILOS_FAULTS" />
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
            <variable name="Faults">
              <type>
                <derived name="SILOS_FAULTS" />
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
            <variable name="REQ_FIL1">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_FIL1</p>
              </documentation>
            </variable>
            <variable name="REQ_POUR_S1_S4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_POUR_S1_S4</p>
              </documentation>
            </variable>
            <variable name="REQ_HEA4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_HEA4</p>
              </documentation>
            </variable>
            <variable name="REQ_MIX4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_MIX4</p>
              </documentation>
            </variable>
            <variable name="REQ_EMP4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_EMP4</p>
              </documentation>
            </variable>
            <variable name="REQ_FIL2">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_FIL2</p>
              </documentation>
            </variable>
            <variable name="REQ_HEA2">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_HEA2</p>
              </documentation>
            </variable>
            <variable name="REQ_POUR_S2_S3">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_POUR_S2_S3</p>
              </documentation>
            </variable>
            <variable name="REQ_MIX3">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_MIX3</p>
              </documentation>
            </variable>
            <variable name="REQ_EMP3">
              <type>
                <BOOL />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> request of REQ_EMP3</p>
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
                <derived name="SILOS_MARKING" />
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> the initial marking (its members' initial values): what RESET restores</p>
              </documentation>
            </variable>
            <variable name="PN_CAND">
              <type>
                <array>
                  <dimension lower="1" upper="22" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="10"><simpleValue value="TRUE" /></value>
                  <value repetitionValue="12"><simpleValue value="FALSE" /></value>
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
                  <dimension lower="1" upper="13" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> value of each watched input in the previous scan</p>
              </documentation>
            </variable>
            <variable name="PN_NO_FAULTS">
              <type>
                <derived name="SILOS_FAULTS" />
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
            <variable name="S1">
              <type>
                <derived name="SILO" />
              </type>
            </variable>
            <variable name="S2">
              <type>
                <derived name="SILO_WITH_MIXER_AND_HEATER" />
              </type>
            </variable>
            <variable name="S3">
              <type>
                <derived name="SILO_WITH_MIXER_AND_HEATER" />
              </type>
            </variable>
            <variable name="S4">
              <type>
                <derived name="SILO_WITH_MIXER_AND_HEATER" />
              </type>
            </variable>
            <variable name="FIL1">
              <type>
                <derived name="FILLING" />
              </type>
            </variable>
            <variable name="EMP1">
              <type>
                <derived name="EMPTYING" />
              </type>
            </variable>
            <variable name="FIL2">
              <type>
                <derived name="FILLING" />
              </type>
            </variable>
            <variable name="EMP2">
              <type>
                <derived name="EMPTYING" />
              </type>
            </variable>
            <variable name="HEA2">
              <type>
                <derived name="HEATING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="T_HEAT">
                    <simpleValue value="60.0" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="FIL3">
              <type>
                <derived name="FILLING" />
              </type>
            </variable>
            <variable name="EMP3">
              <type>
                <derived name="EMPTYING" />
              </type>
            </variable>
            <variable name="MIX3">
              <type>
                <derived name="MIXING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="T_MIX">
                    <simpleValue value="T#15s" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="FIL4">
              <type>
                <derived name="FILLING" />
              </type>
            </variable>
            <variable name="EMP4">
              <type>
                <derived name="EMPTYING" />
              </type>
            </variable>
            <variable name="MIX4">
              <type>
                <derived name="MIXING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="T_MIX">
                    <simpleValue value="T#15s" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="HEA4">
              <type>
                <derived name="HEATING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="T_HEAT">
                    <simpleValue value="60.0" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="PN_REQ_LAST">
              <type>
                <array>
                  <dimension lower="1" upper="12" />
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
                  <dimension lower="1" upper="22" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="10"><simpleValue value="TRUE" /></value>
                  <value repetitionValue="12"><simpleValue value="FALSE" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <p xmlns="http://www.w3.org/1999/xhtml"> candidate flags of a start: every transition but the rising listeners</p>
              </documentation>
            </variable>
          </localVars>
          <documentation>
            <p xmlns="http://www.w3.org/1999/xhtml">Generated by pn2plc 0.1.0 - do not edit, regenerate from the net.
   Net: silos
   Input: net.yaml sha256 2c6c938090d7e15df3c38c42512856a9c407e3269d39faaff7139b15067ed0aa
   Target: plcopen; style: flat; alloc: static
   Scan contract: events, uncontrollable phase, timed phase, one-pass controllable phase, FB calls (SEMANTICS.md).
   Call SILOS_COORDINATION once per cycle from exactly one cyclic task, and from nowhere else:
   every call is one scan. Timed transitions run on TON: a delay is accurate to one task cycle.
   Faults: on_fault hold: no request fires while a fault is latched (until ACK).
   Retain markings: a warm start keeps the marking and the bound FB instances.
   RESET: refused while a service runs (RESET_REFUSED).
   Requests: a request pin is FALSE at one FB call at least between two requests (the next request waits a scan), so an FB that detects its rising edge sees each one.
   External FB types: not generated; the project must provide them with at least these pins.
     FUNCTION_BLOCK SILO (instances S1)
       (no pins used: declared only)
     FUNCTION_BLOCK SILO_WITH_MIXER_AND_HEATER (instances S2, S3, S4)
       (no pins used: declared only)
     FUNCTION_BLOCK FILLING (instances FIL1, FIL2, FIL3, FIL4)
       VAR_INPUT REQ_FILL : BOOL - request: TRUE in the scan its transition fires, FALSE for at least one call
           before the next (REQ_FIL1, REQ_FIL2, REQ_POUR_S2_S3, REQ_POUR_S1_S4)
       VAR_INPUT PTSILO : REF_TO SILO or REF_TO SILO_WITH_MIXER_AND_HEATER - pointer to the bound instance,
           assigned by the program every scan; bound to instances of different types: declare it with a base type
           they all EXTEND (FIL1: S1, FIL2: S2, FIL3: S3, FIL4: S4)
       VAR_OUTPUT FILLOK : BOOL - completion: fires its transition (END_FIL1: rising edge, END_FIL2: rising edge,
           END_FIL3: rising edge, END_FIL4: rising edge)
       VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0 the program keeps calling the FB and RESET waits
           (unless generated with --reset-while-running)
     FUNCTION_BLOCK EMPTYING (instances EMP1, EMP2, EMP3, EMP4)
       VAR_INPUT REQ_EMPTY : BOOL - request: TRUE in the scan its transition fires, FALSE for at least one call
           before the next (REQ_POUR_S1_S4, REQ_POUR_S2_S3, REQ_EMP3, REQ_EMP4)
       VAR_INPUT PTSILO : REF_TO SILO or REF_TO SILO_WITH_MIXER_AND_HEATER - pointer to the bound instance,
           assigned by the program every scan; bound to instances of different types: declare it with a base type
           they all EXTEND (EMP1: S1, EMP2: S2, EMP3: S3, EMP4: S4)
       VAR_OUTPUT EMPTYOK : BOOL - completion: fires its transition (END_EMP1: rising edge, END_EMP2: rising
           edge, END_EMP3: rising edge, END_EMP4: rising edge)
       VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0 the program keeps calling the FB and RESET waits
           (unless generated with --reset-while-running)
     FUNCTION_BLOCK HEATING (instances HEA2, HEA4)
       VAR_INPUT REQ_HEAT : BOOL - request: TRUE in the scan its transition fires, FALSE for at least one call
           before the next (REQ_HEA2, REQ_HEA4)
       VAR_INPUT PTSILO : REF_TO SILO_WITH_MIXER_AND_HEATER - pointer to the bound instance, assigned by the
           program every scan (HEA2: S2, HEA4: S4)
       VAR_INPUT T_HEAT : ANY_REAL - parameter, set by the instance's initialiser (HEA2: 60.0, HEA4: 60.0)
       VAR_OUTPUT HEATOK : BOOL - completion: fires its transition (END_HEA2: rising edge, END_HEA4: rising edge)
       VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0 the program keeps calling the FB and RESET waits
           (unless generated with --reset-while-running)
     FUNCTION_BLOCK MIXING (instances MIX3, MIX4)
       VAR_INPUT REQ_MIX : BOOL - request: TRUE in the scan its transition fires, FALSE for at least one call
           before the next (REQ_MIX3, REQ_MIX4)
       VAR_INPUT PTSILO : REF_TO SILO_WITH_MIXER_AND_HEATER - pointer to the bound instance, assigned by the
           program every scan (MIX3: S3, MIX4: S4)
       VAR_INPUT T_MIX : TIME - parameter, set by the instance's initialiser (MIX3: T#15s, MIX4: T#15s)
       VAR_OUTPUT MIXOK : BOOL - completion: fires its transition (END_MIX3: rising edge, END_MIX4: rising edge)
       VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0 the program keeps calling the FB and RESET waits
           (unless generated with --reset-while-running)</p>
          </documentation>
        </interface>
        <body>
          <ST>
            <p xmlns="http://www.w3.org/1999/xhtml">(* pointer bindings of the FB instances, every scan (portable compilers lack reference initialisers) *)
FIL1.PTSILO := REF(S1);
EMP1.PTSILO := REF(S1);
FIL2.PTSILO := REF(S2);
EMP2.PTSILO := REF(S2);
HEA2.PTSILO := REF(S2);
FIL3.PTSILO := REF(S3);
EMP3.PTSILO := REF(S3);
MIX3.PTSILO := REF(S3);
FIL4.PTSILO := REF(S4);
EMP4.PTSILO := REF(S4);
MIX4.PTSILO := REF(S4);
HEA4.PTSILO := REF(S4);
(* 0. first scan after a start (cold or warm): every edge memory takes its signal's value, so a signal already TRUE is no event *)
IF NOT PN_STARTED THEN
    PN_STARTED := TRUE;
    PN_MEM[1] := FIL1.FILLOK;
    PN_MEM[2] := EMP1.EMPTYOK;
    PN_MEM[3] := FIL4.FILLOK;
    PN_MEM[4] := HEA4.HEATOK;
    PN_MEM[5] := MIX4.MIXOK;
    PN_MEM[6] := EMP4.EMPTYOK;
    PN_MEM[7] := FIL2.FILLOK;
    PN_MEM[8] := HEA2.HEATOK;
    PN_MEM[9] := EMP2.EMPTYOK;
    PN_MEM[10] := FIL3.FILLOK;
    PN_MEM[11] := MIX3.MIXOK;
    PN_MEM[12] := EMP3.EMPTYOK;
    PN_MEM[13] := POWER;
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
            IF (FIL1.NSERVICES &gt; 0) OR (EMP1.NSERVICES &gt; 0) OR (FIL2.NSERVICES &gt; 0) OR (EMP2.NSERVICES &gt; 0) OR (HEA2.NSERVICES &gt; 0) OR (FIL3.NSERVICES &gt; 0) OR (EMP3.NSERVICES &gt; 0) OR (MIX3.NSERVICES &gt; 0) OR (FIL4.NSERVICES &gt; 0) OR (EMP4.NSERVICES &gt; 0) OR (MIX4.NSERVICES &gt; 0) OR (HEA4.NSERVICES &gt; 0) THEN
                RESET_REFUSED := TRUE;
                PN_PULSED := TRUE;
            ELSE
                Marking := PN_M0;
                FaultsLatched := PN_NO_FAULTS;
                FAULT_ACTIVE := FALSE;
                FAULT_COUNT := 0;
                OVERFLOW := FALSE;
                PN_MEM[1] := FIL1.FILLOK;
                PN_MEM[2] := EMP1.EMPTYOK;
                PN_MEM[3] := FIL4.FILLOK;
                PN_MEM[4] := HEA4.HEATOK;
                PN_MEM[5] := MIX4.MIXOK;
                PN_MEM[6] := EMP4.EMPTYOK;
                PN_MEM[7] := FIL2.FILLOK;
                PN_MEM[8] := HEA2.HEATOK;
                PN_MEM[9] := EMP2.EMPTYOK;
                PN_MEM[10] := FIL3.FILLOK;
                PN_MEM[11] := MIX3.MIXOK;
                PN_MEM[12] := EMP3.EMPTYOK;
                PN_MEM[13] := POWER;
                PN_MEM_ACK := ACK;
                PN_MEM_RESET := RESET;
                PN_MEM_ENABLE := ENABLE;
                FOR PN_K := 1 TO 22 DO
                    IF PN_T_ARMED[PN_K] THEN
                        PN_CAND[PN_K] := TRUE;
                    END_IF;
                END_FOR;
                PN_ANY_U := TRUE;
                PN_CG_U[1] := TRUE;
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
            FOR PN_K := 1 TO 22 DO
                IF PN_T_ARMED[PN_K] THEN
                    PN_CAND[PN_K] := TRUE;
                END_IF;
            END_FOR;
            PN_ANY_U := TRUE;
            PN_CG_U[1] := TRUE;
            PN_ANY_C := TRUE;
            PN_CG_C[1] := TRUE;
        END_IF;
    END_IF;
    IF ENABLE &lt;&gt; PN_MEM_ENABLE THEN
        PN_MEM_ENABLE := ENABLE;
        IF ENABLE THEN
            FOR PN_K := 1 TO 22 DO
                IF PN_T_ARMED[PN_K] THEN
                    PN_CAND[PN_K] := TRUE;
                END_IF;
            END_FOR;
            PN_ANY_U := TRUE;
            PN_CG_U[1] := TRUE;
            PN_ANY_C := TRUE;
            PN_CG_C[1] := TRUE;
        END_IF;
    END_IF;
END_IF;
(* 1. events: a changed signal, guard or switch marks the transitions it may fire *)
IF (FIL1.FILLOK &lt;&gt; PN_MEM[1]) OR (EMP1.EMPTYOK &lt;&gt; PN_MEM[2]) OR (FIL4.FILLOK &lt;&gt; PN_MEM[3]) OR (HEA4.HEATOK &lt;&gt; PN_MEM[4]) OR (MIX4.MIXOK &lt;&gt; PN_MEM[5]) OR (EMP4.EMPTYOK &lt;&gt; PN_MEM[6]) OR (FIL2.FILLOK &lt;&gt; PN_MEM[7]) OR (HEA2.HEATOK &lt;&gt; PN_MEM[8]) OR (EMP2.EMPTYOK &lt;&gt; PN_MEM[9]) OR (FIL3.FILLOK &lt;&gt; PN_MEM[10]) OR (MIX3.MIXOK &lt;&gt; PN_MEM[11]) OR (EMP3.EMPTYOK &lt;&gt; PN_MEM[12]) OR (POWER &lt;&gt; PN_MEM[13]) THEN
    IF FIL1.FILLOK &lt;&gt; PN_MEM[1] THEN
        PN_MEM[1] := FIL1.FILLOK;
        IF FIL1.FILLOK THEN
            PN_CAND[11] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF EMP1.EMPTYOK &lt;&gt; PN_MEM[2] THEN
        PN_MEM[2] := EMP1.EMPTYOK;
        IF EMP1.EMPTYOK THEN
            PN_CAND[12] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF FIL4.FILLOK &lt;&gt; PN_MEM[3] THEN
        PN_MEM[3] := FIL4.FILLOK;
        IF FIL4.FILLOK THEN
            PN_CAND[13] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF HEA4.HEATOK &lt;&gt; PN_MEM[4] THEN
        PN_MEM[4] := HEA4.HEATOK;
        IF HEA4.HEATOK THEN
            PN_CAND[14] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF MIX4.MIXOK &lt;&gt; PN_MEM[5] THEN
        PN_MEM[5] := MIX4.MIXOK;
        IF MIX4.MIXOK THEN
            PN_CAND[15] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF EMP4.EMPTYOK &lt;&gt; PN_MEM[6] THEN
        PN_MEM[6] := EMP4.EMPTYOK;
        IF EMP4.EMPTYOK THEN
            PN_CAND[16] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF FIL2.FILLOK &lt;&gt; PN_MEM[7] THEN
        PN_MEM[7] := FIL2.FILLOK;
        IF FIL2.FILLOK THEN
            PN_CAND[17] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF HEA2.HEATOK &lt;&gt; PN_MEM[8] THEN
        PN_MEM[8] := HEA2.HEATOK;
        IF HEA2.HEATOK THEN
            PN_CAND[18] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF EMP2.EMPTYOK &lt;&gt; PN_MEM[9] THEN
        PN_MEM[9] := EMP2.EMPTYOK;
        IF EMP2.EMPTYOK THEN
            PN_CAND[19] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF FIL3.FILLOK &lt;&gt; PN_MEM[10] THEN
        PN_MEM[10] := FIL3.FILLOK;
        IF FIL3.FILLOK THEN
            PN_CAND[20] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF MIX3.MIXOK &lt;&gt; PN_MEM[11] THEN
        PN_MEM[11] := MIX3.MIXOK;
        IF MIX3.MIXOK THEN
            PN_CAND[21] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF EMP3.EMPTYOK &lt;&gt; PN_MEM[12] THEN
        PN_MEM[12] := EMP3.EMPTYOK;
        IF EMP3.EMPTYOK THEN
            PN_CAND[22] := TRUE; PN_CG_U[1] := TRUE; PN_ANY_U := TRUE;
        END_IF;
    END_IF;
    IF POWER &lt;&gt; PN_MEM[13] THEN
        PN_MEM[13] := POWER;
        IF NOT POWER THEN
            PN_CAND[4] := TRUE; PN_CAND[9] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
        END_IF;
    END_IF;
END_IF;
(* 2. uncontrollable phase: triggered and enabled fires; a rising edge that finds the transition disabled is a FAULT *)
IF PN_ANY_U THEN
    PN_ANY_U := FALSE;
    IF PN_CG_U[1] THEN
        PN_CG_U[1] := FALSE;
        (* t11 END_FIL1 [uncontrollable, priority 10, rising FIL1.FILLOK]: pre S1_filling*1; post S1_full*1 *)
        IF PN_CAND[11] THEN
            PN_CAND[11] := FALSE;
            IF (Marking.S1_filling &gt;= 1) THEN
                Marking.S1_filling := Marking.S1_filling - 1;
                Marking.S1_full := Marking.S1_full + 1;
                PN_CAND[2] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_FIL1 := TRUE;
                FaultsLatched.END_FIL1 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t12 END_EMP1 [uncontrollable, priority 11, rising EMP1.EMPTYOK]: pre S1_emptying*1; post S1_emptied*1 *)
        IF PN_CAND[12] THEN
            PN_CAND[12] := FALSE;
            IF (Marking.S1_emptying &gt;= 1) THEN
                Marking.S1_emptying := Marking.S1_emptying - 1;
                Marking.S1_emptied := Marking.S1_emptied + 1;
                PN_CAND[3] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_EMP1 := TRUE;
                FaultsLatched.END_EMP1 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t13 END_FIL4 [uncontrollable, priority 12, rising FIL4.FILLOK]: pre S4_filling*1; post S4_filled*1 *)
        IF PN_CAND[13] THEN
            PN_CAND[13] := FALSE;
            IF (Marking.S4_filling &gt;= 1) THEN
                Marking.S4_filling := Marking.S4_filling - 1;
                Marking.S4_filled := Marking.S4_filled + 1;
                PN_CAND[3] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_FIL4 := TRUE;
                FaultsLatched.END_FIL4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t14 END_HEA4 [uncontrollable, priority 13, rising HEA4.HEATOK]: pre S4_heating*1; post S4_hot*1 *)
        IF PN_CAND[14] THEN
            PN_CAND[14] := FALSE;
            IF (Marking.S4_heating &gt;= 1) THEN
                Marking.S4_heating := Marking.S4_heating - 1;
                Marking.S4_hot := Marking.S4_hot + 1;
                PN_CAND[4] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_HEA4 := TRUE;
                FaultsLatched.END_HEA4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t15 END_MIX4 [uncontrollable, priority 14, rising MIX4.MIXOK]: pre S4_mixing*1; post S4_mixed*1, mon_power*1 *)
        IF PN_CAND[15] THEN
            PN_CAND[15] := FALSE;
            IF (Marking.S4_mixing &gt;= 1) THEN
                Marking.S4_mixing := Marking.S4_mixing - 1;
                Marking.S4_mixed := Marking.S4_mixed + 1;
                Marking.mon_power := Marking.mon_power + 1;
                PN_CAND[5] := TRUE; PN_CAND[4] := TRUE; PN_CAND[9] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_MIX4 := TRUE;
                FaultsLatched.END_MIX4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t16 END_EMP4 [uncontrollable, priority 15, rising EMP4.EMPTYOK]: pre S4_emptying*1; post S1_ready*1 *)
        IF PN_CAND[16] THEN
            PN_CAND[16] := FALSE;
            IF (Marking.S4_emptying &gt;= 1) THEN
                Marking.S1_ready := Marking.S1_ready + 1;
                Marking.S4_emptying := Marking.S4_emptying - 1;
                PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_EMP4 := TRUE;
                FaultsLatched.END_EMP4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t17 END_FIL2 [uncontrollable, priority 16, rising FIL2.FILLOK]: pre S2_filling*1; post S2_full*1 *)
        IF PN_CAND[17] THEN
            PN_CAND[17] := FALSE;
            IF (Marking.S2_filling &gt;= 1) THEN
                Marking.S2_filling := Marking.S2_filling - 1;
                Marking.S2_full := Marking.S2_full + 1;
                PN_CAND[7] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_FIL2 := TRUE;
                FaultsLatched.END_FIL2 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t18 END_HEA2 [uncontrollable, priority 17, rising HEA2.HEATOK]: pre S2_heating*1; post S2_hot*1 *)
        IF PN_CAND[18] THEN
            PN_CAND[18] := FALSE;
            IF (Marking.S2_heating &gt;= 1) THEN
                Marking.S2_heating := Marking.S2_heating - 1;
                Marking.S2_hot := Marking.S2_hot + 1;
                PN_CAND[8] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_HEA2 := TRUE;
                FaultsLatched.END_HEA2 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t19 END_EMP2 [uncontrollable, priority 18, rising EMP2.EMPTYOK]: pre S2_emptying*1; post S2_emptied*1 *)
        IF PN_CAND[19] THEN
            PN_CAND[19] := FALSE;
            IF (Marking.S2_emptying &gt;= 1) THEN
                Marking.S2_emptying := Marking.S2_emptying - 1;
                Marking.S2_emptied := Marking.S2_emptied + 1;
                PN_CAND[9] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_EMP2 := TRUE;
                FaultsLatched.END_EMP2 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t20 END_FIL3 [uncontrollable, priority 19, rising FIL3.FILLOK]: pre S3_filling*1; post S3_filled*1 *)
        IF PN_CAND[20] THEN
            PN_CAND[20] := FALSE;
            IF (Marking.S3_filling &gt;= 1) THEN
                Marking.S3_filling := Marking.S3_filling - 1;
                Marking.S3_filled := Marking.S3_filled + 1;
                PN_CAND[9] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_FIL3 := TRUE;
                FaultsLatched.END_FIL3 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t21 END_MIX3 [uncontrollable, priority 20, rising MIX3.MIXOK]: pre S3_mixing*1; post S3_mixed*1, mon_power*1 *)
        IF PN_CAND[21] THEN
            PN_CAND[21] := FALSE;
            IF (Marking.S3_mixing &gt;= 1) THEN
                Marking.S3_mixing := Marking.S3_mixing - 1;
                Marking.S3_mixed := Marking.S3_mixed + 1;
                Marking.mon_power := Marking.mon_power + 1;
                PN_CAND[10] := TRUE; PN_CAND[4] := TRUE; PN_CAND[9] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_MIX3 := TRUE;
                FaultsLatched.END_MIX3 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t22 END_EMP3 [uncontrollable, priority 21, rising EMP3.EMPTYOK]: pre S3_emptying*1; post S2_ready*1 *)
        IF PN_CAND[22] THEN
            PN_CAND[22] := FALSE;
            IF (Marking.S3_emptying &gt;= 1) THEN
                Marking.S2_ready := Marking.S2_ready + 1;
                Marking.S3_emptying := Marking.S3_emptying - 1;
                PN_CAND[6] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            ELSE
                Faults.END_EMP3 := TRUE;
                FaultsLatched.END_EMP3 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
    END_IF;
END_IF;
(* 4. controllable phase: one pass in priority order; a firing pulses its request *)
IF PN_ANY_C THEN
    PN_ANY_C := FALSE;
    IF PN_CG_C[1] THEN
        PN_CG_C[1] := FALSE;
        (* t1 REQ_FIL1 [controllable, priority 0]: pre S1_ready*1; post S1_filling*1 *)
        IF PN_CAND[1] THEN
            PN_CAND[1] := FALSE;
            REQ_FIL1 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[1] AND (Marking.S1_ready &gt;= 1) THEN
                Marking.S1_ready := Marking.S1_ready - 1;
                Marking.S1_filling := Marking.S1_filling + 1;
                REQ_FIL1 := TRUE;
                PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t2 REQ_POUR_S1_S4 [controllable, priority 1]: pre S1_full*1, mon_pipe*1; post S4_filling*1, S1_emptying*1 *)
        IF PN_CAND[2] THEN
            PN_CAND[2] := FALSE;
            REQ_POUR_S1_S4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[2] AND NOT PN_REQ_LAST[3] AND (Marking.S1_full &gt;= 1) AND (Marking.mon_pipe &gt;= 1) THEN
                Marking.S1_full := Marking.S1_full - 1;
                Marking.S4_filling := Marking.S4_filling + 1;
                Marking.S1_emptying := Marking.S1_emptying + 1;
                Marking.mon_pipe := Marking.mon_pipe - 1;
                REQ_POUR_S1_S4 := TRUE;
                PN_CAND[2] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t3 REQ_HEA4 [controllable, priority 2]: pre S4_filled*1, S1_emptied*1; post S4_heating*1, mon_pipe*1 *)
        IF PN_CAND[3] THEN
            PN_CAND[3] := FALSE;
            REQ_HEA4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[4] AND (Marking.S4_filled &gt;= 1) AND (Marking.S1_emptied &gt;= 1) THEN
                Marking.S4_filled := Marking.S4_filled - 1;
                Marking.S1_emptied := Marking.S1_emptied - 1;
                Marking.S4_heating := Marking.S4_heating + 1;
                Marking.mon_pipe := Marking.mon_pipe + 1;
                REQ_HEA4 := TRUE;
                PN_CAND[3] := TRUE; PN_CAND[2] := TRUE; PN_CAND[8] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t4 REQ_MIX4 [controllable, priority 3]: pre S4_hot*1, mon_power*1; post S4_mixing*1 *)
        IF PN_CAND[4] THEN
            PN_CAND[4] := FALSE;
            REQ_MIX4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[5] AND (Marking.S4_hot &gt;= 1) AND ((Marking.mon_power &gt;= 1) OR NOT POWER) THEN
                Marking.S4_hot := Marking.S4_hot - 1;
                Marking.S4_mixing := Marking.S4_mixing + 1;
                Marking.mon_power := Marking.mon_power - 1;
                REQ_MIX4 := TRUE;
                PN_CAND[4] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t5 REQ_EMP4 [controllable, priority 4]: pre S4_mixed*1; post S4_emptying*1 *)
        IF PN_CAND[5] THEN
            PN_CAND[5] := FALSE;
            REQ_EMP4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[6] AND (Marking.S4_mixed &gt;= 1) THEN
                Marking.S4_mixed := Marking.S4_mixed - 1;
                Marking.S4_emptying := Marking.S4_emptying + 1;
                REQ_EMP4 := TRUE;
                PN_CAND[5] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t6 REQ_FIL2 [controllable, priority 5]: pre S2_ready*1; post S2_filling*1 *)
        IF PN_CAND[6] THEN
            PN_CAND[6] := FALSE;
            REQ_FIL2 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[7] AND (Marking.S2_ready &gt;= 1) THEN
                Marking.S2_ready := Marking.S2_ready - 1;
                Marking.S2_filling := Marking.S2_filling + 1;
                REQ_FIL2 := TRUE;
                PN_CAND[6] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t7 REQ_HEA2 [controllable, priority 6]: pre S2_full*1; post S2_heating*1 *)
        IF PN_CAND[7] THEN
            PN_CAND[7] := FALSE;
            REQ_HEA2 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[8] AND (Marking.S2_full &gt;= 1) THEN
                Marking.S2_full := Marking.S2_full - 1;
                Marking.S2_heating := Marking.S2_heating + 1;
                REQ_HEA2 := TRUE;
                PN_CAND[7] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t8 REQ_POUR_S2_S3 [controllable, priority 7]: pre S2_hot*1, mon_pipe*1; post S3_filling*1, S2_emptying*1 *)
        IF PN_CAND[8] THEN
            PN_CAND[8] := FALSE;
            REQ_POUR_S2_S3 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[9] AND NOT PN_REQ_LAST[10] AND (Marking.S2_hot &gt;= 1) AND (Marking.mon_pipe &gt;= 1) THEN
                Marking.S2_hot := Marking.S2_hot - 1;
                Marking.S3_filling := Marking.S3_filling + 1;
                Marking.S2_emptying := Marking.S2_emptying + 1;
                Marking.mon_pipe := Marking.mon_pipe - 1;
                REQ_POUR_S2_S3 := TRUE;
                PN_CAND[8] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t9 REQ_MIX3 [controllable, priority 8]: pre S3_filled*1, S2_emptied*1, mon_power*1; post S3_mixing*1, mon_pipe*1 *)
        IF PN_CAND[9] THEN
            PN_CAND[9] := FALSE;
            REQ_MIX3 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[11] AND (Marking.S3_filled &gt;= 1) AND (Marking.S2_emptied &gt;= 1) AND ((Marking.mon_power &gt;= 1) OR NOT POWER) THEN
                Marking.S3_filled := Marking.S3_filled - 1;
                Marking.S2_emptied := Marking.S2_emptied - 1;
                Marking.S3_mixing := Marking.S3_mixing + 1;
                Marking.mon_pipe := Marking.mon_pipe + 1;
                Marking.mon_power := Marking.mon_power - 1;
                REQ_MIX3 := TRUE;
                PN_CAND[9] := TRUE; PN_CAND[2] := TRUE; PN_CAND[8] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
        (* t10 REQ_EMP3 [controllable, priority 9]: pre S3_mixed*1; post S3_emptying*1 *)
        IF PN_CAND[10] THEN
            PN_CAND[10] := FALSE;
            REQ_EMP3 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[12] AND (Marking.S3_mixed &gt;= 1) THEN
                Marking.S3_mixed := Marking.S3_mixed - 1;
                Marking.S3_emptying := Marking.S3_emptying + 1;
                REQ_EMP3 := TRUE;
                PN_CAND[10] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
            END_IF;
        END_IF;
    END_IF;
END_IF;
(* 5. FB calls: a service FB runs when a request pin is TRUE, in the call after (the pin FALSE, so the next request is an edge of its own) and while a service is running *)
IF REQ_FIL1 OR PN_REQ_LAST[1] OR (FIL1.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[1] THEN
        PN_CAND[1] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[1] := REQ_FIL1;
    FIL1(REQ_FILL := PN_REQ_LAST[1]);
END_IF;
IF REQ_POUR_S1_S4 OR PN_REQ_LAST[2] OR (EMP1.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[2] THEN
        PN_CAND[2] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[2] := REQ_POUR_S1_S4;
    EMP1(REQ_EMPTY := PN_REQ_LAST[2]);
END_IF;
IF REQ_FIL2 OR PN_REQ_LAST[7] OR (FIL2.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[7] THEN
        PN_CAND[6] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[7] := REQ_FIL2;
    FIL2(REQ_FILL := PN_REQ_LAST[7]);
END_IF;
IF REQ_POUR_S2_S3 OR PN_REQ_LAST[9] OR (EMP2.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[9] THEN
        PN_CAND[8] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[9] := REQ_POUR_S2_S3;
    EMP2(REQ_EMPTY := PN_REQ_LAST[9]);
END_IF;
IF REQ_HEA2 OR PN_REQ_LAST[8] OR (HEA2.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[8] THEN
        PN_CAND[7] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[8] := REQ_HEA2;
    HEA2(REQ_HEAT := PN_REQ_LAST[8]);
END_IF;
IF REQ_POUR_S2_S3 OR PN_REQ_LAST[10] OR (FIL3.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[10] THEN
        PN_CAND[8] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[10] := REQ_POUR_S2_S3;
    FIL3(REQ_FILL := PN_REQ_LAST[10]);
END_IF;
IF REQ_EMP3 OR PN_REQ_LAST[12] OR (EMP3.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[12] THEN
        PN_CAND[10] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[12] := REQ_EMP3;
    EMP3(REQ_EMPTY := PN_REQ_LAST[12]);
END_IF;
IF REQ_MIX3 OR PN_REQ_LAST[11] OR (MIX3.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[11] THEN
        PN_CAND[9] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[11] := REQ_MIX3;
    MIX3(REQ_MIX := PN_REQ_LAST[11]);
END_IF;
IF REQ_POUR_S1_S4 OR PN_REQ_LAST[3] OR (FIL4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[3] THEN
        PN_CAND[2] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[3] := REQ_POUR_S1_S4;
    FIL4(REQ_FILL := PN_REQ_LAST[3]);
END_IF;
IF REQ_EMP4 OR PN_REQ_LAST[6] OR (EMP4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[6] THEN
        PN_CAND[5] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[6] := REQ_EMP4;
    EMP4(REQ_EMPTY := PN_REQ_LAST[6]);
END_IF;
IF REQ_MIX4 OR PN_REQ_LAST[5] OR (MIX4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[5] THEN
        PN_CAND[4] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[5] := REQ_MIX4;
    MIX4(REQ_MIX := PN_REQ_LAST[5]);
END_IF;
IF REQ_HEA4 OR PN_REQ_LAST[4] OR (HEA4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[4] THEN
        PN_CAND[3] := TRUE; PN_CG_C[1] := TRUE; PN_ANY_C := TRUE;
    END_IF;
    PN_REQ_LAST[4] := REQ_HEA4;
    HEA4(REQ_HEAT := PN_REQ_LAST[4]);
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
            <pouInstance name="PN_PROGRAM" typeName="SILOS_COORDINATION" />
          </task>
        </resource>
      </configuration>
    </configurations>
  </instances>
</project>
