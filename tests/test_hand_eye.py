"""Hand–eye calibration (issue 5, item 6): ChArUco detection on synthetic images and AX = XB.

The synthetic views are made by projecting the printable board image into a RealSense D455
colour camera (640×480, pinhole) with ``cv2.warpPerspective`` at 4× resolution, averaging down
to 640×480 (anti-aliasing) and adding pixel noise; the real ``detect_charuco_board`` then runs on
those images, so the calibration sees genuine detection noise, not the ground-truth poses.
"""

import math

import cv2
import numpy as np
import pytest
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

from omnidex_drake.perception.hand_eye import (
    HAND_EYE_METHODS,
    BoardDetection,
    CharucoBoardConfig,
    HandEyeResult,
    calibrate_eye_in_hand,
    calibrate_eye_to_hand,
    detect_charuco_board,
)

# RealSense D455 colour stream, 640×480, factory intrinsics of one unit
# (/work/shared/reference/models_and_hardware.md §6: fx / fy = 379.5 / 379.2, pp = 319.9, 242.0).
WIDTH, HEIGHT = 640, 480
K = np.array([[379.5, 0.0, 319.9], [0.0, 379.2, 242.0], [0.0, 0.0, 1.0]])
# The same unit's colour distortion (Brown–Conrady k1, k2, p1, p2, k3), same source.
D455_DISTORTION = np.array([-0.056522, 0.068801, -0.000717, -0.000025, -0.022386])

BOARD = CharucoBoardConfig()  # 7×5 squares of 35 mm, 26 mm DICT_5X5_100 markers
PIXELS_PER_SQUARE = 100
SUPERSAMPLE = 4
PIXEL_NOISE = 2.0  # grey levels (of 255), Gaussian
N_VIEWS = 10

# Accuracy the calibration must reach from the 10 views (the requirement).
MAX_TRANSLATION_ERROR_M = 0.002
MAX_ROTATION_ERROR_DEG = 0.5

BOARD_IMAGE = BOARD.board_image(PIXELS_PER_SQUARE)
BOARD_SIZE = np.array([BOARD.squares_x, BOARD.squares_y]) * BOARD.square_length_m
BOARD_CENTRE_T = np.array([BOARD_SIZE[0] / 2, BOARD_SIZE[1] / 2, 0.0])
BOARD_OUTLINE_T = np.array(
    [
        [0.0, 0.0, 0.0],
        [BOARD_SIZE[0], 0, 0],
        [BOARD_SIZE[0], BOARD_SIZE[1], 0],
        [0, BOARD_SIZE[1], 0],
    ]
)


def _board_pixels_to_T() -> np.ndarray:
    """3×3 map from board-image pixel (u, v, 1) to board point (x, y, 1) (see board_image)."""
    s, p, m = BOARD.square_length_m, PIXELS_PER_SQUARE, PIXELS_PER_SQUARE // 2
    return np.array([[s / p, 0.0, (0.5 - m) * s / p], [0.0, s / p, (0.5 - m) * s / p], [0, 0, 1]])


def render_view(X_CT: RigidTransform, rng: np.random.Generator) -> np.ndarray:
    """The 640×480 8-bit image of the board at X_CT (grey background, mild noise)."""
    ss = SUPERSAMPLE
    K_hi = K.copy()
    K_hi[:2] *= ss
    K_hi[0, 2] = ss * (K[0, 2] + 0.5) - 0.5  # pixel-centre convention at ss× resolution
    K_hi[1, 2] = ss * (K[1, 2] + 0.5) - 0.5
    M = X_CT.GetAsMatrix4()
    H = K_hi @ np.column_stack([M[:3, 0], M[:3, 1], M[:3, 3]]) @ _board_pixels_to_T()
    big = cv2.warpPerspective(
        BOARD_IMAGE, H, (WIDTH * ss, HEIGHT * ss), flags=cv2.INTER_LINEAR, borderValue=110
    )
    image = cv2.resize(big, (WIDTH, HEIGHT), interpolation=cv2.INTER_AREA).astype(float)
    image += rng.normal(0.0, PIXEL_NOISE, image.shape)
    return np.clip(np.round(image), 0, 255).astype(np.uint8)


