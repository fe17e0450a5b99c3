"""footfall.view: the 3-D plan page from Python holds the plan and opens offline."""

import json
import re

import numpy as np
import pytest

import footfall


@pytest.fixture(scope="module")
def planned():
    heights = np.zeros((100, 150))
    heights[:, 100:] = 0.05  # a step up from x = 2 m
    fmap = footfall.FootholdMap.from_heights(heights, 0.02, origin=(0.0, -1.0))
    request = footfall.PlanRequest(map=fmap, start=(0.5, 0.0, 0.0), goal=(2.5, 0.0))
    result = footfall.FootstepPlanner().plan(request)
    assert result.status == footfall.PlanStatus.success, result.message
    return request, result


def embedded(page):
    m = re.search(r'<script type="application/json" id="plan-data">(.*?)</script>', page, re.S)
    assert m, "no plan data in the page"
    return json.loads(m.group(1))


def test_the_page_holds_every_footstep_by_leg(planned, tmp_path):
    request, result = planned
    path = tmp_path / "plan.html"
    footfall.view(request, result, str(path), label="step up")
    page = path.read_text()
    data = embedded(page)
    assert data["label"] == "step up" and data["status"] == "success"
    names = ["LF", "RF", "LH", "RH"]
    assert [f["leg"] for f in data["footsteps"]] == [names[k] for k in result.legs]
    np.testing.assert_allclose([f["position"] for f in data["footsteps"]], result.footsteps,
                               atol=1e-4)
    assert len(data["com_track"]) == len(result.com_track)
    assert data["colours"]["legs"] == {n: footfall.picture_colours()[n] for n in names}
    assert data["goal"][:2] == [2.5, 0.0] and data["goal"][2] == pytest.approx(0.05)
    # three.js is in the page, nothing is fetched from elsewhere.
    assert '"three":"data:text/javascript;base64,' in page
    assert "http:" not in page and "https:" not in page


def test_a_large_map_is_sampled_to_the_bound(planned, tmp_path):
    request, result = planned
    path = tmp_path / "small.html"
    footfall.view(request, result, str(path), max_vertices=500)
    terrain = embedded(path.read_text())["terrain"]
    assert terrain["nx"] * terrain["ny"] <= 500 and terrain["stride"] == 6
    assert terrain["map_cells"] == [150, 100]


def test_bad_input_is_named(planned, tmp_path):
    request, result = planned
    with pytest.raises(OSError, match="no/such/folder"):
        footfall.view(request, result, str(tmp_path / "no/such/folder/p.html"))
    with pytest.raises(ValueError, match="max_vertices"):
        footfall.view(request, result, str(tmp_path / "p.html"), max_vertices=1)
    with pytest.raises(ValueError, match="no foothold map"):
        footfall.view(footfall.PlanRequest(), result, str(tmp_path / "p.html"))
    assert not (tmp_path / "p.html").exists()
