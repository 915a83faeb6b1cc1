"""Throughput of the batch runner (python/flexblade_batch) on a LocalCluster of 1 and of 2 workers.

    .venv/bin/python benches/batch_throughput.py [--cases 24] [--rounds 2]

(after `cargo run --release -p fmu-build`). The same case set, the Section 5 scene (0-30 s, full FE
model, output every 0.02 s) with P1 varied per case, runs in a fresh output directory for each cluster
(worker processes with one thread each). Reported per cluster, best of the rounds: cases per minute
from the first submission to the last result stored (the cluster's start-up excluded), and with the
start-up; then the ratio 2 workers / 1 worker. The rounds alternate 1, 2, 2, 1, ... so a slow phase of
the (shared) machine does not favour one of them. Each run also prints the mean wall and CPU time of
a case inside its worker and the load average before it: on a 2-core machine shared with other jobs, a
case's wall time well above its CPU time means its worker waited for a core, and the ratio then
measures the machine's load rather than the batch runner.
"""

import argparse
import csv
import os
import pathlib
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from flexblade_batch import run_batch  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=24)
    ap.add_argument("--stop-time", type=float, default=30.0)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "flexblade.fmu"))
    a = ap.parse_args()

    with tempfile.TemporaryDirectory(prefix="flexblade-batch-bench-") as tmp:
        table = pathlib.Path(tmp) / "cases.csv"
        table.write_text("case,P1,reduction,stop_time\n" + "".join(
            f"c{i:03d},{100000 + 2500 * i},0,{a.stop_time}\n" for i in range(a.cases)))
        best = {}
        order = []
        for r in range(a.rounds):
            order += [1, 2] if r % 2 == 0 else [2, 1]
        for k, workers in enumerate(order):
            out = pathlib.Path(tmp) / f"out{k}-{workers}"
            load = os.getloadavg()[0]
            t0 = time.perf_counter()
            rep = run_batch(table, out, a.fmu, workers=workers, progress=False)
            total = time.perf_counter() - t0
            assert rep["ok"] == a.cases, rep
            run = rep["run_seconds"]
            with open(out / "summary.csv", newline="") as fh:
                rows = list(csv.DictReader(fh))
            wall = sum(float(row["wall_time_s"]) for row in rows) / len(rows)
            cpu = sum(float(row["cpu_time_s"]) for row in rows) / len(rows)
            print(f"  {workers} worker(s): {a.cases} cases in {run:.2f} s ({60 * a.cases / run:.1f} cases/min), "
                  f"{total:.2f} s with the cluster start-up; per case in its worker {wall:.3f} s wall, {cpu:.3f} s "
                  f"CPU; load average before {load:.1f}")
            b = best.get(workers)
            if b is None or run < b[0]:
                best[workers] = (run, total)

    print(f"\nbatch throughput, {a.cases} cases of {a.stop_time:g} s (Section 5 scene, full FE model), "
          f"best of {a.rounds}, {os.cpu_count()} cores:")
    for w in (1, 2):
        run, total = best[w]
        print(f"  {w} worker(s): {60 * a.cases / run:6.1f} cases/min ({60 * a.cases / total:6.1f} with start-up)")
    r = best[1][0] / best[2][0]
    rt = best[1][1] / best[2][1]
    print(f"  2 workers / 1 worker: {r:.2f}x ({rt:.2f}x with start-up)")


if __name__ == "__main__":
    main()
