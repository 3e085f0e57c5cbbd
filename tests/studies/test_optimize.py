"""`optimize`: finds optima a brute-force grid finds, resumes without flying, writes a best.toml
that flies to its reported objective, sets arm keys on exactly the arm named, refuses bad input.

Oracle: a grid of the same paper-model throws flown by the study engine (`case_rows`, which
equals `simulate(config).summary()`), a count of the flights the engine was asked for, and the
config schema. The paper model is used where the point is the machinery (~1 ms a flight).
"""

import json

import numpy as np
import pytest
from typer.testing import CliRunner

import boomsim
from boomsim.cli import app
from boomsim.config import Arm, ConfigError, dump_toml
from boomsim.studies import _engine
from boomsim.studies._engine import case_rows
from boomsim.studies._keys import expanded_boomerang, key_spec, set_keys
from boomsim.studies.optimize import check_inputs, optimize, parse_bounds, start_of

BASE = boomsim.default_config()
ANGLE = "throw.launch_angle_deg"


def _grid(lo, hi, n):
    angles = np.linspace(lo, hi, n)
    return angles, case_rows(BASE, [{ANGLE: float(a)} for a in angles])


def test_accuracy_finds_the_grid_optimum_of_the_launch_angle():
    angles, rows = _grid(65.0, 80.0, 151)  # 0.1° apart
    miss = np.array([r["miss_distance_m"] if r["returned"] else np.inf for r in rows])
    result = optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", budget=150, seed=0)
    assert result.feasible, result.message
    assert result.value <= miss.min() + 0.02
    assert abs(result.values[ANGLE] - angles[np.argmin(miss)]) <= 0.15
    flown = boomsim.simulate(result.config).summary()
    assert flown["miss_distance_m"] == pytest.approx(result.value, abs=1e-9)


def test_time_aloft_under_a_miss_constraint_reaches_the_constraint_edge():
    # flight time falls with the launch angle; miss < 1 m holds on about 71.8–76.5° and on a
    # short band near 84°: the best feasible design is at the lower edge of the first band
    _, rows = _grid(60.0, 85.0, 251)
    ok = [r["returned"] and r["miss_distance_m"] < 1.0 for r in rows]
    best_grid = max(r["flight_time_s"] for r, good in zip(rows, ok, strict=True) if good)
    result = optimize(BASE, {ANGLE: (60.0, 85.0)}, "time-aloft", ["miss_m<1"], budget=300)
    assert result.feasible and result.metrics["miss_distance_m"] < 1.0
    assert result.value >= best_grid - 0.03  # grid spacing 0.1° ≈ 0.02 s of flight here
    table = result.table
    assert (table.loc[~table["feasible"], "miss_distance_m"] >= 1.0).all()


def test_resume_reuses_every_stored_design_and_flies_none(tmp_path, monkeypatch):
    asked = []
    real = _engine.case_rows

    def counting(base, changes, parallel=False):
        asked.append(len(changes))
        return real(base, changes, parallel)

    monkeypatch.setattr(_engine, "case_rows", counting)
    kwargs = dict(budget=40, seed=3, backend="serial", out=tmp_path / "run")
    first = optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", **kwargs)
    flown_first = sum(asked)
    assert flown_first == first.computed == first.flights > 0
    with pytest.raises(ConfigError, match="--resume"):
        optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", **kwargs)
    asked.clear()
    again = optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", resume=True, **kwargs)
    assert sum(asked) == 0 and again.flights == 0 and again.computed == 0
    assert again.resumed == first.computed
    assert again.values == first.values
    assert again.table["objective"].tolist() == first.table["objective"].tolist()
    with pytest.raises(ConfigError, match="different optimisation"):
        optimize(BASE, {ANGLE: (65.0, 80.0)}, "loop-size", resume=True, **kwargs)


def test_a_larger_budget_resumed_goes_on_along_the_same_path(tmp_path):
    # the default population follows the budget (5 per key at 60 designs, 7 at 90 with two keys);
    # resumed, the stored run's population is kept, so its designs are all asked for again and
    # read back, and only the further generations are flown. Oracle: the same search run whole.
    vary = {ANGLE: (65.0, 80.0), "throw.spin_hz": (8.0, 12.0)}
    kwargs = dict(seed=1, backend="serial", out=tmp_path / "run")
    first = optimize(BASE, vary, "accuracy", budget=60, **kwargs)
    more = optimize(BASE, vary, "accuracy", budget=90, resume=True, **kwargs)
    assert first.nfev == 60  # 6 generations of 10
    assert more.nfev == 90 and more.resumed == first.computed
    whole = optimize(BASE, vary, "accuracy", budget=90, popsize=5, seed=1, backend="serial")
    assert more.table["objective"].tolist() == whole.table["objective"].tolist()
    assert more.computed == whole.computed - first.computed  # only the 3 new generations flown


