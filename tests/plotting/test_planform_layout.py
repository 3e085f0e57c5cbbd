"""The planform drawing's labels: every text (the arms' labels beyond their tips, the dimension
lines) inside the axes, the legend below them overlapping none, each dimension's text on the
side its line was shifted to (away from its arm). Oracle: the drawn artists' own window extents
(geometry of the figure), for a radial two-blader and both sport presets."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

import boomsim
from boomsim.models.bet.report import planform_report
from boomsim.plotting.planform import plot_planform

CASES = [None, "sport-triblader", "sport-twoblader", "triblader-98g"]


def _report(preset: str | None) -> dict:
    """The planform report of a preset (None: the default radial two-blader)."""
    changes = {} if preset is None else {"boomerang.preset": preset}
    return planform_report(boomsim.override(boomsim.default_config(), changes))


@pytest.mark.parametrize("preset", CASES)
def test_texts_lie_inside_the_axes_and_clear_of_the_legend(preset):
    report = _report(preset)
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    try:
        plot_planform(report, ax=ax)
        fig.canvas.draw()
        frame = ax.get_window_extent()
        legend = ax.get_legend().get_window_extent()
        for text in ax.texts:
            box = text.get_window_extent()
            inside = (
                box.x0 >= frame.x0 - 0.5 and box.x1 <= frame.x1 + 0.5
                and box.y0 >= frame.y0 - 0.5 and box.y1 <= frame.y1 + 0.5
            )  # fmt: skip
            assert inside, (text.get_text(), box, frame)
            assert not box.overlaps(legend), text.get_text()
        assert legend.y1 <= frame.y0  # below the axes
    finally:
        plt.close(fig)


def test_a_dimension_text_sits_on_the_far_side_of_its_line_from_the_arm():
    report = planform_report(
        boomsim.override(boomsim.default_config(), {"boomerang.preset": "sport-triblader"})
    )
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    try:
        plot_planform(report, ax=ax)
        fig.canvas.draw()
        to_data = ax.transData.inverted()
        dims = [t for t in ax.texts if t.get_text().endswith(" mm") and "chord" in t.get_text()]
        assert len(dims) == 3
        for arm, text in zip(report["arms"], dims, strict=True):
            root, tip = (np.array(arm[k]) * 1000 for k in ("root_m", "tip_m"))
            box = text.get_window_extent()
            centre = to_data.transform([[0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1)]])[0]
            d = (tip - root) / np.hypot(*(tip - root))
            n = np.array([-d[1], d[0]])
            anchor = np.array(text.get_position())  # on the dimension line
            # the line lies on the −n side of the arm (offset −0.9 chord); the text beyond it
            assert np.dot(anchor - root, n) < 0
            assert np.dot(centre - anchor, n) < 0, text.get_text()
    finally:
        plt.close(fig)


@pytest.mark.parametrize("preset", CASES)
def test_the_leading_edges_stay_on_the_outline_past_a_rounded_tip(preset):
    """The model's straight leading edge ran on past a rounded tip's drawing (the notes'
    finding) and, from the reference point, through the hub or the other arm's root (the
    new-user trial). Oracle: the outline's edge (shapely's distance): every drawn point of a red
    line is within 5 % of its arm's root chord of the outline's edge, the lines still run most
    of the arm, and without an outline the line is the report's edge itself."""
    from shapely.geometry import LineString
    from shapely.geometry import Polygon as Shape

    report = _report(preset)
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    try:
        plot_planform(report, ax=ax)
        red = [line.get_xydata() for line in ax.lines if line.get_color() == "#c0392b"]
    finally:
        plt.close(fig)
    arms = report["arms"]
    if not report["outline_m"]:
        edges = [np.array(a["leading_edge_m"]) * 1000.0 for a in arms]
        assert len(red) == len(edges)
        for drawn, edge in zip(red, edges, strict=True):
            np.testing.assert_array_equal(drawn, edge)
        return
    rings = [np.array(r) * 1000.0 for r in report["outline_m"]]
    outline = Shape(rings[0], rings[1:])
    chord = max(a["root_chord_m"] for a in arms) * 1000.0
    for drawn in red:  # sampled along each piece, so that a piece crossing the fill fails
        line = LineString(drawn)
        points = [line.interpolate(f, normalized=True) for f in np.linspace(0.0, 1.0, 101)]
        far = max(outline.boundary.distance(p) for p in points)
        assert far <= 0.05 * chord + 1e-6, far
    drawn_length = sum(LineString(d).length for d in red)
    assert drawn_length >= 0.8 * sum(a["length_m"] for a in arms) * 1000.0


