"""The FMU driven by an importer that is not Python: tests/c_host/host.c, a plain C host built against the
standard FMI 2.0 headers (vendored from fmpy 0.3.32), which loads the unzipped FMU's library with dlopen,
reads the GUID, the model identifier and the value references from modelDescription.xml itself, and runs
instantiate, setup, initialization, a loop of fmi2DoStep and terminate.

The reference is fmpy's simulate_fmu on the same case. Both drive the same binary through the same call
sequence with the same double arguments (the host computes its communication points with fmpy's formula
start + n h and its final-step rule), and the FMU is deterministic with no global state, so the outputs must
agree bit for bit: the tolerance is zero. The host writes doubles with %.17g, which round-trips exactly.
Any difference is a difference in how the two importers call the FMU (a value set through the wrong
setter or reference, a step size rounded differently, a resource location decoded differently)."""

import csv
import math
import os
import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[1]
HOST_DIR = ROOT / "tests" / "c_host"
OUTPUTS = ["tip.x1", "root.F1", "rotor.speed", "frame1.omega1"]


@pytest.fixture(scope="session")
def host(tmp_path_factory):
    """tests/c_host/host.c compiled with the system C compiler. A missing compiler is a failure, not a
    skip: CI has gcc, and a skipped importer test would hide that this check did not run."""
    cc = os.environ.get("CC", "cc")
    if shutil.which(cc) is None:
        pytest.fail(f"no C compiler: `{cc}` is not on PATH (set CC or install gcc); the C-host test needs one")
    exe = tmp_path_factory.mktemp("c_host") / "host"
    cmd = [cc, "-std=c11", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", f"-I{HOST_DIR}", "-o", str(exe),
           str(HOST_DIR / "host.c"), "-ldl", "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        pytest.fail(f"compiling the C host failed: {' '.join(cmd)}\n{r.stdout}{r.stderr}")
    return exe


@pytest.fixture(scope="session")
def c_unzipdir(fmu_path, tmp_path_factory):
    """The FMU unzipped into a directory whose name has a space, a non-ASCII letter and "%25", so that the
    host's file:// resource URI must be percent-encoded (and the FMU must decode it) to find resources/:
    left unencoded, "%25" would be read back as "%"."""
    d = tmp_path_factory.mktemp("c-host-fmu") / "unzipped flexblade 100%25 é"
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(d)
    return d


def run_host(host, unzipdir, args, cwd):
    """Runs the host in `cwd` (an empty directory, so no relative file is found there by accident)."""
    return subprocess.run([str(host), *args, str(unzipdir)], capture_output=True, text=True, cwd=cwd, timeout=600)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[k]) for r in body]) for k, name in enumerate(header)}


def start_args(start_values):
    """--set arguments; Reals with repr, which strtod reads back to the same double."""
    args = []
    for name, value in start_values.items():
        args += ["--set", f"{name}={value!r}" if isinstance(value, float) else f"{name}={value}"]
    return args


def test_host_reads_the_model_description_as_fmpy_does(host, c_unzipdir, md, tmp_path):
    """The host's own XML scan finds the same GUID and, for every variable, the same name, value reference
    and type as fmpy's parser (an independent reader of the same file)."""
    r = run_host(host, c_unzipdir, ["--list-variables"], tmp_path)
    assert r.returncode == 0, r.stderr
    lines = [line.split("\t") for line in r.stdout.splitlines()]
    assert lines[0] == ["guid", md.guid]
    assert lines[1:] == [[v.name, str(v.valueReference), v.type] for v in md.modelVariables]


CASES = {
    # The default (Section 5) scene over its first 2 s at the default experiment's step.
    "default": dict(start_values={}, stop=2.0, step=0.02, outputs=OUTPUTS),
    # Parameters of three types set before initialization: an Integer, a Real and a String (a blade table
    # relative to the FMU's resources/, found only through the host's resource URI), plus an Integer
    # output. reduction = 1 is the paper's 33-DOF fixed-fixed model.
    "parameters": dict(start_values={"reduction": 1, "alpha": 0.15, "blade_file": "paper_blade.csv"}, stop=2.0,
                       step=0.02, outputs=OUTPUTS + ["n_dof"]),
    # A stop time that is not a multiple of the step: the last step is shortened to land on it.
    "short_last_step": dict(start_values={}, stop=0.31, step=0.02, outputs=OUTPUTS),
}