def test_the_search_does_not_depend_on_the_backend():
    kwargs = dict(budget=30, seed=5)
    serial = optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", backend="serial", **kwargs)
    parallel = optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", backend="parallel", **kwargs)
    assert serial.table["objective"].tolist() == parallel.table["objective"].tolist()
    other = optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", budget=30, seed=6)
    assert other.table[ANGLE].tolist() != serial.table[ANGLE].tolist()


def test_best_toml_round_trips_and_flies_to_the_reported_objective(tmp_path):
    result = optimize(
        BASE, {ANGLE: (60.0, 85.0), "throw.spin_hz": (8.0, 12.0)}, "loop-size",
        ["returned"], budget=40, out=tmp_path,
    )  # fmt: skip
    loaded = boomsim.load_config(result.files["best_toml"])
    assert loaded == result.config
    flown = boomsim.simulate(loaded).summary()
    assert flown["max_range_m"] == pytest.approx(result.value, abs=1e-9)
    assert flown["returned"] is True
    for name in ("results_csv", "results_parquet"):
        assert result.files[name].stat().st_size > 0
    import pandas as pd

    stored = pd.read_parquet(result.files["results_parquet"])
    assert len(stored) == result.nfev and stored["max_range_m"].max() >= result.value - 1e-9


def test_catch_rate_is_a_share_of_the_dispersed_throws():
    result = optimize(BASE, {ANGLE: (70.0, 78.0)}, "catch-rate", budget=5, popsize=5, n_throws=8)
    assert result.flights == result.computed * 9  # the nominal throw and 8 scattered ones
    rates = result.table["catch_rate"].to_numpy()
    assert np.all((rates * 8) == np.round(rates * 8)) and np.all((0 <= rates) & (rates <= 1))
    assert result.value == rates.max()


def test_mass_objective_prefers_the_lighter_design_that_returns():
    result = optimize(
        BASE, {"boomerang.mass_kg": (0.03, 0.08)}, "mass", ["returned"], budget=40, seed=1
    )
    table = result.table
    assert result.feasible
    assert result.value == pytest.approx(table.loc[table["feasible"], "mass_kg"].min())
    assert result.config.boomerang.mass_kg == pytest.approx(result.value)


def _triblader():
    return boomsim.override(BASE, {"boomerang.preset": "triblader-52g"})


def test_an_arm_key_changes_exactly_that_arm():
    base = _triblader()
    before = expanded_boomerang(base)  # the preset's arms written out
    changed = set_keys(base, {"boomerang.arms[1].coning_deg": 4.0})
    after = changed.to_dict()["boomerang"]
    old_arms = [Arm(**arm).model_dump() for arm in before["arms"]]
    new_arms = [arm.model_dump() for arm in changed.boomerang.arms]
    for i, (old, new) in enumerate(zip(old_arms, new_arms, strict=True)):
        diff = {k for k in old if old[k] != new[k]}
        assert diff == ({"coning_deg"} if i == 1 else set()), i
    assert changed.boomerang.arms[1].coning_deg == 4.0
    for key in ("mass_kg", "thickness_m"):
        assert after[key] == before[key]
    every = set_keys(base, {"boomerang.arms[*].tip_pitch_deg": 3.0})
    assert [arm.tip_pitch_deg for arm in every.boomerang.arms] == [3.0, 3.0, 3.0]
    # writing the preset out as its arms changes nothing of the boomerang
    same = set_keys(base, {"boomerang.arms[*].coning_deg": 0.0})
    assert same.boomerang.iz_kgm2 == pytest.approx(base.boomerang.iz_kgm2, rel=1e-12)
    assert same.boomerang.radius_m == pytest.approx(base.boomerang.radius_m, rel=1e-12)


