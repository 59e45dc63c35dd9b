"""Every public name of both packages appears in the API reference (docs/reference/*.rst)."""

import re
from pathlib import Path

import pytest

import catalan
import planning

REFERENCE = Path(__file__).resolve().parent.parent / "docs" / "reference"


def _listed(page: str) -> set[str]:
    text = (REFERENCE / page).read_text()
    return set(re.findall(r"^   ([A-Za-z_][A-Za-z0-9_]*)\s*$", text, flags=re.MULTILINE))


@pytest.mark.parametrize("package, page", [(catalan, "catalan.rst"), (planning, "planning.rst")])
def test_every_public_name_is_in_the_reference(package, page):
    public = {name for name in package.__all__ if not name.startswith("__")}
    missing = sorted(public - _listed(page))
    assert not missing, f"add to docs/reference/{page}: {', '.join(missing)}"


@pytest.mark.parametrize("package, page", [(catalan, "catalan.rst"), (planning, "planning.rst")])
def test_the_reference_lists_only_public_names(package, page):
    extra = sorted(_listed(page) - set(package.__all__) - {"strategies", "limits"})  # modules
    assert not extra, f"not public in {package.__name__}: {', '.join(extra)}"


def test_readme_family_table_is_the_registry():
    """README's table of families (Markdown, not built by Sphinx) lists each registered family once."""
    readme = (REFERENCE.parent.parent / "README.md").read_text()
    rows = re.findall(r"^\| `([a-z0-9_]+)` \| `([A-Za-z][A-Za-z0-9]*)` \|", readme, flags=re.MULTILINE)
    expected = [(name, cls.__name__) for name, cls in catalan.FAMILIES.items()]
    assert sorted(rows) == sorted(expected), "README's family table differs from catalan.FAMILIES"
