"""Hand–eye calibration: ChArUco board detection and OpenCV's AX = XB solvers.

Holds

* ``CharucoBoardConfig``: a YAML-loadable description of a printed ChArUco board (it builds the
  OpenCV board and its printable image);
* ``detect_charuco_board``: the board pose X_CT in a camera image (``BoardDetection``);
* ``calibrate_eye_in_hand`` (camera on the end-effector, board fixed: X_EC) and
  ``calibrate_eye_to_hand`` (camera fixed, board on the end-effector: X_RC), both through
  ``cv2.calibrateHandEye``, returning a ``HandEyeResult`` with per-pair residuals, optionally
  refined by minimising the board corners' reprojection error over all views.

Frames (monogram notation, X_AB = pose of frame B in frame A): R robot base, E end-effector
(the arm's tool flange or any frame rigidly fixed to it), C camera (OpenCV / Drake camera
convention: +z forward, +x right, +y down), T calibration target (board). The board frame T is
OpenCV's: origin at the board's top-left outer corner as printed, +x along the ``squares_x``
direction, +y down the ``squares_y`` direction, +z into the board.

The paper (Sec. III-C(3)) uses the calibrated camera pose T_c→r = X_RC to bring grasps into the
robot frame; see ``omnidex_drake.perception.transfer``.

No ``from __future__ import annotations`` here: pydrake's ``yaml_load_typed`` reads the dataclass
field types at run time.
"""

import dataclasses as dc
import math

import cv2
import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from scipy.optimize import least_squares

from omnidex_drake.perception.transfer import as_rigid_transform

# OpenCV's solvers (cv2.calibrateHandEye docs, OpenCV 4.x/5.x calib3d "HandEyeCalibrationMethod").
HAND_EYE_METHODS: dict[str, int] = {
    "tsai": cv2.CALIB_HAND_EYE_TSAI,
    "park": cv2.CALIB_HAND_EYE_PARK,
    "horaud": cv2.CALIB_HAND_EYE_HORAUD,
    "andreff": cv2.CALIB_HAND_EYE_ANDREFF,
    "daniilidis": cv2.CALIB_HAND_EYE_DANIILIDIS,
}

# How `method="all"` ranks the solvers: mean translation residual [mm] + this × mean rotation
# residual [deg]. 1° of orientation error moves a point 10 mm at 0.57 m, mid-range of the
# 0.3–0.7 m camera–board distances at which a 640×480 D455 still resolves a 35 mm-square board.
ROTATION_WEIGHT_MM_PER_DEG = 10.0

# Default minimum motion for a well-posed AX = XB problem: the relative rotations between the
# robot poses must reach this angle, and their axes must leave a single line by this angle
# (Tsai & Lenz 1989: at least two motions with non-parallel rotation axes are required; a few
# degrees is the practical floor, larger rotations give a better-conditioned solution).
MIN_ROTATION_DEG = 5.0
MIN_AXIS_SPREAD_DEG = 5.0

# The rotation angle of a relative motion is the same on the robot side and the camera side
# (A and B of AX = XB are similar matrices). A median disagreement above this means the two
# lists are not paired pose by pose (shuffled, dropped frame, wrong time stamps).
MAX_PAIRING_ANGLE_MISMATCH_DEG = 2.0


