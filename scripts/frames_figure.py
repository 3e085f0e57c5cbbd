"""Draw docs/img/frames.png: the angles and the disc frame of docs/conventions.md."""

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

theta = math.radians(70)
fig = plt.figure(figsize=(11, 5))

# (a) the disc seen from behind the thrower: θ between the spin axis n and the vertical
ax = fig.add_subplot(1, 2, 1)
ax.set_aspect("equal")
ax.axhline(0, color="0.6", lw=0.8)
n = np.array([math.sin(theta), math.cos(theta)])  # (y left, z up) seen from behind
plane = np.array([-n[1], n[0]])
ax.plot(*np.c_[-0.9 * plane, 0.9 * plane], color="tab:brown", lw=5, solid_capstyle="round")
ax.annotate("", xy=n * 0.9, xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=2))
ax.text(*(n * 0.95), "  n (spin axis,\n  lift side)", color="tab:red", va="center")
ax.annotate("", xy=(0, 1.0), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="k"))
ax.text(0.02, 1.02, "z (up)")
arc = np.linspace(math.pi / 2 - theta, math.pi / 2, 30)
ax.plot(0.45 * np.cos(arc), 0.45 * np.sin(arc), color="tab:red")
ax.text(0.2, 0.5, "θ", color="tab:red", fontsize=14)
ax.annotate("", xy=(1.0, 0), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="k"))
ax.text(1.05, 0.05, "y (thrower's left)", ha="left")
ax.text(0.05, -0.15, "x (the throw) points into the page", fontsize=8)
ax.set_xlim(1.1, -1.2)
ax.set_ylim(-0.3, 1.2)
ax.axis("off")
ax.set_title("(a) right-handed throw seen from behind: θ = 90° vertical, 0° flat", fontsize=9)

# (b) the non-spinning disc frame, seen from the +n side
ax = fig.add_subplot(1, 2, 2)
ax.set_aspect("equal")
circle = plt.Circle((0, 0), 1.0, fill=False, color="0.6", ls="--")
ax.add_patch(circle)
psi = math.radians(35)
# Z out of the page, flight to the right: X = back = left on the page, Y = Z × X = down
X, Y = np.array([-1.0, 0.0]), np.array([0.0, -1.0])
b = math.cos(psi) * Y - math.sin(psi) * X
ax.plot([0, b[0]], [0, b[1]], color="tab:brown", lw=6, solid_capstyle="round")
ax.text(*(b * 1.08), "blade 1: b(ψ) = cosψ·Y − sinψ·X", ha="left", va="top", fontsize=8)
for vec, name in ((X, "X (back along the flight)"), (Y, "Y (advancing side)")):
    ax.annotate("", xy=vec * 1.25, xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="k"))
    ax.text(*(vec * 1.3), name, ha="center", fontsize=9)
ax.annotate(
    "", xy=(1.5, 0.9), xytext=(0.8, 0.9), arrowprops=dict(arrowstyle="-|>", color="tab:blue", lw=2)
)
ax.text(0.8, 1.0, "flight V", color="tab:blue")
arc = np.linspace(-math.pi / 2, -math.pi / 2 + psi, 20)
ax.plot(0.35 * np.cos(arc), 0.35 * np.sin(arc), color="tab:red")
ax.text(0.1, -0.5, "ψ", color="tab:red", fontsize=13)
spin = np.linspace(0.3, 1.3, 20)
ax.plot(0.75 * np.cos(spin), 0.75 * np.sin(spin), color="tab:green")
ax.annotate(
    "",
    xy=(0.75 * np.cos(1.45), 0.75 * np.sin(1.45)),
    xytext=(0.75 * np.cos(1.3), 0.75 * np.sin(1.3)),
    arrowprops=dict(arrowstyle="-|>", color="tab:green"),
)
ax.text(0.55, 0.55, "spin ω about Z = n\n(out of the page)", color="tab:green", fontsize=8)
ax.text(-1.5, -1.75, "V_n = V·cosψ + r·ω (Eq. 1): > 0 flow from the leading edge", fontsize=8)
ax.set_xlim(-1.6, 1.7)
ax.set_ylim(-1.85, 1.5)
ax.axis("off")
ax.set_title("(b) disc frame (X, Y, Z) seen from the lift side", fontsize=9)
fig.tight_layout()
out = Path(__file__).resolve().parent.parent / "docs" / "img" / "frames.png"
fig.savefig(out, dpi=110)
print(out)
