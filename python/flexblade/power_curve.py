"""The power curve of the NREL 5-MW turbine (`python -m flexblade.turbine --power-curve 4:25:1 --out DIR`):
one closed-loop run per wind speed, in parallel on the batch runner's Dask cluster (`flexblade.batch`),
resumable.

Layout of DIR:

- `runs/wind_<U>.csv`: one finished run, `turbine.csv`'s columns; line 1 is `# flexblade_turbine <json>`
  (the wind speed, end time, step, settings and the FMU's sha256, the key a rerun compares);
- `runs/wind_<U>.failed.json`: one failed run, with the message that ended it;
- `power_curve.csv`: one row per wind speed, the means over the last `window` seconds of its run
  (`wind, rotor_speed, pitch, gen_power, aero_power, thrust, tip_oop, root_M_flap`; `tip_oop` and
  `root_M_flap` averaged over the three blades too; `pitch` in ROSCO's sense, rad), rebuilt at the end
  of every invocation from the files above, and `power_curve.png`.

Files are written to a temporary name and renamed (`batch._atomic_write`), so a killed run leaves whole
files or none, and a rerun runs only the wind speeds that have no result computed from the same key.
The runs are independent (ROSCO keeps its state per process and per library copy: `control.Rosco`).
"""

import csv
import io
import json
import pathlib
import tempfile
import time

import numpy as np

from .batch.batch import Layout, _atomic_write, _client, _exclusive, fmu_sha256

MAGIC = "# flexblade_turbine "
SUMMARY = ["wind", "rotor_speed", "pitch", "gen_power", "aero_power", "thrust", "tip_oop", "root_M_flap"]


def parse_range(text):
    """`START:STOP:STEP` (m/s, STOP included) into the wind speeds."""
    try:
        start, stop, step = (float(x) for x in text.split(":"))
    except ValueError:
        raise ValueError(f"--power-curve {text!r}: expected START:STOP:STEP, e.g. 4:25:1") from None
    if not (step > 0 and stop >= start > 0):
        raise ValueError(f"--power-curve {text!r}: needs 0 < START <= STOP and STEP > 0")
    n = int(np.floor((stop - start) / step + 1e-9)) + 1
    return [round(start + k * step, 10) for k in range(n)]


def _name(wind):
    return f"wind_{wind:06.2f}"


def run_one(fmu, wind, t_end, kw):
    """One run in a worker: the rows as a list of dicts, or the message that ended it."""
    from . import aero, control, turbine
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="power-curve-") as folder:
        try:
            rows = turbine.simulate(fmu, turbine.Wind(wind), t_end, out=None, folder=folder, **kw)
            return {"status": "ok", "rows": rows, "wall_time": time.perf_counter() - t0}
        except (turbine.TurbineError, aero.InputError, control.ControllerError) as e:
            return {"status": "failed", "message": str(e), "wall_time": time.perf_counter() - t0}


def _read(path):
    with open(path) as fh:
        first = fh.readline()
        if not first.startswith(MAGIC):
            return None, None
        meta = json.loads(first[len(MAGIC):])
        rows = list(csv.DictReader(fh))
    return meta, [{k: float(v) for k, v in r.items()} for r in rows]


def _key(wind, t_end, kw, sha):
    return {"wind": wind, "t_end": t_end, "settings": {k: v for k, v in sorted(kw.items())}, "fmu_sha256": sha}


def means(rows, window):
    """The summary row of one run: means over its last `window` seconds."""
    t_end = rows[-1]["time"]
    last = [r for r in rows if r["time"] > t_end - window + 1e-9]
    m = lambda k: float(np.mean([r[k] for r in last]))  # noqa: E731
    blades = lambda q: float(np.mean([r[f"{q}_{b}"] for r in last for b in (1, 2, 3)]))  # noqa: E731
    return {"wind": m("wind"), "rotor_speed": m("rotor_speed"), "pitch": m("pitch"), "gen_power": m("gen_power"),
            "aero_power": m("aero_power"), "thrust": m("thrust"), "tip_oop": blades("tip_oop"),
            "root_M_flap": blades("root_M_flap")}


