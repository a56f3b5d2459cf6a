"""``solve_arm_ik``: arm joint positions that put the hand base at a desired pose X_WH.

One Drake ``InverseKinematics`` program on the ``PlanningPlant``, solved with SNOPT:

* constraints: the hand base origin within ``position_tolerance`` of p_WH (a box of half-width
  tol/√3), its orientation within ``orientation_tolerance`` of R_WH, the arm joint limits, a
  minimum signed distance robot ↔ environment (table and objects; optionally not the target
  object), every other position fixed: the hand joints at the given vector, the objects at
  their scenario poses;
* costs: ``orientation_cost_weight`` · (1 - cos θ), which drives θ well inside the bound, and
  ``joint_centering_weight`` · |q - q_nominal|², which picks the branch nearest the nominal
  configuration (the seed given).

Seeds, in order: the seed given, the arm spec's named configurations, random ones from a
seeded generator; the first solution that passes an independent check (forward kinematics,
joint limits, signed distances) is returned. No seed passing → ``success`` False with the best
attempt's errors in ``message``, never an exception.
"""

import dataclasses as dc
import time

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import SnoptSolver, SolverOptions

from omnidex_drake.planning.config import PlanningConfig
from omnidex_drake.planning.plant import PlanningPlant

# Slack of the independent check over the IK's tolerances: SNOPT's default major feasibility
# tolerance is 1e-6 (scaled), so a converged solution sits within ~1e-6 of its bounds; the
# minimum-distance constraint is a smoothed penalty and may sit ~0.1 mm under its bound.
_POSITION_SLACK = 1e-6  # m
# The orientation constraint bounds cos θ (Drake's OrientationConstraint: tr(R) ≥ 1 + 2 cos θ_b),
# so SNOPT's 1e-6 slop is in 1 − cos θ, not in θ: at θ_b = 0.5 mrad a converged solution may
# sit at up to 1.5 mrad (0.51 mrad seen on a Cartesian advance, where rejecting it sent the
# next seed to another IK branch). The check allows the same slop.
_ROTATION_COS_SLACK = 1e-6
_DISTANCE_SLACK = 1e-4  # m
_LIMIT_SLACK = 1e-6  # rad


@dc.dataclass(kw_only=True)
class IkResult:
    """The outcome of ``solve_arm_ik``."""

    # Whether q_arm passed the check: pose within tolerance, limits, minimum distance.
    success: bool
    # Arm joint positions (rad, arm spec order); the best attempt's when success is False.
    q_arm: np.ndarray
    # Distance of the hand base origin from the desired one at q_arm (m).
    position_error: float
    # Angle between the hand base orientation and the desired one at q_arm (rad).
    rotation_error: float
    # Smallest signed distance robot ↔ environment at q_arm (m; inf: none within 0.1 m).
    min_distance: float
    # Solver name and its status for the returned attempt.
    solver: str
    status: str
    # A sentence: which seed succeeded, or why none did.
    message: str
    # Seeds tried and the total solve time (s).
    num_seeds_tried: int = 0
    solve_time: float = 0.0


def _check_pose(X_WH: RigidTransform) -> None:
    if not isinstance(X_WH, RigidTransform):
        raise ValueError(f"X_WH: expected a RigidTransform, got {type(X_WH).__name__}")
    if not np.all(np.isfinite(X_WH.GetAsMatrix4())):
        raise ValueError("X_WH: the desired hand pose contains NaN or infinity")


def _seeds(
    plant: PlanningPlant, q_seed: np.ndarray, config: PlanningConfig
) -> list[tuple[str, np.ndarray]]:
    seeds = [("the given seed", q_seed)]
    if config.use_named_seeds:
        seeds += [
            (f"configuration {name!r}", np.asarray(q, float))
            for name, q in plant.arm_spec.configurations.items()
        ]
    rng = np.random.default_rng(config.random_seed)
    seeds += [(f"random seed {i}", plant.random_arm_q(rng)) for i in range(config.num_random_seeds)]
    return seeds


