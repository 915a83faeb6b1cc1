"""Prescribed hub motion through the FMU (inputs hub.x1..3 and hub.theta1..3) against the Rust model's
linear static solution (the `static_tip` example, K u = f, no time integration), bad hub inputs, and
the hub pose in the FMU state."""

import numpy as np
import pytest

from conftest import FMICallException, Log
from test_inputs import rust_static_tip

FORCE = 1.0e3
CLAMPED = {"root_joint": 2, "scene_load": False, "damping_ratio": 0.1, "damping_omega": 4.65, "reduction": 0}
TIP = ["tip.x1", "tip.x2", "tip.x3"]


def rodrigues(theta):
    t = np.linalg.norm(theta)
    n = theta / t
    k = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.cos(t) * np.eye(3) + (1 - np.cos(t)) * np.outer(n, n) + np.sin(t) * k


def hub_inputs(x=(0, 0, 0), theta=(0, 0, 0)):
    return {**{f"hub.x{c + 1}": x[c] for c in range(3)}, **{f"hub.theta{c + 1}": theta[c] for c in range(3)}}


def test_a_moved_hub_carries_the_static_deflection(instance):
    """hub.x moved to d over 10 s (a half cosine, so that it starts and stops without a jump in
    velocity) in 0.1 s communication steps (interpolated inside each), then held:
    the damped, clamped blade under F along x1 settles at t = 30 s on d plus the fixed hub's linear
    static deflection (within 0.1 % of it)."""
    d = np.array([1.5, -2.0, 0.7])
    inst = instance()
    inst.initialize({**CLAMPED, "F_ext.x1": FORCE})
    tip0 = np.array(inst.get_reals(TIP))
    t = 0.0
    for k in range(300):
        inst.set(hub_inputs(x=d * 0.5 * (1 - np.cos(np.pi * min(1.0, (k + 1) / 100)))))
        inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.1)
        t = (k + 1) * 0.1
    deflection = np.array(inst.get_reals(TIP)) - tip0 - d
    u = rust_static_tip(root_joint=2, load_radius=29.12, fx=FORCE, fy=0.0, fz=0.0)
    print(f"moved hub: deflection {deflection} m against the static {u} m")
    assert u[0] > 0
    assert np.all(np.abs(deflection - u) <= 1e-3 * u[0]), (deflection, u)


def test_a_turned_hub_turns_the_static_deflection(instance):
    """hub.theta set before the first step (the initial hub pose) and F_ext = R_hub (F, 0, 0): in the
    hub's axes the settled deflection is the unturned blade's linear static one under (F, 0, 0)."""
    theta = np.array([0.2, -0.4, 0.3])
    rh = rodrigues(theta)
    f = rh @ np.array([FORCE, 0.0, 0.0])
    inst = instance()
    inst.initialize({**CLAMPED, **hub_inputs(theta=theta), **{f"F_ext.x{c + 1}": f[c] for c in range(3)}})
    tip0 = np.array(inst.get_reals(TIP))
    # The blade starts along the turned hub's x3.
    assert np.allclose(tip0, rh @ np.array([0.0, 0.0, 44.8]), atol=1e-9)
    inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=30.0)
    deflection = rh.T @ (np.array(inst.get_reals(TIP)) - tip0)
    u = rust_static_tip(root_joint=2, load_radius=29.12, fx=FORCE, fy=0.0, fz=0.0)
    print(f"turned hub: deflection in the hub's axes {deflection} m against the static {u} m")
    assert np.all(np.abs(deflection - u) <= 1e-3 * u[0]), (deflection, u)


@pytest.mark.parametrize("name", [f"hub.x{c}" for c in (1, 2, 3)] + [f"hub.theta{c}" for c in (1, 2, 3)])
@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_non_finite_hub_input_is_refused(instance, name, bad):
    log = Log()
    inst = instance(log)
    inst.initialize({})
    with pytest.raises(FMICallException):
        inst.set({name: bad})
    log.assert_error_mentions(f"'{name}'", "not a finite number")
    assert inst.get(name) == 0.0
    inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)


def test_a_turned_hub_with_hub_inertia_is_an_error(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({"hub_inertia": 1e6})
    inst.set({"hub.theta2": 0.1})
    with pytest.raises(FMICallException):
        inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
    log.assert_error_mentions("hub.theta2", "hub_inertia")


def test_the_hub_pose_is_part_of_the_fmu_state(md, unzipdir, instance):
    """A serialized state taken while the hub moves continues bit for bit in a fresh instance."""
    def inputs(k):
        t = 0.02 * k
        return hub_inputs(x=(0.1 * t * t, -0.05 * t, 0.02 * t * t), theta=(0.01 * t, 0.02 * t * t, -0.01 * t))

    names = TIP + ["root.F1", "root.F2", "root.M1", "rotor.speed", "rotor.azimuth", "tip.flap"]
    a = instance()
    a.initialize({"gravity.x3": -9.81})
    for k in range(25):
        a.set(inputs(k + 1))
        a.fmu.doStep(currentCommunicationPoint=0.02 * k, communicationStepSize=0.02)
    blob = a.fmu.serializeFMUState(a.fmu.getFMUState())

    def cont(inst):
        rows = []
        for k in range(25, 50):
            inst.set(inputs(k + 1))
            inst.fmu.doStep(currentCommunicationPoint=0.02 * k, communicationStepSize=0.02)
            rows.append(inst.get_reals(names))
        return np.array(rows)

    first = cont(a)
    b = instance()
    b.fmu.setFMUState(b.fmu.deserializeFMUState(blob))
    second = cont(b)
    assert np.any(first[:, 0] != first[0, 0])
    assert np.array_equal(first, second)
