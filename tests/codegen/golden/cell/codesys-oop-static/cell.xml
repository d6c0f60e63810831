<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0200">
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
    <addData>
      <data name="http://www.3s-software.com/plcopenxml/projectinformation" handleUnknown="implementation">
        <ProjectInformation />
      </data>
    </addData>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> monitor of cap</xhtml>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> monitor of power</xhtml>
              </documentation>
            </variable>
          </struct>
        </baseType>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* marking of each place of cell, by name *)
TYPE CELL_MARKING :
STRUCT
    idle : DINT := 2;
    busy : DINT;
    done : DINT;
    stock : DINT;
    mon_cap : DINT := 1; (* monitor of cap *)
    mon_power : DINT := 1; (* monitor of power *)
END_STRUCT;
END_TYPE</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>c8516a66-e352-527a-8bcb-dba48c5f26b4</ObjectId>
          </data>
        </addData>
        <documentation>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">marking of each place of cell, by name</xhtml>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> a level event: never TRUE</xhtml>
              </documentation>
            </variable>
          </struct>
        </baseType>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* one flag per uncontrollable transition: TRUE for one scan when its rising event found it disabled *)
TYPE CELL_FAULTS :
STRUCT
    finish : BOOL;
    refill : BOOL; (* a level event: never TRUE *)
END_STRUCT;
END_TYPE</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>8d9a6832-264f-57a2-8b7e-864943c2e93e</ObjectId>
          </data>
        </addData>
        <documentation>
          <xhtml xmlns="http://www.w3.org/1999/xhtml">one flag per uncontrollable transition: TRUE for one scan when its rising event found it disabled</xhtml>
        </documentation>
      </dataType>
      <dataType name="PN_MARKING">
        <baseType>
          <DINT />
        </baseType>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* marking type chosen from the place bounds *)