def power_curve(fmu, winds, t_end, out, window=60.0, workers=None, progress=False, **kw):
    """Runs every wind speed of `winds` that has no result yet; writes power_curve.csv and .png. Returns
    (summary rows, {wind: message} of the failed runs, the number of runs made now)."""
    out = pathlib.Path(out)
    runs = out / "runs"
    runs.mkdir(parents=True, exist_ok=True)
    fmu = str(pathlib.Path(fmu).resolve())
    sha = fmu_sha256(pathlib.Path(fmu).read_bytes())
    kw = dict(kw)
    kw.pop("progress", None)
    with _exclusive(Layout(out)):
        todo = [w for w in winds if _outcome(runs, w, _key(w, t_end, kw, sha)) is None]
        if todo:
            _run(fmu, todo, t_end, kw, sha, runs, workers, progress)
        summary, failed = [], {}
        for w in winds:
            status, meta = _outcome(runs, w, _key(w, t_end, kw, sha)) or (None, None)
            if status == "ok":
                _, rows = _read(runs / f"{_name(w)}.csv")
                summary.append(means(rows, min(window, t_end)))
            elif status == "failed":
                failed[w] = meta["message"]
        buf = io.StringIO()
        wr = csv.DictWriter(buf, fieldnames=SUMMARY, lineterminator="\n")
        wr.writeheader()
        for r in summary:
            wr.writerow({k: repr(v) for k, v in r.items()})
        _atomic_write(out / "power_curve.csv", buf.getvalue())
        if summary:
            plot(summary, out / "power_curve.png")
    return summary, failed, len(todo)


def _outcome(runs, wind, key):
    """("ok" | "failed", meta) of the stored run of `wind` computed from `key`; None when there is none
    (a run stored under other settings or another FMU does not count)."""
    for status, path in (("ok", runs / f"{_name(wind)}.csv"), ("failed", runs / f"{_name(wind)}.failed.json")):
        try:
            if status == "failed":
                meta = json.loads(path.read_text())
            else:
                with open(path) as fh:
                    first = fh.readline()
                meta = json.loads(first[len(MAGIC):]) if first.startswith(MAGIC) else None
        except (OSError, ValueError):
            continue
        if meta is not None and meta.get("key") == key:
            return status, meta
    return None


def _run(fmu, todo, t_end, kw, sha, runs, workers, progress):
    from dask.distributed import as_completed
    from tqdm import tqdm

    from . import turbine
    with _client(None, workers or min(len(todo), 2), True) as client:
        futures = {client.submit(run_one, fmu, w, t_end, kw, pure=False, priority=-i): w for i, w in enumerate(todo)}
        bar = tqdm(total=len(todo), unit="run", disable=not progress, dynamic_ncols=True)
        try:
            for f in as_completed(futures):
                w = futures.pop(f)
                try:
                    r = f.result()
                except Exception as exc:  # the worker died
                    r = {"status": "failed", "message": f"{type(exc).__name__}: {exc}"}
                meta = {"key": _key(w, t_end, kw, sha), "status": r["status"], "wall_time": r.get("wall_time")}
                if r["status"] == "ok":
                    buf = io.StringIO()
                    buf.write(MAGIC + json.dumps(meta, sort_keys=True) + "\n")
                    wr = csv.DictWriter(buf, fieldnames=turbine.COLUMNS, lineterminator="\n")
                    wr.writeheader()
                    for row in r["rows"]:
                        wr.writerow({k: repr(float(v)) for k, v in row.items()})
                    _atomic_write(runs / f"{_name(w)}.csv", buf.getvalue())
                else:
                    meta["message"] = r["message"]
                    _atomic_write(runs / f"{_name(w)}.failed.json", json.dumps(meta, sort_keys=True, indent=1) + "\n")
                bar.update(1)
        finally:
            bar.close()


def plot(summary, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    u = np.array([r["wind"] for r in summary])
    col = lambda k: np.array([r[k] for r in summary])  # noqa: E731
    fig, ax = plt.subplots(5, 1, figsize=(7, 12), sharex=True)
    ax[0].plot(u, col("gen_power") / 1e6, "o-", label="generator")
    ax[0].plot(u, col("aero_power") / 1e6, "s--", label="aerodynamic")
    ax[0].set_ylabel("power, MW"); ax[0].legend()
    ax[1].plot(u, col("rotor_speed") * 30 / np.pi, "o-"); ax[1].set_ylabel("rotor speed, rpm")
    ax[2].plot(u, np.degrees(col("pitch")), "o-"); ax[2].set_ylabel("pitch, deg (ROSCO)")
    ax[3].plot(u, col("thrust") / 1e3, "o-"); ax[3].set_ylabel("thrust, kN")
    ax[4].plot(u, col("tip_oop"), "o-"); ax[4].set_ylabel("tip out of plane, m")
    ax[4].set_xlabel("hub-height wind, m/s")
    for a in ax:
        a.grid(True, alpha=0.3)
    ax[0].set_title("NREL 5-MW on three flexblade FMUs, CCBlade's equations, ROSCO")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
