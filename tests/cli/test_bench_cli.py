"""End to end: `footfall bench` on the smoke suite, its outputs, OMPL's own
log parser, determinism across threads and shards, and bad input."""

import csv
import json
import os
import shutil
import sqlite3
import subprocess

import pytest

from test_terrain_cli import expect_bad_input, png_size, run

DATA = os.environ.get("FOOTFALL_DATA_DIR", "data")
SMOKE = os.path.join(DATA, "suites", "smoke.json")
COLUMNS = ("run_id,suite,terrain,kind,difficulty,robot,feasible,pair,start_x,start_y,start_yaw,goal_x,"
           "goal_y,scorer,com_rule,seed,status,cause,steps,distance_to_goal_m,body_path_m,"
           "walked_m,min_margin_m,mean_margin_m,search,expansions,time_total_s,time_per_step_ms").split(",")
TIMING = {"time_total_s", "time_per_step_ms"}


def bench(out, *extra):
    r = run("bench", "--suite", SMOKE, "--out", out, "--quiet", *extra)
    assert r.returncode == 0, r.stderr
    return r


def rows(folder):
    with open(os.path.join(folder, "runs.csv"), newline="") as f:
        return list(csv.DictReader(f))


def untimed(folder):
    return [{k: v for k, v in r.items() if k not in TIMING} for r in rows(folder)]


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("smoke"))
    result = bench(out, "--threads", "2")
    return out, result


def test_prints_the_success_table_and_writes_every_output(smoke):
    out, result = smoke
    assert "| kind | runs per scorer | learned | hand | zero | random |" in result.stdout
    assert "| **all** |" in result.stdout
    summary = open(os.path.join(out, "summary.md")).read()
    for needle in ("## Success rate", "## learned − hand, paired", "McNemar",
                   "## Why runs did not succeed", "![success rate](success.png)"):
        assert needle in summary
    pictures = [f for f in os.listdir(out) if f.startswith("plan_")]
    assert sorted(pictures) == sorted(f"plan_{k}_{s}.png" for k in ("flat", "stairs_up", "ihmc")
                                      for s in ("learned", "hand"))
    charts = ["success.png", "margin.png", "time_per_plan.png", "steps_per_metre.png"]
    for p in pictures + charts:
        assert f"({p})" in summary
        w, h = png_size(os.path.join(out, p))
        assert w > 100 and h > 100
    report = open(os.path.join(out, "report.html")).read()
    assert report.count('src="data:image/png;base64,') == len(pictures + charts)
    assert "http://" not in report and "https://" not in report
    assert "<title>footfall suite smoke</title>" in report
    info = json.load(open(os.path.join(out, "bench.json")))
    assert info["format"] == "footfall.bench" and info["shard"] == [1, 1]


def test_runs_csv_has_the_columns_and_a_row_per_run(smoke):
    out, _ = smoke
    with open(os.path.join(out, "runs.csv"), newline="") as f:
        assert next(csv.reader(f)) == COLUMNS
    table = rows(out)
    assert [int(r["run_id"]) for r in table] == list(range(20))  # 5 pairs x 4 scorers
    assert {r["scorer"] for r in table} == {"learned", "hand", "zero", "random"}
    for r in table:
        assert (r["status"] == "success") == (r["cause"] == "none")
        if r["status"] == "success":
            assert float(r["distance_to_goal_m"]) <= 0.15 + 1e-9
            assert float(r["min_margin_m"]) >= 0.0
        assert int(r["steps"]) <= 300


def test_the_ompl_log_parses_with_ompls_own_script(smoke, tmp_path):
    out, _ = smoke
    tool = shutil.which("ompl_benchmark_statistics")
    assert tool, "ompl_benchmark_statistics (Debian's ompl-demos) is not installed"
    db = str(tmp_path / "bench.db")
    subprocess.run([tool, os.path.join(out, "ompl.log"), "-d", db], check=True,
                   capture_output=True, timeout=120)
    con = sqlite3.connect(db)
    table = rows(out)
    counts = dict(con.execute("SELECT p.name, COUNT(*) FROM runs r JOIN plannerConfigs p "
                              "ON r.plannerid = p.id GROUP BY p.name"))
    assert counts == {s: sum(r["scorer"] == s for r in table)
                      for s in ("learned", "hand", "zero", "random")}
    statuses = [d for (d,) in con.execute(
        "SELECT description FROM enums WHERE name = 'status' ORDER BY value")]
    by_id = {int(r["run_id"]): r for r in table}
    for run_id, name, solved, status, steps, margin, time in con.execute(
            "SELECT r.run_id, p.name, r.solved, r.status, r.steps, r.min_margin, r.time "
            "FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id"):
        row = by_id[run_id]
        assert name == row["scorer"]
        assert statuses[status] == row["status"]
        assert bool(solved) == (row["status"] == "success")
        assert steps == int(row["steps"])
        if row["min_margin_m"]:
            assert margin == pytest.approx(float(row["min_margin_m"]), abs=1e-6)
        assert time == pytest.approx(float(row["time_total_s"]), abs=1e-6)
    (name, runcount) = con.execute("SELECT name, runcount FROM experiments").fetchone()
    assert name == "smoke" and runcount == 5


def test_same_seed_same_rows_for_any_thread_count_and_a_merged_split(smoke, tmp_path):
    out, _ = smoke
    one = str(tmp_path / "one")
    bench(one, "--threads", "1")
    assert untimed(one) == untimed(out)
    shards = []
    for k in (1, 2):
        d = str(tmp_path / f"shard{k}")
        bench(d, "--shard", f"{k}/2")
        shards.append(d)
    assert len(rows(shards[0])) == 10 and len(rows(shards[1])) == 10
    merged = str(tmp_path / "merged")
    r = run("bench", "merge", "--out", merged, *shards)
    assert r.returncode == 0, r.stderr
    assert untimed(merged) == untimed(out)
    assert sorted(f for f in os.listdir(merged) if f.endswith(".png")) == \
        sorted(f for f in os.listdir(out) if f.endswith(".png"))
    assert open(os.path.join(merged, "report.html")).read().count("data:image/png;base64,") == \
        len([f for f in os.listdir(out) if f.endswith(".png")])


def test_bad_input_exits_2_with_the_reason(tmp_path):
    expect_bad_input(run("bench", "--suite", "nosuch", "--out", str(tmp_path)),
                     "suite", "nosuch.json", "no such file")
    expect_bad_input(run("bench", "--suite", SMOKE, "--out", str(tmp_path), "--shard", "3/2"),
                     "shard '3/2'")
    expect_bad_input(run("bench", "--suite", SMOKE), "needs --out")
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "footfall.suite", "version": 1, "name": "b", '
                   '"scorers": ["hand"], "terrains": [{"file": "missing.bt", '
                   '"pairs": [{"start": [0, 0, 0], "goal": [1, 0]}]}]}')
    expect_bad_input(run("bench", "--suite", str(bad), "--out", str(tmp_path / "o")),
                     "missing.bt")
    shard = str(tmp_path / "s1")
    bench(shard, "--shard", "1/2")
    expect_bad_input(run("bench", "merge", "--out", str(tmp_path / "m"), shard),
                     "1 of 2 shards")
    expect_bad_input(run("bench", "merge", shard), "needs --out")
