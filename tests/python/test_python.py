"""The Python module: bindings, errors, threads, and plans equal to the CLI's."""

import json
import os
import re
import subprocess
import threading

import numpy as np
import pytest

import footfall
import footfall.plot



@pytest.fixture(scope="module")
def flat():
    return footfall.Terrain.generate("flat", length=8.0, width=6.0)


def test_model_types_have_values_and_reprs():
    robot = footfall.RobotModel.preset("medium")
    assert robot.thigh_length == pytest.approx(0.30)
    assert "medium" in repr(robot)
    grid = footfall.ActionGrid.preset("seed70", 0.02)
    assert len(grid) == 70 and grid.offset(0)[0] == pytest.approx(0.02)
    stance = footfall.Stance.nominal(footfall.RobotModel())
    assert stance.feet.shape == (4, 3)
    assert stance.next_leg == footfall.Leg.LH
    assert footfall.triangle_margin((0, 0), (1, 0), (0, 1), (0.25, 0.25)) == pytest.approx(0.25)
    assert footfall.triangle_margin((0, 0), (1, 0), (0, 1), (2, 2)) < 0
    phi, names = footfall.features("seed35")
    assert len(phi) == 35 and names[3] == "e1"


def test_terrain_and_foothold_arrays(tmp_path, data_file):
    t = footfall.Terrain.generate("gaps", difficulty=0.3, seed=1)
    fmap = t.sample()
    assert fmap.shape == (100, 300)
    assert fmap.height.shape == fmap.valid.shape == fmap.slope.shape == (100, 300)
    assert np.isnan(fmap.height).any()  # the gaps
    assert fmap.valid.dtype == bool and 0.5 < fmap.valid.mean() < 1.0
    assert fmap.height_at(0.4, 0.0) == pytest.approx(0.0, abs=0.02)
    path = str(tmp_path / "g.bt")
    t.save(path)
    back = footfall.Terrain.load(path)
    assert back.info().leaf_count == t.info().leaf_count
    ihmc = footfall.Terrain.load(data_file("terrains", "ihmc", "ramp.json"))
    assert ihmc.info().resolution == pytest.approx(0.03)
    assert "stairs_up" in footfall.terrain_kinds


def test_errors_become_python_exceptions(tmp_path):
    with pytest.raises(OSError, match="no such file"):
        footfall.Terrain.load(str(tmp_path / "missing.bt"))
    bad = tmp_path / "bad.bt"
    bad.write_bytes(b"not an octree")
    with pytest.raises(ValueError, match="bad.bt"):
        footfall.Terrain.load(str(bad))
    with pytest.raises(ValueError, match="unknown terrain kind 'lava'"):
        footfall.Terrain.generate("lava")
    with pytest.raises(ValueError, match="difficulty"):
        footfall.Terrain.generate("flat", difficulty=2.0)
    with pytest.raises(ValueError, match="unknown robot preset"):
        footfall.RobotModel.preset("huge")


def test_train_with_progress_and_walk(tmp_path):
    calls = []
    weights = footfall.train(trajectories=5, seed=3, com="fixed",
                             progress=lambda done, total: calls.append((done, total)))
    assert calls == [(k, 5) for k in range(1, 6)]
    assert weights.feature_set == "seed35" and len(weights.values) == 35
    path = str(tmp_path / "w.json")
    weights.save(path)
    again = footfall.Weights.load(path)
    assert np.array_equal(again.values, weights.values)
    w = footfall.walk(scorer="learned", weights=again, max_steps=50, com="fixed")
    assert w["end"] in ("cap", "fall", "stuck", "goal")
    hand = footfall.walk(map=footfall.Terrain.generate("stairs_up").sample(), scorer="hand",
                         max_steps=400)
    assert hand["end"] == "goal"
    with pytest.raises(ValueError, match="needs weights"):
        footfall.walk(scorer="learned")
    # Scorers by name: the names are the library's table, and an unknown one lists them all.
    assert footfall.scorer_names == ["learned", "hand", "zero", "random", "hand-simple"]
    with pytest.raises(ValueError, match="unknown scorer 'oracle'") as bad:
        footfall.walk(scorer="oracle")
    assert all(name in str(bad.value) for name in footfall.scorer_names)


def request(fmap, start, goal, scorer="hand"):
    q = footfall.PlanRequest()
    q.map, q.start, q.goal, q.scorer = fmap, start, goal, scorer
    return q


