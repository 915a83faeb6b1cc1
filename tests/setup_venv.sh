#!/usr/bin/env bash
# Creates (once) the Python environment for the fmpy test-suite and the examples: .venv at the repo root.
# Idempotent: re-running it only installs what tests/requirements.txt adds or changes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="$root/.venv"
req="$root/tests/requirements.txt"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
stamp="$venv/.requirements.sha256"
want="$(cat "$req" "$root/python/pyproject.toml" | sha256sum | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$req"
    # The project's own package (python/), editable: its modules are the working tree's.
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --no-deps -e "$root/python"
    echo "$want" > "$stamp"
fi
"$venv/bin/python" -c "import fmpy, numpy, matplotlib, pytest, xdist, dask.distributed, tqdm, fmu_manipulation_toolbox, flexblade.fmi, flexblade.rotor, flexblade.batch, flexblade_batch" 
echo "python environment ready: $venv"
