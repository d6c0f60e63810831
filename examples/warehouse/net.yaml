# Generated from layout.yaml by pn2plc.sim.warehouse_net (see examples/warehouse/README.md);
# edit the layout and regenerate: python examples/warehouse/build_net.py
name: warehouse
places:
- {name: boot, marking: 1, label: start-up}
- {name: joining_A1}
- {name: joining_A2}
- {name: joining_A3}
- {name: joining_A4}
- {name: joining_AL}
- {name: joining_B1}
- {name: joining_B2}
- {name: joining_B3}
- {name: joining_B4}
- {name: joining_B5}
- {name: joining_B6}
- {name: joining_B7}
- {name: joining_B8}
- {name: joining_B9}
- {name: joining_B10}
- {name: joining_B11}
- {name: joining_BL}
- {name: joining_C1}
- {name: joining_C2}
- {name: joining_C3}
- {name: joining_C4}
- {name: joining_CL}
- {name: joined_A1}
- {name: joined_A2}
- {name: joined_A3}
- {name: joined_A4}
- {name: joined_AL}
- {name: joined_B1}
- {name: joined_B2}
- {name: joined_B3}
- {name: joined_B4}
- {name: joined_B5}
- {name: joined_B6}
- {name: joined_B7}
- {name: joined_B8}
- {name: joined_B9}
- {name: joined_B10}
- {name: joined_B11}
- {name: joined_BL}
- {name: joined_C1}
- {name: joined_C2}
- {name: joined_C3}
- {name: joined_C4}
- {name: joined_CL}
- {name: A1_clear, label: the input point can take an SU}
- {name: infeed_open, label: the infeed may bring the next SU}
- {name: waiting, label: 'an SU on the input point, identified'}
- {name: searching, label: path search running}
- {name: at_A1, label: an SU tracked on A1}
- {name: at_A2, label: an SU tracked on A2}
- {name: at_A3, label: an SU tracked on A3}
- {name: at_A4, label: an SU tracked on A4}
- {name: at_AL, label: an SU tracked on AL}
- {name: at_B1, label: an SU tracked on B1}
- {name: at_B2, label: an SU tracked on B2}
- {name: at_B3, label: an SU tracked on B3}
- {name: at_B4, label: an SU tracked on B4}
- {name: at_B5, label: an SU tracked on B5}
- {name: at_B6, label: an SU tracked on B6}
- {name: at_B7, label: an SU tracked on B7}
- {name: at_B8, label: an SU tracked on B8}
- {name: at_B9, label: an SU tracked on B9}
- {name: at_B10, label: an SU tracked on B10}
- {name: at_B11, label: an SU tracked on B11}
- {name: at_BL, label: an SU tracked on BL}
- {name: at_C1, label: an SU tracked on C1}
- {name: at_C2, label: an SU tracked on C2}
- {name: at_C3, label: an SU tracked on C3}
- {name: at_C4, label: an SU tracked on C4}
- {name: at_CL, label: an SU tracked on CL}
- {name: mv_AL_A2, label: SU handed over from AL to A2}
- {name: mv_A2_AL, label: SU handed over from A2 to AL}
- {name: mv_AL_A3, label: SU handed over from AL to A3}
- {name: mv_A3_AL, label: SU handed over from A3 to AL}
- {name: mv_AL_A4, label: SU handed over from AL to A4}
- {name: mv_A4_AL, label: SU handed over from A4 to AL}
- {name: mv_A2_B2, label: SU handed over from A2 to B2}
- {name: mv_B2_A2, label: SU handed over from B2 to A2}
- {name: mv_A4_B3, label: SU handed over from A4 to B3}
- {name: mv_B3_A4, label: SU handed over from B3 to A4}
- {name: mv_B1_BL, label: SU handed over from B1 to BL}
- {name: mv_BL_B1, label: SU handed over from BL to B1}
- {name: mv_B2_BL, label: SU handed over from B2 to BL}
- {name: mv_BL_B2, label: SU handed over from BL to B2}
- {name: mv_B3_BL, label: SU handed over from B3 to BL}
- {name: mv_BL_B3, label: SU handed over from BL to B3}
- {name: mv_B3_B4, label: SU handed over from B3 to B4}
- {name: mv_B4_B3, label: SU handed over from B4 to B3}
- {name: mv_B3_B5, label: SU handed over from B3 to B5}
- {name: mv_B5_B3, label: SU handed over from B5 to B3}
- {name: mv_BL_B7, label: SU handed over from BL to B7}
- {name: mv_B7_BL, label: SU handed over from B7 to BL}
- {name: mv_BL_B8, label: SU handed over from BL to B8}
- {name: mv_B8_BL, label: SU handed over from B8 to BL}
- {name: mv_BL_B9, label: SU handed over from BL to B9}
- {name: mv_B9_BL, label: SU handed over from B9 to BL}
- {name: mv_B7_B11, label: SU handed over from B7 to B11}
- {name: mv_B11_B7, label: SU handed over from B11 to B7}
- {name: mv_B8_B10, label: SU handed over from B8 to B10}
- {name: mv_B10_B8, label: SU handed over from B10 to B8}
- {name: mv_B9_B6, label: SU handed over from B9 to B6}
- {name: mv_B6_B9, label: SU handed over from B6 to B9}
- {name: mv_B7_C1, label: SU handed over from B7 to C1}
- {name: mv_C1_B7, label: SU handed over from C1 to B7}
- {name: mv_B8_C2, label: SU handed over from B8 to C2}
- {name: mv_C2_B8, label: SU handed over from C2 to B8}
- {name: mv_B9_C3, label: SU handed over from B9 to C3}
- {name: mv_C3_B9, label: SU handed over from C3 to B9}
- {name: mv_C1_CL, label: SU handed over from C1 to CL}
- {name: mv_CL_C1, label: SU handed over from CL to C1}
- {name: mv_C2_CL, label: SU handed over from C2 to CL}
- {name: mv_CL_C2, label: SU handed over from CL to C2}
- {name: mv_C3_CL, label: SU handed over from C3 to CL}
- {name: mv_CL_C3, label: SU handed over from CL to C3}
- {name: mv_C4_CL, label: SU handed over from C4 to CL}
- {name: mv_CL_C4, label: SU handed over from CL to C4}
- {name: mv_A1_B1, label: SU handed over from A1 to B1}
- {name: mv_A1_AL, label: SU handed over from A1 to AL}
transitions:
- name: START
  pre: {boot: 1}
  post: {joining_A1: 1, joining_A2: 1, joining_A3: 1, joining_A4: 1, joining_AL: 1, joining_B1: 1, joining_B2: 1,
    joining_B3: 1, joining_B4: 1, joining_B5: 1, joining_B6: 1, joining_B7: 1, joining_B8: 1, joining_B9: 1, joining_B10: 1,
    joining_B11: 1, joining_BL: 1, joining_C1: 1, joining_C2: 1, joining_C3: 1, joining_C4: 1, joining_CL: 1}
  request: [A1.INIT, A2.INIT, A3.INIT, A4.INIT, AL.INIT, B1.INIT, B2.INIT, B3.INIT, B4.INIT, B5.INIT, B6.INIT, B7.INIT,
    B8.INIT, B9.INIT, B10.INIT, B11.INIT, BL.INIT, C1.INIT, C2.INIT, C3.INIT, C4.INIT, CL.INIT]
