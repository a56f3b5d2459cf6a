"""Small single-purpose LeafSystems used by the station and the controllers."""

from omnidex_drake.systems.body_pose import BodyPoseSource
from omnidex_drake.systems.finger_force_sensor import FingerForceSensor
from omnidex_drake.systems.force_aware_controller import ForceAwareHandController
from omnidex_drake.systems.grasp_phase import HandMode, Phase, hand_mode
from omnidex_drake.systems.grasp_sequencer import GraspSequencer, SequencerConfig
from omnidex_drake.systems.sim_hand_servo import SimHandServo

__all__ = [
    "BodyPoseSource",
    "FingerForceSensor",
    "ForceAwareHandController",
    "GraspSequencer",
    "HandMode",
    "Phase",
    "SequencerConfig",
    "SimHandServo",
    "hand_mode",
]
