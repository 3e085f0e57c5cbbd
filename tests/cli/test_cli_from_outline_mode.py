"""``boomsim planform from-outline`` writes its config with the usual permissions (issue 19,
part 2): ``0o666`` less the umask, as every other output — not mkstemp's ``0o600``.

Oracle: the mode a plain ``open(path, "w")`` gives a new file under the same umask.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest
from typer.testing import CliRunner

from boomsim.cli import app

EXAMPLE_SVG = Path(__file__).parents[2] / "examples" / "classic-two-blader.svg"


@pytest.mark.skipif(os.name != "posix", reason="POSIX permissions")
@pytest.mark.parametrize("umask", [0o022, 0o002])
def test_from_outline_writes_with_the_umask_permissions(tmp_path, umask):
    out = tmp_path / "mine.toml"
    previous = os.umask(umask)
    try:
        result = CliRunner().invoke(
            app, ["planform", "from-outline", str(EXAMPLE_SVG), "--out", str(out), "--json"]
        )
    finally:
        os.umask(previous)
    assert result.exit_code == 0, result.output
    assert stat.S_IMODE(out.stat().st_mode) == 0o666 & ~umask
    assert not [p for p in tmp_path.iterdir() if p.name != "mine.toml"]  # no temporary left
