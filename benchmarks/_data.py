"""Where the benchmarks find the shared Moving AI maps.

``$CATALAN_MOVINGAI_DIR`` when set (a worktree or a fresh clone elsewhere), else
``../shared/data/movingai`` beside the checkout, the layout of the development machines.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["MOVINGAI"]

#: The folder of the Moving AI ``.map`` and ``.scen`` files (it may not exist).
MOVINGAI = Path(os.environ.get(
    "CATALAN_MOVINGAI_DIR", Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "movingai"))
