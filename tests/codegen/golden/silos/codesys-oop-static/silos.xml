<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0200">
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
    <addData>
      <data name="http://www.3s-software.com/plcopenxml/projectinformation" handleUnknown="implementation">
        <ProjectInformation />
      </data>
    </addData>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> monitor of pipe</xhtml>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> monitor of power</xhtml>
              </documentation>
            </variable>
          </struct>
        </baseType>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* marking of each place of silos, by name *)
TYPE SILOS_MARKING :
STRUCT
    S1_ready : INT := 1;
    S1_filling : INT;
    S1_full : INT;
    S4_filling : INT;
    S1_emptying : INT;
    S4_filled : INT;
    S1_emptied : INT;
    S4_heating : INT;
    S4_hot : INT;
    S4_mixing : INT;
    S4_mixed : INT;
    S4_emptying : INT;
    S2_ready : INT := 1;
    S2_filling : INT;
    S2_full : INT;
    S2_heating : INT;
    S2_hot : INT;
    S3_filling : INT;
    S2_emptying : INT;
    S3_filled : INT;
    S2_emptied : INT;
    S3_mixing : INT;
    S3_mixed : INT;
    S3_emptying : INT;
    mon_pipe : INT := 1; (* monitor of pipe *)
    mon_power : INT := 1; (* monitor of power *)
END_STRUCT;
END_TYPE</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>4b4955ff-e09e-550f-936e-e63d988ff79b</ObjectId>
          </data>
        </addData>
        <documentation>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">marking of each place of silos, by name</xhtml>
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
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* one flag per uncontrollable transition: TRUE for one scan when its rising event found it disabled *)
TYPE SILOS_FAULTS :
STRUCT
    END_FIL1 : BOOL;
    END_EMP1 : BOOL;
    END_FIL4 : BOOL;
    END_HEA4 : BOOL;
    END_MIX4 : BOOL;
    END_EMP4 : BOOL;
    END_FIL2 : BOOL;
    END_HEA2 : BOOL;
    END_EMP2 : BOOL;
    END_FIL3 : BOOL;
    END_MIX3 : BOOL;
    END_EMP3 : BOOL;
END_STRUCT;
END_TYPE</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>051c45ca-ef6a-54d4-946e-54a4bcb73eb7</ObjectId>
          </data>
        </addData>
        <documentation>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">one flag per uncontrollable transition: TRUE for one scan when its rising event found it disabled</xhtml>
        </documentation>
      </dataType>
      <dataType name="PN_MARKING">
        <baseType>
          <INT />
        </baseType>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* marking type chosen from the place bounds *)
TYPE PN_MARKING : INT;
END_TYPE</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>02f85ad0-92fe-50ad-a728-70059ef63f4c</ObjectId>
          </data>
        </addData>
        <documentation>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">marking type chosen from the place bounds</xhtml>
        </documentation>
      </dataType>
      <dataType name="PN_ARC">
        <baseType>
          <struct>
            <variable name="PLACE">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_PLACE" />
                  </baseType>
                </pointer>
              </type>
            </variable>
            <variable name="WEIGHT">
              <type>
                <derived name="PN_MARKING" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the net's marking type: no implicit narrowing</xhtml>
              </documentation>
            </variable>
            <variable name="GATE">
              <type>
                <pointer>
                  <baseType>
                    <BOOL />
                  </baseType>
                </pointer>
              </type>
            </variable>
            <variable name="NEXT">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_ARC" />
                  </baseType>
                </pointer>
              </type>
            </variable>
          </struct>
        </baseType>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* One arc of a transition, as a node of a singly linked list.
   Enabling arcs: WEIGHT is the Pre weight and GATE, when set, points to the
   switch of a switchable monitor place (the arc restricts only while GATE^ is TRUE).
   Firing arcs: WEIGHT is the marking change Post - Pre of the place (never 0). *)
TYPE PN_ARC :
STRUCT
    PLACE : POINTER TO PN_PLACE;
    WEIGHT : PN_MARKING; (* the net's marking type: no implicit narrowing *)
    GATE : POINTER TO BOOL;
    NEXT : POINTER TO PN_ARC;
END_STRUCT;
END_TYPE</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>495b371f-8d36-55bb-a5c5-d123f9547df6</ObjectId>
          </data>
        </addData>
        <documentation>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">One arc of a transition, as a node of a singly linked list.
   Enabling arcs: WEIGHT is the Pre weight and GATE, when set, points to the
   switch of a switchable monitor place (the arc restricts only while GATE^ is TRUE).
   Firing arcs: WEIGHT is the marking change Post - Pre of the place (never 0).</xhtml>
        </documentation>
      </dataType>
      <dataType name="PN_LINK">
        <baseType>
          <struct>
            <variable name="TRANS">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_TRANSITION" />
                  </baseType>
                </pointer>
              </type>
            </variable>
            <variable name="NEXT">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_LINK" />
                  </baseType>
                </pointer>
              </type>
            </variable>
          </struct>
        </baseType>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* A place's consumer: a transition to re-evaluate when the place gains tokens. *)
TYPE PN_LINK :
STRUCT
    TRANS : POINTER TO PN_TRANSITION;
    NEXT : POINTER TO PN_LINK;
END_STRUCT;
END_TYPE</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>236be432-1f89-566f-ac4b-0df34cfc3687</ObjectId>
          </data>
        </addData>
        <documentation>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">A place's consumer: a transition to re-evaluate when the place gains tokens.</xhtml>
        </documentation>
      </dataType>
    </dataTypes>
    <pous>
      <pou name="PN_PLACE" pouType="functionBlock">
        <interface>
          <outputVars>
            <variable name="MARKING">
              <type>
                <derived name="PN_MARKING" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> current number of tokens</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="MAX_TOKENS">
              <type>
                <derived name="PN_MARKING" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> largest marking the type can hold</xhtml>
              </documentation>
            </variable>
            <variable name="CONSUMERS">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_LINK" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> transitions with this place in their preset</xhtml>
              </documentation>
            </variable>
          </localVars>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">A Petri-net place: its marking and the transitions that consume from it.
   PN_MARKING is the marking type the generator chose for the net (INT or DINT).</xhtml>
          </documentation>
        </interface>
        <body>
          <ST>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">(* The body is empty: places change only through their methods. *)</xhtml>
          </ST>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="setInitialMarking" ObjectId="9c1f756d-e20c-5cc8-9e91-1a77be9e6252">
              <interface>
                <inputVars>
                  <variable name="M0">
                    <type>
                      <derived name="PN_MARKING" />
                    </type>
                  </variable>
                  <variable name="MAX_MARKING">
                    <type>
                      <derived name="PN_MARKING" />
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">MARKING := M0;
MAX_TOKENS := MAX_MARKING;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD setInitialMarking
VAR_INPUT
    M0 : PN_MARKING;
    MAX_MARKING : PN_MARKING;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="clearConsumers" ObjectId="2a8c4f32-f74f-5ecc-a72f-b87c319c43b6">
              <interface>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Empties the consumer list before it is built (again, after an online change). *)
CONSUMERS := 0;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD clearConsumers</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="addConsumer" ObjectId="0986c49a-9839-54ec-9211-231df227a950">
              <interface>
                <inputVars>
                  <variable name="PLINK">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_LINK" />
                        </baseType>
                      </pointer>
                    </type>
                    <documentation>
                      <xhtml xmlns="http://www.w3.org/1999/xhtml"> storage for the new list node</xhtml>
                    </documentation>
                  </variable>
                  <variable name="PTRANS">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_TRANSITION" />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Adds a consumer (a transition with this place in its preset). *)
PLINK^.TRANS := PTRANS;
PLINK^.NEXT := CONSUMERS;
CONSUMERS := PLINK;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD addConsumer
VAR_INPUT
    PLINK : POINTER TO PN_LINK; (* storage for the new list node *)
    PTRANS : POINTER TO PN_TRANSITION;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="canAdd" ObjectId="afae3693-1379-5cb0-a386-09848d51a8f7">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <inputVars>
                  <variable name="DELTA">
                    <type>
                      <derived name="PN_MARKING" />
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* FALSE when adding DELTA tokens would overflow the marking type. *)
canAdd := (DELTA &lt;= 0) OR (MARKING &lt;= MAX_TOKENS - DELTA);</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD canAdd : BOOL
VAR_INPUT
    DELTA : PN_MARKING;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="changeMarking" ObjectId="345ef5e1-d508-5876-bf98-fc5fd4debc40">
              <interface>
                <inputVars>
                  <variable name="DELTA">
                    <type>
                      <derived name="PN_MARKING" />
                    </type>
                  </variable>
                </inputVars>
                <localVars>
                  <variable name="L">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_LINK" />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                </localVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Adds DELTA tokens; when tokens were added, every consumer may have become
   enabled and is marked for evaluation. *)
MARKING := MARKING + DELTA;
IF DELTA &gt; 0 THEN
    L := CONSUMERS;
    WHILE L &lt;&gt; 0 DO
        L^.TRANS^.markCandidate();
        L := L^.NEXT;
    END_WHILE
END_IF</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD changeMarking
VAR_INPUT
    DELTA : PN_MARKING;
END_VAR
VAR
    L : POINTER TO PN_LINK;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* A Petri-net place: its marking and the transitions that consume from it.
   PN_MARKING is the marking type the generator chose for the net (INT or DINT). *)
FUNCTION_BLOCK PN_PLACE
VAR_OUTPUT
    MARKING : PN_MARKING; (* current number of tokens *)
END_VAR
VAR
    MAX_TOKENS : PN_MARKING; (* largest marking the type can hold *)
    CONSUMERS : POINTER TO PN_LINK; (* transitions with this place in their preset *)
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>3fdc38b0-83a6-59df-8d7d-376747fc0abf</ObjectId>
          </data>
        </addData>
      </pou>
      <pou name="PN_TRANSITION" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="CANDIDATE">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> evaluate in this scan (for a rising transition: its edge came)</xhtml>
              </documentation>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="OVERFLOW">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> latched: a firing was refused because a marking would overflow</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="INPUTS">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_ARC" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> enabling arcs</xhtml>
              </documentation>
            </variable>
            <variable name="CHANGES">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_ARC" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> firing arcs</xhtml>
              </documentation>
            </variable>
            <variable name="PGROUP">
              <type>
                <pointer>
                  <baseType>
                    <BOOL />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> group flag of the coordination program</xhtml>
              </documentation>
            </variable>
            <variable name="PPHASE">
              <type>
                <pointer>
                  <baseType>
                    <BOOL />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> phase flag of the coordination program</xhtml>
              </documentation>
            </variable>
          </localVars>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">A Petri-net transition: its enabling arcs (preset), its firing arcs (the
   marking change), and a candidate flag that says whether it must be evaluated
   in this scan. Candidate flags are what makes a scan's work proportional to
   what changed: a transition is evaluated only after an input place gained
   tokens, its signal or guard rose, a switch released it, or it just fired.</xhtml>
          </documentation>
        </interface>
        <body>
          <ST>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">(* The body is empty: the coordination program calls the methods. *)</xhtml>
          </ST>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="clearArcs" ObjectId="f4e8ef3c-9bc3-521d-b843-cfb4286e47f5">
              <interface>
                <inputVars>
                  <variable name="GROUP_FLAG">
                    <type>
                      <pointer>
                        <baseType>
                          <BOOL />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                  <variable name="PHASE_FLAG">
                    <type>
                      <pointer>
                        <baseType>
                          <BOOL />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                  <variable name="ARMED">
                    <type>
                      <BOOL />
                    </type>
                    <documentation>
                      <xhtml xmlns="http://www.w3.org/1999/xhtml"> initial candidate flag</xhtml>
                    </documentation>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Empties both arc lists before they are built (again, after an online change), and connects the
   transition to the group and phase flags it raises when it becomes a candidate. *)
INPUTS := 0;
CHANGES := 0;
PGROUP := GROUP_FLAG;
PPHASE := PHASE_FLAG;
CANDIDATE := ARMED;
OVERFLOW := FALSE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD clearArcs
VAR_INPUT
    GROUP_FLAG : POINTER TO BOOL;
    PHASE_FLAG : POINTER TO BOOL;
    ARMED : BOOL; (* initial candidate flag *)
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="addEnablingArc" ObjectId="3501e2b6-23ed-518d-bbff-bd87b562b185">
              <interface>
                <inputVars>
                  <variable name="PARC">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_ARC" />
                        </baseType>
                      </pointer>
                    </type>
                    <documentation>
                      <xhtml xmlns="http://www.w3.org/1999/xhtml"> storage for the new list node</xhtml>
                    </documentation>
                  </variable>
                  <variable name="PPLACE">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_PLACE" />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                  <variable name="WEIGHT">
                    <type>
                      <derived name="PN_MARKING" />
                    </type>
                  </variable>
                  <variable name="PGATE">
                    <type>
                      <pointer>
                        <baseType>
                          <BOOL />
                        </baseType>
                      </pointer>
                    </type>
                    <documentation>
                      <xhtml xmlns="http://www.w3.org/1999/xhtml"> 0: the arc always restricts</xhtml>
                    </documentation>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Adds an enabling arc (a place of the preset), also at run time. *)
PARC^.PLACE := PPLACE;
PARC^.WEIGHT := WEIGHT;
PARC^.GATE := PGATE;
PARC^.NEXT := INPUTS;
INPUTS := PARC;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD addEnablingArc
VAR_INPUT
    PARC : POINTER TO PN_ARC; (* storage for the new list node *)
    PPLACE : POINTER TO PN_PLACE;
    WEIGHT : PN_MARKING;
    PGATE : POINTER TO BOOL; (* 0: the arc always restricts *)
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="addFiringArc" ObjectId="4b9be424-62aa-576a-aeff-c74848e4f3d4">
              <interface>
                <inputVars>
                  <variable name="PARC">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_ARC" />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                  <variable name="PPLACE">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_PLACE" />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                  <variable name="DELTA">
                    <type>
                      <derived name="PN_MARKING" />
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Adds a firing arc: firing adds DELTA tokens to the place. *)
PARC^.PLACE := PPLACE;
PARC^.WEIGHT := DELTA;
PARC^.GATE := 0;
PARC^.NEXT := CHANGES;
CHANGES := PARC;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD addFiringArc
VAR_INPUT
    PARC : POINTER TO PN_ARC;
    PPLACE : POINTER TO PN_PLACE;
    DELTA : PN_MARKING;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="markCandidate" ObjectId="c5f73512-0515-5faa-81d3-4ebf52d58160">
              <interface>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Called by an input place that gained tokens, or after a firing. *)
CANDIDATE := TRUE;
PGROUP^ := TRUE;
PPHASE^ := TRUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD markCandidate</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="enabled" ObjectId="8930bd9e-ebb7-5921-970f-2452c1522acb">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <localVars>
                  <variable name="A">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_ARC" />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                </localVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Enabled in the current marking: every enabling arc has its weight, except
   arcs of a switched-off monitor place. *)
enabled := TRUE;
A := INPUTS;
WHILE A &lt;&gt; 0 DO
    IF A^.PLACE^.MARKING &lt; A^.WEIGHT THEN
        IF A^.GATE = 0 THEN
            enabled := FALSE;
            RETURN;
        ELSIF A^.GATE^ THEN
            enabled := FALSE;
            RETURN;
        END_IF
    END_IF
    A := A^.NEXT;
END_WHILE</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD enabled : BOOL
VAR
    A : POINTER TO PN_ARC;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="fire" ObjectId="bfd10d7e-dba8-535c-b8ba-8cfdc449a022">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <localVars>
                  <variable name="A">
                    <type>
                      <pointer>
                        <baseType>
                          <derived name="PN_ARC" />
                        </baseType>
                      </pointer>
                    </type>
                  </variable>
                </localVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">(* m := m - Pre + Post as one step; refused (FALSE, OVERFLOW latched) when a
   marking would overflow its type. *)
A := CHANGES;
WHILE A &lt;&gt; 0 DO
    IF NOT A^.PLACE^.canAdd(DELTA := A^.WEIGHT) THEN
        OVERFLOW := TRUE;
        fire := FALSE;
        RETURN;
    END_IF
    A := A^.NEXT;
END_WHILE
A := CHANGES;
WHILE A &lt;&gt; 0 DO
    A^.PLACE^.changeMarking(DELTA := A^.WEIGHT);
    A := A^.NEXT;
