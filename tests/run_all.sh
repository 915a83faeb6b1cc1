#!/usr/bin/env bash
# Runs every test of flexblade: builds the FMU, runs the Rust tests of the whole workspace, then the fmpy
# end-to-end suite (pytest) against target/fmu/flexblade.fmu. Exits non-zero if anything fails, including
# a pytest run that collects no test (pytest's exit code 5).
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
failed=()

# The Python environment installs (network and pip, about 2 minutes on a fresh machine, most of it the
# rosco wheel and its dependencies) while cargo compiles (CPU): started first, waited for before pytest.
venv_log="$(mktemp)"
bash tests/setup_venv.sh > "$venv_log" 2>&1 &
venv_pid=$!
trap 'kill "$venv_pid" 2>/dev/null; rm -f "$venv_log"' EXIT

echo "== building the FMU (cargo run --release -p fmu-build)"
if ! cargo run --release -p fmu-build; then
    echo "run_all: building the FMU failed" >&2
    exit 1
fi

# The tests build with their own profile (Cargo.toml: `fasttest`, release optimizations without LTO,
# parallel code generation); the FMU above and the benchmark keep the release profile.
echo "== cargo test --workspace --profile fasttest"
cargo test --workspace --profile fasttest || failed+=("cargo test")

echo "== python environment (set up alongside the builds)"
if ! wait "$venv_pid"; then
    cat "$venv_log"
    echo "run_all: setting up the Python environment failed" >&2
    exit 1
fi
cat "$venv_log"
rm -f "$venv_log"

echo "== pytest tests/"
"$root/.venv/bin/python" -m pytest tests/ -q -p no:cacheprovider "$@"
rc=$?
if [ "$rc" -eq 5 ]; then
    echo "run_all: pytest collected no test" >&2
    failed+=("pytest (no test collected)")
elif [ "$rc" -ne 0 ]; then
    failed+=("pytest (exit $rc)")
fi

if [ "${#failed[@]}" -ne 0 ]; then
    echo "run_all: FAILED: ${failed[*]}" >&2
    exit 1
fi
echo "run_all: all tests passed"
