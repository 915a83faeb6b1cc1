"""`steady_start`: a blade started at speed from its steady state, not undeformed. The Section 5 blade
coned by 0.1 rad at 1.6 rad/s on a prescribed speed (root joint 3) without numerical damping: from its
steady state its tip stays where it starts; started undeformed it rings about the same place, which a
damped run reaches as it settles (an independent computation of the steady state)."""

import numpy as np
import pytest

from conftest import FMICallException, Log

SPIN = {"root_joint": 3, "rotor_speed0": 1.6, "rotor_speed_in": 1.6, "scene_load": False, "precone": -0.1}
TIP = ["tip.x1", "tip.x2", "tip.x3", "root.M_flap", "root.M_edge"]


def run(instance, params, t_end, h=0.02):
    inst = instance()
    inst.initialize({**SPIN, **params})
    rows = []
    for k in range(int(round(t_end / h))):
        inst.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        x1, x2, x3, m_flap, m_edge = inst.get_reals(TIP)
        # Along the shaft, radial, and the root's bending moments in the root frame: steady quantities
        # of a spinning blade.
        rows.append([x1, np.hypot(x2, x3), m_flap, m_edge])
    return np.array(rows)


def test_a_steady_start_stays_where_a_damped_run_settles(instance):
    steady = run(instance, {"steady_start": True, "alpha": 0.0}, 5.0)
    jolted = run(instance, {"alpha": 0.0}, 5.0)
    settled = run(instance, {"damping_ratio": 0.3}, 40.0)[-1]
    # The coned blade's flapwise deflection under its centrifugal load is what the two differ by.
    deflection = abs(steady[0, 0] - jolted[0, 0])
    assert deflection > 0.05, f"the coned blade should deflect under its centrifugal load ({deflection:.3e} m)"
    # The steady state against the damped run's end: the tip within 1e-3 of the deflection, the
    # root's flap moment within 1e-3 of its size (the edge moment is zero at a steady speed).
    assert np.abs(steady[0, :2] - settled[:2]).max() < 1e-3 * deflection, (steady[0], settled)
    assert abs(steady[0, 2] - settled[2]) < 1e-3 * abs(settled[2]), (steady[0], settled)
    # Held: undamped, the steady start moves by less than 1e-6 of the deflection over 5 s (in the
    # rotor plane, x1 along the shaft); the undeformed start rings by the deflection's order.
    still = np.abs(steady[:, 0] - steady[0, 0]).max()
    ringing = np.abs(jolted[:, 0] - jolted[0, 0]).max()
    assert still < 1e-6 * deflection and ringing > 0.5 * deflection, (still, ringing, deflection)


def test_a_hinged_steady_start_is_refused(instance):
    log = Log()
    inst = instance(log)
    with pytest.raises(FMICallException):
        inst.initialize({"steady_start": True})
    log.assert_error_mentions("steady_start", "hinge")