END_WHILE
fire := TRUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD fire : BOOL
VAR
    A : POINTER TO PN_ARC;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* A Petri-net transition: its enabling arcs (preset), its firing arcs (the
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
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>cfd2236d-f68a-5083-91dc-73423272a1f0</ObjectId>
          </data>
        </addData>
      </pou>
      <pou name="SILO" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="EMPTY_LEVEL">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> low level probe (TRUE while wet)</xhtml>
              </documentation>
            </variable>
            <variable name="FULL_LEVEL">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> high level probe (TRUE while wet)</xhtml>
              </documentation>
            </variable>
            <variable name="INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation event</xhtml>
              </documentation>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="IN">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> input valve</xhtml>
              </documentation>
            </variable>
            <variable name="OUT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> output valve</xhtml>
              </documentation>
            </variable>
            <variable name="NSERVICES">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> number of actuators switched on</xhtml>
              </documentation>
            </variable>
            <variable name="INITOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation completed event</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Device FB of a silo with input and output valves.</xhtml>
          </documentation>
        </interface>
        <body>
          <ST>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Called in every scan: INITOK pulses for one call after INIT. *)
INITOK := FALSE;
IF INIT THEN
  INITOK := THIS^.Set_Init();
END_IF;
NSERVICES := BOOL_TO_INT(IN) + BOOL_TO_INT(OUT);</xhtml>
          </ST>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Set_Init" ObjectId="795f3ef3-6aac-594c-936f-6911364a72ac">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Close every valve; TRUE when the device is in its initial state.</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">IN := FALSE;
