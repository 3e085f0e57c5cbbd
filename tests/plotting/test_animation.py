"""Animations of a flight (``Flight.animate``, ``boomsim fly --animate``): bounded frames, GIF and
MP4, the disc's attitude from either model, one clear error for a file that cannot be written."""

import math
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from boomsim import Flight, default_config, override, simulate
from boomsim.cli import app
from boomsim.plotting.animation import animation_frames, disc_normals

runner = CliRunner()


@pytest.fixture(scope="module")
def paper_flight():
    return simulate(default_config())


def _synthetic(n, *, theta_deg, phi_deg, state=None, columns=(), config=None):
    """A flight of ``n`` samples along a circle, with the given attitude series."""
    t = np.linspace(0.0, 10.0, n)
    a = 2 * np.pi * t / t[-1]
    series = {
        "t_s": t,
        "x_m": 10 * np.sin(a),
        "y_m": 10 * (1 - np.cos(a)),
        "z_m": 1.5 + np.sin(a / 2),
        "theta_deg": np.broadcast_to(theta_deg, t.shape),
        "phi_deg": np.broadcast_to(phi_deg, t.shape),
    }
    return Flight(
        series=series,
        state=np.empty((n, 0)) if state is None else state,
        status="time_limit",
        message="",
        events=(),
        config=config or default_config(),
        cl0_plus_used=0.0,
        extra={"state_columns": list(columns)},
    )


def _frames(path):
    with Image.open(path) as image:
        n, size = image.n_frames, image.size
        image.seek(0)
        first = np.asarray(image.convert("RGB"))
        image.seek(n - 1)
        last = np.asarray(image.convert("RGB"))
    return n, size, first, last


def test_gif_has_the_bounded_frames_its_size_and_moves(paper_flight, tmp_path):
    path = paper_flight.animate(tmp_path / "flight.gif", max_frames=8, dpi=50)
    n, size, first, last = _frames(path)
    assert (n, size) == (8, (320, 240))
    assert not np.array_equal(first, last)
    assert not list(tmp_path.glob(".*"))  # the temporary file was renamed, none left


def test_a_long_flight_is_resampled_to_at_most_max_frames(tmp_path):
    flight = _synthetic(200_001, theta_deg=60.0, phi_deg=0.0)
    frames = animation_frames(flight, 150)
    assert len(frames.t_s) == 150 and frames.position_m.shape == (150, 3)
    assert frames.t_s[0] == 0.0 and frames.t_s[-1] == 10.0
    assert np.allclose(frames.layover_deg, 30.0)
    n, *_ = _frames(flight.animate(tmp_path / "long.gif", max_frames=5, dpi=30))
    assert n == 5


def test_mp4_is_written(paper_flight, tmp_path):
    pytest.importorskip("imageio_ffmpeg")
    path = paper_flight.animate(tmp_path / "flight.mp4", max_frames=6, dpi=50)
    data = path.read_bytes()
    assert len(data) > 1000 and data[4:8] == b"ftyp"  # an ISO media file


def test_paper_attitude_from_theta_and_phi():
    """Oracle: docs/conventions.md, n = (−sinθ·sinφ, sinθ·cosφ, cosθ); a vertical disc of a
    right hand thrown along x has its normal (its lift) to the thrower's left, a left hand's to
    the right; a flat disc's normal is up."""
    assert np.allclose(disc_normals(_synthetic(3, theta_deg=0.0, phi_deg=0.0))[0], [0, 0, 1])
    assert np.allclose(disc_normals(_synthetic(3, theta_deg=90.0, phi_deg=0.0))[0], [0, 1, 0])
    left = override(default_config(), {"throw.handedness": "left"})
    flight = _synthetic(3, theta_deg=90.0, phi_deg=0.0, config=left)
    assert np.allclose(disc_normals(flight)[0], [0, -1, 0])


def test_quaternion_and_angle_attitudes_agree():
    """A 6-DOF state turned about x by θ: the quaternion path and the θ, φ path (φ as the 6-DOF
    model defines it, atan2(−n_x, n_y)) give the same normal."""
    theta = np.radians(np.linspace(10.0, 80.0, 5))
    state = np.zeros((5, 14))
    state[:, 6], state[:, 7] = np.cos(theta / 2), np.sin(theta / 2)
    n = np.column_stack([np.zeros(5), -np.sin(theta), np.cos(theta)])
    phi = np.degrees(np.arctan2(-n[:, 0], n[:, 1]))
    columns = "x y z vx vy vz q0 q1 q2 q3 p q r turn".split()
    bet = _synthetic(5, theta_deg=np.degrees(theta), phi_deg=phi, state=state, columns=columns)
    angles = _synthetic(5, theta_deg=np.degrees(theta), phi_deg=phi)
    assert np.allclose(disc_normals(bet), n)
    assert np.allclose(disc_normals(angles), n)


def test_fly_animate_writes_the_gif_with_the_other_files(tmp_path):
    gif = str(tmp_path / "f.gif")
    args = ["fly", "--no-plots", "--out", str(tmp_path), "--animate", gif, "--max-frames", "4"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    assert _frames(tmp_path / "f.gif")[0] == 4
    assert gif in result.stderr


def test_fly_animate_unknown_suffix_is_exit_2(tmp_path):
    result = runner.invoke(app, ["fly", "--out", str(tmp_path / "o"), "--animate", "f.avi"])
    assert result.exit_code == 2
    assert "--animate" in result.stderr and ".gif or .mp4" in result.stderr
    assert not (tmp_path / "o").exists()  # refused before anything was flown or written


def test_fly_animate_mp4_without_imageio_ffmpeg_says_how_to_install(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # import fails
    result = runner.invoke(app, ["fly", "--out", str(tmp_path), "--animate", "f.mp4"])
    assert result.exit_code == 2
    assert "--animate" in result.stderr and "boomsim[video]" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_flight_module_does_not_import_matplotlib():
    code = "import sys, boomsim.flight; print('matplotlib' in sys.modules)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.stdout.strip() == "False", result.stderr


@pytest.mark.parametrize(("bad", "error"), [(1, ValueError), (2.5, TypeError)])
def test_max_frames_out_of_range(bad, error):
    with pytest.raises(error, match="max_frames"):
        animation_frames(_synthetic(10, theta_deg=0.0, phi_deg=0.0), bad)


def test_frames_keep_the_ends_of_a_short_flight():
    frames = animation_frames(_synthetic(4, theta_deg=45.0, phi_deg=0.0), 150)
    assert len(frames.t_s) == 4
    assert math.isclose(frames.layover_deg[0], 45.0)
