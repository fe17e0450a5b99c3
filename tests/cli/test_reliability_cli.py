"""Hostile inputs from the reliability review: sizes and work bounded before
they are spent, outputs checked before the work, merge inputs that are never
paths, and messages that are safe to print."""

import json
import os
import stat

import pytest

from test_terrain_cli import expect_bad_input, run

DATA = os.environ.get("FOOTFALL_DATA_DIR", "data")
SMOKE = os.path.join(DATA, "suites", "smoke.json")


@pytest.fixture(scope="module")
def flat_bt(tmp_path_factory):
    path = tmp_path_factory.mktemp("flat") / "flat.bt"
    r = run("terrain", "gen", "--kind", "flat", "--out", path)
    assert r.returncode == 0, r.stderr
    return path


def with_resolution(src, dst, res):
    dst.write_bytes(src.read_bytes().replace(b"res 0.02", b"res " + res.encode()))
    return dst


@pytest.mark.parametrize("res", ["1e300", "1e-9", "1e-4", "0", "-1", "nan"])
def test_an_octree_resolution_outside_the_limits_is_refused_at_once(flat_bt, tmp_path, res):
    bad = with_resolution(flat_bt, tmp_path / "bad.bt", res)
    r = run("terrain", "info", bad)
    expect_bad_input(r, "bad.bt", "resolution")
    if res not in ("0", "-1", "nan"):
        assert "0.001..100 m" in r.stderr


@pytest.mark.parametrize("cut", [1, 2])
def test_a_bt_with_its_last_bytes_cut_is_damaged(flat_bt, tmp_path, cut):
    bad = tmp_path / "cut.bt"
    bad.write_bytes(flat_bt.read_bytes()[:-cut])
    expect_bad_input(run("terrain", "info", bad), "cut.bt", "truncated or damaged")


def test_a_fine_cell_is_refused_before_the_work(flat_bt):
    expect_bad_input(run("terrain", "info", flat_bt, "--cell", "0.0001"),
                     "flat.bt", "over the limit of 16777216 columns")
    expect_bad_input(run("terrain", "info", flat_bt, "--cell", "0.001"),
                     "flat.bt", "plane-fit samples, over the limit of 1000000000")


def test_not_a_regular_file_says_what_it_is(tmp_path):
    fifo = tmp_path / "f.bt"
    os.mkfifo(fifo)
    (tmp_path / "d.bt").mkdir()
    os.symlink("loop.bt", tmp_path / "loop.bt")
    expect_bad_input(run("terrain", "info", fifo), "f.bt", "FIFO")
    expect_bad_input(run("terrain", "info", tmp_path / "d.bt"), "d.bt", "directory")
    expect_bad_input(run("terrain", "info", tmp_path / "loop.bt"), "loop.bt", "symlink loop")
    weights_fifo = tmp_path / "w.json"
    os.mkfifo(weights_fifo)
    expect_bad_input(run("walk", "--scorer", "learned", "--weights", weights_fifo), "FIFO")
    suite_fifo = tmp_path / "s.json"
    os.mkfifo(suite_fifo)
    expect_bad_input(run("bench", "--suite", suite_fifo, "--out", tmp_path / "o"), "FIFO")


def test_weights_from_a_device_are_refused_before_reading():
    expect_bad_input(run("walk", "--scorer", "learned", "--weights", "/dev/zero"),
                     "/dev/zero", "not a regular file")


def test_a_huge_weights_file_is_refused_before_reading(tmp_path):
    big = tmp_path / "big.json"
    with open(big, "wb") as f:
        f.truncate(65 << 20)  # sparse: no disk used
    expect_bad_input(run("walk", "--scorer", "learned", "--weights", big),
                     "big.json", "over the limit of 67108864 bytes")


def ihmc(path, res, size):
    path.write_text(json.dumps({"m": {
        "xy_resolution": res, "grid_size_xy": size, "grid_center_x": 0, "grid_center_y": 0,
        "estimated_ground_height": 0, "keys": [], "heights": []}}))
    return path


@pytest.mark.parametrize("size", [99999, 35000, 1e300])
def test_a_huge_ihmc_grid_is_refused_before_allocating(tmp_path, size):
    bad = ihmc(tmp_path / "big.json", 1, size)
    expect_bad_input(run("terrain", "info", bad), "big.json", "over the limit of 67108864 cells")


def huge_suite(path, pairs, seeds):
    path.write_text(json.dumps({
        "format": "footfall.suite", "version": 1, "name": "huge", "scorers": ["hand"],
        "seeds": list(range(seeds)),
        "terrains": [{"generate": {"kinds": ["flat"], "difficulty": 0.1, "seed": 1},
                      "pairs": {"random": pairs, "seed": 1, "start_box": [0.4, -0.2, 0.5, 0.2],
                                "yaw": [0, 0], "goal_box": [5.5, -0.2, 5.6, 0.2]}}]}))
    return path


