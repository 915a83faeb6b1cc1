"""The packaged FMU and its model description: fmpy's validation, the public variable names of issue 3,
agreement of the XML with the binary, and the documentation."""

import re
import struct
import zipfile

import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT

# The public interface of issue 3, written out here independently of the Rust table:
# name -> (causality, type, unit).
REQUIRED = {
    "blade_file": ("parameter", "String", None),
    "root_joint": ("parameter", "Integer", None),
    "substructures": ("parameter", "Integer", None),
    "elements": ("parameter", "Integer", None),
    "reduction": ("parameter", "Integer", None),
    "modes": ("parameter", "String", None),
    "alpha": ("parameter", "Real", None),
    "dt": ("parameter", "Real", "s"),
    "newton_tol": ("parameter", "Real", None),
    "max_iterations": ("parameter", "Integer", None),
    "damping_ratio": ("parameter", "Real", None),
    "damping_omega": ("parameter", "Real", "rad/s"),
    "gravity.x1": ("parameter", "Real", "m/s2"),
    "gravity.x2": ("parameter", "Real", "m/s2"),
    "gravity.x3": ("parameter", "Real", "m/s2"),
    "scene_load": ("parameter", "Boolean", None),
    "P0": ("parameter", "Real", "N"),
    "P1": ("parameter", "Real", "N"),
    "p": ("parameter", "Real", None),
    "t1": ("parameter", "Real", "s"),
    "t2": ("parameter", "Real", "s"),
    "Omega_n": ("parameter", "Real", "rad/s"),
    "load_radius": ("parameter", "Real", "m"),
    "update_frames": ("parameter", "Boolean", None),
    "frame_update_tol": ("parameter", "Real", "m"),
    "geometric_stiffness": ("parameter", "Boolean", None),
    "rotor_speed0": ("parameter", "Real", "rad/s"),
    "azimuth0": ("parameter", "Real", "rad"),
    "F_ext.x1": ("input", "Real", "N"),
    "F_ext.x2": ("input", "Real", "N"),
    "F_ext.x3": ("input", "Real", "N"),
    "root_torque": ("input", "Real", "N.m"),
    "rotor_speed_in": ("input", "Real", "rad/s"),
    "tip.x1": ("output", "Real", "m"),
    "tip.x2": ("output", "Real", "m"),
    "tip.x3": ("output", "Real", "m"),
    "tip.flap": ("output", "Real", "m"),
    "tip.edge": ("output", "Real", "m"),
    "root.F1": ("output", "Real", "N"),
    "root.F2": ("output", "Real", "N"),
    "root.F3": ("output", "Real", "N"),
    "root.M1": ("output", "Real", "N.m"),
    "root.M2": ("output", "Real", "N.m"),
    "root.M3": ("output", "Real", "N.m"),
    "root.M_flap": ("output", "Real", "N.m"),
    "root.M_edge": ("output", "Real", "N.m"),
    "energy.kinetic": ("output", "Real", "J"),
    "energy.strain": ("output", "Real", "J"),
    "work.external": ("output", "Real", "J"),
    "rotor.angular_momentum": ("output", "Real", "N.m.s"),
    "rotor.speed": ("output", "Real", "rad/s"),
    "rotor.azimuth": ("output", "Real", "rad"),
    "n_dof": ("calculatedParameter", "Integer", None),
}
for _f in ("frame1", "frame2"):
    for _q, _u in (("theta", "rad"), ("omega", "rad/s"), ("alpha", "rad/s2")):
        for _c in (1, 2, 3):
            REQUIRED[f"{_f}.{_q}{_c}"] = ("output", "Real", _u)

# Section 5 defaults (the paper and issue 3).
DEFAULTS = {"root_joint": 1, "substructures": 2, "elements": 10, "reduction": 1, "alpha": 0.08, "dt": 0.02,
            "damping_ratio": 0.0, "damping_omega": 5.15, "P0": -3.5e4, "P1": 1.5e5, "p": 0.1, "t1": 10.0,
            "t2": 20.0, "Omega_n": 1.6, "load_radius": 29.12, "scene_load": True, "update_frames": True,
            "geometric_stiffness": True, "frame_update_tol": 0.0, "rotor_speed0": 0.0, "azimuth0": 0.0,
            "blade_file": "", "modes": "", "gravity.x1": 0.0}

