"""The wheel works on its own (issue 23, item 5): built from the sources, installed with
``--no-deps`` in a fresh virtual environment outside the checkout, it runs ``fly``, ``presets
--show``, ``figures`` and ``serve``, and carries every package file that is not Python.

The new environment sees the project environment's dependencies through a ``.pth`` line (no
network install); a ``.pth`` file's paths are added without processing the ``.pth`` files they
hold, so the editable boomsim of the project environment cannot leak in — checked, not assumed:
``boomsim.__file__`` must lie in the new environment.

The installed commands run with ``NUMBA_DISABLE_JIT=1``: numba keys its cache on the source
file's path and time, so an environment made afresh compiles every kernel again (a minute on a
busy machine); this test is about what the wheel holds, and the compiled kernels of these very
sources are what the rest of the suite runs.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import sysconfig
import time
import tomllib
import urllib.request
import zipfile
from pathlib import Path

import pytest

import boomsim

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
#: Files a build needs besides src/ (pyproject's readme and license files).
BUILD_FILES = ("pyproject.toml", "README.md", "LICENSE")
#: Caches that live beside the sources and are not package files.
NOT_PACKAGE = ("__pycache__", "*.pyc", "*.nbi", "*.nbc", "*.egg-info", ".*")
#: The project environment's pip (it installs into the new environment with --python).
PIP = (sys.executable, "-m", "pip")


def _run(args, *, timeout=240, **kwargs):
    result = subprocess.run(
        [str(a) for a in args], capture_output=True, text=True, timeout=timeout, **kwargs
    )
    assert result.returncode == 0, f"{args}\n{result.stdout}\n{result.stderr}"
    return result


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel, built from a copy of the sources (the checkout gets no build/ folder)."""
    tree = tmp_path_factory.mktemp("tree")
    for name in BUILD_FILES:
        shutil.copy2(ROOT / name, tree / name)
    shutil.copytree(ROOT / "src", tree / "src", ignore=shutil.ignore_patterns(*NOT_PACKAGE))
    dist = tmp_path_factory.mktemp("dist")
    _run([*PIP, "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", dist, tree])
    (path,) = dist.glob("boomsim-*.whl")
    return path


@pytest.fixture(scope="module")
def venv(wheel, tmp_path_factory) -> Path:
    """A fresh environment with the wheel installed, the dependencies seen through a .pth."""
    env = tmp_path_factory.mktemp("venv") / "env"
    _run([sys.executable, "-m", "venv", "--without-pip", env])
    python = env / "bin" / "python"
    code = "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    site = Path(_run([python, "-c", code]).stdout.strip())
    deps = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (site / "project-deps.pth").write_text("\n".join(sorted(deps)) + "\n")
    _run([*PIP, "--python", python, "install", "--no-deps", "-q", wheel])
    return env


def _env() -> dict[str, str]:
    """The subprocesses' environment: no PYTHONPATH that could point at the checkout, no JIT."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["NUMBA_DISABLE_JIT"] = "1"
    return env


def test_the_wheel_holds_every_package_file(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    package = ROOT / "src" / "boomsim"
    data = [
        p.relative_to(ROOT / "src").as_posix()
        for p in package.rglob("*")
        if p.is_file() and p.suffix != ".py" and not _ignored(p.relative_to(package))
    ]
    assert any(n.startswith("boomsim/data/presets/") for n in data)
    assert any(n.startswith("boomsim/web/static/") for n in data)
    assert [n for n in data if n not in names] == []
    sources = [p.relative_to(ROOT / "src").as_posix() for p in package.rglob("*.py")]
    assert [n for n in sources if n not in names and "__pycache__" not in n] == []


def _ignored(relative: Path) -> bool:
    return any(
        part == "__pycache__" or part.startswith(".") or part.endswith(".egg-info")
        for part in relative.parts
    ) or relative.suffix in (".pyc", ".nbi", ".nbc")


def test_the_installed_wheel_is_the_one_that_runs(venv, tmp_path):
    code = "import boomsim, importlib.metadata as m; print(boomsim.__file__, m.version('boomsim'))"
    out = _run([venv / "bin" / "python", "-c", code], cwd=tmp_path, env=_env())
    file, version = out.stdout.split()
    assert Path(file).resolve().is_relative_to(venv.resolve())
    assert version == boomsim.__version__
    out = _run([venv / "bin" / "boomsim", "--version"], cwd=tmp_path, env=_env())
    assert out.stdout.strip() == boomsim.__version__


def test_the_installed_cli_flies_shows_a_preset_and_draws_a_figure(venv, tmp_path):
    boomsim_exe, env = venv / "bin" / "boomsim", _env()
    _run([boomsim_exe, "fly", "--out", "X"], cwd=tmp_path, env=env)
    for name in ("flight.csv", "flight.json", "ground_track.png", "theta.png"):
        assert (tmp_path / "X" / name).stat().st_size > 100, name
    shown = _run([boomsim_exe, "presets", "--show", "paper-v120"], cwd=tmp_path, env=env)
    assert tomllib.loads(shown.stdout)  # the preset's TOML, read from the installed package
    _run([boomsim_exe, "figures", "--only", "13", "--out", "Y"], cwd=tmp_path, env=env)
    assert (tmp_path / "Y" / "fig13.png").stat().st_size > 1000
    assert (tmp_path / "Y" / "fig13.csv").stat().st_size > 10


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _get(url: str, data: bytes | None = None, timeout: float = 120.0) -> tuple[int, bytes]:
    headers = {"content-type": "application/json"} if data is not None else {}
    request = urllib.request.Request(url, data=data, headers=headers)
    with urllib.request.urlopen(request, timeout=timeout) as response:
        return response.status, response.read()


def test_the_installed_serve_answers_the_page_and_a_flight(venv, tmp_path):
    port = _free_port()
    server = subprocess.Popen(
        [venv / "bin" / "boomsim", "serve", "--port", str(port)],
        cwd=tmp_path,
        env=_env(),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    try:
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 90
        while True:
            try:
                status, page = _get(base + "/", timeout=5)
                break
            except OSError:
                assert server.poll() is None, server.stderr.read().decode()
                assert time.monotonic() < deadline, "boomsim serve did not answer"
                time.sleep(0.3)
        assert status == 200 and b"<html" in page.lower()
        body = json.dumps({"solver": {"max_time_s": 1.0}}).encode()
        status, answer = _get(base + "/api/fly", data=body)
        assert status == 200
        flight = json.loads(answer)
        assert flight["trajectory"]["t_s"][-1] == pytest.approx(1.0)
    finally:
        server.terminate()
        server.wait(timeout=30)
