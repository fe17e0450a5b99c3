"""`footfall bench` stopped by SIGTERM or SIGINT keeps the runs it finished
(runs.partial.csv, bench.json marked incomplete, exit 130), and `--resume`
finishes them to the runs.csv of an uninterrupted run; a partial folder of
another suite, text or shard is refused. The output folder is replaced as a
whole, and a folder footfall did not write is refused."""

import csv
import json
import os
import shutil
import signal
import subprocess
import time

import pytest

from test_bench_cli import SMOKE, TIMING
from test_terrain_cli import CLI, expect_bad_input, run

PAIRS = 25  # 2 kinds x 25 pairs x 2 scorers = 100 runs, about a second on 2 threads


def write_suite(path, name="resume", pairs=PAIRS):
    path.write_text(json.dumps({
        "format": "footfall.suite", "version": 1, "name": name,
        "budget": {"max_steps": 300, "max_time_s": 60, "max_steps_without_progress": 150},
        "scorers": ["hand", "zero"], "compare": ["hand", "zero"],
        "terrains": [{"generate": {"kinds": ["flat", "stairs_up"], "difficulty": 0.3, "seed": 1},
                      "pairs": {"random": pairs, "seed": 1,
                                "start_box": [0.4, -0.25, 0.5, 0.25], "yaw": [-0.25, 0.25],
                                "goal_box": [5.55, -0.5, 5.65, 0.5]}}]}))
    return str(path)


def untimed(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k not in TIMING} for r in csv.DictReader(f)]


