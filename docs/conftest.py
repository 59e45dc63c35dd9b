"""The pages' ``>>>`` examples run as doctests in ``make test``; the Sphinx config is not a test."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

# The plug-in modules of the "Extending" tutorial (a family, an optimizer, a collision model, an
# encoding): imported by the page (which registers them, then removes them), never collected on
# their own (importing one twice would register it twice).
sys.path.insert(0, str(Path(__file__).resolve().parent / "tutorials"))
collect_ignore = ["conf.py", "tutorials/height_sequence.py", "tutorials/strict_collision.py",
                  "tutorials/halves_encoding.py", "tutorials/local_search.py"]
