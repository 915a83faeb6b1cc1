"""The aeroelastic coupling interface (issue 19) through fmpy: the new variables in the model
description, the station motion against the FMU's own tip outputs, zeros at unused stations, station
moments refused when not finite or unused, and a serialized state under follower loads continuing bit
for bit. The physics is checked in tests/solver/coupling.rs."""

import math

import numpy as np
import pytest

from conftest import FMICallException, Log

AXES = ["x1", "x2", "x3"]
STATION_OUTPUTS = ([(f"x{c}", "m") for c in (1, 2, 3)] + [(f"v{c}", "m/s") for c in (1, 2, 3)]
                   + [(f"dcm{r}{c}", None) for r in (1, 2, 3) for c in (1, 2, 3)]
                   + [(f"omega{c}", "rad/s") for c in (1, 2, 3)])


def test_every_coupling_variable_is_declared_with_unit_and_description(md):
    table = {v.name: v for v in md.modelVariables}
    for i in range(1, 33):
        for suffix, unit in STATION_OUTPUTS:
            v = table[f"station[{i}].{suffix}"]
            assert (v.causality, v.type, v.unit) == ("output", "Real", unit), v.name
            assert v.description, v.name
        for what, unit in [("F_station", "N"), ("M_station", "N.m")]:
            for a in AXES:
                v = table[f"{what}[{i}].{a}"]
                assert (v.causality, v.type, v.unit) == ("input", "Real", unit), v.name
                assert v.description and float(v.start) == 0.0, v.name
    frame, precone = table["station_load_frame"], table["precone"]
    assert (frame.causality, frame.type, int(frame.start), frame.min, frame.max) == ("parameter", "Integer", 0, "0", "1")
    assert (precone.causality, precone.type, precone.unit, float(precone.start)) == ("parameter", "Real", "rad", 0.0)
    assert (float(precone.min), float(precone.max)) == (-0.35, 0.35)
    assert not any(n.startswith(("station[33]", "F_station[33]", "M_station[33]")) for n in table), "no station beyond 32"


def station(inst, i, what):
    return np.array(inst.get_reals([f"station[{i}].{w}" for w in what]))


def test_station_motion_agrees_with_the_tip_outputs_and_unused_stations_are_zero(instance):
    """Section 5 with stations at 20 m and at the tip: after 12 s the tip station's position is the
    FMU's tip.x (1e-9 m; two computations of one point), its orientation orthonormal (1e-12), and
    stations 3-32 read zero."""
    inst = instance()
    inst.initialize({"load_stations": "20, 44.8"})
    t = 0.0
    for _ in range(600):
        inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
        t += 0.02
    tip = np.array(inst.get_reals(["tip.x1", "tip.x2", "tip.x3"]))
    assert np.max(np.abs(station(inst, 2, ["x1", "x2", "x3"]) - tip)) < 1e-9
    dcm = station(inst, 2, [f"dcm{r}{c}" for r in (1, 2, 3) for c in (1, 2, 3)]).reshape(3, 3)
    assert np.max(np.abs(dcm @ dcm.T - np.eye(3))) < 1e-12
    # The blade spins about x1 at rotor.speed: the stations' angular velocity is mostly that.
    w = station(inst, 1, ["omega1", "omega2", "omega3"])
    assert abs(w[0] - inst.get("rotor.speed")) < 0.05 * abs(w[0])
    names = [f"station[{i}].{s}" for i in range(3, 33) for s, _ in STATION_OUTPUTS]
    assert not any(inst.get_reals(names))


@pytest.mark.parametrize("name, value, why", [
    ("M_station[1].x3", float("nan"), "not a finite number"),
    ("M_station[2].x1", float("inf"), "not a finite number"),
])
def test_non_finite_station_moment_is_refused(instance, name, value, why):
    log = Log()
    inst = instance(log)
    inst.initialize({"load_stations": "20, 44.8"})
    with pytest.raises(FMICallException):
        inst.set({name: value})
    log.assert_error_mentions(f"'{name}'", why)
    assert inst.get(name) == 0.0


def test_moment_at_an_unused_station_is_refused_and_the_state_kept(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({"load_stations": "20, 44.8"})
    inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    before = inst.get_reals(["tip.x1", "root.F1"])
    inst.set({"M_station[3].x2": 10.0})
    with pytest.raises(FMICallException):
        inst.fmu.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)
    log.assert_error_mentions("M_station[3].x2", "load_stations gives 2")
    assert inst.get_reals(["tip.x1", "root.F1"]) == before


FOLLOWER = {"load_stations": "22.4, 44.8", "station_load_frame": 1, "precone": -0.0436, "P1": 1.2e5}
LOADS = {"F_station[1].x1": 2000.0, "F_station[2].x2": -500.0, "M_station[1].x3": 3000.0,
         "M_station[2].x1": -800.0}
RECORDED = ["tip.x1", "tip.x2", "root.F1", "root.M2", "rotor.speed", "work.external"] + [
    f"station[2].{s}" for s, _ in STATION_OUTPUTS]


def test_serialized_state_under_follower_loads_continues_bit_for_bit(instance):
    a = instance()
    a.initialize(FOLLOWER)
    a.set(LOADS)
    t = 0.0
    for _ in range(50):
        a.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
        t += 0.02
    blob = a.fmu.serializeFMUState(a.fmu.getFMUState())
    b = instance()
    b.fmu.setFMUState(b.fmu.deserializeFMUState(blob))
    assert b.get("station_load_frame") == 1 and b.get("precone") == -0.0436
    assert b.get("M_station[1].x3") == 3000.0
    rows = {0: [], 1: []}
    for k, inst in enumerate([a, b]):
        tk = t
        for _ in range(25):
            inst.fmu.doStep(currentCommunicationPoint=tk, communicationStepSize=0.02)
            tk += 0.02
            rows[k].append(inst.get_reals(RECORDED))
    assert np.array_equal(np.array(rows[0]), np.array(rows[1]))
    assert all(math.isfinite(v) for v in rows[0][-1])