def board_fully_visible(X_CT: RigidTransform, *, margin_px: float = 15.0) -> bool:
    """The whole board lies in the image, in front of the camera, seen at most 50° off-normal."""
    p_C = np.array([X_CT @ p for p in BOARD_OUTLINE_T])
    if np.any(p_C[:, 2] < 0.2):
        return False
    uv = (K @ p_C.T).T
    uv = uv[:, :2] / uv[:, 2:]
    inside = (uv[:, 0] > margin_px) & (uv[:, 0] < WIDTH - margin_px)
    inside &= (uv[:, 1] > margin_px) & (uv[:, 1] < HEIGHT - margin_px)
    # The board's printed face looks along −z_T; the camera must be on that side.
    centre_C = X_CT @ BOARD_CENTRE_T
    normal_C = -X_CT.rotation().matrix()[:, 2]
    cos_view = float(-normal_C @ centre_C / np.linalg.norm(centre_C))
    return bool(np.all(inside)) and cos_view > math.cos(math.radians(50.0))


def look_at(p_from: np.ndarray, p_to: np.ndarray, *, roll: float, up=(0.0, 0.0, 1.0)):
    """Rotation of a camera at p_from looking at p_to (+z forward, +y down), rolled by ``roll``."""
    z = (p_to - p_from) / np.linalg.norm(p_to - p_from)
    up_ = np.asarray(up, float)
    y = -(up_ - (up_ @ z) * z)
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    return RotationMatrix(np.column_stack([x, y, z])) @ RotationMatrix.MakeZRotation(roll)


def pose_error(X_true: RigidTransform, X_est: RigidTransform) -> tuple[float, float]:
    """(translation error [m], rotation error [deg])."""
    dX = X_true.inverse() @ X_est
    return float(np.linalg.norm(dX.translation())), math.degrees(
        dX.rotation().ToAngleAxis().angle()
    )


def random_rpy(rng: np.random.Generator, max_deg: float) -> RotationMatrix:
    return RotationMatrix(RollPitchYaw(np.radians(rng.uniform(-max_deg, max_deg, 3))))


# ----- the two synthetic calibration sessions (Kinova Gen3 workspace, base frame R, z up) ---------

# Eye-to-hand: a D455 on a tripod 0.5 m from the workspace, looking at it from the front, and the
# board screwed onto the Gen3's tool flange (printed face along +z_E, 12 mm stand-off).
P_RC_EYE_TO_HAND = np.array([0.95, 0.10, 0.50])
WORKSPACE_CENTRE = np.array([0.50, 0.0, 0.25])  # reachable for the Gen3 (reach 0.9 m)
X_RC_TRUE = RigidTransform(
    look_at(P_RC_EYE_TO_HAND, WORKSPACE_CENTRE, roll=math.radians(3.0)), P_RC_EYE_TO_HAND
)
R_ET = RotationMatrix(RollPitchYaw(math.pi, 0.0, math.pi / 2))  # z_T = −z_E: face out of flange
X_ET_TRUE = RigidTransform(R_ET, np.array([0.0, 0.0, 0.012]) - R_ET @ BOARD_CENTRE_T)

# Eye-in-hand: a D455 on the Gen3's wrist (5.5 cm off the flange axis, 3 cm forward, looking
# along the tool axis with a small mounting tilt) and the board lying flat on the table.
X_EC_TRUE = RigidTransform(
    RollPitchYaw(math.radians(2.0), math.radians(-3.0), math.radians(90.0)), [0.0, -0.055, 0.03]
)
R_RT = RotationMatrix(RollPitchYaw(math.pi, 0.0, 0.3))  # z_T = −z_R: printed face up
BOARD_CENTRE_R = np.array([0.55, 0.05, 0.0])
X_RT_TRUE = RigidTransform(R_RT, BOARD_CENTRE_R - R_RT @ BOARD_CENTRE_T)


