"""cell.yaml -> :class:`pn2plc.cell.model.Cell`, every problem located at file:line:column.

Three steps as for net.yaml: the YAML node tree, the JSON Schema, then the
rules a schema cannot state: names that must exist, one initial state per
concurrent part of a resource, conditions that parse and synchronise on at
most one event, links that name declared events and resources, and tasks
that acquire a resource before they use or release it.
"""

from __future__ import annotations

from pathlib import Path

from pn2plc.cell.expressions import ExpressionError, normal_form, parse_expression
from pn2plc.cell.holding import holdings
from pn2plc.cell.model import HYBRID, USE, ActionRow, Cell, Continuous, DataRow, Link, Mode, Resource, Row, Task
from pn2plc.cell.schema_check import check_cell_schema, element_of
from pn2plc.errors import Pn2plcError
from pn2plc.io.yamldoc import DEFAULT_MAX_BYTES, Document, load_yaml_file, load_yaml_text
from pn2plc.model import did_you_mean, parse_duration


def read_cell_yaml(path, *, max_bytes: int | None = DEFAULT_MAX_BYTES) -> Cell:
    doc = load_yaml_file(path, max_bytes=max_bytes, what="cell file")
    return cell_from_document(doc, default_name=Path(path).stem)


def parse_cell_yaml(text: str, name: str = "<input>") -> Cell:
    doc = load_yaml_text(text, name)
    return cell_from_document(doc, default_name=Path(name).stem or "cell")


def cell_from_document(doc: Document, *, default_name: str) -> Cell:
    check_cell_schema(doc)
    return _Reader(doc).cell(default_name)


