"""The hardware branch of ``make_station``: the scenario's drivers behind the station's ports.

``make_station(scenario, hardware=True)`` returns a ``HardwareStation``, a ``Diagram`` with
the same exported port names and sizes as the simulated station (``sim_station.py``), so the
execution diagram (``evaluation/grasp_episode.py``) runs on it unchanged; run it in real time
(``Simulator.set_target_realtime_rate(1)``). Its driver configs are the scenario's
``drivers`` (``drivers.py``): the arm and the hand are required, each camera of the scenario
needs one too::

                         ┌────────────────────────────────┐
    <arm>.position ─────►│ ArmDriverSystem                ├──► <arm>.position_measured
                         │ (KortexArm | EmulatedGen3)     ├──► <arm>.velocity_estimated
                         │      ▲ <arm>.hand_fault        ├──► <arm>.torque_measured
                         │      │                         │
    <hand>.position ────►│ InspireHandDriverSystem        ├──► <hand>.position_measured
    <hand>.force_limit ─►│ (InspireHand over its link)    ├──► <hand>.force_measured
                         │                                ├──► <hand>.fault, .fault_reason,
                         │                                │    .safe_state_time, .driver_status
                         │ CameraDriverSystem per camera  ├──► <camera>.rgb_image
                         │ (RealSense | recording)        ├──► <camera>.depth_image
                         └────────────────────────────────┘

Safety (issue 7, item 6) lives in the drivers: the hand driver's watchdog, force ceiling
(``hand.force_limit`` clamped to ``force_ceiling_n``, by default the hand spec's per-actuator
force limits, and written to FORCE_SET), joint-limit clamping and stale-data detection; on a
hand fault the hand holds or opens, as configured, and the arm stops (the hand driver's
``fault`` drives the arm driver's ``hand_fault``).

The station owns its device connections (``HardwareDevices``): it opens them when built, from
the drivers' configs, and ``close()`` (or leaving a ``with`` block) closes them and stops the
emulators that ``emulate: true`` started. The sim-only ground-truth ports do not exist here.
"""

import dataclasses as dc
import logging

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder

from omnidex_drake.arms import load_arm_spec
from omnidex_drake.hands import load_hand_spec
from omnidex_drake.hardware.arm_emulator import EmulatedGen3
from omnidex_drake.hardware.camera_driver import CameraDriverSystem
from omnidex_drake.hardware.inspire_emulator import (
    EmulatedHandConfig,
    InspireEmulator,
    InspireEmulatorConfig,
    contact_angle_for,
)
from omnidex_drake.hardware.inspire_registers import InspireCodec
from omnidex_drake.hardware.inspire_system import InspireHandDriverSystem
from omnidex_drake.hardware.inspire_transports import InspireHand, make_transport
from omnidex_drake.hardware.kinova_system import ArmDriverConfig, ArmDriverSystem, KortexArm
from omnidex_drake.hardware.realsense import (
    RealSenseCamera,
    RecordedFrames,
    record_frames_from_scenario,
)
from omnidex_drake.station.drivers import (
    TRANSPORT_NAMES,
    InspireHandDriver,
    KinovaArmDriver,
    RecordedFramesDriver,
)
from omnidex_drake.station.scenario import Scenario, ScenarioError

_log = logging.getLogger(__name__)


class HardwareError(RuntimeError):
    """A device of the hardware station could not be reached or set up (the message names
    it)."""


def scenario_arm_position(scenario: Scenario) -> np.ndarray:
    """The arm joint positions the scenario starts in (rad)."""
    if scenario.arm.initial_position:
        return np.asarray(scenario.arm.initial_position, float)
    spec = load_arm_spec(scenario.arm.model)
    return np.asarray(spec.configuration(scenario.arm.initial_configuration), float)


@dc.dataclass
class HardwareDevices:
    """The open devices of a hardware station, and the emulators that serve any of them."""

    hand: InspireHand
    arm: object  # KortexArm or EmulatedGen3, connected
    cameras: dict[str, object] = dc.field(default_factory=dict)  # opened frame sources
    hand_emulator: InspireEmulator | None = None
    closed: bool = False

    def close(self) -> None:
        """Closes every device and stops the emulators (safe to call twice)."""
        if self.closed:
            return
        self.closed = True
        for name, step in (
            ("hand", self.hand.close),
            ("arm", self.arm.disconnect),
            *((f"camera {k}", c.close) for k, c in self.cameras.items()),
            *([("hand emulator", self.hand_emulator.stop)] if self.hand_emulator else []),
        ):
            try:
                step()
            except Exception as e:  # noqa: BLE001 - close the rest, report this one
                _log.warning("closing the %s failed: %s", name, e)


