"""Animations of one flight: the 3D path with the disc drawn at each instant (GIF or MP4).

Each frame shows the thrower at the origin, the whole path faintly, a fading trail behind the
boomerang, the disc as a circle in its plane (seen from its rounded side, with a short stick
along the disc normal ``n``), a clock and the layover angle ``90° − θ`` (θ: the angle between
``n`` and the vertical; ``docs/conventions.md``).

The attitude comes from the 6-DOF quaternions (``Flight.state[:, 6:10]``) when the flight has
them, else from the θ and φ series, which both models write (the paper model's only attitude;
a flight read back with :func:`boomsim.load_flight` has no raw state). The flight is resampled at
evenly spaced times to at most ``max_frames`` frames, however long it is.

GIFs are written with Pillow (a dependency of matplotlib); MP4s with the ffmpeg binary that the
``imageio-ffmpeg`` package ships (``pip install 'boomsim[video]'``), never a system download.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, NamedTuple

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FFMpegWriter, PillowWriter
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from boomsim._io import atomic_file

__all__ = [
    "ANIMATION_SUFFIXES",
    "DEFAULT_FPS",
    "DEFAULT_MAX_FRAMES",
    "AnimationFrames",
    "animate_flight",
    "animation_frames",
    "check_animation_path",
    "disc_normals",
]

#: File suffixes an animation can be written as.
ANIMATION_SUFFIXES = (".gif", ".mp4")
#: Frames of an animation at most, unless asked otherwise.
DEFAULT_MAX_FRAMES = 150
#: Frames per second of an animation, unless asked otherwise [1/s].
DEFAULT_FPS = 20
#: The largest ``max_frames`` accepted (a bound on the time and the file, whatever is asked).
MAX_FRAMES_LIMIT = 2000
#: Size of a frame [inches]; at the default 100 dpi, 640 × 480 pixels (even, as H.264 needs).
FIGSIZE_IN = (6.4, 4.8)
#: Fraction of the frames that the fading trail spans.
TRAIL_FRACTION = 0.2
#: Radius of the drawn disc as a fraction of the flight's extent (a real one would be a dot).
DISC_DRAW_FRACTION = 0.06
#: Height of the box drawn, at least, as a fraction of the flight's extent.
MIN_HEIGHT_FRACTION = 0.3

_INSTALL_VIDEO = "pip install 'boomsim[video]' (or pip install imageio-ffmpeg)"


class AnimationFrames(NamedTuple):
    """A flight resampled to the frames of its animation (throw frame: x along the throw, y left,
    z up)."""

    t_s: np.ndarray
    """Time of each frame [s], evenly spaced from the release to the end."""
    position_m: np.ndarray
    """Boomerang position (n, 3) [m]."""
    normal: np.ndarray
    """Unit disc normal, the rounded side (n, 3) [-]."""
    layover_deg: np.ndarray
    """Layover angle 90° − θ [deg]: 90 for a flat disc, 0 for a vertical one."""


def check_animation_path(path: str | Path) -> Path:
    """``path`` as a Path, once its suffix is one written here and, for an MP4, ffmpeg is found.

    Raises
    ------
    ValueError
        When the suffix is not one of :data:`ANIMATION_SUFFIXES`.
    ImportError
        For an MP4 without the ``imageio-ffmpeg`` package (the message says how to install it).
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in ANIMATION_SUFFIXES:
        allowed = " or ".join(ANIMATION_SUFFIXES)
        raise ValueError(f"{path.name!r}: an animation's file must end in {allowed}")
    if suffix == ".mp4":
        _ffmpeg_exe()
    return path


def _ffmpeg_exe() -> str:
    try:
        import imageio_ffmpeg
    except ImportError:
        raise ImportError(
            f"an MP4 needs the ffmpeg of the imageio-ffmpeg package: {_INSTALL_VIDEO};"
            " a .gif needs nothing more"
        ) from None
    return str(imageio_ffmpeg.get_ffmpeg_exe())


