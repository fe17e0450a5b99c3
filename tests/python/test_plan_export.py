"""A plan from Python as IHMC's quadruped timed-step list and as a CSV of footsteps."""

import csv
import io
import json

import numpy as np
import pytest

import footfall

IHMC_KEY = "controller_msgs::msg::dds_::QuadrupedTimedStepListMessage_"


@pytest.fixture(scope="module")
def plan():
    fmap = footfall.FootholdMap.from_heights(np.zeros((150, 200)), 0.02, origin=(0.0, -1.5))
    request = footfall.PlanRequest(map=fmap, start=(1.0, 0.0, 0.0), goal=(2.2, 0.0))
    result = footfall.FootstepPlanner().plan(request)
    assert result.status == footfall.PlanStatus.success, result.message
    return result


def test_ihmc_steps_follow_the_plan_after_its_start_stance(plan):
    doc = json.loads(footfall.FootstepPlanner.to_ihmc_steps(plan, shift_s=0.2, swing_s=0.4))
    steps = doc[IHMC_KEY]["quadruped_step_list"]
    assert len(steps) == len(plan.footsteps) - 4
    goals = np.array([[s["quadruped_step_message"]["goal_position"][a] for a in "xyz"]
                      for s in steps])
    np.testing.assert_allclose(goals, plan.footsteps[4:])
    starts = [s["time_interval"]["start_time"] for s in steps]
    np.testing.assert_allclose(starts, 0.2 + 0.6 * np.arange(len(steps)))


def test_the_footstep_csv_has_every_footstep(plan):
    rows = list(csv.DictReader(io.StringIO(footfall.FootstepPlanner.to_footstep_csv(plan))))
    assert len(rows) == len(plan.footsteps)
    xyz = np.array([[float(r[a]) for a in "xyz"] for r in rows])
    np.testing.assert_allclose(xyz, plan.footsteps, atol=1e-8)
    assert rows[0]["step_index"] == "0"


def test_a_swing_of_no_time_is_refused_by_name(plan):
    with pytest.raises(ValueError, match="swing_s"):
        footfall.FootstepPlanner.to_ihmc_steps(plan, swing_s=0.0)