def test_the_first_design_flown_is_the_one_it_starts_from():
    # scipy's x0: the config's own values of the varied keys come first (an arm's tip pitch left
    # out is its root's, 0°), so the search flies its start and never answers worse than it
    base = boomsim.override(_triblader(), {ANGLE: 74.0})
    twist, cone = "boomerang.arms[*].tip_pitch_deg", "boomerang.arms[1].coning_deg"
    vary = {ANGLE: (60.0, 85.0), twist: (-3.0, 3.0), cone: (0.0, 5.0)}
    result = optimize(base, vary, "accuracy", budget=15, popsize=5)
    first = result.table.iloc[0]
    assert (first[ANGLE], first[twist], first[cone]) == (74.0, 0.0, 0.0)
    start = boomsim.simulate(base).summary()
    assert start["returned"] and result.value <= start["miss_distance_m"]
    assert result.start == {ANGLE: 74.0, twist: 0.0, cone: 0.0} and result.start_missing == ""


def test_no_start_where_the_config_gives_a_key_no_value_inside_its_bounds(tmp_path):
    base = set_keys(_triblader(), {"boomerang.arms[1].coning_deg": 2.0})
    cone = "boomerang.arms[*].coning_deg"
    specs = {k: key_spec(k, base) for k in (ANGLE, cone)}
    start, why = start_of(base, specs, {ANGLE: (60.0, 85.0), cone: (0.0, 5.0)})
    assert start is None  # the arms' coning differs: no one value for [*]
    assert why == f"{cone} has no one value in the config (its arms' values differ or it is unset)"
    one = "boomerang.arms[1].coning_deg"
    specs = {ANGLE: key_spec(ANGLE, base), one: key_spec(one, base)}
    box = {ANGLE: (60.0, 85.0), one: (0.0, 5.0)}
    start, why = start_of(base, specs, box)
    assert start.tolist() == [base.throw.launch_angle_deg, 2.0] and why == ""
    start, why = start_of(base, specs, {**box, ANGLE: (30.0, 40.0)})
    assert start is None and why == f"{ANGLE} = 75 lies outside 30:40"
    # the result and the command say so
    result = optimize(base, {ANGLE: (30.0, 40.0)}, "accuracy", budget=5, popsize=5)
    assert result.start is None and result.to_dict()["start_missing"] == why
    path = tmp_path / "bent.toml"
    path.write_text(dump_toml(base))
    cli = CliRunner().invoke(app, ["optimize", str(path), "--vary", f"{ANGLE}=30:40",
        "--objective", "accuracy", "--budget", "5", "--popsize", "5", "--no-progress",
        "--out", str(tmp_path / "opt")])  # fmt: skip
    assert f"not flown first: {why}" in cli.stderr


def test_added_masses_are_kept_when_an_arm_is_set():
    base = boomsim.override(
        _triblader(), {"boomerang.masses": [{"mass_kg": 0.005, "position_m": [0.1, 0.0]}]}
    )
    changed = set_keys(base, {"boomerang.arms[0].sweep_deg": 5.0})
    assert changed.boomerang.total_mass_kg == pytest.approx(base.boomerang.total_mass_kg)
    assert len(changed.boomerang.masses) == 1


@pytest.mark.parametrize(
    ("key", "config", "words"),
    [
        ("boomerang.arms[0].dihedral_deg", "tri", ["allowed:", "coning_deg"]),
        ("boomerang.arms[3].coning_deg", "tri", ["3 arms", "index 0 to 2"]),
        ("boomerang.arms[0].coning_deg", "radial", ["no boomerang.arms"]),
        ("boomerang.arms[0].section", "tri", ["not a number"]),
        ("throw.spin", "radial", ["unknown key", "spin_hz"]),
        ("boomerang.arms", "tri", ["boomerang.arms[0].KEY"]),
    ],
)
def test_bad_keys_name_the_key_and_what_is_allowed(key, config, words):
    base = _triblader() if config == "tri" else BASE
    with pytest.raises(ConfigError) as info:
        key_spec(key, base)
    assert str(info.value).startswith(key)
    for word in words:
        assert word in str(info.value)


