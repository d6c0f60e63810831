"""Speed setting of the warehouse nodes: from the energy cost, never above what the SU on the node allows.

The limits are the ones library/warehouse/WH_NODE.yaml documents, written again
here: by form factor 1.0, 0.6, 0.35 m/s (unknown classes count as fragile), times
20 kg / weight above 20 kg; the energy speed V_NOM at or below COST_LOW, V_ECO at
or above COST_HIGH, linear in between.
"""

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.warehouse import bench

from pn2plc.sim.warehouse_layout import Layout, Node

LAYOUT = Layout("speed", 50, (Node("N1", 1, "input", "Z", 1, 100), Node("N2", 2, "conveyor", "Z", 1, 100)),
                (("N1", "N2"),), {})
INSTANCES = {"N1": "WH_INPUT", "N2": "WH_CONVEYOR"}
V_NOM, V_ECO, COST_LOW, COST_HIGH = 0.5, 0.2, 0.10, 0.30  # WH_NODE's defaults


def su_limit(weight, form):
    v = {1: 1.0, 2: 0.6}.get(form, 0.35)
    return v * 20.0 / weight if weight > 20.0 else v


def energy_speed(cost):
    if cost <= COST_LOW:
        return V_NOM
    if cost >= COST_HIGH:
        return V_ECO
    return V_NOM + (V_ECO - V_NOM) * (cost - COST_LOW) / (COST_HIGH - COST_LOW)


@settings(max_examples=60, deadline=None)
@given(weight=st.floats(0.5, 200.0), form=st.integers(0, 4), costs=st.lists(st.floats(0.0, 0.6), min_size=1,
                                                                                 max_size=4))
def test_speed_follows_energy_cost_and_never_exceeds_the_su_limit(weight, form, costs):
    rt = bench.runtime(INSTANCES)
    bench.configure(rt, LAYOUT, {"N1": "N1", "N2": "N2"})
    rt.write("N1.RFID_ID", 42)
    rt.write("N1.RFID_WEIGHT", weight)
    rt.write("N1.RFID_FORM", form)
    rt.write("N1.PC_START", True)
    rt.write("N1.PC_END", True)  # the SU stands in front of the RFID reader
    for cost in costs:
        for inst in ("N1", "N2"):
            rt.write(f"{inst}.ENERGY_COST", cost)
        rt.scan()
        assert rt.read("N1.OCCUPIED") and rt.read("N1.SU_ID") == 42
        speed = rt.read("N1.SPEED")
        assert speed <= su_limit(weight, form) * (1 + 1e-6)  # REAL is 32-bit
        assert abs(speed - min(energy_speed(cost), su_limit(weight, form))) <= 1e-5
        assert abs(rt.read("N1.ACCEL") - 0.5 * speed / V_NOM) <= 1e-5
        # an empty node runs at the energy speed alone
        assert abs(rt.read("N2.SPEED") - energy_speed(cost)) <= 1e-5


def test_cheaper_energy_never_slows_a_node_down():
    rt = bench.runtime(INSTANCES)
    bench.configure(rt, LAYOUT, {"N1": "N1", "N2": "N2"})
    speeds = []
    for cost in (0.5, 0.3, 0.25, 0.2, 0.15, 0.1, 0.0):
        rt.write("N2.ENERGY_COST", cost)
        rt.scan()
        speeds.append(rt.read("N2.SPEED"))
    assert speeds == sorted(speeds) and speeds[0] < speeds[-1]
