"""``plan_grasp_motion``: the arm's motion for one grasp (paper Sec. III-D, DESIGN.md
"Force-aware grasp"), as three joint trajectories.

1. **approach**: the current configuration → the pre-grasp pose, ``pre_grasp_distance`` behind
   the grasp pose opposite the palm normal (the hand then advances along its palm normal
   toward the object); IK seeded from the current configuration, the target object kept
   ``min_distance`` away; a time-optimal straight joint-space line, checked for collisions
   at samples (``path_check_step``). Where that line is not clear, the arm goes by a via pose
   above the pre-grasp pose (``approach_via_heights``), stopping there: two such lines, each
   checked the same way.
2. **advance**: pre-grasp → grasp along the straight line in W, orientation held: IK at
   ``num_advance_waypoints`` points, each seeded from the one before, the target object left
   out of the distance constraint (the open hand closes in on it). With a ``preshape_distance``
   (a grasp whose pre-grasp wrist pose is backed off from the grasp pose by that much; the
   pre-grasp lies at least that far back), over the advance's last ``preshape_distance`` the
   hand moves from ``q_hand`` to ``q_hand_grasp`` in proportion to the way covered
   (``GraspMotion.advance_hand_fraction``); every waypoint's hand is checked at its share.
3. **lift**: grasp → ``lift_height`` straight up (+z of W), orientation held, the same way.

Between advance and lift the hand closes (the force-aware controller's business). Every
trajectory runs from t = 0 to its duration, starts and ends at rest and stays within the arm
spec's planning velocity and acceleration limits (times the config's scales). Any failure
raises ``PlanningError`` naming the segment; there is no partial plan.

Frames: ``W`` world, ``H`` hand base; joint vectors in arm spec order (rad).
"""

import copy
import dataclasses as dc

import numpy as np
from pydrake.math import RigidTransform
from pydrake.trajectories import PiecewisePolynomial

from omnidex_drake.planning.config import PlanningConfig
from omnidex_drake.planning.ik import hand_blocked, solve_arm_ik
from omnidex_drake.planning.plant import PlanningPlant
from omnidex_drake.planning.timing import spline_trajectory, trapezoid_trajectory

SEGMENTS = ("approach", "advance", "lift")
"""The segment names, in execution order."""


class PlanningError(ValueError):
    """No plan: the message names the segment and why."""

    def __init__(self, segment: str, reason: str):
        super().__init__(f"{segment}: {reason}")
        self.segment = segment
        self.reason = reason


@dc.dataclass(kw_only=True)
class MotionSegment:
    """One segment of a grasp motion."""

    # One of SEGMENTS.
    name: str
    # Joint waypoints (rad), waypoints × arm joints; the first is the segment's start.
    waypoints: np.ndarray
    # The desired hand base pose X_WH at each waypoint (approach: the start's pose, the via
    # pose where the approach needs one, and the pre-grasp pose).
    X_WH_waypoints: list[RigidTransform]
    # Arm joint positions vs time (s), from 0 to duration.
    trajectory: PiecewisePolynomial

    @property
    def duration(self) -> float:
        return self.trajectory.end_time() - self.trajectory.start_time()