def _required(scenario: Scenario, key: str, kind: str, what: str):
    driver = scenario.drivers.get(key)
    if driver is None:
        raise ScenarioError(
            f"drivers.{key}: the hardware station needs a {kind} for the {what} {key!r} "
            f"(scenario drivers: {sorted(scenario.drivers) or 'none'})"
        )
    return driver


def required_drivers(scenario: Scenario) -> tuple[InspireHandDriver, KinovaArmDriver]:
    """The scenario's hand and arm driver configs; ScenarioError naming a missing one."""
    return (
        _required(scenario, scenario.hand.name, "!InspireHandDriver", "hand"),
        _required(scenario, scenario.arm.name, "!KinovaArmDriver", "arm"),
    )


def driver_force_ceiling(driver: InspireHandDriver, spec) -> list[float]:
    """The hand driver's per-actuator force ceiling (N, spec order): its ``force_ceiling_n``,
    by default the hand spec's force limits."""
    return list(driver.driver.force_ceiling_n) or [a.default_force_limit for a in spec.actuators]


def emulated_hand_config(
    driver: InspireHandDriver, spec, hand_contact: np.ndarray | None
) -> EmulatedHandConfig:
    """The driver's emulated hand, its virtual object where ``hand_contact`` (rad, spec
    actuator order; NaN = nothing to touch) puts the fingers when its ``contact_angle`` is
    empty."""
    config = dc.replace(driver.emulator)
    if not config.contact_angle:
        q = np.full(len(spec.actuators), np.nan) if hand_contact is None else hand_contact
        config.contact_angle = contact_angle_for(spec=spec, q_contact=q)
    return config


def open_devices(*, scenario: Scenario, hand_contact: np.ndarray | None = None) -> HardwareDevices:
    """Opens (and, where ``emulate`` is set, first emulates) every device of the scenario's
    drivers. ``hand_contact`` (rad, spec actuator order; NaN = nothing to touch) puts an
    emulated hand's virtual object where a grasp's fingers touch, when the driver's
    ``emulator.contact_angle`` is empty. Nothing stays open when one device fails.

    Raises:
        ScenarioError: a missing or unfitting driver config.
        HardwareError: a device that cannot be opened (naming it and the cause).
    """
    scenario.validate()
    hand_cfg, arm_cfg = required_drivers(scenario)
    camera_cfgs = {
        name: _required(scenario, name, "!RealSenseDriver or !RecordedFramesDriver", "camera")
        for name in scenario.cameras
    }
    opened: list = []
    emulator = None
    try:
        spec = load_hand_spec(scenario.hand.model)
        transport_config = hand_cfg.transport
        if hand_cfg.emulate:
            name = hand_cfg.transport_name
            emulator = InspireEmulator(
                config=InspireEmulatorConfig(
                    hand=emulated_hand_config(hand_cfg, spec, hand_contact),
                    **{k.replace("-", "_"): k == name for k in TRANSPORT_NAMES.values()},
                )
            ).start()
            opened.append(emulator.stop)
            transport_config = emulator.transport_config(
                name=name,
                timeout_s=hand_cfg.transport.timeout_s,
                retries=hand_cfg.transport.retries,
            )
        hand = InspireHand(
            transport=make_transport(config=transport_config), config=hand_cfg.hand, spec=spec
        )
        try:
            hand.open()
        except Exception as e:
            raise HardwareError(f"the Inspire hand on {hand.transport.endpoint}: {e}") from e
        opened.append(hand.close)
        if arm_cfg.emulate:
            arm = EmulatedGen3(
                config=dc.replace(
                    arm_cfg.emulator,
                    arm=scenario.arm.model,
                    initial_position=scenario_arm_position(scenario).tolist(),
                )
            )
        else:
            arm = KortexArm(config=dc.replace(arm_cfg.kortex, arm=scenario.arm.model))
        try:
            arm.connect()
        except ImportError:
            raise
        except Exception as e:
            raise HardwareError(f"the {scenario.arm.model} arm: {e}") from e
        opened.append(arm.disconnect)
        cameras = {}
        for name, cfg in camera_cfgs.items():
            if isinstance(cfg, RecordedFramesDriver):
                source = RecordedFrames(config=cfg.frames)
            elif cfg.emulate:
                frames, X_WC = record_frames_from_scenario(scenario=scenario, camera=name)
                source = RecordedFrames.from_frames(frames=frames, X_WC=X_WC, loop=True)
            else:
                source = RealSenseCamera(config=cfg.realsense)
            try:
                source.open()
            except Exception as e:
                raise HardwareError(f"camera {name!r}: {e}") from e
            opened.append(source.close)
            cameras[name] = source
    except BaseException:
        for close in reversed(opened):
            try:
                close()
            except Exception as e:  # noqa: BLE001 - the first error is the one to raise
                _log.warning("cleanup after a failed start: %s", e)
        raise
    return HardwareDevices(hand=hand, arm=arm, cameras=cameras, hand_emulator=emulator)


