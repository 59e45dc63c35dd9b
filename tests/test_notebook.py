"""The display notebook runs in a kernel (nbclient) and every output carries exactly one image.

It shows an object of every registered family, a huge object's summary, the Tamari lattice, a
plan on a benchmark map and on a Moving AI map, and a study result (issue 21).
"""

from pathlib import Path

import pytest

nbclient = pytest.importorskip("nbclient")
nbformat = pytest.importorskip("nbformat")
pytest.importorskip("ipykernel")

NOTEBOOK = Path(__file__).resolve().parent / "notebooks" / "display.ipynb"


@pytest.mark.slow
def test_every_output_is_one_image(tmp_path):
    import catalan

    nb = nbformat.read(NOTEBOOK, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    shown = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for out in cell.outputs:
            assert out.output_type != "error", "".join(out.get("traceback", []))
            if out.output_type == "stream":
                assert out.name != "stderr" or not out.text.strip(), out.text
                continue
            images = [key for key in out.data if key.startswith("image/")]
            assert len(images) == 1, (cell.source, list(out.data))
            assert len(str(out.data.get("text/plain", ""))) < 400, cell.source
            shown += 1
    families = len(catalan.FAMILIES)
    assert shown == families + 1 + 1 + 1 + 2 + 1