- name: JOINED_A1
  kind: uncontrollable
  pre: {joining_A1: 1}
  post: {joined_A1: 1}
  event: A1.INITOK
- name: JOINED_A2
  kind: uncontrollable
  pre: {joining_A2: 1}
  post: {joined_A2: 1}
  event: A2.INITOK
- name: JOINED_A3
  kind: uncontrollable
  pre: {joining_A3: 1}
  post: {joined_A3: 1}
  event: A3.INITOK
- name: JOINED_A4
  kind: uncontrollable
  pre: {joining_A4: 1}
  post: {joined_A4: 1}
  event: A4.INITOK
- name: JOINED_AL
  kind: uncontrollable
  pre: {joining_AL: 1}
  post: {joined_AL: 1}
  event: AL.INITOK
- name: JOINED_B1
  kind: uncontrollable
  pre: {joining_B1: 1}
  post: {joined_B1: 1}
  event: B1.INITOK
- name: JOINED_B2
  kind: uncontrollable
  pre: {joining_B2: 1}
  post: {joined_B2: 1}
  event: B2.INITOK
- name: JOINED_B3
  kind: uncontrollable
  pre: {joining_B3: 1}
  post: {joined_B3: 1}
  event: B3.INITOK
- name: JOINED_B4
  kind: uncontrollable
  pre: {joining_B4: 1}
  post: {joined_B4: 1}
  event: B4.INITOK
- name: JOINED_B5
  kind: uncontrollable
  pre: {joining_B5: 1}
  post: {joined_B5: 1}
  event: B5.INITOK
- name: JOINED_B6
  kind: uncontrollable
  pre: {joining_B6: 1}
  post: {joined_B6: 1}
  event: B6.INITOK
- name: JOINED_B7
  kind: uncontrollable
  pre: {joining_B7: 1}
  post: {joined_B7: 1}
  event: B7.INITOK
- name: JOINED_B8
  kind: uncontrollable
  pre: {joining_B8: 1}
  post: {joined_B8: 1}
  event: B8.INITOK
