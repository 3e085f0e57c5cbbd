"""Added point masses (``[[boomerang.masses]]``): total mass, centre of mass, inertia tensor.

Oracles: a rectangular plate's inertia by its textbook formula (``m (a² + b²)/12`` about its
centre) and each point mass by the parallel-axis theorem, both written out here by hand; the
centre of mass of a system of masses ``Σ mᵢ rᵢ / M``; a mass at the centre of mass adds nothing
to the tensor about it.
"""

from __future__ import annotations

import tomllib

import numpy as np
import pytest
from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.config import ConfigError, config_from_dict, dump_toml, load_config
from boomsim.models.bet.model import mass_properties_of
from boomsim.models.bet.report import planform_report
from boomsim.models.paper.model import params_and_state

L, C, T, M0 = 0.30, 0.05, 0.004, 0.06  # one straight arm: a rectangle plate L × C × T, mass M0
COIN = {"mass_kg": 0.0075, "position_m": [0.28, 0.01], "label": "tip weight arm 1"}
LEAD = {"mass_kg": 0.004, "position_m": [0.05, -0.02, 0.003]}


def _rectangle(**extra):
    return {
        "arms": [{"length_m": L, "root_chord_m": C}],
        "mass_kg": M0,
        "thickness_m": T,
        **extra,
    }


def _by_hand(points):
    """The plate (centre (L/2, 0, 0)) and the point masses, composed without the library."""
    plate_com = np.array([L / 2, 0.0, 0.0])
    plate_i = M0 / 12 * np.diag([C**2 + T**2, L**2 + T**2, L**2 + C**2])
    bodies = [(M0, plate_com, plate_i)] + [
        (p["mass_kg"], np.array([*p["position_m"], 0.0][:3]), np.zeros((3, 3))) for p in points
    ]
    total = sum(m for m, _, _ in bodies)
    com = sum(m * r for m, r, _ in bodies) / total
    inertia = np.zeros((3, 3))
    for m, r, i in bodies:
        d = r - com
        inertia += i + m * (d @ d * np.eye(3) - np.outer(d, d))
    return total, com, inertia


def test_rectangle_and_point_masses_match_the_parallel_axis_theorem():
    config = config_from_dict({"boomerang": _rectangle(masses=[COIN, LEAD])})
    total, com, inertia = _by_hand([COIN, LEAD])
    mass = mass_properties_of(config)  # what the 6-DOF model flies
    assert mass.mass_kg == pytest.approx(total, rel=1e-12)
    np.testing.assert_allclose(mass.com_b, com, rtol=0, atol=1e-12)
    np.testing.assert_allclose(mass.inertia_b, inertia, rtol=1e-9, atol=1e-14)
    # the paper model: the total mass, I_z and the spin-averaged I_x of the same tensor
    params, _, _ = params_and_state(config)
    assert params.mass == pytest.approx(total, rel=1e-12)
    assert params.iz == pytest.approx(inertia[2, 2], rel=1e-9)
    assert params.ix == pytest.approx(0.5 * (inertia[0, 0] + inertia[1, 1]), rel=1e-9)
    report = planform_report(config)
    assert report["mass_kg"] == pytest.approx(total, rel=1e-12)
    assert report["added_mass_kg"] == pytest.approx(COIN["mass_kg"] + LEAD["mass_kg"])
    np.testing.assert_allclose(report["com_m"], com[:2], atol=1e-9)
    assert report["masses"][0] == {**COIN, "position_m": [0.28, 0.01, 0.0]}
    assert report["masses"][1]["label"] == ""


