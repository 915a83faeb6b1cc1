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
# The FMU builds (release profile) while the Rust tests build and run (their own profile, Cargo.toml's
# `fasttest`: release optimizations without LTO, parallel code generation; cargo locks each profile's
# directory apart). The release build's single code-generation unit and LTO leave a core idle for much
# of it: one after the other the two took 3 min 47 s and 3 min 35 s of CI's time.
# One cargo call for the library (flexblade-fmu) and the packager first, so that the library's LTO
# link and the packager's run side by side; `cargo run -p fmu-build` alone builds the packager, which
# then builds the library, one after the other (CI's 561 s run: 51 s for that second build).
fmu_log="$(mktemp)"
(cargo build --release -p flexblade-fmu -p fmu-build && cargo run --release -p fmu-build) > "$fmu_log" 2>&1 &
fmu_pid=$!
trap 'kill "$venv_pid" "$fmu_pid" 2>/dev/null; rm -f "$venv_log" "$fmu_log"' EXIT

# `--tests`: the test targets only. Plain `cargo test` also builds every example, and cargo schedules
# them before the solver test crate, which then waits for a core; they are built next, on their own.
echo "== cargo test --workspace --profile fasttest --tests (the FMU builds alongside)"
cargo test --workspace --profile fasttest --tests || failed+=("cargo test")
echo "== the examples compile (cargo build --workspace --profile fasttest --examples)"
cargo build --workspace --profile fasttest --examples || failed+=("cargo build --examples")

echo "== building the FMU (cargo build --release -p flexblade-fmu -p fmu-build, cargo run --release -p fmu-build)"
if ! wait "$fmu_pid"; then
    cat "$fmu_log"
    echo "run_all: building the FMU failed" >&2
    exit 1
fi
cat "$fmu_log"

echo "== python environment (set up alongside the builds)"
if ! wait "$venv_pid"; then
    cat "$venv_log"
    echo "run_all: setting up the Python environment failed" >&2
    exit 1
fi
cat "$venv_log"
rm -f "$venv_log"

# On every core (pytest-xdist), tests handed out as workers free up (`worksteal`: the suite's long tests
# are few). Each worker is its own process, as the ROSCO controller needs (its state is per process).
# Serially the suite took 97 s on this 2-core machine; on two workers 56-64 s (21 Dec 2026).
echo "== pytest tests/ (on every core)"
"$root/.venv/bin/python" -m pytest tests/ -q -p no:cacheprovider -n auto --dist worksteal "$@"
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