@pytest.mark.parametrize("case", CASES)
def test_c_host_matches_fmpy(host, c_unzipdir, fmu_path, tmp_path, case):
    c = CASES[case]
    out = tmp_path / "host.csv"
    r = run_host(host, c_unzipdir, ["--stop", repr(c["stop"]), "--step", repr(c["step"]), "--out", str(out),
                                    *[a for n in c["outputs"] for a in ("--output", n)], *start_args(c["start_values"])],
                 tmp_path)
    assert r.returncode == 0, f"host failed (exit {r.returncode}):\n{r.stderr}"
    got = read_csv(out)
    ref = simulate_fmu(fmu_path, stop_time=c["stop"], output_interval=c["step"], start_values=c["start_values"],
                       output=c["outputs"])
    assert list(got) == ["time"] + c["outputs"]
    n = math.ceil(c["stop"] / c["step"] - 1e-9) + 1
    assert len(ref) == n and len(got["time"]) == n, f"{len(got['time'])} host rows, {len(ref)} fmpy rows, {n} expected"
    assert got["time"][-1] == c["stop"]
    np.testing.assert_array_equal(got["time"], ref["time"], err_msg="communication points differ")
    for name in c["outputs"]:
        np.testing.assert_array_equal(got[name], ref[name], err_msg=f"{name} differs from fmpy's")
    # The run did something: the rotor was sped up from rest (Eq. 55) and the blade bends.
    assert got["rotor.speed"][0] == 0.0 and got["rotor.speed"][-1] > 0.0
    if "n_dof" in c["outputs"]:
        assert set(got["n_dof"]) == {33}, "reduction = 1 did not reach the FMU: not the paper's 33-DOF model"


def test_wrong_guid_is_refused(host, c_unzipdir, md, tmp_path):
    """A GUID other than the model description's makes fmi2Instantiate return NULL; the FMU says why
    through the host's logger callback, and the host exits with the FMI-failure status."""
    wrong = "{00000000-0000-0000-0000-000000000000}"
    assert wrong != md.guid
    r = run_host(host, c_unzipdir, ["--guid", wrong, "--stop", "0.1", "--out", str(tmp_path / "x.csv")], tmp_path)
    assert r.returncode == 1, f"exit {r.returncode}:\n{r.stderr}"
    assert "fmi2Instantiate" in r.stderr and "returned NULL" in r.stderr, r.stderr
    assert "GUID mismatch" in r.stderr and wrong in r.stderr, f"the FMU's reason was not logged:\n{r.stderr}"
    assert not (tmp_path / "x.csv").exists() or (tmp_path / "x.csv").read_text() == ""


def _error_cases(var):
    alpha = var("alpha")
    return {
        # Out of the declared range (from the model description): refused at fmi2SetReal.
        "set": ({"alpha": float(alpha.max) + 0.1}, "fmi2SetReal(alpha) returned fmi2Error", "alpha"),
        # A blade table that does not exist: the cross-checks at fmi2ExitInitializationMode.
        "init": ({"blade_file": "no_such_blade.csv"}, "fmi2ExitInitializationMode returned fmi2Error",
                 "no_such_blade.csv"),
        # Newton cannot converge in one iteration: the first step fails.
        "step": ({"max_iterations": 1}, "fmi2DoStep(t = 0, h = 0.02) returned fmi2Error", "Newton"),
    }


@pytest.mark.parametrize("where", ["set", "init", "step"])
def test_fmu_error_stops_the_host(host, c_unzipdir, var, tmp_path, where):
    """An FMI call returning fmi2Error makes the host exit 1, naming the function; the FMU's reason reaches
    stderr through the logger callback."""
    start_values, host_message, reason = _error_cases(var)[where]
    r = run_host(host, c_unzipdir, ["--stop", "0.1", "--step", "0.02", *start_args(start_values)], tmp_path)
    assert r.returncode == 1, f"exit {r.returncode}:\n{r.stderr}"
    assert host_message in r.stderr, r.stderr
    errors = [line for line in r.stderr.splitlines() if line.startswith("[Error] c-host logStatusError:")]
    assert errors and reason in errors[-1], f"the FMU's reason was not logged:\n{r.stderr}"


def test_host_usage_errors(host, c_unzipdir, tmp_path):
    """Mistakes of the host's user are exit status 2 with the cause named, before the FMU is loaded."""
    r = run_host(host, c_unzipdir, ["--set", "no_such_variable=1"], tmp_path)
    assert r.returncode == 2 and "no variable named no_such_variable" in r.stderr, r.stderr
    r = run_host(host, c_unzipdir, ["--set", "alpha=abc"], tmp_path)
    assert r.returncode == 2 and "alpha: abc is not a finite number" in r.stderr, r.stderr
    r = run_host(host, tmp_path / "missing", [], tmp_path)
    assert r.returncode == 2 and "modelDescription.xml" in r.stderr, r.stderr
