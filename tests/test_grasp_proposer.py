"""The offline human-grasp source: fingers closed onto the surface, thumb opposed, valid hands."""

import numpy as np
import pytest
from pydrake.math import RotationMatrix

from omnidex_drake.generation.grasp_proposer import (
    HumanGraspProposer,
    ProposerConfig,
    _sample_finger,
)
from omnidex_drake.human import FINGER_KEYPOINTS, TIP_KEYPOINTS
from omnidex_drake.objects.geometry import ObjectGeometry


@pytest.fixture(scope="module")
def bottle_grasp():
    geometry = ObjectGeometry(object_name="bottle")
    proposer = HumanGraspProposer(geometry=geometry)
    return geometry, proposer.propose(approach_O=(0.0, 1.0, 0.0), up_O=(0.0, 0.0, 1.0))


def test_every_finger_touches_and_nothing_is_deep_inside(bottle_grasp):
    geometry, p = bottle_grasp
    assert all(p.touching.values()), p.touching
    cfg = ProposerConfig()
    k = p.hand.keypoints
    skin = geometry.signed_distances(k[list(TIP_KEYPOINTS)]) - cfg.finger_radius
    assert np.all(np.abs(skin) < 0.012), skin  # fingertips on the surface
    # no keypoint from the MCPs on is more than a few mm inside the object's skin
    assert np.all(geometry.signed_distances(k[2:]) - cfg.finger_radius > -0.006)
    assert p.hand.frame == "object" and p.hand.handedness == "right"


def test_the_thumb_opposes_the_fingers(bottle_grasp):
    _, p = bottle_grasp
    k = p.hand.keypoints
    lo_hi = np.array([0.0, 0.0])  # the bottle's axis at the origin of O
    fingers = k[[8, 12, 16, 20], :2].mean(axis=0) - lo_hi
    thumb = k[4, :2] - lo_hi
    assert fingers @ thumb < 0  # on opposite sides of the bottle's axis


def test_the_hand_stays_off_the_table(bottle_grasp):
    _, p = bottle_grasp
    cfg = ProposerConfig()
    assert p.hand.keypoints[:, 2].min() - cfg.finger_radius >= cfg.support_clearance - 2e-3