def test_the_centre_of_mass_moves_by_the_weighted_mean():
    bare = mass_properties_of(config_from_dict({"boomerang": {"preset": "paper-v120"}}))
    loaded = config_from_dict({"boomerang": {"preset": "paper-v120", "masses": [COIN, LEAD]}})
    points = [(p["mass_kg"], np.array([*p["position_m"], 0.0][:3])) for p in (COIN, LEAD)]
    total = bare.mass_kg + sum(m for m, _ in points)
    expected = (bare.mass_kg * bare.com_b + sum(m * r for m, r in points)) / total
    np.testing.assert_allclose(mass_properties_of(loaded).com_b, expected, atol=1e-12)
    assert loaded.boomerang.total_mass_kg == pytest.approx(total, rel=1e-12)
    assert loaded.boomerang.mass_kg == pytest.approx(bare.mass_kg)  # mass_kg stays the bare one


def test_a_mass_at_the_centre_of_mass_changes_only_the_mass():
    bare_config = config_from_dict({"boomerang": {"preset": "triblader-52g"}})
    bare = mass_properties_of(bare_config)
    at_centre = {"mass_kg": 0.01, "position_m": [float(bare.com_b[0]), float(bare.com_b[1])]}
    config = config_from_dict({"boomerang": {"preset": "triblader-52g", "masses": [at_centre]}})
    mass = mass_properties_of(config)
    assert mass.mass_kg == pytest.approx(bare.mass_kg + 0.01, rel=1e-12)
    np.testing.assert_allclose(mass.com_b, bare.com_b, atol=1e-15)
    np.testing.assert_allclose(mass.inertia_b, bare.inertia_b, rtol=1e-12, atol=1e-18)
    assert config.boomerang.iz_kgm2 == pytest.approx(bare_config.boomerang.iz_kgm2, rel=1e-12)
    assert config.boomerang.radius_m == pytest.approx(bare_config.boomerang.radius_m)


def test_radial_blades_of_the_paper_model_take_the_masses_too():
    b = config_from_dict({"boomerang": {"masses": [{"mass_kg": 0.01, "position_m": [0.1, 0]}]}})
    m0, r = b.boomerang.mass_kg, b.boomerang.radius_m
    x = 0.01 * 0.1 / (m0 + 0.01)  # the centre of mass moves toward the mass
    iz = m0 * r**2 / 3 + m0 * x**2 + 0.01 * (0.1 - x) ** 2
    assert b.boomerang.iz_kgm2 == pytest.approx(iz, rel=1e-12)
    assert b.boomerang.total_mass_kg == pytest.approx(m0 + 0.01)


def test_measured_overrides_describe_the_bare_boomerang():
    """``com_m``/``inertia_kgm2`` replace the plate's computed values; the masses go on top."""
    measured = [[2e-4, 1e-5, 0.0], [1e-5, 3e-4, 0.0], [0.0, 0.0, 4.5e-4]]
    given = {"com_m": [0.1, 0.01], "inertia_kgm2": measured}
    config = config_from_dict({"boomerang": _rectangle(**given, masses=[COIN])})
    r = np.array([*COIN["position_m"], 0.0])
    c0 = np.array([0.1, 0.01, 0.0])
    total = M0 + COIN["mass_kg"]
    com = (M0 * c0 + COIN["mass_kg"] * r) / total
    inertia = np.array(measured)
    for m, p in ((M0, c0), (COIN["mass_kg"], r)):
        d = p - com
        inertia = inertia + m * (d @ d * np.eye(3) - np.outer(d, d))
    mass = mass_properties_of(config)
    np.testing.assert_allclose(mass.com_b, com, atol=1e-12)
    np.testing.assert_allclose(mass.inertia_b, inertia, rtol=1e-12, atol=1e-18)


def test_the_masses_survive_to_dict_and_a_toml_round_trip(tmp_path):
    config = config_from_dict({"boomerang": {"preset": "azuma-120", "masses": [COIN, LEAD]}})
    data = config.to_dict()
    assert data["boomerang"]["masses"] == [COIN, LEAD]
    path = tmp_path / "loaded.toml"
    path.write_text(dump_toml(config), encoding="utf-8")
    again = load_config(path)
    assert again == config
    assert tomllib.loads(path.read_text())["boomerang"]["masses"][0]["label"] == COIN["label"]


