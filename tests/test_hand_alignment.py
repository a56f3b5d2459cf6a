"""Hand–object depth alignment (issue 5, item 5): a 3 cm monocular depth error is removed.

The true hands are the offline proposer's grasps of catalogue objects (fingers closed onto the
surface), seen by a camera 0.5 m away from behind the hand, obliquely, or from the side. A depth
error of ±3 cm is injected along the camera ray through the wrist (too far: the hand sinks
through the object; too near: it floats in front of it) and the alignment must bring the wrist
back to within 5 mm of its true depth.

The proposals use 100 curl steps (the proposer's default is 40): a finger stops at the first
step that puts it inside the surface, so a coarse step leaves fingers up to a few mm inside,
and the depth at which they just touch is then itself a few mm off the proposal's.
"""

import math

import numpy as np
import pytest
import trimesh
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.math import RigidTransform, RotationMatrix

from omnidex_drake.generation.grasp_proposer import HumanGraspProposer, ProposerConfig
from omnidex_drake.human import BONES, HumanHand
from omnidex_drake.objects.geometry import ObjectGeometry
from omnidex_drake.objects.visual_mesh import object_mesh
from omnidex_drake.perception.hand_alignment import (
    HandAlignmentConfig,
    align_hand_to_object,
)

DEPTH_ERROR = 0.03
TOLERANCE = 0.005

# A faster proposer than the default (one roll, a coarser thumb grid) with a finer curl.
PROPOSER = ProposerConfig(
    rolls_deg=(0.0,),
    thumb_abductions=tuple(np.linspace(-1.0, 1.2, 6)),
    thumb_curls=tuple(np.linspace(-0.6, 1.6, 12)),
    curl_steps=100,
)

# (object, approach direction in O, camera view); the approach is from the hand into the object.
GRASPS = {
    "bottle": ("bottle", (0.0, 1.0, 0.0), "oblique"),
    "can": ("can", (1.0, 0.0, 0.0), "behind"),
    "cracker_box": ("cracker_box", (1.0, 0.0, 0.0), "side"),
    # from the other side of the handle: from +y the right thumb would land beside the fingers,
    # and the proposer leaves it off the surface (2026-12-21)
    "mug": ("mug", (0.0, -1.0, 0.0), "side"),
    "paper_cup": ("paper_cup", (0.0, 1.0, 0.0), "behind"),
}

_proposals: dict[str, tuple] = {}


def grasp(key: str) -> tuple[str, HumanHand, RigidTransform]:
    """(object name, the true hand in C, X_CO) of one of ``GRASPS``, proposed once."""
    if key not in _proposals:
        name, approach, view = GRASPS[key]
        geometry = ObjectGeometry(object_name=name)
        p = HumanGraspProposer(geometry=geometry, config=PROPOSER).propose(approach_O=approach)
        # A true hand must be one the alignment can find: touching, nothing deep inside (the
        # proposer checks the thumb only from its MCP on; a spray bottle's trigger body then
        # held the thenar 15 mm inside, and the alignment rightly moved the hand out of it).
        assert all(p.touching.values()), f"{key}: {p.touching}"
        k, radii = p.hand.keypoints, HandAlignmentConfig().bone_radii()
        for (parent, child), r in zip(BONES, radii, strict=True):
            axis = k[parent] + np.linspace(0.0, 1.0, 6)[:, None] * (k[child] - k[parent])
            deepest = float(np.min(geometry.signed_distances(axis) - r))
            assert deepest > -0.005, f"{key}: bone {parent}-{child} is {-deepest * 1e3:.1f} mm in"
        X_CO = camera_pose(target_O=p.contact_point_O, approach_O=p.approach_O, view=view)
        _proposals[key] = (name, p.hand.transformed(X_CO, "camera"), X_CO)
    return _proposals[key]


def camera_pose(*, target_O, approach_O, view: str, distance: float = 0.5) -> RigidTransform:
    """X_CO of a camera ``distance`` from the target, looking at it (OpenCV axes, image "down"
    toward −z_O): from behind the hand, obliquely, or from the side, all slightly from above."""
    a = np.asarray(approach_O, float)
    side = np.cross([0.0, 0.0, 1.0], a)
    z_C = {
        "behind": a + [0.0, 0.0, -0.3],
        "oblique": a + 0.8 * side + [0.0, 0.0, -0.4],
        "side": side + [0.0, 0.0, -0.2],
    }[view]
    z_C = z_C / np.linalg.norm(z_C)
    x_C = np.cross([0.0, 0.0, -1.0], z_C)
    x_C /= np.linalg.norm(x_C)
    R_OC = RotationMatrix(np.column_stack([x_C, np.cross(z_C, x_C), z_C]))
    return RigidTransform(R_OC, np.asarray(target_O) - distance * z_C).inverse()


def shifted(hand: HumanHand, shift: float) -> HumanHand:
    """The hand moved by ``shift`` along the camera ray through its wrist (+ = farther)."""
    ray = hand.keypoints[0] / np.linalg.norm(hand.keypoints[0])
    return hand.transformed(RigidTransform(shift * ray), "camera")