@dc.dataclass
class CharucoBoardConfig:
    """A printed ChArUco board. The defaults fit an A4 sheet in landscape (245 × 175 mm).

    ``dictionary`` is the name of an OpenCV predefined ArUco dictionary (``cv2.aruco.DICT_*``);
    it must hold at least ⌊squares_x·squares_y / 2⌋ markers. ``legacy_pattern`` selects the
    pre-OpenCV-4.6 layout for boards with an even number of rows (e.g. calib.io prints).
    Measure the printed square with a calliper and enter it here: the scale of every calibrated
    translation is proportional to ``square_length_m``.
    """

    squares_x: int = 7
    squares_y: int = 5
    square_length_m: float = 0.035
    marker_length_m: float = 0.026
    dictionary: str = "DICT_5X5_100"
    legacy_pattern: bool = False

    def validate(self) -> None:
        """Raises ``ValueError`` naming the field that cannot make a board."""
        for field in ("squares_x", "squares_y"):
            value = getattr(self, field)
            if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 2:
                raise ValueError(
                    f"CharucoBoardConfig.{field}: expected an integer ≥ 2, got {value}"
                )
        for field in ("square_length_m", "marker_length_m"):
            value = getattr(self, field)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0.0):
                raise ValueError(
                    f"CharucoBoardConfig.{field}: expected a positive length in metres, got {value}"
                )
        if self.marker_length_m >= self.square_length_m:
            raise ValueError(
                f"CharucoBoardConfig.marker_length_m ({self.marker_length_m}) must be smaller "
                f"than square_length_m ({self.square_length_m})"
            )
        names = sorted(n for n in dir(cv2.aruco) if n.startswith("DICT_"))
        if self.dictionary not in names:
            raise ValueError(
                f"CharucoBoardConfig.dictionary: unknown ArUco dictionary {self.dictionary!r}; "
                f"one of {', '.join(names)}"
            )
        size = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, self.dictionary)).bytesList
        needed = (self.squares_x * self.squares_y) // 2
        if needed > size.shape[0]:
            raise ValueError(
                f"CharucoBoardConfig.dictionary: {self.dictionary} holds {size.shape[0]} markers "
                f"but a {self.squares_x}×{self.squares_y} board needs {needed}"
            )

    def make_board(self) -> cv2.aruco.CharucoBoard:
        """Returns the OpenCV ``CharucoBoard`` (lengths in metres, so poses come out in metres)."""
        self.validate()
        dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, self.dictionary))
        board = cv2.aruco.CharucoBoard(
            (self.squares_x, self.squares_y),
            float(self.square_length_m),
            float(self.marker_length_m),
            dictionary,
        )
        board.setLegacyPattern(bool(self.legacy_pattern))
        return board

    def board_image(self, pixels_per_square: int = 100, *, margin_px: int | None = None):
        """Returns the printable board as an 8-bit grey image (white quiet zone around it).

        Every square is exactly ``pixels_per_square`` pixels and the white margin is
        ``margin_px`` pixels (default: half a square). With OpenCV's pixel-centre convention the
        image pixel (u, v) shows the board point
        ((u + 0.5 − margin_px)·s/p, (v + 0.5 − margin_px)·s/p, 0) in the board frame T, with
        s = ``square_length_m`` and p = ``pixels_per_square``.
        """
        p = int(pixels_per_square)
        if p < 10:
            raise ValueError(
                f"board_image: pixels_per_square must be ≥ 10, got {pixels_per_square}"
            )
        m = p // 2 if margin_px is None else int(margin_px)
        if m < 0:
            raise ValueError(f"board_image: margin_px must be ≥ 0, got {margin_px}")
        size = (self.squares_x * p + 2 * m, self.squares_y * p + 2 * m)
        return self.make_board().generateImage(size, marginSize=m, borderBits=1)


@dc.dataclass(eq=False)
class BoardDetection:
    """One ChArUco board seen in one image.

    ``X_CT`` is the board frame T in the camera frame C; ``corner_ids``, ``image_points`` (N×2
    pixels) and ``object_points`` (N×3 metres, frame T) are the matched chessboard corners;
    ``reprojection_rms_px`` is the RMS distance between the detected corners and the corners
    re-projected with ``X_CT``; ``intrinsics_matrix`` and ``distortion`` are the camera model the
    pose was computed with (the calibration's reprojection refinement re-uses them).
    """

    X_CT: RigidTransform
    num_corners: int
    reprojection_rms_px: float
    corner_ids: np.ndarray
    image_points: np.ndarray
    object_points: np.ndarray
    intrinsics_matrix: np.ndarray
    distortion: np.ndarray


def _check_intrinsics(K) -> np.ndarray:
    try:
        K_ = np.asarray(K, dtype=float)
    except (TypeError, ValueError) as e:
        raise ValueError("intrinsics_matrix: expected a 3x3 camera matrix") from e
    if K_.shape != (3, 3) or not np.all(np.isfinite(K_)):
        raise ValueError(f"intrinsics_matrix: expected a finite 3x3 camera matrix, got {K_.shape}")
    if K_[0, 0] <= 0 or K_[1, 1] <= 0 or not np.allclose(K_[2], [0.0, 0.0, 1.0]):
        raise ValueError(
            "intrinsics_matrix: expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0"
        )
    return K_


