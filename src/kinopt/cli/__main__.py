"""``python -m kinopt.cli``."""

import sys

from kinopt.cli import main

sys.exit(main())
