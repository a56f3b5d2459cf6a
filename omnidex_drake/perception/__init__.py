"""Perception: camera intrinsics and depth images (``camera``), an object's pose and metric
scale from one depth image and its mesh (``object_pose``), hand–eye calibration from ChArUco
board views (``hand_eye``), the frame chain of the human-to-robot transfer (``transfer``), and
the clients of external vision services and importers of their saved outputs (``hamer_client``,
``pose_service``, ``service_files``). The pose in a generated image (``silhouette_pose``) and
the hand–object depth alignment (``hand_alignment``) are imported from their modules."""

import importlib

# name → the submodule that defines it; imported on first use (PEP 562), so that importing one
# light submodule (e.g. perception.camera) does not load open3d and the service clients
_EXPORTS = {
    "CameraIntrinsics": "camera",
    "depth_to_points": "camera",
    "from_camera_config": "camera",
    "load_depth_png": "camera",
    "load_intrinsics": "camera",
    "HamerClient": "hamer_client",
    "HamerClientConfig": "hamer_client",
    "HamerHandEstimate": "hamer_client",
    "HandBox": "hamer_client",
    "HAND_EYE_METHODS": "hand_eye",
    "BoardDetection": "hand_eye",
    "CharucoBoardConfig": "hand_eye",
    "HandEyeResult": "hand_eye",
    "calibrate_eye_in_hand": "hand_eye",
    "calibrate_eye_to_hand": "hand_eye",
    "detect_charuco_board": "hand_eye",
    "ObjectPoseEstimate": "object_pose",
    "PoseEstimationConfig": "object_pose",
    "approximate_mesh_from_depth": "object_pose",
    "estimate_object_pose": "object_pose",
    "pose_error": "object_pose",
    "FoundationPoseClient": "pose_service",
    "FoundationPoseConfig": "pose_service",
    "MegaPoseClient": "pose_service",
    "MegaPoseConfig": "pose_service",
    "PoseEstimate": "pose_service",
    "ServiceFileError": "service_files",
    "load_foundationpose_pose": "service_files",
    "load_foundationpose_poses": "service_files",
    "load_hamer_hands": "service_files",
    "load_megapose_object_data": "service_files",
    "load_omnidexgrasp_hand_params": "service_files",
    "load_omnidexgrasp_pose_est": "service_files",
    "save_hamer_hands": "service_files",
    "as_rigid_transform": "transfer",
    "hand_in_object": "transfer",
    "robot_hand_pose": "transfer",
    "transfer_grasp": "transfer",
}


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])


__all__ = [
    "FoundationPoseClient",
    "FoundationPoseConfig",
    "HamerClient",
    "HamerClientConfig",
    "HamerHandEstimate",
    "HandBox",
    "MegaPoseClient",
    "MegaPoseConfig",
    "PoseEstimate",
    "ServiceFileError",
    "load_foundationpose_pose",
    "load_foundationpose_poses",
    "load_hamer_hands",
    "load_megapose_object_data",
    "load_omnidexgrasp_hand_params",
    "load_omnidexgrasp_pose_est",
    "save_hamer_hands",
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