def depth_error(hand: HumanHand, truth: HumanHand) -> float:
    """The wrist's error along the true wrist's camera ray (m, + = too far)."""
    ray = truth.keypoints[0] / np.linalg.norm(truth.keypoints[0])
    return float((hand.keypoints[0] - truth.keypoints[0]) @ ray)


@pytest.mark.parametrize("key", sorted(GRASPS))
@pytest.mark.parametrize("error", [DEPTH_ERROR, -DEPTH_ERROR], ids=["too_far", "too_near"])
def test_a_3cm_depth_error_is_removed_to_5mm(key, error):
    name, truth, X_CO = grasp(key)
    hand = shifted(truth, error)
    assert depth_error(hand, truth) == pytest.approx(error, abs=1e-9)  # the injected error
    a = align_hand_to_object(hand=hand, X_CO=X_CO, object_name=name)
    residual = depth_error(a.hand, truth)
    assert abs(residual) <= TOLERANCE, f"{key}: {residual * 1000:.1f} mm left of {error * 1000} mm"
    assert a.depth_shift == pytest.approx(-error, abs=TOLERANCE)
    assert a.rotation_deg <= HandAlignmentConfig().max_rotation_deg + 1e-6
    assert np.mean(np.linalg.norm(a.hand.keypoints - truth.keypoints, axis=1)) < 0.008
    assert a.cost_after < 0.2 * a.cost_before
    # the fingers touch (the proposal's own gaps are up to ~4 mm, the thumb's base may be
    # inside: the proposer lets the thenar rest on the object)
    assert np.median(np.abs(a.contact_gaps_after)) < 0.003
    if error > 0:  # pushed through the object, then out of it
        assert a.max_penetration_before > 0.015
        assert a.max_penetration_after < a.max_penetration_before
    assert a.hand.frame == "camera" and a.hand.handedness == truth.handedness
    assert a.time_s < 10.0


def test_a_correct_hand_stays_where_it_is():
    name, truth, X_CO = grasp("mug")
    a = align_hand_to_object(hand=truth, X_CO=X_CO, object_name=name)
    # the proposal's own fingertip gaps reach ~4 mm, so a correct hand may settle a little
    # off it: 0.5-2.2 mm over the five GRASPS (2026-12-21), within the 5 mm tolerance above
    assert abs(a.depth_shift) < 0.003
    assert abs(depth_error(a.hand, truth)) < 0.003
    assert a.cost_after <= a.cost_before + 1e-12


def test_translation_keeps_the_wrist_on_its_ray_and_the_correction_is_reported():
    name, truth, X_CO = grasp("bottle")
    hand = shifted(truth, DEPTH_ERROR)
    a = align_hand_to_object(hand=hand, X_CO=X_CO, object_name=name)
    # the wrist (the reference point) moved along its own camera ray only
    ray = hand.keypoints[0] / np.linalg.norm(hand.keypoints[0])
    assert np.allclose(a.ray_C, ray) and np.allclose(a.reference_C, hand.keypoints[0])
    assert np.allclose(a.hand.keypoints[0], hand.keypoints[0] + a.depth_shift * ray, atol=1e-9)
    # the correction maps the input hand onto the aligned one; it is rigid in this mode
    assert a.scale == 1.0 and a.mode == "translate"
    assert np.allclose(a.apply(hand.keypoints), a.hand.keypoints, atol=1e-12)
    assert a.X_CM.IsNearlyEqualTo(a.hand.X_FM, 1e-12)
    assert a.rotation_deg == pytest.approx(math.degrees(a.rotation.ToAngleAxis().angle()), abs=1e-6)
    # without the rotation refinement the whole hand only translates
    b = align_hand_to_object(
        hand=hand, X_CO=X_CO, object_name=name, config=HandAlignmentConfig(refine_rotation=False)
    )
    assert b.rotation_deg == 0.0 and abs(depth_error(b.hand, truth)) <= TOLERANCE
    assert np.allclose(b.hand.keypoints - hand.keypoints, b.depth_shift * ray, atol=1e-12)
    assert len(b.fingertip_distances_after) == 5 and len(b.contact_gaps_after) == 5
    assert np.all(np.abs(b.fingertip_distances_after) < 0.015)  # the fingertips touch


@pytest.mark.parametrize("key", ["bottle", "mug"])
@pytest.mark.parametrize("error", [DEPTH_ERROR, -DEPTH_ERROR], ids=["too_far", "too_near"])
def test_scaling_about_the_camera_keeps_every_projection_and_finds_the_depth(key, error):
    """The scale–depth ambiguity: the hand seen too far is also too large by the same ratio."""
    name, truth, X_CO = grasp(key)
    depth = np.linalg.norm(truth.keypoints[0])
    hand = HumanHand(keypoints=(1.0 + error / depth) * truth.keypoints, frame="camera")
    config = HandAlignmentConfig(mode="scale", refine_rotation=False)
    a = align_hand_to_object(hand=hand, X_CO=X_CO, object_name=name, config=config)
    assert abs(depth_error(a.hand, truth)) <= TOLERANCE
    assert a.scale == pytest.approx(depth / (depth + error), abs=TOLERANCE / depth)

    def rays(k):
        return k / np.linalg.norm(k, axis=1, keepdims=True)

    assert np.allclose(rays(a.hand.keypoints), rays(hand.keypoints), atol=1e-12)


