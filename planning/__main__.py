"""``python -m planning``: the ``catalan-plan`` command line (:mod:`planning.cli`)."""

import sys

from planning.cli import main

if __name__ == "__main__":
    sys.exit(main())
