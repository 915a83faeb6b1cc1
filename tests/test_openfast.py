"""OpenFAST blade decks through the FMU: the shipped NREL 5-MW files (blade_file = "nrel5mw"), the
ElastoDyn description with its AdjBlMs logged, hub_radius, and malformed decks reported with file and line."""

import pathlib

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, FMICallException, Log

NREL = ROOT / "resources" / "nrel5mw"
ED = "nrel5mw/NRELOffshrBsline5MW_Blade.dat"
BD = "nrel5mw/NRELOffshrBsline5MW_BeamDyn.dat"


@pytest.mark.parametrize("reduction, n_dof", [(0, 132), (1, 33)])
def test_nrel5mw_clamped_on_its_hub(fmu_path, reduction, n_dof):
    """The 5-MW blade on its 1.5 m hub (HubRad of the 5-MW ElastoDyn deck): the tip sits at the
    published TipRad = 63 m, and a short clamped run stays finite, for the full FE model and the
    default fixed-fixed one (whose modes are computed for this blade)."""
    res = simulate_fmu(fmu_path, stop_time=0.1, output_interval=0.02,
                       start_values={"blade_file": "nrel5mw", "root_joint": 2, "hub_radius": 1.5, "scene_load": False,
                                     "substructures": 2, "elements": 10, "reduction": reduction},
                       input=np.array([(0.0, 1e4)], dtype=[("time", np.float64), ("F_ext.x1", np.float64)]),
                       output=["n_dof", "tip.x1", "tip.x3", "root.F1"])
    assert res["n_dof"][-1] == n_dof
    assert abs(res["tip.x3"][0] - 63.0) < 1e-9
    assert np.all(np.isfinite(res["tip.x1"])) and res["tip.x1"].max() > 1e-4  # pushed along +x1


def test_elastodyn_deck_logs_its_mass_factor(fmu_path):
    log = Log()
    res = simulate_fmu(fmu_path, stop_time=0.04, output_interval=0.02, debug_logging=True, logger=log,
                       start_values={"blade_file": f"{ED};{BD}", "root_joint": 2, "scene_load": False},
                       output=["tip.x3"])
    assert abs(res["tip.x3"][0] - 61.5) < 1e-9
    notes = [m for s, c, m in log.messages if "AdjBlMs" in m]
    assert notes and "1.04536" in notes[0] and "17608.830" in notes[0], log.text()


def test_malformed_deck_is_an_error_with_file_and_line(fmu_path, tmp_path):
    text = (NREL / "NRELOffshrBsline5MW_Blade.dat").read_text()
    bad = tmp_path / "bad_ed.dat"
    bad.write_text(text.replace("         49   NBlInpSt", "         50   NBlInpSt", 1).replace("\n", "\r\n"))
    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, logger=log,
                     start_values={"blade_file": f"{bad};{BD}"})
    log.assert_error_mentions("bad_ed.dat:66:", "expected station 50 of NBlInpSt = 50")


def test_hub_radius_must_not_be_negative(fmu_path):
    log = Log()
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=0.1, logger=log, start_values={"hub_radius": -1.0})
    log.assert_error_mentions("'hub_radius'")