@dc.dataclass(kw_only=True)
class GraspMotion:
    """The planned arm motion of one grasp: approach, advance, lift (module docstring)."""

    # Arm joint names (arm spec order), the columns of every waypoint array.
    joint_names: list[str]
    # Hand joints (rad, hand_joint_names order) held during approach and advance, and lift.
    q_hand: np.ndarray
    q_hand_lift: np.ndarray
    hand_joint_names: list[str]
    # The hand base poses in W: pre-grasp, grasp and lifted.
    X_WH_pre_grasp: RigidTransform
    X_WH_grasp: RigidTransform
    X_WH_lift: RigidTransform
    # The segments, in SEGMENTS order.
    approach: MotionSegment
    advance: MotionSegment
    lift: MotionSegment
    # Smallest signed distance (m) between the open hand and the environment along the advance
    # before its last waypoint (negative: the hand brushes into the object).
    advance_min_distance: float = float("inf")
    # Per advance waypoint, the share of the way q_hand → q_hand_grasp the hand has moved
    # (all 0 without a preshape), and that grasp-pose hand vector (default q_hand).
    advance_hand_fraction: np.ndarray | None = None
    q_hand_grasp: np.ndarray | None = None

    @property
    def segments(self) -> list[MotionSegment]:
        return [self.approach, self.advance, self.lift]

    def segment(self, name: str) -> MotionSegment:
        """The segment called ``name`` (one of SEGMENTS)."""
        if name not in SEGMENTS:
            raise ValueError(f"unknown segment {name!r}; segments: {list(SEGMENTS)}")
        return getattr(self, name)

    @property
    def durations(self) -> dict[str, float]:
        return {s.name: s.duration for s in self.segments}

    @property
    def duration(self) -> float:
        """Total duration (s) of the three segments back to back."""
        return sum(self.durations.values())

    @property
    def start_times(self) -> dict[str, float]:
        """Start time (s) of each segment when played back to back from t = 0."""
        starts, t = {}, 0.0
        for s in self.segments:
            starts[s.name], t = t, t + s.duration
        return starts

    def value(self, t: float, *, segment: str | None = None) -> np.ndarray:
        """Arm joint positions (rad) at time ``t`` (s): of the whole motion played back to back
        from t = 0, or, with ``segment``, of that segment from its own t = 0. Times outside the
        range hold the end positions."""
        if segment is not None:
            trajectory = self.segment(segment).trajectory
            return trajectory.value(float(np.clip(t, 0.0, trajectory.end_time()))).ravel()
        for name, start in reversed(self.start_times.items()):
            if t >= start or name == SEGMENTS[0]:
                return self.value(t - start, segment=name)
        raise AssertionError("unreachable")

    def trajectory(self) -> PiecewisePolynomial:
        """The three segments concatenated into one trajectory from t = 0 (no pause for the
        hand closing; a sequencer plays the segments one at a time)."""
        result = copy.copy(self.approach.trajectory)
        for s in (self.advance, self.lift):
            piece = copy.copy(s.trajectory)
            piece.shiftRight(result.end_time())
            result.ConcatenateInTime(piece)
        return result


def pre_grasp_pose(*, X_WH_grasp: RigidTransform, palm_normal_H, distance: float) -> RigidTransform:
    """X_WH of the pre-grasp: the grasp pose moved ``distance`` (m) opposite the palm normal
    (the palm faces the object, so this backs the hand away from it), orientation kept. A
    back-off that would point downward is levelled (its downward part dropped): the hand never
    approaches a grasp from below, where the table is."""
    n_W = X_WH_grasp.rotation().multiply(np.asarray(palm_normal_H, float))
    back = -n_W
    if back[2] < 0.0:
        back[2] = 0.0
        if np.linalg.norm(back) < 1e-6:  # palm facing straight up: back off upward
            back = np.array([0.0, 0.0, 1.0])
        back /= np.linalg.norm(back)
    return RigidTransform(X_WH_grasp.rotation(), X_WH_grasp.translation() + distance * back)


def _line_poses(X_WA: RigidTransform, X_WB: RigidTransform, n: int) -> list[RigidTransform]:
    """n poses from A to B along the straight line of their origins, A's orientation."""
    p_A, p_B = X_WA.translation(), X_WB.translation()
    return [RigidTransform(X_WA.rotation(), p_A + s * (p_B - p_A)) for s in np.linspace(0, 1, n)]


