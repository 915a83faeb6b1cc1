"""A second, independent FMI 2.0 importer: fmu-manipulation-toolbox (pinned in requirements.txt).

- `fmutool -check` validates the packaged modelDescription.xml against the FMI 2.0 XSD and the rules the XSD
  cannot express (unique names, causality/variability/initial combinations, <ModelStructure>).
- `fmucontainer` builds a container FMU around flexblade FMU(s); its runtime is C code of its own
  (resources/<platform>/container.so) that instantiates, initializes and steps the embedded FMUs on its fixed
  internal step. fmpy then only talks to the container, so the blade is driven by another importer.

The container copies values (fmi2SetReal/fmi2GetReal pass-through, real start values read back with sscanf
%lf from the shortest round-trip text) and steps each blade with h = step_size, t = n * step_size. fmpy's
direct run steps with h = (n+1) h_out - n h_out, a few ulps off; the FMU puts the substep ends of a
communication step that is a multiple of dt on its own grid m * dt, so both give the same substeps and the
comparisons below are exact (tolerance 0, bit for bit).
"""

import json
import math
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

BIN = Path(sys.executable).parent
STOP = 30.0  # the Section 5 scene: speed-up to t1 = 10 s, flapwise ramp to t2 = 20 s, then held
ROTOR_OUTPUTS = ["tip.x1", "tip.x2", "tip.x3", "root.F1", "root.F2", "root.F3", "root.M1", "root.M2", "root.M3",
                 "rotor.speed", "rotor.azimuth", "tip.flap", "tip.edge", "energy.kinetic"]


def tool(name):
    exe = BIN / name
    if not exe.is_file():
        pytest.fail(f"{exe} not found: install tests/requirements.txt (bash tests/setup_venv.sh)")
    return str(exe)


def run(args):
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    return r.returncode, r.stdout + r.stderr


# ---------------------------------------------------------------------------------------------- fmutool -check

def fmutool_check(fmu):
    """(exit code, output, the ERROR/CRITICAL lines) of `fmutool -input fmu -check`."""
    code, out = run([tool("fmutool"), "-input", str(fmu), "-check"])
    errors = [line for line in out.splitlines() if re.match(r"\s*(ERROR|CRITICAL|FATAL)\b", line)]
    return code, out, errors


def test_fmutool_check_compliant(fmu_path):
    """fmutool -check on the packaged FMU: schema and semantic checks both pass, no error line, exit code 0
    (exact: any error reported fails the test)."""
    code, out, errors = fmutool_check(fmu_path)
    assert not errors, f"fmutool -check reports errors:\n{out}"
    assert code == 0, f"fmutool -check exit code {code}:\n{out}"
    assert "This FMU seems to be compliant with FMI-2.0." in out, out
    assert "No semantic error against the FMI-2 standard." in out, out


