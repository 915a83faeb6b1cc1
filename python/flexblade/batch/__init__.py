"""Batch runs of the flexblade FMU on Dask: a table of cases in, one result file per case and a summary out.

    .venv/bin/python -m flexblade.batch cases.csv --out DIR

(`python -m flexblade_batch` is the same command.) See docs/system.md ("Batch runs") and
`python -m flexblade.batch --help`.
"""

from .batch import (DEFAULT_OUTPUT_INTERVAL, DEFAULT_OUTPUTS, BatchError, read_meta, read_result, run_batch,
                    statistics)
from .cases import Case, CaseTableError, read_cases

__all__ = ["run_batch", "read_result", "read_meta", "read_cases", "statistics", "Case", "CaseTableError",
           "BatchError", "DEFAULT_OUTPUTS", "DEFAULT_OUTPUT_INTERVAL"]