TYPE PN_MARKING : DINT;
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the marking, one member per place</xhtml>
              </documentation>
            </variable>
          </outputVars>
          <outputVars>
            <variable name="FaultsLatched">
              <type>
                <derived name="CELL_FAULTS" />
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
            <variable name="deliver">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of deliver</xhtml>
              </documentation>
            </variable>
            <variable name="Faults">
              <type>
                <derived name="CELL_FAULTS" />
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
            <variable name="start">
              <type>
                <BOOL />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> request of start</xhtml>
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
                <derived name="CELL_MARKING" />
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> the initial marking (its members' initial values): what RESET restores</xhtml>
              </documentation>
            </variable>
            <variable name="PN_PLACES">
              <type>
                <array>
                  <dimension lower="1" upper="6" />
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
                  <dimension lower="1" upper="5" />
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
                  <dimension lower="1" upper="22" />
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
                  <dimension lower="1" upper="6" />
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
                  <dimension lower="1" upper="4" />
                  <baseType>
                    <BOOL />
                  </baseType>
                </array>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> value of each watched input in the previous scan</xhtml>
              </documentation>
            </variable>
            <variable name="PN_TMR">
              <type>
                <array>
                  <dimension lower="1" upper="1" />
                  <baseType>
                    <derived name="TON" />
                  </baseType>
                </array>
              </type>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> one on-delay timer per timed transition</xhtml>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> timer running</xhtml>
              </documentation>
            </variable>
            <variable name="PN_NO_FAULTS">
              <type>
                <derived name="CELL_FAULTS" />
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
                  <value member="PTAXIS">
                    <simpleValue value="ADR(AX1)" />
                  </value>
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
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> each request pin's value at the FB's last call: TRUE holds its next request back</xhtml>
              </documentation>
            </variable>
          </localVars>
          <localVars constant="true">
            <variable name="PN_T_PHASE">
              <type>
                <array>
                  <dimension lower="1" upper="5" />
                  <baseType>
                    <SINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="3" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> 1 uncontrollable, 2 timed, 3 controllable</xhtml>
              </documentation>
            </variable>
            <variable name="PN_T_GROUP">
              <type>
                <array>
                  <dimension lower="1" upper="5" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="5"><simpleValue value="1" /></value>
                </arrayValue>
              </initialValue>
            </variable>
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
            </variable>
            <variable name="PN_ARC_T">
              <type>
                <array>
                  <dimension lower="1" upper="21" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="6"><simpleValue value="1" /></value>
                  <value repetitionValue="4"><simpleValue value="2" /></value>
                  <value repetitionValue="4"><simpleValue value="3" /></value>
                  <value repetitionValue="3"><simpleValue value="4" /></value>
                  <value repetitionValue="4"><simpleValue value="5" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_ARC_P">
              <type>
                <array>
                  <dimension lower="1" upper="21" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="5" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="2" /></value>
                  <value><simpleValue value="5" /></value>
                  <value><simpleValue value="6" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="5" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="6" /></value>
                  <value><simpleValue value="4" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="4" /></value>
                  <value repetitionValue="2"><simpleValue value="3" /></value>
                  <value><simpleValue value="4" /></value>
                  <value><simpleValue value="6" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_ARC_W">
              <type>
                <array>
                  <dimension lower="1" upper="21" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="-1" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value repetitionValue="4"><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="-1" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="1" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> enabling: Pre weight; firing: Post - Pre</xhtml>
              </documentation>
            </variable>
            <variable name="PN_ARC_KIND">
              <type>
                <array>
                  <dimension lower="1" upper="21" />
                  <baseType>
                    <SINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                  <value repetitionValue="4"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="3"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="3"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="2" /></value>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="3"><simpleValue value="2" /></value>
                </arrayValue>
              </initialValue>
              <documentation>
                <xhtml xmlns="http://www.w3.org/1999/xhtml"> 1 enabling, 2 firing</xhtml>
              </documentation>
            </variable>
            <variable name="PN_LINK_P">
              <type>
                <array>
                  <dimension lower="1" upper="6" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="1" /></value>
                  <value repetitionValue="2"><simpleValue value="3" /></value>
                  <value><simpleValue value="4" /></value>
                  <value><simpleValue value="5" /></value>
                  <value><simpleValue value="6" /></value>
                </arrayValue>
              </initialValue>
            </variable>
            <variable name="PN_LINK_T">
              <type>
                <array>
                  <dimension lower="1" upper="6" />
                  <baseType>
                    <DINT />
                  </baseType>
                </array>
              </type>
              <initialValue>
                <arrayValue>
                  <value><simpleValue value="1" /></value>
                  <value><simpleValue value="3" /></value>
                  <value><simpleValue value="5" /></value>
                  <value><simpleValue value="4" /></value>
                  <value repetitionValue="2"><simpleValue value="1" /></value>
                </arrayValue>
              </initialValue>
            </variable>
          </localVars>
          <documentation>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">Generated by pn2plc 0.1.0 - do not edit, regenerate from the net.
   Net: cell
   Input: (not from a file)
   Target: codesys; style: oop; alloc: static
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
       VAR_INPUT PTAXIS : POINTER TO AXIS - pointer to the bound instance, set by the initialiser and re-assigned
           every scan (DRV1: AX1)
       VAR_INPUT SPEED : ANY_INT - parameter, set by the instance's initialiser (DRV1: 1500)
       VAR_OUTPUT RUNOK : BOOL - completion: fires its transition (finish: rising edge)
       VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0 the program keeps calling the FB and RESET waits
           (unless generated with --reset-while-running)
     FUNCTION_BLOCK AXIS (instances AX1)
       (no pins used: declared only)</xhtml>
          </documentation>
        </interface>
        <body>
          <ST>
            <xhtml xmlns="http://www.w3.org/1999/xhtml">(* pointer bindings of the FB instances, every scan (an online change may move an instance) *)
DRV1.PTAXIS := ADR(AX1);
(* first scan after a start, and after an online change moved the program's data (its pointers would be stale): link places and transitions from the constant tables; markings are kept *)
IF PN_LINKED_AT &lt;&gt; ADR(PN_TRANSITIONS[1]) THEN
    PN_LINKED_AT := ADR(PN_TRANSITIONS[1]);
    PN_ANY_U := TRUE;
    PN_CG_U[1] := TRUE;
    PN_ANY_T := TRUE;
    PN_CG_T[1] := TRUE;
    PN_ANY_C := TRUE;
    PN_CG_C[1] := TRUE;
    FOR PN_K := 1 TO 6 DO
        PN_PLACES[PN_K].clearConsumers();
    END_FOR;
    FOR PN_K := 1 TO 5 DO
        CASE PN_T_PHASE[PN_K] OF
        1: PN_TRANSITIONS[PN_K].clearArcs(GROUP_FLAG := ADR(PN_CG_U[PN_T_GROUP[PN_K]]), PHASE_FLAG := ADR(PN_ANY_U), ARMED := PN_T_ARMED[PN_K]);
        2: PN_TRANSITIONS[PN_K].clearArcs(GROUP_FLAG := ADR(PN_CG_T[PN_T_GROUP[PN_K]]), PHASE_FLAG := ADR(PN_ANY_T), ARMED := PN_T_ARMED[PN_K]);
        3: PN_TRANSITIONS[PN_K].clearArcs(GROUP_FLAG := ADR(PN_CG_C[PN_T_GROUP[PN_K]]), PHASE_FLAG := ADR(PN_ANY_C), ARMED := PN_T_ARMED[PN_K]);
        END_CASE;
    END_FOR;
    FOR PN_K := 1 TO 21 DO
        IF PN_ARC_KIND[PN_K] = 1 THEN
            PN_TRANSITIONS[PN_ARC_T[PN_K]].addEnablingArc(PARC := ADR(PN_ARCS[PN_K]), PPLACE := ADR(PN_PLACES[PN_ARC_P[PN_K]]), WEIGHT := PN_ARC_W[PN_K], PGATE := 0);
        ELSE
            PN_TRANSITIONS[PN_ARC_T[PN_K]].addFiringArc(PARC := ADR(PN_ARCS[PN_K]), PPLACE := ADR(PN_PLACES[PN_ARC_P[PN_K]]), DELTA := PN_ARC_W[PN_K]);
        END_IF;
    END_FOR;
    (* start: arc from switchable monitor mon_power, restricts while POWER is TRUE *)
    PN_TRANSITIONS[1].addEnablingArc(PARC := ADR(PN_ARCS[22]), PPLACE := ADR(PN_PLACES[6]), WEIGHT := 1, PGATE := ADR(POWER));
    FOR PN_K := 1 TO 6 DO
        PN_PLACES[PN_LINK_P[PN_K]].addConsumer(PLINK := ADR(PN_LINKS[PN_K]), PTRANS := ADR(PN_TRANSITIONS[PN_LINK_T[PN_K]]));
    END_FOR;
END_IF;
(* 0. first scan after a start (cold or warm): every edge memory takes its signal's value, so a signal already TRUE is no event *)
IF NOT PN_STARTED THEN
    PN_STARTED := TRUE;
    PN_PLACES[1].setInitialMarking(M0 := Marking.idle, MAX_MARKING := 2147483647);
    PN_PLACES[2].setInitialMarking(M0 := Marking.busy, MAX_MARKING := 2147483647);
    PN_PLACES[3].setInitialMarking(M0 := Marking.done, MAX_MARKING := 2147483647);
    PN_PLACES[4].setInitialMarking(M0 := Marking.stock, MAX_MARKING := 2147483647);
    PN_PLACES[5].setInitialMarking(M0 := Marking.mon_cap, MAX_MARKING := 2147483647);
    PN_PLACES[6].setInitialMarking(M0 := Marking.mon_power, MAX_MARKING := 2147483647);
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
                PN_PLACES[1].setInitialMarking(M0 := Marking.idle, MAX_MARKING := 2147483647);
                PN_PLACES[2].setInitialMarking(M0 := Marking.busy, MAX_MARKING := 2147483647);
                PN_PLACES[3].setInitialMarking(M0 := Marking.done, MAX_MARKING := 2147483647);
                PN_PLACES[4].setInitialMarking(M0 := Marking.stock, MAX_MARKING := 2147483647);
                PN_PLACES[5].setInitialMarking(M0 := Marking.mon_cap, MAX_MARKING := 2147483647);
                PN_PLACES[6].setInitialMarking(M0 := Marking.mon_power, MAX_MARKING := 2147483647);
                FaultsLatched := PN_NO_FAULTS;
                FAULT_ACTIVE := FALSE;
                FAULT_COUNT := 0;
                OVERFLOW := FALSE;
                PN_TMR[1](IN := FALSE);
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
            FOR PN_K := 1 TO 5 DO
                IF PN_T_ARMED[PN_K] THEN
                    PN_TRANSITIONS[PN_K].markCandidate();
                END_IF;
            END_FOR;
        END_IF;
    END_IF;
    IF ENABLE &lt;&gt; PN_MEM_ENABLE THEN
        PN_MEM_ENABLE := ENABLE;
        IF ENABLE THEN
            FOR PN_K := 1 TO 5 DO
                IF PN_T_ARMED[PN_K] THEN
                    PN_TRANSITIONS[PN_K].markCandidate();
                END_IF;
            END_FOR;
        END_IF;
    END_IF;
END_IF;
(* 1. events: a changed signal, guard or switch marks the transitions it may fire *)
IF (DRV1.RUNOK &lt;&gt; PN_MEM[1]) OR (LOW &lt;&gt; PN_MEM[2]) OR (GO &lt;&gt; PN_MEM[3]) OR (POWER &lt;&gt; PN_MEM[4]) THEN
    IF DRV1.RUNOK &lt;&gt; PN_MEM[1] THEN
        PN_MEM[1] := DRV1.RUNOK;
        IF DRV1.RUNOK THEN
            PN_TRANSITIONS[2].markCandidate();
        END_IF;
    END_IF;
    IF LOW &lt;&gt; PN_MEM[2] THEN
        PN_MEM[2] := LOW;
        IF LOW THEN
            PN_TRANSITIONS[4].markCandidate();
        END_IF;
    END_IF;
    IF GO &lt;&gt; PN_MEM[3] THEN
        PN_MEM[3] := GO;
        IF GO THEN
            PN_TRANSITIONS[1].markCandidate();
        END_IF;
    END_IF;
    IF POWER &lt;&gt; PN_MEM[4] THEN
        PN_MEM[4] := POWER;
        IF NOT POWER THEN
            PN_TRANSITIONS[1].markCandidate();
        END_IF;
    END_IF;
END_IF;
(* 2. uncontrollable phase: triggered and enabled fires; a rising edge that finds the transition disabled is a FAULT *)
IF PN_ANY_U THEN
    PN_ANY_U := FALSE;
    IF PN_CG_U[1] THEN
        PN_CG_U[1] := FALSE;
        (* t2 finish [uncontrollable, priority 1, rising DRV1.RUNOK]: pre busy*1; post done*1, mon_cap*1 *)
        IF PN_TRANSITIONS[2].CANDIDATE THEN
            PN_TRANSITIONS[2].CANDIDATE := FALSE;
            IF PN_TRANSITIONS[2].enabled() THEN
                IF PN_TRANSITIONS[2].fire() THEN
                    Marking.busy := PN_PLACES[2].MARKING;
                    Marking.done := PN_PLACES[3].MARKING;
                    Marking.mon_cap := PN_PLACES[5].MARKING;
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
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
        IF PN_TRANSITIONS[4].CANDIDATE THEN
            PN_TRANSITIONS[4].CANDIDATE := FALSE;
            IF LOW AND PN_TRANSITIONS[4].enabled() THEN
                IF PN_TRANSITIONS[4].fire() THEN
                    Marking.idle := PN_PLACES[1].MARKING;
                    Marking.stock := PN_PLACES[4].MARKING;
                    PN_TRANSITIONS[4].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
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
        IF PN_TRANSITIONS[3].CANDIDATE OR PN_TIMING[1] THEN
            PN_TRANSITIONS[3].CANDIDATE := FALSE;
            PN_TIMING[1] := PN_TRANSITIONS[3].enabled();
            PN_TMR[1](IN := PN_TIMING[1], PT := T#50ms);
            IF PN_TMR[1].Q THEN
                PN_TMR[1](IN := FALSE, PT := T#50ms);
                PN_TIMING[1] := FALSE;
                IF PN_TRANSITIONS[3].fire() THEN
                    Marking.idle := PN_PLACES[1].MARKING;
                    Marking.done := PN_PLACES[3].MARKING;
                    Marking.mon_power := PN_PLACES[6].MARKING;
                    PN_TRANSITIONS[3].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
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
        IF PN_TRANSITIONS[5].CANDIDATE THEN
            PN_TRANSITIONS[5].CANDIDATE := FALSE;
            deliver := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND PN_TRANSITIONS[5].enabled() THEN
                IF PN_TRANSITIONS[5].fire() THEN
                    Marking.done := PN_PLACES[3].MARKING;
                    Marking.stock := PN_PLACES[4].MARKING;
                    Marking.mon_power := PN_PLACES[6].MARKING;
                    deliver := TRUE;
                    PN_TRANSITIONS[5].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
        (* t1 start [controllable, priority 0, guard GO]: pre idle*1, mon_cap*1, mon_power*1; post busy*1 *)
        IF PN_TRANSITIONS[1].CANDIDATE THEN
            PN_TRANSITIONS[1].CANDIDATE := FALSE;
            start := FALSE;
            IF ENABLE AND NOT FAULT_ACTIVE AND NOT PN_REQ_LAST[1] AND GO AND PN_TRANSITIONS[1].enabled() THEN
                IF PN_TRANSITIONS[1].fire() THEN
                    Marking.idle := PN_PLACES[1].MARKING;
                    Marking.busy := PN_PLACES[2].MARKING;
                    Marking.mon_cap := PN_PLACES[5].MARKING;
                    Marking.mon_power := PN_PLACES[6].MARKING;
                    start := TRUE;
                    PN_TRANSITIONS[1].markCandidate();
                ELSE
                    OVERFLOW := TRUE;  (* refused: a marking would overflow *)
                    FAULT_COUNT := FAULT_COUNT + 1;
                END_IF;
            END_IF;
        END_IF;
    END_IF;
END_IF;
(* 5. FB calls: a service FB runs when a request pin is TRUE, in the call after (the pin FALSE, so the next request is an edge of its own) and while a service is running *)
IF start OR PN_REQ_LAST[1] OR (DRV1.NSERVICES &gt; 0) THEN
    IF PN_REQ_LAST[1] THEN
        PN_TRANSITIONS[1].markCandidate();
    END_IF;
    PN_REQ_LAST[1] := start;
    DRV1(REQ_RUN := PN_REQ_LAST[1]);
END_IF;</xhtml>
          </ST>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/interfaceasplaintext" handleUnknown="implementation">
            <InterfaceAsPlainText>
              <xhtml xmlns="http://www.w3.org/1999/xhtml">(* Generated by pn2plc 0.1.0 - do not edit, regenerate from the net.
   Net: cell
   Input: (not from a file)
   Target: codesys; style: oop; alloc: static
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
       VAR_INPUT PTAXIS : POINTER TO AXIS - pointer to the bound instance, set by the initialiser and re-assigned
           every scan (DRV1: AX1)
       VAR_INPUT SPEED : ANY_INT - parameter, set by the instance's initialiser (DRV1: 1500)
       VAR_OUTPUT RUNOK : BOOL - completion: fires its transition (finish: rising edge)
       VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0 the program keeps calling the FB and RESET waits
           (unless generated with --reset-while-running)
     FUNCTION_BLOCK AXIS (instances AX1)
       (no pins used: declared only) *)
PROGRAM CELL_COORDINATION
VAR_INPUT
    ENABLE : BOOL := TRUE; (* FALSE: no request fires (TRUE when not connected) *)
    RESET : BOOL; (* rising edge: the coordination starts again from the initial marking *)
    ACK : BOOL; (* rising edge: clears the latched faults *)
    LOW : BOOL;
    GO : BOOL;
    POWER : BOOL;
END_VAR
VAR_OUTPUT RETAIN
    Marking : CELL_MARKING; (* the marking, one member per place *)
END_VAR
VAR_OUTPUT
    FaultsLatched : CELL_FAULTS; (* TRUE from a fault until a rising edge of ACK *)
    FAULT_ACTIVE : BOOL; (* some fault is latched *)
    FAULT_COUNT : UDINT; (* faults since the last cold start or RESET *)
    deliver : BOOL; (* request of deliver *)
    Faults : CELL_FAULTS; (* TRUE for one scan: a rising event found its transition disabled *)
    RESET_REFUSED : BOOL; (* TRUE for one scan: RESET came while a service ran *)
    OVERFLOW : BOOL; (* latched: a firing was refused, a marking would overflow *)
END_VAR
VAR
    start : BOOL; (* request of start *)
    PN_STARTED : BOOL; (* FALSE in the first scan after a start (not retained) *)
    PN_PULSED : BOOL; (* a one-scan output is TRUE: end it in the next scan *)
    PN_MEM_RESET : BOOL; (* value of RESET in the previous scan *)
    PN_MEM_ACK : BOOL; (* value of ACK in the previous scan *)
    PN_MEM_ENABLE : BOOL := TRUE; (* value of ENABLE in the previous scan *)
    PN_M0 : CELL_MARKING; (* the initial marking (its members' initial values): what RESET restores *)
    PN_PLACES : ARRAY[1..6] OF PN_PLACE; (* the places; Marking shows their markings by name *)
    PN_TRANSITIONS : ARRAY[1..5] OF PN_TRANSITION;
    PN_ANY_U : BOOL := TRUE;
    PN_CG_U : ARRAY[1..1] OF BOOL := [TRUE];
    PN_ANY_T : BOOL := TRUE;
    PN_CG_T : ARRAY[1..1] OF BOOL := [TRUE];
    PN_ANY_C : BOOL := TRUE;
    PN_CG_C : ARRAY[1..1] OF BOOL := [TRUE];
    PN_LINKED_AT : POINTER TO PN_TRANSITION; (* where PN_TRANSITIONS was when the lists were built *)
    PN_ARCS : ARRAY[1..22] OF PN_ARC; (* arc list nodes *)
    PN_LINKS : ARRAY[1..6] OF PN_LINK; (* consumer list nodes *)
    PN_MEM : ARRAY[1..4] OF BOOL; (* value of each watched input in the previous scan *)
    PN_TMR : ARRAY[1..1] OF TON; (* one on-delay timer per timed transition *)
    PN_TIMING : ARRAY[1..1] OF BOOL; (* timer running *)
    PN_NO_FAULTS : CELL_FAULTS; (* all FALSE: ends the pulses of Faults, and clears the latches, in one assignment *)
    PN_K : DINT;
END_VAR
VAR RETAIN
    AX1 : AXIS;
    DRV1 : DRIVE := (PTAXIS := ADR(AX1), SPEED := 1500);
    PN_REQ_LAST : ARRAY[1..1] OF BOOL; (* each request pin's value at the FB's last call: TRUE holds its next request back *)
END_VAR
VAR CONSTANT
    PN_T_PHASE : ARRAY[1..5] OF SINT := [3, 1, 2, 1, 3]; (* 1 uncontrollable, 2 timed, 3 controllable *)
    PN_T_GROUP : ARRAY[1..5] OF DINT := [5(1)];
    PN_T_ARMED : ARRAY[1..5] OF BOOL := [TRUE, FALSE, 3(TRUE)];
    PN_ARC_T : ARRAY[1..21] OF DINT := [6(1), 4(2), 4(3), 3(4), 4(5)];
    PN_ARC_P : ARRAY[1..21] OF DINT := [1, 5, 1, 2, 5, 6, 2(2), 3, 5, 3, 1, 3, 6, 4, 1, 4, 2(3), 4, 6];
    PN_ARC_W : ARRAY[1..21] OF DINT := [2(1), -1, 1, 2(-1), 1, -1, 4(1), -1, 1, 2, 1, -2, 1, -1, 3, 1]; (* enabling: Pre weight; firing: Post - Pre *)
    PN_ARC_KIND : ARRAY[1..21] OF SINT := [2(1), 4(2), 1, 3(2), 1, 3(2), 1, 2(2), 1, 3(2)]; (* 1 enabling, 2 firing *)
    PN_LINK_P : ARRAY[1..6] OF DINT := [1, 2(3), 4, 5, 6];
    PN_LINK_T : ARRAY[1..6] OF DINT := [1, 3, 5, 4, 2(1)];
END_VAR</xhtml>
            </InterfaceAsPlainText>
          </data>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>d19ff9be-9323-5c81-b8e9-bc6697f86b69</ObjectId>
          </data>
        </addData>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations />
  </instances>
  <addData>
    <data name="http://www.3s-software.com/plcopenxml/projectstructure" handleUnknown="discard">
      <ProjectStructure>
        <Object Name="CELL_MARKING" ObjectId="c8516a66-e352-527a-8bcb-dba48c5f26b4" />
        <Object Name="CELL_FAULTS" ObjectId="8d9a6832-264f-57a2-8b7e-864943c2e93e" />
        <Object Name="PN_MARKING" ObjectId="02f85ad0-92fe-50ad-a728-70059ef63f4c" />
        <Object Name="PN_ARC" ObjectId="495b371f-8d36-55bb-a5c5-d123f9547df6" />
        <Object Name="PN_LINK" ObjectId="236be432-1f89-566f-ac4b-0df34cfc3687" />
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
        <Object Name="CELL_COORDINATION" ObjectId="d19ff9be-9323-5c81-b8e9-bc6697f86b69" />
      </ProjectStructure>
    </data>
  </addData>
</project>