def _check_distortion(distortion) -> np.ndarray:
    if distortion is None:
        return np.zeros(5)
    d = np.asarray(distortion, dtype=float).ravel()
    # OpenCV's distortion models: 4, 5, 8, 12 or 14 coefficients (calib3d docs).
    if d.size not in (4, 5, 8, 12, 14) or not np.all(np.isfinite(d)):
        raise ValueError(
            f"distortion: expected 4, 5, 8, 12 or 14 finite OpenCV coefficients, got {d.size}"
        )
    return d


def _to_gray_8bit(image) -> np.ndarray:
    if not isinstance(image, np.ndarray):
        raise ValueError(f"image: expected a numpy array, got {type(image).__name__}")
    if image.dtype != np.uint8:
        raise ValueError(
            f"image: expected an 8-bit image (dtype uint8), got dtype {image.dtype}; scale it "
            "to 0–255 and convert it first"
        )
    if image.ndim == 2:
        return image
    if image.ndim == 3 and image.shape[2] == 1:
        return image[:, :, 0]
    if image.ndim == 3 and image.shape[2] == 3:
        return cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
    if image.ndim == 3 and image.shape[2] == 4:
        return cv2.cvtColor(image, cv2.COLOR_BGRA2GRAY)
    raise ValueError(f"image: expected H×W, H×W×1, H×W×3 or H×W×4, got shape {image.shape}")


def detect_charuco_board(
    *,
    image,
    board: CharucoBoardConfig,
    intrinsics_matrix,
    distortion=None,
    min_corners: int = 6,
) -> BoardDetection:
    """Returns the pose X_CT of ``board`` in ``image`` (8-bit grey, BGR or BGRA).

    The markers are found and the chessboard corners interpolated and refined to sub-pixel by
    ``cv2.aruco.CharucoDetector``; the pose comes from ``cv2.solvePnP`` (IPPE, the planar
    solver) refined by Levenberg–Marquardt (``cv2.solvePnPRefineLM``) with ``intrinsics_matrix``
    K and OpenCV ``distortion`` coefficients (None: none). Raises ``ValueError`` when the image
    is not 8-bit, when fewer than ``min_corners`` corners are found (no board in view, or a
    ``CharucoBoardConfig`` that does not match the printed board) or when they are collinear.
    """
    gray = _to_gray_8bit(image)
    K = _check_intrinsics(intrinsics_matrix)
    dist = _check_distortion(distortion)
    if not isinstance(board, CharucoBoardConfig):
        raise ValueError(f"board: expected a CharucoBoardConfig, got {type(board).__name__}")
    min_corners = int(min_corners)
    if min_corners < 4:
        raise ValueError(f"min_corners: a planar pose needs at least 4 corners, got {min_corners}")
    cv_board = board.make_board()
    detector = cv2.aruco.CharucoDetector(cv_board)
    corners, ids, _marker_corners, marker_ids = detector.detectBoard(gray)
    n_markers = 0 if marker_ids is None else len(marker_ids)
    n_corners = 0 if ids is None else len(ids)
    if n_corners < min_corners:
        raise ValueError(
            f"detect_charuco_board: found {n_corners} ChArUco corners ({n_markers} markers), "
            f"need at least {min_corners}; is the board in view, in focus and does the "
            f"CharucoBoardConfig ({board.squares_x}×{board.squares_y}, {board.dictionary}) "
            "match the printed board?"
        )
    if cv_board.checkCharucoCornersCollinear(ids):
        raise ValueError(
            f"detect_charuco_board: the {n_corners} detected corners are collinear; "
            "no pose can be computed"
        )
    object_points, image_points = cv_board.matchImagePoints(corners, ids)
    object_points = object_points.reshape(-1, 3).astype(np.float64)
    image_points = image_points.reshape(-1, 2).astype(np.float64)
    ok, rvec, tvec = cv2.solvePnP(object_points, image_points, K, dist, flags=cv2.SOLVEPNP_IPPE)
    if not ok:
        raise ValueError("detect_charuco_board: cv2.solvePnP found no board pose")
    rvec, tvec = cv2.solvePnPRefineLM(object_points, image_points, K, dist, rvec, tvec)
    projected, _ = cv2.projectPoints(object_points, rvec, tvec, K, dist)
    residuals = projected.reshape(-1, 2) - image_points
    rms = float(np.sqrt(np.mean(np.sum(residuals**2, axis=1))))
    R_CT = cv2.Rodrigues(rvec)[0]
    X_CT = RigidTransform(RotationMatrix.ProjectToRotationMatrix(R_CT), tvec.ravel())
    if X_CT.translation()[2] <= 0.0:
        raise ValueError("detect_charuco_board: the board pose lies behind the camera")
    return BoardDetection(
        X_CT=X_CT,
        num_corners=n_corners,
        reprojection_rms_px=rms,
        corner_ids=np.asarray(ids).ravel().astype(int),
        image_points=image_points,
        object_points=object_points,
        intrinsics_matrix=K,
        distortion=dist,
    )


