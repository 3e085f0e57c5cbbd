"""The polar look-up of the 6-DOF element loop: linear interpolation as ``np.interp``.

The loop guesses the bracketing interval from a uniform grid and walks from there
(``aero._element_sum``); the oracle is numpy's interpolation on uniform, irregular and narrow
tables, with the incidence wrapped into [−π, π) and held constant beyond the table's ends. The
look-up is read back from the loads of one element: with lift ⟂ the flow and drag along it,
``F_t·w + F_n·V_c = qU·cl·U²`` and ``F_n·w − F_t·V_c = qU·cd·U²``.
"""

import math

import numpy as np
import pytest

from boomsim.models.bet import (
    PRESETS,
    Air,
    BetOptions,
    TabulatedSection,
    discretize,
    kernel,
    mass_properties,
    pack_params,
)

PLANFORM = PRESETS["paper-typical"]


def _wrap(a):
    return a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))


def _tables():
    rng = np.random.default_rng(5)
    uniform = np.linspace(-math.pi, math.pi, 361)
    irregular = np.sort(rng.uniform(-math.pi, math.pi, 50))
    narrow = np.linspace(-0.5, 0.3, 17)  # values beyond the ends hold the end values
    for xs in (uniform, irregular, narrow):
        yield xs, np.sin(3 * xs) + xs, np.cos(xs) ** 2 + 0.1


def _element(xs, cl, cd):
    """One element flying the table in both flows (sharp edge switch, no section moment)."""
    section = TabulatedSection(xs, cl, cd, xs, cl, cd)
    params = pack_params(
        discretize(PLANFORM, 1), mass_properties(PLANFORM), section, Air(),
        options=BetOptions(switch_band_mps=0.0),
    )  # fmt: skip
    return params._replace(elements=params.elements[:1].copy())


def _coefficients(params, vc, w):
    """(incidence, cl, cd) of the element seen at chordwise speed ``vc`` and upwash ``w``."""
    el = params.elements[0]
    t, nrm = el[3:6], el[6:9]
    loads = kernel.body_loads(params, *(vc * t - w * nrm), 0.0, 0.0, 0.0)
    f = np.array(loads[:3])
    ft, fn = f @ t, f @ nrm
    qu3 = Air().density_kgpm3 * el[12] * math.hypot(vc, w) ** 3
    if vc >= 0.0:  # forward flow: incidence pitch + atan2(w, V_c)
        return el[11] + kernel.atan2(w, vc), (ft * w + fn * vc) / qu3, (fn * w - ft * vc) / qu3
    # reversed flow: the section seen from its trailing edge, incidence −pitch + atan2(w, |V_c|),
    # lift positive toward +nrm (its in-plane part changes sign with V_c)
    return -el[11] + kernel.atan2(w, -vc), -(ft * w + fn * vc) / qu3, (fn * w - ft * vc) / qu3


@pytest.mark.parametrize("table", list(_tables()), ids=["uniform", "irregular", "narrow"])
def test_lookup_equals_numpy_interpolation(table):
    xs, cl, cd = table
    params = _element(xs, cl, cd)
    rng = np.random.default_rng(11)
    targets = np.concatenate([rng.uniform(-math.pi, math.pi, 1500), xs, [math.pi, -math.pi]])
    for target in targets:
        # both flows (the same table): incidences within ±(90° + pitch), all an element meets
        a, got_cl, got_cd = _coefficients(params, 20.0 * math.cos(target), 20.0 * math.sin(target))
        w = _wrap(a)  # the incidence the element sees, as the loop computes it
        # numpy holds the end values beyond the ends, as the loop does (measured 9e-16)
        assert got_cl == pytest.approx(np.interp(w, xs, cl), rel=1e-14, abs=1e-14)
        assert got_cd == pytest.approx(np.interp(w, xs, cd), rel=1e-14, abs=1e-14)


def test_nan_incidence_gives_nan_loads():
    xs, cl, cd = next(_tables())
    params = _element(xs, cl, cd)
    el = params.elements[0]
    loads = kernel.body_loads(params, *(math.nan * el[3:6]), 0.0, 0.0, 0.0)
    assert all(math.isnan(v) for v in loads[:6])