class _Program:
    """The IK program of one call, re-solved from each seed."""

    def __init__(
        self,
        plant: PlanningPlant,
        X_WH: RigidTransform,
        q_fixed: np.ndarray,
        q_nominal: np.ndarray,
        exclude_target: bool,
        config: PlanningConfig,
    ):
        p = plant.plant
        self.ik = InverseKinematics(
            p, plant.context(exclude_target=exclude_target), with_joint_limits=False
        )
        self.q = self.ik.q()
        prog = self.ik.get_mutable_prog()
        half = config.position_tolerance / np.sqrt(3.0) * np.ones(3)
        p_WH = X_WH.translation()
        self.ik.AddPositionConstraint(
            frameB=plant.hand_frame,
            p_BQ=np.zeros(3),
            frameA=p.world_frame(),
            p_AQ_lower=p_WH - half,
            p_AQ_upper=p_WH + half,
        )
        R_WH = X_WH.rotation()
        self.ik.AddOrientationConstraint(
            frameAbar=p.world_frame(),
            R_AbarA=R_WH,
            frameBbar=plant.hand_frame,
            R_BbarB=RotationMatrix(),
            theta_bound=config.orientation_tolerance,
        )
        if config.orientation_cost_weight > 0:
            self.ik.AddOrientationCost(
                p.world_frame(),
                R_WH,
                plant.hand_frame,
                RotationMatrix(),
                config.orientation_cost_weight,
            )
        self.ik.AddMinimumDistanceLowerBoundConstraint(
            config.min_distance, config.influence_distance_offset
        )
        arm = plant.arm_position_indices
        fixed = np.setdiff1d(np.arange(p.num_positions()), arm)
        prog.AddBoundingBoxConstraint(q_fixed[fixed], q_fixed[fixed], self.q[fixed])
        finite = ~plant.arm_continuous
        prog.AddBoundingBoxConstraint(
            plant.arm_lower[finite], plant.arm_upper[finite], self.q[arm[finite]]
        )
        if config.joint_centering_weight > 0:
            n = len(arm)
            prog.AddQuadraticErrorCost(
                config.joint_centering_weight * np.eye(n), q_nominal, self.q[arm]
            )
        self.q_fixed = q_fixed
        self.solver = SnoptSolver()
        self.options = SolverOptions()
        self.options.SetOption(
            self.solver.solver_id(), "Major iterations limit", config.max_iterations
        )

    def solve(self, plant: PlanningPlant, q_arm_seed: np.ndarray) -> tuple[np.ndarray, str]:
        guess = self.q_fixed.copy()
        guess[plant.arm_position_indices] = q_arm_seed
        result = self.solver.Solve(self.ik.prog(), guess, self.options)
        q = result.GetSolution(self.q)[plant.arm_position_indices]
        return q, str(result.get_solution_result()).split(".")[-1]


def solve_arm_ik(
    *,
    plant: PlanningPlant,
    X_WH: RigidTransform,
    q_hand: np.ndarray | None = None,
    hand_joint_names: list[str] | None = None,
    q_seed: np.ndarray | None = None,
    exclude_target: bool = False,
    config: PlanningConfig | None = None,
) -> IkResult:
    """Solves for arm joint positions that put the hand base H at ``X_WH`` (module docstring).

    Args:
        plant: the scenario's planning plant.
        X_WH: the desired pose of the hand base H in the world W.
        q_hand: the hand joint vector held fixed (rad; ``plant.hand_joint_names`` order, or
            ``hand_joint_names`` order if given, e.g. a RobotGrasp's q_pre with its
            joint_names); default: the scenario's initial hand configuration.
        hand_joint_names: the joint names of ``q_hand``'s entries.
        q_seed: the first seed and the nominal configuration the cost pulls toward (rad, arm
            spec order); default: the scenario's initial arm configuration.
        exclude_target: leave the scenario's target object out of the minimum-distance
            constraint (the final grasp pose, where the open hand comes close to it).
        config: tolerances, bounds and seeds; default ``PlanningConfig()``.

    Raises:
        ValueError: for NaN or infinite inputs, wrong sizes, or an invalid config.
    """
    config = config or PlanningConfig()
    config.validate()
    _check_pose(X_WH)
    q_nominal = plant.default_arm_q if q_seed is None else plant.check_arm_q(q_seed, name="q_seed")
    hand = (
        plant.default_hand_q
        if q_hand is None
        else plant.hand_q(q_hand, joint_names=hand_joint_names)
    )
    distance = float(np.linalg.norm(X_WH.translation() - plant.p_W_shoulder))
    if distance > plant.reach + config.position_tolerance:
        result = _evaluate(plant, X_WH, q_nominal, q_nominal, hand, exclude_target, config, "")
        result.success, result.solver, result.status = False, "", "not attempted"
        result.message = (
            f"the hand pose p_WH = {np.round(X_WH.translation(), 4).tolist()} m is "
            f"{distance:.3f} m from the arm's first joint, beyond the arm's reach "
            f"({plant.reach:.3f} m at most)"
        )
        return result
    q_fixed = plant.full_q(q_arm=q_nominal, q_hand=hand)
    program = _Program(plant, X_WH, q_fixed, q_nominal, exclude_target, config)
    start = time.perf_counter()
    best: IkResult | None = None
    seeds = _seeds(plant, q_nominal, config)
    for i, (label, seed) in enumerate(seeds):
        q, status = program.solve(plant, seed)
        attempt = _evaluate(plant, X_WH, q, q_nominal, hand, exclude_target, config, status)
        attempt.num_seeds_tried = i + 1
        if attempt.success:
            attempt.message = f"solved from {label}"
            attempt.solve_time = time.perf_counter() - start
            return attempt
        if best is None or _badness(attempt, config) < _badness(best, config):
            best = attempt
        blocked = hand_blocked(plant, X_WH, hand, exclude_target, config) if i == 0 else ""
        if blocked:  # no other seed can help
            best.solve_time = time.perf_counter() - start
            best.message = (
                f"no IK solution for the hand pose p_WH = "
                f"{np.round(X_WH.translation(), 4).tolist()} m: {blocked}; the given seed's "
                f"attempt: {best.message} (SNOPT: {best.status})"
            )
            return best
    assert best is not None
    best.num_seeds_tried = len(seeds)
    best.solve_time = time.perf_counter() - start
    best.message = (
        f"no IK solution for the hand pose p_WH = {np.round(X_WH.translation(), 4).tolist()} m "
        f"from {len(seeds)} seeds; best attempt: {best.message} (SNOPT: {best.status})"
    )
    return best