- name: JOINED_B9
  kind: uncontrollable
  pre: {joining_B9: 1}
  post: {joined_B9: 1}
  event: B9.INITOK
- name: JOINED_B10
  kind: uncontrollable
  pre: {joining_B10: 1}
  post: {joined_B10: 1}
  event: B10.INITOK
- name: JOINED_B11
  kind: uncontrollable
  pre: {joining_B11: 1}
  post: {joined_B11: 1}
  event: B11.INITOK
- name: JOINED_BL
  kind: uncontrollable
  pre: {joining_BL: 1}
  post: {joined_BL: 1}
  event: BL.INITOK
- name: JOINED_C1
  kind: uncontrollable
  pre: {joining_C1: 1}
  post: {joined_C1: 1}
  event: C1.INITOK
- name: JOINED_C2
  kind: uncontrollable
  pre: {joining_C2: 1}
  post: {joined_C2: 1}
  event: C2.INITOK
- name: JOINED_C3
  kind: uncontrollable
  pre: {joining_C3: 1}
  post: {joined_C3: 1}
  event: C3.INITOK
- name: JOINED_C4
  kind: uncontrollable
  pre: {joining_C4: 1}
  post: {joined_C4: 1}
  event: C4.INITOK
- name: JOINED_CL
  kind: uncontrollable
  pre: {joining_CL: 1}
  post: {joined_CL: 1}
  event: CL.INITOK
- name: READY
  pre: {joined_A1: 1, joined_A2: 1, joined_A3: 1, joined_A4: 1, joined_AL: 1, joined_B1: 1, joined_B2: 1, joined_B3: 1,
    joined_B4: 1, joined_B5: 1, joined_B6: 1, joined_B7: 1, joined_B8: 1, joined_B9: 1, joined_B10: 1, joined_B11: 1,
    joined_BL: 1, joined_C1: 1, joined_C2: 1, joined_C3: 1, joined_C4: 1, joined_CL: 1}
  post: {A1_clear: 1}
- name: ADMIT
  pre: {A1_clear: 1}
  post: {infeed_open: 1}
- name: ARRIVE
  kind: uncontrollable
  pre: {infeed_open: 1}
  post: {waiting: 1}
  event: A1.OCCUPIED
- name: REQ_SEARCH
  pre: {waiting: 1}
  post: {searching: 1}
  request: A1.REQ_SEARCH
- name: END_SEARCH
  kind: uncontrollable
  pre: {searching: 1}
  post: {at_A1: 1}
  event: A1.SEARCHOK
- name: RETRY_SEARCH
  pre: {at_A1: 1}
  post: {waiting: 1}
  guard: A1.NO_ROUTE
