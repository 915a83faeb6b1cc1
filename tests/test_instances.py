"""No global state: two instances stepped alternately, and four instances in threads, give exactly (bit
for bit) what single runs give."""

import threading

import numpy as np

from conftest import co_simulate, uniform_steps

STEPS = uniform_steps(0.05, 2.0)
# Different parameters per instance, so that a shared state would show.
PARAMS = [{"P1": 1.5e5}, {"P1": 1.0e5, "elements": 8}, {"alpha": 0.0, "P0": -5e4}, {"substructures": 1}]
INPUTS = [{}, {"F_ext.x2": 2e3}, {"root_torque": 1e4}, {}]


def single_runs(instance):
    out = []
    for p, u in zip(PARAMS, INPUTS):
        out.append(co_simulate(instance(), STEPS, p, u)[1])
    return out


def test_two_instances_stepped_alternately(instance):
    from conftest import COMPARED
    reference = single_runs(instance)[:2]
    a, b = instance(name="a"), instance(name="b")
    for inst, p, u in zip((a, b), PARAMS, INPUTS):
        inst.initialize(p)
        inst.set(u)
    rows = [[a.get_reals(COMPARED)], [b.get_reals(COMPARED)]]
    t = 0.0
    for h in STEPS:
        for k, inst in enumerate((a, b)):
            inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            rows[k].append(inst.get_reals(COMPARED))
        t += h
    for k in range(2):
        assert np.array_equal(np.array(rows[k]), reference[k]), f"instance {k} differs from its single run"


def test_four_instances_in_threads(instance):
    reference = single_runs(instance)
    instances = [instance(name=f"thread{k}") for k in range(4)]
    results, errors = [None] * 4, []

    def work(k):
        try:
            results[k] = co_simulate(instances[k], STEPS, PARAMS[k], INPUTS[k])[1]
        except Exception as e:  # reported below, in the main thread
            errors.append((k, e))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for th in threads:
        th.start()
    for th in threads:  # join before any instance is freed (FreeInstance dlcloses the library)
        th.join()
    assert not errors, errors
    for k in range(4):
        assert np.array_equal(results[k], reference[k]), f"thread {k} differs from its single run"
