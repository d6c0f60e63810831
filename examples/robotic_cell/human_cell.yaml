# Figure 4.18: the arm slows down and stops while the human operator is close, and moves on once he has left.
# A reconstruction (see README.md): the thesis shows the figure, not the tables behind it.
name: human_cell
resources:
  - name: Human                      # declared first: its events come first in each scan of the program
    kind: discrete
    states: [outside, walking_in, in_cell, working, walking_out]
    initial: [outside]
    requests: [enter_request, start_work, leave_request]
    completions: [entered, work_done, left]
    transitions:
      - {from: outside, when: enter_request, to: walking_in}
      - {from: walking_in, when: entered, to: in_cell}
      - {from: in_cell, when: start_work, to: working}
      - {from: working, when: work_done, to: in_cell}
      - {from: in_cell, when: leave_request, to: walking_out}
      - {from: walking_out, when: left, to: outside}
  - name: Worker                     # the Watcher of figures 4.3-4.6, moving both ways, with a safety stop
    kind: hybrid
    states: [idle, assigned, released, moving, stopped, accelerating, constant_speed, decelerating, halting,
             halted, returning, returning_const, returning_dec]
    initial: [idle, stopped]
    requests: [acquisition_request, go_to_pos, release_request]
    completions: [at_final_position]
    transitions:
      - {from: idle, when: acquisition_request, to: assigned}
      - {from: assigned, when: go_to_pos, to: moving}
      - {from: moving, when: at_final_position, to: assigned}
      - {from: assigned, when: release_request, to: released}
      - {from: released, when: at_home_position, to: idle}
      - {from: stopped, when: go_to_pos, to: accelerating}
      - {from: stopped, when: release_request, to: returning}
      - {from: accelerating, when: go_const, to: constant_speed}
      - {from: accelerating, when: at_deceleration_position, to: decelerating}
      - {from: constant_speed, when: at_deceleration_position, to: decelerating}
      - {from: decelerating, when: at_final_position, to: stopped}
      # the human's state in the arm's mode choice (t21, t23, t24 of the thesis' description)
      - {from: accelerating, when: human_near and Human.in_cell or human_near and Human.working, to: halting}
      - {from: constant_speed, when: human_near and Human.in_cell or human_near and Human.working, to: halting}
      - {from: halting, when: at_rest, to: halted}
      - {from: halted, when: at_rest and Human.outside, to: accelerating}
      - {from: returning, when: back_const, to: returning_const}
      - {from: returning, when: back_deceleration_position, to: returning_dec}
      - {from: returning_const, when: back_deceleration_position, to: returning_dec}
      - {from: returning_dec, when: at_home_position, to: stopped}
    data:
      - {event: go_to_pos, direction: input, data: posDes}
      - {event: release_request, direction: input, data: homePos}
    actions:
      - {from: assigned, to: moving, actions: "posDes:=destPos", data: [destPos]}
      - {from: assigned, to: released, actions: "posDes:=homePos", data: [homePos]}
      - {from: stopped, to: accelerating, actions: "posDec:=f(posDes, x2, vmax)"}
      - {from: stopped, to: returning, actions: "posDec:=f(posDes, x2, vmax)"}
      - {from: halted, to: accelerating, actions: "posDec:=f(posDes, x2, vmax)"}
    conditions:
      at_final_position: Worker.x1 = posDes
      at_home_position: Worker.x1 = HomePos
      go_const: Worker.x2 = vDes
      back_const: Worker.x2 = vBack
      at_deceleration_position: Worker.x1 >= posDec
      back_deceleration_position: Worker.x1 <= posDec
      human_near: Worker.x1 >= dangerPos         # closer to the human than the safety distance
      at_rest: Worker.x2 <= 0
    continuous:
      variables: [x1, x2]
      initial: [HomePos, 0]
      modes:
        - {name: acc, states: [accelerating], A: [[0, 1], [0, 0]], B: [[0], [1]], u: a}
        - {name: const, states: [constant_speed, returning_const], A: [[0, 1], [0, 0]], B: [[0], [0]], u: 0}
        - {name: dec, states: [decelerating, halting, returning], A: [[0, 1], [0, 0]], B: [[0], [1]], u: -a}
        - {name: back_dec, states: [returning_dec], A: [[0, 1], [0, 0]], B: [[0], [1]], u: a}
tasks:
  - name: Transfer                   # the arm carries parts from home to the place position and back
    phases: [ready, wrk_acquired, wrk_moving, wrk_arrived]
    initial: ready
    requests: [wrk_acquisition_request, wrk_go_to_pos, wrk_release_request]
    completions: [wrk_at_final_position]
    transitions:
      - {from: ready, when: wrk_acquisition_request, to: wrk_acquired}
      - {from: wrk_acquired, when: wrk_go_to_pos, to: wrk_moving}
      - {from: wrk_moving, when: wrk_at_final_position, to: wrk_arrived}
      - {from: wrk_arrived, when: wrk_release_request, to: ready}
    links:
      - {event: wrk_acquisition_request, resource: Worker, role: acquire, as: acquisition_request}
      - {event: wrk_go_to_pos, resource: Worker, as: go_to_pos}
      - {event: wrk_at_final_position, resource: Worker, as: at_final_position}
      - {event: wrk_release_request, resource: Worker, role: release, as: release_request}
    data:
      - {event: wrk_go_to_pos, direction: output, data: posDes}
  - name: Visit                      # the human operator comes in, does some manual work, goes away
    phases: [ready, walking_in, inside, working, worked]
    initial: ready
    requests: [hmn_enter, hmn_start_work, hmn_leave]
    completions: [hmn_entered, hmn_work_done]
    transitions:
      - {from: ready, when: hmn_enter, to: walking_in}
      - {from: walking_in, when: hmn_entered, to: inside}
      - {from: inside, when: hmn_start_work, to: working}
      - {from: working, when: hmn_work_done, to: worked}
      - {from: worked, when: hmn_leave, to: ready}
    links:
      - {event: hmn_enter, resource: Human, role: acquire, as: enter_request}
      - {event: hmn_entered, resource: Human, as: entered}
      - {event: hmn_start_work, resource: Human, as: start_work}
      - {event: hmn_work_done, resource: Human, as: work_done}
      - {event: hmn_leave, resource: Human, role: release, as: leave_request}
instances:
  Human: [hmn1]
  Worker: [wrk1]
  Transfer: [trf1]
  Visit: [vst1]
