"""The batch runner `python -m flexblade_batch` (python/flexblade_batch): results against serial
simulate_fmu runs, failed cases, resume after a kill, table errors.

Every batch runs as a subprocess with a timeout, so a Dask cluster that does not shut down fails the
test instead of hanging it."""

import csv
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from flexblade_batch import DEFAULT_OUTPUTS, CaseTableError, read_cases, read_result, run_batch  # noqa: E402

TIMEOUT = 300  # s, per batch subprocess

# Parameters of every type of the model description (Real, Integer, Boolean, String), the optional time
# columns, and two cases the FMU refuses: dt out of range (at fmi2SetReal) and t2 < t1 (at
# fmi2ExitInitializationMode, t1 = 10 s by default).
TABLE = """case,P1,reduction,frame_update_tol,update_frames,blade_file,dt,t2,stop_time,output_interval
full_p1,150000,0,,,,,,2,
fixed_fixed,,1,0.001,,,,,2,0.05
no_frames,90000,,,false,,,,1.5,
blade_file,,0,,true,paper_blade.csv,,,1,0.1
bad_dt,,,,,,-0.01,,1,
bad_t2,,,,,,,5,1,
"""
BAD = {"bad_dt": ("fmi2SetReal", "'dt'", "out of range"),
       "bad_t2": ("fmi2ExitInitializationMode", "'t2'", "must be > t1")}


def batch(table, out, fmu, *args, check=True):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    cmd = [sys.executable, "-m", "flexblade_batch", str(table), "--out", str(out), "--fmu", fmu, "--no-progress",
           *args]
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=TIMEOUT)
    return p


def summary(out):
    with open(pathlib.Path(out) / "summary.csv", newline="") as fh:
        return {row["case"]: row for row in csv.DictReader(fh)}


def log_events(out):
    """batch.log as a list of runs, each a list of (event, case)."""
    runs = []
    for line in (pathlib.Path(out) / "batch.log").read_text().splitlines():
        _, _, event, case, _ = line.split("\t", 4)
        if event == "start":
            runs.append([])
        runs[-1].append((event, case))
    return runs


def submitted(run):
    return {case for event, case in run if event == "submit"}


def serial(fmu, start_values, stop_time, output_interval):
    return simulate_fmu(fmu, start_values=start_values, stop_time=stop_time, output_interval=output_interval,
                        output=list(DEFAULT_OUTPUTS))


@pytest.fixture(scope="module")
def two_workers(fmu_path, md, tmp_path_factory):
    """TABLE run once on a LocalCluster of 2 worker processes."""
    d = tmp_path_factory.mktemp("batch")
    table = d / "cases.csv"
    table.write_text(TABLE)
    p = batch(table, d / "out", fmu_path, "--workers", "2")
    assert p.returncode == 1, f"exit {p.returncode} (1 = some case failed)\n{p.stdout}\n{p.stderr}"
    return table, d / "out", read_cases(table, md)


def test_batch_results_equal_serial_runs(two_workers, fmu_path):
    """Every finished case's file holds exactly (bit for bit, np.array_equal) what a serial
    simulate_fmu run of the same case gives; the summary's max |.| and mean equal those of the serial run."""
    table, out, cases = two_workers
    rows = summary(out)
    ok = [c for c in cases if c.case not in BAD]
    assert len(ok) == 4
    for c in ok:
        ref = serial(fmu_path, c.params, c.stop_time, c.output_interval or 0.02)
        meta, got = read_result(out / "cases" / f"{c.case}.csv")
        assert got.dtype.names == ("time", *DEFAULT_OUTPUTS)
        assert len(got) == len(ref) == round(c.stop_time / (c.output_interval or 0.02)) + 1
        for name in got.dtype.names:
            assert np.array_equal(got[name], ref[name]), f"{c.case}: {name} differs from the serial run"
        row = rows[c.case]
        assert row["status"] == "ok", row
        assert 0 < float(row["cpu_time_s"]) <= float(row["wall_time_s"]), row  # one thread's CPU time
        for o in DEFAULT_OUTPUTS:
            assert float(row[f"{o}.max_abs"]) == np.max(np.abs(ref[o])), (c.case, o)
            assert float(row[f"{o}.mean"]) == np.mean(ref[o]), (c.case, o)
    # The cases do differ from each other (the parameters reached the FMU).
    f1 = {c.case: float(rows[c.case]["root.F1.max_abs"]) for c in ok}
    assert len(set(f1.values())) == len(f1), f1