@dc.dataclass(eq=False)
class HandEyeResult:
    """The result of a hand–eye calibration.

    ``setup`` is ``"eye_in_hand"`` (then ``X`` is X_EC, the camera in the end-effector frame, and
    ``X_board`` is X_RT, the fixed board in the robot base) or ``"eye_to_hand"`` (then ``X`` is
    X_RC, the camera in the robot base, and ``X_board`` is X_ET, the board on the
    end-effector). The residuals are each pair's distance between the board pose it implies
    through ``X`` (from its own detected X_CT) and ``X_board`` (translation in mm, rotation in
    degrees), so they measure how consistent the calibration is with the data (detection noise,
    robot kinematic error, time-sync errors), not its absolute error. ``method_scores`` holds the
    ranking score (mm, see ``ROTATION_WEIGHT_MM_PER_DEG``) of every closed-form solver tried.
    ``refined`` says whether ``X`` and ``X_board`` were refined by minimising the corners'
    reprojection error over all views; ``reprojection_rms_px`` is that error (None when not
    refined).
    """

    setup: str
    X: RigidTransform
    method: str
    X_board: RigidTransform
    translation_residuals_mm: np.ndarray
    rotation_residuals_deg: np.ndarray
    method_scores: dict[str, float]
    refined: bool = False
    reprojection_rms_px: float | None = None

    @property
    def name(self) -> str:
        """The monogram name of ``X``: ``"X_EC"`` or ``"X_RC"``."""
        return "X_EC" if self.setup == "eye_in_hand" else "X_RC"

    @property
    def mean_translation_mm(self) -> float:
        return float(np.mean(self.translation_residuals_mm))

    @property
    def max_translation_mm(self) -> float:
        return float(np.max(self.translation_residuals_mm))

    @property
    def mean_rotation_deg(self) -> float:
        return float(np.mean(self.rotation_residuals_deg))

    @property
    def max_rotation_deg(self) -> float:
        return float(np.max(self.rotation_residuals_deg))

    @property
    def score(self) -> float:
        """mean translation residual [mm] + ``ROTATION_WEIGHT_MM_PER_DEG`` × mean rotation [deg]."""
        return self.mean_translation_mm + ROTATION_WEIGHT_MM_PER_DEG * self.mean_rotation_deg

    def summary(self) -> str:
        """One line: the transform, the method and the residuals."""
        p = self.X.translation()
        rpy = np.degrees(self.X.rotation().ToRollPitchYaw().vector())
        refined = (
            f", reprojection-refined to {self.reprojection_rms_px:.3f} px RMS"
            if self.refined
            else ""
        )
        return (
            f"{self.setup} ({self.method}{refined}, {len(self.translation_residuals_mm)} pairs): "
            f"{self.name} p = [{p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}] m, "
            f"rpy = [{rpy[0]:.2f}, {rpy[1]:.2f}, {rpy[2]:.2f}] deg; residuals "
            f"{self.mean_translation_mm:.2f} mm mean / {self.max_translation_mm:.2f} mm max, "
            f"{self.mean_rotation_deg:.3f} deg mean / {self.max_rotation_deg:.3f} deg max"
        )


def _pose_list(poses, name: str) -> list[RigidTransform]:
    if isinstance(poses, np.ndarray) and poses.ndim == 3:
        poses = list(poses)
    if not isinstance(poses, list | tuple):
        raise ValueError(f"{name}: expected a list of poses, got {type(poses).__name__}")
    return [
        as_rigid_transform(X.X_CT if isinstance(X, BoardDetection) else X, name=f"{name}[{i}]")
        for i, X in enumerate(poses)
    ]


def _angle_deg(R: np.ndarray) -> float:
    return math.degrees(math.acos(float(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))))


def _rotation_axis(R: np.ndarray) -> np.ndarray:
    rvec = cv2.Rodrigues(R)[0].ravel()
    return rvec / np.linalg.norm(rvec)


