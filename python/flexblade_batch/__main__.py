"""`python -m flexblade_batch`: the same command as `python -m flexblade.batch`."""

import sys

from flexblade.batch.__main__ import main

if __name__ == "__main__":
    sys.exit(main())
