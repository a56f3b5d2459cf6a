"""The frame chain of the paper's human-image-to-robot-action transfer (Sec. III-C(3)).

Holds the pose validator shared by the perception modules (``as_rigid_transform``) and the three
compositions of the transfer:

* ``hand_in_object``: the human wrist frame M in the object frame O from the poses that hand and
  object reconstruction estimate in the *generated* image's camera frame Cg,
  X_OM = X_CgO⁻¹ · X_CgM (the paper's T_mano^obj = (T_o^gen)⁻¹ · T_mano^gen, Sec. III-C(1)).
* ``robot_hand_pose``: a grasp X_OH expressed in the object frame brought into the robot base
  frame R through the object pose X_CO observed by the real camera C and the hand–eye
  calibration X_RC, X_RH = X_RC · X_CO · X_OH (the paper's Eq. "Transformation":
  G_dex = T_c→r · T_o→c · G_dex^obj).
* ``transfer_grasp``: the whole chain with the paper's "w/o Transfer" ablation (Sec. IV, Table of
  task results) as one flag.

Frames (monogram notation, X_AB = pose of frame B in frame A): R robot base, C real camera,
Cg camera of the generated image, O object, M human wrist / hand frame, H robot hand base.
Every function accepts a pydrake ``RigidTransform`` or a 4×4 homogeneous matrix for each pose and
returns a ``RigidTransform``; translations are in metres.
"""

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

# Orthonormality tolerance for a rotation given as numbers: max |RᵀR − I| entry. 1e-5 admits poses
# written with ~6 significant digits (YAML / JSON files, float32 network outputs carry ~1e-7)
# and rejects anything visibly scaled or sheared; the accepted matrix is then projected onto SO(3).
ROTATION_TOLERANCE = 1e-5


def as_rigid_transform(X, *, name: str, tolerance: float = ROTATION_TOLERANCE) -> RigidTransform:
    """Returns ``X`` (a ``RigidTransform`` or a 4×4 homogeneous matrix) as a ``RigidTransform``.

    Raises ``ValueError`` naming ``name`` when the value is not 4×4, holds non-finite numbers,
    has a bottom row other than [0, 0, 0, 1], or its rotation block is not a proper rotation
    (not orthonormal within ``tolerance``, or a reflection). A rotation within the tolerance is
    projected onto the nearest rotation matrix so that later compositions stay exact.
    """
    if isinstance(X, RigidTransform):
        M = X.GetAsMatrix4()
    else:
        try:
            M = np.asarray(X, dtype=float)
        except (TypeError, ValueError) as e:
            raise ValueError(
                f"{name}: expected a RigidTransform or a 4x4 matrix, got {type(X).__name__}"
            ) from e
        if M.shape != (4, 4):
            raise ValueError(
                f"{name}: expected a RigidTransform or a 4x4 matrix, got shape {M.shape}"
            )
    if not np.all(np.isfinite(M)):
        raise ValueError(f"{name}: the pose holds non-finite values (NaN or inf)")
    if not np.allclose(M[3], [0.0, 0.0, 0.0, 1.0], atol=1e-9):
        raise ValueError(f"{name}: the bottom row of a homogeneous transform must be [0, 0, 0, 1]")
    R = M[:3, :3]
    orthonormality_error = float(np.max(np.abs(R.T @ R - np.eye(3))))
    if orthonormality_error > tolerance:
        raise ValueError(
            f"{name}: the rotation block is not orthonormal (max |RᵀR − I| = "
            f"{orthonormality_error:.2e} > {tolerance:.0e}); is it scaled or sheared?"
        )
    if np.linalg.det(R) <= 0.0:
        raise ValueError(f"{name}: the rotation block is a reflection (det < 0), not a rotation")
    return RigidTransform(RotationMatrix.ProjectToRotationMatrix(R), M[:3, 3])


def hand_in_object(*, X_CgO, X_CgM) -> RigidTransform:
    """Returns X_OM, the human hand frame M in the object frame O: X_OM = X_CgO⁻¹ · X_CgM.

    ``X_CgO`` is the object's pose and ``X_CgM`` the human wrist's pose, both in the camera frame
    Cg of the generated image (e.g. MegaPose and HaMeR on the generated image). The result no
    longer depends on where the generator put the object, only on how the hand holds it.
    """
    X_CgO_ = as_rigid_transform(X_CgO, name="X_CgO")
    X_CgM_ = as_rigid_transform(X_CgM, name="X_CgM")
    return X_CgO_.inverse() @ X_CgM_


def robot_hand_pose(*, X_RC, X_CO, X_OH) -> RigidTransform:
    """Returns X_RH, the robot hand base H in the robot base R: X_RH = X_RC · X_CO · X_OH.

    ``X_RC`` is the real camera in the robot base (hand–eye calibration), ``X_CO`` the object
    observed by that camera (e.g. FoundationPose on the real image) and ``X_OH`` the retargeted
    grasp in the object frame.
    """
    X_RC_ = as_rigid_transform(X_RC, name="X_RC")
    X_CO_ = as_rigid_transform(X_CO, name="X_CO")
    X_OH_ = as_rigid_transform(X_OH, name="X_OH")
    return X_RC_ @ X_CO_ @ X_OH_


def transfer_grasp(*, X_RC, X_CO, X_CgO, X_CgM, X_MH, transfer: bool = True) -> RigidTransform:
    """Returns X_RH, the robot hand base H in the robot base R, with or without the transfer.

    ``X_MH`` is the robot hand base H in the human hand frame M (the retargeting's wrist offset).

    * ``transfer=True`` (the paper's method): the grasp goes through the object,
      X_OH = X_OM · X_MH with X_OM = X_CgO⁻¹ · X_CgM, then X_RH = X_RC · X_CO · X_OH. The grasp
      follows the real object even when the generator moved it (X_CgO ≠ X_CO).
    * ``transfer=False`` (the paper's "w/o Transfer" ablation, "directly using the grasp poses
      estimated from the generative model"): the hand pose in the generated image is used as
      if it were in the real camera frame, X_RH = X_RC · X_CgM · X_MH; ``X_CO`` and ``X_CgO``
      are then not used (but still validated). Both results agree exactly when X_CgO = X_CO.
    """
    X_RC_ = as_rigid_transform(X_RC, name="X_RC")
    X_CO_ = as_rigid_transform(X_CO, name="X_CO")
    X_CgO_ = as_rigid_transform(X_CgO, name="X_CgO")
    X_CgM_ = as_rigid_transform(X_CgM, name="X_CgM")
    X_MH_ = as_rigid_transform(X_MH, name="X_MH")
    if not isinstance(transfer, bool | np.bool_):
        raise ValueError(f"transfer: expected a bool, got {type(transfer).__name__}")
    if not transfer:
        return X_RC_ @ X_CgM_ @ X_MH_
    X_OH = hand_in_object(X_CgO=X_CgO_, X_CgM=X_CgM_) @ X_MH_
    return robot_hand_pose(X_RC=X_RC_, X_CO=X_CO_, X_OH=X_OH)
