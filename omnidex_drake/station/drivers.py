"""Hardware driver configurations of a ``Scenario`` (``Scenario.drivers``), as tagged YAML
variants in the manner of Drake's ``hardware_sim`` (``model_drivers``)::

    drivers:
      arm: !KinovaArmDriver
        kortex: {ip: 192.168.1.10}
      hand: !InspireHandDriver
        transport: !ModbusTcpTransportConfig {host: 192.168.11.210}
      camera: !RealSenseDriver
        realsense: {serial_number: "123622270882"}

Each entry is keyed by the model instance (``arm.name``, ``hand.name``) or camera name it
drives. ``make_station(scenario, hardware=True)`` (``hardware_station.py``) builds the driver
branch from them. ``emulate: true`` serves a driver from the project's device emulator
instead of the device (the Inspire emulator on a pseudo-terminal, loopback TCP or a virtual
CAN bus; the emulated Gen3; frames rendered from the simulated scene), so that the same
scenario runs hardware-in-the-loop here.

Only the Inspire FTP has a hand driver (the Leap and Shadow hands are simulation-only here).
"""

import dataclasses as dc

from omnidex_drake.hardware.arm_emulator import EmulatedGen3Config
from omnidex_drake.hardware.camera_driver import CameraDriverConfig
from omnidex_drake.hardware.inspire_emulator import EmulatedHandConfig
from omnidex_drake.hardware.inspire_system import InspireHandDriverConfig
from omnidex_drake.hardware.inspire_transports import (
    CanTransportConfig,
    InspireHandConfig,
    InspireTransportConfig,
    ModbusRtuTransportConfig,
    ModbusTcpTransportConfig,
    SerialTransportConfig,
)
from omnidex_drake.hardware.kinova_system import KortexArmConfig
from omnidex_drake.hardware.realsense import RealSenseConfig, RecordedFramesConfig

# Link names of the Inspire transports, as the emulator serves them.
TRANSPORT_NAMES = {
    SerialTransportConfig: "serial",
    ModbusRtuTransportConfig: "modbus-rtu",
    ModbusTcpTransportConfig: "modbus-tcp",
    CanTransportConfig: "can",
}


@dc.dataclass(kw_only=True)
class InspireHandDriver:
    """The Inspire FTP hand over one of its links (YAML tag ``!InspireHandDriver``)."""

    # The link: !SerialTransportConfig (RS485 register protocol), !ModbusRtuTransportConfig,
    # !ModbusTcpTransportConfig or !CanTransportConfig. With emulate, only the kind (and
    # the timeout and retries) matter: the emulator gives the address.
    transport: InspireTransportConfig = dc.field(default_factory=SerialTransportConfig)
    # SI ↔ register conversions (the spec is the scenario's hand.model).
    hand: InspireHandConfig = dc.field(default_factory=InspireHandConfig)
    # Polling period and the safety layer; its name is the scenario's hand.name.
    driver: InspireHandDriverConfig = dc.field(default_factory=InspireHandDriverConfig)
    # Serve the link from an InspireEmulator started with the station (hardware in the loop).
    emulate: bool = False
    # The emulated hand (with emulate). An empty contact_angle lets the caller put the
    # virtual object where its grasp touches (omnidex grasp --hardware does).
    emulator: EmulatedHandConfig = dc.field(
        default_factory=lambda: EmulatedHandConfig(contact_angle=[])
    )

    @property
    def transport_name(self) -> str:
        return TRANSPORT_NAMES[type(self.transport)]


@dc.dataclass(kw_only=True)
class KinovaArmDriver:
    """A Kinova Gen3 through the Kortex API (YAML tag ``!KinovaArmDriver``)."""

    # The Kortex connection and joint streaming (its arm is the scenario's arm.model).
    kortex: KortexArmConfig = dc.field(default_factory=KortexArmConfig)
    # Streaming and polling period (s).
    period_s: float = 0.02
    # Drive an EmulatedGen3 instead (hardware in the loop); it starts where the scenario's
    # arm starts.
    emulate: bool = False
    # The emulated arm (with emulate); its arm and initial configuration come from the
    # scenario.
    emulator: EmulatedGen3Config = dc.field(default_factory=EmulatedGen3Config)


@dc.dataclass(kw_only=True)
class RealSenseDriver:
    """An Intel RealSense D455 through pyrealsense2 (YAML tag ``!RealSenseDriver``)."""

    # Stream settings and which device.
    realsense: RealSenseConfig = dc.field(default_factory=RealSenseConfig)
    # Polling period and stale-frame detection; its name is the camera's name.
    driver: CameraDriverConfig = dc.field(default_factory=CameraDriverConfig)
    # Serve frames rendered once from the simulated scene (the scenario's camera of the same
    # name) instead of the device.
    emulate: bool = False


@dc.dataclass(kw_only=True)
class RecordedFramesDriver:
    """Frames recorded to an NPZ file, played back (YAML tag ``!RecordedFramesDriver``)."""

    # The recording (omnidex_drake.hardware.realsense.save_recorded_frames writes one).
    frames: RecordedFramesConfig = dc.field(default_factory=RecordedFramesConfig)
    # Polling period and stale-frame detection; its name is the camera's name.
    driver: CameraDriverConfig = dc.field(default_factory=CameraDriverConfig)


CameraDriver = RealSenseDriver | RecordedFramesDriver
Driver = InspireHandDriver | KinovaArmDriver | RealSenseDriver | RecordedFramesDriver
"""One entry of ``Scenario.drivers``."""
