"""The offline human-grasp source: grasps of the named part, the reach from the robot, the
handover's free part, the demo carried over, the hallucinated object pose."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw

from omnidex_drake.generation.grasp_proposer import HumanGraspProposer
from omnidex_drake.generation.human_grasp_source import (
    GraspSourceError,
    HallucinationConfig,
    OfflineHumanGraspSource,
    SourceConfig,
)
from omnidex_drake.human import HumanHand
from omnidex_drake.objects.geometry import ObjectGeometry

# The camera frame is the world here; the object stands 55 cm in front of the robot base.
X_WC = RigidTransform()
X_CO = RigidTransform(RollPitchYaw(0.0, 0.0, np.radians(20.0)), [0.55, 0.0, 0.0])
P_WR = [0.0, 0.0, 0.0]


def _palm_centre(hand: HumanHand) -> np.ndarray:
    return hand.keypoints[[0, 5, 9, 13, 17]].mean(axis=0)


@pytest.mark.parametrize(
    "name, part", [("bottle", "body"), ("cracker_box", "box"), ("mug", "body"), ("can", None)]
)
def test_palm_faces_the_named_part_and_the_fingertips_touch_it(name, part):
    geometry = ObjectGeometry(object_name=name)
    source = OfflineHumanGraspSource(geometry=geometry)
    c = next(iter(source.candidates(X_CO=X_CO, X_WC=X_WC, p_WR=P_WR, part=part)))
    hand_O = c.proposal.hand
    assert hand_O.frame == "object"
    # the palm's normal (+z of the wrist frame M) from the palm's centre meets the part
    n_O = hand_O.X_FM.rotation().col(2)
    hit = geometry.ray_hit(_palm_centre(hand_O), n_O, part=part, max_length=0.15)
    assert hit is not None
    # at least four fingertips' skin (8 mm around the keypoint) within 1 cm of the part
    gaps = geometry.signed_distances(hand_O.tips(), part=part) - 0.008
    assert np.sum(np.abs(gaps) < 0.01) >= 4, gaps
    # the reach comes from the robot's side, from above
    d_W = (X_WC @ X_CO).rotation().multiply(c.approach_O)
    assert d_W[0] > 0.3 and d_W[2] < -0.3
    # the generated image holds the same hand, in the camera frame, over the object
    assert c.hand_Cg.frame == "generated_camera"
    np.testing.assert_allclose(
        c.X_CgO.multiply(hand_O.keypoints.T).T, c.hand_Cg.keypoints, atol=1e-12
    )


def test_handover_keeps_the_fingers_off_the_receivers_part():
    geometry = ObjectGeometry(object_name="mug")
    source = OfflineHumanGraspSource(geometry=geometry)
    # the handle toward the camera's right, away from the reach
    X = RigidTransform(RollPitchYaw(0.0, 0.0, np.radians(90.0)), [0.55, 0.0, 0.0])
    c = next(iter(source.candidates(X_CO=X, X_WC=X_WC, p_WR=P_WR, part="body", free_part="handle")))
    d = geometry.signed_distances(c.proposal.hand.keypoints, part="handle")
    assert d.min() >= SourceConfig().free_clearance_m


def test_a_target_point_steers_the_palm_there():
    geometry = ObjectGeometry(object_name="cracker_box")
    source = OfflineHumanGraspSource(geometry=geometry)
    lo, hi = geometry.bounding_box()
    # a point on the box's face toward the robot (−x of O at 20° yaw faces it), low down
    target = geometry.nearest(np.array([lo[0] - 0.05, 0.03, lo[2] + 0.4 * (hi[2] - lo[2])]))[1]
    c = next(iter(source.candidates(X_CO=X_CO, X_WC=X_WC, p_WR=P_WR, target_O=target)))
    assert np.linalg.norm(c.proposal.contact_point_O - target) < 0.03


def test_the_demo_hand_is_carried_over_in_the_object_frame():
    geometry = ObjectGeometry(object_name="can")
    source = OfflineHumanGraspSource(geometry=geometry)
    demo = next(iter(source.candidates(X_CO=X_CO, X_WC=X_WC, p_WR=P_WR))).proposal.hand
    X_CO2 = RigidTransform(RollPitchYaw(0.0, 0.0, 1.0), [0.5, 0.1, 0.0])
    only = OfflineHumanGraspSource(geometry=geometry, config=SourceConfig(demo_variants_deg=[]))
    (c,) = list(only.candidates(X_CO=X_CO2, X_WC=X_WC, p_WR=P_WR, demo_hand_O=demo))
    assert c.description == "demo" and c.proposal is None and c.preferred
    np.testing.assert_allclose(c.approach_O, demo.X_FM.rotation().col(2))  # the palm's normal
    first = next(iter(source.candidates(X_CO=X_CO2, X_WC=X_WC, p_WR=P_WR, demo_hand_O=demo)))
    np.testing.assert_allclose(first.hand_Cg.keypoints, c.hand_Cg.keypoints)
    np.testing.assert_allclose(X_CO2.inverse().multiply(c.hand_Cg.keypoints.T).T, demo.keypoints)
    with pytest.raises(GraspSourceError, match="object frame"):
        next(
            iter(
                source.candidates(
                    X_CO=X_CO, X_WC=X_WC, p_WR=P_WR, demo_hand_O=demo.transformed(X_CO, "camera")
                )
            )
        )


@pytest.mark.parametrize(
    "trial_name, part", [("bottle_body_demo", "body"), ("mug_handle_demo", "handle")]
)
def test_after_the_demo_its_grasp_comes_from_nearby_approaches_on_the_part_it_holds(
    trial_name, part, tmp_path
):
    # the one-shot trials' own demos (evaluation/six_tasks.py)
    from omnidex_drake.evaluation.six_tasks import SUITE, EvalConfig, TrialRun, trial_job_config
    from omnidex_drake.human import load_hands

    (trial,) = [t for t in SUITE["one_shot"] if t.name == trial_name]
    run = TrialRun(id="demo", hand="inspire", variant="full", trial=trial, repeat=0, seed=0)
    (demo,) = load_hands(trial_job_config(run=run, config=EvalConfig(), prompt_dir=tmp_path).demo)
    geometry = ObjectGeometry(object_name=trial.object)
    turns = [[0.0, -25.0], [15.0, 0.0]]
    source = OfflineHumanGraspSource(
        geometry=geometry, config=SourceConfig(demo_variants_deg=turns)
    )
    X_WO = RigidTransform([0.55, 0.0, 0.0])  # upright, O's axes the world's
    given, *variants = list(source.candidates(X_CO=X_WO, X_WC=X_WC, p_WR=P_WR, demo_hand_O=demo))
    assert given.description == "demo" and given.preferred
    assert variants and not any(v.preferred for v in variants)
    d = given.approach_O
    tilt0 = np.arcsin(-d[2])
    for v in variants:
        (dtilt, dyaw), *_ = [
            t for t in turns if v.description == f"demo, tilt {t[0]:+g}°, yaw {t[1]:+g}°"
        ]
        t = tilt0 + np.radians(dtilt)
        expected = np.cos(tilt0) * np.cos(t) * np.cos(np.radians(dyaw)) + np.sin(tilt0) * np.sin(t)
        assert float(v.approach_O @ d) == pytest.approx(expected, abs=1e-6)
        # the same part held: most fingertips on its surface (finger radius ~8 mm)
        gaps = geometry.signed_distances(v.proposal.hand.keypoints[[4, 8, 12, 16, 20]], part=part)
        assert np.sum(gaps < 0.016) >= 3, (v.description, gaps)
        np.testing.assert_allclose(
            X_WO.inverse().multiply(v.hand_Cg.keypoints.T).T, v.proposal.hand.keypoints
        )


def test_a_demo_from_straight_above_is_turned_about_the_vertical_and_never_repeated():
    geometry = ObjectGeometry(object_name="can")
    proposer = HumanGraspProposer(geometry=geometry)
    demo = proposer.propose(approach_O=[0.0, 0.0, -1.0], up_O=[1.0, 0.0, 0.0]).hand
    source = OfflineHumanGraspSource(geometry=geometry)
    X_WO = RigidTransform([0.55, 0.0, 0.0])
    given, *variants = list(source.candidates(X_CO=X_WO, X_WC=X_WC, p_WR=P_WR, demo_hand_O=demo))
    # the tilts past 90° clamp to the demo's own approach: those variants are left out
    assert not any("tilt +15°" in v.description for v in variants)
    yawed = [v for v in variants if v.description.startswith("demo, tilt +0°")]
    assert len(yawed) == 4 and all(v.approach_O[2] == pytest.approx(-1.0) for v in yawed)
    hands = [given.hand_Cg.keypoints] + [v.hand_Cg.keypoints for v in variants]
    for i in range(len(hands)):  # every grasp a different one
        for j in range(i):
            assert np.abs(hands[i] - hands[j]).max() > 0.005, (i, j)


def test_hallucination_moves_the_object_within_its_bounds_and_the_hand_with_it():
    h = HallucinationConfig(enabled=True, max_shift_m=0.03, max_yaw_deg=20.0, seed=3)
    source = OfflineHumanGraspSource(
        geometry=ObjectGeometry(object_name="can"), config=SourceConfig(hallucination=h)
    )
    c = next(iter(source.candidates(X_CO=X_CO, X_WC=X_WC, p_WR=P_WR)))
    X_OOg = X_CO.inverse() @ c.X_CgO
    shift, yaw = X_OOg.translation(), RollPitchYaw(X_OOg.rotation()).vector()
    assert 0.0 < np.abs(shift[:2]).max() <= 0.03 and shift[2] == 0.0
    assert 0.0 < abs(np.degrees(yaw[2])) <= 20.0 and np.allclose(yaw[:2], 0.0)
    hand_in_Og = c.X_CgO.inverse().multiply(c.hand_Cg.keypoints.T).T
    np.testing.assert_allclose(hand_in_Og, c.proposal.hand.keypoints, atol=1e-12)


def test_unknown_parts_are_named():
    source = OfflineHumanGraspSource(geometry=ObjectGeometry(object_name="can"))
    with pytest.raises(GraspSourceError, match="no part 'handle'.*body"):
        next(iter(source.candidates(X_CO=X_CO, X_WC=X_WC, p_WR=P_WR, part="handle")))
    with pytest.raises(GraspSourceError, match="both hold and leave free"):
        next(
            iter(source.candidates(X_CO=X_CO, X_WC=X_WC, p_WR=P_WR, part="body", free_part="body"))
        )


def test_a_part_on_top_is_approached_from_above_first():
    bottle = OfflineHumanGraspSource(geometry=ObjectGeometry(object_name="bottle"))

    def first(source, **kw):
        return next(iter(source.candidates(X_CO=X_CO, X_WC=X_WC, p_WR=P_WR, **kw))).description

    # the cap sits on top of the bottle: from above; the body is no higher than the bottle's
    # middle: the default order (45° first)
    assert first(bottle, part="cap").startswith("tilt 90°")
    assert first(bottle, part="body").startswith("tilt 45°")
    # a target point keeps the default order even on the cap's top (its approaches need
    # only come into the surface there)
    _, hi = bottle.geometry.bounding_box(part="cap")
    top = bottle.geometry.nearest(np.array([0.0, 0.0, hi[2] + 0.01]), part="cap")[1]
    assert first(bottle, part="cap", target_O=top).startswith("tilt 45°")
    # above_facing_min above 1 turns the rule off
    never = OfflineHumanGraspSource(
        geometry=bottle.geometry, config=SourceConfig(above_facing_min=1.5)
    )
    assert first(never, part="cap").startswith("tilt 45°")


def test_an_approach_through_a_handles_opening_heads_for_the_handle_itself():
    """The mug turned so that its handle faces sideways: the straight reach passes through the
    handle's opening (its bounding-box centre lies in it), so the palm heads for the grip
    bar instead of calling the approach blocked."""
    geometry = ObjectGeometry(object_name="mug")
    source = OfflineHumanGraspSource(geometry=geometry, hand_scale=0.9)
    X_CO_side = RigidTransform(RollPitchYaw(0.0, 0.0, np.radians(-90.0)), [0.58, 0.0, 0.0])
    target, _ = source._target(part="handle", target_O=None)
    d_O = X_CO_side.rotation().inverse().multiply([1.0, 0.0, 0.0])  # the straight reach
    assert source._misses(target=target, d_O=d_O, part="handle")  # through the opening
    aim = source._inner_aim(target=target, part="handle")
    assert geometry.signed_distances(aim[None, :], part="handle")[0] < 0.0  # in the grip bar
    assert not source._blocked(target=aim, d_O=d_O, part="handle")
    first = next(iter(source.candidates(X_CO=X_CO_side, X_WC=X_WC, p_WR=P_WR, part="handle")))
    assert first.description == "tilt 45°, yaw +0°"  # the straight reach, no longer blocked
    n_O = first.proposal.hand.X_FM.rotation().col(2)
    palm = _palm_centre(first.proposal.hand)
    assert geometry.ray_hit(palm, n_O, part="handle", max_length=0.15) is not None
