"""Batch runs of the flexblade FMU on Dask: a table of cases in, one result file per case and a summary out.

    PYTHONPATH=python .venv/bin/python -m flexblade_batch cases.csv --out DIR

See docs/system.md ("Batch runs") and `python -m flexblade_batch --help`.
"""

from .batch import (DEFAULT_OUTPUT_INTERVAL, DEFAULT_OUTPUTS, BatchError, read_meta, read_result, run_batch,
                    statistics)
from .cases import Case, CaseTableError, read_cases

__all__ = ["run_batch", "read_result", "read_meta", "read_cases", "statistics", "Case", "CaseTableError",
           "BatchError", "DEFAULT_OUTPUTS", "DEFAULT_OUTPUT_INTERVAL"]