def hand_blocked(
    plant: PlanningPlant,
    X_WH: RigidTransform,
    q_hand: np.ndarray,
    exclude_target: bool,
    config: PlanningConfig,
) -> str:
    """Why no arm configuration can put the hand at ``X_WH``, or "": the bodies outboard of
    the arm's last joint, placed there, come closer to the environment than the check below
    accepts by more than the pose tolerances could move them (so every seed would fail)."""
    c = plant.hand_clearance(X_WH=X_WH, q_hand=plant.hand_q(q_hand), exclude_target=exclude_target)
    # the largest rotation the check accepts (its slop is in 1 − cos θ)
    theta = float(
        np.arccos(np.clip(np.cos(config.orientation_tolerance) - _ROTATION_COS_SLACK, -1, 1))
    )
    moved = config.position_tolerance + _POSITION_SLACK + theta * c.radius
    if c.distance >= config.min_distance - _DISTANCE_SLACK - moved:
        return ""
    return (
        f"the hand itself, placed there, is {1000 * c.distance:.1f} mm from "
        f"{c.other_geometry} ({c.hand_geometry}), under min_distance "
        f"{config.min_distance} m whatever the arm's joints"
    )


def _evaluate(
    plant: PlanningPlant,
    X_WH: RigidTransform,
    q_arm: np.ndarray,
    q_nominal: np.ndarray,
    q_hand: np.ndarray,
    exclude_target: bool,
    config: PlanningConfig,
    status: str,
) -> IkResult:
    """Checks an IK solution independently of the solver's verdict."""
    q_arm = plant.wrap_toward(q_arm, q_nominal)
    if not np.all(np.isfinite(q_arm)):
        q_arm = q_nominal.copy()
    X = plant.hand_pose(q_arm=q_arm, q_hand=q_hand)
    position_error = float(np.linalg.norm(X.translation() - X_WH.translation()))
    rotation_error = float(X_WH.rotation().InvertAndCompose(X.rotation()).ToAngleAxis().angle())
    distance = plant.min_distance(q_arm=q_arm, q_hand=q_hand, exclude_target=exclude_target)
    problems = []
    if position_error > config.position_tolerance + _POSITION_SLACK:
        problems.append(f"position error {position_error:.4g} m")
    if (
        1.0 - np.cos(rotation_error)
        > 1.0 - np.cos(config.orientation_tolerance) + _ROTATION_COS_SLACK
    ):
        problems.append(f"rotation error {rotation_error:.4g} rad")
    if distance < config.min_distance - _DISTANCE_SLACK:
        problems.append(f"min distance {distance:.4g} m < {config.min_distance} m")
    outside = (q_arm < plant.arm_lower - _LIMIT_SLACK) | (q_arm > plant.arm_upper + _LIMIT_SLACK)
    if np.any(outside):
        names = [n for n, o in zip(plant.arm_joint_names, outside, strict=True) if o]
        problems.append(f"joint limits exceeded at {names}")
    return IkResult(
        success=not problems,
        q_arm=q_arm,
        position_error=position_error,
        rotation_error=rotation_error,
        min_distance=distance,
        solver="SNOPT",
        status=status,
        message=", ".join(problems),
    )


def _badness(r: IkResult, config: PlanningConfig) -> float:
    """A scalar ranking failed attempts: the pose errors, in tolerances, plus penetration."""
    return (
        r.position_error / config.position_tolerance
        + r.rotation_error / config.orientation_tolerance
        + max(0.0, config.min_distance - r.min_distance) / config.position_tolerance
    )