def _check_motion(
    G: list[RigidTransform],
    X_CT: list[RigidTransform],
    *,
    robot_name: str,
    min_rotation_deg: float,
) -> None:
    """Raises ``ValueError`` for motions that leave AX = XB ill-posed or lists that are unpaired.

    ``G`` are the "gripper to base" poses OpenCV receives; the relative robot motions are
    A_ij = G_i⁻¹·G_j and the camera-side ones B_ij = X_CT_i·X_CT_j⁻¹ (all pairs i < j).
    """
    angles, axes, mismatches = [], [], []
    for i in range(len(G)):
        for j in range(i + 1, len(G)):
            A = G[i].rotation().inverse().multiply(G[j].rotation()).matrix()
            B = X_CT[i].rotation().multiply(X_CT[j].rotation().inverse()).matrix()
            angle_A = _angle_deg(A)
            angles.append(angle_A)
            mismatches.append(abs(angle_A - _angle_deg(B)))
            if angle_A >= min_rotation_deg:
                axes.append(_rotation_axis(A))
    largest = max(angles)
    if largest < min_rotation_deg:
        raise ValueError(
            f"degenerate motion: too little rotation; the largest relative rotation between the "
            f"{robot_name} poses is {largest:.2f} deg, need at least {min_rotation_deg:.1f} deg "
            "(tilt the end-effector about two different axes between poses)"
        )
    # Spread of the rotation axes about their dominant line: the largest angle between an axis
    # and the line (axes are taken up to sign).
    axes_ = np.asarray(axes)
    dominant = np.linalg.svd(axes_, full_matrices=False)[2][0]
    spread = math.degrees(math.acos(min(1.0, float(np.min(np.abs(axes_ @ dominant))))))
    if spread < MIN_AXIS_SPREAD_DEG:
        raise ValueError(
            f"degenerate motion: all relative rotations of the {robot_name} poses are about one "
            f"axis (axis spread {spread:.2f} deg < {MIN_AXIS_SPREAD_DEG:.1f} deg); "
            "rotate the end-effector about at least two non-parallel axes"
        )
    median_mismatch = float(np.median(mismatches))
    if median_mismatch > MAX_PAIRING_ANGLE_MISMATCH_DEG:
        raise ValueError(
            f"the robot and board poses do not pair up: relative rotation angles differ by "
            f"{median_mismatch:.1f} deg (median) between the {robot_name} and X_CT_list motions, "
            f"more than {MAX_PAIRING_ANGLE_MISMATCH_DEG:.1f} deg; are the lists in the same "
            "order and taken at the same instants?"
        )


def _mean_pose(poses: list[RigidTransform]) -> RigidTransform:
    R_mean = np.mean([X.rotation().matrix() for X in poses], axis=0)
    p_mean = np.mean([X.translation() for X in poses], axis=0)
    return RigidTransform(RotationMatrix.ProjectToRotationMatrix(R_mean), p_mean)


def _consistency(
    X: RigidTransform, G: list[RigidTransform], X_CT: list[RigidTransform]
) -> tuple[RigidTransform, np.ndarray, np.ndarray]:
    """The mean implied board pose and each pair's distance to it (mm, deg).

    The board pose each pair implies: X_RT_i = X_RE_i·X_EC·X_CT_i (eye-in-hand) or
    X_ET_i = X_ER_i·X_RC·X_CT_i (eye-to-hand); G_i is X_RE_i or X_ER_i.
    """
    implied = [G_i @ X @ X_CT_i for G_i, X_CT_i in zip(G, X_CT, strict=True)]
    X_board = _mean_pose(implied)
    translation_mm = np.array(
        [1000.0 * np.linalg.norm(Xi.translation() - X_board.translation()) for Xi in implied]
    )
    R_board_inv = X_board.rotation().inverse()
    rotation_deg = np.array(
        [_angle_deg(R_board_inv.multiply(Xi.rotation()).matrix()) for Xi in implied]
    )
    return X_board, translation_mm, rotation_deg


