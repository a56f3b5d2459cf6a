"""Trajectory retargeting: exact limits and couplers on every frame, tracking, smoothing."""

import numpy as np
import pytest

from omnidex_drake.hands import available_hands
from omnidex_drake.human import FingerAngles, keypoints_from_angles
from omnidex_drake.retarget.trajectory import TrajectoryConfig, TrajectoryRetargeter


def closing_sequence(frames=40, rng=None):
    """A human hand closing from flat to a fist and back, optionally with keypoint noise."""
    seq = []
    for t in range(frames):
        c = 0.5 - 0.5 * np.cos(2 * np.pi * t / frames)
        angles = {
            f: FingerAngles(flexion=(0.9 * c, 1.1 * c, 0.6 * c))
            for f in ("index", "middle", "ring", "pinky")
        }
        angles["thumb"] = FingerAngles(flexion=(0.4 * c, 0.5 * c, 0.4 * c))
        hand = keypoints_from_angles(angles)
        if rng is not None:
            hand = type(hand)(keypoints=hand.keypoints + rng.normal(0, 0.002, (21, 3)))
        seq.append(hand)
    return seq


@pytest.fixture(scope="module", params=available_hands())
def trajectory_result(request):
    rt = TrajectoryRetargeter(hand=request.param)
    return rt, rt.retarget(closing_sequence())


def test_every_frame_respects_limits_and_couplers_exactly(trajectory_result):
    rt, frames = trajectory_result
    plant, hand = rt._plant, rt._hand
    lo, hi = rt.bounds
    for r in frames:
        assert np.all(lo <= r.q_actuated) and np.all(r.q_actuated <= hi)
        q = rt.joint_positions(r.q_actuated)
        for j in plant.GetJointIndices(hand):
            joint = plant.get_joint(j)
            if joint.num_positions() == 1:
                v = q[joint.position_start()]
                assert (
                    joint.position_lower_limits()[0] - 1e-12
                    <= v
                    <= joint.position_upper_limits()[0] + 1e-12
                )
        for c in rt.spec.couplers:
            qf = q[plant.GetJointByName(c.follower, hand).position_start()]
            ql = q[plant.GetJointByName(c.leader, hand).position_start()]
            assert qf == pytest.approx(c.ratio * ql + c.offset, abs=1e-12)


def test_the_robot_follows_the_human_hand(trajectory_result):
    rt, frames = trajectory_result
    errors = [np.mean(list(r.fingertip_error_m.values())) for r in frames]
    assert np.mean(errors) < 0.015  # measured 9-11 mm (finger proportions differ)
    # half-way (the fist) the flexion actuators are more closed than at the start (flat)
    sign = np.array([a.closing_sign for a in rt.spec.actuators])
    flex = np.array(
        [a.human_flexion in {"index_mcp", "middle_mcp", "ring_mcp"} for a in rt.spec.actuators]
    )
    closing = sign * (frames[len(frames) // 2].q_actuated - frames[0].q_actuated)
    assert np.all(closing[flex] > 0.2)


def test_smoothing_reduces_frame_to_frame_jumps():
    seq = closing_sequence(rng=np.random.default_rng(0))
    jumps = []
    for smoothing in (0.0, 3e-3):
        rt = TrajectoryRetargeter(hand="inspire", config=TrajectoryConfig(smoothing=smoothing))
        q = np.array([r.q_actuated for r in rt.retarget(seq)])
        jumps.append(np.abs(np.diff(q, axis=0)).mean())
    assert jumps[1] < jumps[0]


def test_bad_configuration_is_refused():
    with pytest.raises(ValueError, match="scale must be positive"):
        TrajectoryRetargeter(hand="inspire", config=TrajectoryConfig(scale=0.0))
    with pytest.raises(ValueError, match="max_iterations"):
        TrajectoryRetargeter(hand="inspire", config=TrajectoryConfig(max_iterations=0))


@pytest.mark.parametrize("hand", available_hands())
def test_kinematics_match_the_plant_and_finite_differences(hand):
    """The stacked per-body kinematics keep each correspondence on its own row."""
    rt = TrajectoryRetargeter(hand=hand)
    lo, hi = rt.bounds
    u = lo + 0.4 * (hi - lo)
    points, J = rt._fk(u)
    plant, ctx = rt._plant, rt._context
    plant.SetPositions(ctx, rt.joint_positions(u))
    for n, frame in enumerate(rt._frames):
        p = plant.CalcPointsPositions(ctx, frame, np.zeros(3), plant.world_frame()).ravel()
        assert points[n] == pytest.approx(p, abs=1e-12), frame.name()
    h = 1e-6
    for i in range(len(u)):
        du = np.zeros(len(u))
        du[i] = h
        fd = (rt._fk(u + du)[0] - rt._fk(u - du)[0]).reshape(-1) / (2 * h)
        assert J[:, i] == pytest.approx(fd, abs=1e-6)


def test_reported_errors_are_the_true_errors(trajectory_result):
    """The error of each frame is measured at its final joints (no stale prediction)."""
    rt, frames = trajectory_result
    seq = closing_sequence()
    for human, r in list(zip(seq, frames, strict=True))[::7]:
        points, _ = rt._fk(r.q_actuated)
        t = rt.targets_H(human)
        for finger, row in rt._tip_rows.items():
            true = np.linalg.norm(points[row] - t[row])
            assert r.fingertip_error_m[finger] == pytest.approx(true, abs=2e-6)
