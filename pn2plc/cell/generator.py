"""Random cells for tests and benchmarks: k tasks, m resource types, v instances each, random links.

Every resource type is a machine with a service part (idle, busy, working,
with a timed or immediate start of its work) and, for some types, a second
part that the work warms up and an internal event cools down again (two
concurrent parts, as the thesis' arms have; the cooling may test that the
machine is idle). Every task acquires a random
selection of resource types (a random number of instances of each), runs a
service on some of them, releases them in a random order and starts again.
Some task rows also test another block's state (``cross_tests``): the first
acquisition may wait for some instance of another resource type to be in a
given state, and the restart for another task to be in a given phase (read
arcs on any instance of that block).
The text is cell.yaml, so a generated cell goes through the same reader.
"""

from __future__ import annotations

import random


def random_cell_yaml(tasks: int, resource_types: int, instances: int, *, seed: int = 0,
                     max_acquired: int = 3, max_count: int = 2, task_instances: int = 1,
                     two_parts: float = 0.5, timed: float = 0.3, tests: float = 0.5,
                     disjunctions: float = 0.3, cross_tests: float = 0.3) -> str:
    rng = random.Random(seed)
    variants = random.Random(f"{seed}-variants")  # its own stream: the same seed keeps the same cell layout
    crossing = random.Random(f"{seed}-cross")  # and so has this one

    def cross(event: str, blocks: list, states: list) -> str:
        """``event``, or ``event and B.s`` testing a state of another block (an instance of it)."""
        if not blocks or crossing.random() >= cross_tests:
            return event
        return f"{event} and {crossing.choice(blocks)}.{crossing.choice(states)}"
    lines = [f"name: random_k{tasks}_m{resource_types}_v{instances}_s{seed}", "resources:"]
    for j in range(resource_types):
        name = f"R{j}"
        parted = rng.random() < two_parts
        states = ["idle", "busy", "working"] + (["cold", "warm"] if parted else [])
        initial = ["idle"] + (["cold"] if parted else [])
        start = f", after: T#{rng.randint(1, 5)}s" if rng.random() < timed else ""
        lines += [f"  - name: {name}", "    kind: discrete", f"    states: [{', '.join(states)}]",
                  f"    initial: [{', '.join(initial)}]", "    requests: [acq, run, rel]",
                  "    completions: [done]", "    transitions:",
                  "      - {from: idle, when: acq, to: busy}",
                  f"      - {{from: busy, when: run{start}, to: working}}",
                  "      - {from: working, when: done, to: busy}",
                  "      - {from: busy, when: rel, to: idle}"]
        if parted:  # the second part cools down only once the machine is idle again (a state test)
            cool = f"cool and R{j}.idle" if variants.random() < tests else "cool"
            lines += ["      - {from: cold, when: run, to: warm}", f"      - {{from: warm, when: {cool}, to: cold}}"]
    lines.append("tasks:")
    for i in range(tasks):
        chosen = rng.sample(range(resource_types), rng.randint(1, min(max_acquired, resource_types)))
        counts = {j: rng.randint(1, min(max_count, instances)) for j in chosen}
        phases, rows, links, requests, completions = ["ready"], [], [], [], []

        def go(event, kind, when=None):
            target = f"s{len(phases)}"
            rows.append(f"      - {{from: {phases[-1]}, when: {when or event}, to: {target}}}")
            phases.append(target)
            (requests if kind == "request" else completions).append(event)

        others = [f"R{k}" for k in range(resource_types) if k != chosen[0]]
        for j in chosen:
            go(f"acq_{j}", "request", cross(f"acq_{j}", others, ["idle", "busy"]) if j == chosen[0] else None)
            links.append(f"      - {{event: acq_{j}, resource: R{j}, count: {counts[j]}, role: acquire, as: acq}}")
            if rng.random() < 0.7:
                go(f"run_{j}", "request")
                links.append(f"      - {{event: run_{j}, resource: R{j}, count: {counts[j]}, as: run}}")
                go(f"done_{j}", "completion")
                links.append(f"      - {{event: done_{j}, resource: R{j}, count: {counts[j]}, as: done}}")
        for j in rng.sample(chosen, len(chosen)):
            go(f"rel_{j}", "request")
            links.append(f"      - {{event: rel_{j}, resource: R{j}, count: {counts[j]}, role: release, as: rel}}")
        again = "again or reset" if variants.random() < disjunctions else "again"  # two ways back
        again = cross(f"({again})" if " or " in again else again, [f"T{k}" for k in range(tasks) if k != i],
                      ["ready", "s1"])
        rows.append(f"      - {{from: {phases[-1]}, when: {again}, to: ready}}")
        lines += [f"  - name: T{i}", f"    phases: [{', '.join(phases)}]", "    initial: ready",
                  f"    requests: [{', '.join(requests)}]", f"    completions: [{', '.join(completions)}]",
                  "    transitions:", *rows, "    links:", *links]
    lines.append("instances:")
    for j in range(resource_types):
        lines.append(f"  R{j}: [{', '.join(f'r{j}_{n}' for n in range(instances))}]")
    for i in range(tasks):
        lines.append(f"  T{i}: [{', '.join(f't{i}_{n}' for n in range(task_instances))}]")
    return "\n".join(lines) + "\n"