def test_plan_result_arrays_and_statuses(flat):
    fmap = flat.sample()
    r = footfall.FootstepPlanner().plan(request(fmap, (1.0, 0.0, 0.0), (4.0, 1.0)))
    assert r.status == footfall.PlanStatus.success, r.message
    assert r.footsteps.shape == (r.steps + 4, 3)
    assert set(r.legs.tolist()) == {0, 1, 2, 3}
    assert min(r.margins) >= 0.0
    assert "success" in repr(r)
    assert r.dead_ends_avoided >= 0
    off = footfall.FootstepPlanner().plan(request(fmap, (-5.0, 0.0, 0.0), (4.0, 1.0)))
    assert off.status == footfall.PlanStatus.invalid_request
    q = request(fmap, (1.0, 0.0, 0.0), (4.0, 1.0))
    assert q.lookahead_steps == 2
    q.lookahead_steps = 7
    bad = footfall.FootstepPlanner().plan(q)
    assert bad.status == footfall.PlanStatus.invalid_request and "lookahead" in bad.message
    q.lookahead_steps, q.body_planner = 2, "bit_star"
    assert footfall.FootstepPlanner().plan(q).status == footfall.PlanStatus.success
    q.body_planner = "astar"
    with pytest.raises(ValueError, match="body path planner"):
        footfall.FootstepPlanner().plan(q)
    assert off.cause == footfall.FailureCause.invalid_request
    assert r.cause == footfall.FailureCause.none
    assert "off the map" in off.message
    doc = json.loads(footfall.FootstepPlanner.to_json(r, request(fmap, (1.0, 0.0, 0.0), (4.0, 1.0))))
    assert doc["status"] == "success"


def test_python_plan_equals_the_cli_plan(flat, tmp_path, footfall_cli):
    path = str(tmp_path / "flat.bt")
    flat.save(path)
    out = tmp_path / "plan.json"
    cli = subprocess.run([footfall_cli, "plan", "--terrain", path, "--start", "1,0,0",
                          "--goal", "4,1", "--scorer", "hand", "--seed", "5", "--out", str(out)],
                         capture_output=True, text=True, timeout=120)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads(out.read_text())
    q = request(footfall.Terrain.load(path).sample(0.02), (1.0, 0.0, 0.0), (4.0, 1.0))
    q.seed = 5
    r = footfall.FootstepPlanner().plan(q)
    assert r.status.name == expected["status"]
    assert r.steps == expected["steps"]
    assert np.array_equal(r.footsteps, np.array([f["position"] for f in expected["footsteps"]]))


def test_threads_plan_concurrently_with_the_gil_released(flat):
    fmap = flat.sample()
    goals = [(4.0, 1.0), (6.0, -1.0), (2.5, 2.0), (7.0, 0.0)]
    serial = [footfall.FootstepPlanner().plan(request(fmap, (1.0, 0.0, 0.0), g)) for g in goals]
    results = [None] * len(goals)

    def work(k):
        results[k] = footfall.FootstepPlanner().plan(request(fmap, (1.0, 0.0, 0.0), goals[k]))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(goals))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(serial, results):
        assert a.status == b.status and np.array_equal(a.footsteps, b.footsteps)


def test_plots_write_pictures(flat, tmp_path):
    fmap = flat.sample()
    q = request(fmap, (1.0, 0.0, 0.0), (4.0, 1.0))
    r = footfall.FootstepPlanner().plan(q)
    ax = footfall.plot.plot_plan(fmap, r, request=q)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    for word in ("LF", "RH", "body path", "start", "goal (0.15 m tolerance)", "too steep",
                 "near edge", "no support"):
        assert word in labels, (word, labels)
    assert ax.get_title().startswith("success, ") and ax.get_xlabel() == "x [m]"
    for name, ax in (("terrain", footfall.plot.plot_terrain(fmap)),
                     ("plan", ax),
                     ("bench", footfall.plot.plot_bench({"runs": [
                         {"scorer": "hand", "status": "success"},
                         {"scorer": "zero", "status": "fell"}]}))):
        path = tmp_path / f"{name}.png"
        footfall.plot.save(ax, str(path))
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_plan_picture_is_the_cli_one_and_its_colours_are_shared(flat, tmp_path):
    fmap = flat.sample()
    q = request(fmap, (1.0, 0.0, 0.0), (4.0, 1.0))
    q.max_steps = 3
    r = footfall.FootstepPlanner().plan(q)
    assert r.status == footfall.PlanStatus.budget_exhausted
    footfall.save_plan_picture(str(tmp_path / "p.png"), q, r)
    footfall.save_plan_picture(str(tmp_path / "p.svg"), q, r, label="flat")
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = (tmp_path / "p.svg").read_text()
    assert "<title>flat: budget_exhausted (step_budget), 3 steps" in svg
    with pytest.raises(ValueError, match="p.gif"):
        footfall.save_plan_picture(str(tmp_path / "p.gif"), q, r)
    with pytest.raises(OSError, match="nowhere"):
        footfall.save_plan_picture(str(tmp_path / "nowhere" / "p.png"), q, r)
    colours = footfall.picture_colours()
    assert footfall.plot.LEG_COLOURS == [colours[n] for n in ("LF", "RF", "LH", "RH")]
    names = footfall.foothold_reason_names()
    assert names[0] == "valid" and set(names[1:]) <= set(colours)
    reason = fmap.reason
    assert reason.shape == fmap.shape
    assert np.array_equal(reason == 0, fmap.valid)
    assert (reason == names.index("near_edge")).any()  # the map's border