def disc_normals(flight: Any) -> np.ndarray:
    """The unit disc normal (rounded side) at each output time, in the throw frame, (n, 3) [-].

    From the 6-DOF quaternions when the flight has them, else from θ and φ: with the paper's
    Z–X–Z angles ``n = (−sinθ·sinφ, sinθ·cosφ, cosθ)`` in the earth frame of the right-handed
    twin (``docs/conventions.md``, Eqs 25–27), turned to the throw frame by the initial heading and
    mirrored (``y → −y``) for a left hand.
    """
    columns = list(flight.extra.get("state_columns", []))
    state = np.asarray(flight.state)
    if columns[6:10] == ["q0", "q1", "q2", "q3"] and state.ndim == 2 and state.shape[1] >= 10:
        from boomsim.models.bet.attitude import disc_normal_t

        return disc_normal_t(flight)
    s = flight.series
    theta = np.radians(s["theta_deg"])
    sign = 1.0 if flight.config.throw.handedness == "right" else -1.0
    a = np.radians(s["phi_deg"]) - flight.config.throw.heading_rad
    return np.column_stack(
        [-sign * np.sin(theta) * np.sin(a), sign * np.sin(theta) * np.cos(a), np.cos(theta)]
    )


def animation_frames(flight: Any, max_frames: int = DEFAULT_MAX_FRAMES) -> AnimationFrames:
    """The flight at ``min(max_frames, samples)`` evenly spaced times (linear interpolation; the
    interpolated normals are normalised again).

    Parameters
    ----------
    flight : Flight
        Either model's.
    max_frames : int
        Most frames [-], 2 to :data:`MAX_FRAMES_LIMIT`.
    """
    if isinstance(max_frames, bool) or not isinstance(max_frames, int | np.integer):
        raise TypeError(f"max_frames must be a whole number, got {max_frames!r}")
    if not 2 <= max_frames <= MAX_FRAMES_LIMIT:
        raise ValueError(f"max_frames = {max_frames}: must be between 2 and {MAX_FRAMES_LIMIT}")
    s = flight.series
    t = np.asarray(s["t_s"], dtype=float)
    if t.size < 2:
        raise ValueError("the flight has fewer than two samples: nothing to animate")
    n = int(min(max_frames, t.size))
    t_frames = np.linspace(t[0], t[-1], n)
    position = np.column_stack([np.interp(t_frames, t, s[k]) for k in ("x_m", "y_m", "z_m")])
    normals = disc_normals(flight)
    normal = np.column_stack([np.interp(t_frames, t, normals[:, k]) for k in range(3)])
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    layover = 90.0 - np.interp(t_frames, t, s["theta_deg"])
    return AnimationFrames(t_frames, position, normal, layover)