class _Reader:
    def __init__(self, doc: Document):
        self.doc = doc
        self.data = doc.data

    def fail(self, message, path, *, offset=None, key=False):
        return self.doc.error(message, path, key=key, element=element_of(self.data, path), offset=offset)

    def position(self, path):
        return self.doc.position(path)

    def cell(self, default_name: str) -> Cell:
        data = self.data
        names: dict[str, tuple] = {}
        for section in ("resources", "tasks"):
            for i, block in enumerate(data.get(section) or []):
                path = (section, i, "name")
                if block["name"] in names:
                    line, _ = self.position(names[block["name"]])
                    raise self.fail(f"block name '{block['name']}' is already used (line {line})", path)
                names[block["name"]] = path
        self.block_states = {}
        for i, block in enumerate(data.get("resources") or []):
            self.block_states[block["name"]] = ("state", tuple(block["states"]), ("resources", i))
        for i, block in enumerate(data.get("tasks") or []):
            self.block_states[block["name"]] = ("phase", tuple(block["phases"]), ("tasks", i))
        instances = self._instances()
        resources = tuple(self._resource(i, r) for i, r in enumerate(data.get("resources") or []))
        by_name = {r.name: r for r in resources}
        tasks = tuple(self._task(i, t, by_name, instances) for i, t in enumerate(data.get("tasks") or []))
        return Cell(name=data.get("name", default_name), resources=resources, tasks=tasks, instances=instances,
                    source=None if self.doc.file == "<input>" else self.doc.file)

    # ------------------------------------------------------------------ instances
    def _instances(self) -> dict:
        out, seen = {}, {}
        for block, names in self.data["instances"].items():
            if block not in self.block_states:
                raise self.fail(f"no resource or task is called '{block}'{did_you_mean(block, self.block_states)}",
                                ("instances", block), key=True)
            for j, name in enumerate(names):
                if name in seen or name in self.block_states:
                    raise self.fail(f"instance name '{name}' is already used", ("instances", block, j))
                seen[name] = block
            out[block] = tuple(names)
        return out

    # ------------------------------------------------------------------ conditions
    def _classify(self, conditions: dict):
        """What a name in a condition is: a state test, a condition of the table, or an event."""
        def classify(name, offset):
            if "." in name:
                owner, member = name.split(".", 1)
                if owner not in self.block_states:
                    raise ExpressionError(f"no block is called '{owner}'{did_you_mean(owner, self.block_states)}",
                                          offset)
                noun, states, _ = self.block_states[owner]
                if member not in states:
                    raise ExpressionError(f"'{owner}' has no {noun} '{member}'{did_you_mean(member, states)} "
                                          f"(compare continuous states and data with =, <, > ...)", offset)
                return "test", (owner, member)
            if name in conditions:
                return "expand", conditions[name]
            return "event", name

        return classify

    def _condition_trees(self, raw: dict, base: tuple) -> dict:
        trees = {}
        for name, text in (raw or {}).items():
            try:
                trees[name] = parse_expression(text)
            except ExpressionError as problem:
                raise self.fail(f"condition '{name}': {problem}", base + ("conditions", name),
                                offset=problem.offset) from None
        return trees

    def _rows(self, block: dict, base: tuple, states: tuple, noun: str, trees: dict, timed: bool):
        rows = []
        classify = self._classify(trees)
        for i, raw in enumerate(block["transitions"]):
            path = base + ("transitions", i)
            for end in ("from", "to"):
                if raw[end] not in states:
                    raise self.fail(f"transitions[{i + 1}].{end}: no {noun} '{raw[end]}'"
                                    f"{did_you_mean(raw[end], states)}", path + (end,))
            try:
                alternatives = normal_form(parse_expression(raw["when"]), classify)
            except ExpressionError as problem:
                raise self.fail(f"transitions[{i + 1}].when: {problem}", path + ("when",),
                                offset=problem.offset or None) from None
            for alternative in alternatives:
                if len(alternative.events) > 1:
                    raise self.fail(f"transitions[{i + 1}].when: '{alternative.text()}' synchronises on "
                                    f"{len(alternative.events)} events; a transition takes one", path + ("when",))
            delay = 0
            if timed and "after" in raw:
                delay = self._duration(raw["after"], path + ("after",), f"transitions[{i + 1}].after")
            rows.append(Row(index=i, source=raw["from"], condition=raw["when"], target=raw["to"], delay_ms=delay,
                            alternatives=alternatives, where=self.position(path)))
        return tuple(rows)

    def _duration(self, value, path, what) -> int:
        if isinstance(value, int):
            if value != 0:
                raise self.fail(f"{what}: write a duration such as T#2s, not the number {value}", path)
            return 0
        try:
            return parse_duration(value)
        except ValueError as problem:
            raise self.fail(f"{what}: {problem}", path) from None

    def _data(self, block: dict, base: tuple, events: set) -> tuple:
        out = []
        for i, raw in enumerate(block.get("data") or []):
            if raw["event"] not in events:
                raise self.fail(f"data[{i + 1}].event: '{raw['event']}' is not an event of '{block['name']}'"
                                f"{did_you_mean(raw['event'], events)}", base + ("data", i, "event"))
            direction = raw.get("direction") or ("output" if raw["event"] in set(block.get("completions") or [])
                                                 and "phases" not in block else "input")
            out.append(DataRow(event=raw["event"], data=raw["data"], direction=direction))
        return tuple(out)

    def _actions(self, block: dict, base: tuple, states: tuple, noun: str) -> tuple:
        out = []
        for i, raw in enumerate(block.get("actions") or []):
            for end in ("from", "to"):
                if raw[end] not in states:
                    raise self.fail(f"actions[{i + 1}].{end}: no {noun} '{raw[end]}'{did_you_mean(raw[end], states)}",
                                    base + ("actions", i, end))
            out.append(ActionRow(source=raw["from"], target=raw["to"], actions=raw["actions"],
                                 data=tuple(raw.get("data") or ())))
        return tuple(out)

    # ------------------------------------------------------------------ resources
    def _resource(self, index: int, raw: dict) -> Resource:
        base = ("resources", index)
        states = tuple(raw["states"])
        for j, state in enumerate(raw["initial"]):
            if state not in states:
                raise self.fail(f"initial: no state '{state}'{did_you_mean(state, states)}", base + ("initial", j))
        requests, completions = tuple(raw.get("requests") or ()), tuple(raw.get("completions") or ())
        both = set(requests) & set(completions)
        if both:
            raise self.fail(f"'{sorted(both)[0]}' is both a request and a completion", base + ("completions",))
        trees = self._condition_trees(raw.get("conditions"), base)
        events = set(requests) | set(completions)
        rows = self._rows(raw, base, states, "state", trees, timed=True)
        components = self._components(states, rows, raw["initial"], base)
        continuous = self._continuous(raw, base, states)
        return Resource(name=raw["name"], kind=raw["kind"], states=states, initial=tuple(raw["initial"]),
                        requests=requests, completions=completions, rows=rows,
                        data=self._data(raw, base, events | _row_events(rows)),
                        actions=self._actions(raw, base, states, "state"), conditions=dict(raw.get("conditions") or {}),
                        continuous=continuous, components=components, label=raw.get("label"),
                        where=self.position(base))

    def _components(self, states, rows, initial, base) -> tuple:
        parent = {s: s for s in states}

        def find(s):
            while parent[s] != s:
                parent[s] = parent[parent[s]]
                s = parent[s]
            return s

        for row in rows:
            parent[find(row.source)] = find(row.target)
        groups: dict[str, list] = {}
        for s in states:
            groups.setdefault(find(s), []).append(s)
        components = tuple(tuple(g) for g in groups.values())
        for component in components:
            starts = [s for s in initial if s in component]
            if len(starts) != 1:
                what = "no initial state" if not starts else f"{len(starts)} initial states ({', '.join(starts)})"
                raise self.fail(f"initial: the states {', '.join(component)} form one part of the resource and need "
                                f"exactly one initial state, not {what}", base + ("initial",))
        return components

    def _continuous(self, raw, base, states):
        spec = raw.get("continuous")
        if raw["kind"] != HYBRID:
            if spec is not None:
                raise self.fail("only a hybrid resource has a continuous state", base + ("continuous",), key=True)
            return None
        if spec is None:
            raise self.fail("a hybrid resource needs 'continuous' (variables, initial, modes)", base + ("kind",))
        n = len(spec["variables"])
        path = base + ("continuous",)
        if len(spec["initial"]) != n:
            raise self.fail(f"continuous.initial: {len(spec['initial'])} values for {n} variables", path + ("initial",))
        modes = []
        for i, mode in enumerate(spec["modes"]):
            mpath = path + ("modes", i)
            for j, state in enumerate(mode["states"]):
                if state not in states:
                    raise self.fail(f"mode '{mode['name']}': no state '{state}'{did_you_mean(state, states)}",
                                    mpath + ("states", j))
            A, B = mode["A"], mode["B"]
            if len(A) != n or any(len(r) != n for r in A):
                raise self.fail(f"mode '{mode['name']}': A must be {n}x{n}", mpath + ("A",))
            if len(B) != n or len({len(r) for r in B}) > 1:
                raise self.fail(f"mode '{mode['name']}': B must have {n} rows of one length", mpath + ("B",))
            modes.append(Mode(name=mode["name"], states=tuple(mode["states"]), A=tuple(map(tuple, A)),
                              B=tuple(map(tuple, B)), u=mode.get("u", 0)))
        return Continuous(variables=tuple(spec["variables"]), initial=tuple(spec["initial"]), modes=tuple(modes))

    # ------------------------------------------------------------------ tasks
    def _task(self, index: int, raw: dict, resources: dict, instances: dict) -> Task:
        base = ("tasks", index)
        phases = tuple(raw["phases"])
        if raw["initial"] not in phases:
            raise self.fail(f"initial: no phase '{raw['initial']}'{did_you_mean(raw['initial'], phases)}",
                            base + ("initial",))
        requests, completions = tuple(raw.get("requests") or ()), tuple(raw.get("completions") or ())
        both = set(requests) & set(completions)
        if both:
            raise self.fail(f"'{sorted(both)[0]}' is both a request and a completion", base + ("completions",))
        events = set(requests) | set(completions)
        trees = self._condition_trees(raw.get("conditions"), base)
        rows = self._rows(raw, base, phases, "phase", trees, timed=False)
        links = []
        for i, link in enumerate(raw.get("links") or []):
            path = base + ("links", i)
            event = link["event"]
            if event not in events:
                raise self.fail(f"links[{i + 1}].event: '{event}' is neither a request nor a completion of the task"
                                f"{did_you_mean(event, events)}", path + ("event",))
            if link["resource"] not in resources:
                raise self.fail(f"links[{i + 1}].resource: no resource '{link['resource']}'"
                                f"{did_you_mean(link['resource'], resources)}", path + ("resource",))
            resource = resources[link["resource"]]
            target = link.get("as", event)
            is_request = event in requests
            own = resource.requests if is_request else resource.completions
            if target not in own:
                kind = "request" if is_request else "completion"
                raise self.fail(f"links[{i + 1}]: '{resource.name}' has no {kind} event '{target}'"
                                f"{did_you_mean(target, own)} (name it with 'as')", path)
            role = link.get("role", USE)
            if role != USE and not is_request:
                raise self.fail(f"links[{i + 1}].role: a completion cannot {role} a resource", path + ("role",))
            count = link.get("count", 1)
            available = len(instances.get(resource.name, ()))
            if count > available:
                raise self.fail(f"links[{i + 1}].count: {count} instances of '{resource.name}' needed, "
                                f"{available} instantiated", path + ("count",))
            if any(other.event == event and other.resource == resource.name for other in links):
                raise self.fail(f"links[{i + 1}]: '{event}' is linked to '{resource.name}' twice", path)
            links.append(Link(event=event, resource=resource.name, count=count, role=role, resource_event=target,
                              where=self.position(path)))
        linked = {link.event for link in links}
        for event in sorted(events - linked):
            section = "requests" if event in requests else "completions"
            raise self.fail(f"{section}: '{event}' involves no resource (add it to 'links')",
                            base + (section, list(raw[section]).index(event)))
        task = Task(name=raw["name"], phases=phases, initial=raw["initial"], requests=requests,
                    completions=completions, rows=rows, links=tuple(links),
                    data=self._data(raw, base, events | _row_events(rows)),
                    actions=self._actions(raw, base, phases, "phase"), conditions=dict(raw.get("conditions") or {}),
                    label=raw.get("label"), where=self.position(base), priority=raw.get("priority", 0))
        try:
            holdings(task)
        except Pn2plcError as problem:
            raise problem.located(file=self.doc.file) from None
        return task


def _row_events(rows) -> set:
    return {e for row in rows for alt in row.alternatives for e in alt.events}