def test_bad_parameter_is_recorded_as_failed_and_the_others_complete(two_workers):
    table, out, cases = two_workers
    rows = summary(out)
    assert list(rows) == [c.case for c in cases]  # table order
    for case, words in BAD.items():
        row = rows[case]
        assert row["status"] == "failed"
        # The FMU's logged reason, not only fmpy's "failed with status 3 (error)".
        for w in words:
            assert w in row["message"], (case, w, row["message"])
        assert row["root.F1.max_abs"] == ""
        assert (out / "cases" / f"{case}.failed.json").is_file()
        assert not (out / "cases" / f"{case}.csv").exists()
    assert {c for c, r in rows.items() if r["status"] == "ok"} == {c.case for c in cases} - set(BAD)


def test_rerun_resumes_and_retry_failed_reruns_only_failed(two_workers, fmu_path, tmp_path):
    """A rerun of a finished batch submits nothing; --retry-failed submits the failed cases plus a case
    whose parameters changed in the table, and nothing else."""
    table, out0, cases = two_workers
    out = tmp_path / "out"
    shutil.copytree(out0, out)
    stamps = {f.name: f.stat().st_mtime_ns for f in (out / "cases").iterdir()}
    before = (out / "summary.csv").read_text()

    p = batch(table, out, fmu_path)
    assert p.returncode == 1, p.stderr
    assert submitted(log_events(out)[-1]) == set()
    assert {f.name: f.stat().st_mtime_ns for f in (out / "cases").iterdir()} == stamps
    assert (out / "summary.csv").read_text() == before

    changed = tmp_path / "changed.csv"
    changed.write_text(TABLE.replace("no_frames,90000,", "no_frames,95000,"))
    p = batch(changed, out, fmu_path, "--retry-failed", "--workers", "1")
    assert p.returncode == 1, p.stderr
    assert submitted(log_events(out)[-1]) == set(BAD) | {"no_frames"}
    for f in (out / "cases").iterdir():
        if f.name in ("full_p1.csv", "fixed_fixed.csv", "blade_file.csv"):
            assert f.stat().st_mtime_ns == stamps[f.name], f.name
    meta, _ = read_result(out / "cases" / "no_frames.csv")
    assert meta["key"]["params"]["P1"] == 95000.0


def test_kill_and_restart_redoes_no_finished_case(fmu_path, tmp_path):
    """One worker, six cases of about 0.4 s; SIGKILL the batch (and its workers) once the first result
    file appears, restart it: the restart submits exactly the unfinished cases, leaves the finished files
    untouched, and completes the batch."""
    table = tmp_path / "cases.csv"
    table.write_text("case,P1,dt,stop_time\n" + "".join(f"k{i},{100000 + 10000 * i},0.002,6\n" for i in range(6)))
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    cmd = [sys.executable, "-m", "flexblade_batch", str(table), "--out", str(out), "--fmu", fmu_path, "--workers",
           "1", "--no-progress"]
    with open(tmp_path / "first.err", "w") as err:
        p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=err, start_new_session=True)
        try:
            deadline = time.monotonic() + TIMEOUT
            while not list((out / "cases").glob("k*.csv")):
                ended = "the batch ended before it was killed:\n"
                assert p.poll() is None, ended + (tmp_path / "first.err").read_text()
                assert time.monotonic() < deadline, "no result file appeared"
                time.sleep(0.005)
        finally:
            os.killpg(p.pid, signal.SIGKILL)  # the batch and the worker processes it started
            p.wait(timeout=60)
    finished = {f.stem: (f.stat().st_mtime_ns, f.read_bytes()) for f in (out / "cases").glob("k*.csv")}
    assert 1 <= len(finished) < 6, f"{len(finished)} cases finished before the kill: nothing left to resume"
    first = log_events(out)
    assert len(first) == 1 and submitted(first[0]) == {f"k{i}" for i in range(6)}

    p = batch(table, out, fmu_path, "--workers", "1")
    assert p.returncode == 0, p.stdout + p.stderr
    runs = log_events(out)
    assert len(runs) == 2
    assert submitted(runs[1]) == {f"k{i}" for i in range(6)} - set(finished)
    for case, (mtime, data) in finished.items():
        f = out / "cases" / f"{case}.csv"
        assert f.stat().st_mtime_ns == mtime and f.read_bytes() == data, f"{case} was rewritten"
    rows = summary(out)
    assert [r["status"] for r in rows.values()] == ["ok"] * 6
    assert not list((out / "cases").glob(".*"))  # no temporary file left


