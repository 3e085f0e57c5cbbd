"""The README's Python example runs as printed (a user's first contact must not be stale)."""

import re
import warnings
from pathlib import Path

import _pins

README = Path(__file__).resolve().parents[2] / "README.md"


def test_readme_python_example_runs(capsys, tmp_path, monkeypatch):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks, "README has a ```python example"
    monkeypatch.chdir(tmp_path)  # in case the example writes a file
    (tmp_path / "examples").symlink_to(README.parent / "examples")  # paths as from the repo root
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for block in blocks:
            exec(compile(block, "README.md", "exec"), {})
    printed = capsys.readouterr().out.split("\n")
    # the 6-DOF return of paper-v120: the number the README's comment prints, to its rounding or
    # to the flight's measured cross-machine spread (its regression pin's tolerance), the larger
    said = re.search(r"the 6-DOF blade-element model: ([0-9.]+) m", README.read_text())
    assert said, "README says what the 6-DOF return misses by"
    spread = _pins.load_tolerances()["paper-v120|returning_throw|bet"]["miss_distance_m"]
    assert abs(float(printed[1]) - float(said.group(1))) <= max(0.005, spread)
