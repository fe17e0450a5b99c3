"""End-to-end tests of `footfall terrain` and of train/walk on terrain."""

import json
import os
import struct
import subprocess
import zlib

import pytest

from cli_support import CLI, expect_bad_input, run  # noqa: F401

DATA = os.environ.get("FOOTFALL_DATA_DIR", "data")
KINDS = ["flat", "slope", "rough", "stairs_up", "stairs_down", "stepping_stones", "gaps",
         "blocks", "pyramid", "risers", "platforms", "cinder_blocks", "corridor", "wall",
         "wide_gap"]


def png_size(path):
    """Width and height of a PNG, after checking its signature and chunk CRCs."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, chunks = 8, []
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        assert zlib.crc32(kind + body) == crc, kind
        chunks.append((kind, body))
        pos += 12 + n
    assert chunks[0][0] == b"IHDR" and chunks[-1][0] == b"IEND"
    w, h = struct.unpack(">II", chunks[0][1][:8])
    raw = zlib.decompress(b"".join(b for k, b in chunks if k == b"IDAT"))
    assert len(raw) == h * (1 + 3 * w)
    return w, h


@pytest.mark.parametrize("kind", KINDS)
def test_gen_info_and_picture_for_every_kind(kind, tmp_path):
    out, png = tmp_path / f"{kind}.bt", tmp_path / f"{kind}.png"
    r = run("terrain", "gen", "--kind", kind, "--difficulty", "0.3", "--seed", "2", "--out", out,
            "--png", png)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # OctoMap's chatter is kept off the terminal
    w, h = png_size(png)
    assert (w, h) == (900, 300)
    info = json.loads(run("terrain", "info", out, "--json").stdout)
    assert info["resolution"] == pytest.approx(0.02)
    assert info["grid"] == [300, 100]
    assert info["bytes_per_cell"] <= 32
    assert 0.3 < info["valid_fraction"] <= 1.0
    assert info["leaf_count"] > 0


def test_same_seed_same_file_and_another_seed_differs(tmp_path):
    files = []
    for name, seed in (("a", 5), ("b", 5), ("c", 6)):
        path = tmp_path / f"{name}.bt"
        assert run("terrain", "gen", "--kind", "blocks", "--seed", seed, "--out", path).returncode == 0
        files.append(path.read_bytes())
    assert files[0] == files[1]
    assert files[0] != files[2]


def test_import_heightmaps_and_ihmc(tmp_path):
    pgm = tmp_path / "h.pgm"
    pgm.write_bytes(b"P5\n4 3\n255\n" + bytes([0, 64, 128, 255] * 3))
    out = tmp_path / "h.bt"
    r = run("terrain", "import", "--heightmap", pgm, "--cell", "0.05", "--z-scale", "0.2",
            "--origin", "1,2", "--out", out)
    assert r.returncode == 0, r.stderr
    info = json.loads(run("terrain", "info", out, "--json").stdout)
    assert info["grid"] == [4, 3]
    assert info["height_range"][1] == pytest.approx(0.2, abs=0.05)
    csv = tmp_path / "h.csv"
    csv.write_text("0,0.01,0.02\n0,,0.02\n")
    assert run("terrain", "import", "--heightmap", csv, "--cell", "0.1", "--out", out).returncode == 0
    ihmc = os.path.join(DATA, "terrains", "ihmc", "stairs_2.json")
    r = run("terrain", "import", "--ihmc", ihmc, "--out", out, "--png", tmp_path / "s.png")
    assert r.returncode == 0, r.stderr
    info = json.loads(run("terrain", "info", out, "--json").stdout)
    assert info["grid"] == [167, 167]
    assert info["height_range"][1] > 0.8  # the top of the stairs


def test_sample_writes_cells_heights_and_picture(tmp_path):
    t = tmp_path / "t.bt"
    run("terrain", "gen", "--kind", "gaps", "--out", t)
    cells = tmp_path / "cells.csv"
    r = run("terrain", "sample", t, "--out", cells)
    assert r.returncode == 0, r.stderr
    lines = cells.read_text().splitlines()
    assert lines[0].startswith("x,y,height,normal_x")
    assert len(lines) == 1 + 300 * 100
    assert any(line.endswith(",no_support") for line in lines[1:])
    assert run("terrain", "sample", t, "--out", tmp_path / "h.pgm").returncode == 0
    assert (tmp_path / "h.pgm").read_bytes().startswith(b"P5\n300 100\n65535\n")
    assert run("terrain", "sample", t, "--out", tmp_path / "p.png").returncode == 0
    png_size(tmp_path / "p.png")


def test_real_scan_info(tmp_path):
    scan = os.path.join(DATA, "terrains", "scans", "geb079.bt")
    r = run("terrain", "info", scan, "--max-surface-z", "1.0", "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["resolution"] == pytest.approx(0.08)
    assert info["valid_fraction"] > 0.1
    assert info["height_range"][1] <= 1.0


def test_bad_terrain_files_exit_2_and_write_nothing(tmp_path):
    good = open(os.path.join(DATA, "terrains", "scans", "geb079.bt"), "rb").read()
    cases = {
        "empty.bt": b"",
        "half.bt": good[: len(good) // 2],
        "magic.bt": b"# not an octree\n" + good[40:],
        "junk.ot": b"\x00\x01 garbage",
    }
    for name, data in cases.items():
        path = tmp_path / name
        path.write_bytes(data)
        expect_bad_input(run("terrain", "info", path), name)
        out = tmp_path / (name + ".csv")
        expect_bad_input(run("terrain", "sample", path, "--out", out), name)
        assert not out.exists()
    expect_bad_input(run("terrain", "info", tmp_path / "missing.bt"), "no such file")
    expect_bad_input(run("terrain", "info"), "needs a terrain FILE")


def test_bad_heightmaps_exit_2_and_write_nothing(tmp_path):
    out = tmp_path / "out.bt"
    short = tmp_path / "short.pgm"
    short.write_bytes(b"P5\n10 10\n255\n" + bytes(20))
    expect_bad_input(run("terrain", "import", "--heightmap", short, "--cell", "0.02", "--out", out),
                     "short.pgm", "need 100 bytes")
    nan = tmp_path / "nan.csv"
    nan.write_text("0,0\nnan,0\n")
    expect_bad_input(run("terrain", "import", "--heightmap", nan, "--cell", "0.02", "--out", out),
                     "nan.csv", "line 2, column 1")
    ragged = tmp_path / "ragged.csv"
    ragged.write_text("0,0\n0\n")
    expect_bad_input(run("terrain", "import", "--heightmap", ragged, "--cell", "0.02", "--out", out),
                     "ragged.csv", "columns")
    ok = tmp_path / "ok.csv"
    ok.write_text("0,0\n0,0\n")
    for cell in ("0", "-0.02", "nan"):
        r = run("terrain", "import", "--heightmap", ok, "--cell", cell, "--out", out)
        assert r.returncode == 2, r.stderr
        assert "cell" in r.stderr
    expect_bad_input(run("terrain", "import", "--heightmap", ok, "--out", out), "--cell")
    expect_bad_input(run("terrain", "import", "--heightmap", ok, "--cell", "0.1", "--out",
                         tmp_path / "x.png"), ".bt or .ot")
    bad_ihmc = tmp_path / "bad.json"
    bad_ihmc.write_text('{"m": {"xy_resolution": 0.03}}')
    expect_bad_input(run("terrain", "import", "--ihmc", bad_ihmc, "--out", out), "bad.json")
    assert not out.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["short.pgm", "nan.csv", "ragged.csv", "ok.csv", "bad.json"])


def test_bad_generator_options():
    expect_bad_input(run("terrain", "gen", "--kind", "lava", "--out", "x.bt"), "lava", "pyramid")
    expect_bad_input(run("terrain", "gen", "--difficulty", "2", "--out", "x.bt"), "--difficulty")
    expect_bad_input(run("terrain", "gen", "--kind", "flat"), "--out")
    expect_bad_input(run("terrain", "gen", "--kind", "slope", "--gap", "0.2", "--out", "x.bt"),
                     "gap_m", "does not apply")
    expect_bad_input(run("terrain", "gen", "--kind", "risers", "--step-height", "2", "--out",
                         "x.bt"), "--step-height")
    expect_bad_input(run("terrain", "frobnicate"), "unknown terrain command")


def test_train_and_walk_on_terrain(tmp_path):
    t = tmp_path / "stairs.bt"
    assert run("terrain", "gen", "--kind", "stairs_up", "--difficulty", "0.3", "--out", t).returncode == 0
    w = tmp_path / "w.json"
    r = run("train", "--preset", "terrain", "--terrain", t, "--trajectories", "10",
            "--step-cap", "100", "--quiet", "--out", w)
    assert r.returncode == 0, r.stderr
    weights = json.loads(w.read_text())
    assert weights["feature_set"] == "terrain39"
    assert len(weights["weights"]) == 39
    j = tmp_path / "walk.json"
    r = run("walk", "--weights", w, "--terrain", t, "--steps", "60", "--json", j)
    assert r.returncode == 0, r.stderr
    walk = json.loads(j.read_text())
    assert walk["end"] in ("cap", "fall", "stuck", "goal")
    assert walk["steps"] >= 1 and walk["steps"] <= 60
    r = run("walk", "--scorer", "hand", "--terrain", t, "--json", j)
    walk = json.loads(j.read_text())
    assert walk["end"] == "goal" and walk["falls"] == 0
    # The default goal: 0.4 m before the far edge of the 6 m terrain.
    assert walk["progress"] == pytest.approx(6.0 - 0.8, abs=0.2)
    expect_bad_input(run("walk", "--scorer", "hand", "--start", "1,0,0"), "needs --terrain")
    expect_bad_input(run("walk", "--scorer", "hand", "--terrain", t, "--start", "-3,0,0"),
                     "start pose", "off the terrain")
    expect_bad_input(run("walk", "--scorer", "hand", "--terrain", t, "--goal", "1"), "--goal")


def test_plan_writes_json_and_picture(tmp_path):
    t = tmp_path / "flat.bt"
    assert run("terrain", "gen", "--kind", "flat", "--length", "8", "--width", "6", "--out",
               t).returncode == 0
    out, png = tmp_path / "plan.json", tmp_path / "plan.png"
    r = run("plan", "--terrain", t, "--start", "1,0,0", "--goal", "4,1", "--scorer", "hand",
            "--out", out, "--png", png, "--svg", tmp_path / "plan.svg")
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("success: hand,")
    svg = (tmp_path / "plan.svg").read_text()
    assert svg.startswith("<?xml") and svg.rstrip().endswith("</svg>")
    assert "<title>success, " in svg and "x [m]" in svg and "goal (0.15 m tolerance)" in svg
    plan = json.loads(out.read_text())
    assert plan["format"] == "footfall.plan" and plan["version"] == 1
    assert plan["status"] == "success" and plan["message"]
    assert plan["frame_id"] == "map"
    assert {f["leg"] for f in plan["footsteps"]} == {"LF", "RF", "LH", "RH"}
    assert len(plan["footsteps"]) == plan["steps"] + 4
    assert min(plan["margins"]) >= 0.0
    assert plan["body_path"][0] == [1.0, 0.0] and plan["body_path"][-1] == [4.0, 1.0]
    assert plan["request"]["lookahead_steps"] == 2 and plan["dead_ends_avoided"] >= 0
    assert plan["request"]["body_path_planner"] == "rrt_connect"
    png_size(png)
    # The same request twice: the same plan, timings aside.
    again = tmp_path / "again.json"
    run("plan", "--terrain", t, "--start", "1,0,0", "--goal", "4,1", "--scorer", "hand",
        "--out", again)
    a, b = json.loads(out.read_text()), json.loads(again.read_text())
    a.pop("timings"), b.pop("timings")
    assert a == b


def test_plan_writes_ihmc_steps_and_a_footstep_csv(tmp_path):
    t = tmp_path / "flat.bt"
    assert run("terrain", "gen", "--kind", "flat", "--length", "6", "--width", "4", "--out",
               t).returncode == 0
    common = ["plan", "--terrain", t, "--start", "1,0,0", "--goal", "2.5,0", "--scorer", "hand"]
    plan, ihmc, table = tmp_path / "plan.json", tmp_path / "steps.json", tmp_path / "steps.csv"
    assert run(*common, "--out", plan).returncode == 0
    r = run(*common, "--out", ihmc, "--format", "ihmc", "--shift-time", "0.3", "--swing-time", "0.5")
    assert r.returncode == 0, r.stderr
    page = tmp_path / "plan.html"
    assert run(*common, "--out", table, "--format", "csv", "--html", page).returncode == 0
    html = page.read_text()
    assert html.lstrip().lower().startswith("<!doctype html") and "http://" not in html
    footsteps = json.loads(plan.read_text())["footsteps"]
    steps = json.loads(ihmc.read_text())[
        "controller_msgs::msg::dds_::QuadrupedTimedStepListMessage_"]["quadruped_step_list"]
    assert len(steps) == len(footsteps) - 4
    quadrant = {"LF": 0, "RF": 1, "RH": 2, "LH": 3}
    for k, (step, foot) in enumerate(zip(steps, footsteps[4:])):
        message = step["quadruped_step_message"]
        assert message["robot_quadrant"] == quadrant[foot["leg"]]
        assert [message["goal_position"][a] for a in "xyz"] == pytest.approx(foot["position"])
        assert step["time_interval"]["start_time"] == pytest.approx(0.3 + 0.8 * k)
    rows = table.read_text().splitlines()
    assert rows[0] == "step_index,leg,x,y,z,normal_x,normal_y,normal_z"
    assert len(rows) == len(footsteps) + 1
    expect_bad_input(run(*common, "--out", ihmc, "--format", "xml"), "--format", "ihmc")
    expect_bad_input(run(*common, "--out", ihmc, "--format", "ihmc", "--swing-time", "0"),
                     "--swing-time")


def test_plan_failures_are_statuses_and_bad_input_exits_2(tmp_path):
    t = tmp_path / "flat.bt"
    run("terrain", "gen", "--kind", "flat", "--out", t)
    out = tmp_path / "plan.json"
    svg = tmp_path / "plan.svg"
    r = run("plan", "--terrain", t, "--start", "-5,0,0", "--goal", "4,0", "--out", out,
            "--svg", svg)
    assert r.returncode == 0, r.stderr  # a planning outcome, not bad input
    assert json.loads(out.read_text())["status"] == "invalid_request"
    assert "off the map" in json.loads(out.read_text())["message"]
    # The picture of a refused plan still says why and where it was meant to go.
    text = svg.read_text()
    assert "<title>invalid_request (invalid_request), 0 steps" in text
    assert "start (-5.00, 0.00) yaw 0 deg (off the map) -&gt; goal (4.00, 0.00)" in text
    # Unwritable picture paths are refused before planning, by name.
    for option in ("--png", "--svg"):
        expect_bad_input(run("plan", "--terrain", t, "--start", "1,0,0", "--goal", "4,0",
                             option, tmp_path / "nowhere" / "p"), option, "nowhere",
                         "does not exist")
    expect_bad_input(run("plan", "--terrain", t, "--goal", "4,0"), "needs --start")
    expect_bad_input(run("plan", "--terrain", t, "--start", "1,0", "--goal", "4,0"), "--start")
    expect_bad_input(run("plan", "--terrain", t, "--start", "1,0,0", "--goal", "4,0",
                         "--scorer", "psychic"), "unknown scorer")
    expect_bad_input(run("plan", "--terrain", t, "--start", "1,0,0", "--goal", "4,0",
                         "--grid", "hex"), "unknown action grid")
    expect_bad_input(run("plan", "--terrain", t, "--start", "1,0,0", "--goal", "4,0",
                         "--lookahead", "9"), "lookahead")
    expect_bad_input(run("plan", "--terrain", t, "--start", "1,0,0", "--goal", "4,0",
                         "--body-planner", "astar"), "body path planner")
    expect_bad_input(run("plan", "--preset", "everything"), "unknown preset")


def test_plan_uses_the_shipped_navigation_weights(tmp_path):
    t = tmp_path / "flat.bt"
    run("terrain", "gen", "--kind", "flat", "--out", t)
    r = run("plan", "--terrain", t, "--start", "0.5,0,0", "--goal", "3,0", "--scorer", "learned",
            "--steps", "50")
    assert r.returncode == 0, r.stderr
    assert ": learned," in r.stdout