def _solve(
    setup: str,
    method_name: str,
    G: list[RigidTransform],
    X_CT: list[RigidTransform],
) -> HandEyeResult | None:
    try:
        R_c2g, t_c2g = cv2.calibrateHandEye(
            [X.rotation().matrix() for X in G],
            [X.translation().reshape(3, 1) for X in G],
            [X.rotation().matrix() for X in X_CT],
            [X.translation().reshape(3, 1) for X in X_CT],
            method=HAND_EYE_METHODS[method_name],
        )
    except cv2.error:
        return None
    R_c2g, t_c2g = np.asarray(R_c2g, float), np.asarray(t_c2g, float).ravel()
    if not (np.all(np.isfinite(R_c2g)) and np.all(np.isfinite(t_c2g))):
        return None
    if float(np.max(np.abs(R_c2g.T @ R_c2g - np.eye(3)))) > 1e-3 or np.linalg.det(R_c2g) <= 0:
        return None
    X = RigidTransform(RotationMatrix.ProjectToRotationMatrix(R_c2g), t_c2g)
    X_board, translation_mm, rotation_deg = _consistency(X, G, X_CT)
    return HandEyeResult(
        setup=setup,
        X=X,
        method=method_name,
        X_board=X_board,
        translation_residuals_mm=translation_mm,
        rotation_residuals_deg=rotation_deg,
        method_scores={},
    )


def _perturbed(X: RigidTransform, delta: np.ndarray) -> RigidTransform:
    """X with a rotation vector delta[:3] applied in its own frame and delta[3:] added [m]."""
    dR = RotationMatrix(cv2.Rodrigues(np.asarray(delta[:3], float).reshape(3, 1))[0])
    return RigidTransform(X.rotation() @ dR, X.translation() + delta[3:])


def _refine_by_reprojection(
    result: HandEyeResult, G: list[RigidTransform], detections: list[BoardDetection]
) -> HandEyeResult:
    """Refines X and X_board jointly by minimising every corner's reprojection error.

    Each view's board pose is predicted from the robot pose, X_CT_i = X⁻¹·G_i⁻¹·X_board, so the
    per-view PnP ambiguities (mostly the board's tilt) are averaged out through the robot's
    kinematics instead of being passed on to the closed-form solution (the "reprojection"
    refinement of e.g. Strobl & Hirzinger, IROS 2006; 12 unknowns, Levenberg–Marquardt).
    """
    G_inv = [G_i.inverse() for G_i in G]

    def residuals(delta: np.ndarray) -> np.ndarray:
        X_inv = _perturbed(result.X, delta[:6]).inverse()
        X_board = _perturbed(result.X_board, delta[6:])
        out = []
        for G_inv_i, det in zip(G_inv, detections, strict=True):
            X_CT = (X_inv @ G_inv_i @ X_board).GetAsMatrix4()
            rvec = cv2.Rodrigues(X_CT[:3, :3])[0]
            projected, _ = cv2.projectPoints(
                det.object_points, rvec, X_CT[:3, 3], det.intrinsics_matrix, det.distortion
            )
            out.append((projected.reshape(-1, 2) - det.image_points).ravel())
        return np.concatenate(out)

    solution = least_squares(residuals, np.zeros(12), method="lm", x_scale=1e-3)
    r = residuals(solution.x)
    rms = float(np.sqrt(np.mean(r.reshape(-1, 2) ** 2) * 2.0))
    if not (solution.success and math.isfinite(rms)) or rms > math.sqrt(
        np.mean(residuals(np.zeros(12)).reshape(-1, 2) ** 2) * 2.0
    ):
        return result  # the closed-form answer stays if the refinement did not improve it
    X = _perturbed(result.X, solution.x[:6])
    _, translation_mm, rotation_deg = _consistency(X, G, [d.X_CT for d in detections])
    return dc.replace(
        result,
        X=X,
        X_board=_perturbed(result.X_board, solution.x[6:]),
        translation_residuals_mm=translation_mm,
        rotation_residuals_deg=rotation_deg,
        refined=True,
        reprojection_rms_px=rms,
    )