def repack(src, dst, edit):
    """Copies the FMU `src` to `dst` with modelDescription.xml replaced by edit(text)."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode("utf-8")
                new = edit(text)
                assert new != text, "the edit changed nothing"
                data = new.encode("utf-8")
            zout.writestr(item, data)


def replace_once(old, new):
    def edit(text):
        assert text.count(old) >= 1, f"{old!r} not in the model description"
        return text.replace(old, new, 1)
    return edit


def drop_first_output_entry(text):
    head, tail = text.split("<Outputs>", 1)
    return head + "<Outputs>" + re.sub(r'\s*<Unknown index="\d+"[^>]*/>', "", tail, count=1)


# A duplicate valueReference is not a defect in FMI 2.0 (variables sharing one are aliases: the XSD documents
# valueReference as "not necessarily unique with respect to all variables"; fmutool checks uniqueness for FMI 3
# only), so the broken copies break rules FMI 2.0 does state.
BROKEN = {
    # fmi2ScalarVariable.xsd: "name" must be unique with respect to all other elements of ModelVariables.
    "duplicate-name": (replace_once('name="tip.x2"', 'name="tip.x1"'),
                       ["Name 'tip.x1' is used by several variables", "§2.2.7"]),
    # FMI 2.0 §2.2.8: <Outputs> lists every variable with causality="output".
    "output-not-in-ModelStructure": (drop_first_output_entry, ["is not listed in <Outputs>", "§2.2.8"]),
    # Not an FMI 2.0 causality: the XSD validation fails.
    "bad-causality": (replace_once('causality="output"', 'causality="sink"'),
                      ["This FMU does not validate with FMI standard."]),
}


@pytest.mark.parametrize("breakage", sorted(BROKEN))
def test_fmutool_check_rejects_broken_copy(fmu_path, tmp_path, breakage):
    """fmutool -check on a copy of the FMU whose modelDescription.xml breaks one FMI 2.0 rule: it must report
    it (an ERROR line naming the rule, nonzero exit code), which proves test_fmutool_check_compliant would
    fail on such an FMU (exact: the error must be reported)."""
    edit, expected = BROKEN[breakage]
    broken = tmp_path / f"flexblade-{breakage}.fmu"
    repack(fmu_path, broken, edit)
    code, out, errors = fmutool_check(broken)
    assert errors, f"fmutool -check missed the {breakage} defect:\n{out}"
    assert code != 0, f"fmutool -check exit code 0 on the {breakage} copy:\n{out}"
    for text in expected:
        assert text in out, f"{text!r} not in fmutool's output:\n{out}"


# ----------------------------------------------------------------------------------------------- fmucontainer

@pytest.fixture(scope="module")
def workdir(tmp_path_factory, fmu_path):
    d = tmp_path_factory.mktemp("fmucontainer")
    (d / "flexblade.fmu").write_bytes(Path(fmu_path).read_bytes())
    return d


def build_container(directory, description):
    """Writes `description` (fmucontainer's JSON format) and runs
    `fmucontainer -container NAME.json -fmu-directory DIR`; returns the container's path."""
    name = description["name"]
    spec = directory / (Path(name).stem + ".json")
    spec.write_text(json.dumps(description, indent=1))
    code, out = run([tool("fmucontainer"), "-container", spec.name, "-fmu-directory", str(directory)])
    fmu = directory / name
    assert code == 0 and fmu.is_file(), f"fmucontainer failed ({code}):\n{out}"
    return fmu


def container_txt(fmu, header):
    """The line after `header` in resources/container.txt, the configuration the container's runtime reads."""
    lines = zipfile.ZipFile(fmu).read("resources/container.txt").decode().splitlines()
    return lines[lines.index(header) + 1]


def container_step(fmu):
    return float(container_txt(fmu, "# Internal time step in seconds"))


def start(var, name):
    return float(var(name).start)


def check_container_md(fmu, dt):
    cmd = read_model_description(fmu, validate=False)
    assert cmd.fmiVersion == "2.0"
    assert cmd.coSimulation.canGetAndSetFMUstate is False  # so no rollback masters on a container
    assert container_step(fmu) == dt
    return cmd


def first_difference(a, b, names):
    """{name: (max |a - b|, first index where they differ)} of the arrays that are not identical."""
    out = {}
    for n in names:
        x, y = np.asarray(a[n], dtype=float), np.asarray(b[n], dtype=float)
        if not np.array_equal(x, y):
            out[n] = (float(np.max(np.abs(x - y))), int(np.argmax(x != y)))
    return out


def test_one_blade_container_bit_for_bit(workdir, fmu_path, var):
    """One blade in an fmucontainer whose step is the blade's dt (0.02 s), run by fmpy with output_interval
    = dt over the default Section 5 scene (0..30 s, load phase t1..t2 included), against the FMU run directly
    by fmpy with the same output interval: every output the container exposes (all 43 outputs of the FMU,
    tip.x1..3, root.F1..3, root.M1..3, rotor.speed, ... ) at every sample; tolerance 0 (bit for bit)."""
    dt, t2 = start(var, "dt"), start(var, "t2")
    assert STOP > t2
    fmu = build_container(workdir, {"name": "one_blade.fmu", "step_size": dt, "fmu": ["flexblade.fmu"]})
    cmd = check_container_md(fmu, dt)
    outputs = [v.name for v in cmd.modelVariables if v.causality == "output"]
    assert set(ROTOR_OUTPUTS) <= set(outputs)

    contained = simulate_fmu(str(fmu), output_interval=dt, stop_time=STOP, output=outputs)
    direct = simulate_fmu(fmu_path, output_interval=dt, stop_time=STOP, output=outputs)

    assert len(direct) == round(STOP / dt) + 1
    assert np.array_equal(contained["time"], direct["time"])
    assert not first_difference(contained, direct, outputs)
    # The scene ran: the flapwise load P1 is on the root at t2.
    i2 = int(np.argmin(np.abs(direct["time"] - t2)))
    assert direct["root.F1"][i2] > 0.5 * start(var, "P1")


@pytest.mark.parametrize("mt", [False, True], ids=["mono-thread", "multi-thread"])
def test_three_blade_container_bit_for_bit(workdir, fmu_path, var, mt):
    """Three instances of the blade in one fmucontainer (the same file embedded three times, each with its own
    start values: azimuth0 = 0, 2π/3, 4π/3; root_joint = 3, rotor_speed0 = 1.6 rad/s, gravity 9.81 m/s² along
    -x3 so that the blades' loads differ), all fed from one container input rotor_speed_in (1.6 rad/s at 0,
    linear to 1.0 rad/s at 10 s, then held), step = dt, 0..30 s, the Section 5 scene load on, run by fmpy
    against three direct fmpy runs with the same start values and input; mono- and multi-threaded container
    (-mt: one thread per blade). Tolerance 0 (bit for bit) on tip.x1..3, root.F1..3, root.M1..3, rotor.speed,
    rotor.azimuth, tip.flap/edge, energy.kinetic at every sample."""
    dt = start(var, "dt")
    azimuths = [0.0, 2 * math.pi / 3, 4 * math.pi / 3]
    blades = [f"blade{i}.fmu" for i in range(3)]
    common = {"root_joint": 3, "rotor_speed0": 1.6, "rotor_speed_in": 1.6, "gravity.x3": -9.81}
    per_blade = [dict(common, azimuth0=a) for a in azimuths]
    name = f"rotor3_{'mt' if mt else 'mono'}.fmu"
    fmu = build_container(workdir, {
        "name": name, "step_size": dt, "mt": mt,
        "auto_input": False, "auto_output": False, "auto_link": False,
        "fmu": blades,
        "path": {b: "flexblade.fmu" for b in blades},  # three instances of one file
        "start": [[b, k, repr(float(v)) if k != "root_joint" else str(v)]
                  for b, values in zip(blades, per_blade) for k, v in values.items()],
        "input": [["rotor_speed_in", b, "rotor_speed_in"] for b in blades],
        "output": [[b, o, f"{Path(b).stem}.{o}"] for b in blades for o in ROTOR_OUTPUTS],
    })
    check_container_md(fmu, dt)
    assert container_txt(fmu, "# Container flags <MT> <Profiling> <Sequential>").split()[0] == str(int(mt))

    signal = np.array([(0.0, 1.6), (10.0, 1.0), (STOP, 1.0)], dtype=[("time", float), ("rotor_speed_in", float)])
    contained = simulate_fmu(str(fmu), output_interval=dt, stop_time=STOP, input=signal,
                             output=[f"{Path(b).stem}.{o}" for b in blades for o in ROTOR_OUTPUTS])
    for b, values in zip(blades, per_blade):
        direct = simulate_fmu(fmu_path, output_interval=dt, stop_time=STOP, start_values=values, input=signal,
                              output=ROTOR_OUTPUTS)
        assert np.array_equal(contained["time"], direct["time"])
        mine = {o: contained[f"{Path(b).stem}.{o}"] for o in ROTOR_OUTPUTS}
        assert not first_difference(mine, direct, ROTOR_OUTPUTS), b
        assert mine["rotor.azimuth"][0] == pytest.approx(values["azimuth0"], abs=1e-12)

    # Each instance got its own start values: the azimuths stay 2π/3 apart and gravity loads them differently.
    az = [contained[f"blade{i}.rotor.azimuth"] for i in range(3)]
    assert np.allclose(az[1] - az[0], 2 * math.pi / 3, atol=1e-9)
    assert np.allclose(az[2] - az[0], 4 * math.pi / 3, atol=1e-9)
    assert contained["blade0.rotor.speed"][-1] == pytest.approx(1.0, abs=1e-9)
    f3 = [contained[f"blade{i}.root.F3"] for i in range(3)]
    assert np.max(np.abs(f3[0] - f3[1])) > 1e4 and np.max(np.abs(f3[1] - f3[2])) > 1e4
