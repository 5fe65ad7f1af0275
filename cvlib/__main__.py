"""``python -m cvlib``: the same as the ``cvlib`` command."""
import sys

from .cli import main

sys.exit(main())