def eye_to_hand_robot_poses(rng, n=N_VIEWS) -> list[RigidTransform]:
    """End-effector poses over a 30 cm box with ±30° rotations that keep the board in view."""
    R_RE_nominal = X_RC_TRUE.rotation() @ R_ET.inverse()  # board squarely facing the camera
    poses = []
    while len(poses) < n:
        X_RE = RigidTransform(
            R_RE_nominal @ random_rpy(rng, 30.0), WORKSPACE_CENTRE + rng.uniform(-0.15, 0.15, 3)
        )
        if board_fully_visible(X_RC_TRUE.inverse() @ X_RE @ X_ET_TRUE):
            poses.append(X_RE)
    return poses


def eye_in_hand_robot_poses(rng, n=N_VIEWS) -> list[RigidTransform]:
    """Wrist-camera poses 0.32–0.45 m over the board, ±15 cm sideways, rolled ±30°."""
    poses = []
    while len(poses) < n:
        p_RC = BOARD_CENTRE_R + np.array(
            [rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(0.32, 0.45)]
        )
        target = BOARD_CENTRE_R + np.append(rng.uniform(-0.05, 0.05, 2), 0.0)
        R_RC = look_at(p_RC, target, roll=rng.uniform(-math.pi / 6, math.pi / 6), up=(1, 0, 0))
        X_RC = RigidTransform(R_RC, p_RC)
        if board_fully_visible(X_RC.inverse() @ X_RT_TRUE):
            poses.append(X_RC @ X_EC_TRUE.inverse())
    return poses


def detect_views(X_CT_true_list, rng) -> list[BoardDetection]:
    return [
        detect_charuco_board(image=render_view(X_CT, rng), board=BOARD, intrinsics_matrix=K)
        for X_CT in X_CT_true_list
    ]


@pytest.fixture(scope="module")
def eye_to_hand_session():
    rng = np.random.default_rng(20240605)
    X_RE_list = eye_to_hand_robot_poses(rng)
    X_CT_true = [X_RC_TRUE.inverse() @ X_RE @ X_ET_TRUE for X_RE in X_RE_list]
    detections = detect_views(X_CT_true, rng)
    return X_RE_list, [d.X_CT for d in detections], X_CT_true, detections


@pytest.fixture(scope="module")
def eye_in_hand_session():
    rng = np.random.default_rng(777)
    X_RE_list = eye_in_hand_robot_poses(rng)
    X_CT_true = [(X_RE @ X_EC_TRUE).inverse() @ X_RT_TRUE for X_RE in X_RE_list]
    detections = detect_views(X_CT_true, rng)
    return X_RE_list, [d.X_CT for d in detections], X_CT_true, detections


# ----- the board -----


def test_board_config_loads_from_yaml_and_makes_a_printable_board():
    cfg = yaml_load_typed(
        schema=CharucoBoardConfig,
        data="squares_x: 9\nsquares_y: 6\nsquare_length_m: 0.03\ndictionary: DICT_4X4_50\n",
    )
    assert (cfg.squares_x, cfg.squares_y, cfg.square_length_m) == (9, 6, 0.03)
    assert cfg.marker_length_m == CharucoBoardConfig().marker_length_m  # defaulted
    assert yaml_load_typed(schema=CharucoBoardConfig, data=yaml_dump_typed(cfg)) == cfg
    board = cfg.make_board()
    assert board.getChessboardSize() == (9, 6)
    assert len(board.getIds()) == 9 * 6 // 2
    image = cfg.board_image(40, margin_px=10)
    assert image.dtype == np.uint8 and image.shape == (6 * 40 + 20, 9 * 40 + 20)
    # The documented pixel ↔ board mapping: square (0, 0) is black and starts at the margin.
    assert image[10 + 20, 10 + 20] == 0 and image[5, 5] == 255 and image[10 + 20, 10 + 42] == 255


@pytest.mark.parametrize(
    "field, value, match",
    [
        ("squares_x", 1, "squares_x"),
        ("square_length_m", -0.01, "square_length_m"),
        ("marker_length_m", 0.05, "marker_length_m"),
        ("dictionary", "DICT_9X9_1", "unknown ArUco dictionary"),
        ("dictionary", "DICT_4X4_50", "holds 50 markers"),
    ],
)
def test_board_config_rejects_bad_fields(field, value, match):
    kwargs = {field: value}
    if match == "holds 50 markers":
        kwargs.update(squares_x=12, squares_y=10)
    with pytest.raises(ValueError, match=match):
        CharucoBoardConfig(**kwargs).make_board()


