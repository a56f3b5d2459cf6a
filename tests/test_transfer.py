"""The transfer's frame chain (issue 5, item 7; paper Sec. III-C(3)) and "w/o Transfer".

Every composition is checked against the same chain composed independently with plain 4×4 numpy
matrices (``numpy.linalg.inv`` and ``@``), never with the functions under test.
"""

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from omnidex_drake.perception.transfer import (
    as_rigid_transform,
    hand_in_object,
    robot_hand_pose,
    transfer_grasp,
)


def random_pose(rng: np.random.Generator, *, scale_m: float = 0.5) -> np.ndarray:
    """A random 4×4 rigid transform (any orientation, translation within ±scale_m)."""
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    R = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = R, rng.uniform(-scale_m, scale_m, 3)
    return M


def M(X: RigidTransform) -> np.ndarray:
    return X.GetAsMatrix4()


@pytest.fixture
def scene():
    """A plausible scene: camera 0.8 m from the robot base looking at an object on the table,
    a generated image whose camera saw the object elsewhere, and a hand grasping it there."""
    X_RC = RigidTransform(RollPitchYaw(-2.2, 0.0, 1.57), [0.9, 0.0, 0.55])
    X_CO = RigidTransform(RollPitchYaw(0.3, -0.1, 0.7), [0.05, -0.02, 0.6])
    # The generator moved and turned the object (model hallucination, paper Fig. "vari_pose").
    X_CgO = RigidTransform(RollPitchYaw(0.1, 0.25, 1.2), [-0.06, 0.03, 0.68])
    # The hand grasps the object from the side, 8 cm from its origin.
    X_OM_true = RigidTransform(RollPitchYaw(0.0, math.pi / 2, 0.4), [0.08, 0.0, 0.03])
    X_CgM = X_CgO @ X_OM_true
    X_MH = RigidTransform(RollPitchYaw(0.0, 0.0, math.pi / 2), [0.0, 0.0, 0.05])  # wrist offset
    return dict(X_RC=X_RC, X_CO=X_CO, X_CgO=X_CgO, X_CgM=X_CgM, X_MH=X_MH), X_OM_true


def test_hand_in_object_matches_the_independent_composition():
    rng = np.random.default_rng(0)
    for _ in range(20):
        X_CgO, X_CgM = random_pose(rng), random_pose(rng)
        X_OM = hand_in_object(X_CgO=X_CgO, X_CgM=X_CgM)
        assert isinstance(X_OM, RigidTransform)
        np.testing.assert_allclose(M(X_OM), np.linalg.inv(X_CgO) @ X_CgM, atol=1e-12)
        # Round trip: putting the hand back on the object in the generated camera gives X_CgM.
        np.testing.assert_allclose(X_CgO @ M(X_OM), X_CgM, atol=1e-12)


def test_hand_in_object_ignores_where_the_generator_put_the_object(scene):
    poses, X_OM_true = scene
    X_OM = hand_in_object(X_CgO=poses["X_CgO"], X_CgM=poses["X_CgM"])
    np.testing.assert_allclose(M(X_OM), M(X_OM_true), atol=1e-12)
    # Moving the generated camera (object and hand together) does not change X_OM.
    X_shift = RigidTransform(RollPitchYaw(0.4, -0.3, 2.0), [0.2, -0.1, 0.3])
    moved = hand_in_object(X_CgO=X_shift @ poses["X_CgO"], X_CgM=X_shift @ poses["X_CgM"])
    np.testing.assert_allclose(M(moved), M(X_OM_true), atol=1e-12)


def test_robot_hand_pose_matches_the_independent_composition():
    rng = np.random.default_rng(1)
    for _ in range(20):
        X_RC, X_CO, X_OH = random_pose(rng), random_pose(rng), random_pose(rng, scale_m=0.1)
        X_RH = robot_hand_pose(X_RC=X_RC, X_CO=X_CO, X_OH=X_OH)
        np.testing.assert_allclose(M(X_RH), X_RC @ X_CO @ X_OH, atol=1e-12)
        # Round trip: the grasp read back in the object frame is the one put in.
        np.testing.assert_allclose(np.linalg.inv(X_RC @ X_CO) @ M(X_RH), X_OH, atol=1e-12)


def test_transfer_grasp_goes_through_the_object(scene):
    poses, X_OM_true = scene
    X_RH = transfer_grasp(**poses)
    A = {k: M(v) for k, v in poses.items()}
    expected = A["X_RC"] @ A["X_CO"] @ np.linalg.inv(A["X_CgO"]) @ A["X_CgM"] @ A["X_MH"]
    np.testing.assert_allclose(M(X_RH), expected, atol=1e-12)
    # Same as composing the two public steps.
    X_OH = hand_in_object(X_CgO=poses["X_CgO"], X_CgM=poses["X_CgM"]) @ poses["X_MH"]
    X_RH_steps = robot_hand_pose(X_RC=poses["X_RC"], X_CO=poses["X_CO"], X_OH=X_OH)
    np.testing.assert_allclose(M(X_RH), M(X_RH_steps), atol=1e-12)
    # The robot hand holds the *real* object exactly as the human hand held the generated one.
    X_OH_real = np.linalg.inv(A["X_RC"] @ A["X_CO"]) @ M(X_RH)
    np.testing.assert_allclose(X_OH_real, M(X_OM_true) @ A["X_MH"], atol=1e-12)


