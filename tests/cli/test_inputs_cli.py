"""What footfall reads must be what it was given: a checkpoint resumes only
with the inputs it was trained on, presets that cannot checkpoint refuse the
options, and unknown JSON keys are errors naming the nearest known key."""

import json
import os
import shlex
import shutil
import signal
import subprocess
import time

import pytest

from cli_support import CLI, expect_bad_input, run  # noqa: F401

DATA = os.environ.get("FOOTFALL_DATA_DIR", os.path.join(os.path.dirname(__file__), "../../data"))
FLAT = os.path.join(DATA, "terrains/generated/flat_d03.bt")
STAIRS = os.path.join(DATA, "terrains/generated/stairs_up_d03.bt")


def fnv1a64(path):
    """The content hash a checkpoint records, computed here independently."""
    h = 14695981039346656037
    with open(path, "rb") as f:
        for byte in f.read():
            h = ((h ^ byte) * 1099511628211) % (1 << 64)
    return f"fnv1a64:{h:016x}"


@pytest.fixture(scope="module")
def terrain_checkpoint(tmp_path_factory):
    d = tmp_path_factory.mktemp("ck")
    ck = d / "ck.json"
    r = run("train", "--preset", "terrain", "--terrain", FLAT, "--trajectories", "10",
            "--quiet", "--checkpoint", str(ck), "--out", str(d / "w.json"))
    assert r.returncode == 0, r.stderr
    return ck


def test_a_checkpoint_records_the_terrain_by_content_and_the_path(terrain_checkpoint):
    saved = json.loads(terrain_checkpoint.read_text())["checkpoint"]["run"]
    assert saved["preset"] == "terrain"
    assert saved["terrain"]["file"] == FLAT
    assert saved["terrain"]["hash"] == fnv1a64(FLAT)
    assert saved["start"] == [0.4, 0.0] and saved["goal"] == [5.6, 0.0]  # 0.4 m from the edges
    assert saved["terrain"]["cell_m"] == 0.02  # the small robot's grid cell


def test_a_resume_without_the_terrain_is_refused_naming_it(terrain_checkpoint):
    expect_bad_input(run("train", "--resume", str(terrain_checkpoint)),
                     f"checkpoint '{terrain_checkpoint}' was trained on terrain '{FLAT}'",
                     fnv1a64(FLAT), "no --terrain is given",
                     f"resume with footfall train --resume {terrain_checkpoint} --terrain {FLAT}")


def test_a_resume_on_another_terrain_is_refused_naming_both_hashes(terrain_checkpoint):
    expect_bad_input(run("train", "--resume", str(terrain_checkpoint), "--terrain", STAIRS),
                     f"was trained on terrain {fnv1a64(FLAT)}",
                     f"but --terrain gives {fnv1a64(STAIRS)}")


def test_a_resume_with_another_start_goal_or_sampling_is_refused(terrain_checkpoint):
    ck = str(terrain_checkpoint)
    expect_bad_input(run("train", "--resume", ck, "--terrain", FLAT, "--start", "0.5,0,0"),
                     "from the start 0.4,0 but this run starts at 0.5,0 (--start)")
    expect_bad_input(run("train", "--resume", ck, "--terrain", FLAT, "--goal", "5,0"),
                     "to the goal 5.6,0 but this run's goal is 5,0 (--goal)")
    expect_bad_input(run("train", "--resume", ck, "--terrain", FLAT, "--cell", "0.03"),
                     "with --cell 0.02 but this run has 0.03")
    expect_bad_input(run("train", "--resume", ck, "--terrain", FLAT, "--clearance", "0.5"),
                     "with --clearance 0.35 but this run has 0.5")
    expect_bad_input(run("train", "--resume", ck, "--terrain", FLAT, "--max-surface-z", "1"),
                     "with --max-surface-z none but this run has 1")


def test_the_same_content_under_another_name_resumes(terrain_checkpoint, tmp_path):
    copy = tmp_path / "moved.bt"
    shutil.copyfile(FLAT, copy)
    r = run("train", "--resume", str(terrain_checkpoint), "--terrain", str(copy), "--quiet")
    assert r.returncode == 0, r.stderr