def test_an_arm_that_leaves_its_outline_keeps_its_whole_leading_edge():
    """Arms edited after an outline was drawn (the review: a 15° sweep on the tri-blader's
    outline drew no leading edge at all for that arm): where less than half of the edge lies on
    the outline, the whole edge is drawn, and the legend still names it."""
    from boomsim.geometry.planform import preset_outline
    from boomsim.studies._keys import expanded_boomerang

    base = boomsim.override(boomsim.default_config(), {"boomerang.preset": "sport-triblader"})
    table = expanded_boomerang(base)
    table["outline_m"] = preset_outline("sport-triblader")
    table["arms"][0]["sweep_deg"] = 15.0
    config = boomsim.override(base, {f"boomerang.{k}": v for k, v in table.items()})
    report = planform_report(config)
    assert report["outline_m"]
    first, others = report["arms"][0], report["arms"][1:]
    assert first["leading_edge_drawn_m"] == [first["leading_edge_m"]]  # the whole edge
    for arm in others:  # still clipped to the outline
        assert arm["leading_edge_drawn_m"] != [arm["leading_edge_m"]]
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    try:
        plot_planform(report, ax=ax)
        labels = ax.get_legend_handles_labels()[1]
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
    finally:
        plt.close(fig)
    assert "leading edge" in labels and "centre of mass" in legend


@pytest.mark.parametrize("preset", CASES)
def test_the_spin_arrow_crosses_no_arm_dimension_or_label(preset):
    """The spin arc had been drawn around the centre of mass, across the hub, an arm and a
    dimension line (the new-user trial). Oracle: the figure's own geometry (shapely in data
    coordinates): the arc is clear of the outline (or the strips), of every dimension arrow and of
    every text's box, and lies inside the axes."""
    from shapely.geometry import LineString, box
    from shapely.geometry import Polygon as Shape

    report = _report(preset)
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    try:
        plot_planform(report, ax=ax)
        fig.canvas.draw()
        (arc,) = [line.get_xydata() for line in ax.lines if line.get_color() == "0.25"]
        to_data = ax.transData.inverted()
        texts = [
            box(*to_data.transform([[b.x0, b.y0]])[0], *to_data.transform([[b.x1, b.y1]])[0])
            for b in (t.get_window_extent() for t in ax.texts)
        ]
        # a dimension arrow runs between the outer ends of its two extension lines
        ends = [line.get_xydata()[1] for line in ax.lines if line.get_color() == "0.6"]
        arrows = [LineString([a, b]) for a, b in zip(ends[::2], ends[1::2], strict=True)]
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    finally:
        plt.close(fig)
    drawn = LineString(arc)
    if report["outline_m"]:
        shapes = [Shape(np.array(report["outline_m"][0]) * 1000.0)]
    else:
        shapes = [Shape(q) for a in report["arms"] for q in np.array(a["strips_m"]) * 1000.0]
    for shape in [*shapes, *texts]:
        assert not drawn.intersects(shape)
    assert len(arrows) == len(report["arms"])
    for line in arrows:
        assert not drawn.intersects(line)
    assert x0 < arc[:, 0].min() and arc[:, 0].max() < x1
    assert y0 < arc[:, 1].min() and arc[:, 1].max() < y1
