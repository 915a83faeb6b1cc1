"""The README runs as it is written (issue 21: "every command in it is run by a test or by the CI script; a
README that drifts is a defect").

- The quick start is exactly the two commands `bash examples/section5.sh` and `bash tests/run_all.sh`.
  The second is what `.ci/run` runs (and what runs this test), so it is not run again here; the first is
  run as written and must leave its CSV and figures in out/.
- Every other ```bash block is run as written, from the repository root, with `bash -e -o pipefail`.
- Every ```python block is run as written, from the repository root, with this interpreter (the venv's).
- Every command the README names inline (`bash ...`, `cargo ...`, `.venv/bin/python ...`, ...) is one of
  those blocks' commands or one that tests/run_all.sh or .ci/run runs.

The blocks use the repository's default paths (target/fmu/flexblade.fmu, .venv, out/), as a user's would;
tests/run_all.sh builds the FMU there before pytest runs.
"""

import os
import re
import subprocess
import sys
import time

import pytest

from conftest import ROOT

README = ROOT / "README.md"
TIMEOUT = 900  # s, per block


def text():
    return README.read_text()


def fenced(lang):
    return [b for b in re.findall(r"^```" + lang + r"\n(.*?)^```", text(), flags=re.M | re.S)]


def commands(block):
    """The block's command lines without comments and blank lines (heredoc bodies included)."""
    out = []
    for line in block.splitlines():
        line = re.sub(r"\s+#.*$", "", line).rstrip()
        if line and not line.startswith("#"):
            out.append(line)
    return out


QUICK_START = ["bash examples/section5.sh", "bash tests/run_all.sh"]


def other_bash_blocks():
    return [b for b in fenced("bash") if commands(b) != QUICK_START]


def run(cmd, **kw):
    env = dict(os.environ)
    env.pop("FLEXBLADE_FMU", None)  # the README's commands use the default FMU path
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=TIMEOUT, **kw)
    assert r.returncode == 0, f"{cmd} exited with {r.returncode}\nstdout:\n{r.stdout[-3000:]}\nstderr:\n{r.stderr[-3000:]}"
    return r


def test_quick_start_is_the_two_commands_and_ci_runs_the_second():
    quick = [b for b in fenced("bash") if commands(b) == QUICK_START]
    assert len(quick) == 1, "the README's quick start must be the block `bash examples/section5.sh` / `bash tests/run_all.sh`"
    assert text().index(quick[0]) < text().index("```python"), "the quick start comes before the examples"
    ci = (ROOT / ".ci" / "run").read_text()
    assert re.search(r"^exec bash tests/run_all\.sh\b", ci, flags=re.M), ".ci/run no longer runs bash tests/run_all.sh"


def test_the_main_job_runs_as_written():
    started = time.time() - 1
    r = run(["bash", "examples/section5.sh"])
    out = ROOT / "out"
    for name in ("section5.csv", "fig8_tip_models.png", "fig9_root_models.png", "fig7_frames_fe.png",
                 "fig7_frames_fixed_fixed.png", "fig7_frames_fixed_free.png"):
        assert (out / name).is_file() and (out / name).stat().st_mtime >= started, f"out/{name} not written\n{r.stdout[-2000:]}"


@pytest.mark.parametrize("block", other_bash_blocks(), ids=lambda b: commands(b)[-1][:60])
def test_bash_example_runs_as_written(block):
    run(["bash", "-e", "-o", "pipefail", "-c", block])


@pytest.mark.parametrize("block", fenced("python"), ids=lambda b: f"python block {fenced('python').index(b) + 1}")
def test_python_example_runs_as_written(block):
    run([sys.executable, "-c", block])


def test_there_are_examples_to_run():
    assert fenced("python"), "the README has no fmpy example"
    others = " ".join(" ".join(commands(b)) for b in other_bash_blocks())
    for what in ("examples/rotor3.py", "-m flexblade.batch", "tests/c_host/host.c"):
        assert what in others, f"the README has no runnable example with {what}"


INLINE_COMMAND = re.compile(r"`((?:bash|cargo|cc|\.venv/bin/python|PYTHONPATH=\S+ \.venv/bin/python|python3?) [^`]+)`")


def test_inline_commands_are_run_somewhere():
    run_here = [c for b in fenced("bash") for c in commands(b)]
    scripts = (ROOT / "tests" / "run_all.sh").read_text() + (ROOT / ".ci" / "run").read_text()
    for cmd in INLINE_COMMAND.findall(text()):
        assert any(cmd in c for c in run_here) or cmd in scripts, (
            f"`{cmd}` is in the README but neither a README block nor tests/run_all.sh or .ci/run runs it")
