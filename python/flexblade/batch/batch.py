"""The batch: which cases are left, running them on Dask, the per-case files and the summary.

Layout of the output directory DIR:

- `cases/<case>.csv`: one finished case. Line 1 is `# flexblade_batch <json>` (the case's parameters,
  stop time, output interval, outputs, the FMU's sha256, the wall time and the per-output statistics),
  line 2 the column names (time, then the outputs), then one row per output time, each value written
  with 17 significant digits so that reading it back gives the simulated doubles exactly.
- `cases/<case>.failed.json`: one failed case, with the FMU's message.
- `summary.csv`: one row per case of the table, rebuilt from the files above at the end of every run.
- `batch.log`: one line per event (`start`, `submit`, `ok`, `failed`, `end`), appended, never rewritten.

Every file is written to a temporary name in the same directory and renamed over its final name
(os.replace), so a killed batch leaves either the whole file or none. A case counts as done when its
result file exists and was computed from the same parameters, times, outputs and FMU (sha256 of the
.fmu); a failed case is done too unless `retry_failed`. A rerun therefore resumes: only the cases that
are not done are submitted.

The client is the only writer: the workers return the results, so a remote cluster needs no shared
file system, only the same Python environment (fmpy, numpy and this package importable).
"""

import contextlib
import csv
import datetime
import fcntl
import hashlib
import io
import json
import logging
import math
import os
import pathlib
import time

import numpy as np

from .cases import read_cases

DEFAULT_OUTPUTS = ("root.F1", "root.F2", "root.F3", "root.M1", "root.M2", "root.M3", "root.M_flap", "root.M_edge",
                   "tip.flap", "tip.edge", "tip.x1", "tip.x2", "tip.x3")
DEFAULT_OUTPUT_INTERVAL = 0.02
MAGIC = "# flexblade_batch "


class BatchError(RuntimeError):
    """The batch cannot run (not a case failure)."""


def _now():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="milliseconds")


def _atomic_write(path, text):
    path = pathlib.Path(path)
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "w", newline="") as fh:
        fh.write(text)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def statistics(result, outputs):
    """Per output: max |value| and mean over every output time (t = 0 included)."""
    stats = {}
    for name in outputs:
        x = np.asarray(result[name], dtype=float)
        stats[f"{name}.max_abs"] = float(np.max(np.abs(x)))
        stats[f"{name}.mean"] = float(np.mean(x))
    return stats


def result_text(meta, result, outputs):
    columns = ["time", *outputs]
    data = np.column_stack([np.asarray(result[c], dtype=float) for c in columns])
    buf = io.StringIO()
    buf.write(MAGIC + json.dumps(meta, sort_keys=True) + "\n")
    buf.write(",".join(columns) + "\n")
    np.savetxt(buf, data, delimiter=",", fmt="%.17g")
    return buf.getvalue()


def read_meta(path):
    """The JSON header of a result file or a .failed.json file; None if it is not one of ours."""
    path = pathlib.Path(path)
    try:
        with open(path) as fh:
            if path.name.endswith(".failed.json"):
                return json.load(fh)
            first = fh.readline()
    except (OSError, ValueError):
        return None
    if not first.startswith(MAGIC):
        return None
    try:
        return json.loads(first[len(MAGIC):])
    except ValueError:
        return None


def read_result(path):
    """Reads `cases/<case>.csv`: returns (meta, structured array with time and the outputs)."""
    meta = read_meta(path)
    if meta is None:
        raise BatchError(f"{path} is not a flexblade_batch result file")
    with open(path) as fh:
        fh.readline()
        columns = fh.readline().strip().split(",")
        data = np.loadtxt(fh, delimiter=",", ndmin=2)
    out = np.empty(data.shape[0], dtype=[(c, float) for c in columns])
    for i, c in enumerate(columns):
        out[c] = data[:, i]
    return meta, out


def fmu_sha256(data):
    return hashlib.sha256(data).hexdigest()


class Layout:
    def __init__(self, out):
        self.out = pathlib.Path(out)
        self.cases = self.out / "cases"
        self.summary = self.out / "summary.csv"
        self.log = self.out / "batch.log"

    def result(self, case):
        return self.cases / f"{case}.csv"

    def failed(self, case):
        return self.cases / f"{case}.failed.json"

    def append_log(self, event, case="", detail=""):
        with open(self.log, "a") as fh:
            fh.write(f"{_now()}\t{os.getpid()}\t{event}\t{case}\t{detail}\n")


def state_of(layout, case, key):
    """("ok" | "failed", meta) when the case has a stored outcome computed from `key`, else (None, None)."""
    for status, path in (("ok", layout.result(case.case)), ("failed", layout.failed(case.case))):
        meta = read_meta(path)
        if meta is not None and meta.get("key") == key:
            return status, meta
    return None, None


def write_summary(layout, cases, outputs, key_of):
    """Rebuilds summary.csv from the per-case files: case, status, message, wall and CPU time of the
    case in its worker (the CPU time of the thread that ran it), stop time, output interval, the table's
    parameter columns, and max |.| and mean of every output."""
    param_cols = []
    for c in cases:
        for p in c.params:
            if p not in param_cols:
                param_cols.append(p)
    stat_cols = [f"{o}.{s}" for o in outputs for s in ("max_abs", "mean")]
    columns = ["case", "status", "message", "wall_time_s", "cpu_time_s", "stop_time", "output_interval",
               *param_cols, *stat_cols]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    counts = {"ok": 0, "failed": 0, "pending": 0}
    for c in cases:
        status, meta = state_of(layout, c, key_of(c))
        status = status or "pending"
        counts[status] += 1
        meta = meta or {}
        stats = meta.get("stats", {})
        row = [c.case, status, meta.get("message", ""),
               repr(meta["wall_time"]) if "wall_time" in meta else "",
               repr(meta["cpu_time"]) if "cpu_time" in meta else "",
               repr(c.stop_time), repr(c.output_interval)]
        row += [_cell(c.params.get(p, "")) for p in param_cols]
        row += [repr(stats[s]) if s in stats else "" for s in stat_cols]
        w.writerow(row)
    _atomic_write(layout.summary, buf.getvalue())
    return counts