def test_bad_vary_ranges_budgets_objectives_and_constraints():
    with pytest.raises(ConfigError, match=r"allows \[-45, 45\]"):
        optimize(_triblader(), {"boomerang.arms[0].coning_deg": (-60, 10)}, "mass")
    with pytest.raises(ConfigError, match=r"throw.spin_hz allows \(0, 60\]"):
        optimize(BASE, {"throw.spin_hz": (0, 10)}, "mass")
    arms = set_keys(_triblader(), {"boomerang.arms[*].coning_deg": 0.0})  # arms, no preset
    with pytest.raises(ConfigError, match="radius_m"):  # with arms the radius follows from them
        optimize(arms, {"boomerang.radius_m": (0.1, 0.2)}, "mass")
    with pytest.raises(ConfigError, match="LO < HI"):
        optimize(BASE, {ANGLE: (80, 70)}, "mass")
    with pytest.raises(ConfigError, match="allowed catch-rate"):
        optimize(BASE, {ANGLE: (70, 80)}, "distance")
    with pytest.raises(ConfigError, match="unknown key height_m"):
        optimize(BASE, {ANGLE: (70, 80)}, "mass", ["height_m<3"])
    # one key: SciPy's fewest, 5, not "4 per varied key" (a new user's trial found "5 designs
    # (4 per varied key, ...)"); two keys: 4 each
    with pytest.raises(ConfigError, match=r"population of 5 designs \(SciPy's fewest; raise"):
        optimize(BASE, {ANGLE: (70, 80)}, "mass", budget=3)
    # a key with spaces around it is the key (it had been a KeyError: a review)
    spaced = check_inputs(BASE, {f" {ANGLE} ": (70, 80)}, "mass", budget=10)
    assert list(spaced.specs) == [ANGLE] and spaced.box == {ANGLE: (70.0, 80.0)}
    two = {ANGLE: (70, 80), "throw.spin_hz": (8.0, 14.0)}
    with pytest.raises(ConfigError, match=r"of 8 designs \(4 per varied key, the fewest; raise"):
        optimize(BASE, two, "mass", budget=3)
    for text in ("throw.spin_hz=8", "throw.spin_hz", "throw.spin_hz=a:b"):
        with pytest.raises(ConfigError, match="--vary"):
            parse_bounds(text)


@pytest.mark.parametrize("radius", [0.5, 20.0])
def test_the_catch_radius_decides_caught_and_the_catch_rate(radius):
    """Each design's ``caught`` is its nominal flight back within the radius (the table's own
    miss distance), its catch rate counts the scattered throws within it, and the ``caught``
    constraint is met exactly by the caught designs."""
    result = optimize(
        BASE, {ANGLE: (70.0, 78.0)}, "catch-rate", ["caught"], budget=5, popsize=5, n_throws=8,
        catch_radius_m=radius,
    )  # fmt: skip
    t = result.table
    expected = t["returned"].fillna(False).astype(bool) & (t["miss_distance_m"] <= radius)
    assert t["caught"].astype(bool).tolist() == expected.tolist()
    assert (t["violation"] == 0).tolist() == expected.tolist()
    assert result.to_dict()["catch_radius_m"] == result.catch_radius_m == radius
    if radius == 20.0:  # the default throw's neighbours all come back within 20 m
        assert expected.all() and result.feasible


def test_a_wider_radius_catches_at_least_as_many_of_the_same_designs():
    kwargs = dict(budget=5, popsize=5, n_throws=8, seed=2)
    near = optimize(BASE, {ANGLE: (70.0, 78.0)}, "catch-rate", catch_radius_m=0.5, **kwargs)
    far = optimize(BASE, {ANGLE: (70.0, 78.0)}, "catch-rate", catch_radius_m=20.0, **kwargs)
    assert near.table[ANGLE].tolist() == far.table[ANGLE].tolist()  # the first generation
    assert np.all(far.table["catch_rate"].to_numpy() >= near.table["catch_rate"].to_numpy())
    assert far.value > near.value


def test_a_store_of_another_radius_is_not_resumed(tmp_path):
    kwargs = dict(budget=10, seed=3, backend="serial", out=tmp_path / "run")
    optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", **kwargs)
    with pytest.raises(ConfigError, match="different optimisation"):
        optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", resume=True, catch_radius_m=5, **kwargs)
    with pytest.raises(ConfigError, match=r"catch_radius_m = 25: allowed 0.5 to 20 m"):
        optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", catch_radius_m=25)


def test_the_message_counts_the_designs_drawn_again():
    """ "after 24 designs (22 flown, 0 resumed; 22 flights)" left 2 designs unexplained (the
    new-user trial of 2026-12-25): differential evolution may draw a design twice, and the
    store answers the second. Oracle: the counts given."""
    from types import SimpleNamespace

    from boomsim.studies.optimize import _message

    goal = SimpleNamespace(name="accuracy")
    evaluator = SimpleNamespace(
        computed=22, resumed=0, runner=SimpleNamespace(flights=22), constraints=()
    )
    best = {"feasible": True, "objective": 0.5, "error": None}
    text = _message(goal, evaluator, best, 24)
    assert "24 designs (22 flown, 0 resumed, 2 drawn again and not flown twice; 22 flights)" in text
    assert "drawn again" not in _message(goal, evaluator, best, 22)


