"""`flexblade_fmi`, the helpers' first name: the same as `flexblade.fmi`."""

from flexblade.fmi import logger_callbacks, set_values  # noqa: F401
