"""The limits: work whose result cannot fit, or that cannot finish soon, is refused before it starts.

Two limits, each checked from the arguments before any work starts, without computing the big
numbers themselves:

- the **memory limit**, :func:`get_memory_limit` bytes (2 GiB by default, changed with
  :func:`set_memory_limit`), bounds what a function builds: its result or its largest work
  array. Over it, :class:`~catalan.TooLarge` (a :class:`ValueError` and a :class:`MemoryError`);
- the **work limit**, :func:`get_work_limit` work units (``3 * 10**10`` by default, changed
  with :func:`set_work_limit`), bounds how long it runs. A work unit is about a nanosecond of
  CPU (each model below was calibrated on a 2-core x86-64 machine of 2026 so that the measured
  CPU time, in ns, stayed under the estimate, mostly by factors of 1.1 to 5:
  ``benchmarks/bench_work_limits.py``), so the default is about 30 s. On a crowded machine CPU
  time itself grows (single :func:`~catalan.verify` checks ran up to twice as long from one
  run to another; ``docs/ranking.rst``). Over it, :class:`~catalan.TooMuchWork` (a :class:`~catalan.TooLarge`).

The messages give the estimate, the limit and how to raise it. The estimates are **upper
bounds**: for the memory limit each has a test holding the peak (tracemalloc) under it
(``tests/catalan/test_limits_upper_bounds.py``), so what is refused would not have fit; for the
work limit they are upper bounds of the CPU time measured where they were calibrated (another
machine may be faster or slower by a constant factor: raise or lower the limit).

.. list-table:: The memory estimates (bytes, upper bounds)
   :header-rows: 1
   :widths: 40 60

   * - operation
     - memory estimate
   * - ``count``, :func:`~catalan.catalan_number`
     - :func:`~catalan.numbers.catalan_number_bytes`: the prime sieve and the product tree of
       Legendre's formula (measured peak/estimate 0.55)
   * - :func:`~catalan.ballot_number`, :func:`~catalan.narayana_number`
     - :func:`~catalan.numbers.ballot_number_bytes`,
       :func:`~catalan.numbers.narayana_number_bytes`: the same sieve and tree where they beat
       :func:`math.comb`, else :func:`~catalan.numbers.binomial_bytes` (``math.comb``'s peak)
   * - one object of size ``n`` (``unrank``, ``iterate`` in any order, ``sample``,
       ``iter_dyck_gray``, ...)
     - :func:`object_bytes`: ``400 n + 1024`` bytes (the worst family measured,
       triangulations, peaks at 310 bytes a size unit at n = 20,000), plus :data:`TABLE_BYTES`
       once (cached tables)
   * - ``sample(..., size=k)``
     - ``k`` objects
   * - ``sample_array(n, size=k)``
     - ``(2n + 1) k`` bytes (``uint8`` rows)
   * - the array functions (:mod:`catalan.orders.arrays`)
     - the array (``8`` bytes a word packed, ``2n + 8`` as bits)
   * - :func:`~catalan.ascii_art`
     - ``12`` bytes a character cell of the picture
   * - :func:`~catalan.to_png`
     - ``4`` bytes a pixel

.. list-table:: The work estimates (work units, upper bounds)
   :header-rows: 1
   :widths: 40 60

   * - operation
     - work estimate
   * - ``count``, :func:`~catalan.catalan_number`
     - :func:`~catalan.numbers.catalan_number_work`: ``n ** 1.6 / 4`` (Karatsuba products of
       the ``2n``-bit result)
   * - :func:`~catalan.ballot_number`, :func:`~catalan.narayana_number`
     - :func:`~catalan.numbers.ballot_number_work`,
       :func:`~catalan.numbers.narayana_number_work`: ``100 m`` for the sieve of ``m`` plus the
       product tree's ``(b / 2) ** 1.6 / 4`` for a ``b``-bit result, or
       :func:`~catalan.numbers.binomial_work`'s ``4 b ** 1.7`` by :func:`math.comb`
   * - ``unrank``, ``rank``, ``iterate(start=...)``
     - :func:`rank_work`: ``2 n ** 2 + 10**6`` (O(n) operations on ``2n``-bit integers)
   * - :func:`~catalan.draw`, :func:`~catalan.to_svg`, :func:`~catalan.to_png`,
       :func:`~catalan.display.drawing.render`
     - :func:`~catalan.display.drawing_work.drawing_work`: the lines, patches, texts and
       markers the family's drawer makes, counted from the object, each weighed for the format
       (0.02 to 7 ms of CPU); a drawer registered by a user, :func:`display_work`'s
       ``5 * 10**6`` units a size unit
   * - :func:`~catalan.to_latex`
     - ``5 * 10**4`` units a size unit (TikZ text)
   * - :func:`~catalan.verify`
     - :func:`~catalan.bijections.verify.verify_work`: each check's own calibrated units an
       object and size unit (3,500 to 33,500), summed over the checks (memory: ``2 C_n``
       objects)

An enumeration (``iterate``) is lazy: it yields ``catalan_number(n)`` objects one by one, and
stops when the caller does, so it is not refused for its length. The statistics' recurrences and
enumerations have their own limits (:mod:`catalan.statistics.distributions`): every recurrence
of :data:`~catalan.statistics.recurrences.RECURRENCES` (areas, heights, local counts, first
returns, leaves, the Narayana and ballot rows) and Haglund's q,t recurrence has a work
estimate (:data:`~catalan.statistics.recurrences.RECURRENCE_WORK`) checked before it starts.

>>> from catalan import TooLarge, unrank
>>> unrank("dyck_path", 10**9, 0)
Traceback (most recent call last):
...
catalan.errors.TooLarge: an object of size 1,000,000,000 would need an estimated 400,000,132,096 bytes (372.5 GiB), over the memory limit of 2,147,483,648 bytes (2.0 GiB); raise it with catalan.set_memory_limit
>>> unrank("dyck_path", 10**6, 0)
Traceback (most recent call last):
...
catalan.errors.TooMuchWork: unranking at size 1,000,000 would take an estimated 2,000,001,000,000 work units (about 33 min of CPU), over the work limit of 30,000,000,000 units (about 30.0 s); raise it with catalan.set_work_limit
"""