def test_the_bench_runner_matches_the_cli_and_plots(tmp_path, footfall_cli, data_file):
    smoke = data_file("suites", "smoke.json")
    suite = footfall.Suite.load(smoke)
    assert suite.name == "smoke" and suite.run_count == 20
    assert suite.scorers == ["learned", "hand", "zero", "random"]
    calls = []
    result = footfall.run_suite(suite, threads=2, progress=lambda d, n: calls.append((d, n)))
    assert len(result.rows) == 20 and calls[-1] == (20, 20)
    assert [r["run_id"] for r in result.rows] == list(range(20))
    assert "| **all** |" in result.summary
    out = tmp_path / "py"
    result.write(str(out))
    cli = tmp_path / "cli"
    subprocess.run([footfall_cli, "bench", "--suite", smoke, "--out", str(cli), "--quiet"],
                   check=True, capture_output=True)
    def untimed(rows):  # timings aside; NaN (no difficulty, no margin) as None
        return [{k: (None if isinstance(v, float) and v != v else v) for k, v in r.items()
                 if not k.startswith("time_")} for r in rows]
    assert untimed(footfall.read_runs(str(cli / "runs.csv"))) == \
        untimed(footfall.read_runs(str(out / "runs.csv")))
    # Every row has exactly runs.csv's columns (the one column table), in order.
    with open(out / "runs.csv") as f:
        header = f.readline().rstrip("\n").split(",")
    assert len(header) > 20
    for row in footfall.read_runs(str(out / "runs.csv")) + result.rows:
        assert list(row) == header
    row = result.rows[0]
    assert isinstance(row["run_id"], int) and isinstance(row["feasible"], bool)
    assert isinstance(row["start_x"], float) and row["status"] in footfall.PlanStatus.__members__
    shards = []
    for k in (1, 2):
        part = footfall.run_suite(suite, shard=f"{k}/2", pictures=False)
        part.write(str(tmp_path / f"s{k}"))
        shards.append(str(tmp_path / f"s{k}"))
    footfall.merge_bench(shards, str(tmp_path / "merged"))
    assert untimed(footfall.read_runs(str(tmp_path / "merged" / "runs.csv"))) == \
        untimed(footfall.read_runs(str(out / "runs.csv")))
    for what in ("success", "margin"):
        path = tmp_path / f"{what}.png"
        footfall.plot.save(footfall.plot.plot_bench(str(out), what=what), str(path))
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError, match="shard '0/2'"):
        footfall.run_suite(suite, shard="0/2")
    with pytest.raises(ValueError, match="scorers"):
        footfall.Suite.parse('{"format": "footfall.suite", "version": 1, "name": "x", '
                             '"scorers": [], "terrains": []}')

    def boom(done, total):
        raise KeyError("stop")
    with pytest.raises(RuntimeError, match="progress callback raised"):
        footfall.run_suite(suite, progress=boom, pictures=False)


def test_readme_python_example_runs_as_written(tmp_path):
    readme = open(os.environ["README"]).read()
    block = re.search(r"```python\n(.*?)```", readme, re.S)
    assert block, "README.md has no ```python block"
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        exec(compile(block.group(1), "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    assert (tmp_path / "plan.png").exists()


def test_a_huge_generated_terrain_is_refused():
    # 2.5e9 cells at the default 2 cm: refused before allocating (was 24 GB).
    with pytest.raises(ValueError, match="over the limit of 50000000 cells"):
        footfall.Terrain.generate("flat", length=1000, width=1000)


def test_robot_thresholds_and_the_search(flat, data_file):
    ihmc = footfall.Terrain.load(data_file("terrains", "ihmc", "stairs_2.json"))
    small, medium = ihmc.sample(), ihmc.sample(robot="medium")
    # The robot's thresholds take effect: the medium robot's 3 cm foot keeps
    # 3 cm from edges where the small one keeps 2 cm.
    assert medium.valid_fraction() != pytest.approx(small.valid_fraction(), abs=0.01)
    with pytest.raises(ValueError, match="robot preset"):
        ihmc.sample(robot="huge")
    q = request(flat.sample(), (1.0, 0.0, 0.0), (4.0, 1.0))
    assert q.search == "lookahead"
    q.search = "astar"
    r = footfall.FootstepPlanner().plan(q)
    assert r.status == footfall.PlanStatus.success, r.message
    assert r.expansions > 0 and not r.start_replaced
    assert r.start == pytest.approx((1.0, 0.0, 0.0))
    q.search = "dijkstra"
    with pytest.raises(ValueError, match="footstep search"):
        footfall.FootstepPlanner().plan(q)