@pytest.mark.parametrize(
    ("mass", "names"),
    [
        ({"mass_kg": 1.5, "position_m": [0, 0]}, ["boomerang.masses[1].mass_kg", "(0, 1]"]),
        ({"mass_kg": 0.0, "position_m": [0, 0]}, ["boomerang.masses[1].mass_kg", "(0, 1]"]),
        ({"mass_kg": 0.01, "position_m": [1.2, 0]}, ["boomerang.masses[1].position_m", "[-1, 1]"]),
        ({"mass_kg": 0.01, "position_m": [0]}, ["boomerang.masses[1].position_m", "at least 2"]),
        ({"mass_kg": 0.01}, ["boomerang.masses[1].position_m"]),
        ({"mass_kg": 0.01, "position_m": [0, 0], "where": 1}, ["allowed: mass_kg, position_m"]),
    ],
)
def test_a_bad_mass_names_its_key_and_range(mass, names):
    with pytest.raises(ConfigError) as err:
        config_from_dict({"boomerang": {"masses": [COIN, mass]}})
    for name in names:
        assert name in str(err.value)


def test_at_most_32_masses():
    config_from_dict({"boomerang": {"masses": [COIN] * 32}})
    with pytest.raises(ConfigError, match=r"boomerang\.masses.*at most 32"):
        config_from_dict({"boomerang": {"masses": [COIN] * 33}})


def test_the_cli_takes_masses_from_set_and_refuses_a_bad_one():
    runner = CliRunner()
    good = "boomerang.masses=[{mass_kg=0.005, position_m=[0.1, 0.0], label='coin'}]"
    result = runner.invoke(
        app, ["planform", "show", "--preset", "paper-v120", "--set", good, "--json"]
    )
    assert result.exit_code == 0, result.output
    assert '"added_mass_kg": 0.005' in result.output
    bad = "boomerang.masses=[{mass_kg=5, position_m=[0.1, 0.0]}]"
    result = runner.invoke(app, ["planform", "show", "--preset", "paper-v120", "--set", bad])
    assert result.exit_code == 2
    assert "boomerang.masses[0].mass_kg" in result.output


def test_a_mass_at_the_centre_is_the_heavier_measured_boomerang_to_both_models():
    """A mass m at the bare centre of mass gives both models the numbers of the same boomerang
    given as measured: ``mass_kg + m`` with the bare ``com_m`` and ``inertia_kgm2`` (parallel
    axes with zero arm). Compared where the models take them: the 6-DOF kernel's parameters
    (mass, tensor, element positions) and the paper model's (the masses agree to the last bits:
    a flight would only echo them at the integrator's tolerance)."""
    from boomsim.models.bet.model import params_of

    bare = mass_properties_of(config_from_dict({"boomerang": {"preset": "paper-v120"}}))
    com = [float(bare.com_b[0]), float(bare.com_b[1])]
    loaded = {"preset": "paper-v120", "masses": [{"mass_kg": 0.01, "position_m": com}]}
    measured = {
        "preset": "paper-v120",
        "mass_kg": bare.mass_kg + 0.01,
        "com_m": com,
        "inertia_kgm2": bare.inertia_b.tolist(),
    }
    configs = [
        config_from_dict({"boomerang": b, "model": {"name": "bet"}}) for b in (loaded, measured)
    ]
    a, b = (params_of(c) for c in configs)
    assert float(a.mass) == pytest.approx(float(b.mass), rel=1e-14)
    np.testing.assert_allclose(a.inertia_b, b.inertia_b, rtol=1e-14, atol=1e-20)
    np.testing.assert_allclose(a.elements, b.elements, rtol=1e-12, atol=1e-15)
    paper_a, paper_b = (params_and_state(c)[0] for c in configs)
    np.testing.assert_allclose(np.array(paper_a, float), np.array(paper_b, float), rtol=1e-12)