class HardwareStation(Diagram):
    """The station on hardware drivers (module docstring); a context manager that closes its
    devices."""

    def __init__(self, *, scenario: Scenario, devices: HardwareDevices):
        super().__init__()
        self.scenario = scenario
        self.devices = devices
        a, h = scenario.arm.name, scenario.hand.name
        spec = load_hand_spec(scenario.hand.model)
        codec = InspireCodec(spec=spec)
        # the controller's joint limits are those the driver clamps every command to
        self.hand_limits = (codec.lower.copy(), codec.upper.copy())
        hand_cfg: InspireHandDriver = scenario.drivers[h]
        arm_cfg: KinovaArmDriver = scenario.drivers[a]
        ceiling = driver_force_ceiling(hand_cfg, spec)
        builder = DiagramBuilder()
        hand = builder.AddNamedSystem(
            f"{h}.driver",
            InspireHandDriverSystem(
                hand=devices.hand,
                config=dc.replace(hand_cfg.driver, name=h, force_ceiling_n=list(ceiling)),
            ),
        )
        num_joints = len(load_arm_spec(scenario.arm.model).joints)
        arm = builder.AddNamedSystem(
            f"{a}.driver",
            ArmDriverSystem(
                arm=devices.arm,
                num_joints=num_joints,
                config=ArmDriverConfig(name=a, period_s=arm_cfg.period_s),
            ),
        )
        builder.Connect(hand.GetOutputPort(f"{h}.fault"), arm.GetInputPort(f"{a}.hand_fault"))
        builder.ExportInput(arm.GetInputPort(f"{a}.position"), f"{a}.position")
        for signal in ("position_measured", "velocity_estimated", "torque_measured"):
            builder.ExportOutput(arm.GetOutputPort(f"{a}.{signal}"), f"{a}.{signal}")
        for signal in ("position", "force_limit"):
            builder.ExportInput(hand.GetInputPort(f"{h}.{signal}"), f"{h}.{signal}")
        for signal in (
            "position_measured",
            "force_measured",
            "fault",
            "fault_reason",
            "safe_state_time",
            "driver_status",
        ):
            builder.ExportOutput(hand.GetOutputPort(f"{h}.{signal}"), f"{h}.{signal}")
        for name, source in devices.cameras.items():
            cfg = scenario.drivers[name]
            camera = builder.AddNamedSystem(
                f"{name}.driver",
                CameraDriverSystem(source=source, config=dc.replace(cfg.driver, name=name)),
            )
            for signal in ("rgb_image", "depth_image"):
                builder.ExportOutput(camera.GetOutputPort(f"{name}.{signal}"), f"{name}.{signal}")
        builder.BuildInto(self)
        self.set_name("station")
        self.hand_driver, self.arm_driver = hand, arm
        # as EmulatedStation's: the arm device, the hand's poll period and force ceiling
        self.arm_device = devices.arm
        self.hand_period_s = hand_cfg.driver.period_s
        self.force_ceiling_n = list(ceiling)

    def close(self) -> None:
        """Closes the devices and stops the emulators."""
        self.devices.close()

    def __enter__(self) -> "HardwareStation":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def make_hardware_station(
    scenario: Scenario, *, hand_contact: np.ndarray | None = None
) -> HardwareStation:
    """Opens the scenario's devices (``open_devices``) and builds the station on them."""
    devices = open_devices(scenario=scenario, hand_contact=hand_contact)
    try:
        return HardwareStation(scenario=scenario, devices=devices)
    except BaseException:
        devices.close()
        raise
