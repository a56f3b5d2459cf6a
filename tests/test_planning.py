"""Arm planning: IK on the scenario's plant, trajectory timing within the arm spec's limits, and
the approach / advance / lift plan of the default scene (Gen3 7-DoF, Inspire, the can at the
grasp centre of the side_grasp configuration)."""

import numpy as np
import pytest
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from omnidex_drake.planning import (
    SEGMENTS,
    GraspMotion,
    PlanningConfig,
    PlanningError,
    PlanningPlant,
    plan_grasp_motion,
    pre_grasp_pose,
    solve_arm_ik,
    spline_trajectory,
    trapezoid_trajectory,
)
from omnidex_drake.station import Scenario

# Relative slack of the sampled limit checks (floating-point rounding of exact profiles).
RATE_SLACK = 1e-9


@pytest.fixture(scope="module")
def plant() -> PlanningPlant:
    return PlanningPlant(scenario=Scenario())


@pytest.fixture(scope="module")
def side_grasp(plant) -> np.ndarray:
    return np.array(plant.arm_spec.configuration("side_grasp"))


@pytest.fixture(scope="module")
def motion(plant, side_grasp) -> GraspMotion:
    # From "home" to the side grasp around the can: the default scene's grasp.
    return plan_grasp_motion(
        plant=plant,
        q_current=plant.arm_spec.configuration("home"),
        X_WH_grasp=plant.hand_pose(q_arm=side_grasp),
    )


