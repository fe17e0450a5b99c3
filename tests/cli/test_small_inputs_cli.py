"""The smaller findings of the reliability review: what an unreadable file is
called, bytes from a file echoed escaped and cut, numbers never wrapped,
outputs that are not plain files, and what --help promises."""

import glob
import json
import os
import stat
import subprocess
import threading

import pytest

from test_terrain_cli import CLI, expect_bad_input, run


@pytest.fixture(scope="module")
def flat_bt(tmp_path_factory):
    path = tmp_path_factory.mktemp("flat") / "flat.bt"
    r = run("terrain", "gen", "--kind", "flat", "--out", path)
    assert r.returncode == 0, r.stderr
    return path


def test_an_unreadable_bt_says_permission_denied(flat_bt, tmp_path):
    if os.geteuid() == 0:
        pytest.skip("running as root: chmod 000 does not stop root reading the file")
    bad = tmp_path / "locked.bt"
    bad.write_bytes(flat_bt.read_bytes())
    os.chmod(bad, 0)
    r = run("terrain", "info", bad)
    expect_bad_input(r, "locked.bt", "Permission denied")
    assert "damaged" not in r.stderr and "no such file" not in r.stderr


def test_a_bt_even_root_cannot_read_says_permission_denied(tmp_path):
    # Write-only sysctl files refuse reading to root too (procfs checks the mode).
    locked = [p for p in glob.glob("/proc/sys/vm/*") + glob.glob("/proc/sys/kernel/*")
              if os.path.isfile(p) and not os.access(p, os.R_OK)]
    if not locked:
        pytest.skip("no file here that this user cannot read (as root, /proc/sys write-only "
                    "files serve; none is visible)")
    link = tmp_path / "locked.bt"
    os.symlink(locked[0], link)
    r = run("terrain", "info", link)
    expect_bad_input(r, "locked.bt", "cannot open: Permission denied")
    assert "damaged" not in r.stderr and "no such file" not in r.stderr


def expect_escaped_and_cut(r, name, echoed_bytes):
    expect_bad_input(r, name, "\\x1b[2J", f"({echoed_bytes} bytes)")
    assert "\x1b" not in r.stderr
    assert len(r.stderr) < 600, len(r.stderr)  # one echoed input is cut at 200 bytes


def test_bytes_from_a_file_are_echoed_escaped_and_cut(tmp_path):
    pgm = tmp_path / "evil.pgm"
    pgm.write_bytes(b"P5\n" + b"\x1b[2J" * 1250 + b" 4\n255\n")
    r = run("terrain", "import", "--heightmap", pgm, "--cell", "0.02", "--out", tmp_path / "o.bt")
    expect_escaped_and_cut(r, "evil.pgm", 5000)
    csv = tmp_path / "evil.csv"
    csv.write_bytes(b"0,1\n0," + b"\x1b[2J" * 1250 + b"\n")
    r = run("terrain", "import", "--heightmap", csv, "--cell", "0.02", "--out", tmp_path / "o.bt")
    expect_escaped_and_cut(r, "evil.csv", 5000)
    assert not (tmp_path / "o.bt").exists()


def test_numbers_from_a_file_are_named_never_wrapped(tmp_path):
    ihmc = tmp_path / "key.json"
    ihmc.write_text(json.dumps({"m": {
        "xy_resolution": 0.1, "grid_size_xy": 1, "grid_center_x": 0, "grid_center_y": 0,
        "estimated_ground_height": 0, "keys": [2**64 - 1], "heights": [0.1]}}))
    r = run("terrain", "info", ihmc)
    expect_bad_input(r, "key.json", f"key {2**64 - 1} is off the 11 x 11 grid")
    pgm = tmp_path / "wide.pgm"
    pgm.write_bytes(b"P5\n99999999999999999999 1\n255\n\0")
    r = run("terrain", "import", "--heightmap", pgm, "--cell", "0.02", "--out", tmp_path / "o.bt")
    expect_bad_input(r, "wide.pgm", "width '99999999999999999999' is too large")


def test_an_output_that_is_a_fifo_or_stdout_is_written_in_place(tmp_path):
    fifo = tmp_path / "summary.fifo"
    os.mkfifo(fifo)
    got = {}
    reader = threading.Thread(target=lambda: got.update(text=fifo.read_text()), daemon=True)
    reader.start()
    r = run("train", "--trajectories", "2", "--quiet", "--json", fifo)
    assert r.returncode == 0, r.stderr
    reader.join(timeout=60)
    assert json.loads(got["text"])["format"] == "footfall.train"
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)  # not replaced by a regular file
    assert os.listdir(tmp_path) == ["summary.fifo"]  # no temporary left beside it
    r = subprocess.run([CLI, "train", "--trajectories", "2", "--quiet", "--json", "/dev/stdout"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert '"format": "footfall.train"' in r.stdout


def test_an_overwritten_output_written_by_root_keeps_its_owner(tmp_path):
    if os.geteuid() != 0:
        pytest.skip("only root can write a file another user owns and keep that owner")
    out = tmp_path / "theirs.json"
    out.write_text("old")
    os.chown(out, 65534, 65534)
    os.chmod(out, 0o640)
    r = run("train", "--trajectories", "2", "--quiet", "--json", out)
    assert r.returncode == 0, r.stderr
    st = os.stat(out)
    assert (st.st_uid, st.st_gid, stat.S_IMODE(st.st_mode)) == (65534, 65534, 0o640)
    assert json.loads(out.read_text())["format"] == "footfall.train"


def test_plan_help_says_which_body_planners_are_not_reproducible():
    r = run("plan", "--help")
    assert r.returncode == 0, r.stderr
    text = " ".join(r.stdout.split())
    assert "rrt_connect or rrt_star (the same path for the same --seed)" in text
    assert "bit_star or prm_star (not reproducible" in text