from __future__ import annotations

from catalan._checks import check_size
from catalan.errors import TooLarge, TooMuchWork

__all__ = [
    "DEFAULT_MEMORY_LIMIT",
    "DEFAULT_WORK_LIMIT",
    "TABLE_BYTES",
    "check_display",
    "check_fits",
    "check_object_size",
    "check_work",
    "display_work",
    "get_memory_limit",
    "get_work_limit",
    "human_bytes",
    "human_work",
    "object_bytes",
    "rank_work",
    "set_memory_limit",
    "set_work_limit",
]

#: The memory limit when none is set: 2 GiB.
DEFAULT_MEMORY_LIMIT = 2 * 1024**3
_limit = [DEFAULT_MEMORY_LIMIT]
#: The work limit when none is set, in work units (about a nanosecond of CPU each): about 30 s.
DEFAULT_WORK_LIMIT = 30 * 10**9
_work_limit = [DEFAULT_WORK_LIMIT]


def get_memory_limit() -> int:
    """Return the largest result, in bytes, that a function of :mod:`catalan` may build (default 2 GiB).

    >>> get_memory_limit() > 0
    True
    """
    return _limit[0]


def set_memory_limit(nbytes: int | None) -> int:
    """Set the memory limit in bytes (``None`` restores 2 GiB); return the old one.

    Examples
    --------
    >>> from catalan import enumerate_array, set_memory_limit
    >>> old = set_memory_limit(1000)
    >>> enumerate_array("dyck_path", 10)
    Traceback (most recent call last):
    ...
    catalan.orders.arrays.ArrayTooLarge: the 16,796 words of size 10 take 134,368 bytes (131.2 KiB) as packed uint64, over the memory limit of 1,000 bytes (1000 B); raise it with catalan.set_memory_limit
    >>> _ = set_memory_limit(old)
    """
    old = _limit[0]
    _limit[0] = DEFAULT_MEMORY_LIMIT if nbytes is None else check_size(nbytes, "nbytes")
    return old