@pytest.mark.parametrize(
    "keys",
    [
        ("boomerang.arms[*].coning_deg", "boomerang.arms[0].coning_deg"),
        ("boomerang.arms[1].coning_deg", "boomerang.arms[*].coning_deg"),
        ("boomerang.arms[0].coning_deg", "boomerang.arms[ 0 ].coning_deg"),
    ],
)
def test_two_keys_that_set_the_same_arm_key_are_refused(keys):
    # which would win depended on their order (set_keys gave [1, 5] or [5, 5])
    base = _triblader()
    values = dict(zip(keys, (1.0, 5.0), strict=True))
    with pytest.raises(ConfigError, match="set the same arm's coning_deg"):
        set_keys(base, values)
    with pytest.raises(ConfigError, match="set the same arm's coning_deg"):
        optimize(base, {k: (0.0, 6.0) for k in keys}, "accuracy", budget=10)
    # different arms, or different keys of one arm, are fine
    set_keys(base, {"boomerang.arms[0].coning_deg": 1.0, "boomerang.arms[1].coning_deg": 5.0})
    set_keys(base, {"boomerang.arms[*].coning_deg": 1.0, "boomerang.arms[0].tip_pitch_deg": 2.0})


@pytest.mark.parametrize(
    "bounds", [(60.1, 75.0), (75.0, 75.3), (74.9, 75.0), (75.0, 80.7), (1e-3 + 70, 75.0)]
)
def test_a_start_on_a_bound_is_flown_first(bounds):
    # the review: SciPy scales x0 into [0, 1] and its rounding could put the file's value on a
    # bound just outside, which it refused ("Some entries in x0 lay outside the bounds")
    result = optimize(BASE, {ANGLE: bounds}, "accuracy", budget=5, popsize=5)
    assert result.start is not None
    first = float(result.table.iloc[0][ANGLE])
    assert bounds[0] <= first <= bounds[1]
    assert first == pytest.approx(BASE.throw.launch_angle_deg, abs=1e-12)


def test_a_store_without_settings_resumes_with_the_budgets_population(tmp_path):
    vary = {ANGLE: (65.0, 80.0)}
    kwargs = dict(budget=10, seed=1, backend="serial", out=tmp_path / "run")
    first = optimize(BASE, vary, "accuracy", **kwargs)
    meta = tmp_path / "run" / "study.json"
    record = json.loads(meta.read_text())
    for settings in (None, "nonsense"):  # an older store, or one edited by hand
        meta.write_text(json.dumps({**record, "settings": settings}))
        again = optimize(BASE, vary, "accuracy", resume=True, **kwargs)
        assert again.resumed == first.computed and again.computed == 0


def test_resuming_another_optimisation_says_so_whatever_the_budget(tmp_path):
    out = tmp_path / "run"
    optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", budget=30, seed=1, out=out)
    with pytest.raises(ConfigError, match="holds a different optimisation"):
        optimize(BASE, {ANGLE: (65.0, 80.0)}, "loop-size", budget=4, resume=True, out=out)


@pytest.mark.parametrize(
    ("vary", "words"),
    [
        ("throw.spin_hz=15:8", "LO < HI"),
        ("throw.spinhz=8:15", "throw.spinhz: unknown key"),
        ("throw.spin_hz=8:15", "--objective: give one of"),
    ],
)
def test_a_missing_objective_does_not_hide_a_bad_vary(vary, words):
    """The new-user trial: without --objective, a reversed range or a misspelled key was said
    only as the missing objective."""
    result = CliRunner().invoke(app, ["optimize", "--vary", vary])
    assert result.exit_code == 2
    assert words in result.output and len(result.output.strip().splitlines()) == 1


def test_a_second_optimisation_on_a_store_in_use_is_refused(tmp_path):
    """A studies trial: two optimisations started at once into one --out mixed their designs
    (a resume then answered the other design's time aloft). Oracle: the lock a running search
    holds, taken here as a run takes it; released, the same run goes on."""
    from boomsim.studies._lock import StoreLock

    out = tmp_path / "run"
    held = StoreLock(out, out)
    held.acquire()
    with pytest.raises(ValueError, match="another boomsim run is writing there now"):
        optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", budget=10, out=out)
    held.release()
    assert optimize(BASE, {ANGLE: (65.0, 80.0)}, "accuracy", budget=10, out=out).computed > 0
