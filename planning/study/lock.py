"""An exclusive lock on a study folder, so that two writers never share one store.

:func:`folder_lock` holds the lock for the whole of :meth:`planning.Study.run`; a second run
into the same folder (from this process or any other) is refused at once with
:class:`~planning.errors.StoreLocked`, before it reads or writes anything. Readers
(:func:`planning.load_study`, ``catalan-plan report``) take no lock: the writer only appends
whole lines and replaces files atomically, so a reader sees a consistent prefix.

The lock is an advisory lock on the file ``.lock`` in the folder:

- POSIX: :func:`fcntl.flock` (``LOCK_EX | LOCK_NB``). The kernel releases it when the process
  ends, however it ends (``kill -9`` included), so a stale ``.lock`` file is harmless.
- Windows: :func:`msvcrt.locking` on the file's first byte, released by the system likewise.
- Elsewhere (neither module): the ``.lock`` file is created exclusively (``O_EXCL``) holding
  the writer's process id and removed when the run ends. A run that is killed leaves the file;
  the message names it, and deleting it (once no writer is left) unlocks the folder.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path

from planning.errors import StoreLocked

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX
    fcntl = None  # type: ignore[assignment]
try:
    import msvcrt
except ImportError:
    msvcrt = None  # type: ignore[assignment]

__all__ = ["LOCK", "folder_lock"]

#: The lock file's name inside a study folder.
LOCK = ".lock"


def _refuse(path: Path, detail: str) -> StoreLocked:
    msg = (f"{path.parent} is in use by another study run ({detail}); wait for it to finish, "
           f"or write to another folder")
    return StoreLocked(msg)


@contextlib.contextmanager
def folder_lock(folder: Path) -> Iterator[None]:
    """Hold the exclusive lock of ``folder`` (which must exist) for the ``with`` block.

    Raises
    ------
    StoreLocked
        If another run holds it (the message names the folder).

    Examples
    --------
    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> with folder_lock(folder):
    ...     with folder_lock(folder):
    ...         pass
    Traceback (most recent call last):
    ...
    planning.errors.StoreLocked: ... is in use by another study run (lock held on .../.lock); ...
    >>> with folder_lock(folder):  # released on exit
    ...     pass
    """
    path = Path(folder) / LOCK
    if fcntl is None and msvcrt is None:  # pragma: no cover - exotic platforms
        yield from _exclusive_file(path)
        return
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            if fcntl is not None:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            else:  # pragma: no cover - Windows
                msvcrt.locking(fd, msvcrt.LK_NBLCK, 1)
        except OSError:
            raise _refuse(path, f"lock held on {path}") from None
        os.ftruncate(fd, 0)
        os.write(fd, f"{os.getpid()}\n".encode())
        yield
    finally:
        os.close(fd)  # closing releases the lock


def _exclusive_file(path: Path) -> Iterator[None]:  # pragma: no cover - exotic platforms
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    except FileExistsError:
        raise _refuse(path, f"{path} exists; delete it if no run is left") from None
    try:
        os.write(fd, f"{os.getpid()}\n".encode())
        os.close(fd)
        yield
    finally:
        path.unlink(missing_ok=True)