def test_the_centroid_can_be_the_reference_point():
    name, truth, X_CO = grasp("can")
    config = HandAlignmentConfig(reference="centroid", refine_rotation=False)
    centroid = truth.keypoints.mean(axis=0)
    ray = centroid / np.linalg.norm(centroid)
    for error in (DEPTH_ERROR, -DEPTH_ERROR):
        hand = truth.transformed(RigidTransform(error * ray), "camera")
        a = align_hand_to_object(hand=hand, X_CO=X_CO, object_name=name, config=config)
        assert np.allclose(a.reference_C, hand.keypoints.mean(axis=0))
        assert abs((a.hand.keypoints.mean(axis=0) - centroid) @ ray) <= TOLERANCE


def test_an_open_user_mesh_still_aligns_with_a_warning():
    """The can without its lid: not watertight, so the inside is decided by the surface normal."""
    name, truth, X_CO = grasp("can")
    mesh = object_mesh(name)
    top = mesh.vertices[:, 2].max()
    lid = np.all(mesh.vertices[mesh.faces][:, :, 2] > top - 1e-6, axis=1)
    assert lid.any() and not lid.all()
    open_can = trimesh.Trimesh(mesh.vertices, mesh.faces[~lid], process=False)
    assert not open_can.is_watertight
    config = HandAlignmentConfig(refine_rotation=False)
    for error in (DEPTH_ERROR, -DEPTH_ERROR):
        with pytest.warns(UserWarning, match="open piece"):
            a = align_hand_to_object(
                hand=shifted(truth, error), X_CO=X_CO, object_mesh=open_can, config=config
            )
        assert abs(depth_error(a.hand, truth)) <= TOLERANCE


def test_bad_input_is_refused_with_a_clear_message():
    name, truth, X_CO = grasp("can")
    with pytest.raises(ValueError, match="camera frame 'camera'.*'object'"):
        align_hand_to_object(
            hand=truth.transformed(X_CO.inverse(), "object"), X_CO=X_CO, object_name=name
        )
    with pytest.raises(ValueError, match="must be a HumanHand"):
        align_hand_to_object(hand=truth.keypoints, X_CO=X_CO, object_name=name)
    bad_pose = X_CO.GetAsMatrix4()
    bad_pose[0, 3] = np.nan
    with pytest.raises(ValueError, match="X_CO.*non-finite"):
        align_hand_to_object(hand=truth, X_CO=bad_pose, object_name=name)
    empty = trimesh.Trimesh(vertices=np.zeros((0, 3)), faces=np.zeros((0, 3), int))
    with pytest.raises(ValueError, match="no faces"):
        align_hand_to_object(hand=truth, X_CO=X_CO, object_mesh=empty)
    with pytest.raises(ValueError, match="exactly one"):
        align_hand_to_object(hand=truth, X_CO=X_CO)
    with pytest.raises(ValueError, match="exactly one"):
        align_hand_to_object(hand=truth, X_CO=X_CO, object_name=name, object_mesh=object_mesh(name))
    behind = truth.transformed(RigidTransform(RotationMatrix.MakeXRotation(np.pi)), "camera")
    with pytest.raises(ValueError, match="in front of the camera"):
        align_hand_to_object(hand=behind, X_CO=X_CO, object_name=name)
    far_away = RigidTransform([0.5, 0.0, 0.0]) @ X_CO
    with pytest.raises(ValueError, match="no contact finger comes within"):
        align_hand_to_object(hand=truth, X_CO=far_away, object_name=name)
    with pytest.raises(ValueError, match="mode must be.*contact_keypoints.*inside_rays"):
        align_hand_to_object(
            hand=truth,
            X_CO=X_CO,
            object_name=name,
            config=HandAlignmentConfig(mode="sideways", contact_keypoints=[0], inside_rays=2),
        )


def test_the_config_round_trips_yaml_and_its_radii_are_a_hands():
    config = HandAlignmentConfig(mode="scale", contact_keypoints=[4, 8], refine_rotation=False)
    assert yaml_load_typed(schema=HandAlignmentConfig, data=yaml_dump_typed(config)) == config
    assert yaml_load_typed(schema=HandAlignmentConfig, data="{}") == HandAlignmentConfig()
    radii = HandAlignmentConfig().bone_radii()
    assert radii.shape == (20,) and np.all((radii >= 0.007) & (radii <= 0.013))
    # the palm is thicker than the fingers, and each finger tapers toward its tip
    assert radii[4] > radii[5] > radii[6] > radii[7]
    HandAlignmentConfig().validate()
