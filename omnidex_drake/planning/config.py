"""``PlanningConfig``: the settings of arm IK and grasp-motion planning, a YAML-round-tripping
dataclass (``yaml_dump_typed`` / ``yaml_load_typed``).

Distances in m, angles in rad. The velocity and acceleration limits themselves are not here:
they come from the arm spec (``ArmSpec.planning_velocity_limits`` /
``planning_acceleration_limits``); the scales below only shrink them.
"""

# No ``from __future__ import annotations`` here: pydrake's YAML reads the field types.
import dataclasses as dc
import math


@dc.dataclass(kw_only=True)
class PlanningConfig:
    """Settings of ``solve_arm_ik`` and ``plan_grasp_motion``; the defaults suit the Gen3."""

    # Largest distance of the hand base origin from the desired one (m). The IK constraint is a
    # box of half-width position_tolerance / sqrt(3) around the target, so any point of it lies
    # within this distance; a result is accepted only if its error is within it.
    position_tolerance: float = 1e-4
    # Largest angle between the hand base orientation and the desired one (rad), enforced as a
    # constraint (plus a cost that pulls the error toward zero). The constraint bounds cos θ,
    # and the check of a solution allows the solver's 1e-6 slop in 1 − cos θ: at 5e-4 a result
    # may be off by up to 1.5e-3 rad (0.09°).
    orientation_tolerance: float = 5e-4
    # Weight of the orientation cost weight · (1 - cos θ); it drives θ well inside the bound,
    # where the constraint alone leaves SNOPT near its feasibility tolerance.
    orientation_cost_weight: float = 10.0
    # Minimum signed distance (m) between the robot (arm, adapter, hand) and the environment
    # (table and objects); the robot's own geometries are filtered as in the station.
    min_distance: float = 0.005
    # Pairs closer than min_distance + this (m) enter the smooth minimum-distance constraint
    # (Drake's influence_distance_offset; its default is 0.01).
    influence_distance_offset: float = 0.02
    # Weight of the quadratic cost Σ (q_i - q_nominal_i)² (rad²) that keeps the solution close
    # to the nominal configuration (the first seed): the nearest of the IK branches.
    joint_centering_weight: float = 1.0
    # Try the arm spec's named configurations as seeds after the given one.
    use_named_seeds: bool = True
    # Number of random seeds (uniform within the joint limits, [-pi, pi] for continuous
    # joints) tried after the named ones.
    num_random_seeds: int = 8
    # Seed of the random generator of those seeds; each solve starts it afresh (deterministic).
    random_seed: int = 0
    # SNOPT major iterations limit per seed.
    max_iterations: int = 300
    # Distance (m) of the pre-grasp pose behind the grasp pose, opposite the palm normal
    # (DESIGN.md "Force-aware grasp": the pre-grasp is 10 cm back along the wrist axis).
    pre_grasp_distance: float = 0.10
    # Height (m) the hand rises straight up (+z of W) from the grasp pose (DESIGN.md
    # "Evaluation": lift 10 cm).
    lift_height: float = 0.10
    # IK waypoints along the straight pre-grasp → grasp line, both ends included.
    num_advance_waypoints: int = 11
    # IK waypoints along the straight grasp → lift line, both ends included.
    num_lift_waypoints: int = 11
    # Largest change of any arm joint (rad) between neighbouring Cartesian waypoints; a larger
    # one means the IK jumped to another branch and the segment fails.
    max_waypoint_joint_step: float = 0.25
    # Fraction of the arm spec's planning velocity limits the trajectories may use, in (0, 1].
    velocity_scale: float = 1.0
    # Fraction of the arm spec's planning acceleration limits the trajectories may use, (0, 1].
    acceleration_scale: float = 1.0
    # Check the joint-space move to the pre-grasp pose for collisions at samples this far apart
    # (largest joint change between samples, rad); 0 disables the check.
    path_check_step: float = 0.02
    # Smallest signed distance (m) robot–environment allowed at those samples (the IK ends are
    # held to min_distance; the path between them only has to stay clear).
    path_min_distance: float = 0.0
    # When the straight joint-space move to the pre-grasp pose is not clear: heights (m, +z of
    # W) above the pre-grasp pose of via poses tried in turn, the arm stopping at the via pose
    # on its way (both legs checked like the straight move); empty: the straight move only.
    approach_via_heights: list[float] = dc.field(default_factory=lambda: [0.15, 0.3])

    # Overlap (m) the open hand may have with the environment along the advance before its
    # last waypoint (the grasp, where it may touch) before the plan is refused; the deepest
    # overlap is reported in GraspMotion.advance_min_distance either way. (The station grasp
    # of the bottle brushes its cap by up to 7 mm and lifts it; a retargeted grasp whose thumb
    # swept 6.9 mm into the body tipped it over: depth alone does not tell them apart.)
    advance_penetration_tolerance: float = 0.01

    def validate(self) -> None:
        """Raises ValueError naming every field with a value out of range."""
        problems = []
        positive = (
            "position_tolerance",
            "orientation_tolerance",
            "influence_distance_offset",
            "pre_grasp_distance",
            "max_waypoint_joint_step",
        )
        for name in positive:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                problems.append(f"{name} must be positive and finite, got {value}")
        for name in ("orientation_cost_weight", "joint_centering_weight", "lift_height"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                problems.append(f"{name} must be >= 0 and finite, got {value}")
        if not all(math.isfinite(h) and h > 0 for h in self.approach_via_heights):
            problems.append(
                f"approach_via_heights must be positive and finite, got {self.approach_via_heights}"
            )
        for name in ("min_distance", "path_min_distance"):
            if not math.isfinite(getattr(self, name)):
                problems.append(f"{name} must be finite, got {getattr(self, name)}")
        for name in ("velocity_scale", "acceleration_scale"):
            value = getattr(self, name)
            if not (math.isfinite(value) and 0 < value <= 1):
                problems.append(f"{name} must be in (0, 1], got {value}")
        if not (math.isfinite(self.path_check_step) and self.path_check_step >= 0):
            problems.append(f"path_check_step must be >= 0, got {self.path_check_step}")
        for name in ("num_advance_waypoints", "num_lift_waypoints"):
            if getattr(self, name) < 2:
                problems.append(f"{name} must be at least 2, got {getattr(self, name)}")
        if self.num_random_seeds < 0:
            problems.append(f"num_random_seeds must be >= 0, got {self.num_random_seeds}")
        if self.max_iterations < 1:
            problems.append(f"max_iterations must be >= 1, got {self.max_iterations}")
        if problems:
            raise ValueError("PlanningConfig: " + "; ".join(problems))
