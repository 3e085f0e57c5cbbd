"""The docs site builds in strict mode (``make docs``): every page in the navigation, no broken
link, an API reference generated from the docstrings.

Oracle: the files MkDocs writes, against the pages of ``docs/`` and the public names of the
package.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("mkdocs", reason="the docs site needs the dev extra (mkdocs)")

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("site")
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--quiet", "-d", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return out


def test_every_docs_page_is_built(site):
    pages = sorted(p.stem for p in (ROOT / "docs").glob("*.md"))
    missing = [p for p in pages if p != "index" and not (site / p / "index.html").is_file()]
    assert not missing, missing
    assert (site / "index.html").is_file() and (site / "search" / "search_index.json").is_file()


def test_every_docs_page_is_in_the_navigation():
    import yaml

    class _Loader(yaml.SafeLoader):  # mkdocs.yml may hold !!python tags; the nav does not
        pass

    nav = yaml.load((ROOT / "mkdocs.yml").read_text(), Loader=_Loader)["nav"]

    def pages(node):
        if isinstance(node, str):
            yield node
        elif isinstance(node, list):
            for item in node:
                yield from pages(item)
        elif isinstance(node, dict):
            for value in node.values():
                yield from pages(value)

    listed = set(pages(nav))
    on_disk = {p.relative_to(ROOT / "docs").as_posix() for p in (ROOT / "docs").rglob("*.md")}
    assert on_disk - listed == set(), "pages missing from mkdocs.yml's nav"
    assert listed - on_disk == set(), "nav entries without a page"


def test_api_reference_is_generated_from_docstrings(site):
    import boomsim

    html = (site / "api" / "simulate" / "index.html").read_text(encoding="utf-8")
    assert "simulate" in html and "default_config" in html
    first_line = boomsim.simulate.__doc__.strip().splitlines()[0]
    assert first_line.split()[0] in html
    flights = (site / "api" / "flight" / "index.html").read_text(encoding="utf-8")
    assert "summary" in flights and "to_dataframe" in flights
