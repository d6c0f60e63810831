"""Small cells written out in the tests (the thesis' example 1 and a one-resource cell)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "robotic_cell"

# Example 1 of section 4.2.2 (figure 4.15): T1 takes one R1 (of two), then both R2, works with
# both kinds, then releases R2 and R1.
EXAMPLE_1 = """\
name: example1
resources:
  - name: R1
    kind: discrete
    states: [idle, busy, working]
    initial: [idle]
    requests: [acq, work, rel]
    completions: [done]
    transitions:
      - {from: idle, when: acq, to: busy}
      - {from: busy, when: work, to: working}
      - {from: working, when: done, to: busy}
      - {from: busy, when: rel, to: idle}
  - name: R2
    kind: discrete
    states: [idle, busy, working]
    initial: [idle]
    requests: [acq, work, rel]
    completions: [done]
    transitions:
      - {from: idle, when: acq, to: busy}
      - {from: busy, when: work, to: working}
      - {from: working, when: done, to: busy}
      - {from: busy, when: rel, to: idle}
tasks:
  - name: T1
    phases: [p1, p2, p3, p4, p5, p6, p7, p8]
    initial: p1
    requests: [sr1, sr2, sr3, sr4, sr5]
    completions: [sc3]
    transitions:
      - {from: p1, when: sr1, to: p2}
      - {from: p2, when: e1, to: p3}
      - {from: p3, when: sr2, to: p4}
      - {from: p4, when: sr3, to: p5}
      - {from: p5, when: sc3, to: p6}
      - {from: p6, when: sr4, to: p7}
      - {from: p7, when: sr5, to: p8}
    links:
      - {event: sr1, resource: R1, count: 1, role: acquire, as: acq}
      - {event: sr2, resource: R2, count: 2, role: acquire, as: acq}
      - {event: sr3, resource: R1, count: 1, as: work}
      - {event: sr3, resource: R2, count: 2, as: work}
      - {event: sc3, resource: R1, count: 1, as: done}
      - {event: sc3, resource: R2, count: 2, as: done}
      - {event: sr4, resource: R2, count: 2, role: release, as: rel}
      - {event: sr5, resource: R1, count: 1, role: release, as: rel}
instances:
  R1: [r1a, r1b]
  R2: [r2a, r2b]
  T1: [t1]
"""

# One machine shared by two instances of a task: the smallest cell with a choice.
SHARED = """\
name: shared
resources:
  - name: Mill
    kind: discrete
    states: [idle, busy, working]
    initial: [idle]
    requests: [take, run, give]
    completions: [finished]
    transitions:
      - {from: idle, when: take, to: busy}
      - {from: busy, when: run, after: T#2s, to: working}
      - {from: working, when: finished, to: busy}
      - {from: busy, when: give, to: idle}
tasks:
  - name: Job
    phases: [ready, holding, running, ran, done]
    initial: ready
    requests: [take_m, run_m, give_m]
    completions: [m_finished]
    transitions:
      - {from: ready, when: take_m, to: holding}
      - {from: holding, when: run_m, to: running}
      - {from: running, when: m_finished, to: ran}
      - {from: ran, when: give_m, to: done}
      - {from: done, when: again, to: ready}
    links:
      - {event: take_m, resource: Mill, role: acquire, as: take}
      - {event: run_m, resource: Mill, as: run}
      - {event: m_finished, resource: Mill, as: finished}
      - {event: give_m, resource: Mill, role: release, as: give}
instances:
  Mill: [m1, m2]
  Job: [j1, j2]
"""
