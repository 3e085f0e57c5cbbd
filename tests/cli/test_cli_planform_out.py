"""``planform show --out`` (issue 19, part 2, item 7): a folder gets the drawing inside it, and
the message names the file really written.

Oracle: the folder's listing after the command.
"""

from __future__ import annotations

from typer.testing import CliRunner

from boomsim.cli import app


def _show(out):
    return CliRunner().invoke(app, ["planform", "show", "--preset", "paper-typical", "--out", out])


def test_an_existing_folder_gets_planform_png_inside(tmp_path):
    folder = tmp_path / "plots"
    folder.mkdir()
    result = _show(str(folder))
    assert result.exit_code == 0, result.output
    assert (folder / "planform.png").is_file()
    assert not (tmp_path / "plots.png").exists()
    assert str(folder / "planform.png") in result.stderr


def test_a_file_name_is_that_file(tmp_path):
    target = tmp_path / "mine.png"
    result = _show(str(target))
    assert result.exit_code == 0, result.output
    assert target.is_file() and str(target) in result.stderr


def test_a_new_name_without_a_suffix_is_made_a_folder(tmp_path):
    """``--out show/`` (or ``run.v2/``, whose dot is no suffix once the slash says folder, or a
    bare new name) where the folder does not exist yet: it is made and the drawing is
    planform.png inside it (before, matplotlib wrote show.png and the message named "show")."""
    for name in ("show/", "show2", "run.v2/"):
        folder = tmp_path / name.rstrip("/")
        result = _show(str(folder) + ("/" if name.endswith("/") else ""))
        assert result.exit_code == 0, result.output
        assert (folder / "planform.png").is_file()
        assert not (tmp_path / f"{name.rstrip('/')}.png").exists()
        assert str(folder / "planform.png") in result.stderr
