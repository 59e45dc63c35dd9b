"""Results print in a few lines and show as HTML in a notebook (issue 21)."""

import catalan


def test_verification_report():
    report = catalan.verify(3)
    text = repr(report)
    assert text.startswith("<VerificationReport: ") and "all passed" in text and len(text) < 120
    html = report._repr_html_()
    assert html.count("<tr>") == len(report.checks) + 1 and "all passed" in html


def test_identify_report():
    leaves = catalan.statistic("binary_tree", "leaves")
    report = catalan.identify(lambda t: leaves(t), "binary_tree", max_n=5)
    text = repr(report)
    assert text.startswith("IdentifyReport('binary_tree'") and "\n" not in text
    assert len(text) < 300 and "matches" in text
    html = report._repr_html_()
    assert "<table>" in html and "<td>leaves</td>" in html
    none = catalan.identify(lambda t: 7, "binary_tree", max_n=4)
    assert "0 matches" in repr(none) and "equal to no registered statistic" in none._repr_html_()


def test_family_and_lattice_reprs():
    assert repr(catalan.BinaryTrees(4)) == "binary trees of size 4: 14 objects"
    assert repr(catalan.tamari_lattice(3)).startswith("<HasseDiagram: the tamari lattice")
