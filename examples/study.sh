#!/usr/bin/env bash
# The study (issue 5): builds the study example, runs every configuration in process (sections 1-3 and 5;
# out/study/*.csv, the load around the run in load.txt), sets up the Python environment and draws the
# charts (out/study/*.png, summary.md, auto_verdict.csv); then builds the FMU and reproduces the paper's
# Figs. 7-9 through fmpy for the FE, fixed-fixed and fixed-free models (section 4, examples/section5.py:
# fig7_frames_*.png/csv, fig8_tip_models.png, fig9_root_models.png, models.csv, section5.csv).
# Arguments go to the study example, e.g. `frame_update_tol=1e-3`, `sections=pareto,scaling`,
# `repeats=5`, `out=out/study-1mm` (see the header of examples/study.rs).
# Last, the whole robustness matrix (issue 18; tests/solver/robustness.rs: 5 scenes x 4 models x 3
# integrators, the fast rotation to 40 s), its cells in $out/robustness.txt; it fails the study if a cell fails.
# Takes about 6-7 minutes on 2 cores (the timed sections run on one thread, the stability map on two).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="out/study"
for a in "$@"; do
    case "$a" in out=*) out="${a#out=}" ;; esac
done
cargo build --release --example study
mkdir -p "$out"
# The machine's load around the timed run (the times are thread CPU times, but a loaded machine still
# shares caches and cores); study.py writes it into summary.md.
echo "before: $(uptime)" > "$out/load.txt"
target/release/examples/study "$@"
echo "after: $(uptime)" >> "$out/load.txt"
bash tests/setup_venv.sh
"$root/.venv/bin/python" examples/study.py --dir "$out"
cargo run --release -p fmu-build
"$root/.venv/bin/python" examples/section5.py --out "$out"
cargo test --profile fasttest --test solver whole_matrix -- --ignored --nocapture --test-threads 1 | tee "$out/robustness.txt"
