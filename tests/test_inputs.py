"""Inputs act on the blade: an external force against the solver's own linear static solution, a root
torque against the angular-momentum balance, and the interpolated prescribed rotor speed."""

import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, co_simulate, at

FORCE = 1.0e3
LOAD_RADIUS = 29.12


def rust_static_tip(**args):
    """The Rust model's linear static tip displacement (fixed frame, m) under a point force, computed by
    the solver's `static_tip` example (K u = f with the same FE model, no time integration):
    `cargo run --profile fasttest --example static_tip -- key=value ...`, last stdout line `ux uy uz`.
    The test build's profile, whose examples `tests/run_all.sh` builds before pytest: in the release
    profile (thin LTO, one code-generation unit) the first call compiled the example inside pytest,
    20 s of the suite's 117 s."""
    cmd = ["cargo", "run", "--quiet", "--profile", "fasttest", "--example", "static_tip", "--"]
    cmd += [f"{k}={v}" for k, v in args.items()]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, f"{' '.join(cmd)} failed:\n{p.stderr[-2000:]}"
    return np.array([float(x) for x in p.stdout.strip().splitlines()[-1].split()])


def test_external_force_gives_the_linear_static_deflection(fmu_path):
    """F_ext.x1 = 1e3 N at load_radius on a clamped, non-rotating blade with 10 % stiffness-proportional
    damping at 4.65 rad/s (the first flap frequency): at t = 30 s the first mode has decayed by
    exp(-0.1 * 4.65 * 30) ~ 1e-6, so the tip sits at the static deflection within 0.1 %."""
    params = {"root_joint": 2, "scene_load": False, "damping_ratio": 0.1, "damping_omega": 4.65,
              "rotor_speed0": 0.0, "load_radius": LOAD_RADIUS}
    r = simulate_fmu(fmu_path, stop_time=30.0, output_interval=0.02,
                     start_values={**params, "F_ext.x1": FORCE}, output=["tip.x1", "tip.x2", "tip.x3"])
    deflection = r["tip.x1"][-1] - r["tip.x1"][0]
    expected = rust_static_tip(root_joint=2, load_radius=LOAD_RADIUS, fx=FORCE, fy=0.0, fz=0.0)
    assert expected[0] > 0
    assert abs(deflection - expected[0]) <= 1e-3 * abs(expected[0]), (deflection, expected)


def test_root_torque_balances_angular_momentum(fmu_path):
    """Hinge about x1, no scene load, no gravity: d(angular momentum)/dt = root_torque, so H(t) = T t."""
    torque = 1.0e5
    r = simulate_fmu(fmu_path, stop_time=5.0, output_interval=0.02,
                     start_values={"scene_load": False, "root_torque": torque},
                     output=["rotor.angular_momentum", "rotor.speed"])
    for t in (1.0, 2.5, 5.0):
        h = r["rotor.angular_momentum"][at(r, t)]
        assert abs(h - torque * t) <= 1e-4 * torque * t, (t, h, torque * t)
    assert r["rotor.speed"][-1] > 0


def test_prescribed_rotor_speed_is_interpolated_over_the_step(instance):
    """root_joint = 3: rotor_speed_in going from 0 to 1 rad/s over one 1 s step is a linear ramp, so the
    azimuth after it is 0.5 rad (a step change would give 1 rad); then 1 rad/s holds."""
    inst = instance()
    inst.initialize({"root_joint": 3, "scene_load": False})
    inst.set({"rotor_speed_in": 1.0})
    inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
    assert inst.get("rotor.azimuth") == pytest.approx(0.5, abs=1e-4)
    assert inst.get("rotor.speed") == pytest.approx(1.0, abs=1e-4)
    inst.fmu.doStep(currentCommunicationPoint=1.0, communicationStepSize=1.0)
    assert inst.get("rotor.azimuth") == pytest.approx(1.5, abs=1e-4)


def test_real_access_reads_and_sets_what_fmpy_does(instance):
    """`flexblade.fmi.RealAccess` (fmi2GetReal/fmi2SetReal through arrays allocated once, what the
    rotor and turbine masters use) against fmpy's own getReal and setReal: the same values both ways,
    a value the FMU refuses raises fmpy's FMICallException and leaves the input as it was, and with
    fmpy's call logger set the calls are logged as fmpy's own."""
    from fmpy.fmi1 import FMICallException
    from flexblade.fmi import RealAccess
    inst = instance()
    co_simulate(inst, [0.02] * 10, {"load_stations": "10, 20, 30"})
    outs = [inst.vars[n].valueReference for n in ("tip.x1", "root.F1", "station[2].x3", "station[3].dcm12", "rotor.speed")]
    reader = RealAccess(inst.fmu, outs)
    got = reader.get()
    assert list(got) == inst.fmu.getReal(outs)
    got[0] += 1.0  # a copy: the next read is not disturbed
    assert list(reader.get()) == inst.fmu.getReal(outs)
    ins = [inst.vars[n].valueReference for n in ("F_station[2].x1", "M_station[3].x2", "pitch")]
    writer = RealAccess(inst.fmu, ins)
    writer.set([125.0, -3.5, 0.01])
    assert inst.fmu.getReal(ins) == [125.0, -3.5, 0.01]
    with pytest.raises(FMICallException):
        writer.set([float("nan"), 0.0, 0.0])
    assert inst.fmu.getReal(ins) == [125.0, -3.5, 0.01]
    # With fmpy's call logger on the FMU, the calls go through fmpy and are logged.
    calls = []
    inst.fmu.fmiCallLogger = calls.append
    assert list(RealAccess(inst.fmu, outs).get()) == inst.fmu.getReal(outs)
    assert sum("fmi2GetReal" in c for c in calls) == 2, calls