def _calibrate(
    *, setup: str, X_RE_list, X_CT_list, method: str, refine: bool, min_rotation_deg: float
) -> HandEyeResult:
    X_RE = _pose_list(X_RE_list, "X_RE_list")
    X_CT = _pose_list(X_CT_list, "X_CT_list")
    if len(X_RE) != len(X_CT):
        raise ValueError(
            f"X_RE_list and X_CT_list must pair up pose by pose; got {len(X_RE)} robot poses "
            f"and {len(X_CT)} board poses"
        )
    if len(X_RE) < 3:
        raise ValueError(
            f"hand–eye calibration needs at least 3 pose pairs (two relative motions), got "
            f"{len(X_RE)}; 10–20 well-spread poses are usual"
        )
    if not isinstance(method, str) or method.lower() not in (*HAND_EYE_METHODS, "all"):
        raise ValueError(
            f"method: unknown hand–eye method {method!r}; one of "
            f"{', '.join((*HAND_EYE_METHODS, 'all'))}"
        )
    if not (math.isfinite(min_rotation_deg) and min_rotation_deg > 0.0):
        raise ValueError(f"min_rotation_deg: expected a positive angle, got {min_rotation_deg}")
    method = method.lower()
    # OpenCV solves for the camera in the "gripper" frame from gripper-to-base poses; for the
    # eye-to-hand setup its docs say to pass base-to-gripper poses instead, and the result is then
    # the camera in the base frame.
    G = X_RE if setup == "eye_in_hand" else [X.inverse() for X in X_RE]
    _check_motion(G, X_CT, robot_name="X_RE_list", min_rotation_deg=min_rotation_deg)
    names = list(HAND_EYE_METHODS) if method == "all" else [method]
    results = [r for r in (_solve(setup, n, G, X_CT) for n in names) if r is not None]
    if not results:
        raise ValueError(
            f"cv2.calibrateHandEye ({', '.join(names)}) found no valid solution for these "
            f"{len(X_RE)} pose pairs"
        )
    scores = {r.method: r.score for r in results}
    best = dc.replace(min(results, key=lambda r: r.score), method_scores=scores)
    if refine and all(isinstance(d, BoardDetection) for d in X_CT_list):
        best = _refine_by_reprojection(best, G, list(X_CT_list))
    return best


def calibrate_eye_in_hand(
    *,
    X_RE_list,
    X_CT_list,
    method: str = "tsai",
    refine: bool = False,
    min_rotation_deg: float = MIN_ROTATION_DEG,
) -> HandEyeResult:
    """Calibrates a camera C carried by the end-effector E against a board T fixed in the base R.

    Returns a ``HandEyeResult`` whose ``X`` is X_EC and whose ``X_board`` is X_RT.

    ``X_RE_list`` are the end-effector poses in the robot base (forward kinematics) and
    ``X_CT_list`` the board poses detected at the same instants, pair by pair: RigidTransforms,
    4×4 matrices, or the ``BoardDetection``s of ``detect_charuco_board``. ``method`` is one of
    ``"tsai"``, ``"park"``, ``"horaud"``, ``"andreff"``, ``"daniilidis"`` (OpenCV's closed-form
    solvers) or ``"all"`` (every solver, keeping the one with the smallest residual score).
    With ``refine=True`` and ``X_CT_list`` holding ``BoardDetection``s, the closed-form answer
    is then refined by minimising the corners' reprojection error over all views, trusting the
    robot poses exactly (see ``HandEyeResult.refined``). In this package's synthetic tests
    (10 views, D455 at 640×480) that cuts the error about tenfold, to ~0.1 mm / 0.01°, when the
    robot poses are exact or within 0.1 mm / 0.01°, but with 0.3 mm / 0.03° of robot pose error
    it can be worse than the closed form (eye-in-hand: median 1.6 mm / 0.3° against
    0.8 mm / 0.09°), so it is off by default; compare both on your data.

    Raises ``ValueError`` for fewer than 3 pairs, lists of different lengths, non-finite or
    non-rigid poses, degenerate motion (less than ``min_rotation_deg`` of rotation, or all
    rotations about one axis), lists that do not pair up, or an unknown method.
    """
    return _calibrate(
        setup="eye_in_hand",
        X_RE_list=X_RE_list,
        X_CT_list=X_CT_list,
        method=method,
        refine=refine,
        min_rotation_deg=min_rotation_deg,
    )


def calibrate_eye_to_hand(
    *,
    X_RE_list,
    X_CT_list,
    method: str = "tsai",
    refine: bool = False,
    min_rotation_deg: float = MIN_ROTATION_DEG,
) -> HandEyeResult:
    """Calibrates a fixed camera C against a board T carried by the end-effector E.

    Returns a ``HandEyeResult`` whose ``X`` is X_RC (the paper's T_c→r) and whose ``X_board`` is
    X_ET. The robot poses are inverted (X_ER = X_RE⁻¹) before ``cv2.calibrateHandEye``, as
    OpenCV documents for this setup. Arguments, refinement and errors as for
    ``calibrate_eye_in_hand``.
    """
    return _calibrate(
        setup="eye_to_hand",
        X_RE_list=X_RE_list,
        X_CT_list=X_CT_list,
        method=method,
        refine=refine,
        min_rotation_deg=min_rotation_deg,
    )
