"""Leg IK: ankle poses from FK come back as the same angles; one hip yaw-pitch for both legs."""
import numpy as np
import pinocchio as pin
import pytest

from zenoqi.robot_sim.description.postures import get
from zenoqi.services.motion.walk.legik import LEG_UNKNOWNS, LegIK


def test_round_trip_from_a_perturbed_start():
    ik = LegIK()
    target = dict(get("StandInit").angles)
    target.update(LHipPitch=-0.6, LKneePitch=1.0, LAnklePitch=-0.45, RHipRoll=-0.1, RAnkleRoll=0.1, LHipYawPitch=-0.2)
    ik.set(target)
    goal = ik.ankles()
    ik.set(get("StandInit").angles)  # start elsewhere
    sol = ik.solve(goal)
    assert ik.residual < 1e-4
    for j in LEG_UNKNOWNS:
        assert sol[j] == pytest.approx(target[j], abs=2e-3), j
    assert sol["RHipYawPitch"] == sol["LHipYawPitch"]


def test_unreachable_targets_leave_a_residual_and_stay_in_the_limits():
    ik = LegIK()
    ik.set(get("StandInit").angles)
    goal = ik.ankles()
    goal["LFoot"] = pin.SE3(goal["LFoot"].rotation, goal["LFoot"].translation + np.array([0.0, 0.0, -0.2]))
    sol = ik.solve(goal)
    assert ik.residual > 0.05
    assert all(ik.lo[i] - 1e-9 <= sol[j] <= ik.hi[i] + 1e-9 for i, j in enumerate(LEG_UNKNOWNS))