# ----- detection on images -----


def test_detection_recovers_the_board_pose_from_an_image(eye_to_hand_session):
    _, X_CT_measured, X_CT_true, detections = eye_to_hand_session
    for X_meas, X_true, det in zip(X_CT_measured, X_CT_true, detections, strict=True):
        assert det.num_corners >= 12  # of 24 inner corners
        assert det.reprojection_rms_px < 0.5
        assert det.image_points.shape == (det.num_corners, 2)
        assert det.object_points.shape == (det.num_corners, 3)
        dp, dR = pose_error(X_true, X_meas)
        assert dp < 0.003 and dR < 0.6, (dp, dR)
    errors = np.array([pose_error(t, m) for t, m in zip(X_CT_true, X_CT_measured, strict=True)])
    assert np.median(errors[:, 0]) < 0.001 and np.median(errors[:, 1]) < 0.25


def test_detection_accepts_colour_images_and_uses_the_distortion():
    rng = np.random.default_rng(5)
    X_CT = RigidTransform(RollPitchYaw(0.3, -0.2, 0.1), [-0.13, -0.09, 0.5])
    gray = render_view(X_CT, rng)
    det_gray = detect_charuco_board(image=gray, board=BOARD, intrinsics_matrix=K)
    bgr = cv2.cvtColor(gray, cv2.COLOR_GRAY2BGR)
    det_bgr = detect_charuco_board(image=bgr, board=BOARD, intrinsics_matrix=K, distortion=None)
    assert pose_error(det_gray.X_CT, det_bgr.X_CT)[0] < 1e-6
    # The image is distortion-free: claiming the D455's distortion must shift the pose.
    det_dist = detect_charuco_board(
        image=bgr, board=BOARD, intrinsics_matrix=K, distortion=D455_DISTORTION
    )
    assert det_dist.reprojection_rms_px < 0.5  # the pose absorbs part of it, not all
    assert pose_error(X_CT, det_dist.X_CT)[0] > 2 * pose_error(X_CT, det_gray.X_CT)[0]


def test_detection_fails_clearly_without_a_board():
    rng = np.random.default_rng(1)
    noise = rng.integers(0, 256, (HEIGHT, WIDTH), dtype=np.uint8)
    with pytest.raises(ValueError, match="found 0 ChArUco corners"):
        detect_charuco_board(image=noise, board=BOARD, intrinsics_matrix=K)
    blank = np.full((HEIGHT, WIDTH, 3), 200, np.uint8)
    with pytest.raises(ValueError, match="is the board in view"):
        detect_charuco_board(image=blank, board=BOARD, intrinsics_matrix=K)


def test_detection_fails_clearly_for_the_wrong_board():
    rng = np.random.default_rng(2)
    image = render_view(RigidTransform([-0.12, -0.09, 0.45]), rng)
    wrong = CharucoBoardConfig(dictionary="DICT_4X4_50")
    with pytest.raises(ValueError, match="found 0 ChArUco corners"):
        detect_charuco_board(image=image, board=wrong, intrinsics_matrix=K)


def test_detection_rejects_bad_images_and_intrinsics():
    image = render_view(RigidTransform([-0.12, -0.09, 0.45]), np.random.default_rng(3))
    with pytest.raises(ValueError, match="8-bit"):
        detect_charuco_board(image=image.astype(np.float32), board=BOARD, intrinsics_matrix=K)
    with pytest.raises(ValueError, match="8-bit"):
        detect_charuco_board(image=image.astype(np.uint16) * 256, board=BOARD, intrinsics_matrix=K)
    with pytest.raises(ValueError, match="shape"):
        detect_charuco_board(image=image[:, :, None].repeat(2, 2), board=BOARD, intrinsics_matrix=K)
    with pytest.raises(ValueError, match="intrinsics_matrix"):
        detect_charuco_board(image=image, board=BOARD, intrinsics_matrix=np.eye(4))
    with pytest.raises(ValueError, match="distortion"):
        detect_charuco_board(image=image, board=BOARD, intrinsics_matrix=K, distortion=[0.1, 0.2])


