# The automated warehouse prototype of the University of Salerno (thesis
# section 6.2.3), as data: three zones A, B, C of four levels each, joined by
# the elevators AL, BL, CL. The thesis' figure of the layout (Fig. 6.1b) is
# lost; this reconstruction keeps every figure its text gives (see README.md):
# the storage conveyors A3, A4, B4, B5, B6, B10, B11, C3, C4, the input point
# A1, and, with candidates B4, B5, B6, B10, B11, B4 and B5 out of order and
# the elevators at levels 1, 2 and 4, 27 feasible paths, the shortest storing
# the SU in B11 through B1 or B2 (Fig. 6.2).
#
# Node numbers (the ID of each FB) follow the order below. Lengths are in cm;
# an elevator's `level` is where its car stands; `pitch` is what one level of
# vertical travel adds to a path. Every link is a reversible belt transfer
# (an SU can go either way) unless listed under `one_way`.
name: salerno
pitch: 50
nodes:
  A1:  {type: input,    zone: A, level: 1, length: 150}
  A2:  {type: conveyor, zone: A, level: 2, length: 100}
  A3:  {type: storage,  zone: A, level: 3, length: 100}
  A4:  {type: storage,  zone: A, level: 4, length: 100}
  AL:  {type: elevator, zone: A, level: 1, length: 100}
  B1:  {type: conveyor, zone: B, level: 1, length: 350}
  B2:  {type: conveyor, zone: B, level: 2, length: 100}
  B3:  {type: conveyor, zone: B, level: 4, length: 200}
  B4:  {type: storage,  zone: B, level: 4, length: 100}
  B5:  {type: storage,  zone: B, level: 4, length: 100}
  B6:  {type: storage,  zone: B, level: 3, length: 100}
  B7:  {type: diverter, zone: B, level: 1, length: 100, divert_at: 60, divert_to: B11}
  B8:  {type: diverter, zone: B, level: 2, length: 200, divert_at: 60, divert_to: B10}
  B9:  {type: conveyor, zone: B, level: 3, length: 200}
  B10: {type: storage,  zone: B, level: 2, length: 200}
  B11: {type: storage,  zone: B, level: 1, length: 100}
  BL:  {type: elevator, zone: B, level: 2, length: 100}
  C1:  {type: conveyor, zone: C, level: 1, length: 100}
  C2:  {type: conveyor, zone: C, level: 2, length: 100}
  C3:  {type: storage,  zone: C, level: 3, length: 100}
  C4:  {type: storage,  zone: C, level: 4, length: 100}
  CL:  {type: elevator, zone: C, level: 4, length: 100}
links:
  - [AL, A2]
  - [AL, A3]
  - [AL, A4]
  - [A2, B2]
  - [A4, B3]
  - [B1, BL]
  - [B2, BL]
  - [B3, BL]
  - [B3, B4]
  - [B3, B5]
  - [BL, B7]
  - [BL, B8]
  - [BL, B9]
  - [B7, B11]
  - [B8, B10]
  - [B9, B6]
  - [B7, C1]
  - [B8, C2]
  - [B9, C3]
  - [C1, CL]
  - [C2, CL]
  - [C3, CL]
  - [C4, CL]
one_way:  # the input point only feeds the warehouse
  - [A1, B1]
  - [A1, AL]
scenarios:
  thesis:
    candidates: [B4, B5, B6, B10, B11]
    out_of_order: [B4, B5]
    elevators: {AL: 1, BL: 2, CL: 4}
