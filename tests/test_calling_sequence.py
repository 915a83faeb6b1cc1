"""The calling-sequence guard and the handling of bad input: every legal call goes through; every bad one
returns fmi2Error (fmpy raises), the process survives, and the log names the cause."""

import ctypes
import os

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime, fmi2Terminated

from conftest import FMICallException, Log
from flexblade_fmi import logger_callbacks

OUTPUTS = ["tip.x1", "root.F1", "rotor.speed", "frame2.omega1"]


def test_every_legal_call_goes_through(instance):
    """Get* in initializationMode (parameters, inputs, outputs, n_dof), stepComplete, stepFailed and
    terminated; Set of inputs in every state that allows it; Terminate from stepComplete and stepFailed."""
    inst = instance()
    f = inst.fmu
    f.setupExperiment(startTime=0.0, stopTime=1.0)
    inst.set({"alpha": 0.1, "F_ext.x1": 10.0})
    f.enterInitializationMode()
    inst.set({"elements": 10, "F_ext.x1": 0.0})
    assert inst.get("alpha") == 0.1 and inst.get("F_ext.x1") == 0.0
    assert inst.get("n_dof") == 33  # the default model: the paper's fixed-fixed 33-DOF one
    before = inst.get_reals(OUTPUTS)
    assert all(np.isfinite(before))
    f.exitInitializationMode()
    assert inst.get_reals(OUTPUTS) == before, "outputs at t = 0 changed through ExitInitializationMode"
    inst.set({"F_ext.x2": 1.0})
    f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert f.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(0.1, abs=1e-12)
    assert f.getBooleanStatus(fmi2Terminated) is False
    assert inst.get("n_dof") == 33 and inst.get("blade_file") == "" and inst.get("update_frames") is True
    assert isinstance(inst.get("newton_iterations"), int) and inst.get("newton_iterations") >= 1
    f.terminate()
    assert inst.get_reals(OUTPUTS) is not None and inst.get("alpha") == 0.1
    f.reset()
    inst.initialize({})
    assert inst.get("alpha") == 0.08, "Reset did not restore the start values"


def test_step_failed_state(instance):
    """A step that cannot converge (max_iterations = 1) returns fmi2Error with the time and the solver's
    reason logged; the state is the one from before the step; Get* and Terminate are allowed."""
    log = Log()
    inst = instance(log)
    inst.initialize({"max_iterations": 1})
    before = inst.get_reals(OUTPUTS)
    with pytest.raises(FMICallException):
        inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
    log.assert_error_mentions("fmi2DoStep", "t = 0", "Newton")
    assert inst.get_reals(OUTPUTS) == before
    assert inst.fmu.getRealStatus(fmi2LastSuccessfulTime) == 0.0
    with pytest.raises(FMICallException):  # DoStep is not allowed in stepFailed
        inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
    log.assert_error_mentions("illegal call sequence", "stepFailed")
    inst.fmu.terminate()
    assert inst.get("root_joint") == 1


@pytest.mark.parametrize("call, state", [
    (lambda f: f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1), "instantiated"),
    (lambda f: f.exitInitializationMode(), "instantiated"),
    (lambda f: f.terminate(), "instantiated"),
    (lambda f: f.getReal([6]), "instantiated"),
])
def test_calls_out_of_order_in_instantiated(instance, call, state):
    log = Log()
    inst = instance(log)
    with pytest.raises(FMICallException):
        call(inst.fmu)
    log.assert_error_mentions("illegal call sequence", state)
    inst.initialize({})  # the instance is still usable
    assert inst.get("alpha") == 0.08