def test_bad_directions_are_refused(bottle_grasp):
    geometry, _ = bottle_grasp
    proposer = HumanGraspProposer(geometry=geometry)
    with pytest.raises(ValueError, match="nonzero 3-vector"):
        proposer.propose(approach_O=(0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="parallel"):
        proposer.propose(approach_O=(0.0, 0.0, -1.0), up_O=(0.0, 0.0, 1.0))
    with pytest.raises(ValueError, match="misses"):
        proposer.propose(approach_O=(0.0, 1.0, 0.0), target_O=(0.5, 0.0, 0.05))


def test_thumb_poses_no_human_hand_takes_are_skipped():
    """Approaching the cracker box's wide face, some candidate thumb poses bend the thumb
    behind the palm (the keypoints' chirality check refuses them); they are not candidates,
    and the proposal is a valid right hand."""
    geometry = ObjectGeometry(object_name="cracker_box")
    p = HumanGraspProposer(geometry=geometry, config=ProposerConfig(hand_scale=0.84)).propose(
        approach_O=(0.0, 1.0, 0.0), up_O=(0.0, 0.0, 1.0)
    )
    assert p.hand.handedness == "right" and p.hand.keypoints.shape == (21, 3)


def test_offline_robot_grasp_names_the_stage_that_fails():
    from omnidex_drake.generation.offline_grasp import OfflineGraspError, offline_robot_grasp

    with pytest.raises(ValueError, match="height_fraction"):
        offline_robot_grasp(hand="inspire", object_name="can", height_fraction=1.5)
    with pytest.raises(OfflineGraspError, match="proposal: up_O is parallel"):
        offline_robot_grasp(
            hand="inspire", object_name="can", approach_O=(0, 0, -1), up_O=(0, 0, 1)
        )
    with pytest.raises(ValueError, match="unknown|no such|not found|catalogue"):
        offline_robot_grasp(hand="inspire", object_name="anvil")


def test_offline_robot_grasp_of_the_can_is_clear_with_its_poses():
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    g = offline_robot_grasp(hand="inspire", object_name="can")
    assert g.grasp.hand == "inspire" and g.grasp.object == "can"
    assert g.grasp.diagnostics["grasp"].min_distance_mm >= -0.5
    assert min(g.grasp.diagnostics["pre"].fingertip_surface_distance_mm.values()) >= 45.0
    assert all(g.proposal.touching.values())


def _thumb_cosine(geometry, p):
    """The cosine between the thumb tip's inward surface normal and the resultant of the
    touching fingertips' (−1: squarely against them)."""
    k = p.hand.keypoints
    push = np.zeros(3)
    for f, tip in (("index", 8), ("middle", 12), ("ring", 16), ("pinky", 20)):
        if p.touching[f]:
            push -= geometry.nearest(k[tip])[2]
    return float(-geometry.nearest(k[4])[2] @ push / np.linalg.norm(push))


@pytest.mark.parametrize(
    "name, approach, up",
    [
        ("can", (0.7, 0.0, -0.7), (0.0, 0.0, 1.0)),  # from above the side, 45°
        ("mug", (0.0, 0.7, -0.7), (0.0, 0.0, 1.0)),
        ("spray_bottle", (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
        ("cracker_box", (0.0, 0.0, -1.0), (1.0, 0.0, 0.0)),  # from straight above
    ],
)
def test_a_touching_thumb_pushes_against_the_fingers(name, approach, up):
    """Of the thumb poses that touch, the proposer takes one that pushes against the fingers'
    resultant (a thumb beside the fingers squeezes nothing); the config's bound holds."""
    geometry = ObjectGeometry(object_name=name)
    p = HumanGraspProposer(geometry=geometry).propose(approach_O=approach, up_O=up)
    if p.touching["thumb"]:
        assert _thumb_cosine(geometry, p) < ProposerConfig().max_thumb_cosine
    # a bound no touching thumb meets leaves the thumb off the surface, the fingers as before
    strict = HumanGraspProposer(geometry=geometry, config=ProposerConfig(max_thumb_cosine=-1.0))
    q = strict.propose(approach_O=approach, up_O=up)
    assert not q.touching["thumb"]
    assert sum(q.touching.values()) >= 2


def test_a_fingertip_grasp_takes_a_cap_the_palm_cannot_wrap():
    """The bottle's cap from 45°: the power grasp leaves fingers off it; the fingertip grasp
    (the default: palm 2 cm off) puts more of them on it, farther back. Where the power grasp
    touches with every finger (the can), nothing changes."""
    bottle = ObjectGeometry(object_name="bottle")
    reach = dict(approach_O=(0.0, 0.7071, -0.7071), up_O=(0.0, 0.0, 1.0), part="cap")
    power = HumanGraspProposer(geometry=bottle, config=ProposerConfig(fingertip_gap=0.0)).propose(
        **reach
    )
    tips = HumanGraspProposer(geometry=bottle).propose(**reach)  # the default: 2 cm
    assert not all(power.touching.values())
    assert sum(tips.touching.values()) > sum(power.touching.values())
    wrist = [bottle.signed_distances(p.hand.keypoints[[0]])[0] for p in (power, tips)]
    assert wrist[1] > wrist[0] + 0.005  # the palm held back
    can = ObjectGeometry(object_name="can")
    side = dict(approach_O=(0.0, 1.0, 0.0), up_O=(0.0, 0.0, 1.0))
    plain = HumanGraspProposer(geometry=can, config=ProposerConfig(fingertip_gap=0.0)).propose(
        **side
    )
    assert all(plain.touching.values())
    same = HumanGraspProposer(geometry=can).propose(**side)
    np.testing.assert_array_equal(same.hand.keypoints, plain.hand.keypoints)
    with pytest.raises(ValueError, match="fingertip_gap must be >= 0"):
        HumanGraspProposer(geometry=can, config=ProposerConfig(fingertip_gap=-0.01)).propose(**side)


def test_fingers_close_onto_the_whole_object_and_touch_only_on_the_named_part():
    """A mug's handle from 45° above the handle's outer side, turned 50°: every finger stops
    on whatever part it meets first (none passes through the body to reach the handle, as
    a thumb 31 mm inside the body once did), and a finger counts as touching only on the
    handle."""
    mug = ObjectGeometry(object_name="mug")
    cfg = ProposerConfig(hand_scale=0.9)
    t, y = np.radians(45.0), np.radians(50.0)
    d_W = np.array([np.cos(t) * np.cos(y), np.cos(t) * np.sin(y), -np.sin(t)])
    R_OW = RotationMatrix.MakeZRotation(np.radians(90.0))  # the mug turned −90° in W
    p = HumanGraspProposer(geometry=mug, config=cfg).propose(
        approach_O=R_OW.multiply(d_W), up_O=(0.0, 0.0, 1.0), part="handle"
    )
    k = p.hand.keypoints
    for finger, chain in FINGER_KEYPOINTS.items():
        skin = mug.signed_distances(_sample_finger(k[list(chain)[1:]])) - cfg.finger_radius * 0.9
        assert skin.min() > -cfg.touch_tolerance - 1e-3, (finger, skin.min())
        on_handle = mug.signed_distances(k[[chain[-1]]], part="handle")[0] - 0.9 * cfg.finger_radius
        if p.touching[finger]:
            assert on_handle <= cfg.touch_tolerance + 0.006, (finger, on_handle)
    assert sum(p.touching.values()) >= 2


def test_a_fingertip_grasp_steps_back_until_the_fingers_reach_a_small_part():
    """The bottle's cap from straight above: with the palm 2 cm off the long fingers reach past
    the cap onto the shoulder; the second try at 4 cm (the default fingertip_steps, 2) puts
    fingers on it."""
    bottle = ObjectGeometry(object_name="bottle")
    reach = dict(approach_O=(0.0, 0.0, -1.0), up_O=(0.0, 1.0, 0.0), part="cap")
    once = HumanGraspProposer(geometry=bottle, config=ProposerConfig(fingertip_steps=1)).propose(
        **reach
    )
    twice = HumanGraspProposer(geometry=bottle).propose(**reach)
    assert ProposerConfig().fingertip_steps == 2
    assert sum(twice.touching.values()) > sum(once.touching.values())
    wrist = [bottle.signed_distances(p.hand.keypoints[[0]])[0] for p in (once, twice)]
    assert wrist[1] > wrist[0] + 0.01  # the palm farther off
    with pytest.raises(ValueError, match="fingertip_steps must be >= 1"):
        HumanGraspProposer(geometry=bottle, config=ProposerConfig(fingertip_steps=0))
