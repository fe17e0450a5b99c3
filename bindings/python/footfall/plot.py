"""Pictures of terrain, plans and benchmark runs (matplotlib).

Top views in the world frame ``map`` (x right, y up), as `footfall terrain
sample --out F.png` and `footfall plan --png` draw them.
"""

import json

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

LEG_COLOURS = ["#e62828", "#285ae6", "#ff9600", "#00c8dc"]  # LF, RF, LH, RH
LEG_NAMES = ["LF", "RF", "LH", "RH"]


def _extent(fmap):
    ny, nx = fmap.shape
    x0, y0 = fmap.origin
    return [x0, x0 + nx * fmap.cell, y0, y0 + ny * fmap.cell]


def plot_terrain(fmap, ax=None, show_invalid=True):
    """Height as colour; invalid footholds shaded, no support left white."""
    if ax is None:
        _, ax = plt.subplots(figsize=(9, 9 * fmap.shape[0] / max(fmap.shape[1], 1) + 1))
    height = np.ma.masked_invalid(fmap.height)
    image = ax.imshow(height, origin="lower", extent=_extent(fmap), cmap="viridis")
    if show_invalid:
        invalid = np.ma.masked_where(fmap.valid | np.isnan(fmap.height), np.ones(fmap.shape))
        ax.imshow(invalid, origin="lower", extent=_extent(fmap), cmap="Reds", alpha=0.5,
                  vmin=0, vmax=1.5)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    plt.colorbar(image, ax=ax, label="height [m]", shrink=0.7)
    return ax


def plot_plan(fmap, result, ax=None, triangles_every=10):
    """The terrain, the body path, footsteps per leg, the COM track and a few
    support triangles."""
    ax = plot_terrain(fmap, ax)
    path = np.asarray(result.body_path)
    if len(path):
        ax.plot(path[:, 0], path[:, 1], color="white", lw=2.5, label="body path")
    com = np.asarray(result.com_track)
    if len(com):
        ax.plot(com[:, 0], com[:, 1], color="black", lw=1.2, label="COM")
    feet, legs = np.asarray(result.footsteps), np.asarray(result.legs)
    for leg in range(4):
        sel = legs == leg
        ax.scatter(feet[sel, 0], feet[sel, 1], s=14, color=LEG_COLOURS[leg],
                   edgecolor="black", linewidth=0.4, label=LEG_NAMES[leg], zorder=3)
    # The support triangle of every n-th state: the three feet down.
    down = {}
    for k, (p, leg) in enumerate(zip(feet, legs)):
        down[int(leg)] = p
        state = k - 3
        if state >= 0 and state % triangles_every == 0 and len(down) == 4:
            lifted = (int(legs[k]) if state > 0 else 3)
            nxt = {0: 3, 3: 1, 1: 2, 2: 0}[lifted]  # the crawl 1-4-2-3
            tri = np.array([down[j][:2] for j in range(4) if j != nxt] + [down[
                [j for j in range(4) if j != nxt][0]][:2]])
            ax.plot(tri[:, 0], tri[:, 1], color="0.85", lw=0.7)
    ax.set_title(f"{result.status.name}: {result.steps} steps")
    ax.legend(loc="upper right", fontsize=7)
    return ax


def plot_bench(runs, ax=None):
    """Success rate per scorer from `footfall plan --preset scorers --json F`
    (a path or the parsed JSON)."""
    if isinstance(runs, str):
        with open(runs) as f:
            runs = json.load(f)
    rows = runs["runs"] if isinstance(runs, dict) else runs
    scorers = sorted({r["scorer"] for r in rows})
    rate = [np.mean([r["status"] == "success" for r in rows if r["scorer"] == s])
            for s in scorers]
    if ax is None:
        _, ax = plt.subplots(figsize=(5, 3.5))
    ax.bar(scorers, [100 * r for r in rate], color="#3b528b")
    ax.set_ylabel("success [%]")
    ax.set_ylim(0, 100)
    return ax


def save(ax, path):
    """Write the figure of `ax` as PNG."""
    ax.figure.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(ax.figure)