# ----- calibration -----


def test_eye_to_hand_recovers_the_camera_pose(eye_to_hand_session):
    X_RE_list, X_CT_list, _, detections = eye_to_hand_session
    # The robot poses span the ~30 cm workspace and the ±30° rotations asked for.
    p = np.array([X.translation() for X in X_RE_list])
    assert np.all(np.ptp(p, axis=0) > 0.15)
    # Closed form (Tsai) from the detected board poses.
    result = calibrate_eye_to_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list)
    assert isinstance(result, HandEyeResult)
    assert (result.setup, result.name, result.method) == ("eye_to_hand", "X_RC", "tsai")
    assert not result.refined and result.reprojection_rms_px is None
    dp, dR = pose_error(X_RC_TRUE, result.X)
    assert dp < MAX_TRANSLATION_ERROR_M and dR < MAX_ROTATION_ERROR_DEG, (dp, dR)
    # The implied board-on-flange pose is recovered too, and the residuals are reported.
    dp_board, dR_board = pose_error(X_ET_TRUE, result.X_board)
    assert dp_board < MAX_TRANSLATION_ERROR_M and dR_board < MAX_ROTATION_ERROR_DEG
    assert result.translation_residuals_mm.shape == (N_VIEWS,)
    assert result.rotation_residuals_deg.shape == (N_VIEWS,)
    assert 0.0 < result.mean_translation_mm <= result.max_translation_mm < 5.0
    assert 0.0 < result.mean_rotation_deg <= result.max_rotation_deg < 1.0
    assert "X_RC" in result.summary() and "mm" in result.summary()


def test_eye_in_hand_recovers_the_camera_mount(eye_in_hand_session):
    X_RE_list, _, _, detections = eye_in_hand_session
    p = np.array([X.translation() for X in X_RE_list])
    assert np.all(np.ptp(p[:, :2], axis=0) > 0.15)
    # BoardDetections are accepted in place of poses.
    result = calibrate_eye_in_hand(X_RE_list=X_RE_list, X_CT_list=detections, method="park")
    assert (result.setup, result.name, result.method) == ("eye_in_hand", "X_EC", "park")
    assert not result.refined
    dp, dR = pose_error(X_EC_TRUE, result.X)
    assert dp < MAX_TRANSLATION_ERROR_M and dR < MAX_ROTATION_ERROR_DEG, (dp, dR)
    dp_board, dR_board = pose_error(X_RT_TRUE, result.X_board)
    assert dp_board < MAX_TRANSLATION_ERROR_M and dR_board < MAX_ROTATION_ERROR_DEG
    assert 0.0 < result.mean_translation_mm <= result.max_translation_mm < 5.0


@pytest.mark.parametrize("setup", ["eye_to_hand", "eye_in_hand"])
def test_reprojection_refinement_sharpens_exact_kinematics(
    setup, eye_to_hand_session, eye_in_hand_session
):
    session, calibrate, X_true, X_board_true = {
        "eye_to_hand": (eye_to_hand_session, calibrate_eye_to_hand, X_RC_TRUE, X_ET_TRUE),
        "eye_in_hand": (eye_in_hand_session, calibrate_eye_in_hand, X_EC_TRUE, X_RT_TRUE),
    }[setup]
    X_RE_list, X_CT_list, _, detections = session
    closed = calibrate(X_RE_list=X_RE_list, X_CT_list=detections)
    refined = calibrate(X_RE_list=X_RE_list, X_CT_list=detections, refine=True)
    assert refined.refined and 0.0 < refined.reprojection_rms_px < 0.3
    assert "reprojection-refined" in refined.summary()
    dp_c, dR_c = pose_error(X_true, closed.X)
    dp, dR = pose_error(X_true, refined.X)
    assert dp < 0.5e-3 and dR < 0.1, (dp, dR)
    assert dp < dp_c / 2 and dR < dR_c
    assert pose_error(X_board_true, refined.X_board)[0] < 0.5e-3
    # Poses alone carry no corners: nothing to refine.
    assert not calibrate(X_RE_list=X_RE_list, X_CT_list=X_CT_list, refine=True).refined


