"""numba kernels compiled on first use: importing a module that defines them does not import numba.

``@njit(cache=True, nogil=True)`` here stands for ``@numba.njit(cache=True, nogil=True)``. The
decorated function stays a plain function behind a small stand-in until the first call of any
kernel of its module; that call imports numba and puts ``numba.njit(**options)(function)`` in
place of every stand-in of the module, so kernels calling each other find compiled functions,
and the module's own code calls the compiled ones directly from then on. A kernel imported from
another module (``from planning.search.backbone import sight_kernel``) is a stand-in of the
importing module too, and compiled there. The compiled code and numba's on-disk cache (keyed by
the function's file, name and line) are the same as with the decorator applied on import.

Why: importing numba costs about 0.3 s of CPU per process (more on a loaded machine), and most
processes that import :mod:`planning` (a study's spawned workers, ``catalan-plan study`` and
``report``) never run a kernel.

>>> import math
>>> @njit(cache=False)
... def hypot(x, y):
...     return math.sqrt(x * x + y * y)
>>> type(hypot).__name__
'LazyKernel'
>>> hypot(3.0, 4.0)
5.0
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

__all__ = ["LazyKernel", "njit"]

_LOCK = threading.Lock()


class LazyKernel:
    """A function to be compiled with ``numba.njit(**options)`` on the first call of its module."""

    def __init__(self, func: Callable[..., Any], options: dict[str, Any]) -> None:
        self.__wrapped__ = func
        self.__name__ = func.__name__
        self.__qualname__ = func.__qualname__
        self.__doc__ = func.__doc__
        self.options = options

    def __call__(self, *args: Any) -> Any:
        return compile_kernels(self.__wrapped__.__globals__)[self.__name__](*args)

    def __repr__(self) -> str:
        return f"<numba kernel {self.__qualname__}, compiled on first use>"


def compile_kernels(namespace: dict[str, Any]) -> dict[str, Any]:
    """Replace every :class:`LazyKernel` of a module's ``namespace`` by its numba function."""
    with _LOCK:
        lazy = {name: kernel for name, kernel in namespace.items()
                if isinstance(kernel, LazyKernel)}
        if lazy:
            import numba

            for name, kernel in lazy.items():
                namespace[name] = numba.njit(**kernel.options)(kernel.__wrapped__)
    return namespace


def njit(**options: Any) -> Callable[[Callable[..., Any]], LazyKernel]:
    """``numba.njit(**options)``, applied on the first call of a kernel of the module."""
    return lambda func: LazyKernel(func, options)
