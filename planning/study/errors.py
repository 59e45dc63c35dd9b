"""The errors of :mod:`planning.study` (defined in :mod:`planning.errors`; old import path)."""

from __future__ import annotations

from planning.errors import ConfigMismatch, StoreError, StudyError

__all__ = ["ConfigMismatch", "StoreError", "StudyError"]
