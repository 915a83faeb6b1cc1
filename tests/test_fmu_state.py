"""FMU state: get/set and serialize/deserialize give bit-identical continuations; a malformed serialized
state is refused with fmi2Error."""

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import COMPARED, FMICallException, Log, co_simulate, uniform_steps

H = 0.05


def step_and_record(inst, t, n):
    rows = []
    for _ in range(n):
        inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t += H
        rows.append(inst.get_reals(COMPARED))
    return t, np.array(rows)


def continues_twice(inst, state, first):
    """From `state`, just set: ten steps give `first` bit for bit; set again (a state is not consumed),
    ten steps give it again. Frees the state."""
    for again in range(2):
        if again:
            inst.fmu.setFMUState(state)
        _, rows = step_and_record(inst, 1.0, 10)
        assert np.array_equal(first, rows)
    inst.fmu.freeFMUState(state)


def test_save_step_restore_step_is_bit_identical(instance):
    inst = instance()
    co_simulate(inst, uniform_steps(H, 1.0), {"P1": 1.2e5})
    inst.set({"F_ext.x1": 500.0})
    here = inst.get_reals(COMPARED)
    state = inst.fmu.getFMUState()
    _, first = step_and_record(inst, 1.0, 10)
    inst.set({"F_ext.x1": 0.0})  # the inputs are part of the state too
    inst.fmu.setFMUState(state)
    assert inst.get_reals(COMPARED) == here
    assert inst.get("F_ext.x1") == 500.0
    continues_twice(inst, state, first)


def test_state_set_after_reset_and_a_new_scene_continues_identically(instance):
    """fmi2GetFMUstate keeps a snapshot of what the scene changes as it runs, not the model: set into
    an instance whose scene has since been rebuilt (fmi2Reset, other parameters), the scene is
    rebuilt from the state's own parameters first, and the continuation is the same bit for bit."""
    inst = instance()
    co_simulate(inst, uniform_steps(H, 1.0), {"P1": 1.2e5, "alpha": 0.05})
    here = inst.get_reals(COMPARED)
    state = inst.fmu.getFMUState()
    _, first = step_and_record(inst, 1.0, 10)
    inst.fmu.reset()
    co_simulate(inst, uniform_steps(H, 0.5), {"P1": 3e4, "alpha": 0.2, "reduction": 0})
    assert inst.get("n_dof") == 132
    inst.fmu.setFMUState(state)
    assert inst.get("alpha") == 0.05 and inst.get("reduction") == 1 and inst.get("n_dof") == 33
    assert inst.get_reals(COMPARED) == here
    continues_twice(inst, state, first)  # the second time into the rebuilt scene, as a rollback


def test_serialized_state_continues_identically_in_a_fresh_instance(fmu_path, instance):
    """fmpy's `fmu_state=`: a fresh instance, DeSerializeFMUstate + SetFMUstate, no initialization."""
    params = {"P1": 1.2e5, "alpha": 0.05}
    inst = instance()
    co_simulate(inst, uniform_steps(0.02, 1.0), params)
    blob = inst.fmu.serializeFMUState(inst.fmu.getFMUState())
    assert isinstance(blob, bytes) and len(blob) > 100
    names = ["tip.x1", "tip.x3", "root.F1", "rotor.speed", "frame2.omega1"]
    cont = []
    for n in range(50):  # fmpy's communication points: start + n * interval
        t, t_next = 1.0 + n * 0.02, 1.0 + (n + 1) * 0.02
        inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=t_next - t)
        cont.append(inst.get_reals(names))
    r = simulate_fmu(fmu_path, fmu_state=blob, start_time=1.0, stop_time=2.0, output_interval=0.02, output=names)
    assert len(r) == 51
    got = np.array([[r[n][i] for n in names] for i in range(1, 51)])
    assert np.array_equal(got, np.array(cont))


def test_serialized_state_keeps_the_parameters(instance):
    a = instance()
    a.initialize({"P1": 1.1e5, "elements": 6, "update_frames": False, "modes": "3,12"})
    blob = a.fmu.serializeFMUState(a.fmu.getFMUState())
    b = instance()
    b.fmu.setFMUState(b.fmu.deserializeFMUState(blob))
    assert (b.get("P1"), b.get("elements"), b.get("update_frames"), b.get("modes")) == (1.1e5, 6, False, "3,12")
    assert b.get("n_dof") == a.get("n_dof")


def corrupted(blob):
    flipped = bytearray(blob)
    flipped[len(blob) // 2] ^= 0x01
    wrong_magic = b"NOTFLEXB" + blob[8:]
    return {
        "empty": b"\0",
        "truncated": blob[: len(blob) // 2],
        "one bit flipped": bytes(flipped),
        "wrong magic": wrong_magic,
        "extra byte": blob + b"\0",
        "garbage": bytes(range(256)) * 4,
    }


@pytest.mark.parametrize("kind", ["empty", "truncated", "one bit flipped", "wrong magic", "extra byte", "garbage"])
def test_malformed_serialized_state_is_refused(instance, kind):
    log = Log()
    inst = instance(log)
    inst.initialize({})
    blob = inst.fmu.serializeFMUState(inst.fmu.getFMUState())
    before = inst.get_reals(COMPARED)
    with pytest.raises(FMICallException):
        inst.fmu.deserializeFMUState(corrupted(blob)[kind])
    log.assert_error_mentions("fmi2DeSerializeFMUstate", "rejected")
    # the instance is untouched and goes on
    assert inst.get_reals(COMPARED) == before
    inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)


def test_malformed_state_before_initialization(instance):
    """The state machinery works before any scene exists (pure FMI layer)."""
    log = Log()
    inst = instance(log)
    inst.set({"alpha": 0.2})
    blob = inst.fmu.serializeFMUState(inst.fmu.getFMUState())
    other = instance()
    other.fmu.setFMUState(other.fmu.deserializeFMUState(blob))
    other.fmu.setupExperiment(startTime=0.0)
    other.fmu.enterInitializationMode()
    assert other.get("alpha") == 0.2
    with pytest.raises(FMICallException):
        inst.fmu.deserializeFMUState(blob[:-3])
    log.assert_error_mentions("rejected")
