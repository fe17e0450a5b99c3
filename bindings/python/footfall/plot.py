"""Pictures of terrain, plans and benchmark runs (matplotlib).

Top views in the world frame ``map`` (x right, y up), as `footfall terrain
sample --out F.png` and `footfall plan --png` draw them.
"""

import json
import os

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


def _wilson(k, n, z=1.959963984540054):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def _bench_rows(runs):
    """Rows from a bench output folder, a runs.csv, run_suite's rows, or the
    JSON of `footfall plan --preset scorers --json F`."""
    if isinstance(runs, str):
        if os.path.isdir(runs):
            runs = os.path.join(runs, "runs.csv")
        if runs.endswith(".json"):
            with open(runs) as f:
                runs = json.load(f)
        else:
            from . import read_runs
            return read_runs(runs)
    if isinstance(runs, dict):
        runs = runs["runs"]
    rows = list(runs)
    for r in rows:
        r.setdefault("kind", "all")
    return rows


def plot_bench(runs, what="success", ax=None):
    """What `footfall bench` plots, from its output folder (or runs.csv, or
    run_suite(...).rows): `what="success"` is the success rate per terrain
    kind and scorer with 95 % Wilson intervals; `what="margin"` the median
    and quartiles of each run's smallest margin [mm]."""
    rows = _bench_rows(runs)
    kinds = list(dict.fromkeys(r["kind"] for r in rows)) + ["all"]
    scorers = list(dict.fromkeys(r["scorer"] for r in rows))
    if ax is None:
        _, ax = plt.subplots(figsize=(max(6, 1.1 * len(kinds) + 2), 4))
    width = 0.8 / max(len(scorers), 1)
    for k, s in enumerate(scorers):
        values, low, high = [], [], []
        for kind in kinds:
            mine = [r for r in rows if r["scorer"] == s and (kind == "all" or r["kind"] == kind)]
            if what == "success":
                n, ok = len(mine), sum(r["status"] == "success" for r in mine)
                lo, hi = _wilson(ok, n)
                v = 100 * ok / n if n else np.nan
                values.append(v)
                low.append(v - 100 * lo if n else 0)
                high.append(100 * hi - v if n else 0)
            elif what == "margin":
                m = [1e3 * float(r["min_margin_m"]) for r in mine
                     if int(r["steps"]) > 0 and np.isfinite(float(r["min_margin_m"]))]
                v = np.median(m) if m else np.nan
                values.append(v)
                low.append(v - np.percentile(m, 25) if m else 0)
                high.append(np.percentile(m, 75) - v if m else 0)
            else:
                raise ValueError(f"plot_bench: what must be 'success' or 'margin', got {what!r}")
        x = np.arange(len(kinds)) + (k - (len(scorers) - 1) / 2) * width
        ax.bar(x, values, width, yerr=[low, high], capsize=2, label=s)
    ax.set_xticks(np.arange(len(kinds)))
    ax.set_xticklabels(kinds, rotation=30, ha="right")
    if what == "success":
        ax.set_ylabel("success [%]")
        ax.set_ylim(0, 100)
    else:
        ax.set_ylabel("min margin [mm]")
        ax.axhline(0, color="black", lw=0.8)
    ax.legend(fontsize=8)
    return ax


def save(ax, path):
    """Write the figure of `ax` as PNG."""
    ax.figure.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(ax.figure)