OUT := FALSE;
Set_Init := TRUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Set_Init : BOOL
(* Close every valve; TRUE when the device is in its initial state. *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Set_In" ObjectId="86002bc2-c746-5c15-b034-ffd588e5a0a3">
              <interface>
                <inputVars>
                  <variable name="VALUE">
                    <type>
                      <BOOL />
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Open (TRUE) or close (FALSE) the input valve.</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">IN := VALUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Set_In
(* Open (TRUE) or close (FALSE) the input valve. *)
VAR_INPUT
    VALUE : BOOL;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Set_Out" ObjectId="5616058f-ebfa-57b6-ad16-ea2125c69323">
              <interface>
                <inputVars>
                  <variable name="VALUE">
                    <type>
                      <BOOL />
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Open (TRUE) or close (FALSE) the output valve.</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">OUT := VALUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Set_Out
(* Open (TRUE) or close (FALSE) the output valve. *)
VAR_INPUT
    VALUE : BOOL;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/property" handleUnknown="implementation">
            <Property name="END_EMPTY" ObjectId="927763c5-b500-546c-9b2f-9b63f0f5c582">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <GetAccessor>
                <interface />
                <body>
                  <ST>
                    <xhtml xmlns="http://www.w3.org/1999/xhtml">END_EMPTY := NOT EMPTY_LEVEL;</xhtml>
                  </ST>
                </body>
                <InterfaceAsPlainText>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml" />
                </InterfaceAsPlainText>
                <addData />
              </GetAccessor>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">PROPERTY END_EMPTY : BOOL</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Property>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Device FB of a silo with input and output valves. *)
FUNCTION_BLOCK SILO
VAR_INPUT
    EMPTY_LEVEL : BOOL; (* low level probe (TRUE while wet) *)
    FULL_LEVEL : BOOL; (* high level probe (TRUE while wet) *)
    INIT : BOOL; (* initialisation event *)
END_VAR
VAR_OUTPUT
    IN : BOOL; (* input valve *)
    OUT : BOOL; (* output valve *)
    NSERVICES : INT; (* number of actuators switched on *)
    INITOK : BOOL; (* initialisation completed event *)
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>2e7c5963-eb45-5789-b0da-8d172b0f8571</ObjectId>
          </data>
        </addData>
      </pou>
      <pou name="EMPTYING" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="PTSILO">
              <type>
                <pointer>
                  <baseType>
                    <derived name="SILO" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the silo to empty</xhtml>
              </documentation>
            </variable>
            <variable name="INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation event</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_EMPTY">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of service EMPTY</xhtml>
              </documentation>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="INITOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation completed event</xhtml>
              </documentation>
            </variable>
            <variable name="EMPTYOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> service EMPTY completed</xhtml>
              </documentation>
            </variable>
            <variable name="NSERVICES">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> number of running services (0 or 1)</xhtml>
              </documentation>
            </variable>
            <variable name="SERVICE">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> running service: 0 idle, 2 INIT, 1 EMPTY</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="SUSPEND_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPEND_EMPTY">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of EMPTY requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_EMPTY">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of EMPTY requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPENDED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the running service is suspended</xhtml>
              </documentation>
            </variable>
          </localVars>
          <addData>
            <data name="http://www.3s-software.com/plcopenxml/pouinheritance" handleUnknown="implementation">
              <Inheritance>
                <Implements>SUSPEND_AND_RESET</Implements>
              </Inheritance>
            </data>
          </addData>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Operation FB that empties a silo.</xhtml>
          </documentation>
        </interface>
        <actions>
          <action name="A_IDLE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF IDLE.X THEN
  (* no service runs: end the completion pulses, drop stale suspend/reset requests *)
  INITOK := FALSE;
  EMPTYOK := FALSE;
  SUSPENDED := FALSE;
  SUSPEND_INIT := FALSE;
  RESET_INIT := FALSE;
  SUSPEND_EMPTY := FALSE;
  RESET_EMPTY := FALSE;
  (* the branch the divergence takes in this call (left to right) *)
  IF INIT THEN
    SERVICE := 2;
    NSERVICES := 1;
  ELSIF REQ_EMPTY THEN
    SERVICE := 1;
    NSERVICES := 1;
  ELSE
    SERVICE := 0;
    NSERVICES := 0;
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>e970c604-c543-505c-b8d7-0e0d25413f80</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_CLOSE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_CLOSE.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  IF NOT SUSPEND_INIT THEN
    RESET_INIT := FALSE;
    PTSILO^.Set_Out(FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>a453f4b0-bbcc-50f1-818c-60ea578234bd</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_SUSPENDED.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_INIT := FALSE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>cc03e934-7c41-5ed5-8315-b1bca77a2570</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_DONE.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  INITOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>2f5b6752-53d8-545e-9de0-8fc72292fb22</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_EMPTY_OPEN">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF EMPTY_OPEN.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_EMPTY THEN
    RESET_EMPTY := FALSE;
    PTSILO^.Set_Out(TRUE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>0457941f-bc7e-5b20-a38f-c27db2943020</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_EMPTY_CLOSE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF EMPTY_CLOSE.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_EMPTY THEN
    RESET_EMPTY := FALSE;
    PTSILO^.Set_Out(FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>b06c2824-8dd1-59aa-9cd2-0468fc594585</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_EMPTY_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF EMPTY_SUSPENDED.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_EMPTY := FALSE;
  PTSILO^.Set_Out(FALSE);
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>3b5977bf-e07d-552e-a709-8fa0b0d53c58</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_EMPTY_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF EMPTY_DONE.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  EMPTYOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>36d3aa8e-169b-5fac-888e-7c581fb227ec</ObjectId>
              </data>
            </addData>
          </action>
        </actions>
        <body>
          <SFC>
            <step localId="0" initialStep="true" name="IDLE">
              <position x="0" y="0" />
              <connectionPointIn />
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">TRUE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="2">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <action localId="1" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_IDLE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_IDLE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="3">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch3</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="4">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>INIT</expression>
            </inVariable>
            <transition localId="5">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="4" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="6" name="INIT_CLOSE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="5" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_CLOSE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="8">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <action localId="7" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_CLOSE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_CLOSE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="9">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch9</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="10">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_INIT</expression>
            </inVariable>
            <transition localId="11">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="10" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="12" name="INIT_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="11" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="14">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" />
              </connectionPointIn>
              <action localId="13" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="15">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_INIT</expression>
            </inVariable>
            <transition localId="16">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="15" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="17" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="16" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="18">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="19">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="18" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="20" name="INIT_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="19" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="22">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" />
              </connectionPointIn>
              <action localId="21" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="23">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="24">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="23" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="25" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="24" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="26">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>REQ_EMPTY</expression>
            </inVariable>
            <transition localId="27">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="26" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">REQ_EMPTY</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="28" name="EMPTY_OPEN">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="27" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">EMPTY_OPEN</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="30">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <action localId="29" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_EMPTY_OPEN" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_EMPTY_OPEN</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="31">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch31</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="32">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_EMPTY</expression>
            </inVariable>
            <transition localId="33">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="32" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_EMPTY</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="34" name="EMPTY_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="33" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">EMPTY_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="36">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" />
              </connectionPointIn>
              <action localId="35" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_EMPTY_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_EMPTY_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="37">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_EMPTY</expression>
            </inVariable>
            <transition localId="38">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="37" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_EMPTY</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="39" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="38" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="40">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>PTSILO^.END_EMPTY</expression>
            </inVariable>
            <transition localId="41">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="40" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">PTSILO^.END_EMPTY</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="42" name="EMPTY_CLOSE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="41" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">EMPTY_CLOSE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="44">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <action localId="43" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_EMPTY_CLOSE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_EMPTY_CLOSE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="45">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch45</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="46">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_EMPTY</expression>
            </inVariable>
            <transition localId="47">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="46" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_EMPTY</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="48" targetName="EMPTY_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="47" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">EMPTY_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="49">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="50">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="49" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="51" name="EMPTY_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="50" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">EMPTY_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="53">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" />
              </connectionPointIn>
              <action localId="52" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_EMPTY_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_EMPTY_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="54">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="55">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="54" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="56" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="55" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
          </SFC>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Suspend" ObjectId="e2f27fbf-f7b8-5441-8139-32234f57e8fc">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">suspend the running service and make its field outputs safe</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Suspend := FALSE;
IF SERVICE = 2 AND NOT SUSPENDED AND NOT SUSPEND_INIT AND NOT INITOK THEN
  SUSPEND_INIT := TRUE;
  Suspend := TRUE;
ELSIF SERVICE = 1 AND NOT SUSPENDED AND NOT SUSPEND_EMPTY AND NOT EMPTYOK THEN
  SUSPEND_EMPTY := TRUE;
  PTSILO^.Set_Out(FALSE);
  Suspend := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Suspend : BOOL
(* suspend the running service and make its field outputs safe *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Reset" ObjectId="0c4fcdc1-1398-5f3e-ba89-21220b83a6da">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">return a suspended service to idle</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Reset := FALSE;
IF SERVICE = 2 AND (SUSPENDED OR SUSPEND_INIT) THEN
  RESET_INIT := TRUE;
  Reset := TRUE;
ELSIF SERVICE = 1 AND (SUSPENDED OR SUSPEND_EMPTY) THEN
  RESET_EMPTY := TRUE;
  Reset := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Reset : BOOL
(* return a suspended service to idle *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/sfcsettings" handleUnknown="implementation">
            <SFCSettings>
              <LibTitle>IecSfc</LibTitle>
              <LibCompany>System</LibCompany>
              <LibVersion>4.1.0.0</LibVersion>
              <LibNamespace>IecSfc</LibNamespace>
              <CalcActiveTransOnly>false</CalcActiveTransOnly>
              <UseDefaults>false</UseDefaults>
              <Flags>
                <EnableLimit Declare="true" Use="false" />
                <Init Declare="true" Use="false" />
                <Reset Declare="true" Use="false" />
                <QuitError Declare="true" Use="false" />
                <Pause Declare="true" Use="false" />
                <Error Declare="true" Use="false" />
                <Trans Declare="true" Use="false" />
                <ErrorStep Declare="true" Use="false" />
                <ErrorPOU Declare="true" Use="false" />
                <CurrentStep Declare="true" Use="false" />
                <Tip Declare="true" Use="false" />
                <TipMode Declare="true" Use="false" />
                <MaxFlags Declare="true" Use="false" />
                <SFCErrorAnalyzation Declare="true" Use="false" />
                <SFCErrorAnalyzationTable Declare="true" Use="false" />
                <CurrentSteps Declare="true" Use="false" />
              </Flags>
            </SFCSettings>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Operation FB that empties a silo. *)
FUNCTION_BLOCK EMPTYING IMPLEMENTS SUSPEND_AND_RESET
VAR_INPUT
    PTSILO : POINTER TO SILO; (* the silo to empty *)
    INIT : BOOL; (* initialisation event *)
    REQ_EMPTY : BOOL; (* request of service EMPTY *)
END_VAR
VAR_OUTPUT
    INITOK : BOOL; (* initialisation completed event *)
    EMPTYOK : BOOL; (* service EMPTY completed *)
    NSERVICES : INT; (* number of running services (0 or 1) *)
    SERVICE : INT; (* running service: 0 idle, 2 INIT, 1 EMPTY *)
END_VAR
VAR
    SUSPEND_INIT : BOOL; (* suspension of INIT requested *)
    RESET_INIT : BOOL; (* reset of INIT requested *)
    SUSPEND_EMPTY : BOOL; (* suspension of EMPTY requested *)
    RESET_EMPTY : BOOL; (* reset of EMPTY requested *)
    SUSPENDED : BOOL; (* the running service is suspended *)
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>7987db38-0bed-5cd9-aa31-91e8bfc5373d</ObjectId>
          </data>
        </addData>
      </pou>
      <pou name="FILLING" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="PTSILO">
              <type>
                <pointer>
                  <baseType>
                    <derived name="SILO" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the silo to fill</xhtml>
              </documentation>
            </variable>
            <variable name="INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation event</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_FILL">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of service FILL</xhtml>
              </documentation>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="INITOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation completed event</xhtml>
              </documentation>
            </variable>
            <variable name="FILLOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> service FILL completed</xhtml>
              </documentation>
            </variable>
            <variable name="NSERVICES">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> number of running services (0 or 1)</xhtml>
              </documentation>
            </variable>
            <variable name="SERVICE">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> running service: 0 idle, 2 INIT, 1 FILL</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="SUSPEND_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPEND_FILL">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of FILL requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_FILL">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of FILL requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPENDED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the running service is suspended</xhtml>
              </documentation>
            </variable>
          </localVars>
          <addData>
            <data name="http://www.3s-software.com/plcopenxml/pouinheritance" handleUnknown="implementation">
              <Inheritance>
                <Implements>SUSPEND_AND_RESET</Implements>
              </Inheritance>
            </data>
          </addData>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Operation FB that fills a silo.</xhtml>
          </documentation>
        </interface>
        <actions>
          <action name="A_IDLE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF IDLE.X THEN
  (* no service runs: end the completion pulses, drop stale suspend/reset requests *)
  INITOK := FALSE;
  FILLOK := FALSE;
  SUSPENDED := FALSE;
  SUSPEND_INIT := FALSE;
  RESET_INIT := FALSE;
  SUSPEND_FILL := FALSE;
  RESET_FILL := FALSE;
  (* the branch the divergence takes in this call (left to right) *)
  IF INIT THEN
    SERVICE := 2;
    NSERVICES := 1;
  ELSIF REQ_FILL THEN
    SERVICE := 1;
    NSERVICES := 1;
  ELSE
    SERVICE := 0;
    NSERVICES := 0;
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>a80c8f1b-36dd-5a62-ad57-68282fa19523</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_CLOSE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_CLOSE.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  IF NOT SUSPEND_INIT THEN
    RESET_INIT := FALSE;
    PTSILO^.Set_In(FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>25dd7a45-6aa4-5948-850c-485f29e5a5ca</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_SUSPENDED.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_INIT := FALSE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>34af7c67-0057-50db-86f2-b1253d691a60</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_DONE.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  INITOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>a86f7201-34f4-57dd-8d0b-aaf2f7df64f7</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_FILL_OPEN">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF FILL_OPEN.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_FILL THEN
    RESET_FILL := FALSE;
    PTSILO^.Set_In(TRUE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>79477faf-a720-5e28-9def-7f2b9697ec10</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_FILL_CLOSE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF FILL_CLOSE.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_FILL THEN
    RESET_FILL := FALSE;
    PTSILO^.Set_In(FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>c3a89f27-7fac-51e3-b5be-fef1de8597ff</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_FILL_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF FILL_SUSPENDED.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_FILL := FALSE;
  PTSILO^.Set_In(FALSE);
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>db82f1cc-900b-514f-b189-66c2ba92f9cb</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_FILL_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF FILL_DONE.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  FILLOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>0621d93d-3b26-5a1b-98b4-a5ea2b2608f2</ObjectId>
              </data>
            </addData>
          </action>
        </actions>
        <body>
          <SFC>
            <step localId="0" initialStep="true" name="IDLE">
              <position x="0" y="0" />
              <connectionPointIn />
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">TRUE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="2">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <action localId="1" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_IDLE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_IDLE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="3">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch3</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="4">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>INIT</expression>
            </inVariable>
            <transition localId="5">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="4" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="6" name="INIT_CLOSE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="5" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_CLOSE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="8">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <action localId="7" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_CLOSE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_CLOSE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="9">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch9</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="10">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_INIT</expression>
            </inVariable>
            <transition localId="11">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="10" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="12" name="INIT_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="11" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="14">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" />
              </connectionPointIn>
              <action localId="13" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="15">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_INIT</expression>
            </inVariable>
            <transition localId="16">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="15" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="17" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="16" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="18">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="19">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="18" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="20" name="INIT_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="19" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="22">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" />
              </connectionPointIn>
              <action localId="21" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="23">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="24">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="23" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="25" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="24" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="26">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>REQ_FILL</expression>
            </inVariable>
            <transition localId="27">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="26" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">REQ_FILL</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="28" name="FILL_OPEN">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="27" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">FILL_OPEN</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="30">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <action localId="29" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_FILL_OPEN" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_FILL_OPEN</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="31">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch31</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="32">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_FILL</expression>
            </inVariable>
            <transition localId="33">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="32" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_FILL</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="34" name="FILL_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="33" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">FILL_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="36">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" />
              </connectionPointIn>
              <action localId="35" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_FILL_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_FILL_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="37">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_FILL</expression>
            </inVariable>
            <transition localId="38">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="37" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_FILL</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="39" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="38" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="40">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>PTSILO^.FULL_LEVEL</expression>
            </inVariable>
            <transition localId="41">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="40" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">PTSILO^.FULL_LEVEL</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="42" name="FILL_CLOSE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="41" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">FILL_CLOSE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="44">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <action localId="43" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_FILL_CLOSE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_FILL_CLOSE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="45">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch45</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="46">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_FILL</expression>
            </inVariable>
            <transition localId="47">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="46" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_FILL</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="48" targetName="FILL_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="47" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">FILL_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="49">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="50">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="49" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="51" name="FILL_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="50" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">FILL_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="53">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" />
              </connectionPointIn>
              <action localId="52" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_FILL_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_FILL_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="54">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="55">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="54" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="56" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="55" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
          </SFC>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Suspend" ObjectId="3978d103-d65c-5988-90de-20a3edefb66a">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">suspend the running service and make its field outputs safe</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Suspend := FALSE;
IF SERVICE = 2 AND NOT SUSPENDED AND NOT SUSPEND_INIT AND NOT INITOK THEN
  SUSPEND_INIT := TRUE;
  Suspend := TRUE;
ELSIF SERVICE = 1 AND NOT SUSPENDED AND NOT SUSPEND_FILL AND NOT FILLOK THEN
  SUSPEND_FILL := TRUE;
  PTSILO^.Set_In(FALSE);
  Suspend := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Suspend : BOOL
(* suspend the running service and make its field outputs safe *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Reset" ObjectId="6fb47175-13b1-5bdd-8169-dc3ea8b70715">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">return a suspended service to idle</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Reset := FALSE;
IF SERVICE = 2 AND (SUSPENDED OR SUSPEND_INIT) THEN
  RESET_INIT := TRUE;
  Reset := TRUE;
ELSIF SERVICE = 1 AND (SUSPENDED OR SUSPEND_FILL) THEN
  RESET_FILL := TRUE;
  Reset := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Reset : BOOL
(* return a suspended service to idle *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/sfcsettings" handleUnknown="implementation">
            <SFCSettings>
              <LibTitle>IecSfc</LibTitle>
              <LibCompany>System</LibCompany>
              <LibVersion>4.1.0.0</LibVersion>
              <LibNamespace>IecSfc</LibNamespace>
              <CalcActiveTransOnly>false</CalcActiveTransOnly>
              <UseDefaults>false</UseDefaults>
              <Flags>
                <EnableLimit Declare="true" Use="false" />
                <Init Declare="true" Use="false" />
                <Reset Declare="true" Use="false" />
                <QuitError Declare="true" Use="false" />
                <Pause Declare="true" Use="false" />
                <Error Declare="true" Use="false" />
                <Trans Declare="true" Use="false" />
                <ErrorStep Declare="true" Use="false" />
                <ErrorPOU Declare="true" Use="false" />
                <CurrentStep Declare="true" Use="false" />
                <Tip Declare="true" Use="false" />
                <TipMode Declare="true" Use="false" />
                <MaxFlags Declare="true" Use="false" />
                <SFCErrorAnalyzation Declare="true" Use="false" />
                <SFCErrorAnalyzationTable Declare="true" Use="false" />
                <CurrentSteps Declare="true" Use="false" />
              </Flags>
            </SFCSettings>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Operation FB that fills a silo. *)
FUNCTION_BLOCK FILLING IMPLEMENTS SUSPEND_AND_RESET
VAR_INPUT
    PTSILO : POINTER TO SILO; (* the silo to fill *)
    INIT : BOOL; (* initialisation event *)
    REQ_FILL : BOOL; (* request of service FILL *)
END_VAR
VAR_OUTPUT
    INITOK : BOOL; (* initialisation completed event *)
    FILLOK : BOOL; (* service FILL completed *)
    NSERVICES : INT; (* number of running services (0 or 1) *)
    SERVICE : INT; (* running service: 0 idle, 2 INIT, 1 FILL *)
END_VAR
VAR
    SUSPEND_INIT : BOOL; (* suspension of INIT requested *)
    RESET_INIT : BOOL; (* reset of INIT requested *)
    SUSPEND_FILL : BOOL; (* suspension of FILL requested *)
    RESET_FILL : BOOL; (* reset of FILL requested *)
    SUSPENDED : BOOL; (* the running service is suspended *)
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>3648e70a-e6cd-5257-83cf-df0bd023d4b2</ObjectId>
          </data>
        </addData>
      </pou>
      <pou name="SILO_WITH_MIXER_AND_HEATER" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="THERMOMETER">
              <type>
                <REAL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> temperature sensor in degrees Fahrenheit</xhtml>
              </documentation>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="MIX">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> mixer motor</xhtml>
              </documentation>
            </variable>
            <variable name="RES">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> heater resistance</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <addData>
            <data name="http://www.3s-software.com/plcopenxml/pouinheritance" handleUnknown="implementation">
              <Inheritance>
                <Extends>SILO</Extends>
              </Inheritance>
            </data>
          </addData>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Device FB of a silo with mixer and heater.</xhtml>
          </documentation>
        </interface>
        <body>
          <ST>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">SUPER^();
NSERVICES := NSERVICES + BOOL_TO_INT(MIX) + BOOL_TO_INT(RES);</xhtml>
          </ST>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Set_Init" ObjectId="a8281755-cafe-5d40-8b7c-4de9d5d850ea">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Close every valve, stop the mixer and the heater.</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">SUPER^.Set_Init();
MIX := FALSE;
RES := FALSE;
Set_Init := TRUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Set_Init : BOOL
(* Close every valve, stop the mixer and the heater. *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Set_Mixer" ObjectId="28ff5768-da8c-59fe-9253-b3c7654d6081">
              <interface>
                <inputVars>
                  <variable name="VALUE">
                    <type>
                      <BOOL />
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Start (TRUE) or stop (FALSE) the mixer.</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">MIX := VALUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Set_Mixer
(* Start (TRUE) or stop (FALSE) the mixer. *)
VAR_INPUT
    VALUE : BOOL;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Set_Res" ObjectId="827f3106-57ad-5720-a900-08737a66a017">
              <interface>
                <inputVars>
                  <variable name="VALUE">
                    <type>
                      <BOOL />
                    </type>
                  </variable>
                </inputVars>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Switch the heater on (TRUE) or off (FALSE).</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">RES := VALUE;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Set_Res
(* Switch the heater on (TRUE) or off (FALSE). *)
VAR_INPUT
    VALUE : BOOL;
END_VAR</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/property" handleUnknown="implementation">
            <Property name="TEMPERATURE" ObjectId="4b3d3ca3-fbf4-5a88-92d6-a21b5b7e15ac">
              <interface>
                <returnType>
                  <REAL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
              </interface>
              <GetAccessor>
                <interface />
                <body>
                  <ST>
                    <xhtml xmlns="http://www.w3.org/1999/xhtml">TEMPERATURE := (THERMOMETER - 32.0) / 1.8;</xhtml>
                  </ST>
                </body>
                <InterfaceAsPlainText>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml" />
                </InterfaceAsPlainText>
                <addData />
              </GetAccessor>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">PROPERTY TEMPERATURE : REAL</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Property>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Device FB of a silo with mixer and heater. *)
FUNCTION_BLOCK SILO_WITH_MIXER_AND_HEATER EXTENDS SILO
VAR_INPUT
    THERMOMETER : REAL; (* temperature sensor in degrees Fahrenheit *)
END_VAR
VAR_OUTPUT
    MIX : BOOL; (* mixer motor *)
    RES : BOOL; (* heater resistance *)
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>3aab44d2-5aee-52d2-b450-31f53302d963</ObjectId>
          </data>
        </addData>
      </pou>
      <pou name="HEATING" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="PTSILO">
              <type>
                <pointer>
                  <baseType>
                    <derived name="SILO_WITH_MIXER_AND_HEATER" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the silo to heat</xhtml>
              </documentation>
            </variable>
            <variable name="INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation event</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_HEAT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of service HEAT</xhtml>
              </documentation>
            </variable>
            <variable name="T_HEAT">
              <type>
                <REAL />
              </type>
              <initialValue>
                <simpleValue value="60.0" />
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> temperature set point in degrees Celsius</xhtml>
              </documentation>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="INITOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation completed event</xhtml>
              </documentation>
            </variable>
            <variable name="HEATOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> service HEAT completed</xhtml>
              </documentation>
            </variable>
            <variable name="NSERVICES">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> number of running services (0 or 1)</xhtml>
              </documentation>
            </variable>
            <variable name="SERVICE">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> running service: 0 idle, 2 INIT, 1 HEAT</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="SUSPEND_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPEND_HEAT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of HEAT requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_HEAT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of HEAT requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPENDED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the running service is suspended</xhtml>
              </documentation>
            </variable>
          </localVars>
          <addData>
            <data name="http://www.3s-software.com/plcopenxml/pouinheritance" handleUnknown="implementation">
              <Inheritance>
                <Implements>SUSPEND_AND_RESET</Implements>
              </Inheritance>
            </data>
          </addData>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Operation FB that heats the liquid of a silo to T_HEAT.</xhtml>
          </documentation>
        </interface>
        <actions>
          <action name="A_IDLE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF IDLE.X THEN
  (* no service runs: end the completion pulses, drop stale suspend/reset requests *)
  INITOK := FALSE;
  HEATOK := FALSE;
  SUSPENDED := FALSE;
  SUSPEND_INIT := FALSE;
  RESET_INIT := FALSE;
  SUSPEND_HEAT := FALSE;
  RESET_HEAT := FALSE;
  (* the branch the divergence takes in this call (left to right) *)
  IF INIT THEN
    SERVICE := 2;
    NSERVICES := 1;
  ELSIF REQ_HEAT THEN
    SERVICE := 1;
    NSERVICES := 1;
  ELSE
    SERVICE := 0;
    NSERVICES := 0;
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>f7452d0c-96d3-5169-b16c-23991efc1f91</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_OFF">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_OFF.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  IF NOT SUSPEND_INIT THEN
    RESET_INIT := FALSE;
    PTSILO^.Set_Res(FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>f9c8626e-8f3d-5bd8-ad29-5c4f781f1f2b</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_SUSPENDED.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_INIT := FALSE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>c1edfb43-d4ac-51f4-8c83-1ee21510249e</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_DONE.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  INITOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>cbcd1a50-11f4-5cd7-a6b7-46106078448a</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_HEAT_ON">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF HEAT_ON.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_HEAT THEN
    RESET_HEAT := FALSE;
    PTSILO^.Set_Res(TRUE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>5674d6fd-f37f-525a-a568-753599d40b6e</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_HEAT_OFF">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF HEAT_OFF.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_HEAT THEN
    RESET_HEAT := FALSE;
    PTSILO^.Set_Res(FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>d1ea2f7b-7896-5cb5-b51f-5b9fb944e030</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_HEAT_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF HEAT_SUSPENDED.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_HEAT := FALSE;
  PTSILO^.Set_Res(FALSE);
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>c40efb49-c5fe-52d7-9dfb-686812889cbe</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_HEAT_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF HEAT_DONE.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  HEATOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>061b3eb3-38c8-551c-b97e-5cbe54b4101e</ObjectId>
              </data>
            </addData>
          </action>
        </actions>
        <body>
          <SFC>
            <step localId="0" initialStep="true" name="IDLE">
              <position x="0" y="0" />
              <connectionPointIn />
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">TRUE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="2">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <action localId="1" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_IDLE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_IDLE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="3">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch3</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="4">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>INIT</expression>
            </inVariable>
            <transition localId="5">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="4" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="6" name="INIT_OFF">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="5" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_OFF</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="8">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <action localId="7" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_OFF" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_OFF</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="9">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch9</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="10">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_INIT</expression>
            </inVariable>
            <transition localId="11">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="10" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="12" name="INIT_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="11" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="14">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" />
              </connectionPointIn>
              <action localId="13" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="15">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_INIT</expression>
            </inVariable>
            <transition localId="16">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="15" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="17" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="16" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="18">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="19">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="18" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="20" name="INIT_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="19" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="22">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" />
              </connectionPointIn>
              <action localId="21" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="23">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="24">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="23" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="25" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="24" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="26">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>REQ_HEAT</expression>
            </inVariable>
            <transition localId="27">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="26" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">REQ_HEAT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="28" name="HEAT_ON">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="27" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">HEAT_ON</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="30">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <action localId="29" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_HEAT_ON" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_HEAT_ON</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="31">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch31</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="32">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_HEAT</expression>
            </inVariable>
            <transition localId="33">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="32" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_HEAT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="34" name="HEAT_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="33" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">HEAT_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="36">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" />
              </connectionPointIn>
              <action localId="35" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_HEAT_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_HEAT_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="37">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_HEAT</expression>
            </inVariable>
            <transition localId="38">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="37" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_HEAT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="39" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="38" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="40">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>PTSILO^.TEMPERATURE &gt;= T_HEAT</expression>
            </inVariable>
            <transition localId="41">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="40" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">PTSILO^.TEMPERATURE &gt;= T_HEAT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="42" name="HEAT_OFF">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="41" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">HEAT_OFF</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="44">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <action localId="43" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_HEAT_OFF" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_HEAT_OFF</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="45">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch45</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="46">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_HEAT</expression>
            </inVariable>
            <transition localId="47">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="46" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_HEAT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="48" targetName="HEAT_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="47" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">HEAT_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="49">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="50">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="49" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="51" name="HEAT_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="50" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">HEAT_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="53">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" />
              </connectionPointIn>
              <action localId="52" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_HEAT_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_HEAT_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="54">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="55">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="54" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="56" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="55" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
          </SFC>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Suspend" ObjectId="956d4be1-14d6-5d24-becd-5d74a4ca35d7">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">suspend the running service and make its field outputs safe</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Suspend := FALSE;
IF SERVICE = 2 AND NOT SUSPENDED AND NOT SUSPEND_INIT AND NOT INITOK THEN
  SUSPEND_INIT := TRUE;
  Suspend := TRUE;
ELSIF SERVICE = 1 AND NOT SUSPENDED AND NOT SUSPEND_HEAT AND NOT HEATOK THEN
  SUSPEND_HEAT := TRUE;
  PTSILO^.Set_Res(FALSE);
  Suspend := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Suspend : BOOL
(* suspend the running service and make its field outputs safe *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Reset" ObjectId="f9805a2d-44a0-5706-ab61-bf05f41eb5a6">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">return a suspended service to idle</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Reset := FALSE;
IF SERVICE = 2 AND (SUSPENDED OR SUSPEND_INIT) THEN
  RESET_INIT := TRUE;
  Reset := TRUE;
ELSIF SERVICE = 1 AND (SUSPENDED OR SUSPEND_HEAT) THEN
  RESET_HEAT := TRUE;
  Reset := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Reset : BOOL
(* return a suspended service to idle *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/sfcsettings" handleUnknown="implementation">
            <SFCSettings>
              <LibTitle>IecSfc</LibTitle>
              <LibCompany>System</LibCompany>
              <LibVersion>4.1.0.0</LibVersion>
              <LibNamespace>IecSfc</LibNamespace>
              <CalcActiveTransOnly>false</CalcActiveTransOnly>
              <UseDefaults>false</UseDefaults>
              <Flags>
                <EnableLimit Declare="true" Use="false" />
                <Init Declare="true" Use="false" />
                <Reset Declare="true" Use="false" />
                <QuitError Declare="true" Use="false" />
                <Pause Declare="true" Use="false" />
                <Error Declare="true" Use="false" />
                <Trans Declare="true" Use="false" />
                <ErrorStep Declare="true" Use="false" />
                <ErrorPOU Declare="true" Use="false" />
                <CurrentStep Declare="true" Use="false" />
                <Tip Declare="true" Use="false" />
                <TipMode Declare="true" Use="false" />
                <MaxFlags Declare="true" Use="false" />
                <SFCErrorAnalyzation Declare="true" Use="false" />
                <SFCErrorAnalyzationTable Declare="true" Use="false" />
                <CurrentSteps Declare="true" Use="false" />
              </Flags>
            </SFCSettings>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Operation FB that heats the liquid of a silo to T_HEAT. *)
FUNCTION_BLOCK HEATING IMPLEMENTS SUSPEND_AND_RESET
VAR_INPUT
    PTSILO : POINTER TO SILO_WITH_MIXER_AND_HEATER; (* the silo to heat *)
    INIT : BOOL; (* initialisation event *)
    REQ_HEAT : BOOL; (* request of service HEAT *)
    T_HEAT : REAL := 60.0; (* temperature set point in degrees Celsius *)
END_VAR
VAR_OUTPUT
    INITOK : BOOL; (* initialisation completed event *)
    HEATOK : BOOL; (* service HEAT completed *)
    NSERVICES : INT; (* number of running services (0 or 1) *)
    SERVICE : INT; (* running service: 0 idle, 2 INIT, 1 HEAT *)
END_VAR
VAR
    SUSPEND_INIT : BOOL; (* suspension of INIT requested *)
    RESET_INIT : BOOL; (* reset of INIT requested *)
    SUSPEND_HEAT : BOOL; (* suspension of HEAT requested *)
    RESET_HEAT : BOOL; (* reset of HEAT requested *)
    SUSPENDED : BOOL; (* the running service is suspended *)
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>57638b8e-3075-5e26-93c4-ed1483c95ba5</ObjectId>
          </data>
        </addData>
      </pou>
      <pou name="MIXING" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="PTSILO">
              <type>
                <pointer>
                  <baseType>
                    <derived name="SILO_WITH_MIXER_AND_HEATER" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the silo to mix</xhtml>
              </documentation>
            </variable>
            <variable name="INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation event</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_MIX">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of service MIX</xhtml>
              </documentation>
            </variable>
            <variable name="T_MIX">
              <type>
                <TIME />
              </type>
              <initialValue>
                <simpleValue value="T#15s" />
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> mixing time</xhtml>
              </documentation>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="INITOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> initialisation completed event</xhtml>
              </documentation>
            </variable>
            <variable name="MIXOK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> service MIX completed</xhtml>
              </documentation>
            </variable>
            <variable name="NSERVICES">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> number of running services (0 or 1)</xhtml>
              </documentation>
            </variable>
            <variable name="SERVICE">
              <type>
                <INT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> running service: 0 idle, 2 INIT, 1 MIX</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="MIX_TIMER">
              <type>
                <derived name="TON" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> measures the mixing time</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPEND_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_INIT">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of INIT requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPEND_MIX">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> suspension of MIX requested</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_MIX">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> reset of MIX requested</xhtml>
              </documentation>
            </variable>
            <variable name="SUSPENDED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the running service is suspended</xhtml>
              </documentation>
            </variable>
          </localVars>
          <addData>
            <data name="http://www.3s-software.com/plcopenxml/pouinheritance" handleUnknown="implementation">
              <Inheritance>
                <Implements>SUSPEND_AND_RESET</Implements>
              </Inheritance>
            </data>
          </addData>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Operation FB that mixes the liquid of a silo for T_MIX.</xhtml>
          </documentation>
        </interface>
        <actions>
          <action name="A_IDLE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF IDLE.X THEN
  (* no service runs: end the completion pulses, drop stale suspend/reset requests *)
  INITOK := FALSE;
  MIXOK := FALSE;
  SUSPENDED := FALSE;
  SUSPEND_INIT := FALSE;
  RESET_INIT := FALSE;
  SUSPEND_MIX := FALSE;
  RESET_MIX := FALSE;
  (* the branch the divergence takes in this call (left to right) *)
  IF INIT THEN
    SERVICE := 2;
    NSERVICES := 1;
  ELSIF REQ_MIX THEN
    SERVICE := 1;
    NSERVICES := 1;
  ELSE
    SERVICE := 0;
    NSERVICES := 0;
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>02c84b47-a8c8-5263-921e-c0600ad5aeb4</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_STOP">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_STOP.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  IF NOT SUSPEND_INIT THEN
    RESET_INIT := FALSE;
    PTSILO^.Set_Mixer(FALSE);
    MIX_TIMER(IN := FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>5e084d6a-77ac-5264-aa38-2a13f938c52f</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_SUSPENDED.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_INIT := FALSE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>a87dc976-073f-5ad5-9626-de5e6fca5ca2</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_INIT_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF INIT_DONE.X THEN
  SERVICE := 2;
  NSERVICES := 1;
  INITOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>c428c7e0-6624-5519-8ec0-3799969dc511</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_MIX_RUN">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF MIX_RUN.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_MIX THEN
    RESET_MIX := FALSE;
    PTSILO^.Set_Mixer(TRUE);
    MIX_TIMER(IN := TRUE, PT := T_MIX);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>cf1aee5a-68fa-5449-afda-04082cf68ee7</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_MIX_STOP">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF MIX_STOP.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  IF NOT SUSPEND_MIX THEN
    RESET_MIX := FALSE;
    PTSILO^.Set_Mixer(FALSE);
    MIX_TIMER(IN := FALSE);
  END_IF;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>19fffe36-6d4f-5f1e-93ab-5f34177714c3</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_MIX_SUSPENDED">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF MIX_SUSPENDED.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  SUSPENDED := TRUE;
  SUSPEND_MIX := FALSE;
  PTSILO^.Set_Mixer(FALSE);
  MIX_TIMER(IN := FALSE);
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>20818cc0-708d-5bcf-86b8-89e7ac1e64e0</ObjectId>
              </data>
            </addData>
          </action>
          <action name="A_MIX_DONE">
            <body>
              <ST>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">IF MIX_DONE.X THEN
  SERVICE := 1;
  NSERVICES := 1;
  MIXOK := TRUE;
END_IF;</xhtml>
              </ST>
            </body>
            <addData>
              <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
                <ObjectId>c5fd7225-bd5d-5d45-bfb6-7e314094e2de</ObjectId>
              </data>
            </addData>
          </action>
        </actions>
        <body>
          <SFC>
            <step localId="0" initialStep="true" name="IDLE">
              <position x="0" y="0" />
              <connectionPointIn />
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">TRUE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="2">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <action localId="1" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_IDLE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_IDLE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="3">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="0" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch3</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="4">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>INIT</expression>
            </inVariable>
            <transition localId="5">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="4" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="6" name="INIT_STOP">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="5" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_STOP</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="8">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <action localId="7" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_STOP" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_STOP</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="9">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="6" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch9</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="10">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_INIT</expression>
            </inVariable>
            <transition localId="11">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="10" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="12" name="INIT_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="11" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="14">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" />
              </connectionPointIn>
              <action localId="13" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="15">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_INIT</expression>
            </inVariable>
            <transition localId="16">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="12" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="15" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_INIT</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="17" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="16" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="18">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="19">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="9" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="18" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="20" name="INIT_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="19" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">INIT_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="22">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" />
              </connectionPointIn>
              <action localId="21" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_INIT_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_INIT_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="23">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="24">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="20" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="23" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="25" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="24" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="26">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>REQ_MIX</expression>
            </inVariable>
            <transition localId="27">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="3" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="26" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">REQ_MIX</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="28" name="MIX_RUN">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="27" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">MIX_RUN</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="30">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <action localId="29" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_MIX_RUN" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_MIX_RUN</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="31">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="28" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch31</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="32">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_MIX</expression>
            </inVariable>
            <transition localId="33">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="32" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_MIX</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="34" name="MIX_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="33" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">MIX_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="36">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" />
              </connectionPointIn>
              <action localId="35" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_MIX_SUSPENDED" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_MIX_SUSPENDED</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="37">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>RESET_MIX</expression>
            </inVariable>
            <transition localId="38">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="34" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="37" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">RESET_MIX</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="39" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="38" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="40">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>MIX_TIMER.Q OR PTSILO^.END_EMPTY</expression>
            </inVariable>
            <transition localId="41">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="31" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="40" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">MIX_TIMER.Q OR PTSILO^.END_EMPTY</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="42" name="MIX_STOP">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="41" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">MIX_STOP</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="44">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <action localId="43" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_MIX_STOP" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_MIX_STOP</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <selectionDivergence localId="45">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="42" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOut formalParameter="sfc" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">Branch45</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="23bdaa98-72ec-41f7-817b-9dede5697086">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </selectionDivergence>
            <inVariable localId="46">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>SUSPEND_MIX</expression>
            </inVariable>
            <transition localId="47">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="46" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">SUSPEND_MIX</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="48" targetName="MIX_SUSPENDED">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="47" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">MIX_SUSPENDED</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
            <inVariable localId="49">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="50">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="45" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="49" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <step localId="51" name="MIX_DONE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="50" />
              </connectionPointIn>
              <connectionPointOut formalParameter="sfc" />
              <connectionPointOutAction formalParameter="x" />
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">MIX_DONE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="6844a48e-46c2-4cc8-a185-a478f3b99cc0">FALSE</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </step>
            <actionBlock localId="53">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" />
              </connectionPointIn>
              <action localId="52" qualifier="N" duration="" indicator="">
                <relPosition x="0" y="0" />
                <reference name="A_MIX_DONE" />
                <connectionPointOut />
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                    <attributes xmlns="">
                      <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">A_MIX_DONE</attribute>
                      <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                      <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                      <attribute guid="e174fc0d-80b0-4a9e-a530-ca239c249a50">N</attribute>
                    </attributes>
                  </data>
                </addData>
              </action>
            </actionBlock>
            <inVariable localId="54">
              <position x="0" y="0" />
              <connectionPointOut />
              <expression>TRUE</expression>
            </inVariable>
            <transition localId="55">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="51" formalParameter="sfc" />
              </connectionPointIn>
              <condition>
                <connectionPointIn>
                  <connection refLocalId="54" />
                </connectionPointIn>
              </condition>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">TRUE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                    <attribute guid="bc882c11-1e91-4dd8-a6b8-2075724ed18b">0</attribute>
                    <attribute guid="62e1754b-7629-4e63-9cec-10ae0c536f1f">FALSE</attribute>
                    <attribute guid="8294df19-5962-4dee-a874-1051dabb0e3e">0</attribute>
                  </attributes>
                </data>
              </addData>
            </transition>
            <jumpStep localId="56" targetName="IDLE">
              <position x="0" y="0" />
              <connectionPointIn>
                <connection refLocalId="55" />
              </connectionPointIn>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/sfc/element" handleUnknown="implementation">
                  <attributes xmlns="">
                    <attribute guid="38391c6d-6d4a-42f8-8ee7-9f45e5adafa8">IDLE</attribute>
                    <attribute guid="01580b27-6378-448b-8ecb-0e4b795b58d6">FALSE</attribute>
                  </attributes>
                </data>
              </addData>
            </jumpStep>
          </SFC>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Suspend" ObjectId="4fae5e5a-fdf0-5f3b-807a-16d1212f9bc5">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">suspend the running service and make its field outputs safe</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Suspend := FALSE;
IF SERVICE = 2 AND NOT SUSPENDED AND NOT SUSPEND_INIT AND NOT INITOK THEN
  SUSPEND_INIT := TRUE;
  Suspend := TRUE;
ELSIF SERVICE = 1 AND NOT SUSPENDED AND NOT SUSPEND_MIX AND NOT MIXOK THEN
  SUSPEND_MIX := TRUE;
  PTSILO^.Set_Mixer(FALSE);
  MIX_TIMER(IN := FALSE);
  Suspend := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Suspend : BOOL
(* suspend the running service and make its field outputs safe *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/method" handleUnknown="implementation">
            <Method name="Reset" ObjectId="cc1c99a8-0457-5e0b-9612-71ba1face403">
              <interface>
                <returnType>
                  <BOOL />
                </returnType>
                <addData>
                  <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                    <AccessModifiers />
                  </data>
                </addData>
                <documentation>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">return a suspended service to idle</xhtml>
                </documentation>
              </interface>
              <body>
                <ST>
                  <xhtml xmlns="http://www.w3.org/1999/xhtml">Reset := FALSE;
IF SERVICE = 2 AND (SUSPENDED OR SUSPEND_INIT) THEN
  RESET_INIT := TRUE;
  Reset := TRUE;
ELSIF SERVICE = 1 AND (SUSPENDED OR SUSPEND_MIX) THEN
  RESET_MIX := TRUE;
  Reset := TRUE;
END_IF;</xhtml>
                </ST>
              </body>
              <InterfaceAsPlainText>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Reset : BOOL
(* return a suspended service to idle *)</xhtml>
              </InterfaceAsPlainText>
              <addData />
            </Method>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/sfcsettings" handleUnknown="implementation">
            <SFCSettings>
              <LibTitle>IecSfc</LibTitle>
              <LibCompany>System</LibCompany>
              <LibVersion>4.1.0.0</LibVersion>
              <LibNamespace>IecSfc</LibNamespace>
              <CalcActiveTransOnly>false</CalcActiveTransOnly>
              <UseDefaults>false</UseDefaults>
              <Flags>
                <EnableLimit Declare="true" Use="false" />
                <Init Declare="true" Use="false" />
                <Reset Declare="true" Use="false" />
                <QuitError Declare="true" Use="false" />
                <Pause Declare="true" Use="false" />
                <Error Declare="true" Use="false" />
                <Trans Declare="true" Use="false" />
                <ErrorStep Declare="true" Use="false" />
                <ErrorPOU Declare="true" Use="false" />
                <CurrentStep Declare="true" Use="false" />
                <Tip Declare="true" Use="false" />
                <TipMode Declare="true" Use="false" />
                <MaxFlags Declare="true" Use="false" />
                <SFCErrorAnalyzation Declare="true" Use="false" />
                <SFCErrorAnalyzationTable Declare="true" Use="false" />
                <CurrentSteps Declare="true" Use="false" />
              </Flags>
            </SFCSettings>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Operation FB that mixes the liquid of a silo for T_MIX. *)
FUNCTION_BLOCK MIXING IMPLEMENTS SUSPEND_AND_RESET
VAR_INPUT
    PTSILO : POINTER TO SILO_WITH_MIXER_AND_HEATER; (* the silo to mix *)
    INIT : BOOL; (* initialisation event *)
    REQ_MIX : BOOL; (* request of service MIX *)
    T_MIX : TIME := T#15s; (* mixing time *)
END_VAR
VAR_OUTPUT
    INITOK : BOOL; (* initialisation completed event *)
    MIXOK : BOOL; (* service MIX completed *)
    NSERVICES : INT; (* number of running services (0 or 1) *)
    SERVICE : INT; (* running service: 0 idle, 2 INIT, 1 MIX *)
END_VAR
VAR
    MIX_TIMER : TON; (* measures the mixing time *)
    SUSPEND_INIT : BOOL; (* suspension of INIT requested *)
    RESET_INIT : BOOL; (* reset of INIT requested *)
    SUSPEND_MIX : BOOL; (* suspension of MIX requested *)
    RESET_MIX : BOOL; (* reset of MIX requested *)
    SUSPENDED : BOOL; (* the running service is suspended *)
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>628de2cb-b65c-5186-a6e2-1c18fa590c7e</ObjectId>
          </data>
        </addData>
      </pou>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> FALSE: no request fires (TRUE when not connected)</xhtml>
              </documentation>
            </variable>
            <variable name="RESET">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> rising edge: the coordination starts again from the initial marking</xhtml>
              </documentation>
            </variable>
            <variable name="ACK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> rising edge: clears the latched faults</xhtml>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the marking, one member per place</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <outputVars>
            <variable name="FaultsLatched">
              <type>
                <derived name="SILOS_FAULTS" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> TRUE from a fault until a rising edge of ACK</xhtml>
              </documentation>
            </variable>
            <variable name="FAULT_ACTIVE">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> some fault is latched</xhtml>
              </documentation>
            </variable>
            <variable name="FAULT_COUNT">
              <type>
                <UDINT />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> faults since the last cold start or RESET</xhtml>
              </documentation>
            </variable>
            <variable name="Faults">
              <type>
                <derived name="SILOS_FAULTS" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> TRUE for one scan: a rising event found its transition disabled</xhtml>
              </documentation>
            </variable>
            <variable name="RESET_REFUSED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> TRUE for one scan: RESET came while a service ran</xhtml>
              </documentation>
            </variable>
            <variable name="OVERFLOW">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> latched: a firing was refused, a marking would overflow</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <localVars>
            <variable name="REQ_FIL1">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_FIL1</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_POUR_S1_S4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_POUR_S1_S4</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_HEA4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_HEA4</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_MIX4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_MIX4</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_EMP4">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_EMP4</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_FIL2">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_FIL2</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_HEA2">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_HEA2</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_POUR_S2_S3">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_POUR_S2_S3</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_MIX3">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_MIX3</xhtml>
              </documentation>
            </variable>
            <variable name="REQ_EMP3">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of REQ_EMP3</xhtml>
              </documentation>
            </variable>
            <variable name="PN_STARTED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> FALSE in the first scan after a start (not retained)</xhtml>
              </documentation>
            </variable>
            <variable name="PN_PULSED">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> a one-scan output is TRUE: end it in the next scan</xhtml>
              </documentation>
            </variable>
            <variable name="PN_MEM_RESET">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> value of RESET in the previous scan</xhtml>
              </documentation>
            </variable>
            <variable name="PN_MEM_ACK">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> value of ACK in the previous scan</xhtml>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> value of ENABLE in the previous scan</xhtml>
              </documentation>
            </variable>
            <variable name="PN_M0">
              <type>
                <derived name="SILOS_MARKING" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the initial marking (its members' initial values): what RESET restores</xhtml>
              </documentation>
            </variable>
            <variable name="PN_PLACES">
              <type>
                <array>
                  <dimension lower="1" upper="26" />
                  <baseType>
                    <derived name="PN_PLACE" />
                  </baseType>
                </array>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the places; Marking shows their markings by name</xhtml>
              </documentation>
            </variable>
            <variable name="PN_TRANSITIONS">
              <type>
                <array>
                  <dimension lower="1" upper="22" />
                  <baseType>
                    <derived name="PN_TRANSITION" />
                  </baseType>
                </array>
              </type>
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
            <variable name="PN_LINKED_AT">
              <type>
                <pointer>
                  <baseType>
                    <derived name="PN_TRANSITION" />
                  </baseType>
                </pointer>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> where PN_TRANSITIONS was when the lists were built</xhtml>
              </documentation>
            </variable>
            <variable name="PN_ARCS">
              <type>
                <array>
                  <dimension lower="1" upper="84" />
                  <baseType>
                    <derived name="PN_ARC" />
                  </baseType>
                </array>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> arc list nodes</xhtml>
              </documentation>
            </variable>
            <variable name="PN_LINKS">
              <type>
                <array>
                  <dimension lower="1" upper="16" />
                  <baseType>
                    <derived name="PN_LINK" />
                  </baseType>
                </array>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> consumer list nodes</xhtml>
              </documentation>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> value of each watched input in the previous scan</xhtml>
              </documentation>
            </variable>
            <variable name="PN_NO_FAULTS">
              <type>
                <derived name="SILOS_FAULTS" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> all FALSE: ends the pulses of Faults, and clears the latches, in one assignment</xhtml>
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
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S1)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="EMP1">
              <type>
                <derived name="EMPTYING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S1)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="FIL2">
              <type>
                <derived name="FILLING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S2)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="EMP2">
              <type>
                <derived name="EMPTYING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S2)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="HEA2">
              <type>
                <derived name="HEATING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S2)" />
                  </value>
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
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S3)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="EMP3">
              <type>
                <derived name="EMPTYING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S3)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="MIX3">
              <type>
                <derived name="MIXING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S3)" />
                  </value>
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
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S4)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="EMP4">
              <type>
                <derived name="EMPTYING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S4)" />
                  </value>
                </structValue>
              </initialValue>
            </variable>
            <variable name="MIX4">
              <type>
                <derived name="MIXING" />
              </type>
              <initialValue>
                <structValue>
                  <value member="PTSILO">
                    <simpleValue value="ADR(S4)" />
                  </value>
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
                  <value member="PTSILO">
                    <simpleValue value="ADR(S4)" />
                  </value>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> each request pin's value at the FB's last call: TRUE holds its next request back</xhtml>
              </documentation>
            </variable>
          </localVars>
          <localVars constant="true">
            <variable name="PN_T_PHASE">
              <type>
                <array>
                  <dimension lower="1" upper="22" />
                  <baseType>
                    <SINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="10"><simpleValue value="3" /></value>
                  <value repetitionValue="12"><simpleValue value="1" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> 1 uncontrollable, 2 timed, 3 controllable</xhtml>
              </documentation>
            </variable>
            <variable name="PN_T_GROUP">
              <type>
                <array>
                  <dimension lower="1" upper="22" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="22"><simpleValue value="1" /></value>
                </arrayValue>
              </initialValue>
            </variable>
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
            </variable>
            <variable name="PN_ARC_T">
              <type>
                <array>
                  <dimension lower="1" upper="82" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="3"><simpleValue value="1" /></value>
                  <value repetitionValue="6"><simpleValue value="2" /></value>
                  <value repetitionValue="6"><simpleValue value="3" /></value>
                  <value repetitionValue="4"><simpleValue value="4" /></value>
                  <value repetitionValue="3"><simpleValue value="5" /></value>
                  <value repetitionValue="3"><simpleValue value="6" /></value>
                  <value repetitionValue="3"><simpleValue value="7" /></value>
                  <value repetitionValue="6"><simpleValue value="8" /></value>
                  <value repetitionValue="7"><simpleValue value="9" /></value>
                  <value repetitionValue="3"><simpleValue value="10" /></value>
                  <value repetitionValue="3"><simpleValue value="11" /></value>
                  <value repetitionValue="3"><simpleValue value="12" /></value>
                  <value repetitionValue="3"><simpleValue value="13" /></value>
                  <value repetitionValue="3"><simpleValue value="14" /></value>
                  <value repetitionValue="4"><simpleValue value="15" /></value>
                  <value repetitionValue="3"><simpleValue value="16" /></value>
                  <value repetitionValue="3"><simpleValue value="17" /></value>
                  <value repetitionValue="3"><simpleValue value="18" /></value>
                  <value repetitionValue="3"><simpleValue value="19" /></value>
                  <value repetitionValue="3"><simpleValue value="20" /></value>
                  <value repetitionValue="4"><simpleValue value="21" /></value>
                  <value repetitionValue="3"><simpleValue value="22" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_ARC_P">
              <type>
                <array>
                  <dimension lower="1" upper="82" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="2" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="25" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="4" /></value>
                  <value><simpleValue value="5" /></value>
                  <value><simpleValue value="25" /></value>
                  <value><simpleValue value="6" /></value>
                  <value><simpleValue value="7" /></value>
                  <value><simpleValue value="6" /></value>
                  <value><simpleValue value="7" /></value>
                  <value><simpleValue value="8" /></value>
                  <value><simpleValue value="25" /></value>
                  <value repetitionValue="2"><simpleValue value="9" /></value>
                  <value><simpleValue value="10" /></value>
                  <value><simpleValue value="26" /></value>
                  <value repetitionValue="2"><simpleValue value="11" /></value>
                  <value><simpleValue value="12" /></value>
                  <value repetitionValue="2"><simpleValue value="13" /></value>
                  <value><simpleValue value="14" /></value>
                  <value repetitionValue="2"><simpleValue value="15" /></value>
                  <value><simpleValue value="16" /></value>
                  <value><simpleValue value="17" /></value>
                  <value><simpleValue value="25" /></value>
                  <value><simpleValue value="17" /></value>
                  <value><simpleValue value="18" /></value>
                  <value><simpleValue value="19" /></value>
                  <value><simpleValue value="25" /></value>
                  <value><simpleValue value="20" /></value>
                  <value><simpleValue value="21" /></value>
                  <value><simpleValue value="20" /></value>
                  <value><simpleValue value="21" /></value>
                  <value><simpleValue value="22" /></value>
                  <value><simpleValue value="25" /></value>
                  <value><simpleValue value="26" /></value>
                  <value repetitionValue="2"><simpleValue value="23" /></value>
                  <value><simpleValue value="24" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="3" /></value>
                  <value repetitionValue="2"><simpleValue value="5" /></value>
                  <value><simpleValue value="7" /></value>
                  <value repetitionValue="2"><simpleValue value="4" /></value>
                  <value><simpleValue value="6" /></value>
                  <value repetitionValue="2"><simpleValue value="8" /></value>
                  <value><simpleValue value="9" /></value>
                  <value repetitionValue="2"><simpleValue value="10" /></value>
                  <value><simpleValue value="11" /></value>
                  <value><simpleValue value="26" /></value>
                  <value><simpleValue value="12" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="12" /></value>
                  <value repetitionValue="2"><simpleValue value="14" /></value>
                  <value><simpleValue value="15" /></value>
                  <value repetitionValue="2"><simpleValue value="16" /></value>
                  <value><simpleValue value="17" /></value>
                  <value repetitionValue="2"><simpleValue value="19" /></value>
                  <value><simpleValue value="21" /></value>
                  <value repetitionValue="2"><simpleValue value="18" /></value>
                  <value><simpleValue value="20" /></value>
                  <value repetitionValue="2"><simpleValue value="22" /></value>
                  <value><simpleValue value="23" /></value>
                  <value><simpleValue value="26" /></value>
                  <value><simpleValue value="24" /></value>
                  <value><simpleValue value="13" /></value>
                  <value><simpleValue value="24" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_ARC_W">
              <type>
                <array>
                  <dimension lower="1" upper="82" />
                  <baseType>
                    <INT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="3"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="-1" /></value>
                  <value repetitionValue="3"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="3"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="4"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="4"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> enabling: Pre weight; firing: Post - Pre</xhtml>
              </documentation>
            </variable>
            <variable name="PN_ARC_KIND">
              <type>
                <array>
                  <dimension lower="1" upper="82" />
                  <baseType>
                    <SINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value repetitionValue="4"><simpleValue value="2" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value repetitionValue="4"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="3"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value repetitionValue="4"><simpleValue value="2" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value repetitionValue="5"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="3"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="3"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> 1 enabling, 2 firing</xhtml>
              </documentation>
            </variable>
            <variable name="PN_LINK_P">
              <type>
                <array>
                  <dimension lower="1" upper="16" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="6" /></value>
                  <value><simpleValue value="7" /></value>
                  <value><simpleValue value="9" /></value>
                  <value><simpleValue value="11" /></value>
                  <value><simpleValue value="13" /></value>
                  <value><simpleValue value="15" /></value>
                  <value><simpleValue value="17" /></value>
                  <value><simpleValue value="20" /></value>
                  <value><simpleValue value="21" /></value>
                  <value><simpleValue value="23" /></value>
                  <value repetitionValue="2"><simpleValue value="25" /></value>
                  <value repetitionValue="2"><simpleValue value="26" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_LINK_T">
              <type>
                <array>
                  <dimension lower="1" upper="16" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="2" /></value>
                  <value repetitionValue="2"><simpleValue value="3" /></value>
                  <value><simpleValue value="4" /></value>
                  <value><simpleValue value="5" /></value>
                  <value><simpleValue value="6" /></value>
                  <value><simpleValue value="7" /></value>
                  <value><simpleValue value="8" /></value>
                  <value repetitionValue="2"><simpleValue value="9" /></value>
                  <value><simpleValue value="10" /></value>
                  <value><simpleValue value="2" /></value>
                  <value><simpleValue value="8" /></value>
                  <value><simpleValue value="4" /></value>
                  <value><simpleValue value="9" /></value>
                </arrayValue>
              </initialValue>
            </variable>
          </localVars>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Generated by pn2plc 0.1.0 - do not edit, regenerate from the net.
   Net: silos
   Input: net.yaml sha256 2c6c938090d7e15df3c38c42512856a9c407e3269d39faaff7139b15067ed0aa
   Target: codesys; style: oop; alloc: static
   Scan contract: events, uncontrollable phase, timed phase, one-pass controllable phase, FB calls (SEMANTICS.md).
   Call SILOS_COORDINATION once per cycle from exactly one cyclic task, and from nowhere else:
   every call is one scan. Timed transitions run on TON: a delay is accurate to one task cycle.
   Faults: on_fault hold: no request fires while a fault is latched (until ACK).
   Retain markings: a warm start keeps the marking and the bound FB instances.
   RESET: refused while a service runs (RESET_REFUSED).
   Requests: a request pin is FALSE at one FB call at least between two requests (the next request waits a scan), so an FB that detects its rising edge sees each one.</xhtml>
          </documentation>
        </interface>
        <body>
          <ST>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">(* pointer bindings of the FB instances, every scan (an online change may move an instance) *)
FIL1.PTSILO := ADR(S1);
EMP1.PTSILO := ADR(S1);
FIL2.PTSILO := ADR(S2);
EMP2.PTSILO := ADR(S2);
HEA2.PTSILO := ADR(S2);
FIL3.PTSILO := ADR(S3);
EMP3.PTSILO := ADR(S3);
MIX3.PTSILO := ADR(S3);
FIL4.PTSILO := ADR(S4);
EMP4.PTSILO := ADR(S4);
MIX4.PTSILO := ADR(S4);
HEA4.PTSILO := ADR(S4);
(* first scan after a start, and after an online change moved the program's data (its pointers would be stale): link places and transitions from the constant tables; markings are kept *)
IF PN_LINKED_AT &lt;&gt; ADR(PN_TRANSITIONS[1]) THEN
    PN_LINKED_AT := ADR(PN_TRANSITIONS[1]);
    PN_ANY_U := TRUE;
    PN_CG_U[1] := TRUE;
    PN_ANY_C := TRUE;
    PN_CG_C[1] := TRUE;
    FOR PN_K := 1 TO 26 DO
        PN_PLACES[PN_K].clearConsumers();
    END_FOR;
    FOR PN_K := 1 TO 22 DO
        CASE PN_T_PHASE[PN_K] OF
        1: PN_TRANSITIONS[PN_K].clearArcs(GROUP_FLAG := ADR(PN_CG_U[PN_T_GROUP[PN_K]]), PHASE_FLAG := ADR(PN_ANY_U), ARMED := PN_T_ARMED[PN_K]);
        3: PN_TRANSITIONS[PN_K].clearArcs(GROUP_FLAG := ADR(PN_CG_C[PN_T_GROUP[PN_K]]), PHASE_FLAG := ADR(PN_ANY_C), ARMED := PN_T_ARMED[PN_K]);
        END_CASE;
    END_FOR;
    FOR PN_K := 1 TO 82 DO
        IF PN_ARC_KIND[PN_K] = 1 THEN
            PN_TRANSITIONS[PN_ARC_T[PN_K]].addEnablingArc(PARC := ADR(PN_ARCS[PN_K]), PPLACE := ADR(PN_PLACES[PN_ARC_P[PN_K]]), WEIGHT := PN_ARC_W[PN_K], PGATE := 0);
        ELSE
            PN_TRANSITIONS[PN_ARC_T[PN_K]].addFiringArc(PARC := ADR(PN_ARCS[PN_K]), PPLACE := ADR(PN_PLACES[PN_ARC_P[PN_K]]), DELTA := PN_ARC_W[PN_K]);
        END_IF;
    END_FOR;
    (* REQ_MIX4: arc from switchable monitor mon_power, restricts while POWER is TRUE *)
    PN_TRANSITIONS[4].addEnablingArc(PARC := ADR(PN_ARCS[83]), PPLACE := ADR(PN_PLACES[26]), WEIGHT := 1, PGATE := ADR(POWER));
    (* REQ_MIX3: arc from switchable monitor mon_power, restricts while POWER is TRUE *)
    PN_TRANSITIONS[9].addEnablingArc(PARC := ADR(PN_ARCS[84]), PPLACE := ADR(PN_PLACES[26]), WEIGHT := 1, PGATE := ADR(POWER));
    FOR PN_K := 1 TO 16 DO
        PN_PLACES[PN_LINK_P[PN_K]].addConsumer(PLINK := ADR(PN_LINKS[PN_K]), PTRANS := ADR(PN_TRANSITIONS[PN_LINK_T[PN_K]]));
    END_FOR;
END_IF;
(* 0. first scan after a start (cold or warm): every edge memory takes its signal's value, so a signal already TRUE is no event *)
IF NOT PN_STARTED THEN
    PN_STARTED := TRUE;
    PN_PLACES[1].setInitialMarking(M0 := Marking.S1_ready, MAX_MARKING := 32767);
    PN_PLACES[2].setInitialMarking(M0 := Marking.S1_filling, MAX_MARKING := 32767);
    PN_PLACES[3].setInitialMarking(M0 := Marking.S1_full, MAX_MARKING := 32767);
    PN_PLACES[4].setInitialMarking(M0 := Marking.S4_filling, MAX_MARKING := 32767);
    PN_PLACES[5].setInitialMarking(M0 := Marking.S1_emptying, MAX_MARKING := 32767);
    PN_PLACES[6].setInitialMarking(M0 := Marking.S4_filled, MAX_MARKING := 32767);
    PN_PLACES[7].setInitialMarking(M0 := Marking.S1_emptied, MAX_MARKING := 32767);
    PN_PLACES[8].setInitialMarking(M0 := Marking.S4_heating, MAX_MARKING := 32767);
    PN_PLACES[9].setInitialMarking(M0 := Marking.S4_hot, MAX_MARKING := 32767);
    PN_PLACES[10].setInitialMarking(M0 := Marking.S4_mixing, MAX_MARKING := 32767);
    PN_PLACES[11].setInitialMarking(M0 := Marking.S4_mixed, MAX_MARKING := 32767);
    PN_PLACES[12].setInitialMarking(M0 := Marking.S4_emptying, MAX_MARKING := 32767);
    PN_PLACES[13].setInitialMarking(M0 := Marking.S2_ready, MAX_MARKING := 32767);
    PN_PLACES[14].setInitialMarking(M0 := Marking.S2_filling, MAX_MARKING := 32767);
    PN_PLACES[15].setInitialMarking(M0 := Marking.S2_full, MAX_MARKING := 32767);
    PN_PLACES[16].setInitialMarking(M0 := Marking.S2_heating, MAX_MARKING := 32767);
    PN_PLACES[17].setInitialMarking(M0 := Marking.S2_hot, MAX_MARKING := 32767);
    PN_PLACES[18].setInitialMarking(M0 := Marking.S3_filling, MAX_MARKING := 32767);
    PN_PLACES[19].setInitialMarking(M0 := Marking.S2_emptying, MAX_MARKING := 32767);
    PN_PLACES[20].setInitialMarking(M0 := Marking.S3_filled, MAX_MARKING := 32767);
    PN_PLACES[21].setInitialMarking(M0 := Marking.S2_emptied, MAX_MARKING := 32767);
    PN_PLACES[22].setInitialMarking(M0 := Marking.S3_mixing, MAX_MARKING := 32767);
    PN_PLACES[23].setInitialMarking(M0 := Marking.S3_mixed, MAX_MARKING := 32767);
    PN_PLACES[24].setInitialMarking(M0 := Marking.S3_emptying, MAX_MARKING := 32767);
    PN_PLACES[25].setInitialMarking(M0 := Marking.mon_pipe, MAX_MARKING := 32767);
    PN_PLACES[26].setInitialMarking(M0 := Marking.mon_power, MAX_MARKING := 32767);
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
                PN_PLACES[1].setInitialMarking(M0 := Marking.S1_ready, MAX_MARKING := 32767);
                PN_PLACES[2].setInitialMarking(M0 := Marking.S1_filling, MAX_MARKING := 32767);
                PN_PLACES[3].setInitialMarking(M0 := Marking.S1_full, MAX_MARKING := 32767);
                PN_PLACES[4].setInitialMarking(M0 := Marking.S4_filling, MAX_MARKING := 32767);
                PN_PLACES[5].setInitialMarking(M0 := Marking.S1_emptying, MAX_MARKING := 32767);
                PN_PLACES[6].setInitialMarking(M0 := Marking.S4_filled, MAX_MARKING := 32767);
                PN_PLACES[7].setInitialMarking(M0 := Marking.S1_emptied, MAX_MARKING := 32767);
                PN_PLACES[8].setInitialMarking(M0 := Marking.S4_heating, MAX_MARKING := 32767);
                PN_PLACES[9].setInitialMarking(M0 := Marking.S4_hot, MAX_MARKING := 32767);
                PN_PLACES[10].setInitialMarking(M0 := Marking.S4_mixing, MAX_MARKING := 32767);
                PN_PLACES[11].setInitialMarking(M0 := Marking.S4_mixed, MAX_MARKING := 32767);
                PN_PLACES[12].setInitialMarking(M0 := Marking.S4_emptying, MAX_MARKING := 32767);
                PN_PLACES[13].setInitialMarking(M0 := Marking.S2_ready, MAX_MARKING := 32767);
                PN_PLACES[14].setInitialMarking(M0 := Marking.S2_filling, MAX_MARKING := 32767);
                PN_PLACES[15].setInitialMarking(M0 := Marking.S2_full, MAX_MARKING := 32767);
                PN_PLACES[16].setInitialMarking(M0 := Marking.S2_heating, MAX_MARKING := 32767);
                PN_PLACES[17].setInitialMarking(M0 := Marking.S2_hot, MAX_MARKING := 32767);
                PN_PLACES[18].setInitialMarking(M0 := Marking.S3_filling, MAX_MARKING := 32767);
                PN_PLACES[19].setInitialMarking(M0 := Marking.S2_emptying, MAX_MARKING := 32767);
                PN_PLACES[20].setInitialMarking(M0 := Marking.S3_filled, MAX_MARKING := 32767);
                PN_PLACES[21].setInitialMarking(M0 := Marking.S2_emptied, MAX_MARKING := 32767);
                PN_PLACES[22].setInitialMarking(M0 := Marking.S3_mixing, MAX_MARKING := 32767);
                PN_PLACES[23].setInitialMarking(M0 := Marking.S3_mixed, MAX_MARKING := 32767);
                PN_PLACES[24].setInitialMarking(M0 := Marking.S3_emptying, MAX_MARKING := 32767);
                PN_PLACES[25].setInitialMarking(M0 := Marking.mon_pipe, MAX_MARKING := 32767);
                PN_PLACES[26].setInitialMarking(M0 := Marking.mon_power, MAX_MARKING := 32767);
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
                        PN_TRANSITIONS[PN_K].markCandidate();
                    END_IF;
                END_FOR;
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
                    PN_TRANSITIONS[PN_K].markCandidate();
                END_IF;
            END_FOR;
        END_IF;
    END_IF;
    IF ENABLE &lt;&gt; PN_MEM_ENABLE THEN
        PN_MEM_ENABLE := ENABLE;
        IF ENABLE THEN
            FOR PN_K := 1 TO 22 DO
                IF PN_T_ARMED[PN_K] THEN
                    PN_TRANSITIONS[PN_K].markCandidate();
                END_IF;
            END_FOR;
        END_IF;
    END_IF;
END_IF;
(* 1. events: a changed signal, guard or switch marks the transitions it may fire *)
IF (FIL1.FILLOK &lt;&gt; PN_MEM[1]) OR (EMP1.EMPTYOK &lt;&gt; PN_MEM[2]) OR (FIL4.FILLOK &lt;&gt; PN_MEM[3]) OR (HEA4.HEATOK &lt;&gt; PN_MEM[4]) OR (MIX4.MIXOK &lt;&gt; PN_MEM[5]) OR (EMP4.EMPTYOK &lt;&gt; PN_MEM[6]) OR (FIL2.FILLOK &lt;&gt; PN_MEM[7]) OR (HEA2.HEATOK &lt;&gt; PN_MEM[8]) OR (EMP2.EMPTYOK &lt;&gt; PN_MEM[9]) OR (FIL3.FILLOK &lt;&gt; PN_MEM[10]) OR (MIX3.MIXOK &lt;&gt; PN_MEM[11]) OR (EMP3.EMPTYOK &lt;&gt; PN_MEM[12]) OR (POWER &lt;&gt; PN_MEM[13]) THEN
    IF FIL1.FILLOK &lt;&gt; PN_MEM[1] THEN
        PN_MEM[1] := FIL1.FILLOK;
        IF FIL1.FILLOK THEN
            PN_TRANSITIONS[11].markCandidate();
        END_IF;
    END_IF;
    IF EMP1.EMPTYOK &lt;&gt; PN_MEM[2] THEN
        PN_MEM[2] := EMP1.EMPTYOK;
        IF EMP1.EMPTYOK THEN
            PN_TRANSITIONS[12].markCandidate();
        END_IF;
    END_IF;
    IF FIL4.FILLOK &lt;&gt; PN_MEM[3] THEN
        PN_MEM[3] := FIL4.FILLOK;
        IF FIL4.FILLOK THEN
            PN_TRANSITIONS[13].markCandidate();
        END_IF;
    END_IF;
    IF HEA4.HEATOK &lt;&gt; PN_MEM[4] THEN
        PN_MEM[4] := HEA4.HEATOK;
        IF HEA4.HEATOK THEN
            PN_TRANSITIONS[14].markCandidate();
        END_IF;
    END_IF;
    IF MIX4.MIXOK &lt;&gt; PN_MEM[5] THEN
        PN_MEM[5] := MIX4.MIXOK;
        IF MIX4.MIXOK THEN
            PN_TRANSITIONS[15].markCandidate();
        END_IF;
    END_IF;
    IF EMP4.EMPTYOK &lt;&gt; PN_MEM[6] THEN
        PN_MEM[6] := EMP4.EMPTYOK;
        IF EMP4.EMPTYOK THEN
            PN_TRANSITIONS[16].markCandidate();
        END_IF;
    END_IF;
    IF FIL2.FILLOK &lt;&gt; PN_MEM[7] THEN
        PN_MEM[7] := FIL2.FILLOK;
        IF FIL2.FILLOK THEN
            PN_TRANSITIONS[17].markCandidate();
        END_IF;
    END_IF;
    IF HEA2.HEATOK &lt;&gt; PN_MEM[8] THEN
        PN_MEM[8] := HEA2.HEATOK;
        IF HEA2.HEATOK THEN
            PN_TRANSITIONS[18].markCandidate();
        END_IF;
    END_IF;
    IF EMP2.EMPTYOK &lt;&gt; PN_MEM[9] THEN
        PN_MEM[9] := EMP2.EMPTYOK;
        IF EMP2.EMPTYOK THEN
            PN_TRANSITIONS[19].markCandidate();
        END_IF;
    END_IF;
    IF FIL3.FILLOK &lt;&gt; PN_MEM[10] THEN
        PN_MEM[10] := FIL3.FILLOK;
        IF FIL3.FILLOK THEN
            PN_TRANSITIONS[20].markCandidate();
        END_IF;
    END_IF;
    IF MIX3.MIXOK &lt;&gt; PN_MEM[11] THEN
        PN_MEM[11] := MIX3.MIXOK;
        IF MIX3.MIXOK THEN
            PN_TRANSITIONS[21].markCandidate();
        END_IF;
    END_IF;
    IF EMP3.EMPTYOK &lt;&gt; PN_MEM[12] THEN
        PN_MEM[12] := EMP3.EMPTYOK;
        IF EMP3.EMPTYOK THEN
            PN_TRANSITIONS[22].markCandidate();
        END_IF;
    END_IF;
    IF POWER &lt;&gt; PN_MEM[13] THEN
        PN_MEM[13] := POWER;
        IF NOT POWER THEN
            PN_TRANSITIONS[4].markCandidate(); PN_TRANSITIONS[9].markCandidate();
        END_IF;
    END_IF;
END_IF;
(* 2. uncontrollable phase: triggered and enabled fires; a rising edge that finds the transition disabled is a FAULT *)
IF PN_ANY_U THEN
    PN_ANY_U := FALSE;
    IF PN_CG_U[1] THEN
        PN_CG_U[1] := FALSE;
        (* t11 END_FIL1 [uncontrollable, priority 10, rising FIL1.FILLOK]: pre S1_filling*1; post S1_full*1 *)
        IF PN_TRANSITIONS[11].CANDIDATE THEN
            PN_TRANSITIONS[11].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[11].enabled() THEN
                IF PN_TRANSITIONS[11].fire() THEN
                    Marking.S1_filling := PN_PLACES[2].MARKING;
                    Marking.S1_full := PN_PLACES[3].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_FIL1 := TRUE;
                FaultsLatched.END_FIL1 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t12 END_EMP1 [uncontrollable, priority 11, rising EMP1.EMPTYOK]: pre S1_emptying*1; post S1_emptied*1 *)
        IF PN_TRANSITIONS[12].CANDIDATE THEN
            PN_TRANSITIONS[12].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[12].enabled() THEN
                IF PN_TRANSITIONS[12].fire() THEN
                    Marking.S1_emptying := PN_PLACES[5].MARKING;
                    Marking.S1_emptied := PN_PLACES[7].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_EMP1 := TRUE;
                FaultsLatched.END_EMP1 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t13 END_FIL4 [uncontrollable, priority 12, rising FIL4.FILLOK]: pre S4_filling*1; post S4_filled*1 *)
        IF PN_TRANSITIONS[13].CANDIDATE THEN
            PN_TRANSITIONS[13].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[13].enabled() THEN
                IF PN_TRANSITIONS[13].fire() THEN
                    Marking.S4_filling := PN_PLACES[4].MARKING;
                    Marking.S4_filled := PN_PLACES[6].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_FIL4 := TRUE;
                FaultsLatched.END_FIL4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t14 END_HEA4 [uncontrollable, priority 13, rising HEA4.HEATOK]: pre S4_heating*1; post S4_hot*1 *)
        IF PN_TRANSITIONS[14].CANDIDATE THEN
            PN_TRANSITIONS[14].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[14].enabled() THEN
                IF PN_TRANSITIONS[14].fire() THEN
                    Marking.S4_heating := PN_PLACES[8].MARKING;
                    Marking.S4_hot := PN_PLACES[9].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_HEA4 := TRUE;
                FaultsLatched.END_HEA4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t15 END_MIX4 [uncontrollable, priority 14, rising MIX4.MIXOK]: pre S4_mixing*1; post S4_mixed*1, mon_power*1 *)
        IF PN_TRANSITIONS[15].CANDIDATE THEN
            PN_TRANSITIONS[15].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[15].enabled() THEN
                IF PN_TRANSITIONS[15].fire() THEN
                    Marking.S4_mixing := PN_PLACES[10].MARKING;
                    Marking.S4_mixed := PN_PLACES[11].MARKING;
                    Marking.mon_power := PN_PLACES[26].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_MIX4 := TRUE;
                FaultsLatched.END_MIX4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t16 END_EMP4 [uncontrollable, priority 15, rising EMP4.EMPTYOK]: pre S4_emptying*1; post S1_ready*1 *)
        IF PN_TRANSITIONS[16].CANDIDATE THEN
            PN_TRANSITIONS[16].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[16].enabled() THEN
                IF PN_TRANSITIONS[16].fire() THEN
                    Marking.S1_ready := PN_PLACES[1].MARKING;
                    Marking.S4_emptying := PN_PLACES[12].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_EMP4 := TRUE;
                FaultsLatched.END_EMP4 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t17 END_FIL2 [uncontrollable, priority 16, rising FIL2.FILLOK]: pre S2_filling*1; post S2_full*1 *)
        IF PN_TRANSITIONS[17].CANDIDATE THEN
            PN_TRANSITIONS[17].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[17].enabled() THEN
                IF PN_TRANSITIONS[17].fire() THEN
                    Marking.S2_filling := PN_PLACES[14].MARKING;
                    Marking.S2_full := PN_PLACES[15].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_FIL2 := TRUE;
                FaultsLatched.END_FIL2 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t18 END_HEA2 [uncontrollable, priority 17, rising HEA2.HEATOK]: pre S2_heating*1; post S2_hot*1 *)
        IF PN_TRANSITIONS[18].CANDIDATE THEN
            PN_TRANSITIONS[18].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[18].enabled() THEN
                IF PN_TRANSITIONS[18].fire() THEN
                    Marking.S2_heating := PN_PLACES[16].MARKING;
                    Marking.S2_hot := PN_PLACES[17].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_HEA2 := TRUE;
                FaultsLatched.END_HEA2 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t19 END_EMP2 [uncontrollable, priority 18, rising EMP2.EMPTYOK]: pre S2_emptying*1; post S2_emptied*1 *)
        IF PN_TRANSITIONS[19].CANDIDATE THEN
            PN_TRANSITIONS[19].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[19].enabled() THEN
                IF PN_TRANSITIONS[19].fire() THEN
                    Marking.S2_emptying := PN_PLACES[19].MARKING;
                    Marking.S2_emptied := PN_PLACES[21].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_EMP2 := TRUE;
                FaultsLatched.END_EMP2 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t20 END_FIL3 [uncontrollable, priority 19, rising FIL3.FILLOK]: pre S3_filling*1; post S3_filled*1 *)
        IF PN_TRANSITIONS[20].CANDIDATE THEN
            PN_TRANSITIONS[20].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[20].enabled() THEN
                IF PN_TRANSITIONS[20].fire() THEN
                    Marking.S3_filling := PN_PLACES[18].MARKING;
                    Marking.S3_filled := PN_PLACES[20].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_FIL3 := TRUE;
                FaultsLatched.END_FIL3 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t21 END_MIX3 [uncontrollable, priority 20, rising MIX3.MIXOK]: pre S3_mixing*1; post S3_mixed*1, mon_power*1 *)
        IF PN_TRANSITIONS[21].CANDIDATE THEN
            PN_TRANSITIONS[21].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[21].enabled() THEN
                IF PN_TRANSITIONS[21].fire() THEN
                    Marking.S3_mixing := PN_PLACES[22].MARKING;
                    Marking.S3_mixed := PN_PLACES[23].MARKING;
                    Marking.mon_power := PN_PLACES[26].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            ELSE
                Faults.END_MIX3 := TRUE;
                FaultsLatched.END_MIX3 := TRUE;
                FAULT_ACTIVE := TRUE;
                FAULT_COUNT := FAULT_COUNT + 1;
                PN_PULSED := TRUE;
            END_IF;
        END_IF;
        (* t22 END_EMP3 [uncontrollable, priority 21, rising EMP3.EMPTYOK]: pre S3_emptying*1; post S2_ready*1 *)
        IF PN_TRANSITIONS[22].CANDIDATE THEN
            PN_TRANSITIONS[22].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[22].enabled() THEN
                IF PN_TRANSITIONS[22].fire() THEN
                    Marking.S2_ready := PN_PLACES[13].MARKING;
                    Marking.S3_emptying := PN_PLACES[24].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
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
        IF PN_TRANSITIONS[1].CANDIDATE THEN
            PN_TRANSITIONS[1].CANDIDATE := FALSE;
            REQ_FIL1 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[1] AND PN_TRANSITIONS[1].enabled() THEN
                IF PN_TRANSITIONS[1].fire() THEN
                    Marking.S1_ready := PN_PLACES[1].MARKING;
                    Marking.S1_filling := PN_PLACES[2].MARKING;
                    REQ_FIL1 := TRUE;
                    PN_TRANSITIONS[1].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t2 REQ_POUR_S1_S4 [controllable, priority 1]: pre S1_full*1, mon_pipe*1; post S4_filling*1, S1_emptying*1 *)
        IF PN_TRANSITIONS[2].CANDIDATE THEN
            PN_TRANSITIONS[2].CANDIDATE := FALSE;
            REQ_POUR_S1_S4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[2] AND NOT PN_REQ_LAST[3] AND PN_TRANSITIONS[2].enabled() THEN
                IF PN_TRANSITIONS[2].fire() THEN
                    Marking.S1_full := PN_PLACES[3].MARKING;
                    Marking.S4_filling := PN_PLACES[4].MARKING;
                    Marking.S1_emptying := PN_PLACES[5].MARKING;
                    Marking.mon_pipe := PN_PLACES[25].MARKING;
                    REQ_POUR_S1_S4 := TRUE;
                    PN_TRANSITIONS[2].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t3 REQ_HEA4 [controllable, priority 2]: pre S4_filled*1, S1_emptied*1; post S4_heating*1, mon_pipe*1 *)
        IF PN_TRANSITIONS[3].CANDIDATE THEN
            PN_TRANSITIONS[3].CANDIDATE := FALSE;
            REQ_HEA4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[4] AND PN_TRANSITIONS[3].enabled() THEN
                IF PN_TRANSITIONS[3].fire() THEN
                    Marking.S4_filled := PN_PLACES[6].MARKING;
                    Marking.S1_emptied := PN_PLACES[7].MARKING;
                    Marking.S4_heating := PN_PLACES[8].MARKING;
                    Marking.mon_pipe := PN_PLACES[25].MARKING;
                    REQ_HEA4 := TRUE;
                    PN_TRANSITIONS[3].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t4 REQ_MIX4 [controllable, priority 3]: pre S4_hot*1, mon_power*1; post S4_mixing*1 *)
        IF PN_TRANSITIONS[4].CANDIDATE THEN
            PN_TRANSITIONS[4].CANDIDATE := FALSE;
            REQ_MIX4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[5] AND PN_TRANSITIONS[4].enabled() THEN
                IF PN_TRANSITIONS[4].fire() THEN
                    Marking.S4_hot := PN_PLACES[9].MARKING;
                    Marking.S4_mixing := PN_PLACES[10].MARKING;
                    Marking.mon_power := PN_PLACES[26].MARKING;
                    REQ_MIX4 := TRUE;
                    PN_TRANSITIONS[4].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t5 REQ_EMP4 [controllable, priority 4]: pre S4_mixed*1; post S4_emptying*1 *)
        IF PN_TRANSITIONS[5].CANDIDATE THEN
            PN_TRANSITIONS[5].CANDIDATE := FALSE;
            REQ_EMP4 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[6] AND PN_TRANSITIONS[5].enabled() THEN
                IF PN_TRANSITIONS[5].fire() THEN
                    Marking.S4_mixed := PN_PLACES[11].MARKING;
                    Marking.S4_emptying := PN_PLACES[12].MARKING;
                    REQ_EMP4 := TRUE;
                    PN_TRANSITIONS[5].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t6 REQ_FIL2 [controllable, priority 5]: pre S2_ready*1; post S2_filling*1 *)
        IF PN_TRANSITIONS[6].CANDIDATE THEN
            PN_TRANSITIONS[6].CANDIDATE := FALSE;
            REQ_FIL2 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[7] AND PN_TRANSITIONS[6].enabled() THEN
                IF PN_TRANSITIONS[6].fire() THEN
                    Marking.S2_ready := PN_PLACES[13].MARKING;
                    Marking.S2_filling := PN_PLACES[14].MARKING;
                    REQ_FIL2 := TRUE;
                    PN_TRANSITIONS[6].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t7 REQ_HEA2 [controllable, priority 6]: pre S2_full*1; post S2_heating*1 *)
        IF PN_TRANSITIONS[7].CANDIDATE THEN
            PN_TRANSITIONS[7].CANDIDATE := FALSE;
            REQ_HEA2 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[8] AND PN_TRANSITIONS[7].enabled() THEN
                IF PN_TRANSITIONS[7].fire() THEN
                    Marking.S2_full := PN_PLACES[15].MARKING;
                    Marking.S2_heating := PN_PLACES[16].MARKING;
                    REQ_HEA2 := TRUE;
                    PN_TRANSITIONS[7].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t8 REQ_POUR_S2_S3 [controllable, priority 7]: pre S2_hot*1, mon_pipe*1; post S3_filling*1, S2_emptying*1 *)
        IF PN_TRANSITIONS[8].CANDIDATE THEN
            PN_TRANSITIONS[8].CANDIDATE := FALSE;
            REQ_POUR_S2_S3 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[9] AND NOT PN_REQ_LAST[10] AND PN_TRANSITIONS[8].enabled() THEN
                IF PN_TRANSITIONS[8].fire() THEN
                    Marking.S2_hot := PN_PLACES[17].MARKING;
                    Marking.S3_filling := PN_PLACES[18].MARKING;
                    Marking.S2_emptying := PN_PLACES[19].MARKING;
                    Marking.mon_pipe := PN_PLACES[25].MARKING;
                    REQ_POUR_S2_S3 := TRUE;
                    PN_TRANSITIONS[8].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t9 REQ_MIX3 [controllable, priority 8]: pre S3_filled*1, S2_emptied*1, mon_power*1; post S3_mixing*1, mon_pipe*1 *)
        IF PN_TRANSITIONS[9].CANDIDATE THEN
            PN_TRANSITIONS[9].CANDIDATE := FALSE;
            REQ_MIX3 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[11] AND PN_TRANSITIONS[9].enabled() THEN
                IF PN_TRANSITIONS[9].fire() THEN
                    Marking.S3_filled := PN_PLACES[20].MARKING;
                    Marking.S2_emptied := PN_PLACES[21].MARKING;
                    Marking.S3_mixing := PN_PLACES[22].MARKING;
                    Marking.mon_pipe := PN_PLACES[25].MARKING;
                    Marking.mon_power := PN_PLACES[26].MARKING;
                    REQ_MIX3 := TRUE;
                    PN_TRANSITIONS[9].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t10 REQ_EMP3 [controllable, priority 9]: pre S3_mixed*1; post S3_emptying*1 *)
        IF PN_TRANSITIONS[10].CANDIDATE THEN
            PN_TRANSITIONS[10].CANDIDATE := FALSE;
            REQ_EMP3 := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[12] AND PN_TRANSITIONS[10].enabled() THEN
                IF PN_TRANSITIONS[10].fire() THEN
                    Marking.S3_mixed := PN_PLACES[23].MARKING;
                    Marking.S3_emptying := PN_PLACES[24].MARKING;
                    REQ_EMP3 := TRUE;
                    PN_TRANSITIONS[10].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
    END_IF;
