"""Dimensional averaged loads (docs/paper-equations.md, N blades)."""

import math

import numpy as np
import pytest

from boomsim import averaged_coefficients, averaged_loads

TYPICAL = dict(
    density_kgpm3=1.225,
    speed_mps=20.0,
    omega_radps=2 * math.pi * 10,
    radius_m=0.15,
    chord_m=0.04,
    lift_offset_m=0.01,
    cl0_plus=0.4,
    cla_plus_per_rad=5.5,
    disk_aoa_rad=0.05,
    k0=-1.0,
    ka=-1.0,
    blades=2,
)


def test_loads_follow_the_notes_forms():
    c = averaged_coefficients(0.15 * 2 * math.pi * 10 / 20.0, -1.0, -1.0)
    q = 2 * 0.5 * 1.225 * 20.0**2 * 0.15 * 0.04
    loads = averaged_loads(**TYPICAL)
    assert loads.lift_n == pytest.approx(q * (0.4 * c.cl0 + 0.05 * 5.5 * c.cla), rel=1e-14)
    assert loads.roll_nm == pytest.approx(q * 0.15 * (0.4 * c.cmx0 + 0.05 * 5.5 * c.cmxa))
    assert loads.pitch_nm == pytest.approx(q * 0.01 * (0.4 * c.cmy0 + 0.05 * 5.5 * c.cmya))


def test_loads_scale_with_blades_and_allow_zero_cl0():
    two = averaged_loads(**TYPICAL)
    three = averaged_loads(**{**TYPICAL, "blades": 3})
    assert three.roll_nm == pytest.approx(1.5 * two.roll_nm)
    flat = averaged_loads(**{**TYPICAL, "cl0_plus": 0.0, "disk_aoa_rad": 0.0})
    assert flat.lift_n == 0.0 and np.isfinite(flat.pitch_nm)


@pytest.mark.parametrize(
    "field,value",
    [("speed_mps", 0.0), ("radius_m", -1.0), ("omega_radps", -3.0), ("blades", 0)],
)
def test_bad_loads_input_names_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        averaged_loads(**{**TYPICAL, field: value})
