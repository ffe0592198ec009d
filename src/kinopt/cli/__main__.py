"""``python -m kinopt.cli``."""

import sys

from kinopt.cli import main

if __name__ == "__main__":  # (not when kinopt.warmup's spawned workers import it)
    sys.exit(main())
