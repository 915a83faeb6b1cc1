"""flexblade's Python side: helpers for driving the flexblade FMU with fmpy (`flexblade.fmi`), the
three-blade rotor master (`flexblade.rotor`) and the batch runner (`flexblade.batch`).

Installed editable into the project's `.venv` by `tests/setup_venv.sh` (`pip install -e python`).
"""