- name: GO_AL_A2
  pre: {at_AL: 1}
  post: {mv_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_A2_AL
  pre: {at_A2: 1}
  post: {mv_A2_AL: 1}
  request: A2.REQ_DELIVER1
  guard: A2.NEXT_1
- name: GO_AL_A3
  pre: {at_AL: 1}
  post: {mv_AL_A3: 1}
  request: AL.REQ_DELIVER2
  guard: AL.NEXT_2
- name: GO_A3_AL
  pre: {at_A3: 1}
  post: {mv_A3_AL: 1}
  request: A3.REQ_DELIVER1
  guard: A3.NEXT_1
- name: GO_AL_A4
  pre: {at_AL: 1}
  post: {mv_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_A4_AL
  pre: {at_A4: 1}
  post: {mv_A4_AL: 1}
  request: A4.REQ_DELIVER1
  guard: A4.NEXT_1
- name: GO_A2_B2
  pre: {at_A2: 1}
  post: {mv_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_B2_A2
  pre: {at_B2: 1}
  post: {mv_B2_A2: 1}
  request: B2.REQ_DELIVER1
  guard: B2.NEXT_1
- name: GO_A4_B3
  pre: {at_A4: 1}
  post: {mv_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_B3_A4
  pre: {at_B3: 1}
  post: {mv_B3_A4: 1}
  request: B3.REQ_DELIVER1
  guard: B3.NEXT_1
- name: GO_B1_BL
  pre: {at_B1: 1}
  post: {mv_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_BL_B1
  pre: {at_BL: 1}
  post: {mv_BL_B1: 1}
  request: BL.REQ_DELIVER1
  guard: BL.NEXT_1
- name: GO_B2_BL
  pre: {at_B2: 1}
  post: {mv_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_BL_B2
  pre: {at_BL: 1}
  post: {mv_BL_B2: 1}
  request: BL.REQ_DELIVER2
  guard: BL.NEXT_2
- name: GO_B3_BL
  pre: {at_B3: 1}
  post: {mv_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_BL_B3
  pre: {at_BL: 1}
  post: {mv_BL_B3: 1}
  request: BL.REQ_DELIVER3
  guard: BL.NEXT_3
- name: GO_B3_B4
  pre: {at_B3: 1}
  post: {mv_B3_B4: 1}
  request: B3.REQ_DELIVER3
  guard: B3.NEXT_3
- name: GO_B4_B3
  pre: {at_B4: 1}
  post: {mv_B4_B3: 1}
  request: B4.REQ_DELIVER1
  guard: B4.NEXT_1
- name: GO_B3_B5
  pre: {at_B3: 1}
  post: {mv_B3_B5: 1}
  request: B3.REQ_DELIVER4
  guard: B3.NEXT_4
- name: GO_B5_B3
  pre: {at_B5: 1}
  post: {mv_B5_B3: 1}
  request: B5.REQ_DELIVER1
  guard: B5.NEXT_1
- name: GO_BL_B7
  pre: {at_BL: 1}
  post: {mv_BL_B7: 1}
  request: BL.REQ_DELIVER4
  guard: BL.NEXT_4
- name: GO_B7_BL
  pre: {at_B7: 1}
  post: {mv_B7_BL: 1}
  request: B7.REQ_DELIVER1
  guard: B7.NEXT_1
- name: GO_BL_B8
  pre: {at_BL: 1}
  post: {mv_BL_B8: 1}
  request: BL.REQ_DELIVER5
  guard: BL.NEXT_5
- name: GO_B8_BL
  pre: {at_B8: 1}
  post: {mv_B8_BL: 1}
  request: B8.REQ_DELIVER1
  guard: B8.NEXT_1
- name: GO_BL_B9
  pre: {at_BL: 1}
  post: {mv_BL_B9: 1}
  request: BL.REQ_DELIVER6
  guard: BL.NEXT_6
- name: GO_B9_BL
  pre: {at_B9: 1}
  post: {mv_B9_BL: 1}
  request: B9.REQ_DELIVER1
  guard: B9.NEXT_1
- name: GO_B7_B11
  pre: {at_B7: 1}
  post: {mv_B7_B11: 1}
  request: B7.REQ_DELIVER2
  guard: B7.NEXT_2
- name: GO_B11_B7
  pre: {at_B11: 1}
  post: {mv_B11_B7: 1}
  request: B11.REQ_DELIVER1
  guard: B11.NEXT_1
- name: GO_B8_B10
  pre: {at_B8: 1}
  post: {mv_B8_B10: 1}
  request: B8.REQ_DELIVER2
  guard: B8.NEXT_2
- name: GO_B10_B8
  pre: {at_B10: 1}
  post: {mv_B10_B8: 1}
  request: B10.REQ_DELIVER1
  guard: B10.NEXT_1
- name: GO_B9_B6
  pre: {at_B9: 1}
  post: {mv_B9_B6: 1}
  request: B9.REQ_DELIVER2
  guard: B9.NEXT_2
- name: GO_B6_B9
  pre: {at_B6: 1}
  post: {mv_B6_B9: 1}
  request: B6.REQ_DELIVER1
  guard: B6.NEXT_1
- name: GO_B7_C1
  pre: {at_B7: 1}
  post: {mv_B7_C1: 1}
  request: B7.REQ_DELIVER3
  guard: B7.NEXT_3
- name: GO_C1_B7
  pre: {at_C1: 1}
  post: {mv_C1_B7: 1}
  request: C1.REQ_DELIVER1
  guard: C1.NEXT_1
- name: GO_B8_C2
  pre: {at_B8: 1}
  post: {mv_B8_C2: 1}
  request: B8.REQ_DELIVER3
  guard: B8.NEXT_3
- name: GO_C2_B8
  pre: {at_C2: 1}
  post: {mv_C2_B8: 1}
  request: C2.REQ_DELIVER1
  guard: C2.NEXT_1
- name: GO_B9_C3
  pre: {at_B9: 1}
  post: {mv_B9_C3: 1}
  request: B9.REQ_DELIVER3
  guard: B9.NEXT_3
- name: GO_C3_B9
  pre: {at_C3: 1}
  post: {mv_C3_B9: 1}
  request: C3.REQ_DELIVER1
  guard: C3.NEXT_1
- name: GO_C1_CL
  pre: {at_C1: 1}
  post: {mv_C1_CL: 1}
  request: C1.REQ_DELIVER2
  guard: C1.NEXT_2
- name: GO_CL_C1
  pre: {at_CL: 1}
  post: {mv_CL_C1: 1}
  request: CL.REQ_DELIVER1
  guard: CL.NEXT_1
- name: GO_C2_CL
  pre: {at_C2: 1}
  post: {mv_C2_CL: 1}
  request: C2.REQ_DELIVER2
  guard: C2.NEXT_2
- name: GO_CL_C2
  pre: {at_CL: 1}
  post: {mv_CL_C2: 1}
  request: CL.REQ_DELIVER2
  guard: CL.NEXT_2
- name: GO_C3_CL
  pre: {at_C3: 1}
  post: {mv_C3_CL: 1}
  request: C3.REQ_DELIVER2
  guard: C3.NEXT_2
- name: GO_CL_C3
  pre: {at_CL: 1}
  post: {mv_CL_C3: 1}
  request: CL.REQ_DELIVER3
  guard: CL.NEXT_3
- name: GO_C4_CL
  pre: {at_C4: 1}
  post: {mv_C4_CL: 1}
  request: C4.REQ_DELIVER1
  guard: C4.NEXT_1
- name: GO_CL_C4
  pre: {at_CL: 1}
  post: {mv_CL_C4: 1}
  request: CL.REQ_DELIVER4
  guard: CL.NEXT_4
- name: GO_A1_B1
  pre: {at_A1: 1}
  post: {mv_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_A1_AL
  pre: {at_A1: 1}
  post: {mv_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: END_AL_A2
  kind: uncontrollable
  pre: {mv_AL_A2: 1}
  post: {at_A2: 1}
  event: AL.DELIVER1OK
- name: END_A2_AL
  kind: uncontrollable
  pre: {mv_A2_AL: 1}
  post: {at_AL: 1}
  event: A2.DELIVER1OK
- name: END_AL_A3
  kind: uncontrollable
  pre: {mv_AL_A3: 1}
  post: {at_A3: 1}
  event: AL.DELIVER2OK
- name: END_A3_AL
  kind: uncontrollable
  pre: {mv_A3_AL: 1}
  post: {at_AL: 1}
  event: A3.DELIVER1OK
- name: END_AL_A4
  kind: uncontrollable
  pre: {mv_AL_A4: 1}
  post: {at_A4: 1}
  event: AL.DELIVER3OK
- name: END_A4_AL
  kind: uncontrollable
  pre: {mv_A4_AL: 1}
  post: {at_AL: 1}
  event: A4.DELIVER1OK
- name: END_A2_B2
  kind: uncontrollable
  pre: {mv_A2_B2: 1}
  post: {at_B2: 1}
  event: A2.DELIVER2OK
- name: END_B2_A2
  kind: uncontrollable
  pre: {mv_B2_A2: 1}
  post: {at_A2: 1}
  event: B2.DELIVER1OK
- name: END_A4_B3
  kind: uncontrollable
  pre: {mv_A4_B3: 1}
  post: {at_B3: 1}
  event: A4.DELIVER2OK
- name: END_B3_A4
  kind: uncontrollable
  pre: {mv_B3_A4: 1}
  post: {at_A4: 1}
  event: B3.DELIVER1OK
- name: END_B1_BL
  kind: uncontrollable
  pre: {mv_B1_BL: 1}
  post: {at_BL: 1}
  event: B1.DELIVER1OK
- name: END_BL_B1
  kind: uncontrollable
  pre: {mv_BL_B1: 1}
  post: {at_B1: 1}
  event: BL.DELIVER1OK
- name: END_B2_BL
  kind: uncontrollable
  pre: {mv_B2_BL: 1}
  post: {at_BL: 1}
  event: B2.DELIVER2OK
- name: END_BL_B2
  kind: uncontrollable
  pre: {mv_BL_B2: 1}
  post: {at_B2: 1}
  event: BL.DELIVER2OK
- name: END_B3_BL
  kind: uncontrollable
  pre: {mv_B3_BL: 1}
  post: {at_BL: 1}
  event: B3.DELIVER2OK
- name: END_BL_B3
  kind: uncontrollable
  pre: {mv_BL_B3: 1}
  post: {at_B3: 1}
  event: BL.DELIVER3OK
- name: END_B3_B4
  kind: uncontrollable
  pre: {mv_B3_B4: 1}
  post: {at_B4: 1}
  event: B3.DELIVER3OK
- name: END_B4_B3
  kind: uncontrollable
  pre: {mv_B4_B3: 1}
  post: {at_B3: 1}
  event: B4.DELIVER1OK
- name: END_B3_B5
  kind: uncontrollable
  pre: {mv_B3_B5: 1}
  post: {at_B5: 1}
  event: B3.DELIVER4OK
- name: END_B5_B3
  kind: uncontrollable
  pre: {mv_B5_B3: 1}
  post: {at_B3: 1}
  event: B5.DELIVER1OK
- name: END_BL_B7
  kind: uncontrollable
  pre: {mv_BL_B7: 1}
  post: {at_B7: 1}
  event: BL.DELIVER4OK
- name: END_B7_BL
  kind: uncontrollable
  pre: {mv_B7_BL: 1}
  post: {at_BL: 1}
  event: B7.DELIVER1OK
- name: END_BL_B8
  kind: uncontrollable
  pre: {mv_BL_B8: 1}
  post: {at_B8: 1}
  event: BL.DELIVER5OK
- name: END_B8_BL
  kind: uncontrollable
  pre: {mv_B8_BL: 1}
  post: {at_BL: 1}
  event: B8.DELIVER1OK
- name: END_BL_B9
  kind: uncontrollable
  pre: {mv_BL_B9: 1}
  post: {at_B9: 1}
  event: BL.DELIVER6OK
- name: END_B9_BL
  kind: uncontrollable
  pre: {mv_B9_BL: 1}
  post: {at_BL: 1}
  event: B9.DELIVER1OK
- name: END_B7_B11
  kind: uncontrollable
  pre: {mv_B7_B11: 1}
  post: {at_B11: 1}
  event: B7.DELIVER2OK
- name: END_B11_B7
  kind: uncontrollable
  pre: {mv_B11_B7: 1}
  post: {at_B7: 1}
  event: B11.DELIVER1OK
- name: END_B8_B10
  kind: uncontrollable
  pre: {mv_B8_B10: 1}
  post: {at_B10: 1}
  event: B8.DELIVER2OK
- name: END_B10_B8
  kind: uncontrollable
  pre: {mv_B10_B8: 1}
  post: {at_B8: 1}
  event: B10.DELIVER1OK
- name: END_B9_B6
  kind: uncontrollable
  pre: {mv_B9_B6: 1}
  post: {at_B6: 1}
  event: B9.DELIVER2OK
- name: END_B6_B9
  kind: uncontrollable
  pre: {mv_B6_B9: 1}
  post: {at_B9: 1}
  event: B6.DELIVER1OK
- name: END_B7_C1
  kind: uncontrollable
  pre: {mv_B7_C1: 1}
  post: {at_C1: 1}
  event: B7.DELIVER3OK
- name: END_C1_B7
  kind: uncontrollable
  pre: {mv_C1_B7: 1}
  post: {at_B7: 1}
  event: C1.DELIVER1OK
- name: END_B8_C2
  kind: uncontrollable
  pre: {mv_B8_C2: 1}
  post: {at_C2: 1}
  event: B8.DELIVER3OK
- name: END_C2_B8
  kind: uncontrollable
  pre: {mv_C2_B8: 1}
  post: {at_B8: 1}
  event: C2.DELIVER1OK
- name: END_B9_C3
  kind: uncontrollable
  pre: {mv_B9_C3: 1}
  post: {at_C3: 1}
  event: B9.DELIVER3OK
- name: END_C3_B9
  kind: uncontrollable
  pre: {mv_C3_B9: 1}
  post: {at_B9: 1}
  event: C3.DELIVER1OK
- name: END_C1_CL
  kind: uncontrollable
  pre: {mv_C1_CL: 1}
  post: {at_CL: 1}
  event: C1.DELIVER2OK
- name: END_CL_C1
  kind: uncontrollable
  pre: {mv_CL_C1: 1}
  post: {at_C1: 1}
  event: CL.DELIVER1OK
- name: END_C2_CL
  kind: uncontrollable
  pre: {mv_C2_CL: 1}
  post: {at_CL: 1}
  event: C2.DELIVER2OK
- name: END_CL_C2
  kind: uncontrollable
  pre: {mv_CL_C2: 1}
  post: {at_C2: 1}
  event: CL.DELIVER2OK
- name: END_C3_CL
  kind: uncontrollable
  pre: {mv_C3_CL: 1}
  post: {at_CL: 1}
  event: C3.DELIVER2OK
- name: END_CL_C3
  kind: uncontrollable
  pre: {mv_CL_C3: 1}
  post: {at_C3: 1}
  event: CL.DELIVER3OK
- name: END_C4_CL
  kind: uncontrollable
  pre: {mv_C4_CL: 1}
  post: {at_CL: 1}
  event: C4.DELIVER1OK
- name: END_CL_C4
  kind: uncontrollable
  pre: {mv_CL_C4: 1}
  post: {at_C4: 1}
  event: CL.DELIVER4OK
- name: END_A1_B1
  kind: uncontrollable
  pre: {mv_A1_B1: 1}
  post: {at_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
- name: END_A1_AL
  kind: uncontrollable
  pre: {mv_A1_AL: 1}
  post: {at_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
- name: RETRIEVED_A3
  kind: uncontrollable
  pre: {at_A3: 1}
  post: {}
  event: A3.RETRIEVED
- name: RETRIEVED_A4
  kind: uncontrollable
  pre: {at_A4: 1}
  post: {}
  event: A4.RETRIEVED
- name: RETRIEVED_B4
  kind: uncontrollable
  pre: {at_B4: 1}
  post: {}
  event: B4.RETRIEVED
- name: RETRIEVED_B5
  kind: uncontrollable
  pre: {at_B5: 1}
  post: {}
  event: B5.RETRIEVED
- name: RETRIEVED_B6
  kind: uncontrollable
  pre: {at_B6: 1}
  post: {}
  event: B6.RETRIEVED
- name: RETRIEVED_B10
  kind: uncontrollable
  pre: {at_B10: 1}
  post: {}
  event: B10.RETRIEVED
- name: RETRIEVED_B11
  kind: uncontrollable
  pre: {at_B11: 1}
  post: {}
  event: B11.RETRIEVED
- name: RETRIEVED_C3
  kind: uncontrollable
  pre: {at_C3: 1}
  post: {}
  event: C3.RETRIEVED
- name: RETRIEVED_C4
  kind: uncontrollable
  pre: {at_C4: 1}
  post: {}
  event: C4.RETRIEVED
constraints:
- {name: seg_A2, expr: at_A2 + mv_AL_A2 + mv_A2_AL + mv_A2_B2 + mv_B2_A2 <= 1}
- {name: seg_A3, expr: at_A3 + mv_AL_A3 + mv_A3_AL <= 1}
- {name: seg_A4, expr: at_A4 + mv_AL_A4 + mv_A4_AL + mv_A4_B3 + mv_B3_A4 <= 1}
- {name: seg_AL, expr: at_AL + mv_AL_A2 + mv_A2_AL + mv_AL_A3 + mv_A3_AL + mv_AL_A4 + mv_A4_AL + mv_A1_AL <= 1}
- {name: seg_B1, expr: at_B1 + mv_B1_BL + mv_BL_B1 + mv_A1_B1 <= 1}
- {name: seg_B2, expr: at_B2 + mv_A2_B2 + mv_B2_A2 + mv_B2_BL + mv_BL_B2 <= 1}
- {name: seg_B3, expr: at_B3 + mv_A4_B3 + mv_B3_A4 + mv_B3_BL + mv_BL_B3 + mv_B3_B4 + mv_B4_B3 + mv_B3_B5 + mv_B5_B3
    <= 1}
- {name: seg_B4, expr: at_B4 + mv_B3_B4 + mv_B4_B3 <= 1}
- {name: seg_B5, expr: at_B5 + mv_B3_B5 + mv_B5_B3 <= 1}
- {name: seg_B6, expr: at_B6 + mv_B9_B6 + mv_B6_B9 <= 1}
- {name: seg_B7, expr: at_B7 + mv_BL_B7 + mv_B7_BL + mv_B7_B11 + mv_B11_B7 + mv_B7_C1 + mv_C1_B7 <= 1}
- {name: seg_B8, expr: at_B8 + mv_BL_B8 + mv_B8_BL + mv_B8_B10 + mv_B10_B8 + mv_B8_C2 + mv_C2_B8 <= 1}
- {name: seg_B9, expr: at_B9 + mv_BL_B9 + mv_B9_BL + mv_B9_B6 + mv_B6_B9 + mv_B9_C3 + mv_C3_B9 <= 1}
- {name: seg_B10, expr: at_B10 + mv_B8_B10 + mv_B10_B8 <= 1}
- {name: seg_B11, expr: at_B11 + mv_B7_B11 + mv_B11_B7 <= 1}
- {name: seg_BL, expr: at_BL + mv_B1_BL + mv_BL_B1 + mv_B2_BL + mv_BL_B2 + mv_B3_BL + mv_BL_B3 + mv_BL_B7 + mv_B7_BL
    + mv_BL_B8 + mv_B8_BL + mv_BL_B9 + mv_B9_BL <= 1}
- {name: seg_C1, expr: at_C1 + mv_B7_C1 + mv_C1_B7 + mv_C1_CL + mv_CL_C1 <= 1}
- {name: seg_C2, expr: at_C2 + mv_B8_C2 + mv_C2_B8 + mv_C2_CL + mv_CL_C2 <= 1}
- {name: seg_C3, expr: at_C3 + mv_B9_C3 + mv_C3_B9 + mv_C3_CL + mv_CL_C3 <= 1}
- {name: seg_C4, expr: at_C4 + mv_C4_CL + mv_CL_C4 <= 1}
- {name: seg_CL, expr: at_CL + mv_C1_CL + mv_CL_C1 + mv_C2_CL + mv_CL_C2 + mv_C3_CL + mv_CL_C3 + mv_C4_CL + mv_CL_C4
    <= 1}
instances:
  MAP: {type: WH_MAP, call: always}
  A1: {type: WH_INPUT, map: MAP, ID: 1, LENGTH: 150, LEVEL: 1, TO_1: 6, TO_2: 5}
  A2: {type: WH_CONVEYOR, map: MAP, ID: 2, LENGTH: 100, LEVEL: 2, FROM_1: 5, FROM_2: 7, TO_1: 5, TO_2: 7}
  A3: {type: WH_STORAGE, map: MAP, ID: 3, LENGTH: 100, LEVEL: 3, FROM_1: 5, TO_1: 5}
  A4: {type: WH_STORAGE, map: MAP, ID: 4, LENGTH: 100, LEVEL: 4, FROM_1: 5, FROM_2: 8, TO_1: 5, TO_2: 8}
  AL: {type: WH_ELEVATOR, map: MAP, ID: 5, LENGTH: 100, LEVEL: 1, FROM_1: 2, FROM_2: 3, FROM_3: 4, FROM_4: 1, TO_1: 2,
    TO_2: 3, TO_3: 4, PITCH: 50}
  B1: {type: WH_CONVEYOR, map: MAP, ID: 6, LENGTH: 350, LEVEL: 1, FROM_1: 17, FROM_2: 1, TO_1: 17}
  B2: {type: WH_CONVEYOR, map: MAP, ID: 7, LENGTH: 100, LEVEL: 2, FROM_1: 2, FROM_2: 17, TO_1: 2, TO_2: 17}
  B3: {type: WH_CONVEYOR, map: MAP, ID: 8, LENGTH: 200, LEVEL: 4, FROM_1: 4, FROM_2: 17, FROM_3: 9, FROM_4: 10,
    TO_1: 4, TO_2: 17, TO_3: 9, TO_4: 10}
  B4: {type: WH_STORAGE, map: MAP, ID: 9, LENGTH: 100, LEVEL: 4, FROM_1: 8, TO_1: 8}
  B5: {type: WH_STORAGE, map: MAP, ID: 10, LENGTH: 100, LEVEL: 4, FROM_1: 8, TO_1: 8}
  B6: {type: WH_STORAGE, map: MAP, ID: 11, LENGTH: 100, LEVEL: 3, FROM_1: 14, TO_1: 14}
  B7: {type: WH_DIVERTER, map: MAP, ID: 12, LENGTH: 100, LEVEL: 1, FROM_1: 17, FROM_2: 16, FROM_3: 18, TO_1: 17,
    TO_2: 16, TO_3: 18, DIVERT_AT: 60}
  B8: {type: WH_DIVERTER, map: MAP, ID: 13, LENGTH: 200, LEVEL: 2, FROM_1: 17, FROM_2: 15, FROM_3: 19, TO_1: 17,
    TO_2: 15, TO_3: 19, DIVERT_AT: 60}
  B9: {type: WH_CONVEYOR, map: MAP, ID: 14, LENGTH: 200, LEVEL: 3, FROM_1: 17, FROM_2: 11, FROM_3: 20, TO_1: 17,
    TO_2: 11, TO_3: 20}
  B10: {type: WH_STORAGE, map: MAP, ID: 15, LENGTH: 200, LEVEL: 2, FROM_1: 13, TO_1: 13}
  B11: {type: WH_STORAGE, map: MAP, ID: 16, LENGTH: 100, LEVEL: 1, FROM_1: 12, TO_1: 12}
  BL: {type: WH_ELEVATOR, map: MAP, ID: 17, LENGTH: 100, LEVEL: 2, FROM_1: 6, FROM_2: 7, FROM_3: 8, FROM_4: 12,
    FROM_5: 13, FROM_6: 14, TO_1: 6, TO_2: 7, TO_3: 8, TO_4: 12, TO_5: 13, TO_6: 14, PITCH: 50}
  C1: {type: WH_CONVEYOR, map: MAP, ID: 18, LENGTH: 100, LEVEL: 1, FROM_1: 12, FROM_2: 22, TO_1: 12, TO_2: 22}
  C2: {type: WH_CONVEYOR, map: MAP, ID: 19, LENGTH: 100, LEVEL: 2, FROM_1: 13, FROM_2: 22, TO_1: 13, TO_2: 22}
  C3: {type: WH_STORAGE, map: MAP, ID: 20, LENGTH: 100, LEVEL: 3, FROM_1: 14, FROM_2: 22, TO_1: 14, TO_2: 22}
  C4: {type: WH_STORAGE, map: MAP, ID: 21, LENGTH: 100, LEVEL: 4, FROM_1: 22, TO_1: 22}
  CL: {type: WH_ELEVATOR, map: MAP, ID: 22, LENGTH: 100, LEVEL: 4, FROM_1: 18, FROM_2: 19, FROM_3: 20, FROM_4: 21,
    TO_1: 18, TO_2: 19, TO_3: 20, TO_4: 21, PITCH: 50}