END_IF;
(* 5. FB calls: a service FB runs when a request pin is TRUE, in the call after (the pin FALSE, so the next request is an edge of its own) and while a service is running *)
IF REQ_FIL1 OR PN_REQ_LAST[1] OR (FIL1.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[1] THEN
        PN_TRANSITIONS[1].markCandidate();
    END_IF;
    PN_REQ_LAST[1] := REQ_FIL1;
    FIL1(REQ_FILL := PN_REQ_LAST[1]);
END_IF;
IF REQ_POUR_S1_S4 OR PN_REQ_LAST[2] OR (EMP1.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[2] THEN
        PN_TRANSITIONS[2].markCandidate();
    END_IF;
    PN_REQ_LAST[2] := REQ_POUR_S1_S4;
    EMP1(REQ_EMPTY := PN_REQ_LAST[2]);
END_IF;
IF REQ_FIL2 OR PN_REQ_LAST[7] OR (FIL2.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[7] THEN
        PN_TRANSITIONS[6].markCandidate();
    END_IF;
    PN_REQ_LAST[7] := REQ_FIL2;
    FIL2(REQ_FILL := PN_REQ_LAST[7]);
END_IF;
IF REQ_POUR_S2_S3 OR PN_REQ_LAST[9] OR (EMP2.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[9] THEN
        PN_TRANSITIONS[8].markCandidate();
    END_IF;
    PN_REQ_LAST[9] := REQ_POUR_S2_S3;
    EMP2(REQ_EMPTY := PN_REQ_LAST[9]);
END_IF;
IF REQ_HEA2 OR PN_REQ_LAST[8] OR (HEA2.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[8] THEN
        PN_TRANSITIONS[7].markCandidate();
    END_IF;
    PN_REQ_LAST[8] := REQ_HEA2;
    HEA2(REQ_HEAT := PN_REQ_LAST[8]);
END_IF;
IF REQ_POUR_S2_S3 OR PN_REQ_LAST[10] OR (FIL3.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[10] THEN
        PN_TRANSITIONS[8].markCandidate();
    END_IF;
    PN_REQ_LAST[10] := REQ_POUR_S2_S3;
    FIL3(REQ_FILL := PN_REQ_LAST[10]);
END_IF;
IF REQ_EMP3 OR PN_REQ_LAST[12] OR (EMP3.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[12] THEN
        PN_TRANSITIONS[10].markCandidate();
    END_IF;
    PN_REQ_LAST[12] := REQ_EMP3;
    EMP3(REQ_EMPTY := PN_REQ_LAST[12]);
END_IF;
IF REQ_MIX3 OR PN_REQ_LAST[11] OR (MIX3.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[11] THEN
        PN_TRANSITIONS[9].markCandidate();
    END_IF;
    PN_REQ_LAST[11] := REQ_MIX3;
    MIX3(REQ_MIX := PN_REQ_LAST[11]);
END_IF;
IF REQ_POUR_S1_S4 OR PN_REQ_LAST[3] OR (FIL4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[3] THEN
        PN_TRANSITIONS[2].markCandidate();
    END_IF;
    PN_REQ_LAST[3] := REQ_POUR_S1_S4;
    FIL4(REQ_FILL := PN_REQ_LAST[3]);
END_IF;
IF REQ_EMP4 OR PN_REQ_LAST[6] OR (EMP4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[6] THEN
        PN_TRANSITIONS[5].markCandidate();
    END_IF;
    PN_REQ_LAST[6] := REQ_EMP4;
    EMP4(REQ_EMPTY := PN_REQ_LAST[6]);
END_IF;
IF REQ_MIX4 OR PN_REQ_LAST[5] OR (MIX4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[5] THEN
        PN_TRANSITIONS[4].markCandidate();
    END_IF;
    PN_REQ_LAST[5] := REQ_MIX4;
    MIX4(REQ_MIX := PN_REQ_LAST[5]);
END_IF;
IF REQ_HEA4 OR PN_REQ_LAST[4] OR (HEA4.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[4] THEN
        PN_TRANSITIONS[3].markCandidate();
    END_IF;
    PN_REQ_LAST[4] := REQ_HEA4;
    HEA4(REQ_HEAT := PN_REQ_LAST[4]);
END_IF;</xhtml>
          </ST>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Generated by pn2plc 0.1.0 - do not edit, regenerate from the net.
   Net: silos
   Input: net.yaml sha256 2c6c938090d7e15df3c38c42512856a9c407e3269d39faaff7139b15067ed0aa
   Target: codesys; style: oop; alloc: static
   Scan contract: events, uncontrollable phase, timed phase, one-pass controllable phase, FB calls (SEMANTICS.md).
   Call SILOS_COORDINATION once per cycle from exactly one cyclic task, and from nowhere else:
   every call is one scan. Timed transitions run on TON: a delay is accurate to one task cycle.
   Faults: on_fault hold: no request fires while a fault is latched (until ACK).
   Retain markings: a warm start keeps the marking and the bound FB instances.
   RESET: refused while a service runs (RESET_REFUSED).
   Requests: a request pin is FALSE at one FB call at least between two requests (the next request waits a scan), so an FB that detects its rising edge sees each one. *)
PROGRAM SILOS_COORDINATION
VAR_INPUT
    ENABLE : BOOL := TRUE; (* FALSE: no request fires (TRUE when not connected) *)
    RESET : BOOL; (* rising edge: the coordination starts again from the initial marking *)
    ACK : BOOL; (* rising edge: clears the latched faults *)
    POWER : BOOL;
END_VAR
VAR_OUTPUT RETAIN
    Marking : SILOS_MARKING; (* the marking, one member per place *)
END_VAR
VAR_OUTPUT
    FaultsLatched : SILOS_FAULTS; (* TRUE from a fault until a rising edge of ACK *)
    FAULT_ACTIVE : BOOL; (* some fault is latched *)
    FAULT_COUNT : UDINT; (* faults since the last cold start or RESET *)
    Faults : SILOS_FAULTS; (* TRUE for one scan: a rising event found its transition disabled *)
    RESET_REFUSED : BOOL; (* TRUE for one scan: RESET came while a service ran *)
    OVERFLOW : BOOL; (* latched: a firing was refused, a marking would overflow *)
END_VAR
VAR
    REQ_FIL1 : BOOL; (* request of REQ_FIL1 *)
    REQ_POUR_S1_S4 : BOOL; (* request of REQ_POUR_S1_S4 *)
    REQ_HEA4 : BOOL; (* request of REQ_HEA4 *)
    REQ_MIX4 : BOOL; (* request of REQ_MIX4 *)
    REQ_EMP4 : BOOL; (* request of REQ_EMP4 *)
    REQ_FIL2 : BOOL; (* request of REQ_FIL2 *)
    REQ_HEA2 : BOOL; (* request of REQ_HEA2 *)
    REQ_POUR_S2_S3 : BOOL; (* request of REQ_POUR_S2_S3 *)
    REQ_MIX3 : BOOL; (* request of REQ_MIX3 *)
    REQ_EMP3 : BOOL; (* request of REQ_EMP3 *)
    PN_STARTED : BOOL; (* FALSE in the first scan after a start (not retained) *)
    PN_PULSED : BOOL; (* a one-scan output is TRUE: end it in the next scan *)
    PN_MEM_RESET : BOOL; (* value of RESET in the previous scan *)
    PN_MEM_ACK : BOOL; (* value of ACK in the previous scan *)
    PN_MEM_ENABLE : BOOL := TRUE; (* value of ENABLE in the previous scan *)
    PN_M0 : SILOS_MARKING; (* the initial marking (its members' initial values): what RESET restores *)
    PN_PLACES : ARRAY[1..26] OF PN_PLACE; (* the places; Marking shows their markings by name *)
    PN_TRANSITIONS : ARRAY[1..22] OF PN_TRANSITION;
    PN_ANY_U : BOOL := TRUE;
    PN_CG_U : ARRAY[1..1] OF BOOL := [TRUE];
    PN_ANY_C : BOOL := TRUE;
    PN_CG_C : ARRAY[1..1] OF BOOL := [TRUE];
    PN_LINKED_AT : POINTER TO PN_TRANSITION; (* where PN_TRANSITIONS was when the lists were built *)
    PN_ARCS : ARRAY[1..84] OF PN_ARC; (* arc list nodes *)
    PN_LINKS : ARRAY[1..16] OF PN_LINK; (* consumer list nodes *)
    PN_MEM : ARRAY[1..13] OF BOOL; (* value of each watched input in the previous scan *)
    PN_NO_FAULTS : SILOS_FAULTS; (* all FALSE: ends the pulses of Faults, and clears the latches, in one assignment *)
    PN_K : DINT;
END_VAR
VAR RETAIN
    S1 : SILO;
    S2 : SILO_WITH_MIXER_AND_HEATER;
    S3 : SILO_WITH_MIXER_AND_HEATER;
    S4 : SILO_WITH_MIXER_AND_HEATER;
    FIL1 : FILLING := (PTSILO := ADR(S1));
    EMP1 : EMPTYING := (PTSILO := ADR(S1));
    FIL2 : FILLING := (PTSILO := ADR(S2));
    EMP2 : EMPTYING := (PTSILO := ADR(S2));
    HEA2 : HEATING := (PTSILO := ADR(S2), T_HEAT := 60.0);
    FIL3 : FILLING := (PTSILO := ADR(S3));
    EMP3 : EMPTYING := (PTSILO := ADR(S3));
    MIX3 : MIXING := (PTSILO := ADR(S3), T_MIX := T#15s);
    FIL4 : FILLING := (PTSILO := ADR(S4));
    EMP4 : EMPTYING := (PTSILO := ADR(S4));
    MIX4 : MIXING := (PTSILO := ADR(S4), T_MIX := T#15s);
    HEA4 : HEATING := (PTSILO := ADR(S4), T_HEAT := 60.0);
    PN_REQ_LAST : ARRAY[1..12] OF BOOL; (* each request pin's value at the FB's last call: TRUE holds its next request back *)
END_VAR
VAR CONSTANT
    PN_T_PHASE : ARRAY[1..22] OF SINT := [10(3), 12(1)]; (* 1 uncontrollable, 2 timed, 3 controllable *)
    PN_T_GROUP : ARRAY[1..22] OF DINT := [22(1)];
    PN_T_ARMED : ARRAY[1..22] OF BOOL := [10(TRUE), 12(FALSE)];
    PN_ARC_T : ARRAY[1..82] OF DINT := [3(1), 6(2), 6(3), 4(4), 3(5), 3(6), 3(7), 6(8), 7(9), 3(10), 3(11), 3(12), 3(13), 3(14), 4(15), 3(16), 3(17), 3(18), 3(19), 3(20), 4(21), 3(22)];
    PN_ARC_P : ARRAY[1..82] OF DINT := [2(1), 2, 3, 25, 3, 4, 5, 25, 6, 7, 6, 7, 8, 25, 2(9), 10, 26, 2(11), 12, 2(13), 14, 2(15), 16, 17, 25, 17, 18, 19, 25, 20, 21, 20, 21, 22, 25, 26, 2(23), 24, 2(2), 3, 2(5), 7, 2(4), 6, 2(8), 9, 2(10), 11, 26, 12, 1, 12, 2(14), 15, 2(16), 17, 2(19), 21, 2(18), 20, 2(22), 23, 26, 24, 13, 24];
    PN_ARC_W : ARRAY[1..82] OF INT := [1, -1, 3(1), -1, 2(1), -1, 2(1), 2(-1), 3(1), -1, 1, -1, 1, -1, 2(1), -1, 2(1), -1, 3(1), -1, 2(1), -1, 2(1), 2(-1), 2(1), -1, 1, -1, 2(1), -1, 2(1), -1, 2(1), -1, 2(1), -1, 2(1), -1, 4(1), -1, 1, -1, 2(1), -1, 2(1), -1, 2(1), -1, 2(1), -1, 4(1), -1]; (* enabling: Pre weight; firing: Post - Pre *)
    PN_ARC_KIND : ARRAY[1..82] OF SINT := [1, 2(2), 2(1), 4(2), 2(1), 4(2), 1, 3(2), 1, 2(2), 1, 2(2), 1, 2(2), 2(1), 4(2), 2(1), 5(2), 1, 2(2), 1, 2(2), 1, 2(2), 1, 2(2), 1, 2(2), 1, 3(2), 1, 2(2), 1, 2(2), 1, 2(2), 1, 2(2), 1, 2(2), 1, 3(2), 1, 2(2)]; (* 1 enabling, 2 firing *)
    PN_LINK_P : ARRAY[1..16] OF DINT := [1, 3, 6, 7, 9, 11, 13, 15, 17, 20, 21, 23, 2(25), 2(26)];
    PN_LINK_T : ARRAY[1..16] OF DINT := [1, 2, 2(3), 4, 5, 6, 7, 8, 2(9), 10, 2, 8, 4, 9];
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>b5baa7de-271d-5b87-bbbc-d5386ee0edda</ObjectId>
          </data>
        </addData>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations />
  </instances>
  <addData>
    <data name="http://www.3s-software.com/plcopenxml/interface" handleUnknown="implementation">
      <Interface name="SUSPEND_AND_RESET" ObjectId="f18b4eeb-f91c-5d98-94af-1c48d45fd9be">
        <Methods>
          <Method name="Suspend" ObjectId="08b18e86-a61a-501f-b69b-596529da4fe8">
            <interface>
              <returnType>
                <BOOL />
              </returnType>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                  <AccessModifiers />
                </data>
              </addData>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">TRUE when a running service was suspended by this call.</xhtml>
              </documentation>
            </interface>
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Suspend : BOOL
(* TRUE when a running service was suspended by this call. *)</xhtml>
            </InterfaceAsPlainText>
            <addData />
          </Method>
          <Method name="Reset" ObjectId="62962bd7-4560-5b22-abd7-361464a80dc7">
            <interface>
              <returnType>
                <BOOL />
              </returnType>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/accessmodifiers" handleUnknown="implementation">
                  <AccessModifiers />
                </data>
              </addData>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml">TRUE when a suspended service was sent back to idle by this call.</xhtml>
              </documentation>
            </interface>
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">METHOD Reset : BOOL
(* TRUE when a suspended service was sent back to idle by this call. *)</xhtml>
            </InterfaceAsPlainText>
            <addData />
          </Method>
        </Methods>
        <InterfaceAsPlainText>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">INTERFACE SUSPEND_AND_RESET</xhtml>
        </InterfaceAsPlainText>
        <addData />
      </Interface>
    </data>
    <data name="http://www.3s-software.com/plcopenxml/projectstructure" handleUnknown="discard">
      <ProjectStructure>
        <Object Name="SILOS_MARKING" ObjectId="4b4955ff-e09e-550f-936e-e63d988ff79b" />
        <Object Name="SILOS_FAULTS" ObjectId="051c45ca-ef6a-54d4-946e-54a4bcb73eb7" />
        <Object Name="PN_MARKING" ObjectId="02f85ad0-92fe-50ad-a728-70059ef63f4c" />
        <Object Name="PN_ARC" ObjectId="495b371f-8d36-55bb-a5c5-d123f9547df6" />
        <Object Name="PN_LINK" ObjectId="236be432-1f89-566f-ac4b-0df34cfc3687" />
        <Object Name="SUSPEND_AND_RESET" ObjectId="f18b4eeb-f91c-5d98-94af-1c48d45fd9be">
          <Object Name="Suspend" ObjectId="08b18e86-a61a-501f-b69b-596529da4fe8" />
          <Object Name="Reset" ObjectId="62962bd7-4560-5b22-abd7-361464a80dc7" />
        </Object>
        <Object Name="PN_PLACE" ObjectId="3fdc38b0-83a6-59df-8d7d-376747fc0abf">
          <Object Name="setInitialMarking" ObjectId="9c1f756d-e20c-5cc8-9e91-1a77be9e6252" />
          <Object Name="clearConsumers" ObjectId="2a8c4f32-f74f-5ecc-a72f-b87c319c43b6" />
          <Object Name="addConsumer" ObjectId="0986c49a-9839-54ec-9211-231df227a950" />
          <Object Name="canAdd" ObjectId="afae3693-1379-5cb0-a386-09848d51a8f7" />
          <Object Name="changeMarking" ObjectId="345ef5e1-d508-5876-bf98-fc5fd4debc40" />
        </Object>
        <Object Name="PN_TRANSITION" ObjectId="cfd2236d-f68a-5083-91dc-73423272a1f0">
          <Object Name="clearArcs" ObjectId="f4e8ef3c-9bc3-521d-b843-cfb4286e47f5" />
          <Object Name="addEnablingArc" ObjectId="3501e2b6-23ed-518d-bbff-bd87b562b185" />
          <Object Name="addFiringArc" ObjectId="4b9be424-62aa-576a-aeff-c74848e4f3d4" />
          <Object Name="markCandidate" ObjectId="c5f73512-0515-5faa-81d3-4ebf52d58160" />
          <Object Name="enabled" ObjectId="8930bd9e-ebb7-5921-970f-2452c1522acb" />
          <Object Name="fire" ObjectId="bfd10d7e-dba8-535c-b8ba-8cfdc449a022" />
        </Object>
        <Object Name="SILO" ObjectId="2e7c5963-eb45-5789-b0da-8d172b0f8571">
          <Object Name="Set_Init" ObjectId="795f3ef3-6aac-594c-936f-6911364a72ac" />
          <Object Name="Set_In" ObjectId="86002bc2-c746-5c15-b034-ffd588e5a0a3" />
          <Object Name="Set_Out" ObjectId="5616058f-ebfa-57b6-ad16-ea2125c69323" />
          <Object Name="END_EMPTY" ObjectId="927763c5-b500-546c-9b2f-9b63f0f5c582" />
        </Object>
        <Object Name="EMPTYING" ObjectId="7987db38-0bed-5cd9-aa31-91e8bfc5373d">
          <Object Name="Suspend" ObjectId="e2f27fbf-f7b8-5441-8139-32234f57e8fc" />
          <Object Name="Reset" ObjectId="0c4fcdc1-1398-5f3e-ba89-21220b83a6da" />
          <Object Name="A_IDLE" ObjectId="e970c604-c543-505c-b8d7-0e0d25413f80" />
          <Object Name="A_INIT_CLOSE" ObjectId="a453f4b0-bbcc-50f1-818c-60ea578234bd" />
          <Object Name="A_INIT_SUSPENDED" ObjectId="cc03e934-7c41-5ed5-8315-b1bca77a2570" />
          <Object Name="A_INIT_DONE" ObjectId="2f5b6752-53d8-545e-9de0-8fc72292fb22" />
          <Object Name="A_EMPTY_OPEN" ObjectId="0457941f-bc7e-5b20-a38f-c27db2943020" />
          <Object Name="A_EMPTY_CLOSE" ObjectId="b06c2824-8dd1-59aa-9cd2-0468fc594585" />
          <Object Name="A_EMPTY_SUSPENDED" ObjectId="3b5977bf-e07d-552e-a709-8fa0b0d53c58" />
          <Object Name="A_EMPTY_DONE" ObjectId="36d3aa8e-169b-5fac-888e-7c581fb227ec" />
        </Object>
        <Object Name="FILLING" ObjectId="3648e70a-e6cd-5257-83cf-df0bd023d4b2">
          <Object Name="Suspend" ObjectId="3978d103-d65c-5988-90de-20a3edefb66a" />
          <Object Name="Reset" ObjectId="6fb47175-13b1-5bdd-8169-dc3ea8b70715" />
          <Object Name="A_IDLE" ObjectId="a80c8f1b-36dd-5a62-ad57-68282fa19523" />
          <Object Name="A_INIT_CLOSE" ObjectId="25dd7a45-6aa4-5948-850c-485f29e5a5ca" />
          <Object Name="A_INIT_SUSPENDED" ObjectId="34af7c67-0057-50db-86f2-b1253d691a60" />
          <Object Name="A_INIT_DONE" ObjectId="a86f7201-34f4-57dd-8d0b-aaf2f7df64f7" />
          <Object Name="A_FILL_OPEN" ObjectId="79477faf-a720-5e28-9def-7f2b9697ec10" />
          <Object Name="A_FILL_CLOSE" ObjectId="c3a89f27-7fac-51e3-b5be-fef1de8597ff" />
          <Object Name="A_FILL_SUSPENDED" ObjectId="db82f1cc-900b-514f-b189-66c2ba92f9cb" />
          <Object Name="A_FILL_DONE" ObjectId="0621d93d-3b26-5a1b-98b4-a5ea2b2608f2" />
        </Object>
        <Object Name="SILO_WITH_MIXER_AND_HEATER" ObjectId="3aab44d2-5aee-52d2-b450-31f53302d963">
          <Object Name="Set_Init" ObjectId="a8281755-cafe-5d40-8b7c-4de9d5d850ea" />
          <Object Name="Set_Mixer" ObjectId="28ff5768-da8c-59fe-9253-b3c7654d6081" />
          <Object Name="Set_Res" ObjectId="827f3106-57ad-5720-a900-08737a66a017" />
          <Object Name="TEMPERATURE" ObjectId="4b3d3ca3-fbf4-5a88-92d6-a21b5b7e15ac" />
        </Object>
        <Object Name="HEATING" ObjectId="57638b8e-3075-5e26-93c4-ed1483c95ba5">
          <Object Name="Suspend" ObjectId="956d4be1-14d6-5d24-becd-5d74a4ca35d7" />
          <Object Name="Reset" ObjectId="f9805a2d-44a0-5706-ab61-bf05f41eb5a6" />
          <Object Name="A_IDLE" ObjectId="f7452d0c-96d3-5169-b16c-23991efc1f91" />
          <Object Name="A_INIT_OFF" ObjectId="f9c8626e-8f3d-5bd8-ad29-5c4f781f1f2b" />
          <Object Name="A_INIT_SUSPENDED" ObjectId="c1edfb43-d4ac-51f4-8c83-1ee21510249e" />
          <Object Name="A_INIT_DONE" ObjectId="cbcd1a50-11f4-5cd7-a6b7-46106078448a" />
          <Object Name="A_HEAT_ON" ObjectId="5674d6fd-f37f-525a-a568-753599d40b6e" />
          <Object Name="A_HEAT_OFF" ObjectId="d1ea2f7b-7896-5cb5-b51f-5b9fb944e030" />
          <Object Name="A_HEAT_SUSPENDED" ObjectId="c40efb49-c5fe-52d7-9dfb-686812889cbe" />
          <Object Name="A_HEAT_DONE" ObjectId="061b3eb3-38c8-551c-b97e-5cbe54b4101e" />
        </Object>
        <Object Name="MIXING" ObjectId="628de2cb-b65c-5186-a6e2-1c18fa590c7e">
          <Object Name="Suspend" ObjectId="4fae5e5a-fdf0-5f3b-807a-16d1212f9bc5" />
          <Object Name="Reset" ObjectId="cc1c99a8-0457-5e0b-9612-71ba1face403" />
          <Object Name="A_IDLE" ObjectId="02c84b47-a8c8-5263-921e-c0600ad5aeb4" />
          <Object Name="A_INIT_STOP" ObjectId="5e084d6a-77ac-5264-aa38-2a13f938c52f" />
          <Object Name="A_INIT_SUSPENDED" ObjectId="a87dc976-073f-5ad5-9626-de5e6fca5ca2" />
          <Object Name="A_INIT_DONE" ObjectId="c428c7e0-6624-5519-8ec0-3799969dc511" />
          <Object Name="A_MIX_RUN" ObjectId="cf1aee5a-68fa-5449-afda-04082cf68ee7" />
          <Object Name="A_MIX_STOP" ObjectId="19fffe36-6d4f-5f1e-93ab-5f34177714c3" />
          <Object Name="A_MIX_SUSPENDED" ObjectId="20818cc0-708d-5bcf-86b8-89e7ac1e64e0" />
          <Object Name="A_MIX_DONE" ObjectId="c5fd7225-bd5d-5d45-bfb6-7e314094e2de" />
        </Object>
        <Object Name="SILOS_COORDINATION" ObjectId="b5baa7de-271d-5b87-bbbc-d5386ee0edda" />
      </ProjectStructure>
    </data>
  </addData>
</project>
