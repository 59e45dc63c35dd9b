"""Progress of long work on stderr (:mod:`catalan.progress`, shared by both packages)."""

from catalan.progress import LINE_INTERVAL, LineProgress, progress, tracked

__all__ = ["LINE_INTERVAL", "LineProgress", "progress", "tracked"]
