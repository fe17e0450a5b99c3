"""The experiments on generated terrain from Python: the terrain-kinds runs and
navigation training, with the CLI's results for the same options."""

import json
import os
import subprocess

import pytest

import footfall

CLI = os.environ.get("FOOTFALL_CLI", "footfall")
SMALL = dict(difficulties=[0.3], seeds=1, trajectories=2, step_cap=30)


def test_terrain_walks_cover_every_curriculum_kind_and_match_the_cli(tmp_path):
    calls = []
    cases = footfall.run_terrain_walks(**SMALL, threads=2,
                                       progress=lambda done, total: calls.append((done, total)))
    kinds = [c["kind"] for c in cases]
    assert len(kinds) == len(set(kinds)) == len(calls) and calls[-1] == (len(cases), len(cases))
    assert "flat" in kinds and "stairs_up" in kinds
    for c in cases:
        assert c["difficulty"] == 0.3 and c["seed"] == 1
        for scorer in ("learned", "zero", "hand"):
            assert 0 <= c[scorer]["steps"] <= 30
            assert c[scorer]["end"] in ("cap", "fall", "stuck", "goal")
    out = tmp_path / "tk.json"
    r = subprocess.run([CLI, "train", "--preset", "terrain-kinds", "--difficulties", "0.3",
                        "--seeds", "1", "--trajectories", "2", "--step-cap", "30", "--quiet",
                        "--json", str(out)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "| kind | difficulty | learned |" in r.stdout
    runs = json.loads(out.read_text())["runs"]
    assert [run["kind"] for run in runs] == kinds
    for run, case in zip(runs, cases):
        for scorer in ("learned", "zero", "hand"):
            assert run[scorer]["steps"] == case[scorer]["steps"]
            assert run[scorer]["end"] == case[scorer]["end"]


def test_terrain_walks_refuse_bad_options():
    with pytest.raises(ValueError, match="difficulty = 1.5"):
        footfall.run_terrain_walks(**{**SMALL, "difficulties": [1.5]})
    with pytest.raises(ValueError, match="seeds"):
        footfall.run_terrain_walks(**{**SMALL, "seeds": 0})


def test_navigation_training_returns_weights_like_the_cli(tmp_path):
    calls = []
    w = footfall.train_navigation(trajectories_per_terrain=1, step_cap=20, seed=2,
                                  progress=lambda done, total: calls.append(done))
    assert w.feature_set == "terrain39" and w.transitions > 0
    assert calls == list(range(1, len(calls) + 1)) and len(calls) > 1
    out = tmp_path / "nav.json"
    r = subprocess.run([CLI, "train", "--preset", "navigation", "--trajectories", "1",
                        "--step-cap", "20", "--seed", "2", "--quiet", "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    cli = footfall.Weights.load(str(out))
    assert list(cli.values) == list(w.values) and cli.transitions == w.transitions
