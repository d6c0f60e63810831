"""A simulated warehouse for `pn2plc simulate examples/warehouse/net.yaml --plant examples/warehouse/plant.py`.

The physical part of the Salerno prototype (layout.yaml): belts that carry
stock units (SUs) at the speed their FB sets, photocells at the start and end
of every belt (and at the divert point of a diverter), elevator cars that move
one level every LEVEL_S seconds, and around them:

- the infeed: after each ADMIT pulse of the program, an SU with a random
  weight and form factor arrives at the input point A1, where the RFID reader
  presents its data;
- the management system (MS): it gives A1 the free storage locations as
  candidates (at most 8), and after a random dwell time takes a stored SU away;
- failures: now and then a node without an SU goes out of order for a while;
- the energy cost: it follows a daily curve, compressed to DAY_S seconds.

Physics: an SU moves on a belt whose motor runs; at the end of the belt (at
the divert point when the diverter is set) it crosses to the exit the node's
transfer is set to (its ``OUTLET`` output: belt direction, divert or transfer
unit), when that node's belt runs and, for an elevator, its car is level with
it; otherwise it waits there. Physical rules, counted per scan:
``collision`` - two SUs on one belt; ``overspeed`` - a belt carries an SU
faster than the SU stands (``su_limit``: by form factor 1.0, 0.6, 0.35 m/s,
less for SUs over 20 kg; what the SU's data sheet says, which the FBs only
know from the RFID tag). What the FBs computed (paths, routes) is read
for the summary only, never to move an SU.
"""

from __future__ import annotations

import math
import random
from pathlib import Path

from pn2plc.sim.warehouse_layout import load_layout

LAYOUT = load_layout(Path(__file__).resolve().parent / "layout.yaml")
RULES = ("collision", "overspeed")
ZONE_CM = 15.0  # photocell reach
LEVEL_S = 2.0  # elevator travel time per level
DAY_S = 600.0


def su_limit(su) -> float:
    """The highest belt speed an SU stands (m/s), by its form factor and weight."""
    v = {1: 1.0, 2: 0.6}.get(su.form, 0.35)
    return v * 20.0 / su.weight if su.weight > 20.0 else v


class SU:
    __slots__ = ("id", "weight", "form", "node", "pos", "dest", "stored_at", "leave_at", "route_len", "since")

    def __init__(self, number, weight, form, node, pos, since):
        self.id, self.weight, self.form, self.node, self.pos = number, weight, form, node, pos
        self.since = since  # when it came onto its node
        self.dest = None
        self.stored_at = None
        self.leave_at = None
        self.route_len = None