def _cartesian_waypoints(
    *,
    plant: PlanningPlant,
    segment: str,
    poses: list[RigidTransform],
    q_start: np.ndarray,
    q_hand: np.ndarray | list[np.ndarray],
    config: PlanningConfig,
) -> np.ndarray:
    """IK along ``poses[1:]``, each seeded from (and pulled toward) the previous solution;
    ``q_hand`` is the hand vector, or one per pose."""
    waypoints = [q_start]
    for k, X_WH in enumerate(poses[1:], start=1):
        result = solve_arm_ik(
            plant=plant,
            X_WH=X_WH,
            q_hand=q_hand[k] if isinstance(q_hand, list) else q_hand,
            q_seed=waypoints[-1],
            exclude_target=True,
            config=config,
        )
        if not result.success:
            raise PlanningError(segment, f"waypoint {k} of {len(poses) - 1}: {result.message}")
        step = np.abs(result.q_arm - waypoints[-1])
        if np.max(step) > config.max_waypoint_joint_step:
            joint = plant.arm_joint_names[int(np.argmax(step))]
            raise PlanningError(
                segment,
                f"waypoint {k} of {len(poses) - 1}: {joint} jumps {np.max(step):.3f} rad "
                f"(> max_waypoint_joint_step {config.max_waypoint_joint_step} rad): the IK "
                "left the branch of the previous waypoint",
            )
        waypoints.append(result.q_arm)
    return np.array(waypoints)


def _check_hand_clear(
    plant: PlanningPlant,
    segment: str,
    what: str,
    poses: list[RigidTransform],
    hands: list[np.ndarray],
    exclude_target: bool,
    config: PlanningConfig,
) -> None:
    """Raises PlanningError for the first of ``poses`` (with its hand vector) at which the hand
    itself blocks every arm configuration (``ik.hand_blocked``)."""
    for k, (X_WH, q_hand) in enumerate(zip(poses, hands, strict=True), start=1):
        reason = hand_blocked(plant, X_WH, q_hand, exclude_target, config)
        if reason:
            where = f"{what} {k} of {len(poses)}" if len(poses) > 1 else what
            raise PlanningError(
                segment,
                f"{where}: no arm configuration puts the hand at p_WH = "
                f"{np.round(X_WH.translation(), 4).tolist()} m: {reason}",
            )


def _check_path(
    *, plant: PlanningPlant, q0: np.ndarray, q1: np.ndarray, q_hand, config: PlanningConfig
) -> None:
    """Raises PlanningError if the straight joint line q0 → q1 comes closer to the environment
    than path_min_distance at any sample."""
    if config.path_check_step <= 0:
        return
    n = max(2, int(np.ceil(np.max(np.abs(q1 - q0)) / config.path_check_step)) + 1)
    for s in np.linspace(0.0, 1.0, n):
        d, a, b = plant.closest_pair(q_arm=q0 + s * (q1 - q0), q_hand=q_hand)
        if d < config.path_min_distance:
            raise PlanningError(
                "approach",
                f"the straight joint-space move to the pre-grasp pose brings {a} within "
                f"{d:.4f} m of {b} at {100 * s:.0f}% of the way (path_min_distance "
                f"{config.path_min_distance} m); start from a configuration with a clear "
                "straight path, or route the arm through an intermediate one",
            )


def _approach_route(
    *,
    plant: PlanningPlant,
    q0: np.ndarray,
    q_pre: np.ndarray,
    X_pre: RigidTransform,
    hand: np.ndarray,
    config: PlanningConfig,
) -> tuple[np.ndarray, list[RigidTransform]]:
    """Waypoints (and their hand poses) of the approach: straight to the pre-grasp pose, or
    by the first via pose above it whose two legs are clear."""
    X_start = plant.hand_pose(q_arm=q0, q_hand=hand)
    try:
        _check_path(plant=plant, q0=q0, q1=q_pre, q_hand=hand, config=config)
        return np.array([q0, q_pre]), [X_start, X_pre]
    except PlanningError as straight:
        blocked = straight
    for height in config.approach_via_heights:
        X_via = RigidTransform(X_pre.rotation(), X_pre.translation() + [0.0, 0.0, height])
        via = solve_arm_ik(plant=plant, X_WH=X_via, q_hand=hand, q_seed=q_pre, config=config)
        if not via.success:
            continue
        try:
            _check_path(plant=plant, q0=q0, q1=via.q_arm, q_hand=hand, config=config)
            _check_path(plant=plant, q0=via.q_arm, q1=q_pre, q_hand=hand, config=config)
        except PlanningError:
            continue
        return np.array([q0, via.q_arm, q_pre]), [X_start, X_via, X_pre]
    if config.approach_via_heights:
        raise PlanningError(
            "approach",
            f"{blocked.reason}; nor did a via pose {config.approach_via_heights} m above the "
            "pre-grasp pose clear it",
        )
    raise blocked