# Ranges of issue 3: name -> (min, max) as written in the XML.
RANGES = {"root_joint": ("1", "3"), "substructures": ("1", None), "elements": ("1", None),
          "reduction": ("0", "2"), "alpha": ("0.0", "0.5"), "dt": ("0.0", None), "newton_tol": ("0.0", None),
          "max_iterations": ("1", None), "damping_ratio": ("0.0", "1.0"), "damping_omega": ("0.0", None),
          "p": ("0.0", "1.0"), "t1": ("0.0", None), "frame_update_tol": ("0.0", None)}


def test_validate_fmu_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_archive_layout(fmu_path):
    names = set(zipfile.ZipFile(fmu_path).namelist())
    for required in ["modelDescription.xml", "binaries/linux64/flexblade.so", "resources/paper_blade.csv",
                     "documentation/index.html"]:
        assert required in names
    assert not any("\\" in n for n in names)


def elf_section_names(data):
    """Section names of a 64-bit little-endian ELF image, from its section header table."""
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not a 64-bit little-endian ELF file"
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    headers = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)]
    strtab = headers[shstrndx]
    names = data[strtab[4]:strtab[4] + strtab[5]]
    return [names[h[0]:names.index(b"\0", h[0])].decode() for h in headers]


def test_packed_library_has_no_debug_information(fmu_path):
    # fmpy's simulate_fmu extracts the archive on every call; with the release profile's line tables
    # the library was 18 MB and its extraction took half the call for the Section 5 scene.
    data = zipfile.ZipFile(fmu_path).read("binaries/linux64/flexblade.so")
    names = elf_section_names(data)
    assert ".text" in names and ".dynsym" in names, names
    assert not [n for n in names if n.startswith(".debug")], names


def test_public_names_causalities_types_and_units(md):
    table = {v.name: v for v in md.modelVariables}
    for name, (causality, typ, unit) in REQUIRED.items():
        assert name in table, f"{name} is missing"
        v = table[name]
        assert (v.causality, v.type, v.unit) == (causality, typ, unit), name
    assert md.variableNamingConvention == "structured"
    for v in md.modelVariables:
        if v.causality == "parameter":
            assert v.variability == "fixed" and v.initial == "exact", v.name


def test_defaults_and_ranges_in_the_xml(var):
    for name, value in DEFAULTS.items():
        start = var(name).start
        if isinstance(value, bool):
            assert start in ("true", "false") and (start == "true") == value, name
        elif isinstance(value, str):
            assert (start or "") == value, name
        else:
            assert float(start) == value, name
    for name, (lo, hi) in RANGES.items():
        v = var(name)
        assert (v.min, v.max) == (lo, hi), name


def test_capabilities_and_default_experiment(md):
    cs = md.coSimulation
    assert cs.modelIdentifier == "flexblade"
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    e = md.defaultExperiment
    assert (float(e.startTime), float(e.stopTime), float(e.stepSize)) == (0.0, 30.0, 0.02)


def test_binary_agrees_with_the_xml(md, instance):
    """Instantiate succeeds only when the binary's GUID (a hash of its variable table) equals the XML's;
    then every parameter and input read from the binary equals the XML start value."""
    inst = instance()
    inst.fmu.setupExperiment(startTime=0.0, stopTime=30.0)
    inst.fmu.enterInitializationMode()
    checked = 0
    for v in md.modelVariables:
        if v.start is None:
            continue
        got = inst.get(v.name)
        if v.type == "Real":
            assert got == float(v.start), v.name
        elif v.type == "Integer":
            assert got == int(v.start), v.name
        elif v.type == "Boolean":
            assert got == (v.start == "true"), v.name
        else:
            assert got == v.start, v.name
        checked += 1
    assert checked == sum(1 for v in md.modelVariables if v.causality in ("parameter", "input"))


def test_committed_model_description_is_the_packaged_one(fmu_path):
    packaged = zipfile.ZipFile(fmu_path).read("modelDescription.xml").decode()
    committed = (ROOT / "modelDescription" / "modelDescription.xml").read_text()
    assert packaged == committed


def test_docs_document_every_variable(md):
    """docs/variables.md (the table fmu-build generates) lists every variable of the packaged FMU with its
    causality; the README, which links it, names the two commands and the FMU's path."""
    doc = (ROOT / "docs" / "variables.md").read_text()
    rows = re.findall(r"^\| `([^`]+)` \| (\w+) \|", doc, flags=re.M)
    documented = {name: causality for name, causality in rows}
    for v in md.modelVariables:
        assert documented.get(v.name) == v.causality, f"{v.name} is not documented in docs/variables.md"
    readme = (ROOT / "README.md").read_text()
    assert "bash examples/section5.sh" in readme and "bash tests/run_all.sh" in readme
    assert "target/fmu/flexblade.fmu" in readme and "docs/variables.md" in readme