def test_calls_out_of_order_after_initialization(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({}, stop=1.0)
    for call in (lambda f: f.setupExperiment(startTime=0.0), lambda f: f.enterInitializationMode(),
                 lambda f: f.exitInitializationMode()):
        with pytest.raises(FMICallException):
            call(inst.fmu)
        log.assert_error_mentions("illegal call sequence", "stepComplete")
    inst.fmu.terminate()
    with pytest.raises(FMICallException):
        inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    log.assert_error_mentions("illegal call sequence", "terminated")
    with pytest.raises(FMICallException):
        inst.fmu.terminate()
    with pytest.raises(FMICallException):
        inst.fmu.cancelStep()


def test_unknown_value_reference(instance, var):
    log = Log()
    inst = instance(log)
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    for call in (lambda f: f.getReal([9999]), lambda f: f.setReal([9999], [1.0]),
                 lambda f: f.getInteger([123456]), lambda f: f.getBoolean([4000000000]),
                 lambda f: f.setString([9999], ["x"])):
        with pytest.raises(FMICallException):
            call(inst.fmu)
        log.assert_error_mentions("unknown value reference")
    # a value reference of another type
    with pytest.raises(FMICallException):
        inst.fmu.getReal([var("elements").valueReference])
    log.assert_error_mentions("'elements'", "not a Real")
    # a mix of good and bad references changes nothing
    with pytest.raises(FMICallException):
        inst.fmu.setReal([var("alpha").valueReference, 9999], [0.2, 1.0])
    assert inst.get("alpha") == 0.08


def test_fixed_parameter_after_initialization(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({})
    for name, value in [("alpha", 0.1), ("elements", 5), ("scene_load", False), ("blade_file", "x.csv")]:
        with pytest.raises(FMICallException):
            inst.set({name: value})
        log.assert_error_mentions(f"'{name}'", "fixed parameter", "after initialization")
    for name, value in [("n_dof", 1), ("tip.x1", 1.0)]:
        with pytest.raises(FMICallException):
            inst.set({name: value})
        log.assert_error_mentions(f"'{name}'", "cannot be set")
    inst.set({"F_ext.x1": 5.0})  # inputs are still settable
    assert inst.get("alpha") == 0.08 and inst.get("F_ext.x1") == 5.0


def test_wrong_communication_point_and_step_size(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({}, stop=1.0)
    inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    for point, h, words in [(0.0, 0.1, ["currentCommunicationPoint", "0.1"]),
                            (0.2, 0.1, ["currentCommunicationPoint"]),
                            (0.1, 0.0, ["communicationStepSize", "> 0"]),
                            (0.1, -0.1, ["communicationStepSize"]),
                            (0.1, float("nan"), ["communicationStepSize"]),
                            (0.1, 1.0, ["stopTime"])]:
        with pytest.raises(FMICallException):
            inst.fmu.doStep(currentCommunicationPoint=point, communicationStepSize=h)
        log.assert_error_mentions("fmi2DoStep", *words)
    # the rounding of fmpy's communication points is tolerated, and the instance goes on
    inst.fmu.doStep(currentCommunicationPoint=0.1 + 1e-15, communicationStepSize=0.9)
    assert inst.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("name", ["F_ext.x1", "F_ext.x2", "F_ext.x3", "root_torque", "rotor_speed_in"])
@pytest.mark.parametrize("bad", [float("nan"), float("inf"), float("-inf")])
def test_nan_or_inf_input_is_refused(instance, name, bad):
    log = Log()
    inst = instance(log)
    inst.fmu.setupExperiment(startTime=0.0)
    inst.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        inst.set({name: bad})
    log.assert_error_mentions(f"'{name}'", "not a finite number")
    assert inst.get(name) == 0.0


def test_nan_input_during_stepping(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({})
    with pytest.raises(FMICallException):
        inst.set({"F_ext.x1": float("nan")})
    log.assert_error_mentions("'F_ext.x1'")
    inst.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
    assert np.isfinite(inst.get("tip.x1"))


# Each parameter in turn with a value outside its range (issue 3), and what the log must name.
OUT_OF_RANGE = [
    ("root_joint", 0), ("root_joint", 4), ("substructures", 0), ("elements", 0), ("elements", -3),
    ("reduction", -1), ("reduction", 3), ("alpha", -0.01), ("alpha", 0.51), ("dt", 0.0), ("dt", -0.02),
    ("newton_tol", 0.0), ("max_iterations", 0), ("damping_ratio", -0.1), ("damping_ratio", 1.0),
    ("damping_omega", 0.0), ("p", -0.1), ("p", 1.1), ("t1", 0.0), ("t2", 5.0), ("t2", 10.0),
    ("load_radius", -1.0), ("load_radius", 50.0), ("frame_update_tol", -1e-3), ("mode_cutoff", -1.0),
    ("gravity.x1", float("nan")), ("P0", float("inf")), ("P1", float("nan")), ("Omega_n", float("inf")),
    ("rotor_speed0", float("nan")), ("azimuth0", float("-inf")), ("hub_radius", -1.0), ("blade_length", -0.5),
    ("tolerance", 0.0), ("tolerance", 1.0), ("hub_inertia", -1.0), ("hub_inertia", float("nan")),
    ("integrator", -1), ("integrator", 2), ("rho_inf", -0.01), ("rho_inf", 1.01), ("rho_inf", float("nan")),
    ("station_load_frame", -1), ("station_load_frame", 2), ("precone", 0.36), ("precone", -0.4),
    ("precone", float("nan")),
]


@pytest.mark.parametrize("name, value", OUT_OF_RANGE)
def test_out_of_range_parameter(fmu_path, name, value):
    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.02, start_values={name: value}, logger=log)
    log.assert_error_mentions(f"'{name}'")


def test_every_ranged_parameter_is_covered(md):
    ranged = {v.name for v in md.modelVariables if v.min is not None or v.max is not None}
    assert ranged <= {n for n, _ in OUT_OF_RANGE}


@pytest.mark.parametrize("joint", [2, 3])
def test_hub_inertia_needs_the_hinge(fmu_path, joint):
    # A clamped or driven hub moves as prescribed: an inertia there would act on nothing.
    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.02, start_values={"hub_inertia": 1e6, "root_joint": joint}, logger=log)
    log.assert_error_mentions("'hub_inertia'", "root_joint = 1")


def test_invalid_mode_request_is_an_error(fmu_path):
    log = Log()
    with pytest.raises(Exception):
        simulate_fmu(fmu_path, stop_time=0.1, start_values={"reduction": 1, "modes": "55,12"}, logger=log)
    log.assert_error_mentions("'modes'", "interior modes")


def test_reduced_models_have_the_papers_33_dof(fmu_path):
    for r in (1, 2):
        res = simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.02, start_values={"reduction": r}, output=["n_dof", "tip.x1"])
        assert res["n_dof"][-1] == 33, r
        assert np.all(np.isfinite(res["tip.x1"]))


def test_missing_blade_file(fmu_path):
    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, start_values={"blade_file": "no_such_blade.csv"}, logger=log)
    log.assert_error_mentions("'blade_file'", "no_such_blade.csv", "not found")