def test_calibration_tolerates_robot_kinematic_noise(eye_to_hand_session, eye_in_hand_session):
    """An assumed 0.3 mm / 0.03° (1 σ) error on the reported end-effector poses (an assumption
    for a calibrated 7-DoF arm, not a datasheet number) keeps both setups within the bounds."""
    rng = np.random.default_rng(11)

    def noisy(X_RE_list):
        return [
            X
            @ RigidTransform(
                RotationMatrix(RollPitchYaw(np.radians(rng.normal(0, 0.03, 3)))),
                rng.normal(0, 0.3e-3, 3),
            )
            for X in X_RE_list
        ]

    for session, calibrate, X_true in (
        (eye_to_hand_session, calibrate_eye_to_hand, X_RC_TRUE),
        (eye_in_hand_session, calibrate_eye_in_hand, X_EC_TRUE),
    ):
        X_RE_list, _, _, detections = session
        result = calibrate(X_RE_list=noisy(X_RE_list), X_CT_list=detections)
        dp, dR = pose_error(X_true, result.X)
        assert dp < MAX_TRANSLATION_ERROR_M and dR < MAX_ROTATION_ERROR_DEG, (dp, dR)


def test_4x4_matrices_give_the_same_calibration(eye_in_hand_session):
    X_RE_list, X_CT_list, _, _ = eye_in_hand_session
    a = calibrate_eye_in_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list)
    b = calibrate_eye_in_hand(
        X_RE_list=np.array([X.GetAsMatrix4() for X in X_RE_list]),
        X_CT_list=[X.GetAsMatrix4() for X in X_CT_list],
    )
    assert pose_error(a.X, b.X)[0] < 1e-9


def test_method_all_keeps_the_solver_with_the_smallest_residual(eye_to_hand_session):
    X_RE_list, X_CT_list, _, _ = eye_to_hand_session
    best = calibrate_eye_to_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list, method="ALL")
    assert set(best.method_scores) == set(HAND_EYE_METHODS)
    assert best.method_scores[best.method] == min(best.method_scores.values())
    for name in HAND_EYE_METHODS:
        single = calibrate_eye_to_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list, method=name)
        assert single.score == pytest.approx(best.method_scores[name])
        assert single.score >= best.score
        dp, dR = pose_error(X_RC_TRUE, single.X)
        assert dp < 0.005 and dR < 1.0, (name, dp, dR)
    dp, dR = pose_error(X_RC_TRUE, best.X)
    assert dp < MAX_TRANSLATION_ERROR_M and dR < MAX_ROTATION_ERROR_DEG


def test_residuals_point_at_a_bad_pair(eye_to_hand_session):
    X_RE_list, X_CT_list, _, _ = eye_to_hand_session
    bad = list(X_RE_list)
    bad[4] = RigidTransform(bad[4].rotation(), bad[4].translation() + [0.0, 0.015, 0.0])
    clean = calibrate_eye_to_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list)
    result = calibrate_eye_to_hand(X_RE_list=bad, X_CT_list=X_CT_list)
    assert int(np.argmax(result.translation_residuals_mm)) == 4
    assert result.max_translation_mm > 3 * clean.max_translation_mm


def test_wrong_setup_shows_in_the_residuals(eye_to_hand_session):
    X_RE_list, X_CT_list, _, _ = eye_to_hand_session
    right = calibrate_eye_to_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list)
    wrong = calibrate_eye_in_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list)
    assert wrong.mean_translation_mm > 20 * right.mean_translation_mm


# ----- bad inputs -----


def _exact_eye_in_hand_pairs(X_RE_list):
    return [(X_RE @ X_EC_TRUE).inverse() @ X_RT_TRUE for X_RE in X_RE_list]