def _disc_outline(centre: np.ndarray, normal: np.ndarray, radius: float) -> np.ndarray:
    """Points (40, 3) of the circle of ``radius`` about ``centre`` in the plane normal to
    ``normal``."""
    helper = np.array([0.0, 0.0, 1.0]) if abs(normal[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    u = np.cross(normal, helper)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    a = np.linspace(0.0, 2.0 * np.pi, 40)
    return centre + radius * (np.outer(np.cos(a), u) + np.outer(np.sin(a), v))


def _limits(frames: AnimationFrames) -> tuple[np.ndarray, np.ndarray, float]:
    """Lower and upper corners of the box drawn (the path, the thrower, the ground) and the
    drawn disc radius [m]."""
    p = np.vstack([frames.position_m, np.zeros((1, 3))])
    span = float(max(np.ptp(p[:, 0]), np.ptp(p[:, 1]), np.ptp(p[:, 2]), 1.0))
    radius = DISC_DRAW_FRACTION * span
    pad = 1.5 * radius
    lower = p.min(axis=0) - pad
    upper = p.max(axis=0) + pad
    lower[2] = 0.0
    upper[2] = max(upper[2], MIN_HEIGHT_FRACTION * span)  # a flat flight still has a sky
    return lower, upper, radius


def _scene(flight: Any, frames: AnimationFrames, dpi: int):
    """The figure, and a function that draws frame ``i`` into it."""
    fig = plt.figure(figsize=FIGSIZE_IN, dpi=dpi)
    ax = fig.add_subplot(projection="3d")
    lower, upper, radius = _limits(frames)
    ax.set(xlim=(lower[0], upper[0]), ylim=(lower[1], upper[1]), zlim=(lower[2], upper[2]))
    ax.set_box_aspect(tuple(np.maximum(upper - lower, 1e-3)))
    ax.set_xlabel("x: along the throw [m]", fontsize=7)
    ax.set_ylabel("y: left [m]", fontsize=7)
    ax.set_zlabel("z [m]", fontsize=7)
    ax.tick_params(labelsize=6)
    s = flight.series
    step = max(1, len(s["t_s"]) // 2000)  # the whole path, in at most ~2000 points
    x, y, z = (np.asarray(s[k])[::step] for k in ("x_m", "y_m", "z_m"))
    ax.plot(x, y, z, color="0.75", lw=0.8)
    ax.plot(x, y, np.zeros(len(x)), color="0.88", lw=0.6)  # its shadow on the ground
    p = frames.position_m
    ax.scatter([0.0], [0.0], [0.0], marker="*", color="k", s=90)
    ax.text(0.0, 0.0, 0.0, "  thrower", fontsize=7)
    trail = Line3DCollection([p[:2]], lw=2.0)
    ax.add_collection3d(trail, autolim=False)
    disc = Poly3DCollection(
        [_disc_outline(p[0], frames.normal[0], radius)],
        facecolor="tab:orange",
        edgecolor="tab:red",
        alpha=0.8,
        lw=1.0,
    )
    ax.add_collection3d(disc, autolim=False)
    (stick,) = ax.plot([], [], [], color="tab:red", lw=1.5)
    label = fig.text(0.02, 0.95, "", fontsize=9, family="monospace", va="top")
    model = flight.config.model.name
    fig.suptitle(f"boomsim: {model} model (disc drawn {radius:.2g} m in radius)", fontsize=8)
    n_trail = max(2, int(TRAIL_FRACTION * len(p)))

    def draw(i: int):
        first = max(0, i - n_trail)
        if i > first:
            trail.set_segments(np.stack([p[first:i], p[first + 1 : i + 1]], axis=1))
        else:
            trail.set_segments([p[:1].repeat(2, axis=0)])
        alpha = np.linspace(0.05, 1.0, max(i - first, 1))
        trail.set_color([(0.12, 0.47, 0.71, a) for a in alpha])
        disc.set_verts([_disc_outline(p[i], frames.normal[i], radius)])
        tip = p[i] + 0.8 * radius * frames.normal[i]
        stick.set_data_3d([p[i, 0], tip[0]], [p[i, 1], tip[1]], [p[i, 2], tip[2]])
        label.set_text(
            f"t = {frames.t_s[i]:5.2f} s\nlayover 90° − θ = {frames.layover_deg[i]:5.1f}°"
        )
        return trail, disc, stick, label

    return fig, draw


def animate_flight(
    flight: Any,
    path: str | Path,
    *,
    fps: int = DEFAULT_FPS,
    max_frames: int = DEFAULT_MAX_FRAMES,
    dpi: int = 100,
) -> Path:
    """Write the animation of ``flight`` to ``path`` (``.gif`` or ``.mp4``), whole or not at all.

    Parameters
    ----------
    flight : Flight
        Either model's (the 6-DOF quaternions are used when present).
    path : str or Path
        The file, ending in ``.gif`` (Pillow) or ``.mp4`` (ffmpeg of ``imageio-ffmpeg``); its
        folder must exist. Written under a temporary name and renamed when complete.
    fps : int
        Frames per second of the file [1/s], 1 to 60.
    max_frames : int
        Most frames [-] (the flight is resampled to at most this many, 2 to 2000).
    dpi : int
        Pixels per inch of the 6.4 × 4.8 inch frame [1/in], 20 to 300 (even pixel sizes for MP4
        at multiples of 5).

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    ValueError
        A suffix other than ``.gif``/``.mp4``, or a number out of its range.
    ImportError
        An MP4 without ``imageio-ffmpeg``.
    """
    path = check_animation_path(path)
    for name, value, lo, hi in (("fps", fps, 1, 60), ("dpi", dpi, 20, 300)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer):
            raise TypeError(f"{name} must be a whole number, got {value!r}")
        if not lo <= value <= hi:
            raise ValueError(f"{name} = {value}: must be between {lo} and {hi}")
    frames = animation_frames(flight, max_frames)
    mp4 = path.suffix.lower() == ".mp4"
    with matplotlib.rc_context():  # the ffmpeg path is set for this call only
        if mp4:
            matplotlib.rcParams["animation.ffmpeg_path"] = _ffmpeg_exe()
        fig, draw = _scene(flight, frames, dpi)
        try:
            writer = (
                FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
                if mp4
                else PillowWriter(fps=fps)
            )
            # The writer's own loop, not FuncAnimation.save: that draws every frame twice on
            # Agg (once for the idle redraw, once for the grab).
            with atomic_file(path) as tmp, writer.saving(fig, str(tmp), dpi):
                for i in range(len(frames.t_s)):
                    draw(i)
                    writer.grab_frame()
        finally:
            plt.close(fig)
    return path