@pytest.mark.parametrize("text", [
    "r_m,area_m2\n0,1\n",  # missing columns
    "not a table at all\n",
    "r_m,area_m2,i1_m4,i2_m4,k_m4,twist_deg,e_pa,g_pa,rho_kgm3\n0,1,1,1,1,0,1e10,1e9,x\n",  # a bad number
])
def test_malformed_blade_file(fmu_path, tmp_path, text):
    bad = tmp_path / "bad_blade.csv"
    bad.write_text(text)
    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, start_values={"blade_file": str(bad)}, logger=log)
    log.assert_error_mentions("bad_blade.csv")


def test_relative_blade_file_is_found_in_resources(fmu_path):
    """'paper_blade.csv' resolves to the FMU's resources/ copy of the built-in blade: the same results."""
    names = ["tip.x1", "root.F1", "rotor.speed"]
    a = simulate_fmu(fmu_path, stop_time=1.0, output_interval=0.02, output=names)
    b = simulate_fmu(fmu_path, stop_time=1.0, output_interval=0.02, output=names,
                     start_values={"blade_file": "paper_blade.csv"})
    for n in names:
        assert np.array_equal(a[n], b[n]), n


def test_guid_mismatch(md, unzipdir):
    log = Log()
    # Through logger_callbacks, which keeps the logger alive after the test (fmpy's proxy holds only its
    # C pointer, and a later FMU that logs through the proxy would call freed memory).
    callbacks = logger_callbacks(log)
    fmu = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier)
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(callbacks=callbacks)
    assert fmu.component is None
    assert any("GUID mismatch" in m for m in log.errors()), log.text()
    fmu.freeLibrary()


def test_debug_logging_categories(instance):
    log = Log()
    inst = instance(log)
    with pytest.raises(FMICallException):
        inst.fmu.setDebugLogging(True, ["logBogus"])
    log.assert_error_mentions("logBogus")
    inst.fmu.setDebugLogging(True, ["logCalls"])
    inst.fmu.setupExperiment(startTime=0.0)
    assert any(c == "logCalls" and "fmi2SetupExperiment" in m for _, c, m in log.messages)
    inst.fmu.setDebugLogging(False, [])
    n = len(log.messages)
    inst.fmu.enterInitializationMode()
    assert len(log.messages) == n


def test_unsupported_optional_functions(instance):
    log = Log()
    inst = instance(log)
    inst.initialize({})
    with pytest.raises(FMICallException):
        inst.fmu.getDirectionalDerivative([34], [29], [1.0])
    log.assert_error_mentions("not supported")


def test_null_pointers_are_refused(md, unzipdir):
    """Through ctypes directly: a NULL instance, NULL arrays with elements, FreeInstance(NULL)."""
    lib = ctypes.CDLL(os.path.join(unzipdir, "binaries", "linux64", "flexblade.so"))
    lib.fmi2GetReal.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
    lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    lib.fmi2Instantiate.restype = ctypes.c_void_p
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                    ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
    assert lib.fmi2GetReal(None, None, 1, None) == 3
    assert lib.fmi2DoStep(None, 0.0, 0.1, 0) == 3
    lib.fmi2FreeInstance(None)
    assert lib.fmi2Instantiate(None, 1, md.guid.encode(), None, None, 0, 0) is None
    c = lib.fmi2Instantiate(b"x", 1, md.guid.encode(), None, None, 0, 0)  # no callbacks: no logging
    assert c
    lib.fmi2EnterInitializationMode.argtypes = [ctypes.c_void_p]
    assert lib.fmi2EnterInitializationMode(ctypes.c_void_p(c)) == 0
    assert lib.fmi2GetReal(ctypes.c_void_p(c), None, 1, None) == 3
    value = (ctypes.c_double * 1)()
    vr = (ctypes.c_uint * 1)(6)
    assert lib.fmi2GetReal(ctypes.c_void_p(c), vr, 1, value) == 0 and value[0] == 0.08
    assert lib.fmi2GetReal(ctypes.c_void_p(c), vr, 0, None) == 0
    lib.fmi2FreeInstance(ctypes.c_void_p(c))
