"""``python -m experiments.tracking``: the same as ``swarm-tracking``."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