def _cell(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


@contextlib.contextmanager
def _exclusive(layout):
    """One batch at a time in a directory (the lock goes with the process, also when it is killed)."""
    fh = open(layout.out / ".lock", "w")
    try:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise BatchError(f"another batch is running in {layout.out}") from None
        yield
    finally:
        fh.close()


@contextlib.contextmanager
def _client(scheduler, workers, processes):
    from dask.distributed import Client, LocalCluster
    if scheduler:
        client = Client(scheduler, timeout="30s")
        try:
            yield client
        finally:
            client.close()
        return
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=processes, dashboard_address=None,
                           silence_logs=logging.ERROR)
    client = Client(cluster)
    try:
        yield client
    finally:
        client.close()
        cluster.close()


def run_batch(cases_path, out, fmu, *, scheduler=None, workers=None, processes=True, retry_failed=False,
              outputs=DEFAULT_OUTPUTS, default_output_interval=DEFAULT_OUTPUT_INTERVAL, progress=True):
    """Runs every case of `cases_path` that is not done yet; returns a dict with the counts and the time
    spent running (`run_seconds`, from the first submission to the last result; `cases_run`).

    The table is read and checked (CaseTableError) before the cluster starts; nothing is started when every
    case is already done."""
    from fmpy import read_model_description

    fmu = pathlib.Path(fmu)
    if not fmu.is_file():
        raise BatchError(f"FMU {fmu} does not exist (build it with `cargo run --release -p fmu-build`)")
    md = read_model_description(str(fmu), validate=False)
    cases = read_cases(cases_path, md)
    outputs = tuple(outputs)
    known = {v.name for v in md.modelVariables}
    for o in outputs:
        if o not in known:
            raise BatchError(f"output {o!r} is not a variable of the FMU")
    data = fmu.read_bytes()
    sha = fmu_sha256(data)

    stop = md.defaultExperiment.stopTime if md.defaultExperiment is not None else None
    for c in cases:  # the effective times, so that the key and the summary show what ran
        if c.stop_time is None:
            c.stop_time = float(stop) if stop is not None else 1.0
        if c.output_interval is None:
            c.output_interval = float(default_output_interval)

    def key_of(c):
        return c.key(outputs, sha)

    layout = Layout(out)
    layout.cases.mkdir(parents=True, exist_ok=True)
    with _exclusive(layout):
        for tmp in layout.cases.glob(".*.tmp-*"):  # left by a killed run
            tmp.unlink(missing_ok=True)
        todo = []
        for c in cases:
            status, _ = state_of(layout, c, key_of(c))
            if status is None or (status == "failed" and retry_failed):
                todo.append(c)
        layout.append_log("start", detail=f"{len(cases)} cases, {len(todo)} to run")
        report = {"cases": len(cases), "cases_run": len(todo), "run_seconds": 0.0}
        try:
            if todo:
                report["run_seconds"] = _run(layout, todo, key_of, data, sha, outputs, scheduler, workers,
                                             processes, progress, len(cases))
        finally:
            counts = write_summary(layout, cases, outputs, key_of)
            report.update(counts)
            layout.append_log("end", detail=" ".join(f"{k}={v}" for k, v in counts.items()))
    return report


def _run(layout, todo, key_of, data, sha, outputs, scheduler, workers, processes, progress, total):
    from dask.distributed import as_completed
    from tqdm import tqdm

    from .worker import run_case

    with _client(scheduler, workers or len(os.sched_getaffinity(0)) or 1, processes) as client:
        blob = client.scatter(data, broadcast=True, hash=False)
        t0 = time.perf_counter()
        futures = {}
        for i, c in enumerate(todo):
            layout.append_log("submit", c.case)
            f = client.submit(run_case, sha, blob, c.case, c.params, c.stop_time, c.output_interval, outputs,
                              key=f"flexblade-case-{c.case}-{sha[:12]}-{os.getpid()}", priority=-i, pure=False)
            futures[f] = c
        bar = tqdm(total=total, initial=total - len(todo), unit="case", disable=not progress, dynamic_ncols=True)
        try:
            for f in as_completed(futures):
                c = futures.pop(f)
                try:
                    r = f.result()
                except Exception as exc:  # the worker died (KilledWorker), the task was lost, ...
                    r = {"status": "failed", "message": f"{type(exc).__name__}: {exc}"[:2000]}
                _store(layout, c, key_of(c), r, outputs)
                bar.update(1)
                bar.set_postfix_str(f"{c.case}: {r['status']}", refresh=False)
        finally:
            bar.close()
        return time.perf_counter() - t0


def _store(layout, case, key, r, outputs):
    meta = {"case": case.case, "key": key, "status": r["status"], "message": r.get("message", ""),
            "wall_time": r.get("wall_time", math.nan), "cpu_time": r.get("cpu_time", math.nan)}
    if r["status"] == "ok":
        meta["stats"] = statistics(r["result"], outputs)
        _atomic_write(layout.result(case.case), result_text(meta, r["result"], outputs))
        layout.failed(case.case).unlink(missing_ok=True)
    else:
        _atomic_write(layout.failed(case.case), json.dumps(meta, sort_keys=True, indent=1) + "\n")
    layout.append_log(r["status"], case.case, meta["message"].replace("\t", " ").replace("\n", " ")[:300])