def human_bytes(nbytes: int) -> str:
    """``nbytes`` in the largest binary unit below it, e.g. ``'1.5 KiB'``.

    >>> human_bytes(1536), human_bytes(10), human_bytes(3 * 1024**5), human_bytes(10**400)
    ('1.5 KiB', '10 B', '3.0 PiB', 'about 10^384 PiB')
    """
    if nbytes >= 1024**5 * 10**15:  # beyond a float's exact range: say its order of magnitude
        return f"about 10^{len(str(nbytes // 1024**5)) - 1} PiB"
    value = float(nbytes)
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if value < 1024:
            return f"{value:.0f} {unit}" if unit == "B" else f"{value:.1f} {unit}"
        value /= 1024
    return f"{value:.1f} PiB"


def check_fits(need: int, what: str, error: type[TooLarge] = TooLarge) -> None:
    """Raise ``error`` if ``need`` bytes are over the limit; ``what`` says what takes them.

    >>> check_fits(10, "ten bytes")
    >>> check_fits(10**12, "a terabyte")
    Traceback (most recent call last):
    ...
    catalan.errors.TooLarge: a terabyte would need an estimated 1,000,000,000,000 bytes (931.3 GiB), over the memory limit of 2,147,483,648 bytes (2.0 GiB); raise it with catalan.set_memory_limit
    """
    limit = _limit[0]
    if need > limit:
        # the decimal exponent from the bit length: str() of a huge integer is refused by CPython
        shown = f"{need:,}" if need < 10**60 else f"about 10^{int(need.bit_length() * 0.30103)}"
        msg = (f"{what} would need an estimated {shown} bytes ({human_bytes(need)}), over the memory limit "
               f"of {limit:,} bytes ({human_bytes(limit)}); raise it with catalan.set_memory_limit")
        raise error(msg)


#: The bytes of the tables a first call caches (ballot tables of small sizes, a family's
#: constants), counted once by :func:`check_object_size`: 128 KiB.
TABLE_BYTES = 128 * 1024


def object_bytes(n: int) -> int:
    """An upper bound on the bytes one object of size ``n`` takes, and on the peak of building it.

    ``400 n + 1024``: the worst family measured (triangulations: their diagonals as pairs in a
    tuple, built through the Dyck word and a stack) peaks at 310 bytes a size unit at
    n = 20,000 and 231 at n = 100,000 (tracemalloc, ``unrank``); the 1024 bytes are the
    object's header, its tuples' headers and the reference that holds it.

    >>> object_bytes(10)
    5024
    """
    return 400 * n + 1024


def check_object_size(n: object, count: int = 1) -> int:
    """Return ``n`` checked as a size, refusing a size whose ``count`` objects cannot fit.

    >>> check_object_size(1000)
    1000
    >>> check_object_size(10**6, count=10**6)
    Traceback (most recent call last):
    ...
    catalan.errors.TooLarge: 1,000,000 objects of size 1,000,000 would need an estimated 400,001,024,131,072 bytes (363.8 TiB), over the memory limit of 2,147,483,648 bytes (2.0 GiB); raise it with catalan.set_memory_limit
    """
    n = check_size(n, "n")
    what = f"an object of size {n:,}" if count == 1 else f"{count:,} objects of size {n:,}"
    check_fits(count * object_bytes(n) + TABLE_BYTES, what)
    return n


# -- the work limit ------------------------------------------------------------------------------
def get_work_limit() -> int:
    """Return the most work, in work units (about a nanosecond of CPU each), a call may start.

    >>> get_work_limit() == DEFAULT_WORK_LIMIT
    True
    """
    return _work_limit[0]


def set_work_limit(units: int | None) -> int:
    """Set the work limit in work units (``None`` restores ``3 * 10**10``, about 30 s); return the old one.

    Examples
    --------
    >>> from catalan import set_work_limit, unrank
    >>> old = set_work_limit(10**6)
    >>> unrank("dyck_path", 1000, 0)
    Traceback (most recent call last):
    ...
    catalan.errors.TooMuchWork: unranking at size 1,000 would take an estimated 3,000,000 work units (about 3.0 ms of CPU), over the work limit of 1,000,000 units (about 1.0 ms); raise it with catalan.set_work_limit
    >>> _ = set_work_limit(old)
    """
    old = _work_limit[0]
    _work_limit[0] = DEFAULT_WORK_LIMIT if units is None else check_size(units, "units")
    return old


