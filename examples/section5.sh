#!/usr/bin/env bash
# The main job: builds the FMU, sets up the Python environment and runs the paper's Section 5 scene
# through fmpy, writing out/section5.csv and the plots out/tip_x1.png, out/root_force.png and
# out/frame_omega.png (the paper's Figs. 7-9). Extra arguments go to examples/section5.py.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# The FMU's library and its packager in one cargo call, so that their two LTO links run side by side.
cargo build --release -p flexblade-fmu -p fmu-build
cargo run --release -p fmu-build
bash tests/setup_venv.sh
"$root/.venv/bin/python" examples/section5.py "$@"
