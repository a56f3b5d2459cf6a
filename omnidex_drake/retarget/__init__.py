"""Human → robot hand retargeting (copy-init, then a Drake InverseKinematics program)."""

from omnidex_drake.retarget.copy_init import copy_init
from omnidex_drake.retarget.grasp_balance import GraspBalance, grasp_balance
from omnidex_drake.retarget.retargeter import GraspRetargeter, RetargetConfig, RetargetResult
from omnidex_drake.retarget.robot_grasp import PoseDiagnostics, RobotGrasp, grasp_poses

__all__ = [
    "GraspBalance",
    "GraspRetargeter",
    "PoseDiagnostics",
    "RetargetConfig",
    "RetargetResult",
    "RobotGrasp",
    "copy_init",
    "grasp_balance",
    "grasp_poses",
]