def human_work(units: int) -> str:
    """``units`` as a CPU time at a nanosecond a unit, e.g. ``'about 2.5 min'``.

    >>> human_work(1500), human_work(3 * 10**9), human_work(10**12), human_work(10**30)
    ('about 1.5 us', 'about 3.0 s', 'about 17 min', 'about 10^13 years')
    """
    if units >= 10**26:  # beyond what a float shows well: the order of magnitude in years
        return f"about 10^{int(units.bit_length() * 0.30103) - 17} years"
    seconds = units / 1e9
    for unit, size in (("years", 3.15576e7), ("days", 86400.0), ("h", 3600.0), ("min", 60.0)):
        if seconds >= size:
            value = seconds / size
            return f"about {value:.0f} {unit}" if value >= 10 else f"about {value:.1f} {unit}"
    for unit, size in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if seconds >= size:
            return f"about {seconds / size:.1f} {unit}"
    return f"about {units} ns"


def check_work(units: int, what: str, error: type[TooLarge] = TooMuchWork) -> None:
    """Raise ``error`` if ``units`` of work are over the work limit; ``what`` says what they do.

    >>> check_work(10, "ten steps")
    >>> check_work(10**12, "a long walk")
    Traceback (most recent call last):
    ...
    catalan.errors.TooMuchWork: a long walk would take an estimated 1,000,000,000,000 work units (about 17 min of CPU), over the work limit of 30,000,000,000 units (about 30.0 s); raise it with catalan.set_work_limit
    """
    limit = _work_limit[0]
    if units > limit:
        shown = f"{units:,}" if units < 10**60 else f"about 10^{int(units.bit_length() * 0.30103)}"
        msg = (f"{what} would take an estimated {shown} work units ({human_work(units)} of CPU), "
               f"over the work limit of {limit:,} units ({human_work(limit)}); raise it "
               f"with catalan.set_work_limit")
        raise error(msg)


def rank_work(n: int) -> int:
    """Work units of ranking or unranking one object of size ``n``: ``2 n**2 + 10**6``.

    O(n) multiplications and exact divisions of a ``2n``-bit integer by small ones (see
    :mod:`catalan.orders.ranking`): measured 10.1 s of CPU at n = 10^5 and 0.92 s at
    3 * 10^4 (estimates 20 s and 1.8 s).

    >>> rank_work(1000)
    3000000
    """
    return 2 * n * n + 10**6


#: Work units a size unit of a drawing costs: through matplotlib (:func:`~catalan.draw`,
#: :func:`~catalan.to_svg`, :func:`~catalan.to_png`) and as TikZ text (:func:`~catalan.to_latex`).
DISPLAY_UNIT_WORK = {"matplotlib": 5_000_000, "tikz": 50_000}


def display_work(n: int, kind: str = "matplotlib") -> int:
    """Work units of drawing an object of size ``n``: ``5 * 10**6 n + 10**9`` through matplotlib,
    ``5 * 10**4 n + 10**7`` as TikZ text (``kind="tikz"``).

    The matplotlib figure is the estimate of a drawer registered by a user, whose elements the
    package cannot count (its own drawers are counted element by element:
    :func:`catalan.display.drawing_work.drawing_work`); Young tableaux, a box and a number per
    cell, took 3.2 s of CPU for :func:`~catalan.to_svg` at n = 1000. The TikZ text took 0.01 s
    at n = 1000.

    >>> display_work(10), display_work(10, "tikz")
    (1050000000, 10500000)
    """
    if kind == "tikz":
        return DISPLAY_UNIT_WORK["tikz"] * n + 10**7
    return DISPLAY_UNIT_WORK["matplotlib"] * n + 10**9


def check_display(n: int, what: str, kind: str = "matplotlib") -> None:
    """Refuse, before any artist is made, a drawing of a size-``n`` object over the work limit."""
    check_work(display_work(n, kind), f"{what} of an object of size {n:,}")