@pytest.mark.parametrize("pairs,seeds", [(100000, 1000), (100000, 100000)])
def test_a_suite_of_too_many_runs_is_refused_before_expanding(tmp_path, pairs, seeds):
    suite = huge_suite(tmp_path / "huge.json", pairs, seeds)
    r = run("bench", "--suite", suite, "--out", tmp_path / "o")
    expect_bad_input(r, "huge.json", "over the limit of 1000000 runs")
    assert not (tmp_path / "o").exists()


def test_bench_outputs_are_checked_before_any_run(tmp_path):
    existing = tmp_path / "file"
    existing.write_text("x")
    expect_bad_input(run("bench", "--suite", SMOKE, "--out", existing), "file", "not a folder")
    # A missing suite: should the check ever pass, the run stops before writing.
    for system in ["/", "/usr", "/etc/", "/proc", "/sys/kernel", "/bin", "/lib", "/usr/lib",
                   "/sbin/", "/dev", "/boot", "//usr/./"]:
        expect_bad_input(run("bench", "--suite", tmp_path / "nosuch.json", "--out", system),
                         "system folder")


def test_train_outputs_are_checked_before_training(tmp_path):
    r = run("train", "--trajectories", "100000", "--out", "/nonexistent/w.json")
    expect_bad_input(r, "--out", "/nonexistent", "does not exist")
    expect_bad_input(run("train", "--json", tmp_path), "--json", "is a directory")


def test_plain_training_writes_its_json_summary(tmp_path):
    out = tmp_path / "train.json"
    r = run("train", "--trajectories", "3", "--quiet", "--json", out)
    assert r.returncode == 0, r.stderr
    doc = json.loads(out.read_text())
    assert doc["format"] == "footfall.train"
    assert doc["trajectories"] == 3
    assert doc["transitions"] > 0
    assert doc["greedy_walk"]["steps"] >= 0


@pytest.fixture(scope="module")
def shard(tmp_path_factory):
    out = tmp_path_factory.mktemp("shard") / "s"
    r = run("bench", "--suite", SMOKE, "--out", out, "--quiet", "--threads", "2")
    assert r.returncode == 0, r.stderr
    return out


def copy_shard(src, dst, edit):
    dst.mkdir()
    for name in os.listdir(src):
        (dst / name).write_bytes((src / name).read_bytes())
    info = json.loads((dst / "bench.json").read_text())
    edit(info)
    (dst / "bench.json").write_text(json.dumps(info))
    return dst


@pytest.mark.parametrize("name", ["../outside.txt", "/tmp/x.png", "plan_a/../../b.png",
                                  "..", "plan_x.png/", "sub/plan_x.png"])
def test_merge_refuses_picture_names_that_are_paths(shard, tmp_path, name):
    bad = copy_shard(shard, tmp_path / "bad", lambda i: i["pictures"].append(name))
    out = tmp_path / "m"
    r = run("bench", "merge", "--out", out, bad)
    expect_bad_input(r, "bad", "picture name")
    assert not (tmp_path / "outside.txt").exists()
    assert not out.exists()


def test_merge_refuses_an_out_that_is_one_of_its_shards(shard, tmp_path):
    before = (shard / "runs.csv").read_bytes()
    expect_bad_input(run("bench", "merge", "--out", shard, shard), "is the shard folder")
    expect_bad_input(run("bench", "merge", "--out", str(shard) + "/.", shard),
                     "is the shard folder")
    assert (shard / "runs.csv").read_bytes() == before


def test_merge_names_a_bad_shard_count_without_truncation(shard, tmp_path):
    bad = copy_shard(shard, tmp_path / "bad", lambda i: i.update(shard=[2, 0]))
    expect_bad_input(run("bench", "merge", "--out", tmp_path / "m", bad), "shard 2/0")
    big = copy_shard(shard, tmp_path / "big", lambda i: i.update(shard=[1, 2**32 + 2]))
    expect_bad_input(run("bench", "merge", "--out", tmp_path / "m", big),
                     str(2**32 + 2))


def test_escape_codes_in_names_are_printed_escaped(tmp_path):
    r = run("terrain", "info", tmp_path / "evil\x1b[31mred\x07.bt")
    expect_bad_input(r, "\\x1b[31mred\\x07", "no such file")
    assert "\x1b" not in r.stderr and "\x07" not in r.stderr
    r = run("terrain", "info", "x" * 3000 + ".bt")
    expect_bad_input(r, "(3003 bytes)")
    assert len(r.stderr) < 400


def test_an_overwritten_output_keeps_its_mode_and_its_symlink(tmp_path):
    target = tmp_path / "real.json"
    target.write_text("old")
    os.chmod(target, 0o600)
    link = tmp_path / "link.json"
    os.symlink("real.json", link)
    r = run("train", "--trajectories", "2", "--quiet", "--json", link)
    assert r.returncode == 0, r.stderr
    assert os.path.islink(link)
    assert json.loads(target.read_text())["format"] == "footfall.train"
    assert stat.S_IMODE(os.stat(target).st_mode) == 0o600


def test_terrain_info_help_states_the_default_cell():
    for sub in ("info", "sample"):
        r = run("terrain", sub, "--help")
        assert r.returncode == 0
        assert "the octree's resolution" in r.stdout
        assert "action-grid cell" not in r.stdout
