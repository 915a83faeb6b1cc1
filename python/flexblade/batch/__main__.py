"""Command line: `python -m flexblade.batch CASES.csv --out DIR [options]` (`python -m flexblade_batch` too).

Exit status: 0 when every case finished, 1 when some case failed (the summary records why), 2 when the
batch could not run (bad table, missing FMU, another batch in DIR, ...), 130 on Ctrl-C (the summary is
written; rerun to resume)."""

import argparse
import pathlib
import sys

# The repository (python/flexblade/batch/__main__.py): the package is installed editable from it.
ROOT = pathlib.Path(__file__).resolve().parents[3]


def main(argv=None):
    from .batch import DEFAULT_OUTPUT_INTERVAL, DEFAULT_OUTPUTS, BatchError, run_batch
    from .cases import CaseTableError

    p = argparse.ArgumentParser(prog="python -m flexblade.batch", description=(
        "Run a table of flexblade cases on Dask (a LocalCluster by default, or --scheduler). Writes "
        "DIR/cases/<case>.csv per finished case, DIR/cases/<case>.failed.json per failed case and "
        "DIR/summary.csv; a rerun resumes, skipping the finished cases."))
    p.add_argument("cases", help="CSV table: a 'case' column, one column per FMU parameter or input, optional "
                                 "stop_time and output_interval columns; an empty cell keeps the FMU default")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--fmu", default=str(ROOT / "target" / "fmu" / "flexblade.fmu"),
                   help="the FMU (default: target/fmu/flexblade.fmu of this repository)")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (tcp://host:8786); default: a "
                                       "LocalCluster on this machine")
    p.add_argument("--workers", type=int, default=None,
                   help="LocalCluster worker processes, one thread each (default: the number of cores)")
    p.add_argument("--retry-failed", action="store_true", help="rerun the cases recorded as failed")
    p.add_argument("--output-interval", type=float, default=DEFAULT_OUTPUT_INTERVAL,
                   help="output interval of the cases without an output_interval cell "
                        f"(default {DEFAULT_OUTPUT_INTERVAL} s)")
    p.add_argument("--outputs", default=",".join(DEFAULT_OUTPUTS),
                   help="comma-separated outputs recorded per case; the summary has max |.| and mean of each "
                        f"(default {','.join(DEFAULT_OUTPUTS)})")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    a = p.parse_args(argv)
    if a.workers is not None and a.workers < 1:
        p.error("--workers must be at least 1")
    if not a.output_interval > 0:
        p.error("--output-interval must be > 0")
    outputs = [o.strip() for o in a.outputs.split(",") if o.strip()]
    try:
        report = run_batch(a.cases, a.out, a.fmu, scheduler=a.scheduler, workers=a.workers,
                           retry_failed=a.retry_failed, outputs=outputs, default_output_interval=a.output_interval,
                           progress=not a.no_progress)
    except (CaseTableError, BatchError, OSError) as e:
        print(f"flexblade_batch: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"flexblade_batch: interrupted; {a.out}/summary.csv shows what is done, rerun to resume",
              file=sys.stderr)
        return 130
    print(f"{report['cases']} cases: {report['ok']} ok, {report['failed']} failed, {report['pending']} pending; "
          f"{report['cases_run']} run now in {report['run_seconds']:.1f} s; summary: {a.out}/summary.csv")
    return 0 if report["failed"] == 0 and report["pending"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