def test_a_flat_checkpoint_refuses_a_terrain_and_an_old_one_refuses_to_resume(tmp_path):
    ck = tmp_path / "flat.json"
    r = run("train", "--trajectories", "3", "--quiet", "--checkpoint", str(ck))
    assert r.returncode == 0, r.stderr
    expect_bad_input(run("train", "--resume", str(ck), "--terrain", FLAT),
                     "was trained on flat ground but --terrain gives terrain")
    old = json.loads(ck.read_text())
    del old["checkpoint"]["run"]  # as written before runs were recorded
    ck.write_text(json.dumps(old))
    expect_bad_input(run("train", "--resume", str(ck)), str(ck), "key 'run' is missing")


def test_an_interrupted_terrain_run_resumes_with_the_printed_command(tmp_path):
    """SIGINT: the message prints the whole resume command, and that command
    ends with the weights of a run that was never interrupted."""
    args = ["train", "--preset", "terrain", "--terrain", FLAT, "--trajectories", "300",
            "--seed", "2", "--quiet"]
    whole = tmp_path / "whole.json"
    r = run(*args, "--out", str(whole))
    assert r.returncode == 0, r.stderr
    ck = tmp_path / "ck.json"
    proc = subprocess.Popen([CLI, *args, "--checkpoint", str(ck), "--checkpoint-every", "5"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not ck.exists() and time.time() < deadline and proc.poll() is None:
        time.sleep(0.01)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    if proc.returncode == 0:
        pytest.skip("the run finished before the signal arrived")
    assert proc.returncode == 130, err
    command = err.split("resume with ", 1)[1].strip()
    assert f"--terrain {FLAT}" in command, command
    words = shlex.split(command)
    assert words[:2] == ["footfall", "train"]
    out = tmp_path / "resumed.json"
    r = run(*words[1:], "--quiet", "--out", str(out))
    assert r.returncode == 0, r.stderr
    a, b = json.loads(whole.read_text()), json.loads(out.read_text())
    assert a["weights"] == b["weights"]
    assert a["transitions"] == b["transitions"]


@pytest.mark.parametrize("preset", ["navigation", "terrain-kinds", "com-rules", "seed-report"])
@pytest.mark.parametrize("option", ["--checkpoint", "--resume"])
def test_presets_that_cannot_checkpoint_refuse_the_options(preset, option, tmp_path):
    r = run("train", "--preset", preset, option, str(tmp_path / "ck.json"), "--quiet")
    expect_bad_input(r, f"option '{option}' does not apply to --preset {preset}")
    assert not (tmp_path / "ck.json").exists()


def test_an_unknown_suite_key_names_the_nearest_known_key(tmp_path):
    suite = json.loads(open(os.path.join(DATA, "suites/smoke.json")).read())
    suite["scorers"][1] = {"name": "hand", "serach": "astar"}
    suite["seed"] = suite.pop("seeds")
    path = tmp_path / "typo.json"
    path.write_text(json.dumps(suite))
    r = run("bench", "--suite", str(path), "--out", str(tmp_path / "out"), "--quiet")
    expect_bad_input(r, f"suite '{path}': unknown key \"seed\" at the top level "
                        "(did you mean \"seeds\"?)")
    assert not (tmp_path / "out" / "runs.csv").exists()
    suite["seeds"] = suite.pop("seed")
    path.write_text(json.dumps(suite))
    r = run("bench", "--suite", str(path), "--out", str(tmp_path / "out"), "--quiet")
    expect_bad_input(r, "unknown key \"serach\" in scorers[1] (did you mean \"search\"?)")


def test_unknown_keys_in_weights_and_checkpoints_are_errors(tmp_path):
    weights = json.loads(open(os.path.join(DATA, "weights/navigation.json")).read())
    weights["training"]["alpah"] = 0.1
    path = tmp_path / "w.json"
    path.write_text(json.dumps(weights))
    expect_bad_input(run("walk", "--weights", str(path), "--steps", "5"),
                     f"weights file '{path}': unknown key \"alpah\" in training "
                     "(did you mean \"alpha\"?)")
    ck = tmp_path / "ck.json"
    assert run("train", "--trajectories", "2", "--quiet", "--checkpoint", str(ck)).returncode == 0
    saved = json.loads(ck.read_text())
    saved["checkpoint"]["rng"] = saved["checkpoint"]["rng_state"]
    ck.write_text(json.dumps(saved))
    expect_bad_input(run("train", "--resume", str(ck)),
                     f"checkpoint '{ck}': unknown key \"rng\" in checkpoint "
                     "(did you mean \"rng_state\"?)")
