"""The registry of named bijections, the bijection graph and :func:`convert`.

A :class:`Bijection` is a pair of mutually inverse maps between two families. The registry is
kept as a :class:`networkx.DiGraph` whose nodes are family names and whose edges carry, in both
directions, the default bijection between the two families (``name``, ``cost``, ``direction``)
and the names of all registered bijections between them (``names``). :func:`convert` composes the
cheapest chain of default bijections (Dijkstra on ``cost``) or follows a named route.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from itertools import pairwise
from typing import TYPE_CHECKING, Any

from catalan.errors import ArgumentTypeError, CatalanError, InvalidArgument
from catalan.families import FAMILIES, CatalanObject, family_class
from catalan.families._base import set_service
from catalan.families._registry import add_unregister_guard
from catalan.plugins import Registry

if TYPE_CHECKING:
    import networkx as nx
    from matplotlib.axes import Axes

__all__ = [
    "BIJECTIONS",
    "Bijection",
    "InvalidRoute",
    "UnknownBijection",
    "bijection_graph",
    "convert",
    "draw_bijection_graph",
    "freeze_builtin_bijections",
    "get_bijection",
    "register_bijection",
    "unregister_bijection",
]


class UnknownBijection(CatalanError, ValueError):
    """A bijection name that is not registered in :data:`BIJECTIONS`."""


class InvalidRoute(CatalanError, ValueError):
    """A ``via`` route of :func:`convert` that is not a path of the bijection graph."""


@dataclass(frozen=True, slots=True)
class Bijection:
    """A named pair of mutually inverse maps ``forward: source -> target`` and ``inverse``.

    Attributes
    ----------
    name : str
        Unique name, after the decomposition where there is one (``"1L0R"``).
    source, target : str
        Family names (keys of :data:`catalan.FAMILIES`).
    forward, inverse : callable
        ``forward(x)`` maps a ``source`` object to a ``target`` object; ``inverse`` undoes it.
    cost : float
        Relative cost per element used to choose the cheapest chain in :func:`convert`.
    convention : str
        One sentence stating the decomposition or convention (the forward map's docstring gives
        the details).
    reference : str
        Where the bijection is described in the literature.
    default : bool
        Whether :func:`convert` may use it when no route is named; between two families at most
        one bijection is the default.

    Examples
    --------
    >>> import catalan
    >>> b = catalan.BIJECTIONS["1L0R"]
    >>> b.source, b.target
    ('binary_tree', 'dyck_path')
    >>> str(b(catalan.BinaryTree.parse("[[.,.],.]")))
    '1100'
    >>> str(b.inverse(catalan.DyckPath.parse("1100")))
    '[[.,.],.]'
    """

    name: str
    source: str
    target: str
    forward: Callable[[Any], Any]
    inverse: Callable[[Any], Any]
    cost: float = 1.0
    convention: str = ""
    reference: str = ""
    default: bool = True

    def __call__(self, obj: Any) -> Any:
        """Apply the forward map."""
        return self.forward(obj)

    def reversed(self) -> Bijection:
        """The same bijection read backwards: ``inverse`` becomes ``forward``.

        >>> import catalan
        >>> catalan.BIJECTIONS["contour"].reversed().source
        'dyck_path'
        """
        return Bijection(self.name, self.target, self.source, self.inverse, self.forward,
                         self.cost, self.convention, self.reference, self.default)


#: Read-only mapping from each bijection name to its :class:`Bijection`, in registration order.
BIJECTIONS: Registry[Bijection] = Registry("bijection", unknown=UnknownBijection)
_BIJECTIONS = BIJECTIONS.entries  # the live table, read by the graph code below

_GRAPH: list[Any] = [None]  # the cached DiGraph, rebuilt after each registration
_ROUTES: dict[tuple[str, str], tuple[Callable[[Any], Any], ...]] = {}
_PATHS: dict[tuple[str, str], list[str]] = {}
# convert's fast path: (type of the object, target as given) -> the default chain of maps
_FAST: dict[tuple[type, Any], tuple[Callable[[Any], Any], ...]] = {}


def _invalidate() -> None:
    """Forget the cached graph, routes and chains after the registry changed."""
    _GRAPH[0] = None
    _ROUTES.clear()
    _PATHS.clear()
    _FAST.clear()


def register_bijection(bijection: Bijection) -> Bijection:
    """Add a bijection to :data:`BIJECTIONS` and to the graph.

    Raises
    ------
    ValueError
        If the name is taken, a family is unknown, or it is a second default bijection between
        the same two families (in either direction).
    """
    if not isinstance(bijection, Bijection):
        msg = f"register_bijection expects a Bijection, got {type(bijection).__name__}"
        raise ArgumentTypeError(msg)
    if bijection.name in _BIJECTIONS:
        msg = f"the bijection name {bijection.name!r} is already registered"
        raise InvalidArgument(msg)
    for end in (bijection.source, bijection.target):
        family_class(end)  # raises UnknownFamily, listing the families
    if bijection.source == bijection.target:
        msg = f"bijection {bijection.name!r} maps {bijection.source!r} to itself; the graph has no loops"
        raise InvalidArgument(msg)
    if bijection.default:
        pair = {bijection.source, bijection.target}
        for other in _BIJECTIONS.values():
            if other.default and {other.source, other.target} == pair:
                msg = (f"{other.name!r} is already the default bijection between "
                       f"{bijection.source!r} and {bijection.target!r}; register "
                       f"{bijection.name!r} with default=False")
                raise InvalidArgument(msg)
    BIJECTIONS.register(bijection.name, bijection)
    _invalidate()
    return bijection


def unregister_bijection(name: str) -> Bijection:
    """Remove a bijection added by :func:`register_bijection` and return it.

    The bijections that ship with :mod:`catalan` cannot be removed.

    Raises
    ------
    UnknownBijection
        If no bijection has that name (the message lists them).
    ValueError
        For a built-in bijection.
    """
    bijection = BIJECTIONS.unregister(name)
    _invalidate()
    return bijection


def freeze_builtin_bijections() -> None:
    """Record the bijections registered so far as built in (called once, by :mod:`catalan.bijections`)."""
    BIJECTIONS.freeze_builtins()


def _users(family: str) -> str | None:
    """Why ``family`` cannot be unregistered: the bijections that still use it (or None)."""
    users = [b.name for b in _BIJECTIONS.values() if family in (b.source, b.target)]
    if not users:
        return None
    return (f"the family {family!r} is still used by the bijection(s) {', '.join(users)}; "
            "unregister them first")


add_unregister_guard(_users)


def get_bijection(name: str) -> Bijection:
    """The registered bijection called ``name``.

    Raises
    ------
    UnknownBijection
        If no bijection has that name (the message lists them).
    """
    return BIJECTIONS.lookup(name)


def _graph() -> nx.DiGraph:
    graph = _GRAPH[0]
    if graph is not None:
        return graph
    import networkx as nx

    graph = nx.DiGraph()
    graph.add_nodes_from(FAMILIES)
    names: dict[tuple[str, str], list[str]] = {}
    for b in _BIJECTIONS.values():
        for u, v in ((b.source, b.target), (b.target, b.source)):
            names.setdefault((u, v), []).append(b.name)
    for b in _BIJECTIONS.values():
        for u, v, direction in ((b.source, b.target, "forward"), (b.target, b.source, "inverse")):
            if b.default or not graph.has_edge(u, v):
                graph.add_edge(u, v, name=b.name, cost=b.cost, direction=direction,
                               default=b.default, names=tuple(names[u, v]))
    _GRAPH[0] = graph
    return graph


def bijection_graph() -> nx.DiGraph:
    """Return (a copy of) the bijection graph: families as nodes, bijections as edges both ways.

    Each edge ``u -> v`` has the attributes ``name`` (the default bijection between ``u`` and
    ``v``, or the first registered when none is default), ``cost``, ``direction``
    (``"forward"`` when ``u`` is the bijection's source, ``"inverse"`` otherwise), ``default``
    and ``names`` (every registered bijection between the two families).

    >>> import catalan
    >>> g = catalan.bijection_graph()
    >>> g.edges["binary_tree", "dyck_path"]["name"], g.edges["binary_tree", "dyck_path"]["names"]
    ('1L0R', ('1L0R', '1R0L'))
    >>> g.edges["dyck_path", "binary_tree"]["direction"]
    'inverse'
    """
    return _graph().copy()


def _step(bijection: Bijection, current: str) -> tuple[Callable[[Any], Any], str]:
    # convert checks the object's family first: the chain calls the maps without their checks
    if bijection.source == current:
        return inspect.unwrap(bijection.forward), bijection.target
    if bijection.target == current:
        return inspect.unwrap(bijection.inverse), bijection.source
    msg = (f"the bijection {bijection.name!r} joins {bijection.source!r} and {bijection.target!r}; "
           f"it cannot be applied to a {current!r} object")
    raise InvalidRoute(msg)


def _edge(graph: nx.DiGraph, current: str, nxt: str) -> Callable[[Any], Any]:
    if not graph.has_edge(current, nxt):
        neighbours = ", ".join(sorted(graph.successors(current))) or "none"
        msg = (f"no bijection joins {current!r} and {nxt!r}; from {current!r} one can go to: "
               f"{neighbours}")
        raise InvalidRoute(msg)
    return _step(_BIJECTIONS[graph.edges[current, nxt]["name"]], current)[0]


def _default_path(source: str, target: str) -> list[str]:
    """The families along the cheapest chain of default bijections (cached per pair)."""
    key = (source, target)
    path = _PATHS.get(key)
    if path is None:
        import networkx as nx

        graph = _graph()
        defaults = graph.edge_subgraph(
            [(u, v) for u, v, d in graph.edges(data="default") if d]
        )
        try:
            path = nx.shortest_path(defaults, source, target, weight="cost")
        except (nx.NetworkXNoPath, nx.NodeNotFound):
            msg = f"no chain of default bijections leads from {source!r} to {target!r}"
            raise InvalidRoute(msg) from None
        _PATHS[key] = path
    return path


def _cheapest(source: str, target: str) -> tuple[Callable[[Any], Any], ...]:
    key = (source, target)
    route = _ROUTES.get(key)
    if route is None:
        graph = _graph()
        route = tuple(_edge(graph, u, v) for u, v in pairwise(_default_path(source, target)))
        _ROUTES[key] = route
    return route


def route(source: str | type[CatalanObject], target: str | type[CatalanObject],
          via: str | Iterable[str] | None = None) -> list[tuple[str, str, str]]:
    """The chain of bijections :func:`convert` follows, as ``(bijection, from, to)`` triples.

    >>> import catalan
    >>> catalan.route("binary_tree", "noncrossing_partition")
    [('1L0R', 'binary_tree', 'dyck_path'), ('biane', 'dyck_path', 'noncrossing_partition')]
    >>> catalan.route("binary_tree", "dyck_path", via="1R0L")
    [('1R0L', 'binary_tree', 'dyck_path')]
    """
    src = family_class(source).family
    dst = family_class(target).family
    graph = _graph()
    if via is None:
        if src == dst:
            return []
        path = _default_path(src, dst)
        return [(graph.edges[u, v]["name"], u, v) for u, v in pairwise(path)]
    steps = _resolve(src, dst, via)
    return [(name, u, v) for name, u, v, _ in steps]


def _resolve(src: str, dst: str, via: str | Iterable[str]) -> list[tuple[str, str, str, Callable]]:
    graph = _graph()
    if not isinstance(via, (str, list, tuple)):
        msg = (f"via must be a family or bijection name, or a list of them, got {via!r} of type "
               f"{type(via).__name__}")
        raise InvalidRoute(msg)
    items = [via] if isinstance(via, str) else list(via)
    steps = []
    current = src
    for item in items:
        if not isinstance(item, str):
            msg = f"a route step must be a family or bijection name (str), got {item!r}"
            raise InvalidRoute(msg)
        if item in _BIJECTIONS:
            func, nxt = _step(_BIJECTIONS[item], current)
            steps.append((item, current, nxt, func))
        elif item in FAMILIES:
            if item == current:
                continue
            func = _edge(graph, current, item)
            steps.append((graph.edges[current, item]["name"], current, item, func))
            nxt = item
        else:
            msg = (f"unknown route step {item!r}; a step is a family ({', '.join(sorted(FAMILIES))}) "
                   f"or a bijection ({', '.join(sorted(_BIJECTIONS))})")
            raise InvalidRoute(msg)
        current = nxt
    if current != dst:
        func = _edge(graph, current, dst)
        steps.append((graph.edges[current, dst]["name"], current, dst, func))
    return steps


def convert(obj: CatalanObject, to: str | type[CatalanObject],
            via: str | Iterable[str] | None = None) -> CatalanObject:
    """Map ``obj`` to the family ``to`` through the bijection graph.

    Parameters
    ----------
    obj : CatalanObject
        An object of any registered family.
    to : str or type
        The target family (name or class).
    via : str or sequence of str, optional
        A named route: bijection names (each applied forward or backward, whichever fits the
        current family) and/or intermediate family names (reached by the default bijection from
        the current family). After the last step the default bijection to ``to`` is applied if
        the route does not already end there. Without ``via``, the cheapest chain of default
        bijections is used (Dijkstra on the edge ``cost``; the chains are cached).

    Returns
    -------
    CatalanObject
        The image, an object of the family ``to`` of the same size.

    Raises
    ------
    catalan.UnknownFamily
        If ``to`` is not a registered family (the message lists them).
    InvalidRoute
        If ``via`` names an unknown step or a step that is not an edge of the graph (the
        message lists the families and bijections, or the neighbours of the current family).
    TypeError
        If ``obj`` is not an object of a registered family.

    Notes
    -----
    Every registered bijection is iterative and O(n) or O(n log n), so a conversion along a
    chain of k bijections costs O(k n log n).

    Examples
    --------
    >>> import catalan
    >>> t = catalan.BinaryTree.parse("[[.,.],.]")
    >>> str(catalan.convert(t, "dyck_path")), str(catalan.convert(t, "dyck_path", via="1R0L"))
    ('1100', '1010')
    >>> str(catalan.convert(t, "triangulation"))
    '4-gon: 0-2'
    >>> str(catalan.convert(catalan.DyckPath.parse("110100"), "noncrossing_partition"))
    '{1,3},{2}'
    >>> str(catalan.convert(t, "dyck_path", via=["ordered_tree"]))  # rotation, then contour
    '1100'
    >>> catalan.convert(t, "dyck_path", via=["triangulation", "noncrossing_matching"])
    Traceback (most recent call last):
    ...
    catalan.bijections._graph.InvalidRoute: no bijection joins 'triangulation' and 'noncrossing_matching'; from 'triangulation' one can go to: binary_tree
    >>> catalan.convert(t, "binary_trees")
    Traceback (most recent call last):
    ...
    catalan.errors.UnknownFamily: unknown family 'binary_trees'; choose one of ...
    """
    if via is None:
        try:
            funcs = _FAST[type(obj), to]
        except (KeyError, TypeError):
            pass
        else:
            for func in funcs:
                obj = func(obj)
            return obj
    if not isinstance(obj, CatalanObject) or type(obj) not in FAMILIES.values():
        msg = f"convert expects an object of a registered family, got {type(obj).__name__}: {obj!r}"
        raise ArgumentTypeError(msg)
    src = obj.family
    dst = family_class(to).family
    if via is None:
        funcs = () if src == dst else _cheapest(src, dst)
        _FAST[type(obj), to] = funcs
    else:
        funcs = tuple(step[3] for step in _resolve(src, dst, via))
    for func in funcs:
        obj = func(obj)
    return obj


def draw_bijection_graph(ax: Axes | None = None, *, labels: bool = True) -> Axes:
    """Draw the bijection graph: families placed by a Kamada-Kawai layout, one line per pair,
    labelled with the names of the bijections between them.

    Parameters
    ----------
    ax : matplotlib.axes.Axes, optional
        Where to draw (a new figure's axes when ``None``).
    labels : bool
        Whether to write the bijection names on the edges.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import catalan
    >>> ax = catalan.draw_bijection_graph()
    >>> ax.get_title()
    'The bijection graph'
    """
    import matplotlib.pyplot as plt
    import networkx as nx

    if ax is None:
        _, ax = plt.subplots(figsize=(9, 9))
    graph = _graph()
    undirected = nx.Graph()
    undirected.add_nodes_from(graph.nodes)
    for u, v, names in graph.edges(data="names"):
        undirected.add_edge(u, v, label="\n".join(names))
    pos = nx.kamada_kawai_layout(undirected)
    nx.draw_networkx_edges(undirected, pos, ax=ax, edge_color="0.45", width=1.6)
    nx.draw_networkx_nodes(undirected, pos, ax=ax, node_color="#dce8f5", edgecolors="#1f5f99",
                           node_size=2600)
    nx.draw_networkx_labels(undirected, pos, ax=ax, font_size=8,
                            labels={v: v.replace("_", "\n") for v in undirected.nodes})
    if labels:
        nx.draw_networkx_edge_labels(undirected, pos, ax=ax, font_size=7, font_color="#8a2f2f",
                                     edge_labels=nx.get_edge_attributes(undirected, "label"))
    ax.set_title("The bijection graph")
    ax.set_axis_off()
    return ax


set_service("convert", convert)
