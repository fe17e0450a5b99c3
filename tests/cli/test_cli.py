"""End-to-end tests of the footfall command: exit codes, messages, outputs."""

import json
import re
import os
import subprocess

import pytest

from cli_support import CLI, expect_bad_input, run  # noqa: F401


@pytest.fixture(scope="module")
def weights(tmp_path_factory):
    path = tmp_path_factory.mktemp("w") / "weights.json"
    r = run("train", "--trajectories", "5", "--seed", "3", "--com", "fixed", "--quiet",
            "--out", str(path))
    assert r.returncode == 0, r.stderr
    assert "trained 5 trajectories" in r.stdout
    return path


def test_help_lists_the_commands():
    r = run("--help")
    assert r.returncode == 0
    assert "train" in r.stdout and "walk" in r.stdout and "plan" in r.stdout


def test_no_arguments_is_a_usage_error():
    r = run()
    assert r.returncode == 2
    assert "usage: footfall" in r.stderr


def test_version_names_the_libraries():
    r = run("--version")
    assert r.returncode == 0
    for lib in ("footfall 0.", "Eigen", "CGAL", "NLopt", "OctoMap", "OMPL"):
        assert lib in r.stdout


@pytest.mark.parametrize("command", ["train", "walk"])
def test_subcommand_help_explains_every_option(command):
    r = run(command, "--help")
    assert r.returncode == 0
    options = [w for w in r.stdout.split() if w.startswith("--")]
    assert "--help" in options
    for line in r.stdout.splitlines():
        if line.strip().startswith("--"):
            assert len(line.split(None, 2)) >= 2, f"option without help text: {line!r}"
    if command == "train":
        for opt in ("--preset", "--robot", "--trajectories", "--seed", "--com", "--features",
                    "--update", "--out", "--json", "--scaling", "--transitions"):
            assert opt in options, opt


def test_unknown_command_option_and_preset():
    expect_bad_input(run("fly"), "unknown command 'fly'")
    expect_bad_input(run("train", "--bogus"), "unknown option '--bogus'")
    expect_bad_input(run("train", "--preset", "nope"), "unknown preset 'nope'")
    expect_bad_input(run("train", "stray"), "unexpected argument 'stray'")


def test_bad_option_values_name_the_option():
    expect_bad_input(run("train", "--trajectories", "many"), "--trajectories", "'many'")
    expect_bad_input(run("train", "--alpha", "nan"), "--alpha")
    expect_bad_input(run("train", "--gamma", "2"), "--gamma")
    expect_bad_input(run("train", "--com", "hover"), "unknown COM rule 'hover'")
    expect_bad_input(run("train", "--features", "seed99"), "unknown feature set 'seed99'")
    expect_bad_input(run("train", "--robot", "huge"), "unknown robot preset 'huge'")
    expect_bad_input(run("train", "--out"), "needs a value")
    expect_bad_input(run("train", "--preset", "seed-report", "--out", "x.json"),
                     "does not apply to --preset seed-report")


def test_walk_reports_json(weights, tmp_path):
    out = tmp_path / "walk.json"
    r = run("walk", "--weights", str(weights), "--steps", "50", "--json", str(out))
    assert r.returncode == 0, r.stderr
    data = json.loads(out.read_text())
    for key in ("steps", "falls", "min_margin", "mean_margin"):
        assert key in data
    assert data["com_rule"] == "fixed"  # taken from the weights file
    assert 0 <= data["steps"] <= 50


def test_baseline_scorers_walk_without_weights(tmp_path):
    out = tmp_path / "zero.json"
    r = run("walk", "--scorer", "zero", "--com", "fixed", "--json", str(out))
    assert r.returncode == 0, r.stderr
    data = json.loads(out.read_text())
    assert data["falls"] == 1 and data["steps"] < 10  # W = 0 falls under the fixed rule
    expect_bad_input(run("walk"), "needs --weights")
    expect_bad_input(run("walk", "--scorer", "oracle"), "unknown scorer 'oracle'")


