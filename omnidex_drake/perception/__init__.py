"""Perception: camera intrinsics and depth images (``camera``), an object's pose and metric
scale from one depth image and its mesh (``object_pose``), hand–eye calibration from ChArUco
board views (``hand_eye``), and the frame chain of the human-to-robot transfer (``transfer``)."""

from omnidex_drake.perception.camera import (
    CameraIntrinsics,
    depth_to_points,
    from_camera_config,
    load_depth_png,
    load_intrinsics,
)
from omnidex_drake.perception.hand_eye import (
    HAND_EYE_METHODS,
    BoardDetection,
    CharucoBoardConfig,
    HandEyeResult,
    calibrate_eye_in_hand,
    calibrate_eye_to_hand,
    detect_charuco_board,
)
from omnidex_drake.perception.object_pose import (
    ObjectPoseEstimate,
    PoseEstimationConfig,
    approximate_mesh_from_depth,
    estimate_object_pose,
    pose_error,
)
from omnidex_drake.perception.transfer import (
    as_rigid_transform,
    hand_in_object,
    robot_hand_pose,
    transfer_grasp,
)

__all__ = [
    "HAND_EYE_METHODS",
    "BoardDetection",
    "CameraIntrinsics",
    "CharucoBoardConfig",
    "HandEyeResult",
    "ObjectPoseEstimate",
    "PoseEstimationConfig",
    "approximate_mesh_from_depth",
    "as_rigid_transform",
    "calibrate_eye_in_hand",
    "calibrate_eye_to_hand",
    "depth_to_points",
    "detect_charuco_board",
    "estimate_object_pose",
    "from_camera_config",
    "hand_in_object",
    "load_depth_png",
    "load_intrinsics",
    "pose_error",
    "robot_hand_pose",
    "transfer_grasp",
]
