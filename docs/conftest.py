"""The pages' ``>>>`` examples run as doctests in ``make test``; the Sphinx config is not a test."""

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

# The family module of the "Extending" tutorial: imported by the page (which registers it, then
# removes it), never collected on its own (importing it twice would register the family twice).
sys.path.insert(0, str(Path(__file__).resolve().parent / "tutorials"))
collect_ignore = ["conf.py", "tutorials/height_sequence.py", "tutorials/strict_collision.py",
                  "tutorials/halves_encoding.py"]
