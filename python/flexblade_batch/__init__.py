"""`flexblade_batch`, the batch runner's first name: the same as `flexblade.batch`."""

from flexblade.batch import *  # noqa: F401,F403
from flexblade.batch import __all__  # noqa: F401