def interrupt(sig, suite, out, *extra, after=10):
    """Starts `footfall bench`, sends `sig` once its progress shows `after`
    runs done, and returns (exit status, stderr, seconds from the signal to
    the exit)."""
    p = subprocess.Popen([CLI, "bench", "--suite", suite, "--out", str(out), "--threads", "2",
                          *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = []
    try:
        for line in p.stderr:  # "suite resume: 20/100" at each tenth
            seen.append(line)
            if line.startswith("suite resume: ") and int(line.split()[2].split("/")[0]) >= after:
                break
        else:
            pytest.fail("no progress line before the end: " + "".join(seen))
        t0 = time.monotonic()
        p.send_signal(sig)
        _, rest = p.communicate(timeout=60)
        return p.returncode, "".join(seen) + rest, time.monotonic() - t0
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()


def partial_rows(folder):
    info = json.load(open(os.path.join(folder, "bench.json")))
    assert info["complete"] is False and info["runs_file"] == "runs.partial.csv"
    assert not os.path.exists(os.path.join(folder, "runs.csv"))
    assert not os.path.exists(os.path.join(folder, "summary.md"))
    table = untimed(os.path.join(folder, "runs.partial.csv"))
    assert len(table) == info["runs"]
    return table


@pytest.fixture(scope="module")
def suite(tmp_path_factory):
    return write_suite(tmp_path_factory.mktemp("suite") / "resume.json")


@pytest.fixture(scope="module")
def whole(suite, tmp_path_factory):
    out = tmp_path_factory.mktemp("whole") / "out"
    r = run("bench", "--suite", suite, "--out", out, "--quiet", "--threads", "2")
    assert r.returncode == 0, r.stderr
    return untimed(out / "runs.csv")


@pytest.fixture(scope="module")
def partial(suite, tmp_path_factory):
    """A folder left by SIGTERM, with what the command said."""
    out = tmp_path_factory.mktemp("partial") / "out"
    status, stderr, seconds = interrupt(signal.SIGTERM, suite, out)
    return out, status, stderr, seconds


def test_sigterm_keeps_the_finished_runs_and_resume_ends_as_an_uninterrupted_run(
        suite, whole, partial, tmp_path):
    src, status, stderr, seconds = partial
    assert status == 130, stderr
    assert seconds < 5, seconds
    assert "interrupted after" in stderr and "--resume" in stderr, stderr
    out = tmp_path / "out"
    shutil.copytree(src, out)
    done = partial_rows(out)
    assert 10 <= len(done) < len(whole)
    by_id = {r["run_id"]: r for r in whole}
    assert all(r == by_id[r["run_id"]] for r in done)  # the runs finished, as they are

    r = run("bench", "--suite", suite, "--out", out, "--quiet", "--resume")
    assert r.returncode == 0, r.stderr
    assert untimed(out / "runs.csv") == whole
    assert not (out / "runs.partial.csv").exists()
    assert json.load(open(out / "bench.json"))["complete"] is True
    assert sorted(os.listdir(tmp_path)) == ["out"]  # no temporary folder left beside it
    # A finished folder is left as it is.
    before = (out / "runs.csv").read_bytes()
    r = run("bench", "--suite", suite, "--out", out, "--resume")
    assert r.returncode == 0 and "nothing to resume" in r.stdout, r.stdout + r.stderr
    assert (out / "runs.csv").read_bytes() == before


def test_sigint_stops_a_resumed_run_which_resumes_again(suite, whole, partial, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(partial[0], out)
    kept = len(partial_rows(out))
    status, stderr, seconds = interrupt(signal.SIGINT, suite, out, "--resume", after=kept + 10)
    assert status == 130 and seconds < 5, (status, seconds, stderr)
    more = partial_rows(out)
    assert kept < len(more) < len(whole), (kept, len(more))
    r = run("bench", "--suite", suite, "--out", out, "--quiet", "--resume")
    assert r.returncode == 0, r.stderr
    assert untimed(out / "runs.csv") == whole


def test_resume_refuses_a_partial_folder_of_another_run(partial, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(partial[0], out)
    before = {f: (out / f).read_bytes() for f in os.listdir(out)}
    other = write_suite(tmp_path / "other.json", name="other")
    expect_bad_input(run("bench", "--suite", other, "--out", out, "--resume"),
                     "--resume", "suite 'resume', not 'other'")
    edited = write_suite(tmp_path / "edited.json", pairs=PAIRS + 1)
    expect_bad_input(run("bench", "--suite", edited, "--out", out, "--resume"),
                     "another text of suite 'resume'")
    same = write_suite(tmp_path / "same.json")
    expect_bad_input(run("bench", "--suite", same, "--out", out, "--resume", "--shard", "1/2"),
                     "holds shard 1/1, not shard 1/2")
    # A row that is not the suite's run of its id.
    partial_csv = out / "runs.partial.csv"
    lines = partial_csv.read_text().splitlines(keepends=True)
    header = lines[0].rstrip("\n").split(",")
    row = lines[1].rstrip("\n").split(",")
    row[header.index("seed")] = "7"
    partial_csv.write_text(lines[0] + ",".join(row) + "\n" + "".join(lines[2:]))
    expect_bad_input(run("bench", "--suite", same, "--out", out, "--resume"),
                     "runs.partial.csv", "run 0", "seed '7'")
    partial_csv.write_bytes(before["runs.partial.csv"])
    assert {f: (out / f).read_bytes() for f in os.listdir(out)} == before
    # Nor does a merge take it.
    expect_bad_input(run("bench", "merge", "--out", tmp_path / "m", out), "interrupted run")
    assert not (tmp_path / "m").exists()


def test_the_output_folder_is_replaced_whole_and_a_foreign_one_refused(tmp_path):
    papers = tmp_path / "papers"
    papers.mkdir()
    (papers / "draft.tex").write_text("mine")
    expect_bad_input(run("bench", "--suite", SMOKE, "--out", papers),
                     "papers", "holds files and no footfall bench.json")
    assert os.listdir(papers) == ["draft.tex"]
    # --resume into a folder that is not there runs from the start.
    out = tmp_path / "out"
    r = run("bench", "--suite", SMOKE, "--out", out, "--quiet", "--no-pictures", "--resume")
    assert r.returncode == 0, r.stderr
    assert len(untimed(out / "runs.csv")) == 20
    # A run over it keeps the user's own files and drops footfall's stale ones.
    (out / "notes.txt").write_text("mine")
    (out / "plan_old_hand.png").write_bytes(b"stale")
    r = run("bench", "--suite", SMOKE, "--out", out, "--quiet", "--no-pictures")
    assert r.returncode == 0, r.stderr
    assert (out / "notes.txt").read_text() == "mine"
    assert not (out / "plan_old_hand.png").exists()
    assert sorted(os.listdir(tmp_path)) == ["out", "papers"]


def test_help_documents_resume():
    r = run("bench", "--help")
    assert r.returncode == 0
    assert "--resume" in r.stdout and "runs.partial.csv" in r.stdout