def test_bad_weights_files(tmp_path, weights):
    missing = tmp_path / "missing.json"
    expect_bad_input(run("walk", "--weights", str(missing)), str(missing), "no such file")
    text = weights.read_text()
    cases = {
        "truncated.json": (text[: len(text) // 2], "not valid JSON"),
        "notjson.json": ("hello", "not valid JSON"),
        "otherset.json": (text.replace('"seed35"', '"seed23"', 1), "does not match feature set"),
        "nan.json": (re.sub(r'("weights": \[\s*)[^,\s]+', r"\1null", text, count=1),
                     "'weights'[0] is not a finite number"),
    }
    for name, (content, needle) in cases.items():
        path = tmp_path / name
        path.write_text(content)
        expect_bad_input(run("walk", "--weights", str(path)), str(path), needle)


def test_unwritable_output_leaves_nothing(tmp_path):
    target = tmp_path / "no" / "dir" / "w.json"
    expect_bad_input(run("train", "--trajectories", "1", "--quiet", "--out", str(target)),
                     "cannot write")
    assert not target.parent.exists()


def test_seed_report_json_has_a_row_per_strategy(tmp_path):
    out = tmp_path / "report.json"
    r = run("train", "--preset", "seed-report", "--trajectories", "3", "--seeds", "2",
            "--step-cap", "40", "--quiet", "--json", str(out))
    assert r.returncode == 0, r.stderr
    assert "The report (Table 1)" in r.stdout
    rows = json.loads(out.read_text())["strategies"]
    names = [row["name"] for row in rows]
    for name in ("a", "b", "c", "d", "e", "zero-fixed", "hand-incentre"):
        assert name in names
    for row in rows:
        assert set(row) >= {"name", "max_steps", "mean_steps"}
        assert len(row["steps"]) == 2
        assert row["max_steps"] == max(row["steps"])
        assert row["mean_steps"] == pytest.approx(sum(row["steps"]) / 2)


def test_refine_rule_and_com_rules_preset(tmp_path):
    r = run("walk", "--scorer", "zero", "--com", "refine", "--steps", "60")
    assert r.returncode == 0, r.stderr
    assert "refine rule: 60 steps" in r.stdout
    out = tmp_path / "com.json"
    r = run("train", "--preset", "com-rules", "--trajectories", "3", "--seeds", "1",
            "--step-cap", "30", "--quiet", "--json", str(out))
    assert r.returncode == 0, r.stderr
    rows = json.loads(out.read_text())["strategies"]
    assert [row["name"] for row in rows] == ["fixed", "centroid", "incentre", "refine"]
    for row in rows:
        assert {"min_margin_m", "mean_margin_m", "max_steps"} <= set(row)


def test_interrupted_training_resumes_to_the_same_weights(tmp_path):
    """SIGINT mid-run: exit 130, the last checkpoint intact; --resume then ends
    with the weights of a run that was never interrupted, bit for bit."""
    import signal
    import time

    args = ["train", "--trajectories", "120", "--seed", "4", "--com", "incentre", "--quiet"]
    whole = tmp_path / "whole.json"
    r = run(*args, "--out", str(whole))
    assert r.returncode == 0, r.stderr

    ckpt, out = tmp_path / "run.ckpt.json", tmp_path / "resumed.json"
    proc = subprocess.Popen([CLI, *args, "--checkpoint", str(ckpt), "--checkpoint-every", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not ckpt.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.01)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    if proc.returncode == 0:
        pytest.skip("the run finished before the signal arrived")
    assert proc.returncode == 130, err
    assert "resume with footfall train --resume" in err
    saved = json.loads(ckpt.read_text())  # complete JSON: written by rename
    done = saved["checkpoint"]["episodes_done"]
    assert 0 < done < 120
    assert len(saved["checkpoint"]["episode_steps"]) == done

    r = run("train", "--resume", str(ckpt), "--quiet", "--out", str(out))
    assert r.returncode == 0, r.stderr
    a, b = json.loads(whole.read_text()), json.loads(out.read_text())
    assert a["weights"] == b["weights"]
    assert a["transitions"] == b["transitions"]
    final = json.loads(ckpt.read_text())
    assert final["checkpoint"]["episodes_done"] == 120

    bad = tmp_path / "bad.ckpt.json"
    bad.write_text(json.dumps({**saved, "checkpoint": {**saved["checkpoint"], "rng_state": [1]}}))
    expect_bad_input(run("train", "--resume", str(bad)), "bad.ckpt.json", "rng_state")
    expect_bad_input(run("train", "--resume", str(ckpt), "--alpha", "0.1"), "--alpha",
                     "does not apply to --resume")
