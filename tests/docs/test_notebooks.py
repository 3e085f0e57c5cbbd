"""The example notebooks run from a clean kernel (issue 23, item 3).

Each notebook of ``examples/notebooks/`` is executed top to bottom with nbclient in a fresh
kernel of *this* environment's interpreter: ``ipykernel install --prefix`` writes a kernel spec
into a temporary folder (found through ``JUPYTER_PATH``), and the test checks that the spec
starts ``sys.executable`` — never a system Python that happens to be called ``python3``. No cell
may raise, and the outputs a reader looks for must be there: the results' HTML views (their
``_repr_html_``), the plot, the report written.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat", reason="nbformat is not installed (the dev extra)")
nbclient = pytest.importorskip("nbclient", reason="nbclient is not installed (the dev extra)")
pytest.importorskip("ipykernel", reason="ipykernel is not installed (the dev extra)")

pytestmark = pytest.mark.slow

NOTEBOOKS = Path(__file__).resolve().parents[2] / "examples" / "notebooks"
KERNEL = "boomsim-test"

#: What each notebook must show: (output type, text it contains).
EXPECTED = {
    "getting-started.ipynb": [
        ("text/html", "Flight (paper model)"),
        ("text/html", 'data-key="miss_distance_m"'),
        ("image/png", ""),
        ("text/plain", "flight.html True"),
    ],
    "design-study.ipynb": [
        ("text/html", "Flight (bet model)"),
        ("text/html", "SweepResult (paper model): 9 cases"),
        ("text/html", "AssessResult (paper model)"),
        ("text/plain", "(0.055, [6.0, 6.0])"),
    ],
}


@pytest.fixture(scope="module")
def kernel(tmp_path_factory) -> str:
    """A kernel spec of this interpreter in a temporary prefix, put on ``JUPYTER_PATH``."""
    prefix = tmp_path_factory.mktemp("jupyter")
    subprocess.run(
        [sys.executable, "-m", "ipykernel", "install", "--prefix", str(prefix), "--name", KERNEL],
        check=True,
        capture_output=True,
        timeout=120,
    )
    share = prefix / "share" / "jupyter"
    spec = json.loads((share / "kernels" / KERNEL / "kernel.json").read_text())
    assert spec["argv"][0] == sys.executable
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("JUPYTER_PATH", str(share))
        yield KERNEL


def _texts(notebook) -> list[tuple[str, str]]:
    found = []
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            if output.get("output_type") == "stream":
                found.append(("text/plain", output.get("text", "")))
            for kind, value in output.get("data", {}).items():
                found.append((kind, value if isinstance(value, str) else "".join(value)))
    return found


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_notebook_runs_from_a_clean_kernel(name, kernel, tmp_path):
    notebook = nbformat.read(NOTEBOOKS / name, as_version=4)
    assert all(not c.get("outputs") for c in notebook.cells if c.cell_type == "code"), (
        "commit the notebook without outputs"
    )
    client = nbclient.NotebookClient(
        notebook, kernel_name=kernel, timeout=300, resources={"metadata": {"path": str(tmp_path)}}
    )
    client.execute()  # raises CellExecutionError, naming the cell, when one fails
    errors = [o for c in notebook.cells for o in c.get("outputs", []) if o.output_type == "error"]
    assert errors == []
    texts = _texts(notebook)
    for kind, needle in EXPECTED[name]:
        assert any(k == kind and needle in t for k, t in texts), (kind, needle)


def test_every_notebook_is_tested():
    assert sorted(p.name for p in NOTEBOOKS.glob("*.ipynb")) == sorted(EXPECTED)
