"""From numpy to a plan: height arrays, the row order, the readers, keyword
requests, body paths and timings as arrays, and a quiet library."""

import numpy as np
import pytest

import footfall
import footfall.plot

CELL = 0.02


def floor_with_step(nx=300, ny=100):
    """A 6 m x 2 m floor (origin (0, -1)) with a 4 cm step up at x = 3 m and
    no support beyond y = 0.8 m; row 0 at minimum y."""
    x = (np.arange(nx) + 0.5) * CELL
    y = -1.0 + (np.arange(ny) + 0.5) * CELL
    heights = np.where(x[np.newaxis, :] < 3.0, 0.0, 0.04) * np.ones((ny, 1))
    heights[y > 0.8, :] = np.nan
    return heights


def test_a_numpy_height_array_plans_and_plots(tmp_path):
    heights = floor_with_step()
    fmap = footfall.FootholdMap.from_heights(heights, CELL, origin=(0.0, -1.0))
    assert fmap.shape == heights.shape
    assert not fmap.valid[-1].any()  # the NaN rows at the top (+y) hold no foothold
    request = footfall.PlanRequest(map=fmap, start=(0.5, 0.0, 0.0), goal=(5.5, 0.0))
    result = footfall.FootstepPlanner().plan(request)
    assert result.status == footfall.PlanStatus.success, result.message

    path = result.body_path
    assert isinstance(path, np.ndarray) and path.ndim == 2 and path.shape[1] == 2
    assert len(path) >= 2
    assert path[0] == pytest.approx([0.5, 0.0], abs=0.05)
    assert np.linalg.norm(path[-1] - [5.5, 0.0]) < 0.2
    last_feet = result.footsteps[-4:]
    assert last_feet[:, 2] == pytest.approx(0.04, abs=1e-3)  # up the step, heights exact

    t = result.timings
    assert set(t) == {"traversability", "body_path", "footsteps", "total"}
    assert all(v >= 0.0 for v in t.values())
    assert t["traversability"] + t["body_path"] + t["footsteps"] <= t["total"] + 1e-6
    assert t["total"] == pytest.approx(result.seconds)

    picture = tmp_path / "plan.png"
    footfall.plot.save(footfall.plot.plot_plan(fmap, result), str(picture))
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert picture.stat().st_size > 10_000


def test_the_octree_route_from_numpy_plans_too():
    terrain = footfall.Terrain.from_heights(floor_with_step(), CELL, origin=(0.0, -1.0))
    fmap = terrain.sample()
    assert fmap.origin == pytest.approx([0.0, -1.0])
    result = footfall.FootstepPlanner().plan(
        footfall.PlanRequest(map=fmap, start=(0.5, 0.0, 0.0), goal=(5.5, 0.0)))
    assert result.status == footfall.PlanStatus.success, result.message


def test_row_zero_is_minimum_y_everywhere(tmp_path):
    ny, nx = 12, 20
    origin = (1.0, -2.0)
    heights = np.repeat((0.02 * np.arange(ny))[:, np.newaxis], nx, axis=1)  # rises with y
    heights[3, 5] = np.nan

    grid = footfall.HeightGrid(heights, CELL, origin=origin)
    assert grid.shape == (ny, nx) and grid.cell == CELL
    np.testing.assert_array_equal(grid.heights, heights.astype(np.float32))

    fmap = footfall.FootholdMap.from_heights(grid)
    np.testing.assert_allclose(fmap.height, heights, atol=1e-6)
    for j in (0, 7, ny - 1):
        y = origin[1] + (j + 0.5) * CELL
        assert fmap.height_at(origin[0] + 0.5 * CELL, y) == pytest.approx(0.02 * j, abs=1e-6)
    assert np.isnan(fmap.height_at(origin[0] + 5.5 * CELL, origin[1] + 3.5 * CELL))

    # The octree keeps the order; its heights are whole voxels (2 cm here, exact).
    sampled = footfall.Terrain.from_heights(heights, CELL, origin=origin).sample()
    assert sampled.shape == (ny, nx)
    np.testing.assert_allclose(sampled.height, heights, atol=1e-5)

    # A CSV's first line is +y (as an image is seen); the reader gives row 0 = min y.
    csv = tmp_path / "ramp.csv"
    with open(csv, "w") as f:
        for row in np.flipud(heights):
            f.write(",".join("" if np.isnan(h) else repr(float(h)) for h in row) + "\n")
    read = footfall.read_heightmap(str(csv), cell=CELL, origin=origin)
    assert read.origin == pytest.approx(origin)
    np.testing.assert_allclose(read.heights, heights, atol=1e-6)


def test_the_ihmc_reader_gives_the_grid_the_terrain_loader_uses(data_file):
    path = data_file("terrains", "ihmc", "stairs_2.json")
    grid = footfall.read_ihmc_heightmap(path)
    assert grid.shape[0] > 10 and grid.shape[1] > 10
    assert np.isfinite(grid.heights).any()
    direct = footfall.Terrain.from_heights(grid).sample()
    loaded = footfall.Terrain.load(path).sample()
    np.testing.assert_array_equal(direct.height, loaded.height)
    assert direct.origin == pytest.approx(loaded.origin)


@pytest.mark.parametrize("heights, cell, needle", [
    (np.zeros(5), CELL, "2-D array"),
    (np.zeros((0, 4)), CELL, "heights"),
    (np.zeros((3, 3)), 0.0, "cell size"),
    (np.full((3, 3), np.inf), CELL, "heights"),
])
def test_bad_height_arrays_are_refused_naming_the_heights(heights, cell, needle):
    for make in (footfall.FootholdMap.from_heights, footfall.Terrain.from_heights,
                 footfall.HeightGrid):
        with pytest.raises(ValueError, match=needle) as error:
            make(heights, cell)
        assert "heights" in str(error.value)


def test_plan_requests_take_their_fields_by_keyword():
    fmap = footfall.FootholdMap.from_heights(np.zeros((40, 60)), CELL)
    request = footfall.PlanRequest(map=fmap, start=(0.3, 0.4, 0.1), goal=(0.9, 0.4),
                                   scorer="zero", max_steps=7, search="astar")
    assert request.start == pytest.approx([0.3, 0.4, 0.1])
    assert request.goal == pytest.approx([0.9, 0.4])
    assert (request.scorer, request.max_steps, request.search) == ("zero", 7, "astar")
    assert request.map is fmap
    default = footfall.PlanRequest()
    assert default.scorer == "hand" and default.map is None
    with pytest.raises(TypeError, match="unknown field 'goals'.*goal"):
        footfall.PlanRequest(goals=(1.0, 0.0))


def test_octree_files_load_and_save_without_a_word_on_stderr(tmp_path, capfd, monkeypatch,
                                                            data_file):
    monkeypatch.delenv("FOOTFALL_VERBOSE", raising=False)
    capfd.readouterr()
    terrain = footfall.Terrain.load(data_file("terrains", "scans", "geb079.bt"))
    terrain.save(str(tmp_path / "copy.bt"))
    terrain.save(str(tmp_path / "copy.ot"))
    assert footfall.Terrain.load(str(tmp_path / "copy.ot")).info().leaf_count > 0
    assert capfd.readouterr().err == ""