def test_without_transfer_the_grasp_misses_a_moved_object(scene):
    poses, _ = scene
    with_transfer = transfer_grasp(**poses)
    without = transfer_grasp(**poses, transfer=False)
    A = {k: M(v) for k, v in poses.items()}
    np.testing.assert_allclose(M(without), A["X_RC"] @ A["X_CgM"] @ A["X_MH"], atol=1e-12)
    # The generator moved the object ~14 cm and turned it: the ablation's hand is far off.
    offset = np.linalg.norm(with_transfer.translation() - without.translation())
    dR = with_transfer.rotation().inverse() @ without.rotation()
    assert offset > 0.05
    assert dR.ToAngleAxis().angle() > math.radians(10.0)
    # Without transfer the hand sits where the generated object was, not at the real one.
    X_OH_ablation = np.linalg.inv(A["X_RC"] @ A["X_CO"]) @ M(without)
    X_OH_wanted = np.linalg.inv(A["X_CgO"]) @ A["X_CgM"] @ A["X_MH"]
    assert np.linalg.norm(X_OH_ablation[:3, 3] - X_OH_wanted[:3, 3]) > 0.05


def test_without_transfer_equals_transfer_when_the_object_did_not_move(scene):
    poses, _ = scene
    poses["X_CgO"] = poses["X_CO"]  # the generator kept the object where it really is
    poses["X_CgM"] = poses["X_CO"] @ RigidTransform(RollPitchYaw(0.2, 1.4, 0.0), [0.07, 0.0, 0.0])
    with_transfer = transfer_grasp(**poses, transfer=True)
    without = transfer_grasp(**poses, transfer=False)
    np.testing.assert_allclose(M(with_transfer), M(without), atol=1e-12)


def test_matrices_and_rigid_transforms_are_interchangeable(scene):
    poses, _ = scene
    as_arrays = {k: M(v) for k, v in poses.items()}
    as_lists = {k: M(v).tolist() for k, v in poses.items()}
    a = transfer_grasp(**poses)
    np.testing.assert_allclose(M(transfer_grasp(**as_arrays)), M(a), atol=1e-15)
    np.testing.assert_allclose(M(transfer_grasp(**as_lists)), M(a), atol=1e-15)


def test_as_rigid_transform_projects_a_nearly_orthonormal_rotation():
    R = RotationMatrix(RollPitchYaw(0.3, 0.2, 0.1)).matrix() * (1.0 + 2e-6)
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, [0.1, 0.2, 0.3]
    result = as_rigid_transform(X, name="X")
    Rp = result.rotation().matrix()
    np.testing.assert_allclose(Rp.T @ Rp, np.eye(3), atol=1e-14)
    np.testing.assert_allclose(Rp, R, atol=1e-5)
    np.testing.assert_allclose(result.translation(), [0.1, 0.2, 0.3])


def _bad(kind: str) -> object:
    X = RigidTransform(RollPitchYaw(0.3, 0.2, 0.1), [0.1, 0.2, 0.3]).GetAsMatrix4()
    if kind == "nan":
        X[1, 3] = np.nan
    elif kind == "inf":
        X[0, 0] = np.inf
    elif kind == "scaled":
        X[:3, :3] *= 1.05
    elif kind == "sheared":
        X[0, 1] += 0.01
    elif kind == "reflection":
        X[:3, 2] *= -1.0
    elif kind == "bottom_row":
        X[3, 0] = 0.1
    elif kind == "shape":
        return X[:3, :3]
    elif kind == "type":
        return "identity"
    return X


@pytest.mark.parametrize(
    "kind, match",
    [
        ("nan", "non-finite"),
        ("inf", "non-finite"),
        ("scaled", "not orthonormal"),
        ("sheared", "not orthonormal"),
        ("reflection", "reflection"),
        ("bottom_row", "bottom row"),
        ("shape", "shape"),
        ("type", "4x4"),
    ],
)
@pytest.mark.parametrize("argument", ["X_RC", "X_CO", "X_CgO", "X_CgM", "X_MH"])
def test_transfer_grasp_rejects_a_bad_pose_naming_it(scene, argument, kind, match):
    poses, _ = scene
    poses[argument] = _bad(kind)
    for transfer in (True, False):  # the ablation validates the unused poses too
        with pytest.raises(ValueError, match=f"^{argument}: .*{match}"):
            transfer_grasp(**poses, transfer=transfer)


@pytest.mark.parametrize("argument", ["X_CgO", "X_CgM"])
def test_hand_in_object_rejects_bad_poses(argument):
    poses = {"X_CgO": np.eye(4), "X_CgM": np.eye(4)}
    poses[argument] = _bad("scaled")
    with pytest.raises(ValueError, match=f"^{argument}: "):
        hand_in_object(**poses)


@pytest.mark.parametrize("argument", ["X_RC", "X_CO", "X_OH"])
def test_robot_hand_pose_rejects_bad_poses(argument):
    poses = {"X_RC": np.eye(4), "X_CO": np.eye(4), "X_OH": np.eye(4)}
    poses[argument] = _bad("nan")
    with pytest.raises(ValueError, match=f"^{argument}: "):
        robot_hand_pose(**poses)


def test_functions_are_keyword_only_and_check_the_flag(scene):
    poses, _ = scene
    with pytest.raises(TypeError):
        hand_in_object(np.eye(4), np.eye(4))  # type: ignore[misc]
    with pytest.raises(TypeError):
        robot_hand_pose(np.eye(4), np.eye(4), np.eye(4))  # type: ignore[misc]
    with pytest.raises(ValueError, match="transfer: expected a bool"):
        transfer_grasp(**poses, transfer="no")
