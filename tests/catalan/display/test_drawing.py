import io

import matplotlib.pyplot as plt
import numpy as np
import pytest

import catalan
from catalan import FAMILIES


def _png_is_not_blank(fig) -> bool:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=60)
    buf.seek(0)
    image = plt.imread(buf)
    return float(np.ptp(image[..., :3])) > 0.2 and float(image[..., :3].std()) > 0.01


@pytest.mark.parametrize("name", sorted(FAMILIES))
@pytest.mark.parametrize("n", [0, 1, 5])
def test_every_family_draws_something(name, n):
    obj = list(catalan.iterate(name, n))[-1]
    fig, ax = plt.subplots()
    try:
        assert catalan.draw(obj, ax=ax) is ax
        assert _png_is_not_blank(fig)
    finally:
        plt.close(fig)


def test_draw_creates_axes_and_takes_style():
    ax = catalan.draw(catalan.BinaryTree.parse("[[.,.],.]"), color="red", title="mine")
    try:
        assert ax.get_title() == "mine"
    finally:
        plt.close(ax.figure)
    with pytest.raises(TypeError, match="unknown style option"):
        catalan.draw(catalan.DyckPath(), colour="red")


def test_draw_refuses_other_objects():
    with pytest.raises(TypeError, match=r"draw expects a family object or a lattice.s Hasse diagram, got int"):
        catalan.draw(3)