def test_calibration_rejects_bad_inputs(eye_in_hand_session):
    X_RE_list, X_CT_list, _, _ = eye_in_hand_session
    with pytest.raises(ValueError, match="at least 3 pose pairs"):
        calibrate_eye_in_hand(X_RE_list=X_RE_list[:2], X_CT_list=X_CT_list[:2])
    with pytest.raises(ValueError, match="10 robot poses and 9 board poses"):
        calibrate_eye_to_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list[:9])
    nan = X_RE_list[3].GetAsMatrix4()
    nan[0, 3] = np.nan
    with pytest.raises(ValueError, match=r"X_RE_list\[3\].*non-finite"):
        calibrate_eye_in_hand(X_RE_list=[*X_RE_list[:3], nan], X_CT_list=X_CT_list[:4])
    scaled = X_CT_list[1].GetAsMatrix4()
    scaled[:3, :3] *= 1.01
    with pytest.raises(ValueError, match=r"X_CT_list\[1\].*not orthonormal"):
        calibrate_eye_in_hand(
            X_RE_list=X_RE_list[:3], X_CT_list=[X_CT_list[0], scaled, X_CT_list[2]]
        )
    mirrored = np.diag([1.0, 1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match=r"X_RE_list\[0\].*reflection"):
        calibrate_eye_in_hand(X_RE_list=[mirrored, *X_RE_list[1:3]], X_CT_list=X_CT_list[:3])
    with pytest.raises(ValueError, match="expected a list"):
        calibrate_eye_in_hand(X_RE_list=X_RE_list[0], X_CT_list=X_CT_list)
    with pytest.raises(ValueError, match="unknown hand–eye method"):
        calibrate_eye_in_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list, method="svd")
    with pytest.raises(ValueError, match="do not pair up"):
        calibrate_eye_in_hand(X_RE_list=X_RE_list, X_CT_list=X_CT_list[::-1])


def test_calibration_rejects_degenerate_motion():
    X_RE_0 = RigidTransform(RollPitchYaw(math.pi, 0.0, 0.0), [0.45, 0.05, 0.5])
    # Pure translations: no rotation at all.
    X_RE_list = [
        RigidTransform(X_RE_0.rotation(), X_RE_0.translation() + d)
        for d in ([0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0.05, 0.05, -0.05])
    ]
    with pytest.raises(ValueError, match="too little rotation"):
        calibrate_eye_in_hand(X_RE_list=X_RE_list, X_CT_list=_exact_eye_in_hand_pairs(X_RE_list))
    # A 3° wiggle is below the default minimum.
    X_RE_list = [
        X_RE_0 @ RigidTransform(RollPitchYaw(math.radians(a), 0, 0), [0.0, a / 100, 0])
        for a in (0.0, 1.5, 3.0)
    ]
    with pytest.raises(ValueError, match="too little rotation"):
        calibrate_eye_in_hand(X_RE_list=X_RE_list, X_CT_list=_exact_eye_in_hand_pairs(X_RE_list))
    # Large rotations, but all about the tool axis.
    X_RE_list = [
        X_RE_0 @ RigidTransform(RotationMatrix.MakeZRotation(math.radians(a)), [0.01 * i, 0, 0])
        for i, a in enumerate((0.0, 20.0, -25.0, 40.0, 10.0))
    ]
    for calibrate in (calibrate_eye_in_hand, calibrate_eye_to_hand):
        with pytest.raises(ValueError, match="about one axis"):
            calibrate(X_RE_list=X_RE_list, X_CT_list=_exact_eye_in_hand_pairs(X_RE_list))
    # Two rotation axes make it well posed; the exact data give an exact answer.
    X_RE_list.append(X_RE_0 @ RigidTransform(RotationMatrix.MakeXRotation(0.4), [0.0, 0.05, 0]))
    result = calibrate_eye_in_hand(
        X_RE_list=X_RE_list, X_CT_list=_exact_eye_in_hand_pairs(X_RE_list)
    )
    dp, dR = pose_error(X_EC_TRUE, result.X)
    assert dp < 1e-6 and dR < 1e-4
    assert result.max_translation_mm < 1e-3
