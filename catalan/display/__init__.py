"""Pictures of family objects: matplotlib drawings, TikZ, ascii art, and their shared layout.

- :mod:`~catalan.display.drawing`: :func:`~catalan.draw`, :func:`~catalan.to_svg`,
  :func:`~catalan.to_png` (matplotlib, imported only when a drawing is made).
- :mod:`~catalan.display.latex`: :func:`~catalan.to_latex`, a ``tikzpicture`` or a document.
- :mod:`~catalan.display.ascii_art`: :func:`~catalan.ascii_art`, terminal pictures.
- :mod:`~catalan.display.layout`: the coordinates all three share (no matplotlib).

>>> from catalan.display import ascii_art
>>> from catalan import DyckPath
>>> print(ascii_art(DyckPath.parse("1100")))
 /\\
/  \\
"""

from catalan.display.ascii_art import ascii_art
from catalan.display.drawing import draw, to_png, to_svg
from catalan.display.latex import to_latex

__all__ = ["ascii_art", "draw", "to_latex", "to_png", "to_svg"]
