"""CITATION.cff, the changelog and ``boomsim --version`` agree with the package (issue 23 item 5).

Oracle: the package's own ``boomsim.__version__`` and pyproject's license; the Citation File
Format 1.2.0 keys (``cff-version``, ``message``, ``title``, ``authors`` required).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from typer.testing import CliRunner

import boomsim
from boomsim.cli import app

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def citation() -> dict:
    yaml = pytest.importorskip("yaml")
    return yaml.safe_load((ROOT / "CITATION.cff").read_text(encoding="utf-8"))


def test_citation_version_cli_version_and_package_version_agree(citation):
    result = CliRunner().invoke(app, ["--version"])
    assert result.exit_code == 0, result.output
    assert result.stdout.strip() == boomsim.__version__
    assert str(citation["version"]) == boomsim.__version__
    assert CliRunner().invoke(app, ["version"]).stdout.strip() == boomsim.__version__


def test_citation_is_cff_1_2_0_with_the_project_license_and_the_paper(citation):
    assert citation["cff-version"] == "1.2.0"
    assert citation["message"] and citation["title"]
    assert citation["authors"] == [{"name": "The boomsim developers"}]
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert citation["license"] == pyproject["project"]["license"]
    (paper,) = citation["references"]
    assert paper["title"].startswith("Flight Dynamics of Boomerangs: Impact of Reversal of")
    assert [a["family-names"] for a in paper["authors"]] == ["Gudem", "Schütz", "Holland"]
    assert paper["year"] == 2019


def test_changelog_keeps_a_changelog():
    text = (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
    assert text.startswith("# Changelog\n")
    assert "https://keepachangelog.com/en/1.1.0/" in text
    assert "## [Unreleased]" in text
    for section in ("### Added", "### Changed", "### Fixed"):
        assert section in text
