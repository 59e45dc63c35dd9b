"""``python -m catalan``: the ``catalan`` command line (:mod:`catalan.cli`), without the script."""

import sys

from catalan.cli import main

if __name__ == "__main__":
    sys.exit(main())
