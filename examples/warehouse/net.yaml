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
- {name: in_flight, marking: 2, label: SUs that may still be admitted (a stored SU gives its place back)}
- {name: infeed_open, label: the infeed may bring the next SU}
- {name: waiting, label: 'an SU on the input point, identified'}
- {name: searching, label: path search running}
- {name: routed, label: an SU on the input point with the route its search chose}
- {name: via_R1_AL, label: the route chosen begins A1 - AL}
- {name: via_R2_BL, label: the route chosen begins A1 - B1 - BL}
- {name: via_R4_A4, label: the route chosen begins A1 - AL - A4}
- {name: via_R6_BL, label: the route chosen begins A1 - AL - A2 - B2 - BL}
- {name: via_R2_AL, label: the route chosen begins A1 - B1 - BL - B2 - A2 - AL}
- {name: via_R3_B3, label: the route chosen begins A1 - B1 - BL - B3}
- {name: via_R16_B9, label: the route chosen begins A1 - B1 - BL - B9}
- {name: via_R19_B7, label: the route chosen begins A1 - B1 - BL - B7}
- {name: via_R20_B8, label: the route chosen begins A1 - B1 - BL - B8}
- {name: via_R7_A4, label: the route chosen begins A1 - B1 - BL - B2 - A2 - AL - A4}
- {name: via_R3_A4, label: the route chosen begins A1 - B1 - BL - B3 - A4}
- {name: via_R8_B3, label: the route chosen begins A1 - AL - A4 - B3}
- {name: via_R6_B3, label: the route chosen begins A1 - AL - A2 - B2 - BL - B3}
- {name: via_R17_B9, label: the route chosen begins A1 - AL - A2 - B2 - BL - B9}
- {name: via_R21_B7, label: the route chosen begins A1 - AL - A2 - B2 - BL - B7}
- {name: via_R22_B8, label: the route chosen begins A1 - AL - A2 - B2 - BL - B8}
- {name: via_R11_B3, label: the route chosen begins A1 - B1 - BL - B2 - A2 - AL - A4 - B3}
- {name: via_R18_BL, label: the route chosen begins A1 - AL - A4 - B3 - BL}
- {name: via_R29_C3, label: the route chosen begins A1 - B1 - BL - B9 - C3}
- {name: via_R31_C3, label: the route chosen begins A1 - AL - A2 - B2 - BL - B9 - C3}
- {name: via_R18_B9, label: the route chosen begins A1 - AL - A4 - B3 - BL - B9}
- {name: via_R23_B7, label: the route chosen begins A1 - AL - A4 - B3 - BL - B7}
- {name: via_R24_B8, label: the route chosen begins A1 - AL - A4 - B3 - BL - B8}
- {name: via_R33_C3, label: the route chosen begins A1 - AL - A4 - B3 - BL - B9 - C3}
- {name: via_R19_CL, label: the route chosen begins A1 - B1 - BL - B7 - C1 - CL}
- {name: via_R19_C3, label: the route chosen begins A1 - B1 - BL - B7 - C1 - CL - C3}
- {name: via_R20_CL, label: the route chosen begins A1 - B1 - BL - B8 - C2 - CL}
- {name: via_R20_C3, label: the route chosen begins A1 - B1 - BL - B8 - C2 - CL - C3}
- {name: via_R21_CL, label: the route chosen begins A1 - AL - A2 - B2 - BL - B7 - C1 - CL}
- {name: via_R21_C3, label: the route chosen begins A1 - AL - A2 - B2 - BL - B7 - C1 - CL - C3}
- {name: via_R22_CL, label: the route chosen begins A1 - AL - A2 - B2 - BL - B8 - C2 - CL}
- {name: via_R22_C3, label: the route chosen begins A1 - AL - A2 - B2 - BL - B8 - C2 - CL - C3}
- {name: via_R23_CL, label: the route chosen begins A1 - AL - A4 - B3 - BL - B7 - C1 - CL}
- {name: via_R23_C3, label: the route chosen begins A1 - AL - A4 - B3 - BL - B7 - C1 - CL - C3}
- {name: via_R24_CL, label: the route chosen begins A1 - AL - A4 - B3 - BL - B8 - C2 - CL}
- {name: via_R24_C3, label: the route chosen begins A1 - AL - A4 - B3 - BL - B8 - C2 - CL - C3}
- {name: via_R29_CL, label: the route chosen begins A1 - B1 - BL - B9 - C3 - CL}
- {name: via_R31_CL, label: the route chosen begins A1 - AL - A2 - B2 - BL - B9 - C3 - CL}
- {name: via_R33_CL, label: the route chosen begins A1 - AL - A4 - B3 - BL - B9 - C3 - CL}
- {name: R1_A1, label: 'an SU on A1, ahead: AL - A3'}
- {name: R1_A1_AL, label: 'an SU handed from A1 to AL, ahead: A3'}
- {name: R1_AL, label: 'an SU on AL, ahead: A3'}
- {name: R1_AL_A3, label: 'an SU handed from AL to A3, ahead: stored there'}
- {name: R2_A1, label: 'an SU on A1, ahead: B1 - BL - B2 - A2 - AL - A3'}
- {name: R2_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B2 - A2 - AL - A3'}
- {name: R2_B1, label: 'an SU on B1, ahead: BL - B2 - A2 - AL - A3'}
- {name: R2_B1_BL, label: 'an SU handed from B1 to BL, ahead: B2 - A2 - AL - A3'}
- {name: R2_BL, label: 'an SU on BL, ahead: B2 - A2 - AL - A3'}
- {name: R2_BL_B2, label: 'an SU handed from BL to B2, ahead: A2 - AL - A3'}
- {name: R2_B2, label: 'an SU on B2, ahead: A2 - AL - A3'}
- {name: R2_B2_A2, label: 'an SU handed from B2 to A2, ahead: AL - A3'}
- {name: R2_A2, label: 'an SU on A2, ahead: AL - A3'}
- {name: R2_A2_AL, label: 'an SU handed from A2 to AL, ahead: A3'}
- {name: R3_A1, label: 'an SU on A1, ahead: B1 - BL - B3 - A4 - AL - A3'}
- {name: R3_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B3 - A4 - AL - A3'}
- {name: R3_B1, label: 'an SU on B1, ahead: BL - B3 - A4 - AL - A3'}
- {name: R3_B1_BL, label: 'an SU handed from B1 to BL, ahead: B3 - A4 - AL - A3'}
- {name: R3_BL, label: 'an SU on BL, ahead: B3 - A4 - AL - A3'}
- {name: R3_BL_B3, label: 'an SU handed from BL to B3, ahead: A4 - AL - A3'}
- {name: R3_B3, label: 'an SU on B3, ahead: A4 - AL - A3'}
- {name: R3_B3_A4, label: 'an SU handed from B3 to A4, ahead: AL - A3'}
- {name: R3_A4, label: 'an SU on A4, ahead: AL - A3'}
- {name: R3_A4_AL, label: 'an SU handed from A4 to AL, ahead: A3'}
- {name: R4_A1, label: 'an SU on A1, ahead: AL - A4'}
- {name: R4_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4'}
- {name: R4_AL, label: 'an SU on AL, ahead: A4'}
- {name: R4_AL_A4, label: 'an SU handed from AL to A4, ahead: stored there'}
- {name: R5_A1, label: 'an SU on A1, ahead: B1 - BL - B3 - A4'}
- {name: R5_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B3 - A4'}
- {name: R5_B1, label: 'an SU on B1, ahead: BL - B3 - A4'}
- {name: R5_B1_BL, label: 'an SU handed from B1 to BL, ahead: B3 - A4'}
- {name: R5_BL, label: 'an SU on BL, ahead: B3 - A4'}
- {name: R5_BL_B3, label: 'an SU handed from BL to B3, ahead: A4'}
- {name: R5_B3, label: 'an SU on B3, ahead: A4'}
- {name: R5_B3_A4, label: 'an SU handed from B3 to A4, ahead: stored there'}
- {name: R6_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B3 - A4'}
- {name: R6_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B3 - A4'}
- {name: R6_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B3 - A4'}
- {name: R6_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B3 - A4'}
- {name: R6_A2, label: 'an SU on A2, ahead: B2 - BL - B3 - A4'}
- {name: R6_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B3 - A4'}
- {name: R6_B2, label: 'an SU on B2, ahead: BL - B3 - A4'}
- {name: R6_B2_BL, label: 'an SU handed from B2 to BL, ahead: B3 - A4'}
- {name: R7_A1, label: 'an SU on A1, ahead: B1 - BL - B2 - A2 - AL - A4'}
- {name: R7_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B2 - A2 - AL - A4'}
- {name: R7_B1, label: 'an SU on B1, ahead: BL - B2 - A2 - AL - A4'}
- {name: R7_B1_BL, label: 'an SU handed from B1 to BL, ahead: B2 - A2 - AL - A4'}
- {name: R7_BL, label: 'an SU on BL, ahead: B2 - A2 - AL - A4'}
- {name: R7_BL_B2, label: 'an SU handed from BL to B2, ahead: A2 - AL - A4'}
- {name: R7_B2, label: 'an SU on B2, ahead: A2 - AL - A4'}
- {name: R7_B2_A2, label: 'an SU handed from B2 to A2, ahead: AL - A4'}
- {name: R7_A2, label: 'an SU on A2, ahead: AL - A4'}
- {name: R7_A2_AL, label: 'an SU handed from A2 to AL, ahead: A4'}
- {name: R8_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - B4'}
- {name: R8_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - B4'}
- {name: R8_AL, label: 'an SU on AL, ahead: A4 - B3 - B4'}
- {name: R8_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - B4'}
- {name: R8_A4, label: 'an SU on A4, ahead: B3 - B4'}
- {name: R8_A4_B3, label: 'an SU handed from A4 to B3, ahead: B4'}
- {name: R8_B3, label: 'an SU on B3, ahead: B4'}
- {name: R8_B3_B4, label: 'an SU handed from B3 to B4, ahead: stored there'}
- {name: R9_A1, label: 'an SU on A1, ahead: B1 - BL - B3 - B4'}
- {name: R9_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B3 - B4'}
- {name: R9_B1, label: 'an SU on B1, ahead: BL - B3 - B4'}
- {name: R9_B1_BL, label: 'an SU handed from B1 to BL, ahead: B3 - B4'}
- {name: R9_BL, label: 'an SU on BL, ahead: B3 - B4'}
- {name: R9_BL_B3, label: 'an SU handed from BL to B3, ahead: B4'}
- {name: R10_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B3 - B4'}
- {name: R10_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B3 - B4'}
- {name: R10_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B3 - B4'}
- {name: R10_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B3 - B4'}
- {name: R10_A2, label: 'an SU on A2, ahead: B2 - BL - B3 - B4'}
- {name: R10_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B3 - B4'}
- {name: R10_B2, label: 'an SU on B2, ahead: BL - B3 - B4'}
- {name: R10_B2_BL, label: 'an SU handed from B2 to BL, ahead: B3 - B4'}
- {name: R11_A1, label: 'an SU on A1, ahead: B1 - BL - B2 - A2 - AL - A4 - B3 - B4'}
- {name: R11_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B2 - A2 - AL - A4 - B3 - B4'}
- {name: R11_B1, label: 'an SU on B1, ahead: BL - B2 - A2 - AL - A4 - B3 - B4'}
- {name: R11_B1_BL, label: 'an SU handed from B1 to BL, ahead: B2 - A2 - AL - A4 - B3 - B4'}
- {name: R11_BL, label: 'an SU on BL, ahead: B2 - A2 - AL - A4 - B3 - B4'}
- {name: R11_BL_B2, label: 'an SU handed from BL to B2, ahead: A2 - AL - A4 - B3 - B4'}
- {name: R11_B2, label: 'an SU on B2, ahead: A2 - AL - A4 - B3 - B4'}
- {name: R11_B2_A2, label: 'an SU handed from B2 to A2, ahead: AL - A4 - B3 - B4'}
- {name: R11_A2, label: 'an SU on A2, ahead: AL - A4 - B3 - B4'}
- {name: R11_A2_AL, label: 'an SU handed from A2 to AL, ahead: A4 - B3 - B4'}
- {name: R12_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - B5'}
- {name: R12_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - B5'}
- {name: R12_AL, label: 'an SU on AL, ahead: A4 - B3 - B5'}
- {name: R12_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - B5'}
- {name: R12_A4, label: 'an SU on A4, ahead: B3 - B5'}
- {name: R12_A4_B3, label: 'an SU handed from A4 to B3, ahead: B5'}
- {name: R12_B3, label: 'an SU on B3, ahead: B5'}
- {name: R12_B3_B5, label: 'an SU handed from B3 to B5, ahead: stored there'}
- {name: R13_A1, label: 'an SU on A1, ahead: B1 - BL - B3 - B5'}
- {name: R13_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B3 - B5'}
- {name: R13_B1, label: 'an SU on B1, ahead: BL - B3 - B5'}
- {name: R13_B1_BL, label: 'an SU handed from B1 to BL, ahead: B3 - B5'}
- {name: R13_BL, label: 'an SU on BL, ahead: B3 - B5'}
- {name: R13_BL_B3, label: 'an SU handed from BL to B3, ahead: B5'}
- {name: R14_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B3 - B5'}
- {name: R14_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B3 - B5'}
- {name: R14_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B3 - B5'}
- {name: R14_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B3 - B5'}
- {name: R14_A2, label: 'an SU on A2, ahead: B2 - BL - B3 - B5'}
- {name: R14_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B3 - B5'}
- {name: R14_B2, label: 'an SU on B2, ahead: BL - B3 - B5'}
- {name: R14_B2_BL, label: 'an SU handed from B2 to BL, ahead: B3 - B5'}
- {name: R15_A1, label: 'an SU on A1, ahead: B1 - BL - B2 - A2 - AL - A4 - B3 - B5'}
- {name: R15_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B2 - A2 - AL - A4 - B3 - B5'}
- {name: R15_B1, label: 'an SU on B1, ahead: BL - B2 - A2 - AL - A4 - B3 - B5'}
- {name: R15_B1_BL, label: 'an SU handed from B1 to BL, ahead: B2 - A2 - AL - A4 - B3 - B5'}
- {name: R15_BL, label: 'an SU on BL, ahead: B2 - A2 - AL - A4 - B3 - B5'}
- {name: R15_BL_B2, label: 'an SU handed from BL to B2, ahead: A2 - AL - A4 - B3 - B5'}
- {name: R15_B2, label: 'an SU on B2, ahead: A2 - AL - A4 - B3 - B5'}
- {name: R15_B2_A2, label: 'an SU handed from B2 to A2, ahead: AL - A4 - B3 - B5'}
- {name: R15_A2, label: 'an SU on A2, ahead: AL - A4 - B3 - B5'}
- {name: R15_A2_AL, label: 'an SU handed from A2 to AL, ahead: A4 - B3 - B5'}
- {name: R16_A1, label: 'an SU on A1, ahead: B1 - BL - B9 - B6'}
- {name: R16_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B9 - B6'}
- {name: R16_B1, label: 'an SU on B1, ahead: BL - B9 - B6'}
- {name: R16_B1_BL, label: 'an SU handed from B1 to BL, ahead: B9 - B6'}
- {name: R16_BL, label: 'an SU on BL, ahead: B9 - B6'}
- {name: R16_BL_B9, label: 'an SU handed from BL to B9, ahead: B6'}
- {name: R16_B9, label: 'an SU on B9, ahead: B6'}
- {name: R16_B9_B6, label: 'an SU handed from B9 to B6, ahead: stored there'}
- {name: R17_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B9 - B6'}
- {name: R17_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B9 - B6'}
- {name: R17_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B9 - B6'}
- {name: R17_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B9 - B6'}
- {name: R17_A2, label: 'an SU on A2, ahead: B2 - BL - B9 - B6'}
- {name: R17_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B9 - B6'}
- {name: R17_B2, label: 'an SU on B2, ahead: BL - B9 - B6'}
- {name: R17_B2_BL, label: 'an SU handed from B2 to BL, ahead: B9 - B6'}
- {name: R18_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B9 - B6'}
- {name: R18_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B9 - B6'}
- {name: R18_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B9 - B6'}
- {name: R18_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B9 - B6'}
- {name: R18_A4, label: 'an SU on A4, ahead: B3 - BL - B9 - B6'}
- {name: R18_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B9 - B6'}
- {name: R18_B3, label: 'an SU on B3, ahead: BL - B9 - B6'}
- {name: R18_B3_BL, label: 'an SU handed from B3 to BL, ahead: B9 - B6'}
- {name: R19_A1, label: 'an SU on A1, ahead: B1 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R19_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R19_B1, label: 'an SU on B1, ahead: BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R19_B1_BL, label: 'an SU handed from B1 to BL, ahead: B7 - C1 - CL - C3 - B9 - B6'}
- {name: R19_BL, label: 'an SU on BL, ahead: B7 - C1 - CL - C3 - B9 - B6'}
- {name: R19_BL_B7, label: 'an SU handed from BL to B7, ahead: C1 - CL - C3 - B9 - B6'}
- {name: R19_B7, label: 'an SU on B7, ahead: C1 - CL - C3 - B9 - B6'}
- {name: R19_B7_C1, label: 'an SU handed from B7 to C1, ahead: CL - C3 - B9 - B6'}
- {name: R19_C1, label: 'an SU on C1, ahead: CL - C3 - B9 - B6'}
- {name: R19_C1_CL, label: 'an SU handed from C1 to CL, ahead: C3 - B9 - B6'}
- {name: R19_CL, label: 'an SU on CL, ahead: C3 - B9 - B6'}
- {name: R19_CL_C3, label: 'an SU handed from CL to C3, ahead: B9 - B6'}
- {name: R19_C3, label: 'an SU on C3, ahead: B9 - B6'}
- {name: R19_C3_B9, label: 'an SU handed from C3 to B9, ahead: B6'}
- {name: R20_A1, label: 'an SU on A1, ahead: B1 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R20_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R20_B1, label: 'an SU on B1, ahead: BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R20_B1_BL, label: 'an SU handed from B1 to BL, ahead: B8 - C2 - CL - C3 - B9 - B6'}
- {name: R20_BL, label: 'an SU on BL, ahead: B8 - C2 - CL - C3 - B9 - B6'}
- {name: R20_BL_B8, label: 'an SU handed from BL to B8, ahead: C2 - CL - C3 - B9 - B6'}
- {name: R20_B8, label: 'an SU on B8, ahead: C2 - CL - C3 - B9 - B6'}
- {name: R20_B8_C2, label: 'an SU handed from B8 to C2, ahead: CL - C3 - B9 - B6'}
- {name: R20_C2, label: 'an SU on C2, ahead: CL - C3 - B9 - B6'}
- {name: R20_C2_CL, label: 'an SU handed from C2 to CL, ahead: C3 - B9 - B6'}
- {name: R21_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R21_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R21_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R21_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R21_A2, label: 'an SU on A2, ahead: B2 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R21_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R21_B2, label: 'an SU on B2, ahead: BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R21_B2_BL, label: 'an SU handed from B2 to BL, ahead: B7 - C1 - CL - C3 - B9 - B6'}
- {name: R22_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R22_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R22_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R22_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R22_A2, label: 'an SU on A2, ahead: B2 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R22_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R22_B2, label: 'an SU on B2, ahead: BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R22_B2_BL, label: 'an SU handed from B2 to BL, ahead: B8 - C2 - CL - C3 - B9 - B6'}
- {name: R23_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R23_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R23_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R23_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R23_A4, label: 'an SU on A4, ahead: B3 - BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R23_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R23_B3, label: 'an SU on B3, ahead: BL - B7 - C1 - CL - C3 - B9 - B6'}
- {name: R23_B3_BL, label: 'an SU handed from B3 to BL, ahead: B7 - C1 - CL - C3 - B9 - B6'}
- {name: R24_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R24_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R24_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R24_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R24_A4, label: 'an SU on A4, ahead: B3 - BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R24_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R24_B3, label: 'an SU on B3, ahead: BL - B8 - C2 - CL - C3 - B9 - B6'}
- {name: R24_B3_BL, label: 'an SU handed from B3 to BL, ahead: B8 - C2 - CL - C3 - B9 - B6'}
- {name: R25_A1, label: 'an SU on A1, ahead: B1 - BL - B8 - B10'}
- {name: R25_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B8 - B10'}
- {name: R25_B1, label: 'an SU on B1, ahead: BL - B8 - B10'}
- {name: R25_B1_BL, label: 'an SU handed from B1 to BL, ahead: B8 - B10'}
- {name: R25_BL, label: 'an SU on BL, ahead: B8 - B10'}
- {name: R25_BL_B8, label: 'an SU handed from BL to B8, ahead: B10'}
- {name: R25_B8, label: 'an SU on B8, ahead: B10'}
- {name: R25_B8_B10, label: 'an SU handed from B8 to B10, ahead: stored there'}
- {name: R26_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B8 - B10'}
- {name: R26_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B8 - B10'}
- {name: R26_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B8 - B10'}
- {name: R26_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B8 - B10'}
- {name: R26_A2, label: 'an SU on A2, ahead: B2 - BL - B8 - B10'}
- {name: R26_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B8 - B10'}
- {name: R26_B2, label: 'an SU on B2, ahead: BL - B8 - B10'}
- {name: R26_B2_BL, label: 'an SU handed from B2 to BL, ahead: B8 - B10'}
- {name: R27_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B8 - B10'}
- {name: R27_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B8 - B10'}
- {name: R27_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B8 - B10'}
- {name: R27_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B8 - B10'}
- {name: R27_A4, label: 'an SU on A4, ahead: B3 - BL - B8 - B10'}
- {name: R27_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B8 - B10'}
- {name: R27_B3, label: 'an SU on B3, ahead: BL - B8 - B10'}
- {name: R27_B3_BL, label: 'an SU handed from B3 to BL, ahead: B8 - B10'}
- {name: R28_A1, label: 'an SU on A1, ahead: B1 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R28_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R28_B1, label: 'an SU on B1, ahead: BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R28_B1_BL, label: 'an SU handed from B1 to BL, ahead: B7 - C1 - CL - C2 - B8 - B10'}
- {name: R28_BL, label: 'an SU on BL, ahead: B7 - C1 - CL - C2 - B8 - B10'}
- {name: R28_BL_B7, label: 'an SU handed from BL to B7, ahead: C1 - CL - C2 - B8 - B10'}
- {name: R28_B7, label: 'an SU on B7, ahead: C1 - CL - C2 - B8 - B10'}
- {name: R28_B7_C1, label: 'an SU handed from B7 to C1, ahead: CL - C2 - B8 - B10'}
- {name: R28_C1, label: 'an SU on C1, ahead: CL - C2 - B8 - B10'}
- {name: R28_C1_CL, label: 'an SU handed from C1 to CL, ahead: C2 - B8 - B10'}
- {name: R28_CL, label: 'an SU on CL, ahead: C2 - B8 - B10'}
- {name: R28_CL_C2, label: 'an SU handed from CL to C2, ahead: B8 - B10'}
- {name: R28_C2, label: 'an SU on C2, ahead: B8 - B10'}
- {name: R28_C2_B8, label: 'an SU handed from C2 to B8, ahead: B10'}
- {name: R29_A1, label: 'an SU on A1, ahead: B1 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R29_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R29_B1, label: 'an SU on B1, ahead: BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R29_B1_BL, label: 'an SU handed from B1 to BL, ahead: B9 - C3 - CL - C2 - B8 - B10'}
- {name: R29_BL, label: 'an SU on BL, ahead: B9 - C3 - CL - C2 - B8 - B10'}
- {name: R29_BL_B9, label: 'an SU handed from BL to B9, ahead: C3 - CL - C2 - B8 - B10'}
- {name: R29_B9, label: 'an SU on B9, ahead: C3 - CL - C2 - B8 - B10'}
- {name: R29_B9_C3, label: 'an SU handed from B9 to C3, ahead: CL - C2 - B8 - B10'}
- {name: R29_C3, label: 'an SU on C3, ahead: CL - C2 - B8 - B10'}
- {name: R29_C3_CL, label: 'an SU handed from C3 to CL, ahead: C2 - B8 - B10'}
- {name: R30_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R30_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R30_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R30_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R30_A2, label: 'an SU on A2, ahead: B2 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R30_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R30_B2, label: 'an SU on B2, ahead: BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R30_B2_BL, label: 'an SU handed from B2 to BL, ahead: B7 - C1 - CL - C2 - B8 - B10'}
- {name: R31_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R31_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R31_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R31_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R31_A2, label: 'an SU on A2, ahead: B2 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R31_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R31_B2, label: 'an SU on B2, ahead: BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R31_B2_BL, label: 'an SU handed from B2 to BL, ahead: B9 - C3 - CL - C2 - B8 - B10'}
- {name: R32_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R32_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R32_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R32_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R32_A4, label: 'an SU on A4, ahead: B3 - BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R32_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R32_B3, label: 'an SU on B3, ahead: BL - B7 - C1 - CL - C2 - B8 - B10'}
- {name: R32_B3_BL, label: 'an SU handed from B3 to BL, ahead: B7 - C1 - CL - C2 - B8 - B10'}
- {name: R33_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R33_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R33_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R33_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R33_A4, label: 'an SU on A4, ahead: B3 - BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R33_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R33_B3, label: 'an SU on B3, ahead: BL - B9 - C3 - CL - C2 - B8 - B10'}
- {name: R33_B3_BL, label: 'an SU handed from B3 to BL, ahead: B9 - C3 - CL - C2 - B8 - B10'}
- {name: R34_A1, label: 'an SU on A1, ahead: B1 - BL - B7 - B11'}
- {name: R34_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B7 - B11'}
- {name: R34_B1, label: 'an SU on B1, ahead: BL - B7 - B11'}
- {name: R34_B1_BL, label: 'an SU handed from B1 to BL, ahead: B7 - B11'}
- {name: R34_BL, label: 'an SU on BL, ahead: B7 - B11'}
- {name: R34_BL_B7, label: 'an SU handed from BL to B7, ahead: B11'}
- {name: R34_B7, label: 'an SU on B7, ahead: B11'}
- {name: R34_B7_B11, label: 'an SU handed from B7 to B11, ahead: stored there'}
- {name: R35_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B7 - B11'}
- {name: R35_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B7 - B11'}
- {name: R35_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B7 - B11'}
- {name: R35_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B7 - B11'}
- {name: R35_A2, label: 'an SU on A2, ahead: B2 - BL - B7 - B11'}
- {name: R35_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B7 - B11'}
- {name: R35_B2, label: 'an SU on B2, ahead: BL - B7 - B11'}
- {name: R35_B2_BL, label: 'an SU handed from B2 to BL, ahead: B7 - B11'}
- {name: R36_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B7 - B11'}
- {name: R36_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B7 - B11'}
- {name: R36_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B7 - B11'}
- {name: R36_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B7 - B11'}
- {name: R36_A4, label: 'an SU on A4, ahead: B3 - BL - B7 - B11'}
- {name: R36_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B7 - B11'}
- {name: R36_B3, label: 'an SU on B3, ahead: BL - B7 - B11'}
- {name: R36_B3_BL, label: 'an SU handed from B3 to BL, ahead: B7 - B11'}
- {name: R37_A1, label: 'an SU on A1, ahead: B1 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R37_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R37_B1, label: 'an SU on B1, ahead: BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R37_B1_BL, label: 'an SU handed from B1 to BL, ahead: B8 - C2 - CL - C1 - B7 - B11'}
- {name: R37_BL, label: 'an SU on BL, ahead: B8 - C2 - CL - C1 - B7 - B11'}
- {name: R37_BL_B8, label: 'an SU handed from BL to B8, ahead: C2 - CL - C1 - B7 - B11'}
- {name: R37_B8, label: 'an SU on B8, ahead: C2 - CL - C1 - B7 - B11'}
- {name: R37_B8_C2, label: 'an SU handed from B8 to C2, ahead: CL - C1 - B7 - B11'}
- {name: R37_C2, label: 'an SU on C2, ahead: CL - C1 - B7 - B11'}
- {name: R37_C2_CL, label: 'an SU handed from C2 to CL, ahead: C1 - B7 - B11'}
- {name: R37_CL, label: 'an SU on CL, ahead: C1 - B7 - B11'}
- {name: R37_CL_C1, label: 'an SU handed from CL to C1, ahead: B7 - B11'}
- {name: R37_C1, label: 'an SU on C1, ahead: B7 - B11'}
- {name: R37_C1_B7, label: 'an SU handed from C1 to B7, ahead: B11'}
- {name: R38_A1, label: 'an SU on A1, ahead: B1 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R38_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R38_B1, label: 'an SU on B1, ahead: BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R38_B1_BL, label: 'an SU handed from B1 to BL, ahead: B9 - C3 - CL - C1 - B7 - B11'}
- {name: R38_BL, label: 'an SU on BL, ahead: B9 - C3 - CL - C1 - B7 - B11'}
- {name: R38_BL_B9, label: 'an SU handed from BL to B9, ahead: C3 - CL - C1 - B7 - B11'}
- {name: R38_B9, label: 'an SU on B9, ahead: C3 - CL - C1 - B7 - B11'}
- {name: R38_B9_C3, label: 'an SU handed from B9 to C3, ahead: CL - C1 - B7 - B11'}
- {name: R38_C3, label: 'an SU on C3, ahead: CL - C1 - B7 - B11'}
- {name: R38_C3_CL, label: 'an SU handed from C3 to CL, ahead: C1 - B7 - B11'}
- {name: R39_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R39_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R39_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R39_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R39_A2, label: 'an SU on A2, ahead: B2 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R39_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R39_B2, label: 'an SU on B2, ahead: BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R39_B2_BL, label: 'an SU handed from B2 to BL, ahead: B8 - C2 - CL - C1 - B7 - B11'}
- {name: R40_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R40_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R40_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R40_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R40_A2, label: 'an SU on A2, ahead: B2 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R40_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R40_B2, label: 'an SU on B2, ahead: BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R40_B2_BL, label: 'an SU handed from B2 to BL, ahead: B9 - C3 - CL - C1 - B7 - B11'}
- {name: R41_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R41_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R41_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R41_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R41_A4, label: 'an SU on A4, ahead: B3 - BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R41_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R41_B3, label: 'an SU on B3, ahead: BL - B8 - C2 - CL - C1 - B7 - B11'}
- {name: R41_B3_BL, label: 'an SU handed from B3 to BL, ahead: B8 - C2 - CL - C1 - B7 - B11'}
- {name: R42_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R42_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R42_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R42_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R42_A4, label: 'an SU on A4, ahead: B3 - BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R42_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R42_B3, label: 'an SU on B3, ahead: BL - B9 - C3 - CL - C1 - B7 - B11'}
- {name: R42_B3_BL, label: 'an SU handed from B3 to BL, ahead: B9 - C3 - CL - C1 - B7 - B11'}
- {name: R43_A1, label: 'an SU on A1, ahead: B1 - BL - B9 - C3'}
- {name: R43_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B9 - C3'}
- {name: R43_B1, label: 'an SU on B1, ahead: BL - B9 - C3'}
- {name: R43_B1_BL, label: 'an SU handed from B1 to BL, ahead: B9 - C3'}
- {name: R43_BL, label: 'an SU on BL, ahead: B9 - C3'}
- {name: R43_BL_B9, label: 'an SU handed from BL to B9, ahead: C3'}
- {name: R43_B9, label: 'an SU on B9, ahead: C3'}
- {name: R43_B9_C3, label: 'an SU handed from B9 to C3, ahead: stored there'}
- {name: R44_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B9 - C3'}
- {name: R44_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B9 - C3'}
- {name: R44_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B9 - C3'}
- {name: R44_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B9 - C3'}
- {name: R44_A2, label: 'an SU on A2, ahead: B2 - BL - B9 - C3'}
- {name: R44_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B9 - C3'}
- {name: R44_B2, label: 'an SU on B2, ahead: BL - B9 - C3'}
- {name: R44_B2_BL, label: 'an SU handed from B2 to BL, ahead: B9 - C3'}
- {name: R45_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B9 - C3'}
- {name: R45_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B9 - C3'}
- {name: R45_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B9 - C3'}
- {name: R45_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B9 - C3'}
- {name: R45_A4, label: 'an SU on A4, ahead: B3 - BL - B9 - C3'}
- {name: R45_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B9 - C3'}
- {name: R45_B3, label: 'an SU on B3, ahead: BL - B9 - C3'}
- {name: R45_B3_BL, label: 'an SU handed from B3 to BL, ahead: B9 - C3'}
- {name: R46_A1, label: 'an SU on A1, ahead: B1 - BL - B7 - C1 - CL - C3'}
- {name: R46_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B7 - C1 - CL - C3'}
- {name: R46_B1, label: 'an SU on B1, ahead: BL - B7 - C1 - CL - C3'}
- {name: R46_B1_BL, label: 'an SU handed from B1 to BL, ahead: B7 - C1 - CL - C3'}
- {name: R46_BL, label: 'an SU on BL, ahead: B7 - C1 - CL - C3'}
- {name: R46_BL_B7, label: 'an SU handed from BL to B7, ahead: C1 - CL - C3'}
- {name: R46_B7, label: 'an SU on B7, ahead: C1 - CL - C3'}
- {name: R46_B7_C1, label: 'an SU handed from B7 to C1, ahead: CL - C3'}
- {name: R46_C1, label: 'an SU on C1, ahead: CL - C3'}
- {name: R46_C1_CL, label: 'an SU handed from C1 to CL, ahead: C3'}
- {name: R46_CL, label: 'an SU on CL, ahead: C3'}
- {name: R46_CL_C3, label: 'an SU handed from CL to C3, ahead: stored there'}
- {name: R47_A1, label: 'an SU on A1, ahead: B1 - BL - B8 - C2 - CL - C3'}
- {name: R47_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B8 - C2 - CL - C3'}
- {name: R47_B1, label: 'an SU on B1, ahead: BL - B8 - C2 - CL - C3'}
- {name: R47_B1_BL, label: 'an SU handed from B1 to BL, ahead: B8 - C2 - CL - C3'}
- {name: R47_BL, label: 'an SU on BL, ahead: B8 - C2 - CL - C3'}
- {name: R47_BL_B8, label: 'an SU handed from BL to B8, ahead: C2 - CL - C3'}
- {name: R47_B8, label: 'an SU on B8, ahead: C2 - CL - C3'}
- {name: R47_B8_C2, label: 'an SU handed from B8 to C2, ahead: CL - C3'}
- {name: R47_C2, label: 'an SU on C2, ahead: CL - C3'}
- {name: R47_C2_CL, label: 'an SU handed from C2 to CL, ahead: C3'}
- {name: R48_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B7 - C1 - CL - C3'}
- {name: R48_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C3'}
- {name: R48_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C3'}
- {name: R48_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B7 - C1 - CL - C3'}
- {name: R48_A2, label: 'an SU on A2, ahead: B2 - BL - B7 - C1 - CL - C3'}
- {name: R48_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B7 - C1 - CL - C3'}
- {name: R48_B2, label: 'an SU on B2, ahead: BL - B7 - C1 - CL - C3'}
- {name: R48_B2_BL, label: 'an SU handed from B2 to BL, ahead: B7 - C1 - CL - C3'}
- {name: R49_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B8 - C2 - CL - C3'}
- {name: R49_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C3'}
- {name: R49_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C3'}
- {name: R49_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B8 - C2 - CL - C3'}
- {name: R49_A2, label: 'an SU on A2, ahead: B2 - BL - B8 - C2 - CL - C3'}
- {name: R49_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B8 - C2 - CL - C3'}
- {name: R49_B2, label: 'an SU on B2, ahead: BL - B8 - C2 - CL - C3'}
- {name: R49_B2_BL, label: 'an SU handed from B2 to BL, ahead: B8 - C2 - CL - C3'}
- {name: R50_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B7 - C1 - CL - C3'}
- {name: R50_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C3'}
- {name: R50_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C3'}
- {name: R50_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B7 - C1 - CL - C3'}
- {name: R50_A4, label: 'an SU on A4, ahead: B3 - BL - B7 - C1 - CL - C3'}
- {name: R50_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B7 - C1 - CL - C3'}
- {name: R50_B3, label: 'an SU on B3, ahead: BL - B7 - C1 - CL - C3'}
- {name: R50_B3_BL, label: 'an SU handed from B3 to BL, ahead: B7 - C1 - CL - C3'}
- {name: R51_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B8 - C2 - CL - C3'}
- {name: R51_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C3'}
- {name: R51_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C3'}
- {name: R51_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B8 - C2 - CL - C3'}
- {name: R51_A4, label: 'an SU on A4, ahead: B3 - BL - B8 - C2 - CL - C3'}
- {name: R51_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B8 - C2 - CL - C3'}
- {name: R51_B3, label: 'an SU on B3, ahead: BL - B8 - C2 - CL - C3'}
- {name: R51_B3_BL, label: 'an SU handed from B3 to BL, ahead: B8 - C2 - CL - C3'}
- {name: R52_A1, label: 'an SU on A1, ahead: B1 - BL - B7 - C1 - CL - C4'}
- {name: R52_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B7 - C1 - CL - C4'}
- {name: R52_B1, label: 'an SU on B1, ahead: BL - B7 - C1 - CL - C4'}
- {name: R52_B1_BL, label: 'an SU handed from B1 to BL, ahead: B7 - C1 - CL - C4'}
- {name: R52_BL, label: 'an SU on BL, ahead: B7 - C1 - CL - C4'}
- {name: R52_BL_B7, label: 'an SU handed from BL to B7, ahead: C1 - CL - C4'}
- {name: R52_B7, label: 'an SU on B7, ahead: C1 - CL - C4'}
- {name: R52_B7_C1, label: 'an SU handed from B7 to C1, ahead: CL - C4'}
- {name: R52_C1, label: 'an SU on C1, ahead: CL - C4'}
- {name: R52_C1_CL, label: 'an SU handed from C1 to CL, ahead: C4'}
- {name: R52_CL, label: 'an SU on CL, ahead: C4'}
- {name: R52_CL_C4, label: 'an SU handed from CL to C4, ahead: stored there'}
- {name: R53_A1, label: 'an SU on A1, ahead: B1 - BL - B8 - C2 - CL - C4'}
- {name: R53_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B8 - C2 - CL - C4'}
- {name: R53_B1, label: 'an SU on B1, ahead: BL - B8 - C2 - CL - C4'}
- {name: R53_B1_BL, label: 'an SU handed from B1 to BL, ahead: B8 - C2 - CL - C4'}
- {name: R53_BL, label: 'an SU on BL, ahead: B8 - C2 - CL - C4'}
- {name: R53_BL_B8, label: 'an SU handed from BL to B8, ahead: C2 - CL - C4'}
- {name: R53_B8, label: 'an SU on B8, ahead: C2 - CL - C4'}
- {name: R53_B8_C2, label: 'an SU handed from B8 to C2, ahead: CL - C4'}
- {name: R53_C2, label: 'an SU on C2, ahead: CL - C4'}
- {name: R53_C2_CL, label: 'an SU handed from C2 to CL, ahead: C4'}
- {name: R54_A1, label: 'an SU on A1, ahead: B1 - BL - B9 - C3 - CL - C4'}
- {name: R54_A1_B1, label: 'an SU handed from A1 to B1, ahead: BL - B9 - C3 - CL - C4'}
- {name: R54_B1, label: 'an SU on B1, ahead: BL - B9 - C3 - CL - C4'}
- {name: R54_B1_BL, label: 'an SU handed from B1 to BL, ahead: B9 - C3 - CL - C4'}
- {name: R54_BL, label: 'an SU on BL, ahead: B9 - C3 - CL - C4'}
- {name: R54_BL_B9, label: 'an SU handed from BL to B9, ahead: C3 - CL - C4'}
- {name: R54_B9, label: 'an SU on B9, ahead: C3 - CL - C4'}
- {name: R54_B9_C3, label: 'an SU handed from B9 to C3, ahead: CL - C4'}
- {name: R54_C3, label: 'an SU on C3, ahead: CL - C4'}
- {name: R54_C3_CL, label: 'an SU handed from C3 to CL, ahead: C4'}
- {name: R55_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B7 - C1 - CL - C4'}
- {name: R55_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C4'}
- {name: R55_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B7 - C1 - CL - C4'}
- {name: R55_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B7 - C1 - CL - C4'}
- {name: R55_A2, label: 'an SU on A2, ahead: B2 - BL - B7 - C1 - CL - C4'}
- {name: R55_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B7 - C1 - CL - C4'}
- {name: R55_B2, label: 'an SU on B2, ahead: BL - B7 - C1 - CL - C4'}
- {name: R55_B2_BL, label: 'an SU handed from B2 to BL, ahead: B7 - C1 - CL - C4'}
- {name: R56_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B8 - C2 - CL - C4'}
- {name: R56_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C4'}
- {name: R56_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B8 - C2 - CL - C4'}
- {name: R56_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B8 - C2 - CL - C4'}
- {name: R56_A2, label: 'an SU on A2, ahead: B2 - BL - B8 - C2 - CL - C4'}
- {name: R56_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B8 - C2 - CL - C4'}
- {name: R56_B2, label: 'an SU on B2, ahead: BL - B8 - C2 - CL - C4'}
- {name: R56_B2_BL, label: 'an SU handed from B2 to BL, ahead: B8 - C2 - CL - C4'}
- {name: R57_A1, label: 'an SU on A1, ahead: AL - A2 - B2 - BL - B9 - C3 - CL - C4'}
- {name: R57_A1_AL, label: 'an SU handed from A1 to AL, ahead: A2 - B2 - BL - B9 - C3 - CL - C4'}
- {name: R57_AL, label: 'an SU on AL, ahead: A2 - B2 - BL - B9 - C3 - CL - C4'}
- {name: R57_AL_A2, label: 'an SU handed from AL to A2, ahead: B2 - BL - B9 - C3 - CL - C4'}
- {name: R57_A2, label: 'an SU on A2, ahead: B2 - BL - B9 - C3 - CL - C4'}
- {name: R57_A2_B2, label: 'an SU handed from A2 to B2, ahead: BL - B9 - C3 - CL - C4'}
- {name: R57_B2, label: 'an SU on B2, ahead: BL - B9 - C3 - CL - C4'}
- {name: R57_B2_BL, label: 'an SU handed from B2 to BL, ahead: B9 - C3 - CL - C4'}
- {name: R58_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B7 - C1 - CL - C4'}
- {name: R58_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C4'}
- {name: R58_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B7 - C1 - CL - C4'}
- {name: R58_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B7 - C1 - CL - C4'}
- {name: R58_A4, label: 'an SU on A4, ahead: B3 - BL - B7 - C1 - CL - C4'}
- {name: R58_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B7 - C1 - CL - C4'}
- {name: R58_B3, label: 'an SU on B3, ahead: BL - B7 - C1 - CL - C4'}
- {name: R58_B3_BL, label: 'an SU handed from B3 to BL, ahead: B7 - C1 - CL - C4'}
- {name: R59_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B8 - C2 - CL - C4'}
- {name: R59_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C4'}
- {name: R59_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B8 - C2 - CL - C4'}
- {name: R59_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B8 - C2 - CL - C4'}
- {name: R59_A4, label: 'an SU on A4, ahead: B3 - BL - B8 - C2 - CL - C4'}
- {name: R59_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B8 - C2 - CL - C4'}
- {name: R59_B3, label: 'an SU on B3, ahead: BL - B8 - C2 - CL - C4'}
- {name: R59_B3_BL, label: 'an SU handed from B3 to BL, ahead: B8 - C2 - CL - C4'}
- {name: R60_A1, label: 'an SU on A1, ahead: AL - A4 - B3 - BL - B9 - C3 - CL - C4'}
- {name: R60_A1_AL, label: 'an SU handed from A1 to AL, ahead: A4 - B3 - BL - B9 - C3 - CL - C4'}
- {name: R60_AL, label: 'an SU on AL, ahead: A4 - B3 - BL - B9 - C3 - CL - C4'}
- {name: R60_AL_A4, label: 'an SU handed from AL to A4, ahead: B3 - BL - B9 - C3 - CL - C4'}
- {name: R60_A4, label: 'an SU on A4, ahead: B3 - BL - B9 - C3 - CL - C4'}
- {name: R60_A4_B3, label: 'an SU handed from A4 to B3, ahead: BL - B9 - C3 - CL - C4'}
- {name: R60_B3, label: 'an SU on B3, ahead: BL - B9 - C3 - CL - C4'}
- {name: R60_B3_BL, label: 'an SU handed from B3 to BL, ahead: B9 - C3 - CL - C4'}
- {name: at_A4, label: an SU stored on A4}
- {name: at_C3, label: an SU stored on C3}
transitions:
- name: INIT_A1
  pre: {boot: 1}
  post: {joining_A1: 1}
  request: A1.INIT
- name: JOINED_A1
  kind: uncontrollable
  pre: {joining_A1: 1}
  post: {joined_A1: 1}
  event: A1.INITOK
- name: INIT_A2
  pre: {joined_A1: 1}
  post: {joining_A2: 1}
  request: A2.INIT
- name: JOINED_A2
  kind: uncontrollable
  pre: {joining_A2: 1}
  post: {joined_A2: 1}
  event: A2.INITOK
- name: INIT_A3
  pre: {joined_A2: 1}
  post: {joining_A3: 1}
  request: A3.INIT
- name: JOINED_A3
  kind: uncontrollable
  pre: {joining_A3: 1}
  post: {joined_A3: 1}
  event: A3.INITOK
- name: INIT_A4
  pre: {joined_A3: 1}
  post: {joining_A4: 1}
  request: A4.INIT
- name: JOINED_A4
  kind: uncontrollable
  pre: {joining_A4: 1}
  post: {joined_A4: 1}
  event: A4.INITOK
- name: INIT_AL
  pre: {joined_A4: 1}
  post: {joining_AL: 1}
  request: AL.INIT
- name: JOINED_AL
  kind: uncontrollable
  pre: {joining_AL: 1}
  post: {joined_AL: 1}
  event: AL.INITOK
- name: INIT_B1
  pre: {joined_AL: 1}
  post: {joining_B1: 1}
  request: B1.INIT
- name: JOINED_B1
  kind: uncontrollable
  pre: {joining_B1: 1}
  post: {joined_B1: 1}
  event: B1.INITOK
- name: INIT_B2
  pre: {joined_B1: 1}
  post: {joining_B2: 1}
  request: B2.INIT
- name: JOINED_B2
  kind: uncontrollable
  pre: {joining_B2: 1}
  post: {joined_B2: 1}
  event: B2.INITOK
- name: INIT_B3
  pre: {joined_B2: 1}
  post: {joining_B3: 1}
  request: B3.INIT
- name: JOINED_B3
  kind: uncontrollable
  pre: {joining_B3: 1}
  post: {joined_B3: 1}
  event: B3.INITOK
- name: INIT_B4
  pre: {joined_B3: 1}
  post: {joining_B4: 1}
  request: B4.INIT
- name: JOINED_B4
  kind: uncontrollable
  pre: {joining_B4: 1}
  post: {joined_B4: 1}
  event: B4.INITOK
- name: INIT_B5
  pre: {joined_B4: 1}
  post: {joining_B5: 1}
  request: B5.INIT
- name: JOINED_B5
  kind: uncontrollable
  pre: {joining_B5: 1}
  post: {joined_B5: 1}
  event: B5.INITOK
- name: INIT_B6
  pre: {joined_B5: 1}
  post: {joining_B6: 1}
  request: B6.INIT
- name: JOINED_B6
  kind: uncontrollable
  pre: {joining_B6: 1}
  post: {joined_B6: 1}
  event: B6.INITOK
- name: INIT_B7
  pre: {joined_B6: 1}
  post: {joining_B7: 1}
  request: B7.INIT
- name: JOINED_B7
  kind: uncontrollable
  pre: {joining_B7: 1}
  post: {joined_B7: 1}
  event: B7.INITOK
- name: INIT_B8
  pre: {joined_B7: 1}
  post: {joining_B8: 1}
  request: B8.INIT
- name: JOINED_B8
  kind: uncontrollable
  pre: {joining_B8: 1}
  post: {joined_B8: 1}
  event: B8.INITOK
- name: INIT_B9
  pre: {joined_B8: 1}
  post: {joining_B9: 1}
  request: B9.INIT
- name: JOINED_B9
  kind: uncontrollable
  pre: {joining_B9: 1}
  post: {joined_B9: 1}
  event: B9.INITOK
- name: INIT_B10
  pre: {joined_B9: 1}
  post: {joining_B10: 1}
  request: B10.INIT
- name: JOINED_B10
  kind: uncontrollable
  pre: {joining_B10: 1}
  post: {joined_B10: 1}
  event: B10.INITOK
- name: INIT_B11
  pre: {joined_B10: 1}
  post: {joining_B11: 1}
  request: B11.INIT
- name: JOINED_B11
  kind: uncontrollable
  pre: {joining_B11: 1}
  post: {joined_B11: 1}
  event: B11.INITOK
- name: INIT_BL
  pre: {joined_B11: 1}
  post: {joining_BL: 1}
  request: BL.INIT
- name: JOINED_BL
  kind: uncontrollable
  pre: {joining_BL: 1}
  post: {joined_BL: 1}
  event: BL.INITOK
- name: INIT_C1
  pre: {joined_BL: 1}
  post: {joining_C1: 1}
  request: C1.INIT
- name: JOINED_C1
  kind: uncontrollable
  pre: {joining_C1: 1}
  post: {joined_C1: 1}
  event: C1.INITOK
- name: INIT_C2
  pre: {joined_C1: 1}
  post: {joining_C2: 1}
  request: C2.INIT
- name: JOINED_C2
  kind: uncontrollable
  pre: {joining_C2: 1}
  post: {joined_C2: 1}
  event: C2.INITOK
- name: INIT_C3
  pre: {joined_C2: 1}
  post: {joining_C3: 1}
  request: C3.INIT
- name: JOINED_C3
  kind: uncontrollable
  pre: {joining_C3: 1}
  post: {joined_C3: 1}
  event: C3.INITOK
- name: INIT_C4
  pre: {joined_C3: 1}
  post: {joining_C4: 1}
  request: C4.INIT
- name: JOINED_C4
  kind: uncontrollable
  pre: {joining_C4: 1}
  post: {joined_C4: 1}
  event: C4.INITOK
- name: INIT_CL
  pre: {joined_C4: 1}
  post: {joining_CL: 1}
  request: CL.INIT
- name: JOINED_CL
  kind: uncontrollable
  pre: {joining_CL: 1}
  post: {joined_CL: 1}
  event: CL.INITOK
- name: READY
  pre: {joined_CL: 1}
  post: {A1_clear: 1}
- name: ADMIT
  pre: {A1_clear: 1, in_flight: 1}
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
  post: {routed: 1}
  event: A1.SEARCHOK
- name: RETRY_SEARCH
  pre: {routed: 1}
  post: {waiting: 1}
  guard: A1.NO_ROUTE
- name: PICK_via_R1_AL
  pre: {routed: 1}
  post: {via_R1_AL: 1}
  guard: A1.PLAN_2
- name: PICK_via_R2_BL
  pre: {routed: 1}
  post: {via_R2_BL: 1}
  guard: A1.PLAN_1
- name: RESERVE_R1
  pre: {via_R1_AL: 1}
  post: {R1_A1: 1}
  guard: AL.PLAN_2
  label: A1 - AL - A3
- name: PICK_via_R4_A4
  pre: {via_R1_AL: 1}
  post: {via_R4_A4: 1}
  guard: AL.PLAN_3
- name: PICK_via_R6_BL
  pre: {via_R1_AL: 1}
  post: {via_R6_BL: 1}
  guard: AL.PLAN_1
- name: PICK_via_R2_AL
  pre: {via_R2_BL: 1}
  post: {via_R2_AL: 1}
  guard: BL.PLAN_2
- name: PICK_via_R3_B3
  pre: {via_R2_BL: 1}
  post: {via_R3_B3: 1}
  guard: BL.PLAN_3
- name: PICK_via_R16_B9
  pre: {via_R2_BL: 1}
  post: {via_R16_B9: 1}
  guard: BL.PLAN_6
- name: PICK_via_R19_B7
  pre: {via_R2_BL: 1}
  post: {via_R19_B7: 1}
  guard: BL.PLAN_4
- name: PICK_via_R20_B8
  pre: {via_R2_BL: 1}
  post: {via_R20_B8: 1}
  guard: BL.PLAN_5
- name: RESERVE_R2
  pre: {via_R2_AL: 1}
  post: {R2_A1: 1}
  guard: AL.PLAN_2
  label: A1 - B1 - BL - B2 - A2 - AL - A3
- name: PICK_via_R7_A4
  pre: {via_R2_AL: 1}
  post: {via_R7_A4: 1}
  guard: AL.PLAN_3
- name: PICK_via_R3_A4
  pre: {via_R3_B3: 1}
  post: {via_R3_A4: 1}
  guard: B3.PLAN_1
- name: RESERVE_R9
  pre: {via_R3_B3: 1}
  post: {R9_A1: 1}
  guard: B3.PLAN_3
  label: A1 - B1 - BL - B3 - B4
- name: RESERVE_R13
  pre: {via_R3_B3: 1}
  post: {R13_A1: 1}
  guard: B3.PLAN_4
  label: A1 - B1 - BL - B3 - B5
- name: RESERVE_R3
  pre: {via_R3_A4: 1}
  post: {R3_A1: 1}
  guard: A4.PLAN_1
  label: A1 - B1 - BL - B3 - A4 - AL - A3
- name: RESERVE_R5
  pre: {via_R3_A4: 1}
  post: {R5_A1: 1}
  guard: A4.PLAN_END
  label: A1 - B1 - BL - B3 - A4
- name: RESERVE_R4
  pre: {via_R4_A4: 1}
  post: {R4_A1: 1}
  guard: A4.PLAN_END
  label: A1 - AL - A4
- name: PICK_via_R8_B3
  pre: {via_R4_A4: 1}
  post: {via_R8_B3: 1}
  guard: A4.PLAN_2
- name: PICK_via_R6_B3
  pre: {via_R6_BL: 1}
  post: {via_R6_B3: 1}
  guard: BL.PLAN_3
- name: PICK_via_R17_B9
  pre: {via_R6_BL: 1}
  post: {via_R17_B9: 1}
  guard: BL.PLAN_6
- name: PICK_via_R21_B7
  pre: {via_R6_BL: 1}
  post: {via_R21_B7: 1}
  guard: BL.PLAN_4
- name: PICK_via_R22_B8
  pre: {via_R6_BL: 1}
  post: {via_R22_B8: 1}
  guard: BL.PLAN_5
- name: RESERVE_R6
  pre: {via_R6_B3: 1}
  post: {R6_A1: 1}
  guard: B3.PLAN_1
  label: A1 - AL - A2 - B2 - BL - B3 - A4
- name: RESERVE_R10
  pre: {via_R6_B3: 1}
  post: {R10_A1: 1}
  guard: B3.PLAN_3
  label: A1 - AL - A2 - B2 - BL - B3 - B4
- name: RESERVE_R14
  pre: {via_R6_B3: 1}
  post: {R14_A1: 1}
  guard: B3.PLAN_4
  label: A1 - AL - A2 - B2 - BL - B3 - B5
- name: RESERVE_R7
  pre: {via_R7_A4: 1}
  post: {R7_A1: 1}
  guard: A4.PLAN_END
  label: A1 - B1 - BL - B2 - A2 - AL - A4
- name: PICK_via_R11_B3
  pre: {via_R7_A4: 1}
  post: {via_R11_B3: 1}
  guard: A4.PLAN_2
- name: RESERVE_R8
  pre: {via_R8_B3: 1}
  post: {R8_A1: 1}
  guard: B3.PLAN_3
  label: A1 - AL - A4 - B3 - B4
- name: RESERVE_R12
  pre: {via_R8_B3: 1}
  post: {R12_A1: 1}
  guard: B3.PLAN_4
  label: A1 - AL - A4 - B3 - B5
- name: PICK_via_R18_BL
  pre: {via_R8_B3: 1}
  post: {via_R18_BL: 1}
  guard: B3.PLAN_2
- name: RESERVE_R11
  pre: {via_R11_B3: 1}
  post: {R11_A1: 1}
  guard: B3.PLAN_3
  label: A1 - B1 - BL - B2 - A2 - AL - A4 - B3 - B4
- name: RESERVE_R15
  pre: {via_R11_B3: 1}
  post: {R15_A1: 1}
  guard: B3.PLAN_4
  label: A1 - B1 - BL - B2 - A2 - AL - A4 - B3 - B5
- name: RESERVE_R16
  pre: {via_R16_B9: 1}
  post: {R16_A1: 1}
  guard: B9.PLAN_2
  label: A1 - B1 - BL - B9 - B6
- name: PICK_via_R29_C3
  pre: {via_R16_B9: 1}
  post: {via_R29_C3: 1}
  guard: B9.PLAN_3
- name: RESERVE_R17
  pre: {via_R17_B9: 1}
  post: {R17_A1: 1}
  guard: B9.PLAN_2
  label: A1 - AL - A2 - B2 - BL - B9 - B6
- name: PICK_via_R31_C3
  pre: {via_R17_B9: 1}
  post: {via_R31_C3: 1}
  guard: B9.PLAN_3
- name: PICK_via_R18_B9
  pre: {via_R18_BL: 1}
  post: {via_R18_B9: 1}
  guard: BL.PLAN_6
- name: PICK_via_R23_B7
  pre: {via_R18_BL: 1}
  post: {via_R23_B7: 1}
  guard: BL.PLAN_4
- name: PICK_via_R24_B8
  pre: {via_R18_BL: 1}
  post: {via_R24_B8: 1}
  guard: BL.PLAN_5
- name: RESERVE_R18
  pre: {via_R18_B9: 1}
  post: {R18_A1: 1}
  guard: B9.PLAN_2
  label: A1 - AL - A4 - B3 - BL - B9 - B6
- name: PICK_via_R33_C3
  pre: {via_R18_B9: 1}
  post: {via_R33_C3: 1}
  guard: B9.PLAN_3
- name: PICK_via_R19_CL
  pre: {via_R19_B7: 1}
  post: {via_R19_CL: 1}
  guard: B7.PLAN_3
- name: RESERVE_R34
  pre: {via_R19_B7: 1}
  post: {R34_A1: 1}
  guard: B7.PLAN_2
  label: A1 - B1 - BL - B7 - B11
- name: PICK_via_R19_C3
  pre: {via_R19_CL: 1}
  post: {via_R19_C3: 1}
  guard: CL.PLAN_3
- name: RESERVE_R28
  pre: {via_R19_CL: 1}
  post: {R28_A1: 1}
  guard: CL.PLAN_2
  label: A1 - B1 - BL - B7 - C1 - CL - C2 - B8 - B10
- name: RESERVE_R52
  pre: {via_R19_CL: 1}
  post: {R52_A1: 1}
  guard: CL.PLAN_4
  label: A1 - B1 - BL - B7 - C1 - CL - C4
- name: RESERVE_R19
  pre: {via_R19_C3: 1}
  post: {R19_A1: 1}
  guard: C3.PLAN_1
  label: A1 - B1 - BL - B7 - C1 - CL - C3 - B9 - B6
- name: RESERVE_R46
  pre: {via_R19_C3: 1}
  post: {R46_A1: 1}
  guard: C3.PLAN_END
  label: A1 - B1 - BL - B7 - C1 - CL - C3
- name: PICK_via_R20_CL
  pre: {via_R20_B8: 1}
  post: {via_R20_CL: 1}
  guard: B8.PLAN_3
- name: RESERVE_R25
  pre: {via_R20_B8: 1}
  post: {R25_A1: 1}
  guard: B8.PLAN_2
  label: A1 - B1 - BL - B8 - B10
- name: PICK_via_R20_C3
  pre: {via_R20_CL: 1}
  post: {via_R20_C3: 1}
  guard: CL.PLAN_3
- name: RESERVE_R37
  pre: {via_R20_CL: 1}
  post: {R37_A1: 1}
  guard: CL.PLAN_1
  label: A1 - B1 - BL - B8 - C2 - CL - C1 - B7 - B11
- name: RESERVE_R53
  pre: {via_R20_CL: 1}
  post: {R53_A1: 1}
  guard: CL.PLAN_4
  label: A1 - B1 - BL - B8 - C2 - CL - C4
- name: RESERVE_R20
  pre: {via_R20_C3: 1}
  post: {R20_A1: 1}
  guard: C3.PLAN_1
  label: A1 - B1 - BL - B8 - C2 - CL - C3 - B9 - B6
- name: RESERVE_R47
  pre: {via_R20_C3: 1}
  post: {R47_A1: 1}
  guard: C3.PLAN_END
  label: A1 - B1 - BL - B8 - C2 - CL - C3
- name: PICK_via_R21_CL
  pre: {via_R21_B7: 1}
  post: {via_R21_CL: 1}
  guard: B7.PLAN_3
- name: RESERVE_R35
  pre: {via_R21_B7: 1}
  post: {R35_A1: 1}
  guard: B7.PLAN_2
  label: A1 - AL - A2 - B2 - BL - B7 - B11
- name: PICK_via_R21_C3
  pre: {via_R21_CL: 1}
  post: {via_R21_C3: 1}
  guard: CL.PLAN_3
- name: RESERVE_R30
  pre: {via_R21_CL: 1}
  post: {R30_A1: 1}
  guard: CL.PLAN_2
  label: A1 - AL - A2 - B2 - BL - B7 - C1 - CL - C2 - B8 - B10
- name: RESERVE_R55
  pre: {via_R21_CL: 1}
  post: {R55_A1: 1}
  guard: CL.PLAN_4
  label: A1 - AL - A2 - B2 - BL - B7 - C1 - CL - C4
- name: RESERVE_R21
  pre: {via_R21_C3: 1}
  post: {R21_A1: 1}
  guard: C3.PLAN_1
  label: A1 - AL - A2 - B2 - BL - B7 - C1 - CL - C3 - B9 - B6
- name: RESERVE_R48
  pre: {via_R21_C3: 1}
  post: {R48_A1: 1}
  guard: C3.PLAN_END
  label: A1 - AL - A2 - B2 - BL - B7 - C1 - CL - C3
- name: PICK_via_R22_CL
  pre: {via_R22_B8: 1}
  post: {via_R22_CL: 1}
  guard: B8.PLAN_3
- name: RESERVE_R26
  pre: {via_R22_B8: 1}
  post: {R26_A1: 1}
  guard: B8.PLAN_2
  label: A1 - AL - A2 - B2 - BL - B8 - B10
- name: PICK_via_R22_C3
  pre: {via_R22_CL: 1}
  post: {via_R22_C3: 1}
  guard: CL.PLAN_3
- name: RESERVE_R39
  pre: {via_R22_CL: 1}
  post: {R39_A1: 1}
  guard: CL.PLAN_1
  label: A1 - AL - A2 - B2 - BL - B8 - C2 - CL - C1 - B7 - B11
- name: RESERVE_R56
  pre: {via_R22_CL: 1}
  post: {R56_A1: 1}
  guard: CL.PLAN_4
  label: A1 - AL - A2 - B2 - BL - B8 - C2 - CL - C4
- name: RESERVE_R22
  pre: {via_R22_C3: 1}
  post: {R22_A1: 1}
  guard: C3.PLAN_1
  label: A1 - AL - A2 - B2 - BL - B8 - C2 - CL - C3 - B9 - B6
- name: RESERVE_R49
  pre: {via_R22_C3: 1}
  post: {R49_A1: 1}
  guard: C3.PLAN_END
  label: A1 - AL - A2 - B2 - BL - B8 - C2 - CL - C3
- name: PICK_via_R23_CL
  pre: {via_R23_B7: 1}
  post: {via_R23_CL: 1}
  guard: B7.PLAN_3
- name: RESERVE_R36
  pre: {via_R23_B7: 1}
  post: {R36_A1: 1}
  guard: B7.PLAN_2
  label: A1 - AL - A4 - B3 - BL - B7 - B11
- name: PICK_via_R23_C3
  pre: {via_R23_CL: 1}
  post: {via_R23_C3: 1}
  guard: CL.PLAN_3
- name: RESERVE_R32
  pre: {via_R23_CL: 1}
  post: {R32_A1: 1}
  guard: CL.PLAN_2
  label: A1 - AL - A4 - B3 - BL - B7 - C1 - CL - C2 - B8 - B10
- name: RESERVE_R58
  pre: {via_R23_CL: 1}
  post: {R58_A1: 1}
  guard: CL.PLAN_4
  label: A1 - AL - A4 - B3 - BL - B7 - C1 - CL - C4
- name: RESERVE_R23
  pre: {via_R23_C3: 1}
  post: {R23_A1: 1}
  guard: C3.PLAN_1
  label: A1 - AL - A4 - B3 - BL - B7 - C1 - CL - C3 - B9 - B6
- name: RESERVE_R50
  pre: {via_R23_C3: 1}
  post: {R50_A1: 1}
  guard: C3.PLAN_END
  label: A1 - AL - A4 - B3 - BL - B7 - C1 - CL - C3
- name: PICK_via_R24_CL
  pre: {via_R24_B8: 1}
  post: {via_R24_CL: 1}
  guard: B8.PLAN_3
- name: RESERVE_R27
  pre: {via_R24_B8: 1}
  post: {R27_A1: 1}
  guard: B8.PLAN_2
  label: A1 - AL - A4 - B3 - BL - B8 - B10
- name: PICK_via_R24_C3
  pre: {via_R24_CL: 1}
  post: {via_R24_C3: 1}
  guard: CL.PLAN_3
- name: RESERVE_R41
  pre: {via_R24_CL: 1}
  post: {R41_A1: 1}
  guard: CL.PLAN_1
  label: A1 - AL - A4 - B3 - BL - B8 - C2 - CL - C1 - B7 - B11
- name: RESERVE_R59
  pre: {via_R24_CL: 1}
  post: {R59_A1: 1}
  guard: CL.PLAN_4
  label: A1 - AL - A4 - B3 - BL - B8 - C2 - CL - C4
- name: RESERVE_R24
  pre: {via_R24_C3: 1}
  post: {R24_A1: 1}
  guard: C3.PLAN_1
  label: A1 - AL - A4 - B3 - BL - B8 - C2 - CL - C3 - B9 - B6
- name: RESERVE_R51
  pre: {via_R24_C3: 1}
  post: {R51_A1: 1}
  guard: C3.PLAN_END
  label: A1 - AL - A4 - B3 - BL - B8 - C2 - CL - C3
- name: PICK_via_R29_CL
  pre: {via_R29_C3: 1}
  post: {via_R29_CL: 1}
  guard: C3.PLAN_2
- name: RESERVE_R43
  pre: {via_R29_C3: 1}
  post: {R43_A1: 1}
  guard: C3.PLAN_END
  label: A1 - B1 - BL - B9 - C3
- name: RESERVE_R29
  pre: {via_R29_CL: 1}
  post: {R29_A1: 1}
  guard: CL.PLAN_2
  label: A1 - B1 - BL - B9 - C3 - CL - C2 - B8 - B10
- name: RESERVE_R38
  pre: {via_R29_CL: 1}
  post: {R38_A1: 1}
  guard: CL.PLAN_1
  label: A1 - B1 - BL - B9 - C3 - CL - C1 - B7 - B11
- name: RESERVE_R54
  pre: {via_R29_CL: 1}
  post: {R54_A1: 1}
  guard: CL.PLAN_4
  label: A1 - B1 - BL - B9 - C3 - CL - C4
- name: PICK_via_R31_CL
  pre: {via_R31_C3: 1}
  post: {via_R31_CL: 1}
  guard: C3.PLAN_2
- name: RESERVE_R44
  pre: {via_R31_C3: 1}
  post: {R44_A1: 1}
  guard: C3.PLAN_END
  label: A1 - AL - A2 - B2 - BL - B9 - C3
- name: RESERVE_R31
  pre: {via_R31_CL: 1}
  post: {R31_A1: 1}
  guard: CL.PLAN_2
  label: A1 - AL - A2 - B2 - BL - B9 - C3 - CL - C2 - B8 - B10
- name: RESERVE_R40
  pre: {via_R31_CL: 1}
  post: {R40_A1: 1}
  guard: CL.PLAN_1
  label: A1 - AL - A2 - B2 - BL - B9 - C3 - CL - C1 - B7 - B11
- name: RESERVE_R57
  pre: {via_R31_CL: 1}
  post: {R57_A1: 1}
  guard: CL.PLAN_4
  label: A1 - AL - A2 - B2 - BL - B9 - C3 - CL - C4
- name: PICK_via_R33_CL
  pre: {via_R33_C3: 1}
  post: {via_R33_CL: 1}
  guard: C3.PLAN_2
- name: RESERVE_R45
  pre: {via_R33_C3: 1}
  post: {R45_A1: 1}
  guard: C3.PLAN_END
  label: A1 - AL - A4 - B3 - BL - B9 - C3
- name: RESERVE_R33
  pre: {via_R33_CL: 1}
  post: {R33_A1: 1}
  guard: CL.PLAN_2
  label: A1 - AL - A4 - B3 - BL - B9 - C3 - CL - C2 - B8 - B10
- name: RESERVE_R42
  pre: {via_R33_CL: 1}
  post: {R42_A1: 1}
  guard: CL.PLAN_1
  label: A1 - AL - A4 - B3 - BL - B9 - C3 - CL - C1 - B7 - B11
- name: RESERVE_R60
  pre: {via_R33_CL: 1}
  post: {R60_A1: 1}
  guard: CL.PLAN_4
  label: A1 - AL - A4 - B3 - BL - B9 - C3 - CL - C4
- name: GO_R1_A1_AL
  pre: {R1_A1: 1}
  post: {R1_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R1_AL_A3
  pre: {R1_AL: 1}
  post: {R1_AL_A3: 1}
  request: AL.REQ_DELIVER2
  guard: AL.NEXT_2
- name: GO_R2_A1_B1
  pre: {R2_A1: 1}
  post: {R2_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R2_B1_BL
  pre: {R2_B1: 1}
  post: {R2_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R2_BL_B2
  pre: {R2_BL: 1}
  post: {R2_BL_B2: 1}
  request: BL.REQ_DELIVER2
  guard: BL.NEXT_2
- name: GO_R2_B2_A2
  pre: {R2_B2: 1}
  post: {R2_B2_A2: 1}
  request: B2.REQ_DELIVER1
  guard: B2.NEXT_1
- name: GO_R2_A2_AL
  pre: {R2_A2: 1}
  post: {R2_A2_AL: 1}
  request: A2.REQ_DELIVER1
  guard: A2.NEXT_1
- name: GO_R3_A1_B1
  pre: {R3_A1: 1}
  post: {R3_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R3_B1_BL
  pre: {R3_B1: 1}
  post: {R3_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R3_BL_B3
  pre: {R3_BL: 1}
  post: {R3_BL_B3: 1}
  request: BL.REQ_DELIVER3
  guard: BL.NEXT_3
- name: GO_R3_B3_A4
  pre: {R3_B3: 1}
  post: {R3_B3_A4: 1}
  request: B3.REQ_DELIVER1
  guard: B3.NEXT_1
- name: GO_R3_A4_AL
  pre: {R3_A4: 1}
  post: {R3_A4_AL: 1}
  request: A4.REQ_DELIVER1
  guard: A4.NEXT_1
- name: GO_R4_A1_AL
  pre: {R4_A1: 1}
  post: {R4_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R4_AL_A4
  pre: {R4_AL: 1}
  post: {R4_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R5_A1_B1
  pre: {R5_A1: 1}
  post: {R5_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R5_B1_BL
  pre: {R5_B1: 1}
  post: {R5_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R5_BL_B3
  pre: {R5_BL: 1}
  post: {R5_BL_B3: 1}
  request: BL.REQ_DELIVER3
  guard: BL.NEXT_3
- name: GO_R5_B3_A4
  pre: {R5_B3: 1}
  post: {R5_B3_A4: 1}
  request: B3.REQ_DELIVER1
  guard: B3.NEXT_1
- name: GO_R6_A1_AL
  pre: {R6_A1: 1}
  post: {R6_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R6_AL_A2
  pre: {R6_AL: 1}
  post: {R6_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R6_A2_B2
  pre: {R6_A2: 1}
  post: {R6_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R6_B2_BL
  pre: {R6_B2: 1}
  post: {R6_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R7_A1_B1
  pre: {R7_A1: 1}
  post: {R7_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R7_B1_BL
  pre: {R7_B1: 1}
  post: {R7_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R7_BL_B2
  pre: {R7_BL: 1}
  post: {R7_BL_B2: 1}
  request: BL.REQ_DELIVER2
  guard: BL.NEXT_2
- name: GO_R7_B2_A2
  pre: {R7_B2: 1}
  post: {R7_B2_A2: 1}
  request: B2.REQ_DELIVER1
  guard: B2.NEXT_1
- name: GO_R7_A2_AL
  pre: {R7_A2: 1}
  post: {R7_A2_AL: 1}
  request: A2.REQ_DELIVER1
  guard: A2.NEXT_1
- name: GO_R8_A1_AL
  pre: {R8_A1: 1}
  post: {R8_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R8_AL_A4
  pre: {R8_AL: 1}
  post: {R8_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R8_A4_B3
  pre: {R8_A4: 1}
  post: {R8_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R8_B3_B4
  pre: {R8_B3: 1}
  post: {R8_B3_B4: 1}
  request: B3.REQ_DELIVER3
  guard: B3.NEXT_3
- name: GO_R9_A1_B1
  pre: {R9_A1: 1}
  post: {R9_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R9_B1_BL
  pre: {R9_B1: 1}
  post: {R9_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R9_BL_B3
  pre: {R9_BL: 1}
  post: {R9_BL_B3: 1}
  request: BL.REQ_DELIVER3
  guard: BL.NEXT_3
- name: GO_R10_A1_AL
  pre: {R10_A1: 1}
  post: {R10_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R10_AL_A2
  pre: {R10_AL: 1}
  post: {R10_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R10_A2_B2
  pre: {R10_A2: 1}
  post: {R10_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R10_B2_BL
  pre: {R10_B2: 1}
  post: {R10_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R11_A1_B1
  pre: {R11_A1: 1}
  post: {R11_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R11_B1_BL
  pre: {R11_B1: 1}
  post: {R11_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R11_BL_B2
  pre: {R11_BL: 1}
  post: {R11_BL_B2: 1}
  request: BL.REQ_DELIVER2
  guard: BL.NEXT_2
- name: GO_R11_B2_A2
  pre: {R11_B2: 1}
  post: {R11_B2_A2: 1}
  request: B2.REQ_DELIVER1
  guard: B2.NEXT_1
- name: GO_R11_A2_AL
  pre: {R11_A2: 1}
  post: {R11_A2_AL: 1}
  request: A2.REQ_DELIVER1
  guard: A2.NEXT_1
- name: GO_R12_A1_AL
  pre: {R12_A1: 1}
  post: {R12_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R12_AL_A4
  pre: {R12_AL: 1}
  post: {R12_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R12_A4_B3
  pre: {R12_A4: 1}
  post: {R12_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R12_B3_B5
  pre: {R12_B3: 1}
  post: {R12_B3_B5: 1}
  request: B3.REQ_DELIVER4
  guard: B3.NEXT_4
- name: GO_R13_A1_B1
  pre: {R13_A1: 1}
  post: {R13_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R13_B1_BL
  pre: {R13_B1: 1}
  post: {R13_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R13_BL_B3
  pre: {R13_BL: 1}
  post: {R13_BL_B3: 1}
  request: BL.REQ_DELIVER3
  guard: BL.NEXT_3
- name: GO_R14_A1_AL
  pre: {R14_A1: 1}
  post: {R14_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R14_AL_A2
  pre: {R14_AL: 1}
  post: {R14_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R14_A2_B2
  pre: {R14_A2: 1}
  post: {R14_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R14_B2_BL
  pre: {R14_B2: 1}
  post: {R14_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R15_A1_B1
  pre: {R15_A1: 1}
  post: {R15_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R15_B1_BL
  pre: {R15_B1: 1}
  post: {R15_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R15_BL_B2
  pre: {R15_BL: 1}
  post: {R15_BL_B2: 1}
  request: BL.REQ_DELIVER2
  guard: BL.NEXT_2
- name: GO_R15_B2_A2
  pre: {R15_B2: 1}
  post: {R15_B2_A2: 1}
  request: B2.REQ_DELIVER1
  guard: B2.NEXT_1
- name: GO_R15_A2_AL
  pre: {R15_A2: 1}
  post: {R15_A2_AL: 1}
  request: A2.REQ_DELIVER1
  guard: A2.NEXT_1
- name: GO_R16_A1_B1
  pre: {R16_A1: 1}
  post: {R16_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R16_B1_BL
  pre: {R16_B1: 1}
  post: {R16_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R16_BL_B9
  pre: {R16_BL: 1}
  post: {R16_BL_B9: 1}
  request: BL.REQ_DELIVER6
  guard: BL.NEXT_6
- name: GO_R16_B9_B6
  pre: {R16_B9: 1}
  post: {R16_B9_B6: 1}
  request: B9.REQ_DELIVER2
  guard: B9.NEXT_2
- name: GO_R17_A1_AL
  pre: {R17_A1: 1}
  post: {R17_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R17_AL_A2
  pre: {R17_AL: 1}
  post: {R17_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R17_A2_B2
  pre: {R17_A2: 1}
  post: {R17_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R17_B2_BL
  pre: {R17_B2: 1}
  post: {R17_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R18_A1_AL
  pre: {R18_A1: 1}
  post: {R18_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R18_AL_A4
  pre: {R18_AL: 1}
  post: {R18_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R18_A4_B3
  pre: {R18_A4: 1}
  post: {R18_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R18_B3_BL
  pre: {R18_B3: 1}
  post: {R18_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R19_A1_B1
  pre: {R19_A1: 1}
  post: {R19_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R19_B1_BL
  pre: {R19_B1: 1}
  post: {R19_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R19_BL_B7
  pre: {R19_BL: 1}
  post: {R19_BL_B7: 1}
  request: BL.REQ_DELIVER4
  guard: BL.NEXT_4
- name: GO_R19_B7_C1
  pre: {R19_B7: 1}
  post: {R19_B7_C1: 1}
  request: B7.REQ_DELIVER3
  guard: B7.NEXT_3
- name: GO_R19_C1_CL
  pre: {R19_C1: 1}
  post: {R19_C1_CL: 1}
  request: C1.REQ_DELIVER2
  guard: C1.NEXT_2
- name: GO_R19_CL_C3
  pre: {R19_CL: 1}
  post: {R19_CL_C3: 1}
  request: CL.REQ_DELIVER3
  guard: CL.NEXT_3
- name: GO_R19_C3_B9
  pre: {R19_C3: 1}
  post: {R19_C3_B9: 1}
  request: C3.REQ_DELIVER1
  guard: C3.NEXT_1
- name: GO_R20_A1_B1
  pre: {R20_A1: 1}
  post: {R20_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R20_B1_BL
  pre: {R20_B1: 1}
  post: {R20_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R20_BL_B8
  pre: {R20_BL: 1}
  post: {R20_BL_B8: 1}
  request: BL.REQ_DELIVER5
  guard: BL.NEXT_5
- name: GO_R20_B8_C2
  pre: {R20_B8: 1}
  post: {R20_B8_C2: 1}
  request: B8.REQ_DELIVER3
  guard: B8.NEXT_3
- name: GO_R20_C2_CL
  pre: {R20_C2: 1}
  post: {R20_C2_CL: 1}
  request: C2.REQ_DELIVER2
  guard: C2.NEXT_2
- name: GO_R21_A1_AL
  pre: {R21_A1: 1}
  post: {R21_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R21_AL_A2
  pre: {R21_AL: 1}
  post: {R21_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R21_A2_B2
  pre: {R21_A2: 1}
  post: {R21_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R21_B2_BL
  pre: {R21_B2: 1}
  post: {R21_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R22_A1_AL
  pre: {R22_A1: 1}
  post: {R22_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R22_AL_A2
  pre: {R22_AL: 1}
  post: {R22_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R22_A2_B2
  pre: {R22_A2: 1}
  post: {R22_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R22_B2_BL
  pre: {R22_B2: 1}
  post: {R22_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R23_A1_AL
  pre: {R23_A1: 1}
  post: {R23_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R23_AL_A4
  pre: {R23_AL: 1}
  post: {R23_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R23_A4_B3
  pre: {R23_A4: 1}
  post: {R23_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R23_B3_BL
  pre: {R23_B3: 1}
  post: {R23_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R24_A1_AL
  pre: {R24_A1: 1}
  post: {R24_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R24_AL_A4
  pre: {R24_AL: 1}
  post: {R24_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R24_A4_B3
  pre: {R24_A4: 1}
  post: {R24_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R24_B3_BL
  pre: {R24_B3: 1}
  post: {R24_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R25_A1_B1
  pre: {R25_A1: 1}
  post: {R25_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R25_B1_BL
  pre: {R25_B1: 1}
  post: {R25_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R25_BL_B8
  pre: {R25_BL: 1}
  post: {R25_BL_B8: 1}
  request: BL.REQ_DELIVER5
  guard: BL.NEXT_5
- name: GO_R25_B8_B10
  pre: {R25_B8: 1}
  post: {R25_B8_B10: 1}
  request: B8.REQ_DELIVER2
  guard: B8.NEXT_2
- name: GO_R26_A1_AL
  pre: {R26_A1: 1}
  post: {R26_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R26_AL_A2
  pre: {R26_AL: 1}
  post: {R26_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R26_A2_B2
  pre: {R26_A2: 1}
  post: {R26_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R26_B2_BL
  pre: {R26_B2: 1}
  post: {R26_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R27_A1_AL
  pre: {R27_A1: 1}
  post: {R27_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R27_AL_A4
  pre: {R27_AL: 1}
  post: {R27_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R27_A4_B3
  pre: {R27_A4: 1}
  post: {R27_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R27_B3_BL
  pre: {R27_B3: 1}
  post: {R27_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R28_A1_B1
  pre: {R28_A1: 1}
  post: {R28_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R28_B1_BL
  pre: {R28_B1: 1}
  post: {R28_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R28_BL_B7
  pre: {R28_BL: 1}
  post: {R28_BL_B7: 1}
  request: BL.REQ_DELIVER4
  guard: BL.NEXT_4
- name: GO_R28_B7_C1
  pre: {R28_B7: 1}
  post: {R28_B7_C1: 1}
  request: B7.REQ_DELIVER3
  guard: B7.NEXT_3
- name: GO_R28_C1_CL
  pre: {R28_C1: 1}
  post: {R28_C1_CL: 1}
  request: C1.REQ_DELIVER2
  guard: C1.NEXT_2
- name: GO_R28_CL_C2
  pre: {R28_CL: 1}
  post: {R28_CL_C2: 1}
  request: CL.REQ_DELIVER2
  guard: CL.NEXT_2
- name: GO_R28_C2_B8
  pre: {R28_C2: 1}
  post: {R28_C2_B8: 1}
  request: C2.REQ_DELIVER1
  guard: C2.NEXT_1
- name: GO_R29_A1_B1
  pre: {R29_A1: 1}
  post: {R29_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R29_B1_BL
  pre: {R29_B1: 1}
  post: {R29_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R29_BL_B9
  pre: {R29_BL: 1}
  post: {R29_BL_B9: 1}
  request: BL.REQ_DELIVER6
  guard: BL.NEXT_6
- name: GO_R29_B9_C3
  pre: {R29_B9: 1}
  post: {R29_B9_C3: 1}
  request: B9.REQ_DELIVER3
  guard: B9.NEXT_3
- name: GO_R29_C3_CL
  pre: {R29_C3: 1}
  post: {R29_C3_CL: 1}
  request: C3.REQ_DELIVER2
  guard: C3.NEXT_2
- name: GO_R30_A1_AL
  pre: {R30_A1: 1}
  post: {R30_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R30_AL_A2
  pre: {R30_AL: 1}
  post: {R30_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R30_A2_B2
  pre: {R30_A2: 1}
  post: {R30_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R30_B2_BL
  pre: {R30_B2: 1}
  post: {R30_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R31_A1_AL
  pre: {R31_A1: 1}
  post: {R31_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R31_AL_A2
  pre: {R31_AL: 1}
  post: {R31_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R31_A2_B2
  pre: {R31_A2: 1}
  post: {R31_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R31_B2_BL
  pre: {R31_B2: 1}
  post: {R31_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R32_A1_AL
  pre: {R32_A1: 1}
  post: {R32_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R32_AL_A4
  pre: {R32_AL: 1}
  post: {R32_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R32_A4_B3
  pre: {R32_A4: 1}
  post: {R32_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R32_B3_BL
  pre: {R32_B3: 1}
  post: {R32_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R33_A1_AL
  pre: {R33_A1: 1}
  post: {R33_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R33_AL_A4
  pre: {R33_AL: 1}
  post: {R33_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R33_A4_B3
  pre: {R33_A4: 1}
  post: {R33_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R33_B3_BL
  pre: {R33_B3: 1}
  post: {R33_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R34_A1_B1
  pre: {R34_A1: 1}
  post: {R34_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R34_B1_BL
  pre: {R34_B1: 1}
  post: {R34_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R34_BL_B7
  pre: {R34_BL: 1}
  post: {R34_BL_B7: 1}
  request: BL.REQ_DELIVER4
  guard: BL.NEXT_4
- name: GO_R34_B7_B11
  pre: {R34_B7: 1}
  post: {R34_B7_B11: 1}
  request: B7.REQ_DELIVER2
  guard: B7.NEXT_2
- name: GO_R35_A1_AL
  pre: {R35_A1: 1}
  post: {R35_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R35_AL_A2
  pre: {R35_AL: 1}
  post: {R35_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R35_A2_B2
  pre: {R35_A2: 1}
  post: {R35_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R35_B2_BL
  pre: {R35_B2: 1}
  post: {R35_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R36_A1_AL
  pre: {R36_A1: 1}
  post: {R36_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R36_AL_A4
  pre: {R36_AL: 1}
  post: {R36_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R36_A4_B3
  pre: {R36_A4: 1}
  post: {R36_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R36_B3_BL
  pre: {R36_B3: 1}
  post: {R36_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R37_A1_B1
  pre: {R37_A1: 1}
  post: {R37_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R37_B1_BL
  pre: {R37_B1: 1}
  post: {R37_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R37_BL_B8
  pre: {R37_BL: 1}
  post: {R37_BL_B8: 1}
  request: BL.REQ_DELIVER5
  guard: BL.NEXT_5
- name: GO_R37_B8_C2
  pre: {R37_B8: 1}
  post: {R37_B8_C2: 1}
  request: B8.REQ_DELIVER3
  guard: B8.NEXT_3
- name: GO_R37_C2_CL
  pre: {R37_C2: 1}
  post: {R37_C2_CL: 1}
  request: C2.REQ_DELIVER2
  guard: C2.NEXT_2
- name: GO_R37_CL_C1
  pre: {R37_CL: 1}
  post: {R37_CL_C1: 1}
  request: CL.REQ_DELIVER1
  guard: CL.NEXT_1
- name: GO_R37_C1_B7
  pre: {R37_C1: 1}
  post: {R37_C1_B7: 1}
  request: C1.REQ_DELIVER1
  guard: C1.NEXT_1
- name: GO_R38_A1_B1
  pre: {R38_A1: 1}
  post: {R38_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R38_B1_BL
  pre: {R38_B1: 1}
  post: {R38_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R38_BL_B9
  pre: {R38_BL: 1}
  post: {R38_BL_B9: 1}
  request: BL.REQ_DELIVER6
  guard: BL.NEXT_6
- name: GO_R38_B9_C3
  pre: {R38_B9: 1}
  post: {R38_B9_C3: 1}
  request: B9.REQ_DELIVER3
  guard: B9.NEXT_3
- name: GO_R38_C3_CL
  pre: {R38_C3: 1}
  post: {R38_C3_CL: 1}
  request: C3.REQ_DELIVER2
  guard: C3.NEXT_2
- name: GO_R39_A1_AL
  pre: {R39_A1: 1}
  post: {R39_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R39_AL_A2
  pre: {R39_AL: 1}
  post: {R39_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R39_A2_B2
  pre: {R39_A2: 1}
  post: {R39_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R39_B2_BL
  pre: {R39_B2: 1}
  post: {R39_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R40_A1_AL
  pre: {R40_A1: 1}
  post: {R40_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R40_AL_A2
  pre: {R40_AL: 1}
  post: {R40_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R40_A2_B2
  pre: {R40_A2: 1}
  post: {R40_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R40_B2_BL
  pre: {R40_B2: 1}
  post: {R40_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R41_A1_AL
  pre: {R41_A1: 1}
  post: {R41_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R41_AL_A4
  pre: {R41_AL: 1}
  post: {R41_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R41_A4_B3
  pre: {R41_A4: 1}
  post: {R41_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R41_B3_BL
  pre: {R41_B3: 1}
  post: {R41_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R42_A1_AL
  pre: {R42_A1: 1}
  post: {R42_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R42_AL_A4
  pre: {R42_AL: 1}
  post: {R42_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R42_A4_B3
  pre: {R42_A4: 1}
  post: {R42_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R42_B3_BL
  pre: {R42_B3: 1}
  post: {R42_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R43_A1_B1
  pre: {R43_A1: 1}
  post: {R43_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R43_B1_BL
  pre: {R43_B1: 1}
  post: {R43_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R43_BL_B9
  pre: {R43_BL: 1}
  post: {R43_BL_B9: 1}
  request: BL.REQ_DELIVER6
  guard: BL.NEXT_6
- name: GO_R43_B9_C3
  pre: {R43_B9: 1}
  post: {R43_B9_C3: 1}
  request: B9.REQ_DELIVER3
  guard: B9.NEXT_3
- name: GO_R44_A1_AL
  pre: {R44_A1: 1}
  post: {R44_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R44_AL_A2
  pre: {R44_AL: 1}
  post: {R44_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R44_A2_B2
  pre: {R44_A2: 1}
  post: {R44_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R44_B2_BL
  pre: {R44_B2: 1}
  post: {R44_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R45_A1_AL
  pre: {R45_A1: 1}
  post: {R45_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R45_AL_A4
  pre: {R45_AL: 1}
  post: {R45_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R45_A4_B3
  pre: {R45_A4: 1}
  post: {R45_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R45_B3_BL
  pre: {R45_B3: 1}
  post: {R45_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R46_A1_B1
  pre: {R46_A1: 1}
  post: {R46_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R46_B1_BL
  pre: {R46_B1: 1}
  post: {R46_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R46_BL_B7
  pre: {R46_BL: 1}
  post: {R46_BL_B7: 1}
  request: BL.REQ_DELIVER4
  guard: BL.NEXT_4
- name: GO_R46_B7_C1
  pre: {R46_B7: 1}
  post: {R46_B7_C1: 1}
  request: B7.REQ_DELIVER3
  guard: B7.NEXT_3
- name: GO_R46_C1_CL
  pre: {R46_C1: 1}
  post: {R46_C1_CL: 1}
  request: C1.REQ_DELIVER2
  guard: C1.NEXT_2
- name: GO_R46_CL_C3
  pre: {R46_CL: 1}
  post: {R46_CL_C3: 1}
  request: CL.REQ_DELIVER3
  guard: CL.NEXT_3
- name: GO_R47_A1_B1
  pre: {R47_A1: 1}
  post: {R47_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R47_B1_BL
  pre: {R47_B1: 1}
  post: {R47_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R47_BL_B8
  pre: {R47_BL: 1}
  post: {R47_BL_B8: 1}
  request: BL.REQ_DELIVER5
  guard: BL.NEXT_5
- name: GO_R47_B8_C2
  pre: {R47_B8: 1}
  post: {R47_B8_C2: 1}
  request: B8.REQ_DELIVER3
  guard: B8.NEXT_3
- name: GO_R47_C2_CL
  pre: {R47_C2: 1}
  post: {R47_C2_CL: 1}
  request: C2.REQ_DELIVER2
  guard: C2.NEXT_2
- name: GO_R48_A1_AL
  pre: {R48_A1: 1}
  post: {R48_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R48_AL_A2
  pre: {R48_AL: 1}
  post: {R48_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R48_A2_B2
  pre: {R48_A2: 1}
  post: {R48_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R48_B2_BL
  pre: {R48_B2: 1}
  post: {R48_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R49_A1_AL
  pre: {R49_A1: 1}
  post: {R49_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R49_AL_A2
  pre: {R49_AL: 1}
  post: {R49_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R49_A2_B2
  pre: {R49_A2: 1}
  post: {R49_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R49_B2_BL
  pre: {R49_B2: 1}
  post: {R49_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R50_A1_AL
  pre: {R50_A1: 1}
  post: {R50_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R50_AL_A4
  pre: {R50_AL: 1}
  post: {R50_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R50_A4_B3
  pre: {R50_A4: 1}
  post: {R50_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R50_B3_BL
  pre: {R50_B3: 1}
  post: {R50_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R51_A1_AL
  pre: {R51_A1: 1}
  post: {R51_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R51_AL_A4
  pre: {R51_AL: 1}
  post: {R51_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R51_A4_B3
  pre: {R51_A4: 1}
  post: {R51_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R51_B3_BL
  pre: {R51_B3: 1}
  post: {R51_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R52_A1_B1
  pre: {R52_A1: 1}
  post: {R52_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R52_B1_BL
  pre: {R52_B1: 1}
  post: {R52_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R52_BL_B7
  pre: {R52_BL: 1}
  post: {R52_BL_B7: 1}
  request: BL.REQ_DELIVER4
  guard: BL.NEXT_4
- name: GO_R52_B7_C1
  pre: {R52_B7: 1}
  post: {R52_B7_C1: 1}
  request: B7.REQ_DELIVER3
  guard: B7.NEXT_3
- name: GO_R52_C1_CL
  pre: {R52_C1: 1}
  post: {R52_C1_CL: 1}
  request: C1.REQ_DELIVER2
  guard: C1.NEXT_2
- name: GO_R52_CL_C4
  pre: {R52_CL: 1}
  post: {R52_CL_C4: 1}
  request: CL.REQ_DELIVER4
  guard: CL.NEXT_4
- name: GO_R53_A1_B1
  pre: {R53_A1: 1}
  post: {R53_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R53_B1_BL
  pre: {R53_B1: 1}
  post: {R53_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R53_BL_B8
  pre: {R53_BL: 1}
  post: {R53_BL_B8: 1}
  request: BL.REQ_DELIVER5
  guard: BL.NEXT_5
- name: GO_R53_B8_C2
  pre: {R53_B8: 1}
  post: {R53_B8_C2: 1}
  request: B8.REQ_DELIVER3
  guard: B8.NEXT_3
- name: GO_R53_C2_CL
  pre: {R53_C2: 1}
  post: {R53_C2_CL: 1}
  request: C2.REQ_DELIVER2
  guard: C2.NEXT_2
- name: GO_R54_A1_B1
  pre: {R54_A1: 1}
  post: {R54_A1_B1: 1}
  request: A1.REQ_DELIVER1
  guard: A1.NEXT_1
- name: GO_R54_B1_BL
  pre: {R54_B1: 1}
  post: {R54_B1_BL: 1}
  request: B1.REQ_DELIVER1
  guard: B1.NEXT_1
- name: GO_R54_BL_B9
  pre: {R54_BL: 1}
  post: {R54_BL_B9: 1}
  request: BL.REQ_DELIVER6
  guard: BL.NEXT_6
- name: GO_R54_B9_C3
  pre: {R54_B9: 1}
  post: {R54_B9_C3: 1}
  request: B9.REQ_DELIVER3
  guard: B9.NEXT_3
- name: GO_R54_C3_CL
  pre: {R54_C3: 1}
  post: {R54_C3_CL: 1}
  request: C3.REQ_DELIVER2
  guard: C3.NEXT_2
- name: GO_R55_A1_AL
  pre: {R55_A1: 1}
  post: {R55_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R55_AL_A2
  pre: {R55_AL: 1}
  post: {R55_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R55_A2_B2
  pre: {R55_A2: 1}
  post: {R55_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R55_B2_BL
  pre: {R55_B2: 1}
  post: {R55_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R56_A1_AL
  pre: {R56_A1: 1}
  post: {R56_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R56_AL_A2
  pre: {R56_AL: 1}
  post: {R56_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R56_A2_B2
  pre: {R56_A2: 1}
  post: {R56_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R56_B2_BL
  pre: {R56_B2: 1}
  post: {R56_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R57_A1_AL
  pre: {R57_A1: 1}
  post: {R57_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R57_AL_A2
  pre: {R57_AL: 1}
  post: {R57_AL_A2: 1}
  request: AL.REQ_DELIVER1
  guard: AL.NEXT_1
- name: GO_R57_A2_B2
  pre: {R57_A2: 1}
  post: {R57_A2_B2: 1}
  request: A2.REQ_DELIVER2
  guard: A2.NEXT_2
- name: GO_R57_B2_BL
  pre: {R57_B2: 1}
  post: {R57_B2_BL: 1}
  request: B2.REQ_DELIVER2
  guard: B2.NEXT_2
- name: GO_R58_A1_AL
  pre: {R58_A1: 1}
  post: {R58_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R58_AL_A4
  pre: {R58_AL: 1}
  post: {R58_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R58_A4_B3
  pre: {R58_A4: 1}
  post: {R58_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R58_B3_BL
  pre: {R58_B3: 1}
  post: {R58_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R59_A1_AL
  pre: {R59_A1: 1}
  post: {R59_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R59_AL_A4
  pre: {R59_AL: 1}
  post: {R59_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R59_A4_B3
  pre: {R59_A4: 1}
  post: {R59_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R59_B3_BL
  pre: {R59_B3: 1}
  post: {R59_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: GO_R60_A1_AL
  pre: {R60_A1: 1}
  post: {R60_A1_AL: 1}
  request: A1.REQ_DELIVER2
  guard: A1.NEXT_2
- name: GO_R60_AL_A4
  pre: {R60_AL: 1}
  post: {R60_AL_A4: 1}
  request: AL.REQ_DELIVER3
  guard: AL.NEXT_3
- name: GO_R60_A4_B3
  pre: {R60_A4: 1}
  post: {R60_A4_B3: 1}
  request: A4.REQ_DELIVER2
  guard: A4.NEXT_2
- name: GO_R60_B3_BL
  pre: {R60_B3: 1}
  post: {R60_B3_BL: 1}
  request: B3.REQ_DELIVER2
  guard: B3.NEXT_2
- name: END_R1_A1_AL
  kind: uncontrollable
  pre: {R1_A1_AL: 1}
  post: {R1_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R1_AL_A3
  kind: uncontrollable
  pre: {R1_AL_A3: 1}
  post: {in_flight: 1}
  event: AL.DELIVER2OK
  edge: level
- name: END_R2_A1_B1
  kind: uncontrollable
  pre: {R2_A1_B1: 1}
  post: {R2_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R2_B1_BL
  kind: uncontrollable
  pre: {R2_B1_BL: 1}
  post: {R2_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R2_BL_B2
  kind: uncontrollable
  pre: {R2_BL_B2: 1}
  post: {R2_B2: 1}
  event: BL.DELIVER2OK
  edge: level
- name: END_R2_B2_A2
  kind: uncontrollable
  pre: {R2_B2_A2: 1}
  post: {R2_A2: 1}
  event: B2.DELIVER1OK
  edge: level
- name: END_R2_A2_AL
  kind: uncontrollable
  pre: {R2_A2_AL: 1}
  post: {R1_AL: 1}
  event: A2.DELIVER1OK
  edge: level
- name: END_R3_A1_B1
  kind: uncontrollable
  pre: {R3_A1_B1: 1}
  post: {R3_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R3_B1_BL
  kind: uncontrollable
  pre: {R3_B1_BL: 1}
  post: {R3_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R3_BL_B3
  kind: uncontrollable
  pre: {R3_BL_B3: 1}
  post: {R3_B3: 1}
  event: BL.DELIVER3OK
  edge: level
- name: END_R3_B3_A4
  kind: uncontrollable
  pre: {R3_B3_A4: 1}
  post: {R3_A4: 1}
  event: B3.DELIVER1OK
  edge: level
- name: END_R3_A4_AL
  kind: uncontrollable
  pre: {R3_A4_AL: 1}
  post: {R1_AL: 1}
  event: A4.DELIVER1OK
  edge: level
- name: END_R4_A1_AL
  kind: uncontrollable
  pre: {R4_A1_AL: 1}
  post: {R4_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R4_AL_A4
  kind: uncontrollable
  pre: {R4_AL_A4: 1}
  post: {at_A4: 1, in_flight: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R5_A1_B1
  kind: uncontrollable
  pre: {R5_A1_B1: 1}
  post: {R5_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R5_B1_BL
  kind: uncontrollable
  pre: {R5_B1_BL: 1}
  post: {R5_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R5_BL_B3
  kind: uncontrollable
  pre: {R5_BL_B3: 1}
  post: {R5_B3: 1}
  event: BL.DELIVER3OK
  edge: level
- name: END_R5_B3_A4
  kind: uncontrollable
  pre: {R5_B3_A4: 1}
  post: {at_A4: 1, in_flight: 1}
  event: B3.DELIVER1OK
  edge: level
- name: END_R6_A1_AL
  kind: uncontrollable
  pre: {R6_A1_AL: 1}
  post: {R6_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R6_AL_A2
  kind: uncontrollable
  pre: {R6_AL_A2: 1}
  post: {R6_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R6_A2_B2
  kind: uncontrollable
  pre: {R6_A2_B2: 1}
  post: {R6_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R6_B2_BL
  kind: uncontrollable
  pre: {R6_B2_BL: 1}
  post: {R5_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R7_A1_B1
  kind: uncontrollable
  pre: {R7_A1_B1: 1}
  post: {R7_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R7_B1_BL
  kind: uncontrollable
  pre: {R7_B1_BL: 1}
  post: {R7_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R7_BL_B2
  kind: uncontrollable
  pre: {R7_BL_B2: 1}
  post: {R7_B2: 1}
  event: BL.DELIVER2OK
  edge: level
- name: END_R7_B2_A2
  kind: uncontrollable
  pre: {R7_B2_A2: 1}
  post: {R7_A2: 1}
  event: B2.DELIVER1OK
  edge: level
- name: END_R7_A2_AL
  kind: uncontrollable
  pre: {R7_A2_AL: 1}
  post: {R4_AL: 1}
  event: A2.DELIVER1OK
  edge: level
- name: END_R8_A1_AL
  kind: uncontrollable
  pre: {R8_A1_AL: 1}
  post: {R8_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R8_AL_A4
  kind: uncontrollable
  pre: {R8_AL_A4: 1}
  post: {R8_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R8_A4_B3
  kind: uncontrollable
  pre: {R8_A4_B3: 1}
  post: {R8_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R8_B3_B4
  kind: uncontrollable
  pre: {R8_B3_B4: 1}
  post: {in_flight: 1}
  event: B3.DELIVER3OK
  edge: level
- name: END_R9_A1_B1
  kind: uncontrollable
  pre: {R9_A1_B1: 1}
  post: {R9_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R9_B1_BL
  kind: uncontrollable
  pre: {R9_B1_BL: 1}
  post: {R9_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R9_BL_B3
  kind: uncontrollable
  pre: {R9_BL_B3: 1}
  post: {R8_B3: 1}
  event: BL.DELIVER3OK
  edge: level
- name: END_R10_A1_AL
  kind: uncontrollable
  pre: {R10_A1_AL: 1}
  post: {R10_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R10_AL_A2
  kind: uncontrollable
  pre: {R10_AL_A2: 1}
  post: {R10_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R10_A2_B2
  kind: uncontrollable
  pre: {R10_A2_B2: 1}
  post: {R10_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R10_B2_BL
  kind: uncontrollable
  pre: {R10_B2_BL: 1}
  post: {R9_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R11_A1_B1
  kind: uncontrollable
  pre: {R11_A1_B1: 1}
  post: {R11_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R11_B1_BL
  kind: uncontrollable
  pre: {R11_B1_BL: 1}
  post: {R11_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R11_BL_B2
  kind: uncontrollable
  pre: {R11_BL_B2: 1}
  post: {R11_B2: 1}
  event: BL.DELIVER2OK
  edge: level
- name: END_R11_B2_A2
  kind: uncontrollable
  pre: {R11_B2_A2: 1}
  post: {R11_A2: 1}
  event: B2.DELIVER1OK
  edge: level
- name: END_R11_A2_AL
  kind: uncontrollable
  pre: {R11_A2_AL: 1}
  post: {R8_AL: 1}
  event: A2.DELIVER1OK
  edge: level
- name: END_R12_A1_AL
  kind: uncontrollable
  pre: {R12_A1_AL: 1}
  post: {R12_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R12_AL_A4
  kind: uncontrollable
  pre: {R12_AL_A4: 1}
  post: {R12_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R12_A4_B3
  kind: uncontrollable
  pre: {R12_A4_B3: 1}
  post: {R12_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R12_B3_B5
  kind: uncontrollable
  pre: {R12_B3_B5: 1}
  post: {in_flight: 1}
  event: B3.DELIVER4OK
  edge: level
- name: END_R13_A1_B1
  kind: uncontrollable
  pre: {R13_A1_B1: 1}
  post: {R13_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R13_B1_BL
  kind: uncontrollable
  pre: {R13_B1_BL: 1}
  post: {R13_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R13_BL_B3
  kind: uncontrollable
  pre: {R13_BL_B3: 1}
  post: {R12_B3: 1}
  event: BL.DELIVER3OK
  edge: level
- name: END_R14_A1_AL
  kind: uncontrollable
  pre: {R14_A1_AL: 1}
  post: {R14_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R14_AL_A2
  kind: uncontrollable
  pre: {R14_AL_A2: 1}
  post: {R14_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R14_A2_B2
  kind: uncontrollable
  pre: {R14_A2_B2: 1}
  post: {R14_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R14_B2_BL
  kind: uncontrollable
  pre: {R14_B2_BL: 1}
  post: {R13_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R15_A1_B1
  kind: uncontrollable
  pre: {R15_A1_B1: 1}
  post: {R15_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R15_B1_BL
  kind: uncontrollable
  pre: {R15_B1_BL: 1}
  post: {R15_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R15_BL_B2
  kind: uncontrollable
  pre: {R15_BL_B2: 1}
  post: {R15_B2: 1}
  event: BL.DELIVER2OK
  edge: level
- name: END_R15_B2_A2
  kind: uncontrollable
  pre: {R15_B2_A2: 1}
  post: {R15_A2: 1}
  event: B2.DELIVER1OK
  edge: level
- name: END_R15_A2_AL
  kind: uncontrollable
  pre: {R15_A2_AL: 1}
  post: {R12_AL: 1}
  event: A2.DELIVER1OK
  edge: level
- name: END_R16_A1_B1
  kind: uncontrollable
  pre: {R16_A1_B1: 1}
  post: {R16_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R16_B1_BL
  kind: uncontrollable
  pre: {R16_B1_BL: 1}
  post: {R16_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R16_BL_B9
  kind: uncontrollable
  pre: {R16_BL_B9: 1}
  post: {R16_B9: 1}
  event: BL.DELIVER6OK
  edge: level
- name: END_R16_B9_B6
  kind: uncontrollable
  pre: {R16_B9_B6: 1}
  post: {in_flight: 1}
  event: B9.DELIVER2OK
  edge: level
- name: END_R17_A1_AL
  kind: uncontrollable
  pre: {R17_A1_AL: 1}
  post: {R17_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R17_AL_A2
  kind: uncontrollable
  pre: {R17_AL_A2: 1}
  post: {R17_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R17_A2_B2
  kind: uncontrollable
  pre: {R17_A2_B2: 1}
  post: {R17_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R17_B2_BL
  kind: uncontrollable
  pre: {R17_B2_BL: 1}
  post: {R16_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R18_A1_AL
  kind: uncontrollable
  pre: {R18_A1_AL: 1}
  post: {R18_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R18_AL_A4
  kind: uncontrollable
  pre: {R18_AL_A4: 1}
  post: {R18_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R18_A4_B3
  kind: uncontrollable
  pre: {R18_A4_B3: 1}
  post: {R18_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R18_B3_BL
  kind: uncontrollable
  pre: {R18_B3_BL: 1}
  post: {R16_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R19_A1_B1
  kind: uncontrollable
  pre: {R19_A1_B1: 1}
  post: {R19_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R19_B1_BL
  kind: uncontrollable
  pre: {R19_B1_BL: 1}
  post: {R19_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R19_BL_B7
  kind: uncontrollable
  pre: {R19_BL_B7: 1}
  post: {R19_B7: 1}
  event: BL.DELIVER4OK
  edge: level
- name: END_R19_B7_C1
  kind: uncontrollable
  pre: {R19_B7_C1: 1}
  post: {R19_C1: 1}
  event: B7.DELIVER3OK
  edge: level
- name: END_R19_C1_CL
  kind: uncontrollable
  pre: {R19_C1_CL: 1}
  post: {R19_CL: 1}
  event: C1.DELIVER2OK
  edge: level
- name: END_R19_CL_C3
  kind: uncontrollable
  pre: {R19_CL_C3: 1}
  post: {R19_C3: 1}
  event: CL.DELIVER3OK
  edge: level
- name: END_R19_C3_B9
  kind: uncontrollable
  pre: {R19_C3_B9: 1}
  post: {R16_B9: 1}
  event: C3.DELIVER1OK
  edge: level
- name: END_R20_A1_B1
  kind: uncontrollable
  pre: {R20_A1_B1: 1}
  post: {R20_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R20_B1_BL
  kind: uncontrollable
  pre: {R20_B1_BL: 1}
  post: {R20_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R20_BL_B8
  kind: uncontrollable
  pre: {R20_BL_B8: 1}
  post: {R20_B8: 1}
  event: BL.DELIVER5OK
  edge: level
- name: END_R20_B8_C2
  kind: uncontrollable
  pre: {R20_B8_C2: 1}
  post: {R20_C2: 1}
  event: B8.DELIVER3OK
  edge: level
- name: END_R20_C2_CL
  kind: uncontrollable
  pre: {R20_C2_CL: 1}
  post: {R19_CL: 1}
  event: C2.DELIVER2OK
  edge: level
- name: END_R21_A1_AL
  kind: uncontrollable
  pre: {R21_A1_AL: 1}
  post: {R21_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R21_AL_A2
  kind: uncontrollable
  pre: {R21_AL_A2: 1}
  post: {R21_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R21_A2_B2
  kind: uncontrollable
  pre: {R21_A2_B2: 1}
  post: {R21_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R21_B2_BL
  kind: uncontrollable
  pre: {R21_B2_BL: 1}
  post: {R19_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R22_A1_AL
  kind: uncontrollable
  pre: {R22_A1_AL: 1}
  post: {R22_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R22_AL_A2
  kind: uncontrollable
  pre: {R22_AL_A2: 1}
  post: {R22_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R22_A2_B2
  kind: uncontrollable
  pre: {R22_A2_B2: 1}
  post: {R22_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R22_B2_BL
  kind: uncontrollable
  pre: {R22_B2_BL: 1}
  post: {R20_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R23_A1_AL
  kind: uncontrollable
  pre: {R23_A1_AL: 1}
  post: {R23_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R23_AL_A4
  kind: uncontrollable
  pre: {R23_AL_A4: 1}
  post: {R23_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R23_A4_B3
  kind: uncontrollable
  pre: {R23_A4_B3: 1}
  post: {R23_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R23_B3_BL
  kind: uncontrollable
  pre: {R23_B3_BL: 1}
  post: {R19_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R24_A1_AL
  kind: uncontrollable
  pre: {R24_A1_AL: 1}
  post: {R24_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R24_AL_A4
  kind: uncontrollable
  pre: {R24_AL_A4: 1}
  post: {R24_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R24_A4_B3
  kind: uncontrollable
  pre: {R24_A4_B3: 1}
  post: {R24_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R24_B3_BL
  kind: uncontrollable
  pre: {R24_B3_BL: 1}
  post: {R20_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R25_A1_B1
  kind: uncontrollable
  pre: {R25_A1_B1: 1}
  post: {R25_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R25_B1_BL
  kind: uncontrollable
  pre: {R25_B1_BL: 1}
  post: {R25_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R25_BL_B8
  kind: uncontrollable
  pre: {R25_BL_B8: 1}
  post: {R25_B8: 1}
  event: BL.DELIVER5OK
  edge: level
- name: END_R25_B8_B10
  kind: uncontrollable
  pre: {R25_B8_B10: 1}
  post: {in_flight: 1}
  event: B8.DELIVER2OK
  edge: level
- name: END_R26_A1_AL
  kind: uncontrollable
  pre: {R26_A1_AL: 1}
  post: {R26_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R26_AL_A2
  kind: uncontrollable
  pre: {R26_AL_A2: 1}
  post: {R26_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R26_A2_B2
  kind: uncontrollable
  pre: {R26_A2_B2: 1}
  post: {R26_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R26_B2_BL
  kind: uncontrollable
  pre: {R26_B2_BL: 1}
  post: {R25_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R27_A1_AL
  kind: uncontrollable
  pre: {R27_A1_AL: 1}
  post: {R27_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R27_AL_A4
  kind: uncontrollable
  pre: {R27_AL_A4: 1}
  post: {R27_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R27_A4_B3
  kind: uncontrollable
  pre: {R27_A4_B3: 1}
  post: {R27_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R27_B3_BL
  kind: uncontrollable
  pre: {R27_B3_BL: 1}
  post: {R25_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R28_A1_B1
  kind: uncontrollable
  pre: {R28_A1_B1: 1}
  post: {R28_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R28_B1_BL
  kind: uncontrollable
  pre: {R28_B1_BL: 1}
  post: {R28_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R28_BL_B7
  kind: uncontrollable
  pre: {R28_BL_B7: 1}
  post: {R28_B7: 1}
  event: BL.DELIVER4OK
  edge: level
- name: END_R28_B7_C1
  kind: uncontrollable
  pre: {R28_B7_C1: 1}
  post: {R28_C1: 1}
  event: B7.DELIVER3OK
  edge: level
- name: END_R28_C1_CL
  kind: uncontrollable
  pre: {R28_C1_CL: 1}
  post: {R28_CL: 1}
  event: C1.DELIVER2OK
  edge: level
- name: END_R28_CL_C2
  kind: uncontrollable
  pre: {R28_CL_C2: 1}
  post: {R28_C2: 1}
  event: CL.DELIVER2OK
  edge: level
- name: END_R28_C2_B8
  kind: uncontrollable
  pre: {R28_C2_B8: 1}
  post: {R25_B8: 1}
  event: C2.DELIVER1OK
  edge: level
- name: END_R29_A1_B1
  kind: uncontrollable
  pre: {R29_A1_B1: 1}
  post: {R29_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R29_B1_BL
  kind: uncontrollable
  pre: {R29_B1_BL: 1}
  post: {R29_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R29_BL_B9
  kind: uncontrollable
  pre: {R29_BL_B9: 1}
  post: {R29_B9: 1}
  event: BL.DELIVER6OK
  edge: level
- name: END_R29_B9_C3
  kind: uncontrollable
  pre: {R29_B9_C3: 1}
  post: {R29_C3: 1}
  event: B9.DELIVER3OK
  edge: level
- name: END_R29_C3_CL
  kind: uncontrollable
  pre: {R29_C3_CL: 1}
  post: {R28_CL: 1}
  event: C3.DELIVER2OK
  edge: level
- name: END_R30_A1_AL
  kind: uncontrollable
  pre: {R30_A1_AL: 1}
  post: {R30_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R30_AL_A2
  kind: uncontrollable
  pre: {R30_AL_A2: 1}
  post: {R30_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R30_A2_B2
  kind: uncontrollable
  pre: {R30_A2_B2: 1}
  post: {R30_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R30_B2_BL
  kind: uncontrollable
  pre: {R30_B2_BL: 1}
  post: {R28_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R31_A1_AL
  kind: uncontrollable
  pre: {R31_A1_AL: 1}
  post: {R31_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R31_AL_A2
  kind: uncontrollable
  pre: {R31_AL_A2: 1}
  post: {R31_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R31_A2_B2
  kind: uncontrollable
  pre: {R31_A2_B2: 1}
  post: {R31_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R31_B2_BL
  kind: uncontrollable
  pre: {R31_B2_BL: 1}
  post: {R29_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R32_A1_AL
  kind: uncontrollable
  pre: {R32_A1_AL: 1}
  post: {R32_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R32_AL_A4
  kind: uncontrollable
  pre: {R32_AL_A4: 1}
  post: {R32_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R32_A4_B3
  kind: uncontrollable
  pre: {R32_A4_B3: 1}
  post: {R32_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R32_B3_BL
  kind: uncontrollable
  pre: {R32_B3_BL: 1}
  post: {R28_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R33_A1_AL
  kind: uncontrollable
  pre: {R33_A1_AL: 1}
  post: {R33_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R33_AL_A4
  kind: uncontrollable
  pre: {R33_AL_A4: 1}
  post: {R33_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R33_A4_B3
  kind: uncontrollable
  pre: {R33_A4_B3: 1}
  post: {R33_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R33_B3_BL
  kind: uncontrollable
  pre: {R33_B3_BL: 1}
  post: {R29_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R34_A1_B1
  kind: uncontrollable
  pre: {R34_A1_B1: 1}
  post: {R34_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R34_B1_BL
  kind: uncontrollable
  pre: {R34_B1_BL: 1}
  post: {R34_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R34_BL_B7
  kind: uncontrollable
  pre: {R34_BL_B7: 1}
  post: {R34_B7: 1}
  event: BL.DELIVER4OK
  edge: level
- name: END_R34_B7_B11
  kind: uncontrollable
  pre: {R34_B7_B11: 1}
  post: {in_flight: 1}
  event: B7.DELIVER2OK
  edge: level
- name: END_R35_A1_AL
  kind: uncontrollable
  pre: {R35_A1_AL: 1}
  post: {R35_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R35_AL_A2
  kind: uncontrollable
  pre: {R35_AL_A2: 1}
  post: {R35_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R35_A2_B2
  kind: uncontrollable
  pre: {R35_A2_B2: 1}
  post: {R35_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R35_B2_BL
  kind: uncontrollable
  pre: {R35_B2_BL: 1}
  post: {R34_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R36_A1_AL
  kind: uncontrollable
  pre: {R36_A1_AL: 1}
  post: {R36_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R36_AL_A4
  kind: uncontrollable
  pre: {R36_AL_A4: 1}
  post: {R36_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R36_A4_B3
  kind: uncontrollable
  pre: {R36_A4_B3: 1}
  post: {R36_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R36_B3_BL
  kind: uncontrollable
  pre: {R36_B3_BL: 1}
  post: {R34_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R37_A1_B1
  kind: uncontrollable
  pre: {R37_A1_B1: 1}
  post: {R37_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R37_B1_BL
  kind: uncontrollable
  pre: {R37_B1_BL: 1}
  post: {R37_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R37_BL_B8
  kind: uncontrollable
  pre: {R37_BL_B8: 1}
  post: {R37_B8: 1}
  event: BL.DELIVER5OK
  edge: level
- name: END_R37_B8_C2
  kind: uncontrollable
  pre: {R37_B8_C2: 1}
  post: {R37_C2: 1}
  event: B8.DELIVER3OK
  edge: level
- name: END_R37_C2_CL
  kind: uncontrollable
  pre: {R37_C2_CL: 1}
  post: {R37_CL: 1}
  event: C2.DELIVER2OK
  edge: level
- name: END_R37_CL_C1
  kind: uncontrollable
  pre: {R37_CL_C1: 1}
  post: {R37_C1: 1}
  event: CL.DELIVER1OK
  edge: level
- name: END_R37_C1_B7
  kind: uncontrollable
  pre: {R37_C1_B7: 1}
  post: {R34_B7: 1}
  event: C1.DELIVER1OK
  edge: level
- name: END_R38_A1_B1
  kind: uncontrollable
  pre: {R38_A1_B1: 1}
  post: {R38_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R38_B1_BL
  kind: uncontrollable
  pre: {R38_B1_BL: 1}
  post: {R38_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R38_BL_B9
  kind: uncontrollable
  pre: {R38_BL_B9: 1}
  post: {R38_B9: 1}
  event: BL.DELIVER6OK
  edge: level
- name: END_R38_B9_C3
  kind: uncontrollable
  pre: {R38_B9_C3: 1}
  post: {R38_C3: 1}
  event: B9.DELIVER3OK
  edge: level
- name: END_R38_C3_CL
  kind: uncontrollable
  pre: {R38_C3_CL: 1}
  post: {R37_CL: 1}
  event: C3.DELIVER2OK
  edge: level
- name: END_R39_A1_AL
  kind: uncontrollable
  pre: {R39_A1_AL: 1}
  post: {R39_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R39_AL_A2
  kind: uncontrollable
  pre: {R39_AL_A2: 1}
  post: {R39_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R39_A2_B2
  kind: uncontrollable
  pre: {R39_A2_B2: 1}
  post: {R39_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R39_B2_BL
  kind: uncontrollable
  pre: {R39_B2_BL: 1}
  post: {R37_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R40_A1_AL
  kind: uncontrollable
  pre: {R40_A1_AL: 1}
  post: {R40_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R40_AL_A2
  kind: uncontrollable
  pre: {R40_AL_A2: 1}
  post: {R40_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R40_A2_B2
  kind: uncontrollable
  pre: {R40_A2_B2: 1}
  post: {R40_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R40_B2_BL
  kind: uncontrollable
  pre: {R40_B2_BL: 1}
  post: {R38_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R41_A1_AL
  kind: uncontrollable
  pre: {R41_A1_AL: 1}
  post: {R41_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R41_AL_A4
  kind: uncontrollable
  pre: {R41_AL_A4: 1}
  post: {R41_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R41_A4_B3
  kind: uncontrollable
  pre: {R41_A4_B3: 1}
  post: {R41_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R41_B3_BL
  kind: uncontrollable
  pre: {R41_B3_BL: 1}
  post: {R37_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R42_A1_AL
  kind: uncontrollable
  pre: {R42_A1_AL: 1}
  post: {R42_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R42_AL_A4
  kind: uncontrollable
  pre: {R42_AL_A4: 1}
  post: {R42_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R42_A4_B3
  kind: uncontrollable
  pre: {R42_A4_B3: 1}
  post: {R42_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R42_B3_BL
  kind: uncontrollable
  pre: {R42_B3_BL: 1}
  post: {R38_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R43_A1_B1
  kind: uncontrollable
  pre: {R43_A1_B1: 1}
  post: {R43_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R43_B1_BL
  kind: uncontrollable
  pre: {R43_B1_BL: 1}
  post: {R43_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R43_BL_B9
  kind: uncontrollable
  pre: {R43_BL_B9: 1}
  post: {R43_B9: 1}
  event: BL.DELIVER6OK
  edge: level
- name: END_R43_B9_C3
  kind: uncontrollable
  pre: {R43_B9_C3: 1}
  post: {at_C3: 1, in_flight: 1}
  event: B9.DELIVER3OK
  edge: level
- name: END_R44_A1_AL
  kind: uncontrollable
  pre: {R44_A1_AL: 1}
  post: {R44_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R44_AL_A2
  kind: uncontrollable
  pre: {R44_AL_A2: 1}
  post: {R44_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R44_A2_B2
  kind: uncontrollable
  pre: {R44_A2_B2: 1}
  post: {R44_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R44_B2_BL
  kind: uncontrollable
  pre: {R44_B2_BL: 1}
  post: {R43_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R45_A1_AL
  kind: uncontrollable
  pre: {R45_A1_AL: 1}
  post: {R45_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R45_AL_A4
  kind: uncontrollable
  pre: {R45_AL_A4: 1}
  post: {R45_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R45_A4_B3
  kind: uncontrollable
  pre: {R45_A4_B3: 1}
  post: {R45_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R45_B3_BL
  kind: uncontrollable
  pre: {R45_B3_BL: 1}
  post: {R43_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R46_A1_B1
  kind: uncontrollable
  pre: {R46_A1_B1: 1}
  post: {R46_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R46_B1_BL
  kind: uncontrollable
  pre: {R46_B1_BL: 1}
  post: {R46_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R46_BL_B7
  kind: uncontrollable
  pre: {R46_BL_B7: 1}
  post: {R46_B7: 1}
  event: BL.DELIVER4OK
  edge: level
- name: END_R46_B7_C1
  kind: uncontrollable
  pre: {R46_B7_C1: 1}
  post: {R46_C1: 1}
  event: B7.DELIVER3OK
  edge: level
- name: END_R46_C1_CL
  kind: uncontrollable
  pre: {R46_C1_CL: 1}
  post: {R46_CL: 1}
  event: C1.DELIVER2OK
  edge: level
- name: END_R46_CL_C3
  kind: uncontrollable
  pre: {R46_CL_C3: 1}
  post: {at_C3: 1, in_flight: 1}
  event: CL.DELIVER3OK
  edge: level
- name: END_R47_A1_B1
  kind: uncontrollable
  pre: {R47_A1_B1: 1}
  post: {R47_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R47_B1_BL
  kind: uncontrollable
  pre: {R47_B1_BL: 1}
  post: {R47_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R47_BL_B8
  kind: uncontrollable
  pre: {R47_BL_B8: 1}
  post: {R47_B8: 1}
  event: BL.DELIVER5OK
  edge: level
- name: END_R47_B8_C2
  kind: uncontrollable
  pre: {R47_B8_C2: 1}
  post: {R47_C2: 1}
  event: B8.DELIVER3OK
  edge: level
- name: END_R47_C2_CL
  kind: uncontrollable
  pre: {R47_C2_CL: 1}
  post: {R46_CL: 1}
  event: C2.DELIVER2OK
  edge: level
- name: END_R48_A1_AL
  kind: uncontrollable
  pre: {R48_A1_AL: 1}
  post: {R48_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R48_AL_A2
  kind: uncontrollable
  pre: {R48_AL_A2: 1}
  post: {R48_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R48_A2_B2
  kind: uncontrollable
  pre: {R48_A2_B2: 1}
  post: {R48_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R48_B2_BL
  kind: uncontrollable
  pre: {R48_B2_BL: 1}
  post: {R46_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R49_A1_AL
  kind: uncontrollable
  pre: {R49_A1_AL: 1}
  post: {R49_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R49_AL_A2
  kind: uncontrollable
  pre: {R49_AL_A2: 1}
  post: {R49_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R49_A2_B2
  kind: uncontrollable
  pre: {R49_A2_B2: 1}
  post: {R49_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R49_B2_BL
  kind: uncontrollable
  pre: {R49_B2_BL: 1}
  post: {R47_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R50_A1_AL
  kind: uncontrollable
  pre: {R50_A1_AL: 1}
  post: {R50_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R50_AL_A4
  kind: uncontrollable
  pre: {R50_AL_A4: 1}
  post: {R50_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R50_A4_B3
  kind: uncontrollable
  pre: {R50_A4_B3: 1}
  post: {R50_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R50_B3_BL
  kind: uncontrollable
  pre: {R50_B3_BL: 1}
  post: {R46_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R51_A1_AL
  kind: uncontrollable
  pre: {R51_A1_AL: 1}
  post: {R51_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R51_AL_A4
  kind: uncontrollable
  pre: {R51_AL_A4: 1}
  post: {R51_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R51_A4_B3
  kind: uncontrollable
  pre: {R51_A4_B3: 1}
  post: {R51_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R51_B3_BL
  kind: uncontrollable
  pre: {R51_B3_BL: 1}
  post: {R47_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R52_A1_B1
  kind: uncontrollable
  pre: {R52_A1_B1: 1}
  post: {R52_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R52_B1_BL
  kind: uncontrollable
  pre: {R52_B1_BL: 1}
  post: {R52_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R52_BL_B7
  kind: uncontrollable
  pre: {R52_BL_B7: 1}
  post: {R52_B7: 1}
  event: BL.DELIVER4OK
  edge: level
- name: END_R52_B7_C1
  kind: uncontrollable
  pre: {R52_B7_C1: 1}
  post: {R52_C1: 1}
  event: B7.DELIVER3OK
  edge: level
- name: END_R52_C1_CL
  kind: uncontrollable
  pre: {R52_C1_CL: 1}
  post: {R52_CL: 1}
  event: C1.DELIVER2OK
  edge: level
- name: END_R52_CL_C4
  kind: uncontrollable
  pre: {R52_CL_C4: 1}
  post: {in_flight: 1}
  event: CL.DELIVER4OK
  edge: level
- name: END_R53_A1_B1
  kind: uncontrollable
  pre: {R53_A1_B1: 1}
  post: {R53_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R53_B1_BL
  kind: uncontrollable
  pre: {R53_B1_BL: 1}
  post: {R53_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R53_BL_B8
  kind: uncontrollable
  pre: {R53_BL_B8: 1}
  post: {R53_B8: 1}
  event: BL.DELIVER5OK
  edge: level
- name: END_R53_B8_C2
  kind: uncontrollable
  pre: {R53_B8_C2: 1}
  post: {R53_C2: 1}
  event: B8.DELIVER3OK
  edge: level
- name: END_R53_C2_CL
  kind: uncontrollable
  pre: {R53_C2_CL: 1}
  post: {R52_CL: 1}
  event: C2.DELIVER2OK
  edge: level
- name: END_R54_A1_B1
  kind: uncontrollable
  pre: {R54_A1_B1: 1}
  post: {R54_B1: 1, A1_clear: 1}
  event: A1.DELIVER1OK
  edge: level
- name: END_R54_B1_BL
  kind: uncontrollable
  pre: {R54_B1_BL: 1}
  post: {R54_BL: 1}
  event: B1.DELIVER1OK
  edge: level
- name: END_R54_BL_B9
  kind: uncontrollable
  pre: {R54_BL_B9: 1}
  post: {R54_B9: 1}
  event: BL.DELIVER6OK
  edge: level
- name: END_R54_B9_C3
  kind: uncontrollable
  pre: {R54_B9_C3: 1}
  post: {R54_C3: 1}
  event: B9.DELIVER3OK
  edge: level
- name: END_R54_C3_CL
  kind: uncontrollable
  pre: {R54_C3_CL: 1}
  post: {R52_CL: 1}
  event: C3.DELIVER2OK
  edge: level
- name: END_R55_A1_AL
  kind: uncontrollable
  pre: {R55_A1_AL: 1}
  post: {R55_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R55_AL_A2
  kind: uncontrollable
  pre: {R55_AL_A2: 1}
  post: {R55_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R55_A2_B2
  kind: uncontrollable
  pre: {R55_A2_B2: 1}
  post: {R55_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R55_B2_BL
  kind: uncontrollable
  pre: {R55_B2_BL: 1}
  post: {R52_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R56_A1_AL
  kind: uncontrollable
  pre: {R56_A1_AL: 1}
  post: {R56_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R56_AL_A2
  kind: uncontrollable
  pre: {R56_AL_A2: 1}
  post: {R56_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R56_A2_B2
  kind: uncontrollable
  pre: {R56_A2_B2: 1}
  post: {R56_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R56_B2_BL
  kind: uncontrollable
  pre: {R56_B2_BL: 1}
  post: {R53_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R57_A1_AL
  kind: uncontrollable
  pre: {R57_A1_AL: 1}
  post: {R57_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R57_AL_A2
  kind: uncontrollable
  pre: {R57_AL_A2: 1}
  post: {R57_A2: 1}
  event: AL.DELIVER1OK
  edge: level
- name: END_R57_A2_B2
  kind: uncontrollable
  pre: {R57_A2_B2: 1}
  post: {R57_B2: 1}
  event: A2.DELIVER2OK
  edge: level
- name: END_R57_B2_BL
  kind: uncontrollable
  pre: {R57_B2_BL: 1}
  post: {R54_BL: 1}
  event: B2.DELIVER2OK
  edge: level
- name: END_R58_A1_AL
  kind: uncontrollable
  pre: {R58_A1_AL: 1}
  post: {R58_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R58_AL_A4
  kind: uncontrollable
  pre: {R58_AL_A4: 1}
  post: {R58_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R58_A4_B3
  kind: uncontrollable
  pre: {R58_A4_B3: 1}
  post: {R58_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R58_B3_BL
  kind: uncontrollable
  pre: {R58_B3_BL: 1}
  post: {R52_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R59_A1_AL
  kind: uncontrollable
  pre: {R59_A1_AL: 1}
  post: {R59_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R59_AL_A4
  kind: uncontrollable
  pre: {R59_AL_A4: 1}
  post: {R59_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R59_A4_B3
  kind: uncontrollable
  pre: {R59_A4_B3: 1}
  post: {R59_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R59_B3_BL
  kind: uncontrollable
  pre: {R59_B3_BL: 1}
  post: {R53_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: END_R60_A1_AL
  kind: uncontrollable
  pre: {R60_A1_AL: 1}
  post: {R60_AL: 1, A1_clear: 1}
  event: A1.DELIVER2OK
  edge: level
- name: END_R60_AL_A4
  kind: uncontrollable
  pre: {R60_AL_A4: 1}
  post: {R60_A4: 1}
  event: AL.DELIVER3OK
  edge: level
- name: END_R60_A4_B3
  kind: uncontrollable
  pre: {R60_A4_B3: 1}
  post: {R60_B3: 1}
  event: A4.DELIVER2OK
  edge: level
- name: END_R60_B3_BL
  kind: uncontrollable
  pre: {R60_B3_BL: 1}
  post: {R54_BL: 1}
  event: B3.DELIVER2OK
  edge: level
- name: RETRIEVED_A4
  kind: uncontrollable
  pre: {at_A4: 1}
  post: {}
  event: A4.RETRIEVED
- name: RETRIEVED_C3
  kind: uncontrollable
  pre: {at_C3: 1}
  post: {}
  event: C3.RETRIEVED
constraints:
- {name: seg_A2, expr: R2_A1 + R2_A1_B1 + R2_B1 + R2_B1_BL + R2_BL + R2_BL_B2 + R2_B2 + R2_B2_A2 + R2_A2 + R2_A2_AL
    + R6_A1 + R6_A1_AL + R6_AL + R6_AL_A2 + R6_A2 + R6_A2_B2 + R7_A1 + R7_A1_B1 + R7_B1 + R7_B1_BL + R7_BL + R7_BL_B2
    + R7_B2 + R7_B2_A2 + R7_A2 + R7_A2_AL + R10_A1 + R10_A1_AL + R10_AL + R10_AL_A2 + R10_A2 + R10_A2_B2 + R11_A1
    + R11_A1_B1 + R11_B1 + R11_B1_BL + R11_BL + R11_BL_B2 + R11_B2 + R11_B2_A2 + R11_A2 + R11_A2_AL + R14_A1 + R14_A1_AL
    + R14_AL + R14_AL_A2 + R14_A2 + R14_A2_B2 + R15_A1 + R15_A1_B1 + R15_B1 + R15_B1_BL + R15_BL + R15_BL_B2 + R15_B2
    + R15_B2_A2 + R15_A2 + R15_A2_AL + R17_A1 + R17_A1_AL + R17_AL + R17_AL_A2 + R17_A2 + R17_A2_B2 + R21_A1 + R21_A1_AL
    + R21_AL + R21_AL_A2 + R21_A2 + R21_A2_B2 + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R26_A1
    + R26_A1_AL + R26_AL + R26_AL_A2 + R26_A2 + R26_A2_B2 + R30_A1 + R30_A1_AL + R30_AL + R30_AL_A2 + R30_A2 + R30_A2_B2
    + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R31_A2 + R31_A2_B2 + R35_A1 + R35_A1_AL + R35_AL + R35_AL_A2 + R35_A2
    + R35_A2_B2 + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2 + R39_A2_B2 + R40_A1 + R40_A1_AL + R40_AL + R40_AL_A2
    + R40_A2 + R40_A2_B2 + R44_A1 + R44_A1_AL + R44_AL + R44_AL_A2 + R44_A2 + R44_A2_B2 + R48_A1 + R48_A1_AL + R48_AL
    + R48_AL_A2 + R48_A2 + R48_A2_B2 + R49_A1 + R49_A1_AL + R49_AL + R49_AL_A2 + R49_A2 + R49_A2_B2 + R55_A1 + R55_A1_AL
    + R55_AL + R55_AL_A2 + R55_A2 + R55_A2_B2 + R56_A1 + R56_A1_AL + R56_AL + R56_AL_A2 + R56_A2 + R56_A2_B2 + R57_A1
    + R57_A1_AL + R57_AL + R57_AL_A2 + R57_A2 + R57_A2_B2 <= 1}
- {name: seg_A3, expr: R1_A1 + R1_A1_AL + R1_AL + R1_AL_A3 + R2_A1 + R2_A1_B1 + R2_B1 + R2_B1_BL + R2_BL + R2_BL_B2
    + R2_B2 + R2_B2_A2 + R2_A2 + R2_A2_AL + R3_A1 + R3_A1_B1 + R3_B1 + R3_B1_BL + R3_BL + R3_BL_B3 + R3_B3 + R3_B3_A4
    + R3_A4 + R3_A4_AL <= 1}
- {name: seg_A4, expr: R3_A1 + R3_A1_B1 + R3_B1 + R3_B1_BL + R3_BL + R3_BL_B3 + R3_B3 + R3_B3_A4 + R3_A4 + R3_A4_AL
    + R4_A1 + R4_A1_AL + R4_AL + R4_AL_A4 + R5_A1 + R5_A1_B1 + R5_B1 + R5_B1_BL + R5_BL + R5_BL_B3 + R5_B3 + R5_B3_A4
    + R6_A1 + R6_A1_AL + R6_AL + R6_AL_A2 + R6_A2 + R6_A2_B2 + R6_B2 + R6_B2_BL + R7_A1 + R7_A1_B1 + R7_B1 + R7_B1_BL
    + R7_BL + R7_BL_B2 + R7_B2 + R7_B2_A2 + R7_A2 + R7_A2_AL + R8_A1 + R8_A1_AL + R8_AL + R8_AL_A4 + R8_A4 + R8_A4_B3
    + R11_A1 + R11_A1_B1 + R11_B1 + R11_B1_BL + R11_BL + R11_BL_B2 + R11_B2 + R11_B2_A2 + R11_A2 + R11_A2_AL + R12_A1
    + R12_A1_AL + R12_AL + R12_AL_A4 + R12_A4 + R12_A4_B3 + R15_A1 + R15_A1_B1 + R15_B1 + R15_B1_BL + R15_BL + R15_BL_B2
    + R15_B2 + R15_B2_A2 + R15_A2 + R15_A2_AL + R18_A1 + R18_A1_AL + R18_AL + R18_AL_A4 + R18_A4 + R18_A4_B3 + R23_A1
    + R23_A1_AL + R23_AL + R23_AL_A4 + R23_A4 + R23_A4_B3 + R24_A1 + R24_A1_AL + R24_AL + R24_AL_A4 + R24_A4 + R24_A4_B3
    + R27_A1 + R27_A1_AL + R27_AL + R27_AL_A4 + R27_A4 + R27_A4_B3 + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R32_A4
    + R32_A4_B3 + R33_A1 + R33_A1_AL + R33_AL + R33_AL_A4 + R33_A4 + R33_A4_B3 + R36_A1 + R36_A1_AL + R36_AL + R36_AL_A4
    + R36_A4 + R36_A4_B3 + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3 + R42_A1 + R42_A1_AL + R42_AL
    + R42_AL_A4 + R42_A4 + R42_A4_B3 + R45_A1 + R45_A1_AL + R45_AL + R45_AL_A4 + R45_A4 + R45_A4_B3 + R50_A1 + R50_A1_AL
    + R50_AL + R50_AL_A4 + R50_A4 + R50_A4_B3 + R51_A1 + R51_A1_AL + R51_AL + R51_AL_A4 + R51_A4 + R51_A4_B3 + R58_A1
    + R58_A1_AL + R58_AL + R58_AL_A4 + R58_A4 + R58_A4_B3 + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4 + R59_A4 + R59_A4_B3
    + R60_A1 + R60_A1_AL + R60_AL + R60_AL_A4 + R60_A4 + R60_A4_B3 + at_A4 <= 1}
- {name: seg_AL, expr: R1_A1 + R1_A1_AL + R1_AL + R1_AL_A3 + R2_A1 + R2_A1_B1 + R2_B1 + R2_B1_BL + R2_BL + R2_BL_B2
    + R2_B2 + R2_B2_A2 + R2_A2 + R2_A2_AL + R3_A1 + R3_A1_B1 + R3_B1 + R3_B1_BL + R3_BL + R3_BL_B3 + R3_B3 + R3_B3_A4
    + R3_A4 + R3_A4_AL + R4_A1 + R4_A1_AL + R4_AL + R4_AL_A4 + R6_A1 + R6_A1_AL + R6_AL + R6_AL_A2 + R7_A1 + R7_A1_B1
    + R7_B1 + R7_B1_BL + R7_BL + R7_BL_B2 + R7_B2 + R7_B2_A2 + R7_A2 + R7_A2_AL + R8_A1 + R8_A1_AL + R8_AL + R8_AL_A4
    + R10_A1 + R10_A1_AL + R10_AL + R10_AL_A2 + R11_A1 + R11_A1_B1 + R11_B1 + R11_B1_BL + R11_BL + R11_BL_B2 + R11_B2
    + R11_B2_A2 + R11_A2 + R11_A2_AL + R12_A1 + R12_A1_AL + R12_AL + R12_AL_A4 + R14_A1 + R14_A1_AL + R14_AL + R14_AL_A2
    + R15_A1 + R15_A1_B1 + R15_B1 + R15_B1_BL + R15_BL + R15_BL_B2 + R15_B2 + R15_B2_A2 + R15_A2 + R15_A2_AL + R17_A1
    + R17_A1_AL + R17_AL + R17_AL_A2 + R18_A1 + R18_A1_AL + R18_AL + R18_AL_A4 + R21_A1 + R21_A1_AL + R21_AL + R21_AL_A2
    + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R23_A1 + R23_A1_AL + R23_AL + R23_AL_A4 + R24_A1 + R24_A1_AL + R24_AL
    + R24_AL_A4 + R26_A1 + R26_A1_AL + R26_AL + R26_AL_A2 + R27_A1 + R27_A1_AL + R27_AL + R27_AL_A4 + R30_A1 + R30_A1_AL
    + R30_AL + R30_AL_A2 + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R33_A1
    + R33_A1_AL + R33_AL + R33_AL_A4 + R35_A1 + R35_A1_AL + R35_AL + R35_AL_A2 + R36_A1 + R36_A1_AL + R36_AL + R36_AL_A4
    + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R40_A1 + R40_A1_AL + R40_AL + R40_AL_A2 + R41_A1 + R41_A1_AL + R41_AL
    + R41_AL_A4 + R42_A1 + R42_A1_AL + R42_AL + R42_AL_A4 + R44_A1 + R44_A1_AL + R44_AL + R44_AL_A2 + R45_A1 + R45_A1_AL
    + R45_AL + R45_AL_A4 + R48_A1 + R48_A1_AL + R48_AL + R48_AL_A2 + R49_A1 + R49_A1_AL + R49_AL + R49_AL_A2 + R50_A1
    + R50_A1_AL + R50_AL + R50_AL_A4 + R51_A1 + R51_A1_AL + R51_AL + R51_AL_A4 + R55_A1 + R55_A1_AL + R55_AL + R55_AL_A2
    + R56_A1 + R56_A1_AL + R56_AL + R56_AL_A2 + R57_A1 + R57_A1_AL + R57_AL + R57_AL_A2 + R58_A1 + R58_A1_AL + R58_AL
    + R58_AL_A4 + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4 + R60_A1 + R60_A1_AL + R60_AL + R60_AL_A4 <= 1}
- {name: seg_B1, expr: R2_A1 + R2_A1_B1 + R2_B1 + R2_B1_BL + R3_A1 + R3_A1_B1 + R3_B1 + R3_B1_BL + R5_A1 + R5_A1_B1
    + R5_B1 + R5_B1_BL + R7_A1 + R7_A1_B1 + R7_B1 + R7_B1_BL + R9_A1 + R9_A1_B1 + R9_B1 + R9_B1_BL + R11_A1 + R11_A1_B1
    + R11_B1 + R11_B1_BL + R13_A1 + R13_A1_B1 + R13_B1 + R13_B1_BL + R15_A1 + R15_A1_B1 + R15_B1 + R15_B1_BL + R16_A1
    + R16_A1_B1 + R16_B1 + R16_B1_BL + R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL
    + R25_A1 + R25_A1_B1 + R25_B1 + R25_B1_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL + R29_A1 + R29_A1_B1 + R29_B1
    + R29_B1_BL + R34_A1 + R34_A1_B1 + R34_B1 + R34_B1_BL + R37_A1 + R37_A1_B1 + R37_B1 + R37_B1_BL + R38_A1 + R38_A1_B1
    + R38_B1 + R38_B1_BL + R43_A1 + R43_A1_B1 + R43_B1 + R43_B1_BL + R46_A1 + R46_A1_B1 + R46_B1 + R46_B1_BL + R47_A1
    + R47_A1_B1 + R47_B1 + R47_B1_BL + R52_A1 + R52_A1_B1 + R52_B1 + R52_B1_BL + R53_A1 + R53_A1_B1 + R53_B1 + R53_B1_BL
    + R54_A1 + R54_A1_B1 + R54_B1 + R54_B1_BL <= 1}
- {name: seg_B2, expr: R2_A1 + R2_A1_B1 + R2_B1 + R2_B1_BL + R2_BL + R2_BL_B2 + R2_B2 + R2_B2_A2 + R6_A1 + R6_A1_AL
    + R6_AL + R6_AL_A2 + R6_A2 + R6_A2_B2 + R6_B2 + R6_B2_BL + R7_A1 + R7_A1_B1 + R7_B1 + R7_B1_BL + R7_BL + R7_BL_B2
    + R7_B2 + R7_B2_A2 + R10_A1 + R10_A1_AL + R10_AL + R10_AL_A2 + R10_A2 + R10_A2_B2 + R10_B2 + R10_B2_BL + R11_A1
    + R11_A1_B1 + R11_B1 + R11_B1_BL + R11_BL + R11_BL_B2 + R11_B2 + R11_B2_A2 + R14_A1 + R14_A1_AL + R14_AL + R14_AL_A2
    + R14_A2 + R14_A2_B2 + R14_B2 + R14_B2_BL + R15_A1 + R15_A1_B1 + R15_B1 + R15_B1_BL + R15_BL + R15_BL_B2 + R15_B2
    + R15_B2_A2 + R17_A1 + R17_A1_AL + R17_AL + R17_AL_A2 + R17_A2 + R17_A2_B2 + R17_B2 + R17_B2_BL + R21_A1 + R21_A1_AL
    + R21_AL + R21_AL_A2 + R21_A2 + R21_A2_B2 + R21_B2 + R21_B2_BL + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2
    + R22_A2_B2 + R22_B2 + R22_B2_BL + R26_A1 + R26_A1_AL + R26_AL + R26_AL_A2 + R26_A2 + R26_A2_B2 + R26_B2 + R26_B2_BL
    + R30_A1 + R30_A1_AL + R30_AL + R30_AL_A2 + R30_A2 + R30_A2_B2 + R30_B2 + R30_B2_BL + R31_A1 + R31_A1_AL + R31_AL
    + R31_AL_A2 + R31_A2 + R31_A2_B2 + R31_B2 + R31_B2_BL + R35_A1 + R35_A1_AL + R35_AL + R35_AL_A2 + R35_A2 + R35_A2_B2
    + R35_B2 + R35_B2_BL + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2 + R39_A2_B2 + R39_B2 + R39_B2_BL + R40_A1
    + R40_A1_AL + R40_AL + R40_AL_A2 + R40_A2 + R40_A2_B2 + R40_B2 + R40_B2_BL + R44_A1 + R44_A1_AL + R44_AL + R44_AL_A2
    + R44_A2 + R44_A2_B2 + R44_B2 + R44_B2_BL + R48_A1 + R48_A1_AL + R48_AL + R48_AL_A2 + R48_A2 + R48_A2_B2 + R48_B2
    + R48_B2_BL + R49_A1 + R49_A1_AL + R49_AL + R49_AL_A2 + R49_A2 + R49_A2_B2 + R49_B2 + R49_B2_BL + R55_A1 + R55_A1_AL
    + R55_AL + R55_AL_A2 + R55_A2 + R55_A2_B2 + R55_B2 + R55_B2_BL + R56_A1 + R56_A1_AL + R56_AL + R56_AL_A2 + R56_A2
    + R56_A2_B2 + R56_B2 + R56_B2_BL + R57_A1 + R57_A1_AL + R57_AL + R57_AL_A2 + R57_A2 + R57_A2_B2 + R57_B2 + R57_B2_BL
    <= 1}
- {name: seg_B3, expr: R3_A1 + R3_A1_B1 + R3_B1 + R3_B1_BL + R3_BL + R3_BL_B3 + R3_B3 + R3_B3_A4 + R5_A1 + R5_A1_B1
    + R5_B1 + R5_B1_BL + R5_BL + R5_BL_B3 + R5_B3 + R5_B3_A4 + R6_A1 + R6_A1_AL + R6_AL + R6_AL_A2 + R6_A2 + R6_A2_B2
    + R6_B2 + R6_B2_BL + R8_A1 + R8_A1_AL + R8_AL + R8_AL_A4 + R8_A4 + R8_A4_B3 + R8_B3 + R8_B3_B4 + R9_A1 + R9_A1_B1
    + R9_B1 + R9_B1_BL + R9_BL + R9_BL_B3 + R10_A1 + R10_A1_AL + R10_AL + R10_AL_A2 + R10_A2 + R10_A2_B2 + R10_B2
    + R10_B2_BL + R11_A1 + R11_A1_B1 + R11_B1 + R11_B1_BL + R11_BL + R11_BL_B2 + R11_B2 + R11_B2_A2 + R11_A2 + R11_A2_AL
    + R12_A1 + R12_A1_AL + R12_AL + R12_AL_A4 + R12_A4 + R12_A4_B3 + R12_B3 + R12_B3_B5 + R13_A1 + R13_A1_B1 + R13_B1
    + R13_B1_BL + R13_BL + R13_BL_B3 + R14_A1 + R14_A1_AL + R14_AL + R14_AL_A2 + R14_A2 + R14_A2_B2 + R14_B2 + R14_B2_BL
    + R15_A1 + R15_A1_B1 + R15_B1 + R15_B1_BL + R15_BL + R15_BL_B2 + R15_B2 + R15_B2_A2 + R15_A2 + R15_A2_AL + R18_A1
    + R18_A1_AL + R18_AL + R18_AL_A4 + R18_A4 + R18_A4_B3 + R18_B3 + R18_B3_BL + R23_A1 + R23_A1_AL + R23_AL + R23_AL_A4
    + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R24_A1 + R24_A1_AL + R24_AL + R24_AL_A4 + R24_A4 + R24_A4_B3 + R24_B3
    + R24_B3_BL + R27_A1 + R27_A1_AL + R27_AL + R27_AL_A4 + R27_A4 + R27_A4_B3 + R27_B3 + R27_B3_BL + R32_A1 + R32_A1_AL
    + R32_AL + R32_AL_A4 + R32_A4 + R32_A4_B3 + R32_B3 + R32_B3_BL + R33_A1 + R33_A1_AL + R33_AL + R33_AL_A4 + R33_A4
    + R33_A4_B3 + R33_B3 + R33_B3_BL + R36_A1 + R36_A1_AL + R36_AL + R36_AL_A4 + R36_A4 + R36_A4_B3 + R36_B3 + R36_B3_BL
    + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3 + R41_B3 + R41_B3_BL + R42_A1 + R42_A1_AL + R42_AL
    + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL + R45_A1 + R45_A1_AL + R45_AL + R45_AL_A4 + R45_A4 + R45_A4_B3
    + R45_B3 + R45_B3_BL + R50_A1 + R50_A1_AL + R50_AL + R50_AL_A4 + R50_A4 + R50_A4_B3 + R50_B3 + R50_B3_BL + R51_A1
    + R51_A1_AL + R51_AL + R51_AL_A4 + R51_A4 + R51_A4_B3 + R51_B3 + R51_B3_BL + R58_A1 + R58_A1_AL + R58_AL + R58_AL_A4
    + R58_A4 + R58_A4_B3 + R58_B3 + R58_B3_BL + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4 + R59_A4 + R59_A4_B3 + R59_B3
    + R59_B3_BL + R60_A1 + R60_A1_AL + R60_AL + R60_AL_A4 + R60_A4 + R60_A4_B3 + R60_B3 + R60_B3_BL <= 1}
- {name: seg_B4, expr: R8_A1 + R8_A1_AL + R8_AL + R8_AL_A4 + R8_A4 + R8_A4_B3 + R8_B3 + R8_B3_B4 + R9_A1 + R9_A1_B1
    + R9_B1 + R9_B1_BL + R9_BL + R9_BL_B3 + R10_A1 + R10_A1_AL + R10_AL + R10_AL_A2 + R10_A2 + R10_A2_B2 + R10_B2
    + R10_B2_BL + R11_A1 + R11_A1_B1 + R11_B1 + R11_B1_BL + R11_BL + R11_BL_B2 + R11_B2 + R11_B2_A2 + R11_A2 + R11_A2_AL
    <= 1}
- {name: seg_B5, expr: R12_A1 + R12_A1_AL + R12_AL + R12_AL_A4 + R12_A4 + R12_A4_B3 + R12_B3 + R12_B3_B5 + R13_A1
    + R13_A1_B1 + R13_B1 + R13_B1_BL + R13_BL + R13_BL_B3 + R14_A1 + R14_A1_AL + R14_AL + R14_AL_A2 + R14_A2 + R14_A2_B2
    + R14_B2 + R14_B2_BL + R15_A1 + R15_A1_B1 + R15_B1 + R15_B1_BL + R15_BL + R15_BL_B2 + R15_B2 + R15_B2_A2 + R15_A2
    + R15_A2_AL <= 1}
- {name: seg_B6, expr: R16_A1 + R16_A1_B1 + R16_B1 + R16_B1_BL + R16_BL + R16_BL_B9 + R16_B9 + R16_B9_B6 + R17_A1
    + R17_A1_AL + R17_AL + R17_AL_A2 + R17_A2 + R17_A2_B2 + R17_B2 + R17_B2_BL + R18_A1 + R18_A1_AL + R18_AL + R18_AL_A4
    + R18_A4 + R18_A4_B3 + R18_B3 + R18_B3_BL + R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R19_BL + R19_BL_B7 + R19_B7
    + R19_B7_C1 + R19_C1 + R19_C1_CL + R19_CL + R19_CL_C3 + R19_C3 + R19_C3_B9 + R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL
    + R20_BL + R20_BL_B8 + R20_B8 + R20_B8_C2 + R20_C2 + R20_C2_CL + R21_A1 + R21_A1_AL + R21_AL + R21_AL_A2 + R21_A2
    + R21_A2_B2 + R21_B2 + R21_B2_BL + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R22_B2 + R22_B2_BL
    + R23_A1 + R23_A1_AL + R23_AL + R23_AL_A4 + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R24_A1 + R24_A1_AL + R24_AL
    + R24_AL_A4 + R24_A4 + R24_A4_B3 + R24_B3 + R24_B3_BL <= 1}
- {name: seg_B7, expr: R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R19_BL + R19_BL_B7 + R19_B7 + R19_B7_C1 + R21_A1
    + R21_A1_AL + R21_AL + R21_AL_A2 + R21_A2 + R21_A2_B2 + R21_B2 + R21_B2_BL + R23_A1 + R23_A1_AL + R23_AL + R23_AL_A4
    + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL + R28_BL + R28_BL_B7 + R28_B7
    + R28_B7_C1 + R30_A1 + R30_A1_AL + R30_AL + R30_AL_A2 + R30_A2 + R30_A2_B2 + R30_B2 + R30_B2_BL + R32_A1 + R32_A1_AL
    + R32_AL + R32_AL_A4 + R32_A4 + R32_A4_B3 + R32_B3 + R32_B3_BL + R34_A1 + R34_A1_B1 + R34_B1 + R34_B1_BL + R34_BL
    + R34_BL_B7 + R34_B7 + R34_B7_B11 + R35_A1 + R35_A1_AL + R35_AL + R35_AL_A2 + R35_A2 + R35_A2_B2 + R35_B2 +
    R35_B2_BL + R36_A1 + R36_A1_AL + R36_AL + R36_AL_A4 + R36_A4 + R36_A4_B3 + R36_B3 + R36_B3_BL + R37_A1 + R37_A1_B1
    + R37_B1 + R37_B1_BL + R37_BL + R37_BL_B8 + R37_B8 + R37_B8_C2 + R37_C2 + R37_C2_CL + R37_CL + R37_CL_C1 + R37_C1
    + R37_C1_B7 + R38_A1 + R38_A1_B1 + R38_B1 + R38_B1_BL + R38_BL + R38_BL_B9 + R38_B9 + R38_B9_C3 + R38_C3 + R38_C3_CL
    + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2 + R39_A2_B2 + R39_B2 + R39_B2_BL + R40_A1 + R40_A1_AL + R40_AL
    + R40_AL_A2 + R40_A2 + R40_A2_B2 + R40_B2 + R40_B2_BL + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3
    + R41_B3 + R41_B3_BL + R42_A1 + R42_A1_AL + R42_AL + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL + R46_A1
    + R46_A1_B1 + R46_B1 + R46_B1_BL + R46_BL + R46_BL_B7 + R46_B7 + R46_B7_C1 + R48_A1 + R48_A1_AL + R48_AL + R48_AL_A2
    + R48_A2 + R48_A2_B2 + R48_B2 + R48_B2_BL + R50_A1 + R50_A1_AL + R50_AL + R50_AL_A4 + R50_A4 + R50_A4_B3 + R50_B3
    + R50_B3_BL + R52_A1 + R52_A1_B1 + R52_B1 + R52_B1_BL + R52_BL + R52_BL_B7 + R52_B7 + R52_B7_C1 + R55_A1 + R55_A1_AL
    + R55_AL + R55_AL_A2 + R55_A2 + R55_A2_B2 + R55_B2 + R55_B2_BL + R58_A1 + R58_A1_AL + R58_AL + R58_AL_A4 + R58_A4
    + R58_A4_B3 + R58_B3 + R58_B3_BL <= 1}
- {name: seg_B8, expr: R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL + R20_BL + R20_BL_B8 + R20_B8 + R20_B8_C2 + R22_A1
    + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R22_B2 + R22_B2_BL + R24_A1 + R24_A1_AL + R24_AL + R24_AL_A4
    + R24_A4 + R24_A4_B3 + R24_B3 + R24_B3_BL + R25_A1 + R25_A1_B1 + R25_B1 + R25_B1_BL + R25_BL + R25_BL_B8 + R25_B8
    + R25_B8_B10 + R26_A1 + R26_A1_AL + R26_AL + R26_AL_A2 + R26_A2 + R26_A2_B2 + R26_B2 + R26_B2_BL + R27_A1 +
    R27_A1_AL + R27_AL + R27_AL_A4 + R27_A4 + R27_A4_B3 + R27_B3 + R27_B3_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL
    + R28_BL + R28_BL_B7 + R28_B7 + R28_B7_C1 + R28_C1 + R28_C1_CL + R28_CL + R28_CL_C2 + R28_C2 + R28_C2_B8 + R29_A1
    + R29_A1_B1 + R29_B1 + R29_B1_BL + R29_BL + R29_BL_B9 + R29_B9 + R29_B9_C3 + R29_C3 + R29_C3_CL + R30_A1 + R30_A1_AL
    + R30_AL + R30_AL_A2 + R30_A2 + R30_A2_B2 + R30_B2 + R30_B2_BL + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R31_A2
    + R31_A2_B2 + R31_B2 + R31_B2_BL + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R32_A4 + R32_A4_B3 + R32_B3 + R32_B3_BL
    + R33_A1 + R33_A1_AL + R33_AL + R33_AL_A4 + R33_A4 + R33_A4_B3 + R33_B3 + R33_B3_BL + R37_A1 + R37_A1_B1 + R37_B1
    + R37_B1_BL + R37_BL + R37_BL_B8 + R37_B8 + R37_B8_C2 + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2 + R39_A2_B2
    + R39_B2 + R39_B2_BL + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3 + R41_B3 + R41_B3_BL + R47_A1
    + R47_A1_B1 + R47_B1 + R47_B1_BL + R47_BL + R47_BL_B8 + R47_B8 + R47_B8_C2 + R49_A1 + R49_A1_AL + R49_AL + R49_AL_A2
    + R49_A2 + R49_A2_B2 + R49_B2 + R49_B2_BL + R51_A1 + R51_A1_AL + R51_AL + R51_AL_A4 + R51_A4 + R51_A4_B3 + R51_B3
    + R51_B3_BL + R53_A1 + R53_A1_B1 + R53_B1 + R53_B1_BL + R53_BL + R53_BL_B8 + R53_B8 + R53_B8_C2 + R56_A1 + R56_A1_AL
    + R56_AL + R56_AL_A2 + R56_A2 + R56_A2_B2 + R56_B2 + R56_B2_BL + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4 + R59_A4
    + R59_A4_B3 + R59_B3 + R59_B3_BL <= 1}
- {name: seg_B9, expr: R16_A1 + R16_A1_B1 + R16_B1 + R16_B1_BL + R16_BL + R16_BL_B9 + R16_B9 + R16_B9_B6 + R17_A1
    + R17_A1_AL + R17_AL + R17_AL_A2 + R17_A2 + R17_A2_B2 + R17_B2 + R17_B2_BL + R18_A1 + R18_A1_AL + R18_AL + R18_AL_A4
    + R18_A4 + R18_A4_B3 + R18_B3 + R18_B3_BL + R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R19_BL + R19_BL_B7 + R19_B7
    + R19_B7_C1 + R19_C1 + R19_C1_CL + R19_CL + R19_CL_C3 + R19_C3 + R19_C3_B9 + R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL
    + R20_BL + R20_BL_B8 + R20_B8 + R20_B8_C2 + R20_C2 + R20_C2_CL + R21_A1 + R21_A1_AL + R21_AL + R21_AL_A2 + R21_A2
    + R21_A2_B2 + R21_B2 + R21_B2_BL + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R22_B2 + R22_B2_BL
    + R23_A1 + R23_A1_AL + R23_AL + R23_AL_A4 + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R24_A1 + R24_A1_AL + R24_AL
    + R24_AL_A4 + R24_A4 + R24_A4_B3 + R24_B3 + R24_B3_BL + R29_A1 + R29_A1_B1 + R29_B1 + R29_B1_BL + R29_BL + R29_BL_B9
    + R29_B9 + R29_B9_C3 + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R31_A2 + R31_A2_B2 + R31_B2 + R31_B2_BL + R33_A1
    + R33_A1_AL + R33_AL + R33_AL_A4 + R33_A4 + R33_A4_B3 + R33_B3 + R33_B3_BL + R38_A1 + R38_A1_B1 + R38_B1 + R38_B1_BL
    + R38_BL + R38_BL_B9 + R38_B9 + R38_B9_C3 + R40_A1 + R40_A1_AL + R40_AL + R40_AL_A2 + R40_A2 + R40_A2_B2 + R40_B2
    + R40_B2_BL + R42_A1 + R42_A1_AL + R42_AL + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL + R43_A1 + R43_A1_B1
    + R43_B1 + R43_B1_BL + R43_BL + R43_BL_B9 + R43_B9 + R43_B9_C3 + R44_A1 + R44_A1_AL + R44_AL + R44_AL_A2 + R44_A2
    + R44_A2_B2 + R44_B2 + R44_B2_BL + R45_A1 + R45_A1_AL + R45_AL + R45_AL_A4 + R45_A4 + R45_A4_B3 + R45_B3 + R45_B3_BL
    + R54_A1 + R54_A1_B1 + R54_B1 + R54_B1_BL + R54_BL + R54_BL_B9 + R54_B9 + R54_B9_C3 + R57_A1 + R57_A1_AL + R57_AL
    + R57_AL_A2 + R57_A2 + R57_A2_B2 + R57_B2 + R57_B2_BL + R60_A1 + R60_A1_AL + R60_AL + R60_AL_A4 + R60_A4 + R60_A4_B3
    + R60_B3 + R60_B3_BL <= 1}
- {name: seg_B10, expr: R25_A1 + R25_A1_B1 + R25_B1 + R25_B1_BL + R25_BL + R25_BL_B8 + R25_B8 + R25_B8_B10 + R26_A1
    + R26_A1_AL + R26_AL + R26_AL_A2 + R26_A2 + R26_A2_B2 + R26_B2 + R26_B2_BL + R27_A1 + R27_A1_AL + R27_AL + R27_AL_A4
    + R27_A4 + R27_A4_B3 + R27_B3 + R27_B3_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL + R28_BL + R28_BL_B7 + R28_B7
    + R28_B7_C1 + R28_C1 + R28_C1_CL + R28_CL + R28_CL_C2 + R28_C2 + R28_C2_B8 + R29_A1 + R29_A1_B1 + R29_B1 + R29_B1_BL
    + R29_BL + R29_BL_B9 + R29_B9 + R29_B9_C3 + R29_C3 + R29_C3_CL + R30_A1 + R30_A1_AL + R30_AL + R30_AL_A2 + R30_A2
    + R30_A2_B2 + R30_B2 + R30_B2_BL + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R31_A2 + R31_A2_B2 + R31_B2 + R31_B2_BL
    + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R32_A4 + R32_A4_B3 + R32_B3 + R32_B3_BL + R33_A1 + R33_A1_AL + R33_AL
    + R33_AL_A4 + R33_A4 + R33_A4_B3 + R33_B3 + R33_B3_BL <= 1}
- {name: seg_B11, expr: R34_A1 + R34_A1_B1 + R34_B1 + R34_B1_BL + R34_BL + R34_BL_B7 + R34_B7 + R34_B7_B11 + R35_A1
    + R35_A1_AL + R35_AL + R35_AL_A2 + R35_A2 + R35_A2_B2 + R35_B2 + R35_B2_BL + R36_A1 + R36_A1_AL + R36_AL + R36_AL_A4
    + R36_A4 + R36_A4_B3 + R36_B3 + R36_B3_BL + R37_A1 + R37_A1_B1 + R37_B1 + R37_B1_BL + R37_BL + R37_BL_B8 + R37_B8
    + R37_B8_C2 + R37_C2 + R37_C2_CL + R37_CL + R37_CL_C1 + R37_C1 + R37_C1_B7 + R38_A1 + R38_A1_B1 + R38_B1 + R38_B1_BL
    + R38_BL + R38_BL_B9 + R38_B9 + R38_B9_C3 + R38_C3 + R38_C3_CL + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2
    + R39_A2_B2 + R39_B2 + R39_B2_BL + R40_A1 + R40_A1_AL + R40_AL + R40_AL_A2 + R40_A2 + R40_A2_B2 + R40_B2 + R40_B2_BL
    + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3 + R41_B3 + R41_B3_BL + R42_A1 + R42_A1_AL + R42_AL
    + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL <= 1}
- {name: seg_BL, expr: R2_A1 + R2_A1_B1 + R2_B1 + R2_B1_BL + R2_BL + R2_BL_B2 + R3_A1 + R3_A1_B1 + R3_B1 + R3_B1_BL
    + R3_BL + R3_BL_B3 + R5_A1 + R5_A1_B1 + R5_B1 + R5_B1_BL + R5_BL + R5_BL_B3 + R6_A1 + R6_A1_AL + R6_AL + R6_AL_A2
    + R6_A2 + R6_A2_B2 + R6_B2 + R6_B2_BL + R7_A1 + R7_A1_B1 + R7_B1 + R7_B1_BL + R7_BL + R7_BL_B2 + R9_A1 + R9_A1_B1
    + R9_B1 + R9_B1_BL + R9_BL + R9_BL_B3 + R10_A1 + R10_A1_AL + R10_AL + R10_AL_A2 + R10_A2 + R10_A2_B2 + R10_B2
    + R10_B2_BL + R11_A1 + R11_A1_B1 + R11_B1 + R11_B1_BL + R11_BL + R11_BL_B2 + R13_A1 + R13_A1_B1 + R13_B1 + R13_B1_BL
    + R13_BL + R13_BL_B3 + R14_A1 + R14_A1_AL + R14_AL + R14_AL_A2 + R14_A2 + R14_A2_B2 + R14_B2 + R14_B2_BL + R15_A1
    + R15_A1_B1 + R15_B1 + R15_B1_BL + R15_BL + R15_BL_B2 + R16_A1 + R16_A1_B1 + R16_B1 + R16_B1_BL + R16_BL + R16_BL_B9
    + R17_A1 + R17_A1_AL + R17_AL + R17_AL_A2 + R17_A2 + R17_A2_B2 + R17_B2 + R17_B2_BL + R18_A1 + R18_A1_AL + R18_AL
    + R18_AL_A4 + R18_A4 + R18_A4_B3 + R18_B3 + R18_B3_BL + R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R19_BL + R19_BL_B7
    + R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL + R20_BL + R20_BL_B8 + R21_A1 + R21_A1_AL + R21_AL + R21_AL_A2 + R21_A2
    + R21_A2_B2 + R21_B2 + R21_B2_BL + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R22_B2 + R22_B2_BL
    + R23_A1 + R23_A1_AL + R23_AL + R23_AL_A4 + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R24_A1 + R24_A1_AL + R24_AL
    + R24_AL_A4 + R24_A4 + R24_A4_B3 + R24_B3 + R24_B3_BL + R25_A1 + R25_A1_B1 + R25_B1 + R25_B1_BL + R25_BL + R25_BL_B8
    + R26_A1 + R26_A1_AL + R26_AL + R26_AL_A2 + R26_A2 + R26_A2_B2 + R26_B2 + R26_B2_BL + R27_A1 + R27_A1_AL + R27_AL
    + R27_AL_A4 + R27_A4 + R27_A4_B3 + R27_B3 + R27_B3_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL + R28_BL + R28_BL_B7
    + R29_A1 + R29_A1_B1 + R29_B1 + R29_B1_BL + R29_BL + R29_BL_B9 + R30_A1 + R30_A1_AL + R30_AL + R30_AL_A2 + R30_A2
    + R30_A2_B2 + R30_B2 + R30_B2_BL + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R31_A2 + R31_A2_B2 + R31_B2 + R31_B2_BL
    + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R32_A4 + R32_A4_B3 + R32_B3 + R32_B3_BL + R33_A1 + R33_A1_AL + R33_AL
    + R33_AL_A4 + R33_A4 + R33_A4_B3 + R33_B3 + R33_B3_BL + R34_A1 + R34_A1_B1 + R34_B1 + R34_B1_BL + R34_BL + R34_BL_B7
    + R35_A1 + R35_A1_AL + R35_AL + R35_AL_A2 + R35_A2 + R35_A2_B2 + R35_B2 + R35_B2_BL + R36_A1 + R36_A1_AL + R36_AL
    + R36_AL_A4 + R36_A4 + R36_A4_B3 + R36_B3 + R36_B3_BL + R37_A1 + R37_A1_B1 + R37_B1 + R37_B1_BL + R37_BL + R37_BL_B8
    + R38_A1 + R38_A1_B1 + R38_B1 + R38_B1_BL + R38_BL + R38_BL_B9 + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2
    + R39_A2_B2 + R39_B2 + R39_B2_BL + R40_A1 + R40_A1_AL + R40_AL + R40_AL_A2 + R40_A2 + R40_A2_B2 + R40_B2 + R40_B2_BL
    + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3 + R41_B3 + R41_B3_BL + R42_A1 + R42_A1_AL + R42_AL
    + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL + R43_A1 + R43_A1_B1 + R43_B1 + R43_B1_BL + R43_BL + R43_BL_B9
    + R44_A1 + R44_A1_AL + R44_AL + R44_AL_A2 + R44_A2 + R44_A2_B2 + R44_B2 + R44_B2_BL + R45_A1 + R45_A1_AL + R45_AL
    + R45_AL_A4 + R45_A4 + R45_A4_B3 + R45_B3 + R45_B3_BL + R46_A1 + R46_A1_B1 + R46_B1 + R46_B1_BL + R46_BL + R46_BL_B7
    + R47_A1 + R47_A1_B1 + R47_B1 + R47_B1_BL + R47_BL + R47_BL_B8 + R48_A1 + R48_A1_AL + R48_AL + R48_AL_A2 + R48_A2
    + R48_A2_B2 + R48_B2 + R48_B2_BL + R49_A1 + R49_A1_AL + R49_AL + R49_AL_A2 + R49_A2 + R49_A2_B2 + R49_B2 + R49_B2_BL
    + R50_A1 + R50_A1_AL + R50_AL + R50_AL_A4 + R50_A4 + R50_A4_B3 + R50_B3 + R50_B3_BL + R51_A1 + R51_A1_AL + R51_AL
    + R51_AL_A4 + R51_A4 + R51_A4_B3 + R51_B3 + R51_B3_BL + R52_A1 + R52_A1_B1 + R52_B1 + R52_B1_BL + R52_BL + R52_BL_B7
    + R53_A1 + R53_A1_B1 + R53_B1 + R53_B1_BL + R53_BL + R53_BL_B8 + R54_A1 + R54_A1_B1 + R54_B1 + R54_B1_BL + R54_BL
    + R54_BL_B9 + R55_A1 + R55_A1_AL + R55_AL + R55_AL_A2 + R55_A2 + R55_A2_B2 + R55_B2 + R55_B2_BL + R56_A1 + R56_A1_AL
    + R56_AL + R56_AL_A2 + R56_A2 + R56_A2_B2 + R56_B2 + R56_B2_BL + R57_A1 + R57_A1_AL + R57_AL + R57_AL_A2 + R57_A2
    + R57_A2_B2 + R57_B2 + R57_B2_BL + R58_A1 + R58_A1_AL + R58_AL + R58_AL_A4 + R58_A4 + R58_A4_B3 + R58_B3 + R58_B3_BL
    + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4 + R59_A4 + R59_A4_B3 + R59_B3 + R59_B3_BL + R60_A1 + R60_A1_AL + R60_AL
    + R60_AL_A4 + R60_A4 + R60_A4_B3 + R60_B3 + R60_B3_BL <= 1}
- {name: seg_C1, expr: R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R19_BL + R19_BL_B7 + R19_B7 + R19_B7_C1 + R19_C1
    + R19_C1_CL + R21_A1 + R21_A1_AL + R21_AL + R21_AL_A2 + R21_A2 + R21_A2_B2 + R21_B2 + R21_B2_BL + R23_A1 + R23_A1_AL
    + R23_AL + R23_AL_A4 + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL + R28_BL
    + R28_BL_B7 + R28_B7 + R28_B7_C1 + R28_C1 + R28_C1_CL + R30_A1 + R30_A1_AL + R30_AL + R30_AL_A2 + R30_A2 + R30_A2_B2
    + R30_B2 + R30_B2_BL + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R32_A4 + R32_A4_B3 + R32_B3 + R32_B3_BL + R37_A1
    + R37_A1_B1 + R37_B1 + R37_B1_BL + R37_BL + R37_BL_B8 + R37_B8 + R37_B8_C2 + R37_C2 + R37_C2_CL + R37_CL + R37_CL_C1
    + R37_C1 + R37_C1_B7 + R38_A1 + R38_A1_B1 + R38_B1 + R38_B1_BL + R38_BL + R38_BL_B9 + R38_B9 + R38_B9_C3 + R38_C3
    + R38_C3_CL + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2 + R39_A2_B2 + R39_B2 + R39_B2_BL + R40_A1 + R40_A1_AL
    + R40_AL + R40_AL_A2 + R40_A2 + R40_A2_B2 + R40_B2 + R40_B2_BL + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4
    + R41_A4_B3 + R41_B3 + R41_B3_BL + R42_A1 + R42_A1_AL + R42_AL + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL
    + R46_A1 + R46_A1_B1 + R46_B1 + R46_B1_BL + R46_BL + R46_BL_B7 + R46_B7 + R46_B7_C1 + R46_C1 + R46_C1_CL + R48_A1
    + R48_A1_AL + R48_AL + R48_AL_A2 + R48_A2 + R48_A2_B2 + R48_B2 + R48_B2_BL + R50_A1 + R50_A1_AL + R50_AL + R50_AL_A4
    + R50_A4 + R50_A4_B3 + R50_B3 + R50_B3_BL + R52_A1 + R52_A1_B1 + R52_B1 + R52_B1_BL + R52_BL + R52_BL_B7 + R52_B7
    + R52_B7_C1 + R52_C1 + R52_C1_CL + R55_A1 + R55_A1_AL + R55_AL + R55_AL_A2 + R55_A2 + R55_A2_B2 + R55_B2 + R55_B2_BL
    + R58_A1 + R58_A1_AL + R58_AL + R58_AL_A4 + R58_A4 + R58_A4_B3 + R58_B3 + R58_B3_BL <= 1}
- {name: seg_C2, expr: R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL + R20_BL + R20_BL_B8 + R20_B8 + R20_B8_C2 + R20_C2
    + R20_C2_CL + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R22_B2 + R22_B2_BL + R24_A1 + R24_A1_AL
    + R24_AL + R24_AL_A4 + R24_A4 + R24_A4_B3 + R24_B3 + R24_B3_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL + R28_BL
    + R28_BL_B7 + R28_B7 + R28_B7_C1 + R28_C1 + R28_C1_CL + R28_CL + R28_CL_C2 + R28_C2 + R28_C2_B8 + R29_A1 + R29_A1_B1
    + R29_B1 + R29_B1_BL + R29_BL + R29_BL_B9 + R29_B9 + R29_B9_C3 + R29_C3 + R29_C3_CL + R30_A1 + R30_A1_AL + R30_AL
    + R30_AL_A2 + R30_A2 + R30_A2_B2 + R30_B2 + R30_B2_BL + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R31_A2 + R31_A2_B2
    + R31_B2 + R31_B2_BL + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R32_A4 + R32_A4_B3 + R32_B3 + R32_B3_BL + R33_A1
    + R33_A1_AL + R33_AL + R33_AL_A4 + R33_A4 + R33_A4_B3 + R33_B3 + R33_B3_BL + R37_A1 + R37_A1_B1 + R37_B1 + R37_B1_BL
    + R37_BL + R37_BL_B8 + R37_B8 + R37_B8_C2 + R37_C2 + R37_C2_CL + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2
    + R39_A2_B2 + R39_B2 + R39_B2_BL + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3 + R41_B3 + R41_B3_BL
    + R47_A1 + R47_A1_B1 + R47_B1 + R47_B1_BL + R47_BL + R47_BL_B8 + R47_B8 + R47_B8_C2 + R47_C2 + R47_C2_CL + R49_A1
    + R49_A1_AL + R49_AL + R49_AL_A2 + R49_A2 + R49_A2_B2 + R49_B2 + R49_B2_BL + R51_A1 + R51_A1_AL + R51_AL + R51_AL_A4
    + R51_A4 + R51_A4_B3 + R51_B3 + R51_B3_BL + R53_A1 + R53_A1_B1 + R53_B1 + R53_B1_BL + R53_BL + R53_BL_B8 + R53_B8
    + R53_B8_C2 + R53_C2 + R53_C2_CL + R56_A1 + R56_A1_AL + R56_AL + R56_AL_A2 + R56_A2 + R56_A2_B2 + R56_B2 + R56_B2_BL
    + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4 + R59_A4 + R59_A4_B3 + R59_B3 + R59_B3_BL <= 1}
- {name: seg_C3, expr: R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R19_BL + R19_BL_B7 + R19_B7 + R19_B7_C1 + R19_C1
    + R19_C1_CL + R19_CL + R19_CL_C3 + R19_C3 + R19_C3_B9 + R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL + R20_BL + R20_BL_B8
    + R20_B8 + R20_B8_C2 + R20_C2 + R20_C2_CL + R21_A1 + R21_A1_AL + R21_AL + R21_AL_A2 + R21_A2 + R21_A2_B2 + R21_B2
    + R21_B2_BL + R22_A1 + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R22_B2 + R22_B2_BL + R23_A1 + R23_A1_AL
    + R23_AL + R23_AL_A4 + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R24_A1 + R24_A1_AL + R24_AL + R24_AL_A4 + R24_A4
    + R24_A4_B3 + R24_B3 + R24_B3_BL + R29_A1 + R29_A1_B1 + R29_B1 + R29_B1_BL + R29_BL + R29_BL_B9 + R29_B9 + R29_B9_C3
    + R29_C3 + R29_C3_CL + R31_A1 + R31_A1_AL + R31_AL + R31_AL_A2 + R31_A2 + R31_A2_B2 + R31_B2 + R31_B2_BL + R33_A1
    + R33_A1_AL + R33_AL + R33_AL_A4 + R33_A4 + R33_A4_B3 + R33_B3 + R33_B3_BL + R38_A1 + R38_A1_B1 + R38_B1 + R38_B1_BL
    + R38_BL + R38_BL_B9 + R38_B9 + R38_B9_C3 + R38_C3 + R38_C3_CL + R40_A1 + R40_A1_AL + R40_AL + R40_AL_A2 + R40_A2
    + R40_A2_B2 + R40_B2 + R40_B2_BL + R42_A1 + R42_A1_AL + R42_AL + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL
    + R43_A1 + R43_A1_B1 + R43_B1 + R43_B1_BL + R43_BL + R43_BL_B9 + R43_B9 + R43_B9_C3 + R44_A1 + R44_A1_AL + R44_AL
    + R44_AL_A2 + R44_A2 + R44_A2_B2 + R44_B2 + R44_B2_BL + R45_A1 + R45_A1_AL + R45_AL + R45_AL_A4 + R45_A4 + R45_A4_B3
    + R45_B3 + R45_B3_BL + R46_A1 + R46_A1_B1 + R46_B1 + R46_B1_BL + R46_BL + R46_BL_B7 + R46_B7 + R46_B7_C1 + R46_C1
    + R46_C1_CL + R46_CL + R46_CL_C3 + R47_A1 + R47_A1_B1 + R47_B1 + R47_B1_BL + R47_BL + R47_BL_B8 + R47_B8 + R47_B8_C2
    + R47_C2 + R47_C2_CL + R48_A1 + R48_A1_AL + R48_AL + R48_AL_A2 + R48_A2 + R48_A2_B2 + R48_B2 + R48_B2_BL + R49_A1
    + R49_A1_AL + R49_AL + R49_AL_A2 + R49_A2 + R49_A2_B2 + R49_B2 + R49_B2_BL + R50_A1 + R50_A1_AL + R50_AL + R50_AL_A4
    + R50_A4 + R50_A4_B3 + R50_B3 + R50_B3_BL + R51_A1 + R51_A1_AL + R51_AL + R51_AL_A4 + R51_A4 + R51_A4_B3 + R51_B3
    + R51_B3_BL + R54_A1 + R54_A1_B1 + R54_B1 + R54_B1_BL + R54_BL + R54_BL_B9 + R54_B9 + R54_B9_C3 + R54_C3 + R54_C3_CL
    + R57_A1 + R57_A1_AL + R57_AL + R57_AL_A2 + R57_A2 + R57_A2_B2 + R57_B2 + R57_B2_BL + R60_A1 + R60_A1_AL + R60_AL
    + R60_AL_A4 + R60_A4 + R60_A4_B3 + R60_B3 + R60_B3_BL + at_C3 <= 1}
- {name: seg_C4, expr: R52_A1 + R52_A1_B1 + R52_B1 + R52_B1_BL + R52_BL + R52_BL_B7 + R52_B7 + R52_B7_C1 + R52_C1
    + R52_C1_CL + R52_CL + R52_CL_C4 + R53_A1 + R53_A1_B1 + R53_B1 + R53_B1_BL + R53_BL + R53_BL_B8 + R53_B8 + R53_B8_C2
    + R53_C2 + R53_C2_CL + R54_A1 + R54_A1_B1 + R54_B1 + R54_B1_BL + R54_BL + R54_BL_B9 + R54_B9 + R54_B9_C3 + R54_C3
    + R54_C3_CL + R55_A1 + R55_A1_AL + R55_AL + R55_AL_A2 + R55_A2 + R55_A2_B2 + R55_B2 + R55_B2_BL + R56_A1 + R56_A1_AL
    + R56_AL + R56_AL_A2 + R56_A2 + R56_A2_B2 + R56_B2 + R56_B2_BL + R57_A1 + R57_A1_AL + R57_AL + R57_AL_A2 + R57_A2
    + R57_A2_B2 + R57_B2 + R57_B2_BL + R58_A1 + R58_A1_AL + R58_AL + R58_AL_A4 + R58_A4 + R58_A4_B3 + R58_B3 + R58_B3_BL
    + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4 + R59_A4 + R59_A4_B3 + R59_B3 + R59_B3_BL + R60_A1 + R60_A1_AL + R60_AL
    + R60_AL_A4 + R60_A4 + R60_A4_B3 + R60_B3 + R60_B3_BL <= 1}
- {name: seg_CL, expr: R19_A1 + R19_A1_B1 + R19_B1 + R19_B1_BL + R19_BL + R19_BL_B7 + R19_B7 + R19_B7_C1 + R19_C1
    + R19_C1_CL + R19_CL + R19_CL_C3 + R20_A1 + R20_A1_B1 + R20_B1 + R20_B1_BL + R20_BL + R20_BL_B8 + R20_B8 + R20_B8_C2
    + R20_C2 + R20_C2_CL + R21_A1 + R21_A1_AL + R21_AL + R21_AL_A2 + R21_A2 + R21_A2_B2 + R21_B2 + R21_B2_BL + R22_A1
    + R22_A1_AL + R22_AL + R22_AL_A2 + R22_A2 + R22_A2_B2 + R22_B2 + R22_B2_BL + R23_A1 + R23_A1_AL + R23_AL + R23_AL_A4
    + R23_A4 + R23_A4_B3 + R23_B3 + R23_B3_BL + R24_A1 + R24_A1_AL + R24_AL + R24_AL_A4 + R24_A4 + R24_A4_B3 + R24_B3
    + R24_B3_BL + R28_A1 + R28_A1_B1 + R28_B1 + R28_B1_BL + R28_BL + R28_BL_B7 + R28_B7 + R28_B7_C1 + R28_C1 + R28_C1_CL
    + R28_CL + R28_CL_C2 + R29_A1 + R29_A1_B1 + R29_B1 + R29_B1_BL + R29_BL + R29_BL_B9 + R29_B9 + R29_B9_C3 + R29_C3
    + R29_C3_CL + R30_A1 + R30_A1_AL + R30_AL + R30_AL_A2 + R30_A2 + R30_A2_B2 + R30_B2 + R30_B2_BL + R31_A1 + R31_A1_AL
    + R31_AL + R31_AL_A2 + R31_A2 + R31_A2_B2 + R31_B2 + R31_B2_BL + R32_A1 + R32_A1_AL + R32_AL + R32_AL_A4 + R32_A4
    + R32_A4_B3 + R32_B3 + R32_B3_BL + R33_A1 + R33_A1_AL + R33_AL + R33_AL_A4 + R33_A4 + R33_A4_B3 + R33_B3 + R33_B3_BL
    + R37_A1 + R37_A1_B1 + R37_B1 + R37_B1_BL + R37_BL + R37_BL_B8 + R37_B8 + R37_B8_C2 + R37_C2 + R37_C2_CL + R37_CL
    + R37_CL_C1 + R38_A1 + R38_A1_B1 + R38_B1 + R38_B1_BL + R38_BL + R38_BL_B9 + R38_B9 + R38_B9_C3 + R38_C3 + R38_C3_CL
    + R39_A1 + R39_A1_AL + R39_AL + R39_AL_A2 + R39_A2 + R39_A2_B2 + R39_B2 + R39_B2_BL + R40_A1 + R40_A1_AL + R40_AL
    + R40_AL_A2 + R40_A2 + R40_A2_B2 + R40_B2 + R40_B2_BL + R41_A1 + R41_A1_AL + R41_AL + R41_AL_A4 + R41_A4 + R41_A4_B3
    + R41_B3 + R41_B3_BL + R42_A1 + R42_A1_AL + R42_AL + R42_AL_A4 + R42_A4 + R42_A4_B3 + R42_B3 + R42_B3_BL + R46_A1
    + R46_A1_B1 + R46_B1 + R46_B1_BL + R46_BL + R46_BL_B7 + R46_B7 + R46_B7_C1 + R46_C1 + R46_C1_CL + R46_CL + R46_CL_C3
    + R47_A1 + R47_A1_B1 + R47_B1 + R47_B1_BL + R47_BL + R47_BL_B8 + R47_B8 + R47_B8_C2 + R47_C2 + R47_C2_CL + R48_A1
    + R48_A1_AL + R48_AL + R48_AL_A2 + R48_A2 + R48_A2_B2 + R48_B2 + R48_B2_BL + R49_A1 + R49_A1_AL + R49_AL + R49_AL_A2
    + R49_A2 + R49_A2_B2 + R49_B2 + R49_B2_BL + R50_A1 + R50_A1_AL + R50_AL + R50_AL_A4 + R50_A4 + R50_A4_B3 + R50_B3
    + R50_B3_BL + R51_A1 + R51_A1_AL + R51_AL + R51_AL_A4 + R51_A4 + R51_A4_B3 + R51_B3 + R51_B3_BL + R52_A1 + R52_A1_B1
    + R52_B1 + R52_B1_BL + R52_BL + R52_BL_B7 + R52_B7 + R52_B7_C1 + R52_C1 + R52_C1_CL + R52_CL + R52_CL_C4 + R53_A1
    + R53_A1_B1 + R53_B1 + R53_B1_BL + R53_BL + R53_BL_B8 + R53_B8 + R53_B8_C2 + R53_C2 + R53_C2_CL + R54_A1 + R54_A1_B1
    + R54_B1 + R54_B1_BL + R54_BL + R54_BL_B9 + R54_B9 + R54_B9_C3 + R54_C3 + R54_C3_CL + R55_A1 + R55_A1_AL + R55_AL
    + R55_AL_A2 + R55_A2 + R55_A2_B2 + R55_B2 + R55_B2_BL + R56_A1 + R56_A1_AL + R56_AL + R56_AL_A2 + R56_A2 + R56_A2_B2
    + R56_B2 + R56_B2_BL + R57_A1 + R57_A1_AL + R57_AL + R57_AL_A2 + R57_A2 + R57_A2_B2 + R57_B2 + R57_B2_BL + R58_A1
    + R58_A1_AL + R58_AL + R58_AL_A4 + R58_A4 + R58_A4_B3 + R58_B3 + R58_B3_BL + R59_A1 + R59_A1_AL + R59_AL + R59_AL_A4
    + R59_A4 + R59_A4_B3 + R59_B3 + R59_B3_BL + R60_A1 + R60_A1_AL + R60_AL + R60_AL_A4 + R60_A4 + R60_A4_B3 + R60_B3
    + R60_B3_BL <= 1}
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
