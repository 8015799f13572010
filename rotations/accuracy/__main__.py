"""``python -m rotations.accuracy``: see :mod:`rotations.accuracy.cli`."""
import sys

from .cli import main

sys.exit(main())