@pytest.mark.parametrize("header,row,words", [
    ("case,P1,P_one", "a,1e5,2", ["line 1", "'P_one'", "not a variable"]),
    ("case,root.F1", "a,1", ["line 1", "'root.F1'", "output", "cannot be set"]),
    ("case,n_dof", "a,1", ["'n_dof'", "calculatedParameter"]),
    ("P1", "1e5", ["no 'case' column"]),
    ("case,P1,P1", "a,1,2", ["'P1' appears twice"]),
    ("case,reduction", "a,1.5", ["line 2", "'reduction'", "case 'a'", "Integer", "'1.5'"]),
    ("case,update_frames", "a,maybe", ["line 2", "'update_frames'", "Boolean"]),
    ("case,P1", "a,lots", ["line 2", "'P1'", "Real"]),
    ("case,stop_time", "a,-1", ["line 2", "'stop_time'", "> 0"]),
    ("case,P1", "a/b,1", ["line 2", "'a/b'", "not a valid case id"]),
])
def test_table_errors_are_reported_before_any_case_runs(fmu_path, md, tmp_path, header, row, words):
    table = tmp_path / "cases.csv"
    # A valid first case, so that an error found only when a case runs would come too late.
    table.write_text(f"{header}\n{row}\n")
    with pytest.raises(CaseTableError) as e:
        read_cases(table, md)
    for w in words:
        assert w in str(e.value), (w, str(e.value))
    out = tmp_path / "out"
    with pytest.raises(CaseTableError):
        run_batch(table, out, fmu_path, progress=False)
    assert not out.exists()  # no directory, no log, no cluster


def test_duplicate_case_and_cli_exit_status(fmu_path, tmp_path):
    table = tmp_path / "cases.csv"
    table.write_text("case,P1,bogus_column\na,1e5,1\na,2e5,1\n")
    p = batch(table, tmp_path / "out", fmu_path)
    assert p.returncode == 2
    assert "'bogus_column'" in p.stderr and "not a variable" in p.stderr, p.stderr
    table.write_text("case,P1\na,1e5\na,2e5\n")
    p = batch(table, tmp_path / "out", fmu_path)
    assert p.returncode == 2
    assert "line 3" in p.stderr and "repeats line 2" in p.stderr, p.stderr
    assert not (tmp_path / "out").exists()


def test_scheduler_address_runs_on_a_separate_cluster(fmu_path, md, tmp_path):
    """--scheduler: a scheduler and one worker process with 2 threads started here (loopback only), the
    worker with its own working directory: same results as serial runs, failures with the FMU's reason
    (the messages of cases sharing a worker process reach their own case)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    dask = str(pathlib.Path(sys.executable).with_name("dask"))
    info = tmp_path / "scheduler.json"
    procs = []
    try:
        with open(tmp_path / "scheduler.log", "w") as log:
            procs.append(subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                           "--scheduler-file", str(info)], env=env, stdout=log, stderr=log))
        deadline = time.monotonic() + 60
        while not info.exists():
            assert procs[0].poll() is None, (tmp_path / "scheduler.log").read_text()
            assert time.monotonic() < deadline, "the scheduler did not start"
            time.sleep(0.05)
        time.sleep(0.2)  # the file is written whole, but give it a moment
        address = json.loads(info.read_text())["address"]
        wdir = tmp_path / "worker"
        wdir.mkdir()
        with open(tmp_path / "worker.log", "w") as log:
            procs.append(subprocess.Popen([dask, "worker", address, "--nthreads", "2", "--nworkers", "1",
                                           "--no-dashboard"], env=env, cwd=wdir, stdout=log, stderr=log))
        table = tmp_path / "cases.csv"
        table.write_text(TABLE)
        out = tmp_path / "out"
        p = batch(table, out, fmu_path, "--scheduler", address)
        assert p.returncode == 1, p.stdout + p.stderr
    finally:
        for proc in reversed(procs):
            proc.terminate()
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
    rows = summary(out)
    for c in read_cases(table, md):
        if c.case in BAD:
            assert rows[c.case]["status"] == "failed"
            for w in BAD[c.case]:
                assert w in rows[c.case]["message"], (c.case, rows[c.case]["message"])
            continue
        ref = serial(fmu_path, c.params, c.stop_time, c.output_interval or 0.02)
        _, got = read_result(out / "cases" / f"{c.case}.csv")
        for name in got.dtype.names:
            assert np.array_equal(got[name], ref[name]), f"{c.case}: {name} differs from the serial run"
