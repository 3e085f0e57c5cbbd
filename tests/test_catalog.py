"""The preset catalogue (``data/presets.json``) matches the planforms it is computed from.

Oracle: an independent recomputation from :mod:`boomsim.geometry.planform` (the inertia as the
spin average of the planform's tensor, ``I_x = (I_xx + I_yy)/2``), compared bit for bit — JSON
writes floats with ``repr``, which round-trips exactly. ``python tests/test_catalog.py``
rewrites the file after an intended change of a planform.
"""

from __future__ import annotations

import json
from pathlib import Path

from boomsim import catalog
from boomsim.geometry.elements import mass_properties
from boomsim.geometry.planform import PRESETS

DATA = Path(__file__).resolve().parents[1] / "src" / "boomsim" / "data" / "presets.json"


def expected() -> dict:
    table = {}
    for name, planform in PRESETS.items():
        inertia = mass_properties(planform).inertia_b
        table[name] = {
            "description": planform.description,
            "inertia_z_kgm2": float(inertia[2, 2]),
            "inertia_x_kgm2": float(0.5 * (inertia[0, 0] + inertia[1, 1])),
        }
    return table


def test_catalogue_matches_the_planforms_bit_for_bit():
    table = expected()
    assert catalog.preset_names() == tuple(PRESETS)
    assert catalog.preset_descriptions() == {n: e["description"] for n, e in table.items()}
    for name, entry in table.items():
        assert catalog.preset_inertia(name) == (entry["inertia_z_kgm2"], entry["inertia_x_kgm2"])


def test_unknown_preset_names_the_allowed_ones():
    try:
        catalog.preset_inertia("boomer")
    except ValueError as exc:
        assert "boomerang.preset = 'boomer'" in str(exc) and "paper-v120" in str(exc)
    else:  # pragma: no cover
        raise AssertionError("no error for an unknown preset")


def test_config_validates_a_preset_without_importing_a_model():
    """Oracle: ``sys.modules`` of a fresh interpreter (the import-linter contract checks the
    static imports; this checks what actually runs)."""
    import subprocess
    import sys

    code = (
        "import sys, boomsim.config as c\n"
        "b = c.Boomerang(preset='paper-v120')\n"
        "assert b.iz_kgm2 > 0\n"
        "print(sorted(m for m in sys.modules if m.startswith('boomsim.models')))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


if __name__ == "__main__":  # rewrite the catalogue after an intended change of a planform
    DATA.write_text(json.dumps(expected(), indent=1) + "\n", encoding="utf-8")
