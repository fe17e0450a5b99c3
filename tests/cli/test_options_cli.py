"""The command line's parser: each option's values are checked while parsing
(a range or a name table), an error names the option and exits 2, and the
scorer comparison runs the scorers suite."""

import json
import os
import subprocess

import pytest

from cli_support import CLI, expect_bad_input, run  # noqa: F401


@pytest.mark.parametrize("args, needles", [
    (["walk", "--scorer", "hand", "--steps", "-1"], ["option '--steps'", "'-1'", "[0, 100000000]"]),
    (["walk", "--scorer", "hand", "--seed", "x"], ["option '--seed'", "'x'"]),
    (["plan", "--search", "sideways"], ["option '--search'", "unknown footstep search 'sideways'"]),
    (["plan", "--grid", "hex"], ["option '--grid'", "unknown action grid 'hex'"]),
    (["terrain", "gen", "--kind", "lava", "--out", "x.bt"],
     ["option '--kind'", "unknown terrain kind 'lava'"]),
    (["terrain", "gen", "--difficulty", "1.5", "--out", "x.bt"], ["option '--difficulty'", "[0, 1]"]),
    (["bench", "--threads", "0", "--out", "b"], ["option '--threads'", "[1, 256]"]),
    (["train", "--update", "sideways"], ["option '--update'", "unknown"]),
    (["train", "--quiet=1"], ["option '--quiet' takes no value"]),
    (["train", "--seed"], ["option '--seed' needs a value <S>"]),
    (["walk", "-x"], ["unknown option '-x'"]),
    (["bench", "merge", "--out", "m", "--bogus", "s1"], ["unknown option '--bogus'"]),
    (["bench", "merge", "--out", "m"], ["footfall bench merge needs the shard folders"]),
    (["terrain", "info", "a.bt", "b.bt"], ["unexpected argument 'b.bt'"]),
    (["terrain", "sample", "--out", "x.csv"], ["footfall terrain sample needs a terrain FILE"]),
])
def test_a_bad_value_names_the_option(args, needles, tmp_path):
    expect_bad_input(run(*args, cwd=tmp_path), *needles)
    assert not list(tmp_path.iterdir())  # refused before anything is written


def test_options_that_exclude_each_other(tmp_path):
    expect_bad_input(run("terrain", "import", "--ihmc", "m.json", "--z-scale", "2", "--out", "x.bt"),
                     "option '--z-scale' does not apply to --ihmc")
    expect_bad_input(run("train", "--resume", str(tmp_path / "ck.json"), "--seed", "3"),
                     "option '--seed' does not apply to --resume")
    expect_bad_input(run("train", "--resume", str(tmp_path / "ck.json"), "--preset", "terrain"),
                     "option '--preset' does not apply to --resume")


def test_equals_form_and_the_last_of_a_repeated_option(tmp_path):
    out = tmp_path / "walk.json"
    r = run("walk", "--scorer=hand", "--steps", "5", "--steps=7", f"--json={out}")
    assert r.returncode == 0, r.stderr
    assert json.loads(out.read_text())["steps"] == 7


def test_help_lists_the_names_of_the_name_tables():
    r = run("train", "--help")
    assert r.returncode == 0
    for name in ("seed35", "terrain39", "report-literal", "terrain-kinds", "refine", "nav144"):
        assert name in r.stdout, name
    r = run("plan", "--help")
    assert r.returncode == 0
    for name in ("astar", "lookahead", "learned", "random", "scorers"):
        assert name in r.stdout, name


def test_the_scorer_comparison_runs_the_scorers_suite(tmp_path):
    out = tmp_path / "scorers.json"
    r = run("plan", "--preset", "scorers", "--pairs", "1", "--steps", "10", "--lookahead", "0",
            "--quiet", "--json", str(out))
    assert r.returncode == 0, r.stderr
    suite = json.load(open(os.path.join(os.environ["FOOTFALL_DATA_DIR"], "suites", "scorers.json")))
    names = [spec if isinstance(spec, str) else spec["name"] for spec in suite["scorers"]]
    assert "| kind | difficulty | " + " | ".join(names) + " |" in r.stdout
    assert "10-step budget, lookahead 0; learned = navigation.json" in r.stdout
    data = json.loads(out.read_text())
    assert data["format"] == "footfall.scorer_comparison"
    runs = data["runs"]
    kinds = {run["kind"] for run in runs}
    assert "stairs_up" in kinds and len(runs) == len(names) * len(kinds) * 3  # 3 difficulties
    assert {run["scorer"] for run in runs} == set(names)
    assert all(run["steps"] <= 10 and run["pair"] == 0 for run in runs)
    expect_bad_input(run("plan", "--preset", "scorers", "--weights", str(tmp_path / "none.json")),
                     "none.json")
    expect_bad_input(run("plan", "--preset", "scorers", "--pairs", "0"), "option '--pairs'")