def _rates(trajectory, n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    times = np.linspace(trajectory.start_time(), trajectory.end_time(), n)
    qd = np.array([trajectory.EvalDerivative(t, 1).ravel() for t in times])
    qdd = np.array([trajectory.EvalDerivative(t, 2).ravel() for t in times])
    return np.max(np.abs(qd), axis=0), np.max(np.abs(qdd), axis=0)


def _assert_within_limits(trajectory, plant: PlanningPlant) -> None:
    vel, acc = _rates(trajectory)
    assert np.all(vel <= plant.velocity_limits * (1 + RATE_SLACK)), vel / plant.velocity_limits
    assert np.all(acc <= plant.acceleration_limits * (1 + RATE_SLACK)), (
        acc / plant.acceleration_limits
    )
    for t in (trajectory.start_time(), trajectory.end_time()):  # at rest at both ends
        np.testing.assert_allclose(trajectory.EvalDerivative(t, 1).ravel(), 0.0, atol=1e-9)


def _rotation_error(X_A: RigidTransform, X_B: RigidTransform) -> float:
    return X_A.rotation().InvertAndCompose(X_B.rotation()).ToAngleAxis().angle()


# ---- the planning plant --------------------------------------------------------------------
def test_plant_matches_the_scenario(plant, side_grasp):
    assert plant.arm_joint_names == [f"joint_{i}" for i in range(1, 8)]
    np.testing.assert_allclose(plant.default_arm_q, side_grasp)  # Scenario() starts there
    assert len(plant.hand_joint_names) == plant.default_hand_q.size == 12
    # The environment's own pair (the can standing on the table) is filtered; the robot is
    # clear of the can at the default pose and closer to it than to the table.
    with_target = plant.min_distance(q_arm=side_grasp)
    without_target = plant.min_distance(q_arm=side_grasp, exclude_target=True)
    assert 0.0 < with_target < without_target


# ---- IK --------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["home", "side_grasp"])
def test_ik_recovers_the_pose_of_a_known_configuration(plant, name):
    q_known = np.array(plant.arm_spec.configuration(name))
    X_WH = plant.hand_pose(q_arm=q_known)
    q_seed = q_known + np.array([0.3, -0.2, 0.2, 0.3, -0.3, 0.2, 0.3])
    r = solve_arm_ik(plant=plant, X_WH=X_WH, q_seed=q_seed, exclude_target=True)
    assert r.success, r.message
    X = plant.hand_pose(q_arm=r.q_arm)
    assert np.linalg.norm(X.translation() - X_WH.translation()) < 1e-3
    assert _rotation_error(X, X_WH) < 1e-3
    assert r.position_error < 1e-3 and r.rotation_error < 1e-3
    assert np.all(r.q_arm >= plant.arm_lower) and np.all(r.q_arm <= plant.arm_upper)
    assert r.min_distance >= PlanningConfig().min_distance - 1e-4
    assert r.solver == "SNOPT"


def test_ik_holds_the_hand_joints_at_the_given_vector(plant, side_grasp):
    # The hand vector keyed by names, in reversed order: the result uses it unchanged.
    names = list(reversed(plant.hand_joint_names))
    q_hand = plant.default_hand_q[::-1]
    X_WH = plant.hand_pose(q_arm=side_grasp)
    r = solve_arm_ik(
        plant=plant, X_WH=X_WH, q_hand=q_hand, hand_joint_names=names, exclude_target=True
    )
    assert r.success, r.message
    assert r.message == "solved from the given seed"


def test_ik_keeps_the_minimum_distance_to_the_target_unless_excluded(plant, side_grasp):
    # The side grasp's hand is ~5 mm from the can; a 2 cm bound forbids that pose...
    config = PlanningConfig(min_distance=0.02, num_random_seeds=1, use_named_seeds=False)
    X_WH = plant.hand_pose(q_arm=side_grasp)
    r = solve_arm_ik(plant=plant, X_WH=X_WH, q_seed=side_grasp, config=config)
    assert not r.success
    assert "min distance" in r.message
    # ... unless the target object is excluded.
    r = solve_arm_ik(plant=plant, X_WH=X_WH, q_seed=side_grasp, config=config, exclude_target=True)
    assert r.success, r.message


def test_unreachable_pose_fails_with_a_message(plant):
    r = solve_arm_ik(plant=plant, X_WH=RigidTransform([3.0, 0.0, 0.5]))
    assert not r.success
    assert "reach" in r.message and "3.0" in r.message
    # Within the reach bound but inside the table: the hand itself overlaps the table there,
    # so the IK stops after the first seed and says so.
    config = PlanningConfig(num_random_seeds=2, use_named_seeds=False, max_iterations=100)
    X_WH = RigidTransform(RollPitchYaw(np.pi, 0.0, 0.0), [0.5, 0.0, -0.1])
    r = solve_arm_ik(plant=plant, X_WH=X_WH, config=config)
    assert not r.success
    assert "no IK solution" in r.message and r.num_seeds_tried == 1
    assert "the hand itself" in r.message and "table::top" in r.message


def test_hand_clearance_is_the_plants_own_distance_for_the_hand_side(plant, side_grasp):
    # At the side grasp the closest robot-environment pair is the palm and the can: the
    # arm-free clearance of the hand placed at that pose finds the same pair and distance.
    d, a, b = plant.closest_pair(q_arm=side_grasp)
    X_WH = plant.hand_pose(q_arm=side_grasp)
    c = plant.hand_clearance(X_WH=X_WH, q_hand=plant.default_hand_q)
    assert a.startswith("hand::") and b.startswith("can::")
    assert (c.hand_geometry, c.other_geometry) == (a, b)
    assert c.distance == pytest.approx(d, abs=1e-9)
    assert 0.1 < c.radius < 0.5  # the Inspire and the wrist adapter about H's origin
    # Without the target object the nearest thing is farther (the table).
    far = plant.hand_clearance(X_WH=X_WH, q_hand=plant.default_hand_q, exclude_target=True)
    assert far.distance > d and not far.other_geometry.startswith("can::")
    # Lowered 6 cm, the hand sinks into the table.
    low = RigidTransform(X_WH.rotation(), X_WH.translation() - [0.0, 0.0, 0.06])
    assert plant.hand_clearance(X_WH=low, q_hand=plant.default_hand_q).distance < 0.0


def test_a_pose_the_hand_itself_blocks_fails_after_one_seed_as_every_seed_would(
    plant, side_grasp, monkeypatch
):
    # The side grasp pose lowered 6 cm puts the hand into the table: no arm configuration
    # can clear that, so one seed is enough to say so...
    X_WH = plant.hand_pose(q_arm=side_grasp)
    low = RigidTransform(X_WH.rotation(), X_WH.translation() - [0.0, 0.0, 0.06])
    config = PlanningConfig(num_random_seeds=3, max_iterations=100)
    r = solve_arm_ik(plant=plant, X_WH=low, q_seed=side_grasp, config=config)
    assert not r.success and r.num_seeds_tried == 1
    assert "the hand itself" in r.message and "table::top" in r.message
    # ... and without the shortcut every seed fails, as it said.
    import omnidex_drake.planning.ik as ik

    monkeypatch.setattr(ik, "hand_blocked", lambda *args: "")
    r_all = solve_arm_ik(plant=plant, X_WH=low, q_seed=side_grasp, config=config)
    assert not r_all.success and r_all.num_seeds_tried == 1 + 3 + len(plant.arm_spec.configurations)
    # A pose the hand leaves clear is solved as before.
    r_free = solve_arm_ik(plant=plant, X_WH=X_WH, q_seed=side_grasp, config=config)
    assert r_free.success, r_free.message


def test_nan_inputs_raise_value_error(plant, side_grasp):
    X_nan = RigidTransform(np.array([np.nan, 0.0, 0.0]))
    with pytest.raises(ValueError, match="X_WH"):
        solve_arm_ik(plant=plant, X_WH=X_nan)
    X_WH = plant.hand_pose(q_arm=side_grasp)
    with pytest.raises(ValueError, match="q_seed"):
        solve_arm_ik(plant=plant, X_WH=X_WH, q_seed=np.full(7, np.nan))
    with pytest.raises(ValueError, match="q_hand"):
        solve_arm_ik(plant=plant, X_WH=X_WH, q_hand=np.full(12, np.nan))
    with pytest.raises(ValueError, match="q_hand"):
        solve_arm_ik(plant=plant, X_WH=X_WH, q_hand=np.zeros(3))
    broken = plant.default_hand_q
    broken[plant.hand_joint_names.index("index_intermediate_joint")] += 0.3
    with pytest.raises(ValueError, match="coupler"):
        solve_arm_ik(plant=plant, X_WH=X_WH, q_hand=broken)
    with pytest.raises(ValueError, match="q_current"):
        plan_grasp_motion(plant=plant, q_current=[np.nan] * 7, X_WH_grasp=X_WH)
    with pytest.raises(ValueError, match="X_WH_grasp"):
        plan_grasp_motion(plant=plant, q_current=side_grasp, X_WH_grasp=X_nan)


# ---- timing ----------------------------------------------------------------------------------
def test_trapezoid_is_time_optimal_and_within_limits(plant):
    q0, q1 = np.zeros(7), np.array([1.0, -2.0, 0.1, 0.0, 3.0, 0.0, 0.02])
    v, a = plant.velocity_limits, plant.acceleration_limits
    trajectory = trapezoid_trajectory(
        q_start=q0, q_end=q1, velocity_limits=v, acceleration_limits=a
    )
    np.testing.assert_allclose(trajectory.value(0.0).ravel(), q0)
    np.testing.assert_allclose(trajectory.value(trajectory.end_time()).ravel(), q1)
    _assert_within_limits(trajectory, plant)
    # Along the line q0 + s (q1 - q0): joint_5 (3 rad at 0.8727 rad/s) sets the peak ds/dt,
    # joint_2 (2 rad at 1 rad/s²) the d²s/dt²; a trapezoid of s takes T = 1/ṡ + ṡ/s̈.
    s_dot, s_ddot = v[4] / 3.0, a[1] / 2.0
    assert trajectory.end_time() == pytest.approx(1 / s_dot + s_dot / s_ddot)
    # A short move never reaches the peak speed: T = 2 sqrt(d / a).
    short = trapezoid_trajectory(
        q_start=q0, q_end=np.full(7, 0.1), velocity_limits=v, acceleration_limits=a
    )
    assert short.end_time() == pytest.approx(2 * np.sqrt(0.1 / 1.0))
    _assert_within_limits(short, plant)


def test_spline_passes_the_waypoints_within_limits(plant):
    rng = np.random.default_rng(0)
    waypoints = np.linspace(0.0, 0.5, 9)[:, None] + rng.normal(0.0, 0.01, (9, 7)).cumsum(axis=0)
    trajectory = spline_trajectory(
        waypoints=waypoints,
        velocity_limits=plant.velocity_limits,
        acceleration_limits=plant.acceleration_limits,
    )
    for t, q in zip(trajectory.get_segment_times(), waypoints, strict=True):
        np.testing.assert_allclose(trajectory.value(t).ravel(), q, atol=1e-12)
    _assert_within_limits(trajectory, plant)
    vel, acc = _rates(trajectory, n=2000)  # one joint's limit is reached: the scaling is tight
    ratio = max(np.max(vel / plant.velocity_limits), np.max(acc / plant.acceleration_limits))
    assert ratio > 0.99


# ---- the grasp motion ------------------------------------------------------------------------
def test_default_scenario_grasp_plan(plant, motion, side_grasp):
    q_home = np.array(plant.arm_spec.configuration("home"))
    assert [s.name for s in motion.segments] == list(SEGMENTS)
    for segment in motion.segments:
        _assert_within_limits(segment.trajectory, plant)
        trajectory = segment.trajectory
        np.testing.assert_allclose(trajectory.value(0.0).ravel(), segment.waypoints[0], atol=1e-12)
        np.testing.assert_allclose(
            trajectory.value(trajectory.end_time()).ravel(), segment.waypoints[-1], atol=1e-12
        )
        assert np.all(segment.waypoints >= plant.arm_lower - 1e-6)
        assert np.all(segment.waypoints <= plant.arm_upper + 1e-6)
    # The segments chain: home → pre-grasp → grasp → lifted.
    np.testing.assert_allclose(motion.approach.waypoints[0], q_home)
    np.testing.assert_allclose(motion.approach.waypoints[-1], motion.advance.waypoints[0])
    np.testing.assert_allclose(motion.advance.waypoints[-1], motion.lift.waypoints[0])
    tol = PlanningConfig().position_tolerance + 1e-6
    X_pre = plant.hand_pose(q_arm=motion.approach.waypoints[-1])
    X_grasp = plant.hand_pose(q_arm=motion.advance.waypoints[-1])
    X_lift = plant.hand_pose(q_arm=motion.lift.waypoints[-1])
    assert np.linalg.norm(X_grasp.translation() - motion.X_WH_grasp.translation()) < tol
    # The pre-grasp is 10 cm behind the grasp, opposite the palm normal (the palm faces +y
    # of W in the side grasp, so the pre-grasp is at -y).
    n_W = motion.X_WH_grasp.rotation().multiply(np.array(plant.hand_spec.palm_normal_H))
    np.testing.assert_allclose(n_W, [0.0, 1.0, 0.0], atol=1e-3)
    offset = X_pre.translation() - X_grasp.translation()
    np.testing.assert_allclose(offset, -0.10 * n_W, atol=2 * tol)
    # The lift ends 10 cm higher, straight up, orientation kept.
    np.testing.assert_allclose(
        X_lift.translation() - X_grasp.translation(), [0, 0, 0.1], atol=2 * tol
    )
    assert _rotation_error(X_lift, X_grasp) < 2e-3
    assert motion.approach.duration > 0 and motion.duration == pytest.approx(
        sum(motion.durations.values())
    )
    # The pre-grasp keeps the configured distance from the can.
    assert plant.min_distance(q_arm=motion.approach.waypoints[-1]) >= 0.005 - 1e-4


@pytest.mark.parametrize("name", ["advance", "lift"])
def test_cartesian_segments_stay_on_the_line(plant, motion, name):
    segment = motion.segment(name)
    X_start, X_end = segment.X_WH_waypoints[0], segment.X_WH_waypoints[-1]
    p0, p1 = X_start.translation(), X_end.translation()
    direction = (p1 - p0) / np.linalg.norm(p1 - p0)
    assert np.linalg.norm(p1 - p0) == pytest.approx(0.10)
    trajectory = segment.trajectory
    for t in np.linspace(0.0, trajectory.end_time(), 60):  # between waypoints too
        X = plant.hand_pose(q_arm=trajectory.value(t).ravel())
        r = X.translation() - p0
        off_line = np.linalg.norm(r - np.dot(r, direction) * direction)
        assert off_line < 2e-3, (t, off_line)
        assert -2e-3 < np.dot(r, direction) < 0.10 + 2e-3
        assert _rotation_error(X, X_start) < 5e-3
    for q, X_WH in zip(segment.waypoints, segment.X_WH_waypoints, strict=True):
        X = plant.hand_pose(q_arm=q)
        assert np.linalg.norm(X.translation() - X_WH.translation()) < 2e-3
        assert _rotation_error(X, X_WH) < 1e-3


def test_motion_evaluates_whole_and_by_segment(motion):
    starts = motion.start_times
    assert starts["approach"] == 0.0
    assert starts["lift"] == pytest.approx(motion.approach.duration + motion.advance.duration)
    t = starts["advance"] + 0.3
    np.testing.assert_allclose(motion.value(t), motion.value(0.3, segment="advance"))
    np.testing.assert_allclose(motion.value(-1.0), motion.approach.waypoints[0])
    np.testing.assert_allclose(motion.value(1e3), motion.lift.waypoints[-1], atol=1e-12)
    whole = motion.trajectory()
    assert whole.end_time() == pytest.approx(motion.duration)
    for time in np.linspace(0.0, motion.duration, 17):
        np.testing.assert_allclose(whole.value(time).ravel(), motion.value(time), atol=1e-9)
    with pytest.raises(ValueError, match="segment"):
        motion.segment("squeeze")


def test_approach_path_is_checked_for_collisions(plant, side_grasp):
    # Asking the joint-space path to stay 0.5 m from everything fails at its first sample.
    config = PlanningConfig(path_min_distance=0.5)
    with pytest.raises(PlanningError, match="approach: the straight joint-space move"):
        plan_grasp_motion(
            plant=plant,
            q_current=plant.arm_spec.configuration("home"),
            X_WH_grasp=plant.hand_pose(q_arm=side_grasp),
            config=config,
        )


def test_unreachable_grasp_raises_planning_error(plant, side_grasp):
    X_far = RigidTransform([3.0, 0.0, 0.3])
    with pytest.raises(PlanningError, match="approach: pre-grasp pose") as error:
        plan_grasp_motion(plant=plant, q_current=side_grasp, X_WH_grasp=X_far)
    assert isinstance(error.value, ValueError) and error.value.segment == "approach"


def test_lift_into_the_unreachable_raises_planning_error(plant, side_grasp):
    # A 1.5 m lift leaves the arm's reach part way up: the lift segment fails, no plan.
    config = PlanningConfig(lift_height=1.5, num_random_seeds=0, use_named_seeds=False)
    with pytest.raises(PlanningError, match="lift: waypoint") as error:
        plan_grasp_motion(
            plant=plant,
            q_current=side_grasp,
            X_WH_grasp=plant.hand_pose(q_arm=side_grasp),
            config=config,
        )
    assert error.value.segment == "lift"


# ---- config ----------------------------------------------------------------------------------
def test_a_grasp_the_hand_itself_blocks_fails_before_any_ik(plant, side_grasp, monkeypatch):
    # The side grasp lowered 6 cm: the hand would be in the table, whatever the arm does, so
    # the plan fails without solving a single IK and names the pose and the pair.
    import omnidex_drake.planning.motion as motion_module

    def no_ik(**kwargs):
        raise AssertionError("an IK was solved for a pose the hand itself blocks")

    monkeypatch.setattr(motion_module, "solve_arm_ik", no_ik)
    X_WH = plant.hand_pose(q_arm=side_grasp)
    low = RigidTransform(X_WH.rotation(), X_WH.translation() - [0.0, 0.0, 0.06])
    with pytest.raises(PlanningError) as e:
        plan_grasp_motion(plant=plant, q_current=side_grasp, X_WH_grasp=low)
    assert e.value.segment in ("approach", "advance")
    assert "no arm configuration puts the hand at" in str(e.value)
    assert "the hand itself" in str(e.value) and "table::top" in str(e.value)


def test_config_round_trips_yaml():
    config = PlanningConfig(min_distance=0.01, pre_grasp_distance=0.12, num_random_seeds=3)
    text = yaml_dump_typed(config)
    assert yaml_load_typed(schema=PlanningConfig, data=text) == config
    assert yaml_load_typed(schema=PlanningConfig, data=yaml_dump_typed(PlanningConfig())) == (
        PlanningConfig()
    )
    assert yaml_load_typed(schema=PlanningConfig, data="{}") == PlanningConfig()


def test_config_validation_names_the_field(plant, side_grasp):
    with pytest.raises(ValueError, match="velocity_scale"):
        PlanningConfig(velocity_scale=1.5).validate()
    with pytest.raises(ValueError, match="num_advance_waypoints"):
        solve_arm_ik(
            plant=plant,
            X_WH=plant.hand_pose(q_arm=side_grasp),
            config=PlanningConfig(num_advance_waypoints=1),
        )


def test_pre_grasp_never_backs_off_downward():
    # the palm normal tilted 30° upward: backing off opposite it would descend toward the table
    up = np.radians(30.0)
    R_WH = RotationMatrix(
        np.column_stack(
            [[np.cos(up), 0.0, np.sin(up)], [0.0, 1.0, 0.0], [-np.sin(up), 0.0, np.cos(up)]]
        )
    )
    X_WH = RigidTransform(R_WH, [0.5, 0.0, 0.1])
    X_pre = pre_grasp_pose(X_WH_grasp=X_WH, palm_normal_H=[1.0, 0.0, 0.0], distance=0.1)
    assert X_pre.translation() == pytest.approx([0.4, 0.0, 0.1])  # levelled, full distance
    # tilted downward: the back-off rises and is kept as it is
    X_WH = RigidTransform(R_WH.transpose(), [0.5, 0.0, 0.1])
    X_pre = pre_grasp_pose(X_WH_grasp=X_WH, palm_normal_H=[1.0, 0.0, 0.0], distance=0.1)
    assert X_pre.translation() == pytest.approx(
        [0.5 - 0.1 * np.cos(up), 0.0, 0.1 + 0.1 * np.sin(up)]
    )


def test_a_backed_off_pre_grasp_shapes_the_hand_over_the_advance_end(plant, side_grasp):
    """With a preshape distance the hand moves q_hand → q_hand_grasp over the advance's last
    stretch, in proportion to the way covered; the pre-grasp stays 10 cm back (the stretch
    is shorter) and every waypoint is planned and checked with its share of the hand."""
    from omnidex_drake.evaluation.station_grasp import station_grasp

    g = station_grasp(Scenario())  # q_pre open, q_squeeze closed: shape to halfway
    halfway = 0.5 * (np.array(g.q_pre) + np.array(g.q_squeeze))
    motion = plan_grasp_motion(
        plant=plant,
        q_current=plant.arm_spec.configuration("home"),
        X_WH_grasp=plant.hand_pose(q_arm=side_grasp),
        q_hand=np.array(g.q_pre),
        hand_joint_names=g.joint_names,
        q_hand_grasp=halfway,
        preshape_distance=0.04,
    )
    q_closed = plant.hand_q(halfway, joint_names=g.joint_names)
    share = motion.advance_hand_fraction
    assert len(share) == len(motion.advance.waypoints)
    to_go = [
        np.linalg.norm(X.translation() - motion.X_WH_grasp.translation())
        for X in motion.advance.X_WH_waypoints
    ]
    np.testing.assert_allclose(share, np.clip(1.0 - np.array(to_go) / 0.04, 0.0, 1.0))
    assert share[0] == 0.0 and share[-1] == 1.0 and np.all(np.diff(share) >= 0)
    assert to_go[0] == pytest.approx(0.10, abs=1e-9)  # max(pre_grasp_distance, preshape)
    np.testing.assert_allclose(motion.q_hand_grasp, q_closed)
    # without one, the hand holds q_hand all the way
    plain = plan_grasp_motion(
        plant=plant,
        q_current=plant.arm_spec.configuration("home"),
        X_WH_grasp=plant.hand_pose(q_arm=side_grasp),
    )
    assert np.all(plain.advance_hand_fraction == 0.0)
    with pytest.raises(ValueError, match="preshape_distance"):
        plan_grasp_motion(
            plant=plant,
            q_current=side_grasp,
            X_WH_grasp=plant.hand_pose(q_arm=side_grasp),
            preshape_distance=-0.01,
        )


def _turned_about_the_grasp(plant, side_grasp, yaw_deg: float) -> RigidTransform:
    """The side grasp's hand pose turned by ``yaw_deg`` about the vertical through a point 6 cm
    out along the palm normal (inside the can): the same grasp from another side."""
    X = plant.hand_pose(q_arm=side_grasp)
    c = X.translation() + X.rotation().matrix() @ np.asarray(plant.hand_spec.palm_normal_H) * 0.06
    R = RotationMatrix.MakeZRotation(np.radians(yaw_deg))
    return RigidTransform(R @ X.rotation(), c + R.matrix() @ (X.translation() - c))


def test_a_blocked_straight_approach_goes_by_a_via_pose_above_the_pre_grasp(plant, side_grasp):
    # Turned 90° clockwise, the straight joint-space move from home sweeps the ring finger
    # through the table top (at 71 % of the way); the plan goes by a via pose above instead.
    X_grasp = _turned_about_the_grasp(plant, side_grasp, -90.0)
    home = plant.arm_spec.configuration("home")
    with pytest.raises(PlanningError, match="approach: the straight joint-space move"):
        plan_grasp_motion(
            plant=plant,
            q_current=home,
            X_WH_grasp=X_grasp,
            config=PlanningConfig(approach_via_heights=[]),
        )
    motion = plan_grasp_motion(plant=plant, q_current=home, X_WH_grasp=X_grasp)
    approach = motion.approach
    assert len(approach.waypoints) == 3
    X_via, X_pre = approach.X_WH_waypoints[1], approach.X_WH_waypoints[2]
    assert X_via.translation()[2] - X_pre.translation()[2] == pytest.approx(0.15)
    # the via waypoint's IK reaches its pose, and the arm stops there
    reached = plant.hand_pose(q_arm=approach.waypoints[1], q_hand=motion.q_hand)
    assert np.linalg.norm(reached.translation() - X_via.translation()) < 1e-3
    t_via = trapezoid_trajectory(
        q_start=approach.waypoints[0],
        q_end=approach.waypoints[1],
        velocity_limits=plant.velocity_limits,
        acceleration_limits=plant.acceleration_limits,
    ).end_time()
    assert 0.0 < t_via < approach.duration
    np.testing.assert_allclose(approach.trajectory.value(t_via).ravel(), approach.waypoints[1])
    np.testing.assert_allclose(approach.trajectory.EvalDerivative(t_via, 1).ravel(), 0, atol=1e-9)
    _assert_within_limits(approach.trajectory, plant)
    # both legs stay clear of the table and the can at every sample
    for s in np.linspace(0.0, 1.0, 60):
        q = approach.trajectory.value(s * approach.duration).ravel()
        assert plant.closest_pair(q_arm=q, q_hand=motion.q_hand)[0] >= 0.0


def test_the_advance_keeps_solutions_within_the_solvers_orientation_slop(plant, side_grasp):
    # Turned 45° counter-clockwise, SNOPT solves the advance's second waypoint from the first
    # with the orientation 0.51 mrad off (its constraint bounds cos θ at 0.5 mrad, up to 1e-6).
    # Rejecting that sent the next seed to another IK branch (joint_2 jumping 3.5 rad, and no
    # plan); the check now allows the solver's slop, and the advance stays on one branch.
    motion = plan_grasp_motion(
        plant=plant,
        q_current=plant.arm_spec.configuration("home"),
        X_WH_grasp=_turned_about_the_grasp(plant, side_grasp, -45.0),
    )
    steps = np.abs(np.diff(motion.advance.waypoints, axis=0))
    assert steps.max() <= PlanningConfig().max_waypoint_joint_step
    for X_WH, q in zip(motion.advance.X_WH_waypoints, motion.advance.waypoints, strict=True):
        X = plant.hand_pose(q_arm=q, q_hand=motion.q_hand)
        angle = X_WH.rotation().InvertAndCompose(X.rotation()).ToAngleAxis().angle()
        assert angle < 1.6e-3
