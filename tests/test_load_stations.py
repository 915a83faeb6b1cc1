"""Loads from an aerodynamic code: point forces F_station[i] at the load_stations radii, against the Rust
model's linear static solution (superposed single-force static_tip results), and bad load_stations."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import FMICallException, Log
from test_inputs import rust_static_tip

LENGTH = 44.8  # the paper blade
RADII = [0.3 * LENGTH, 0.5 * LENGTH, 0.8 * LENGTH, LENGTH]
# Small flapwise forces, so that the linear reference holds (flap and edge bending couple geometrically
# at large deflection); the blade is far stiffer edgewise, hence the larger x2 forces.
FORCES = [[40.0, -3000.0, 0.0], [-20.0, 5000.0, 100.0], [60.0, 0.0, -200.0], [30.0, 2000.0, 0.0]]
CLAMPED = {"root_joint": 2, "scene_load": False, "damping_ratio": 0.1, "damping_omega": 4.65, "reduction": 0}


def test_station_forces_give_the_superposed_static_deflection(fmu_path):
    """Clamped, non-rotating, 10 % damping at the first flap frequency: at t = 30 s the tip sits at the
    sum of the linear static deflections of the station forces applied one at a time (within 0.1 % per
    component, flapwise and edgewise)."""
    start = {**CLAMPED, "load_stations": ", ".join(f"{r:g}" for r in RADII)}
    for i, f in enumerate(FORCES):
        for c in range(3):
            start[f"F_station[{i + 1}].x{c + 1}"] = f[c]
    r = simulate_fmu(fmu_path, stop_time=30.0, output_interval=0.1, start_values=start,
                     output=["tip.x1", "tip.x2"])
    deflection = np.array([r["tip.x1"][-1] - r["tip.x1"][0], r["tip.x2"][-1] - r["tip.x2"][0]])
    expected = sum(rust_static_tip(root_joint=2, load_radius=rad, fx=f[0], fy=f[1], fz=f[2])
                   for rad, f in zip(RADII, FORCES))[:2]
    assert np.all(np.abs(expected) > 1e-5), expected
    assert np.all(np.abs(deflection - expected) <= 1e-3 * np.abs(expected)), (deflection, expected)


@pytest.mark.parametrize("text, why", [
    ("10, 50", "off the blade"),
    ("10 5", "strictly increasing"),
    (" ".join(str(i) for i in range(1, 34)), "at most 32"),
    ("10, ten", "not a number"),
])
def test_bad_load_stations_are_rejected(fmu_path, text, why):
    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.02, logger=log,
                     start_values={"load_stations": text})
    log.assert_error_mentions("load_stations", why)


def test_force_at_an_unused_station_is_an_error(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({"load_stations": "10 20", "scene_load": False})
    inst.set({"F_station[3].x2": 1.0})
    with pytest.raises(FMICallException):
        inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    log.assert_error_mentions("F_station[3].x2", "2 station")


def test_pitch_a_quarter_turn_exchanges_flap_and_edge(fmu_path):
    """pitch = pi/2 set before the first step: F_ext along x1 acts on the blade's -x2 (edgewise) axis,
    so the tip deflection is the unpitched Rust static solution under -F along x2, turned by pi/2 about
    x3 (within 0.1 % of its size)."""
    force = 1.0e3
    r = simulate_fmu(fmu_path, stop_time=30.0, output_interval=0.1,
                     start_values={**CLAMPED, "F_ext.x1": force, "pitch": np.pi / 2},
                     output=["tip.x1", "tip.x2"])
    d = np.array([r["tip.x1"][-1] - r["tip.x1"][0], r["tip.x2"][-1] - r["tip.x2"][0]])
    u = rust_static_tip(root_joint=2, load_radius=29.12, fx=0.0, fy=-force, fz=0.0)
    expected = np.array([-u[1], u[0]])
    assert expected[0] > 0
    assert np.all(np.abs(d - expected) <= 1e-3 * expected[0]), (d, expected)
