"""Pictures of terrain, plans and benchmark runs (matplotlib).

Top views in the world frame ``map`` (x right, y up) with the elements and
colours of the C++ picture `footfall plan --png/--svg` draws (and
`footfall.save_plan_picture` writes): axes in metres, a scale bar, a height
colour bar, invalid cells tinted by reason, the body path, the footsteps by
leg, the start pose and the goal, a legend naming them, and a title with the
status and cause. The colours come from `footfall.picture_colours()`.
"""

import json
import math
import os

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.patheffects as pe  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import to_rgb  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch  # noqa: E402
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar  # noqa: E402

from . import _footfall  # noqa: E402

COLOURS = _footfall.picture_colours()
LEG_NAMES = ["LF", "RF", "LH", "RH"]
LEG_COLOURS = [COLOURS[name] for name in LEG_NAMES]
REASON_NAMES = _footfall.foothold_reason_names()  # index = FootholdMap.reason's value
HEIGHT_UNDER_TINT = 0.3  # an invalid cell keeps this much of its height colour, as in C++
_CASED = [pe.Stroke(linewidth=4.5, foreground="black", alpha=0.6), pe.Normal()]  # a white line


def _extent(fmap):
    ny, nx = fmap.shape
    x0, y0 = fmap.origin
    return [x0, x0 + nx * fmap.cell, y0, y0 + ny * fmap.cell]


def _nice_below(raw):
    mag = 10 ** math.floor(math.log10(raw))
    return next(m * mag for m in (5, 2, 1, 0.5) if m * mag <= raw * (1 + 1e-9))


def _reason_handles():
    return [Patch(facecolor=COLOURS[n], edgecolor="black", label=n.replace("_", " "))
            for n in REASON_NAMES[1:]]


def plot_terrain(fmap, ax=None, show_invalid=True):
    """Height as colour; invalid footholds tinted by reason (named in the
    legend), a height colour bar and a scale bar."""
    if ax is None:
        _, ax = plt.subplots(figsize=(11, 11 * fmap.shape[0] / max(fmap.shape[1], 1) + 2))
    height = np.ma.masked_invalid(fmap.height)
    finite = fmap.height[np.isfinite(fmap.height)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 0.0)
    if hi - lo < 1e-6:  # flat: a band around the one height, as in C++
        lo, hi = lo - 0.05, hi + 0.05
    image = ax.imshow(height, origin="lower", extent=_extent(fmap), cmap="viridis",
                      vmin=lo, vmax=hi, interpolation="nearest")
    if show_invalid:
        rgb = image.cmap(image.norm(np.nan_to_num(fmap.height, nan=lo)))[..., :3]
        reason = fmap.reason
        overlay = np.zeros(fmap.shape + (4,))
        for k, name in enumerate(REASON_NAMES[1:], start=1):
            sel = reason == k
            tint = np.array(to_rgb(COLOURS[name]))
            keep = 0.0 if name == "no_support" else HEIGHT_UNDER_TINT
            overlay[sel, :3] = keep * rgb[sel] + (1 - keep) * tint
            overlay[sel, 3] = 1.0
        ax.imshow(overlay, origin="lower", extent=_extent(fmap), interpolation="nearest")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    aspect = fmap.shape[0] / max(fmap.shape[1], 1)
    plt.colorbar(image, ax=ax, label="height [m]", fraction=0.046 * min(aspect, 1.0), pad=0.02)
    length = _nice_below(0.25 * fmap.shape[1] * fmap.cell)
    ax.add_artist(AnchoredSizeBar(ax.transData, length, f"{length:g} m", "lower left",
                                  pad=0.4, color="black", frameon=True, size_vertical=0.01,
                                  label_top=True))
    return ax


def plot_plan(fmap, result, ax=None, triangles_every=10, request=None):
    """The terrain, the body path, footsteps per leg, the COM track, a few
    support triangles, the start pose and - given the `request` - the goal
    with its tolerance (also for a failed plan), a legend and a title with
    the status and cause."""
    ax = plot_terrain(fmap, ax)
    path = np.asarray(result.body_path)
    if len(path):
        ax.plot(path[:, 0], path[:, 1], color=COLOURS["body_path"], lw=2.5, path_effects=_CASED)
    com = np.asarray(result.com_track)
    if len(com):
        ax.plot(com[:, 0], com[:, 1], color=COLOURS["com_track"], lw=1.2)
    feet, legs = np.asarray(result.footsteps), np.asarray(result.legs)
    for leg in range(4):
        sel = legs == leg
        if sel.any():
            ax.scatter(feet[sel, 0], feet[sel, 1], s=14, color=LEG_COLOURS[leg],
                       edgecolor="black", linewidth=0.4, zorder=3)
    # The support triangle of every n-th state: the three feet down.
    down = {}
    for k, (p, leg) in enumerate(zip(feet, legs)):
        down[int(leg)] = p
        state = k - 3
        if triangles_every and state >= 0 and state % triangles_every == 0 and len(down) == 4:
            lifted = (int(legs[k]) if state > 0 else 3)
            nxt = {0: 3, 3: 1, 1: 2, 2: 0}[lifted]  # the crawl 1-4-2-3
            tri = np.array([down[j][:2] for j in range(4) if j != nxt] + [down[
                [j for j in range(4) if j != nxt][0]][:2]])
            ax.plot(tri[:, 0], tri[:, 1], color=COLOURS["support_triangle"], lw=0.7)
    start = tuple(result.start) if result.start_replaced or request is None \
        else tuple(request.start)
    marker = dict(marker=(3, 0, math.degrees(start[2]) - 90), s=160, color=COLOURS["start"],
                  edgecolor="black", linewidth=1.2, zorder=5)
    ax.scatter([start[0]], [start[1]], **marker)
    handles = [Line2D([], [], marker="o", ls="", color=c, markeredgecolor="black", label=n)
               for n, c in zip(LEG_NAMES, LEG_COLOURS)]
    handles += [Line2D([], [], color=COLOURS["body_path"], lw=2.5, path_effects=_CASED,
                       label="body path"),
                Line2D([], [], color=COLOURS["com_track"], lw=1.2, label="COM track"),
                Line2D([], [], color="0.5", lw=0.7, label="support triangle"),
                Line2D([], [], marker=">", ls="", color=COLOURS["start"],
                       markeredgecolor="black", markersize=9, label="start")]
    if request is not None:
        gx, gy = request.goal
        ax.add_patch(Circle((gx, gy), request.goal_tolerance, fill=False, ls="--", lw=1.5,
                            edgecolor=COLOURS["goal"], zorder=5))
        ax.scatter([gx], [gy], s=80, color=COLOURS["goal"], edgecolor="black", zorder=6)
        handles.append(Line2D([], [], marker="o", ls="", color=COLOURS["goal"],
                              markeredgecolor="black", markersize=9,
                              label=f"goal ({request.goal_tolerance:.2f} m tolerance)"))
    handles += _reason_handles()
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.1),
              bbox_transform=ax.transAxes, borderaxespad=2.0, ncol=5, fontsize=8,
              frameon=False)
    cause = "" if result.cause.name == "none" else f" ({result.cause.name})"
    ax.set_title(f"{result.status.name}{cause}, {result.steps} steps, "
                 f"{result.distance_to_goal:.2f} m to the goal\n{result.message}", fontsize=10)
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
