"""The cases table: a CSV file with a `case` column, one column per FMU parameter (or input, held
constant) and the optional `stop_time` and `output_interval` columns.

Every check happens here, before any case runs: an unknown or unsettable column, a missing or repeated
case id, an id that is not a safe file name, or a value that does not parse as its variable's type
(Real, Integer, Boolean, String of the model description) is a `CaseTableError` naming the file, the line
and the column. An empty cell leaves that variable at the FMU's default. Values the FMU itself refuses
(out of range, t2 <= t1, ...) are not checked here: such a case runs and is recorded as failed with the
FMU's logged reason.
"""

import csv
import math
import re
from dataclasses import dataclass, field

RESERVED = ("case", "stop_time", "output_interval")
# Case ids become file names: DIR/cases/<case>.csv.
CASE_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")
_TRUE = {"true", "1", "yes"}
_FALSE = {"false", "0", "no"}


class CaseTableError(ValueError):
    """The cases table cannot be run as written (raised before any case runs)."""


@dataclass
class Case:
    case: str
    params: dict = field(default_factory=dict)  # variable name -> typed value (only the non-empty cells)
    stop_time: float = None  # None: the FMU's default experiment (filled in by run_batch)
    output_interval: float = None  # None: the batch default, 0.02 s (filled in by run_batch)

    def key(self, outputs, fmu_sha256):
        """What a stored result must have been computed from to count as this case's result."""
        return {"params": self.params, "stop_time": self.stop_time, "output_interval": self.output_interval,
                "outputs": list(outputs), "fmu_sha256": fmu_sha256}


def settable_variables(model_description):
    """name -> ModelVariable for the variables a case may set: parameters and inputs."""
    return {v.name: v for v in model_description.modelVariables
            if v.causality in ("parameter", "input") and v.variability != "constant"}


def _typed(text, var):
    if var.type == "Real":
        return float(text)  # ValueError on garbage; NaN and inf go on to the FMU, which refuses them
    if var.type == "Integer":
        if not re.fullmatch(r"[+-]?\d+", text):
            raise ValueError(f"{text!r} is not an integer")
        return int(text)
    if var.type == "Boolean":
        low = text.lower()
        if low in _TRUE:
            return True
        if low in _FALSE:
            return False
        raise ValueError(f"{text!r} is not a Boolean (true/false, 1/0, yes/no)")
    if var.type == "String":
        return text
    raise ValueError(f"variables of type {var.type} are not supported")


def _positive_time(text):
    value = float(text)
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{text!r} must be a finite time > 0")
    return value


def read_cases(path, model_description):
    """Reads and checks the cases table; returns the list of `Case` in table order."""
    variables = settable_variables(model_description)
    every = {v.name: v for v in model_description.modelVariables}
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            raise CaseTableError(f"{path}: the cases table is empty (it needs a header with a 'case' column)")
        seen = set()
        for col in header:
            if col in seen:
                raise CaseTableError(f"{path}, line 1: column {col!r} appears twice")
            seen.add(col)
            if col in RESERVED or col in variables:
                continue
            if col in every:
                v = every[col]
                raise CaseTableError(f"{path}, line 1: column {col!r} is a{'n' if v.causality[0] in 'aeiou' else ''} "
                                     f"{v.causality} of the FMU and cannot be set; a column must be a parameter "
                                     f"or an input, or one of {', '.join(RESERVED)}")
            raise CaseTableError(f"{path}, line 1: column {col!r} is not a variable of the FMU "
                                 f"(nor one of {', '.join(RESERVED)})")
        if "case" not in header:
            raise CaseTableError(f"{path}, line 1: no 'case' column")
        cases, ids = [], {}
        for row in reader:
            line = reader.line_num
            if not any(cell.strip() for cell in row):
                continue  # blank line
            if len(row) != len(header):
                raise CaseTableError(f"{path}, line {line}: {len(row)} cells for {len(header)} columns")
            cells = dict(zip(header, (c.strip() for c in row)))
            cid = cells["case"]
            if not CASE_ID.match(cid):
                raise CaseTableError(f"{path}, line {line}, column 'case': {cid!r} is not a valid case id "
                                     "(letters, digits, '_', '.', '+', '-'; it names the result file)")
            if cid in ids:
                raise CaseTableError(f"{path}, line {line}, column 'case': case {cid!r} repeats line {ids[cid]}")
            ids[cid] = line
            case = Case(cid)
            for col, text in cells.items():
                if col == "case" or text == "":
                    continue
                try:
                    if col in ("stop_time", "output_interval"):
                        setattr(case, col, _positive_time(text))
                    else:
                        case.params[col] = _typed(text, variables[col])
                except ValueError as e:
                    kind = "Real" if col in RESERVED else variables[col].type
                    raise CaseTableError(f"{path}, line {line}, column {col!r} (case {cid!r}, {kind}): {e}") from None
            cases.append(case)
    if not cases:
        raise CaseTableError(f"{path}: the cases table has no case")
    return cases


