"""Where grasps come from: prompts, generator clients, the offline human-grasp source and the
target-force predictor."""

from omnidex_drake.generation.target_force import TargetForceConfig, physics_target_force

__all__ = ["TargetForceConfig", "physics_target_force"]