def _stop_at_each(waypoints: np.ndarray, **limits) -> PiecewisePolynomial:
    """Time-optimal straight joint lines through ``waypoints``, at rest at each one."""
    result = trapezoid_trajectory(q_start=waypoints[0], q_end=waypoints[1], **limits)
    for q_a, q_b in zip(waypoints[1:-1], waypoints[2:], strict=True):
        piece = trapezoid_trajectory(q_start=q_a, q_end=q_b, **limits)
        piece.shiftRight(result.end_time())
        result.ConcatenateInTime(piece)
    return result


def plan_grasp_motion(
    *,
    plant: PlanningPlant,
    q_current: np.ndarray,
    X_WH_grasp: RigidTransform,
    q_hand: np.ndarray | None = None,
    q_hand_lift: np.ndarray | None = None,
    hand_joint_names: list[str] | None = None,
    config: PlanningConfig | None = None,
    q_hand_grasp: np.ndarray | None = None,
    preshape_distance: float = 0.0,
) -> GraspMotion:
    """Plans approach, advance and lift for a grasp with the hand base at ``X_WH_grasp``.

    Args:
        plant: the scenario's planning plant.
        q_current: the arm's current joint positions (rad, arm spec order).
        X_WH_grasp: the grasp pose of the hand base H in the world W.
        q_hand: the hand joint vector held during approach and advance (e.g. a RobotGrasp's
            q_pre); default: the scenario's initial hand configuration.
        q_hand_lift: the hand joint vector during the lift (e.g. q_squeeze); default q_hand.
        hand_joint_names: the joint names of the hand vectors' entries (default
            ``plant.hand_joint_names`` order).
        config: planning settings; default ``PlanningConfig()``.
        q_hand_grasp: the hand joint vector at the grasp pose (e.g. q_grasp), reached over
            the advance's last ``preshape_distance`` (m); default q_hand.

    Raises:
        PlanningError: an IK or the path check failed (the message names the segment).
        ValueError: for NaN or infinite inputs, wrong sizes, or an invalid config.
    """
    config = config or PlanningConfig()
    config.validate()
    q0 = plant.check_arm_q(q_current, name="q_current")
    if not np.all(np.isfinite(X_WH_grasp.GetAsMatrix4())):
        raise ValueError("X_WH_grasp: the grasp pose contains NaN or infinity")
    hand = (
        plant.default_hand_q
        if q_hand is None
        else plant.hand_q(q_hand, joint_names=hand_joint_names)
    )
    hand_lift = (
        hand if q_hand_lift is None else plant.hand_q(q_hand_lift, joint_names=hand_joint_names)
    )
    hand_grasp = (
        hand if q_hand_grasp is None else plant.hand_q(q_hand_grasp, joint_names=hand_joint_names)
    )
    if not (np.isfinite(preshape_distance) and preshape_distance >= 0):
        raise ValueError(f"preshape_distance must be finite and >= 0, got {preshape_distance}")
    v = config.velocity_scale * plant.velocity_limits
    a = config.acceleration_scale * plant.acceleration_limits

    X_pre = pre_grasp_pose(
        X_WH_grasp=X_WH_grasp,
        palm_normal_H=plant.hand_spec.palm_normal_H,
        distance=max(config.pre_grasp_distance, preshape_distance),
    )
    advance_poses = _line_poses(X_pre, X_WH_grasp, config.num_advance_waypoints)
    to_go = [np.linalg.norm(X.translation() - X_WH_grasp.translation()) for X in advance_poses]
    share = (
        np.clip(1.0 - np.array(to_go) / preshape_distance, 0.0, 1.0)
        if preshape_distance > 0
        else np.zeros(len(advance_poses))
    )
    hands = [hand + b * (hand_grasp - hand) for b in share]
    X_lift = RigidTransform(
        X_WH_grasp.rotation(), X_WH_grasp.translation() + [0.0, 0.0, config.lift_height]
    )
    lift_poses = _line_poses(X_WH_grasp, X_lift, config.num_lift_waypoints)
    # Poses the hand itself blocks fail before any IK (each IK would fail anyway).
    _check_hand_clear(plant, "approach", "pre-grasp pose", [X_pre], [hand], False, config)
    _check_hand_clear(plant, "advance", "waypoint", advance_poses[1:], hands[1:], True, config)
    n_lift = len(lift_poses) - 1
    _check_hand_clear(plant, "lift", "waypoint", lift_poses[1:], [hand_lift] * n_lift, True, config)

    pre = solve_arm_ik(plant=plant, X_WH=X_pre, q_hand=hand, q_seed=q0, config=config)
    if not pre.success:
        raise PlanningError("approach", f"pre-grasp pose: {pre.message}")

    advance_q = _cartesian_waypoints(
        plant=plant,
        segment="advance",
        poses=advance_poses,
        q_start=pre.q_arm,
        q_hand=hands,
        config=config,
    )
    approach_q, approach_poses = _approach_route(
        plant=plant, q0=q0, q_pre=advance_q[0], X_pre=X_pre, hand=hand, config=config
    )
    approach = MotionSegment(
        name="approach",
        waypoints=approach_q,
        X_WH_waypoints=approach_poses,
        trajectory=_stop_at_each(approach_q, velocity_limits=v, acceleration_limits=a),
    )

    # the open hand sweeps toward the target: it may touch it only at the end of the advance
    advance_min_distance = np.inf
    for k, q in enumerate(advance_q[:-1]):
        d, first, second = plant.closest_pair(q_arm=q, q_hand=hands[k], exclude_target=False)
        advance_min_distance = min(advance_min_distance, d)
        if d < -config.advance_penetration_tolerance:
            raise PlanningError(
                "advance",
                f"the open hand would push into the object: {first} and {second} overlap by "
                f"{-d * 1000:.1f} mm at waypoint {k} of {len(advance_q) - 1}; open the "
                "pre-grasp hand further or approach along another direction",
            )
    advance = MotionSegment(
        name="advance",
        waypoints=advance_q,
        X_WH_waypoints=advance_poses,
        trajectory=spline_trajectory(waypoints=advance_q, velocity_limits=v, acceleration_limits=a),
    )

    lift_q = _cartesian_waypoints(
        plant=plant,
        segment="lift",
        poses=lift_poses,
        q_start=advance_q[-1],
        q_hand=hand_lift,
        config=config,
    )
    lift = MotionSegment(
        name="lift",
        waypoints=lift_q,
        X_WH_waypoints=lift_poses,
        trajectory=spline_trajectory(waypoints=lift_q, velocity_limits=v, acceleration_limits=a),
    )
    return GraspMotion(
        joint_names=plant.arm_joint_names,
        q_hand=hand,
        q_hand_lift=hand_lift,
        hand_joint_names=list(plant.hand_joint_names),
        X_WH_pre_grasp=X_pre,
        X_WH_grasp=X_WH_grasp,
        X_WH_lift=X_lift,
        approach=approach,
        advance=advance,
        lift=lift,
        advance_min_distance=float(advance_min_distance),
        advance_hand_fraction=share,
        q_hand_grasp=hand_grasp,
    )
