"""Shared fixtures of the fmpy end-to-end suite: the packaged FMU, its model description, a log capture,
low-level instances and a plain co-simulation loop used as the reference of the equivalence tests."""

import itertools
import os
import pathlib
import shutil
import sys
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "python"))
from flexblade_fmi import logger_callbacks, set_values  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = pathlib.Path(os.environ.get("FLEXBLADE_FMU", ROOT / "target" / "fmu" / "flexblade.fmu"))

# fmpy's native logger proxy (fmpy/logging, `addLoggerProxy`) keeps the Python logger it wraps in one
# process-wide variable, `s_logger`, which every instance's callbacks then call through, fmpy's default
# callbacks too. `simulate_fmu(..., logger=f)` points it at f's ctypes thunk and drops the thunk when it
# returns, so the next message of an instance run without `logger=` calls freed memory: the suite
# segfaulted (exit 139) in `test_reduced_models_have_the_papers_33_dof` once the fixed-free model logged
# a warning there, after tests that had passed loggers. After every test the variable is pointed back
# at a thunk of fmpy's own printLogMessage that lives as long as the process (docs/fmu.md).
from ctypes import byref  # noqa: E402

from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage  # noqa: E402

_PRINT_THUNK = fmi2CallbackLoggerTYPE(printLogMessage)
_PROXY_CALLBACKS = fmi2CallbackFunctions()


@pytest.fixture(autouse=True)
def _fmpy_logger_proxy_kept_alive():
    yield
    from fmpy.logging import addLoggerProxy

    # addLoggerProxy replaces the struct's logger with the proxy and takes the previous one only if
    # it is not the proxy already: set it back each time.
    _PROXY_CALLBACKS.logger = _PRINT_THUNK
    addLoggerProxy(byref(_PROXY_CALLBACKS))


# fmpy raises this on any status worse than Warning.
try:
    from fmpy.fmi1 import FMICallException
except ImportError:  # pragma: no cover - fmpy is pinned in requirements.txt
    FMICallException = Exception


class Log:
    """An fmpy logger that keeps every message: (status, category, text)."""

    def __init__(self):
        self.messages = []

    def __call__(self, component, instance_name, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def errors(self):
        return [m for s, c, m in self.messages if s >= 3]

    def text(self):
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.messages)

    def assert_error_mentions(self, *words):
        """The last error message (category logStatusError) names every word."""
        errs = [(c, m) for s, c, m in self.messages if s >= 3]
        assert errs, f"no error was logged; log:\n{self.text()}"
        cat, msg = errs[-1]
        assert cat == "logStatusError", f"error logged under {cat!r}"
        for w in words:
            assert w in msg, f"{w!r} not in the logged error {msg!r}"


@pytest.fixture(scope="session")
def fmu_path():
    if not FMU.is_file():
        pytest.fail(f"{FMU} does not exist: build it with `cargo run --release -p fmu-build`")
    return str(FMU)


@pytest.fixture(scope="session")
def md(fmu_path):
    return read_model_description(fmu_path, validate=False)


@pytest.fixture(scope="session")
def unzipdir(fmu_path):
    d = tempfile.mkdtemp(prefix="flexblade-fmu-")
    extract(fmu_path, unzipdir=d)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def var(md):
    """Model variable by name."""
    table = {v.name: v for v in md.modelVariables}
    return table.__getitem__


@pytest.fixture
def log():
    return Log()


class _Router:
    """fmpy's native logger proxy (it formats the variadic message) forwards to one Python logger per
    process, the one registered last. So every low-level instance registers this router, which hands each
    message to the Log of the instance it names."""

    def __init__(self):
        self.logs = {}

    def __call__(self, component, instance_name, status, category, message):
        log = self.logs.get(instance_name.decode())
        if log is not None:
            log(component, instance_name, status, category, message)


_ROUTER = _Router()
_NAMES = itertools.count()


def _callbacks():
    return logger_callbacks(_ROUTER)


class Instance:
    """A low-level FMU2Slave with typed set/get by name, logging into its own Log."""

    def __init__(self, md, unzipdir, log=None, name="flexblade"):
        self.md = md
        self.log = log if log is not None else Log()
        self.name = f"{name}-{next(_NAMES)}"
        _ROUTER.logs[self.name] = self.log
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=self.name)
        self.fmu.instantiate(callbacks=_callbacks())
        self.vars = {v.name: v for v in md.modelVariables}

    def set(self, values):
        set_values(self.fmu, self.vars, values)

    def get(self, name):
        v = self.vars[name]
        getter = {"Real": self.fmu.getReal, "Integer": self.fmu.getInteger,
                  "Boolean": self.fmu.getBoolean, "String": self.fmu.getString}[v.type]
        value = getter([v.valueReference])[0]
        if v.type == "Boolean":
            return bool(value)
        return value.decode() if isinstance(value, bytes) else value

    def get_reals(self, names):
        return self.fmu.getReal([self.vars[n].valueReference for n in names])

    def initialize(self, params=None, start=0.0, stop=None):
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        self.set(params or {})
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def free(self):
        self.fmu.freeInstance()


@pytest.fixture
def instance(md, unzipdir):
    """A factory of low-level instances; they are freed at the end of the test."""
    made = []

    def make(log=None, name="flexblade"):
        inst = Instance(md, unzipdir, log, name)
        made.append(inst)
        return inst

    yield make
    for inst in made:
        try:
            inst.free()
        except Exception:
            pass


# Outputs compared by the equivalence tests.
COMPARED = ["tip.x1", "tip.x2", "tip.x3", "tip.flap", "tip.edge", "root.F1", "root.F2", "root.F3",
            "root.M1", "root.M2", "root.M3", "energy.kinetic", "energy.strain", "rotor.speed",
            "rotor.azimuth", "frame1.omega1", "frame2.omega1", "frame2.theta2"]


def co_simulate(inst, steps, params=None, inputs=None, names=COMPARED, stop=None):
    """Initializes `inst`, then steps through the communication steps `steps` (a sequence of h),
    recording `names` after initialization and after every step. Returns (times, values[n+1, len(names)])."""
    inst.initialize(params, stop=stop)
    if inputs:
        inst.set(inputs)
    t = 0.0
    times, rows = [t], [inst.get_reals(names)]
    for h in steps:
        inst.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        times.append(t)
        rows.append(inst.get_reals(names))
    return np.array(times), np.array(rows)


def uniform_steps(h, stop):
    n = int(round(stop / h))
    return [h] * n


SECTION5_OUTPUTS = ["tip.x1", "tip.x2", "tip.x3", "root.F1", "root.F2", "root.F3", "rotor.speed",
                    "rotor.azimuth", "frame1.omega1", "frame1.omega2", "frame1.omega3", "frame2.omega1",
                    "frame2.omega2", "frame2.omega3", "energy.kinetic", "n_dof"]


@pytest.fixture(scope="session")
def section5_full(fmu_path):
    """The Section 5 scene with the full FE model (reduction = 0 explicitly), output every 0.02 s."""
    from fmpy import simulate_fmu
    return simulate_fmu(fmu_path, output_interval=0.02, start_values={"reduction": 0},
                        output=SECTION5_OUTPUTS)


def at(result, t):
    """Index of the sample nearest to time t (fmpy's times carry rounding)."""
    i = int(np.argmin(np.abs(result["time"] - t)))
    assert abs(result["time"][i] - t) < 1e-9, f"no sample at t = {t}"
    return i
