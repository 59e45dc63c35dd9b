"""A plan's result has a short repr and draws itself; draw_map accepts results (issue 21)."""

import matplotlib
import pytest

import planning
from planning import benchmark_maps, draw_map, plan

matplotlib.use("Agg")


@pytest.fixture(scope="module")
def results():
    maps = benchmark_maps()
    ok = plan(maps["map03"], method="sade", budget=120, rng=1)
    bad = plan(maps["map11"], method="sade", budget=30, rng=1)
    route = plan(maps["map03"], method="sade", budget=30, rng=1, start=(3, 0), goal=(40, 45),
                 legs="auto")
    return ok, bad, route


def test_short_repr(results):
    ok, bad, route = results
    assert ok.feasible and not bad.feasible and route.feasible
    for res in results:
        text = repr(res)
        assert len(text) < 200 and "\n" not in text and "array" not in text
    assert repr(ok).startswith("PlanResult(map03, sade, 120 evaluations: feasible path of length ")
    assert "% to the exact optimum" in repr(ok) and "-0.00" not in repr(ok)
    assert repr(bad).startswith("PlanResult(map11, sade, 30 evaluations: no collision-free path (")
    assert repr(bad).count("no path") <= 1
    assert "legs)" in repr(route)


def test_draw_and_notebook_picture(results):
    import matplotlib.pyplot as plt

    ok, _bad, route = results
    for res in results:
        assert res.grid is not None and res.start is not None and res.goal is not None
        ax = res.draw()
        try:
            lines = ax.collections[-1]
            assert ax.get_title()
            if res is ok:  # one path, opaque, and the exact optimum dotted
                assert lines.get_alpha() is None and lines.get_colors()[0][3] == 1.0
                assert any(line.get_linestyle() == ":" for line in ax.lines)
        finally:
            plt.close(ax.figure)
        png = res._repr_png_()
        assert png[:4] == b"\x89PNG"
    assert route.start == (3, 0) and route.goal == (40, 45)


def test_draw_map_accepts_a_result(results):
    import matplotlib.pyplot as plt

    ok, bad, route = results
    ax = draw_map(ok.grid, ok)
    segments = ax.collections[-1].get_segments()
    assert len(segments) == 1 and [tuple(p) for p in segments[0]] == [tuple(map(float, p)) for p in ok.nodes]
    plt.close(ax.figure)
    ax = draw_map(bad.grid, bad)  # an infeasible best path: dashed red, up to its collision
    coll = ax.collections[-1]
    assert coll.get_colors()[0][0] > 0.8 and coll.get_linestyle()[0][1] is not None
    plt.close(ax.figure)
    ax = draw_map(route.grid, route)  # a route's own start and goal are marked
    marks = [tuple(line.get_xydata()[0]) for line in ax.lines]
    assert (3.0, 0.0) in marks and (40.0, 45.0) in marks
    plt.close(ax.figure)
    many = planning.sample_paths(ok.grid, 0.5, size=3, rng=1)
    ax = draw_map(ok.grid, many)
    assert ax.collections[-1].get_colors()[0][3] == 0.25  # several paths: translucent
    plt.close(ax.figure)


def test_study_result_and_cells_print_short():
    from planning import Study

    result = Study(maps=["map01", "map03"], methods=["sade", "pso"], runs=2, budget=40).run(
        progress=False)
    text = repr(result)
    assert text == (f"<StudyResult: 2 maps x 2 methods x 2 runs x 40 evaluations; "
                    f"{sum(c.feasible for c in result.cells)} of 8 cells feasible>")
    html = result._repr_html_()
    assert html.count("<tr>") == 1 + 2 and "<th>map03</th>" in html and "median gap" in html
    for cell in result.cells:
        assert len(repr(cell)) < 160 and "array" not in repr(cell)


def test_best_paths_figure_marks_infeasible_best_paths():
    from planning import Study
    from planning.study.figures import best_paths_figure

    result = Study(maps=["map11", "map03"], methods=["sade", "pso"], runs=2, budget=30).run(
        progress=False)
    fig = best_paths_figure(result)
    for ax, name in zip(fig.axes, result.map_names):
        never = [h for h in result.methods if not any(c.feasible for c in result.group(name, h))]
        dashed = [c for c in ax.collections
                  if hasattr(c, "get_segments") and c.get_segments()
                  and c.get_linestyle()[0][1] is not None]
        if never:
            assert f"({len(never)} infeasible, dashed)" in ax.get_title()
            assert len(dashed) == 1 and len(dashed[0].get_segments()) == len(never)
        else:
            assert not dashed and "infeasible" not in ax.get_title()