class WarehousePlant:
    def __init__(self, *, dt_ms: int = 10, seed: int = 1, thesis: bool = False, arrival_s=(3.0, 12.0),
                 dwell_s=(60.0, 200.0), failure_every_s: float = 45.0, failure_s=(10.0, 40.0)):
        self.layout = LAYOUT
        self.dt_s = dt_ms / 1000.0
        self.rng = random.Random(seed)
        self.thesis = thesis
        self.arrival_s, self.dwell_s = arrival_s, dwell_s
        self.failure_every_s, self.failure_s = failure_every_s, failure_s
        self.nodes = {n.name: n for n in LAYOUT.nodes}
        self.by_id = {n.id: n.name for n in LAYOUT.nodes}
        self.exits = {n.name: LAYOUT.downstream(n.name) for n in LAYOUT.nodes}  # TO_1, TO_2, ...
        scenario = LAYOUT.scenarios["thesis"]
        self.out_of_order = {name: math.inf for name in scenario["out_of_order"]} if thesis else {}
        self.car = {n.name: float(scenario["elevators"].get(n.name, n.level) if thesis else n.level)
                    for n in LAYOUT.nodes if n.type == "elevator"}
        self.first_candidates = list(scenario["candidates"]) if thesis else None
        self.time_s = 0.0
        self.sus: list[SU] = []
        self.next_id = 1
        self.arrival_at = None
        self.next_failure = failure_every_s
        self.violations = {rule: 0 for rule in RULES}
        self.energy_kwh = 0.0
        self.energy_eur = 0.0
        self.searches = 0
        self.first_search = None
        self.path_lengths = []
        self.missions_completed = 0
        self.retrieved = 0
        self.actuators = {}
        self.stays = []  # (SU, node, from s, to s), for the picture
        self.outages = [(name, 0.0, math.inf) for name in self.out_of_order]
        self.costs = []  # (s, EUR/kWh) once a second

    # ------------------------------------------------------------------ the day
    def energy_cost(self, t=None) -> float:
        t = self.time_s if t is None else t
        return round(0.2 - 0.1 * math.cos(2.0 * math.pi * t / DAY_S), 6)  # 0.1 at night, 0.3 at noon

    def running(self, name) -> bool:
        return self.out_of_order.get(name, -1.0) <= self.time_s

    def car_level(self, name) -> int:
        level = self.car[name]
        return int(round(level)) if abs(level - round(level)) < 1e-6 else 0

    def level_of(self, name) -> int:
        return self.car_level(name) if name in self.car else self.nodes[name].level

    def on(self, name) -> list:
        return [su for su in self.sus if su.node == name]

    # ------------------------------------------------------------------ runtime hooks
    def read(self, rt):
        """Before a scan: photocells, RFID, states, energy cost, car positions, candidates."""
        cost = self.energy_cost()
        for name, node in self.nodes.items():
            sus = self.on(name)
            rt.write(f"{name}.PC_START", any(su.pos <= ZONE_CM for su in sus))
            rt.write(f"{name}.PC_END", any(su.pos >= node.length - ZONE_CM for su in sus))
            if node.type == "diverter":
                rt.write(f"{name}.PC_DIVERT", any(node.divert_at - ZONE_CM <= su.pos <= node.divert_at + 1e-9
                                                  for su in sus))
            if node.type == "elevator":
                rt.write(f"{name}.CAR_LEVEL", self.car_level(name))
            rt.write(f"{name}.RUNNING", self.running(name))
            rt.write(f"{name}.ENERGY_COST", cost)
        entry = self.on("A1")
        su = entry[0] if entry else None
        rt.write("A1.RFID_ID", su.id if su else 0)
        rt.write("A1.RFID_WEIGHT", su.weight if su else 0.0)
        rt.write("A1.RFID_FORM", su.form if su else 0)
        candidates = self._candidates()
        for k in range(1, 9):
            rt.write(f"A1.CAND_{k}", self.nodes[candidates[k - 1]].id if k <= len(candidates) else 0)

    def _candidates(self) -> list:
        if self.first_candidates is not None and self.searches == 0:
            return self.first_candidates
        taken = {su.dest for su in self.sus} | {su.node for su in self.sus}
        free = [n.name for n in self.layout.nodes if n.type == "storage" and n.name not in taken]
        return free[:8]

    def write(self, rt):
        """After a scan: actuators, what the program decided, one time step of physics, the rules."""
        act = {}
        for name, node in self.nodes.items():
            act[name] = {"MOTOR": bool(rt.read(f"{name}.MOTOR")), "SPEED": float(rt.read(f"{name}.SPEED")),
                         "OUTLET": int(rt.read(f"{name}.OUTLET"))}
            if node.type == "diverter":
                act[name]["DIVERT"] = bool(rt.read(f"{name}.DIVERT"))
            if node.type == "elevator":
                act[name]["UP"] = bool(rt.read(f"{name}.LIFT_UP"))
                act[name]["DOWN"] = bool(rt.read(f"{name}.LIFT_DOWN"))
        self.actuators = act
        if rt.read("ADMIT") and self.arrival_at is None:
            self.arrival_at = self.time_s + self.rng.uniform(*self.arrival_s)
        searches = int(rt.read("A1.SEARCHES"))
        if searches > self.searches:
            self._search_done(rt)
            self.searches = searches
        self.step(rt)

    def _search_done(self, rt):
        target = int(rt.read("A1.BEST_TARGET"))
        hops = int(rt.read("A1.BEST_HOPS"))
        nodes = [self.by_id[int(rt.read(f"A1.BEST[{k}]"))] for k in range(1, hops + 1)]
        length = int(rt.read("A1.BEST_LEN"))
        if self.first_search is None:
            self.first_search = {"paths": int(rt.read("A1.PATHS")), "complete": bool(rt.read("A1.COMPLETE")),
                                 "messages": int(rt.read("A1.SEARCH_MESSAGES")),
                                 "scans": int(rt.read("A1.SEARCH_SCANS")), "ties": int(rt.read("A1.BEST_TIES")),
                                 "shortest": {"location": self.by_id.get(target), "nodes": nodes,
                                              "length_cm": length}}
        if target:
            self.path_lengths.append(length)
            for su in self.on("A1"):
                su.dest, su.route_len = self.by_id[target], length

    # ------------------------------------------------------------------ physics
    def step(self, rt):
        dt = self.dt_s
        act = self.actuators
        for name in self.car:
            if act[name]["UP"]:
                self.car[name] = min(4.0, self.car[name] + dt / LEVEL_S)
            elif act[name]["DOWN"]:
                self.car[name] = max(1.0, self.car[name] - dt / LEVEL_S)
            if abs(self.car[name] - round(self.car[name])) < dt / LEVEL_S / 2:
                self.car[name] = float(round(self.car[name]))
        for su in list(self.sus):
            self._move(su, dt)
        for name in self.nodes:
            sus = self.on(name)
            if len(sus) > 1:
                self._violate("collision")
            if act[name]["MOTOR"] and any(act[name]["SPEED"] > su_limit(su) * (1 + 1e-6) for su in sus):
                self._violate("overspeed")
        self._energy(dt)
        if not self.costs or self.time_s >= self.costs[-1][0] + 1.0 - 1e-9:
            self.costs.append((round(self.time_s, 3), self.energy_cost()))
        self._infeed()
        self._retrieve(rt)
        self._failures()
        self.time_s += dt

    def _move(self, su, dt):
        node = self.nodes[su.node]
        a = self.actuators[su.node]
        if not a["MOTOR"] or (node.type == "elevator" and self.car_level(su.node) == 0):
            return
        exit_at = node.divert_at if node.type == "diverter" and a["DIVERT"] else node.length
        pos = su.pos + a["SPEED"] * 100.0 * dt
        if pos < exit_at:
            su.pos = pos
            return
        receiver = self._receiver(su.node, a["OUTLET"])
        if receiver is None:
            su.pos = float(exit_at)  # it waits at the exit, the belt slips under it
            return
        self.stays.append((su.id, su.node, su.since, self.time_s))
        su.node, su.pos, su.since = receiver, max(0.0, pos - exit_at), self.time_s
        if self.nodes[receiver].type == "storage" and receiver == su.dest:
            su.stored_at = self.time_s

    def _receiver(self, name, exit_number):
        """The node the SU crosses to: the exit the transfer is set to, if its belt runs and is level with it."""
        exits = self.exits[name]
        if not 1 <= exit_number <= len(exits) or exits[exit_number - 1] is None:
            return None
        taker = exits[exit_number - 1]
        if not self.actuators[taker]["MOTOR"]:
            return None
        level = self.level_of(name)
        if taker in self.car and self.car_level(taker) != level:
            return None
        if name in self.car and self.nodes[taker].level != level:
            return None
        return taker

    def _energy(self, dt):
        cost = self.energy_cost()
        watts = 0.0
        for name, a in self.actuators.items():
            if a["MOTOR"]:
                load = sum(su.weight for su in self.on(name))
                watts += 40.0 + 120.0 * a["SPEED"] * (1.0 + load / 20.0)
            if a.get("UP") or a.get("DOWN"):
                watts += 400.0
        kwh = watts * dt / 3.6e6
        self.energy_kwh += kwh
        self.energy_eur += kwh * cost

    def _infeed(self):
        if self.arrival_at is not None and self.time_s >= self.arrival_at and not self.on("A1"):
            weight = round(self.rng.uniform(2.0, 60.0), 1)
            form = self.rng.choice((1, 1, 2, 3))
            self.sus.append(SU(self.next_id, weight, form, "A1", self.nodes["A1"].length - 1.0, self.time_s))
            self.next_id += 1
            self.arrival_at = None

    def _retrieve(self, rt):
        for su in list(self.sus):
            if su.stored_at is not None and su.leave_at is None and su.pos >= self.nodes[su.node].length - ZONE_CM:
                su.leave_at = self.time_s + self.rng.uniform(*self.dwell_s)
                self.missions_completed += 1
            if su.leave_at is not None and self.time_s >= su.leave_at:
                self.stays.append((su.id, su.node, su.since, self.time_s))
                self.sus.remove(su)
                self.retrieved += 1

    def _failures(self):
        if self.time_s < self.next_failure:
            return
        self.next_failure = self.time_s + self.rng.expovariate(1.0 / self.failure_every_s)
        idle = [n.name for n in self.layout.nodes if n.type != "input" and not self.on(n.name)
                and self.running(n.name) and n.name not in {su.dest for su in self.sus}]
        if idle:
            name = self.rng.choice(idle)
            self.out_of_order[name] = self.time_s + self.rng.uniform(*self.failure_s)
            self.outages.append((name, self.time_s, self.out_of_order[name]))

    def _violate(self, rule):
        self.violations[rule] += 1

    # ------------------------------------------------------------------ observation
    def sample(self) -> dict:
        """Values for the timeline picture: the energy cost and the SUs on each zone."""
        out = {"energy_cost.level": self.energy_cost() / 0.3}
        for zone in ("A", "B", "C"):
            out[f"zone {zone} SUs.level"] = sum(1 for su in self.sus if self.nodes[su.node].zone == zone) / 4.0
        return out

    def summary(self) -> dict:
        first = self.first_search or {}
        return {
            "paths": first.get("paths"),
            "shortest": first.get("shortest"),
            "first_search": {k: first[k] for k in ("complete", "messages", "scans", "ties") if k in first},
            "searches": self.searches,
            "missions_started": len(self.path_lengths),
            "missions_completed": self.missions_completed,
            "retrieved": self.retrieved,
            "path_lengths_cm": list(self.path_lengths),
            "collisions": self.violations["collision"],
            "overspeed_scans": self.violations["overspeed"],
            "energy_kwh": round(self.energy_kwh, 6),
            "energy_cost_eur": round(self.energy_eur, 6),
        }


    def write_svg(self, path) -> None:
        """The timeline picture: every SU's stays on the nodes, the outages, the energy cost."""
        from pn2plc.sim.warehouse_timeline import write_svg

        now = self.time_s
        stays = self.stays + [(su.id, su.node, su.since, now) for su in self.sus]
        outages = [(name, start, min(stop, now)) for name, start, stop in self.outages]
        write_svg(self.layout, sorted(stays), sorted(outages), self.costs, now, path,
                  title=f"{self.layout.name} warehouse: stock units on the nodes, {self.missions_completed} stored")


def create_plant(**options) -> WarehousePlant:
    """Entry point used by ``pn2plc simulate --plant``: options come from the scenario."""
    return WarehousePlant(**options)


def scenario(name: str):
    """The warehouse's scenarios for ``--scenario``: ``thesis`` (section 6.2.3) and ``nominal``
    (the silo cell's fault scenarios do not apply to this plant)."""
    from pn2plc.errors import Pn2plcError
    from pn2plc.sim.faults import Scenario

    if name == "thesis":
        return Scenario("thesis", plant_options={"thesis": True},
                        notes={"out_of_order": "B4, B5", "elevators": "AL 1, BL 2, CL 4",
                               "candidates": "B4, B5, B6, B10, B11"})
    if name == "nominal":
        return Scenario("nominal")
    raise Pn2plcError(f"unknown scenario {name!r} for the warehouse plant; known: thesis, nominal",
                      file=__file__)
