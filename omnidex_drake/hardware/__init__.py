"""Hardware drivers and device emulators for hardware-in-the-loop tests.

The Inspire FTP hand: its register map and conversions (``inspire_registers``), wire formats
(``inspire_protocol``: RS485 register frames, Modbus mapping, CAN IDs), transports and the
``InspireHand`` driver (``inspire_transports``: pyserial, pymodbus RTU and TCP, python-can), and
an emulated hand that speaks all of them on pseudo-terminals, loopback TCP and a virtual CAN
bus (``inspire_emulator``). The Kinova Gen3 through the Kortex API or emulated
(``kinova_system``, ``arm_emulator``). The RealSense D455 through pyrealsense2, or recorded
frames (``realsense``), behind the station's camera ports (``camera_driver``). The standard HIL
grasp (``hil``). Facts: ``shared/reference/models_and_hardware.md`` §1.4, §5.3, §6 and §7.
"""

from omnidex_drake.hardware.arm_emulator import EmulatedGen3, EmulatedGen3Config, arm_joint_limits
from omnidex_drake.hardware.camera_driver import CameraDriverConfig, CameraDriverSystem
from omnidex_drake.hardware.emulated_hand_system import (
    EmulatedHandSystem,
    EmulatedHandSystemConfig,
)
from omnidex_drake.hardware.hil import (
    FAULTS,
    GraspTraces,
    HilConfig,
    HilOutcome,
    SimComparison,
    compare_hil_to_sim,
    run_hil_grasp,
    run_sim_grasp,
)
from omnidex_drake.hardware.inspire_emulator import (
    EmulatedHand,
    EmulatedHandConfig,
    Fault,
    FrameRecord,
    InspireEmulator,
    InspireEmulatorConfig,
    contact_angle_for,
)
from omnidex_drake.hardware.inspire_protocol import CommFault, FrameError
from omnidex_drake.hardware.inspire_registers import (
    REGISTERS,
    Clamped,
    ErrorBit,
    InspireCodec,
    Register,
    decode_error_bits,
    decode_status,
    grams_to_newtons,
    locate_register,
    newtons_to_grams,
    register,
)
from omnidex_drake.hardware.inspire_system import (
    SAFE_ACTIONS,
    DriverStatus,
    InspireHandDriverConfig,
    InspireHandDriverSystem,
)
from omnidex_drake.hardware.inspire_transports import (
    ActuatorStatus,
    CanTransport,
    CanTransportConfig,
    HandCommError,
    HandState,
    HandStatus,
    InspireHand,
    InspireHandConfig,
    InspireTransport,
    InspireTransportConfig,
    ModbusRtuTransport,
    ModbusRtuTransportConfig,
    ModbusTcpTransport,
    ModbusTcpTransportConfig,
    SerialTransport,
    SerialTransportConfig,
    make_transport,
)
from omnidex_drake.hardware.kinova_system import (
    KORTEX_INSTALL,
    ArmDriverConfig,
    ArmDriverSystem,
    KortexArm,
    KortexArmConfig,
)
from omnidex_drake.hardware.realsense import (
    REALSENSE_INSTALL,
    CameraError,
    CameraFrame,
    RealSenseCamera,
    RealSenseConfig,
    RecordedFrames,
    RecordedFramesConfig,
    load_recorded_frames,
    record_frames_from_scenario,
    save_recorded_frames,
)

__all__ = [
    "REALSENSE_INSTALL",
    "CameraDriverConfig",
    "CameraDriverSystem",
    "CameraError",
    "CameraFrame",
    "RealSenseCamera",
    "RealSenseConfig",
    "RecordedFrames",
    "RecordedFramesConfig",
    "load_recorded_frames",
    "record_frames_from_scenario",
    "save_recorded_frames",
    "FAULTS",
    "EmulatedHandSystem",
    "EmulatedHandSystemConfig",
    "GraspTraces",
    "SimComparison",
    "compare_hil_to_sim",
    "run_sim_grasp",
    "HilConfig",
    "HilOutcome",
    "run_hil_grasp",
    "KORTEX_INSTALL",
    "SAFE_ACTIONS",
    "ArmDriverConfig",
    "ArmDriverSystem",
    "DriverStatus",
    "EmulatedGen3",
    "EmulatedGen3Config",
    "InspireHandDriverConfig",
    "InspireHandDriverSystem",
    "KortexArm",
    "KortexArmConfig",
    "arm_joint_limits",
    "REGISTERS",
    "ActuatorStatus",
    "CanTransport",
    "CanTransportConfig",
    "Clamped",
    "CommFault",
    "EmulatedHand",
    "EmulatedHandConfig",
    "ErrorBit",
    "Fault",
    "FrameError",
    "FrameRecord",
    "HandCommError",
    "HandState",
    "HandStatus",
    "InspireCodec",
    "InspireEmulator",
    "InspireEmulatorConfig",
    "InspireHand",
    "InspireHandConfig",
    "InspireTransport",
    "InspireTransportConfig",
    "ModbusRtuTransport",
    "ModbusRtuTransportConfig",
    "ModbusTcpTransport",
    "ModbusTcpTransportConfig",
    "Register",
    "SerialTransport",
    "SerialTransportConfig",
    "contact_angle_for",
    "decode_error_bits",
    "decode_status",
    "grams_to_newtons",
    "locate_register",
    "make_transport",
    "newtons_to_grams",
    "register",
]
