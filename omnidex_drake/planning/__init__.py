"""Arm motion planning for a grasp execution (paper Sec. III-D): IK with collision
constraints on the scenario's plant, the pre-grasp approach, the straight advance and the lift,
as joint trajectories within the arm spec's planning limits."""

from omnidex_drake.planning.config import PlanningConfig
from omnidex_drake.planning.ik import IkResult, solve_arm_ik
from omnidex_drake.planning.motion import (
    SEGMENTS,
    GraspMotion,
    MotionSegment,
    PlanningError,
    plan_grasp_motion,
    pre_grasp_pose,
)
from omnidex_drake.planning.plant import PlanningPlant
from omnidex_drake.planning.timing import spline_trajectory, trapezoid_trajectory

__all__ = [
    "SEGMENTS",
    "GraspMotion",
    "IkResult",
    "MotionSegment",
    "PlanningConfig",
    "PlanningError",
    "PlanningPlant",
    "plan_grasp_motion",
    "pre_grasp_pose",
    "solve_arm_ik",
    "spline_trajectory",
    "trapezoid_trajectory",
]
