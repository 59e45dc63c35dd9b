"""Registries of named plug-ins: one helper behind every ``register_*`` function of the project.

A :class:`Registry` is a read-only mapping ``name -> entry`` (in registration order) with

- :meth:`~Registry.register` and :meth:`~Registry.unregister` (built-in entries stay; an
  *unregister guard* can refuse an entry that something else still uses);
- :meth:`~Registry.lookup`, whose error names the unknown value and lists the valid choices;
- optional *entry points*: a registry with a ``group`` loads the plug-ins that installed
  distributions declare in that group (``[project.entry-points."catalan.families"]`` in the
  plug-in's ``pyproject.toml``), the first time its choices are listed or a name is missed, so an
  installed plug-in appears in the command lines' choices with no import by the user.

:data:`catalan.FAMILIES` (group ``catalan.families``), :data:`catalan.BIJECTIONS`,
:data:`catalan.AUTOMORPHISMS`, :data:`catalan.LATTICES`, each family's table of
:data:`catalan.STATISTICS`, and in :mod:`planning` :data:`planning.OPTIMIZERS` (group
``planning.optimizers``), :data:`planning.COLLISIONS` (group ``planning.collisions``) and
:data:`planning.ENCODINGS` (group ``planning.encodings``) are registries; :func:`named_adopter`
is the ``adopt`` of each group (the entry point's name must be the object's own name).

Examples
--------
>>> from catalan.plugins import Registry
>>> class UnknownColour(ValueError):
...     pass
>>> colours = Registry("colour", unknown=UnknownColour)
>>> colours.register("red", (255, 0, 0))
(255, 0, 0)
>>> colours.freeze_builtins()
>>> colours.register("teal", (0, 128, 128))
(0, 128, 128)
>>> list(colours), colours["teal"]
(['red', 'teal'], (0, 128, 128))
>>> colours.lookup("blue")
Traceback (most recent call last):
...
catalan.plugins.UnknownColour: unknown colour 'blue'; choose one of red, teal
>>> colours.unregister("teal")
(0, 128, 128)
>>> colours.unregister("red")
Traceback (most recent call last):
...
ValueError: 'red' is a built-in colour and cannot be unregistered
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator, Mapping
from typing import Generic, TypeVar

__all__ = ["PluginWarning", "Registry", "named_adopter"]

V = TypeVar("V")


class PluginWarning(RuntimeWarning):
    """An installed plug-in (an entry point) that failed to load; the others still load."""


class Registry(Mapping[str, V], Generic[V]):
    """A read-only mapping of named entries with registration, built-ins and entry points.

    Parameters
    ----------
    kind : str
        What an entry is, for the messages (``"family"``, ``"bijection"``, ``"optimizer"``).
    unknown : type of Exception
        Raised by :meth:`lookup` and :meth:`unregister` for a name that is not registered (a
        :class:`ValueError` subclass of the package); the message lists the valid names.
    group : str, optional
        The entry-point group whose plug-ins this registry loads (see :meth:`load_entry_points`).
        Loading starts only once the package calls :meth:`enable_entry_points` (at the end of its
        ``__init__``, so that a plug-in can import the package whole).
    adopt : callable, optional
        ``adopt(name, obj)`` registers the object an entry point loads (a family class, an
        optimizer class...) and may validate it; the default is ``register(name, obj)``. An
        object that registered itself on import (a decorator) is not registered twice.
    unknown_message : callable, optional
        ``unknown_message(name, choices)`` builds the error message of an unknown name instead
        of ``"unknown <kind> <name>; choose one of <choices>"``.
    """

    def __init__(self, kind: str, *, unknown: type[Exception] = KeyError, group: str | None = None,
                 adopt: Callable[[str, object], object] | None = None,
                 unknown_message: Callable[[object, list[str]], str] | None = None) -> None:
        self.kind = kind
        self.group = group
        self._unknown = unknown
        self._adopt = adopt
        self._unknown_message = unknown_message
        self._entries: dict[str, V] = {}
        self._builtin: frozenset[str] = frozenset()
        self._guards: list[Callable[[str], str | None]] = []
        self._pending = False  # entry points not yet scanned

    # -- the read-only mapping --------------------------------------------------------------

    def __getitem__(self, name: str) -> V:
        if name not in self._entries:
            self._load()
        return self._entries[name]

    def __contains__(self, name: object) -> bool:
        if name not in self._entries:
            self._load()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        self._load()
        return iter(list(self._entries))

    def __len__(self) -> int:
        self._load()
        return len(self._entries)

    def __repr__(self) -> str:
        return f"<Registry of {len(self._entries)} {self.kind} entries: {', '.join(self._entries)}>"

    # -- lookup and choices -----------------------------------------------------------------

    def choices(self) -> list[str]:
        """The registered names, sorted (plug-ins included)."""
        return sorted(self)

    def lookup(self, name: object) -> V:
        """The entry called ``name``; raises the registry's ``unknown`` error listing the choices."""
        if isinstance(name, str) and name in self:
            return self._entries[name]
        raise self._unknown(self.unknown_message(name))

    def unknown_message(self, name: object) -> str:
        """The message of the error for an unknown ``name``: it names the value and the choices."""
        choices = self.choices()
        if self._unknown_message is not None:
            return self._unknown_message(name, choices)
        shown = repr(name) if len(repr(name)) <= 80 else f"{repr(name)[:77]}..."
        return f"unknown {self.kind} {shown}; choose one of {', '.join(choices) or 'none'}"

    # -- registration -----------------------------------------------------------------------

    def register(self, name: str, entry: V) -> V:
        """Add ``entry`` under ``name`` and return it.

        Registering the same object again under its name is a no-op; another object under a
        taken name raises :class:`ValueError`.
        """
        if not isinstance(name, str) or not name:
            msg = f"a {self.kind} name must be a non-empty string, got {name!r}"
            raise ValueError(msg)
        if self._entries.get(name, entry) is not entry:
            msg = f"the {self.kind} name {name!r} is already registered"
            raise ValueError(msg)
        self._entries[name] = entry
        return entry

    def unregister(self, name: str) -> V:
        """Remove the entry called ``name`` and return it.

        Raises the ``unknown`` error for a name not registered, and :class:`ValueError` for a
        built-in entry or one an unregister guard still needs.
        """
        entry = self.lookup(name)
        if name in self._builtin:
            msg = f"{name!r} is a built-in {self.kind} and cannot be unregistered"
            raise ValueError(msg)
        for guard in self._guards:
            reason = guard(name)
            if reason is not None:
                raise ValueError(reason)
        del self._entries[name]
        return entry

    def add_unregister_guard(self, guard: Callable[[str], str | None]) -> None:
        """Make :meth:`unregister` ask ``guard(name)`` first: a sentence refuses, None allows."""
        self._guards.append(guard)

    def freeze_builtins(self) -> None:
        """Record the entries registered so far as built in (they cannot be unregistered)."""
        self._builtin = frozenset(self._entries)

    def is_builtin(self, name: str) -> bool:
        """Whether ``name`` ships with the package (registered before :meth:`freeze_builtins`)."""
        return name in self._builtin

    @property
    def entries(self) -> Mapping[str, V]:
        """The entries registered so far, without loading entry points (for the package itself)."""
        return self._entries

    # -- entry points -----------------------------------------------------------------------

    def enable_entry_points(self) -> None:
        """Let the registry load its group's plug-ins, lazily (called once the package is imported)."""
        if self.group is not None:
            self._pending = True

    def _load(self) -> None:
        if self._pending:
            self.load_entry_points()

    def load_entry_points(self) -> list[str]:
        """Load the entry points of :attr:`group` not registered yet; return the names added.

        Each entry point names an object (``module:attribute``); it is loaded and adopted under
        the entry point's name. A plug-in that fails to import, or to register, gives a
        :class:`PluginWarning` naming it and the error, and the others still load.
        """
        if self.group is None:
            return []
        from importlib import metadata  # (not on the import path of the package: it is slow)

        self._pending = False
        added = []
        for point in metadata.entry_points(group=self.group):
            try:
                obj = point.load()
                if self._entries.get(point.name) is obj:
                    continue  # loaded before, or registered itself on import
                if self._adopt is not None:
                    self._adopt(point.name, obj)
                else:
                    self.register(point.name, obj)
            except Exception as err:
                warnings.warn(f"the {self.kind} plug-in {point.name!r} ({point.value}, entry point "
                              f"group {self.group}) failed to load: {type(err).__name__}: {err}",
                              PluginWarning, stacklevel=3)
                continue
            added.append(point.name)
        return added


def named_adopter(kind: str, attribute: str, register: Callable[[object], object],
                  error: type[Exception] = ValueError) -> Callable[[str, object], None]:
    """An ``adopt`` for :class:`Registry`: the loaded object's ``attribute`` must be the entry point's name.

    ``register(obj)`` registers an object whose name agrees; otherwise ``error`` names both (and
    the registry turns it into a :class:`PluginWarning`).

    Examples
    --------
    >>> class Thing:
    ...     name = "a"
    >>> adopt = named_adopter("thing", "name", print)
    >>> adopt("b", Thing)
    Traceback (most recent call last):
    ...
    ValueError: the entry point 'b' names <class 'catalan.plugins.Thing'>, whose thing name is 'a'; the two must agree
    """
    def adopt(name: str, obj: object) -> None:
        own = getattr(obj, attribute, None)
        if own != name:
            msg = (f"the entry point {name!r} names {obj!r}, whose {kind} name is {own!r}; the "
                   f"two must agree")
            raise error(msg)
        register(obj)

    return adopt
