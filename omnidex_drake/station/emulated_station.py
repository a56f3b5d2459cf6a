"""The hardware station's pure-simulation twin: the same device models as the emulators, in sim
time, with no links and no wall clock.

``make_emulated_station(scenario)`` takes the scenario's hardware drivers (``drivers.py``; the
arm and the hand are required) and builds a ``Diagram`` with the ``arm.*`` and ``hand.*``
ports of the hardware station, where

* the arm is the ``EmulatedGen3`` behind the same ``ArmDriverSystem`` (period and start as the
  hardware station's), its clock the sim time of each update;
* the hand is ``EmulatedHandSystem``: the emulated Inspire's device model (``EmulatedHand``,
  configured like the driver's ``emulator``, the virtual object where the grasp touches)
  polled at the driver's period with the driver's force ceiling, through the same
  ``InspireCodec`` conversions as ``InspireHand``.

So a grasp run on it (``run_hardware_grasp(..., simulate_devices=True)``) is the hardware-in-the-
loop grasp without the links, the drivers' wall-clock logic and real time: deterministic, and
the reference the HIL run is compared with (``compare_with_device_simulation``).
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder

from omnidex_drake.arms import load_arm_spec
from omnidex_drake.hands import load_hand_spec
from omnidex_drake.hardware.arm_emulator import EmulatedGen3
from omnidex_drake.hardware.emulated_hand_system import (
    EmulatedHandSystem,
    EmulatedHandSystemConfig,
)
from omnidex_drake.hardware.inspire_registers import InspireCodec
from omnidex_drake.hardware.kinova_system import ArmDriverConfig, ArmDriverSystem
from omnidex_drake.station.hardware_station import (
    driver_force_ceiling,
    emulated_hand_config,
    required_drivers,
    scenario_arm_position,
)
from omnidex_drake.station.scenario import Scenario


class _SimClock:
    """A clock that reads the sim time its owner last set."""

    def __init__(self):
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


class SimTimeArmDriverSystem(ArmDriverSystem):
    """``ArmDriverSystem`` over an ``EmulatedGen3`` whose clock is the sim time of each event
    (the emulated arm advances exactly one period between updates)."""

    def __init__(self, *, arm: EmulatedGen3, clock: _SimClock, num_joints: int, config):
        self._clock = clock
        super().__init__(arm=arm, num_joints=num_joints, config=config)

    def _initialize(self, context, xd) -> None:
        self._clock.now = context.get_time()
        super()._initialize(context, xd)

    def _update(self, context, xd) -> None:
        self._clock.now = context.get_time()
        super()._update(context, xd)


class EmulatedStation(Diagram):
    """The pure-simulation twin of ``HardwareStation`` (module docstring)."""

    def __init__(self, *, scenario: Scenario, hand_contact: np.ndarray | None = None):
        super().__init__()
        scenario.validate()
        hand_cfg, arm_cfg = required_drivers(scenario)
        self.scenario = scenario
        a, h = scenario.arm.name, scenario.hand.name
        spec = load_hand_spec(scenario.hand.model)
        codec = InspireCodec(spec=spec)
        self.hand_limits = (codec.lower.copy(), codec.upper.copy())
        self.hand_period_s = hand_cfg.driver.period_s
        self.force_ceiling_n = driver_force_ceiling(hand_cfg, spec)
        builder = DiagramBuilder()
        hand = builder.AddNamedSystem(
            f"{h}.emulated",
            EmulatedHandSystem(
                config=EmulatedHandSystemConfig(
                    name=h,
                    hand_spec=hand_cfg.hand.hand,
                    period_s=self.hand_period_s,
                    force_ceiling_n=self.force_ceiling_n,
                    hand=emulated_hand_config(hand_cfg, spec, hand_contact),
                )
            ),
        )
        clock = _SimClock()
        self.arm_device = EmulatedGen3(
            config=dc.replace(
                arm_cfg.emulator,
                arm=scenario.arm.model,
                initial_position=scenario_arm_position(scenario).tolist(),
            ),
            clock=clock,
        )
        self.arm_device.connect()
        arm = builder.AddNamedSystem(
            f"{a}.driver",
            SimTimeArmDriverSystem(
                arm=self.arm_device,
                clock=clock,
                num_joints=len(load_arm_spec(scenario.arm.model).joints),
                config=ArmDriverConfig(name=a, period_s=arm_cfg.period_s),
            ),
        )
        builder.ExportInput(arm.GetInputPort(f"{a}.position"), f"{a}.position")
        for signal in ("position_measured", "velocity_estimated", "torque_measured"):
            builder.ExportOutput(arm.GetOutputPort(f"{a}.{signal}"), f"{a}.{signal}")
        for signal in ("position", "force_limit"):
            builder.ExportInput(hand.GetInputPort(f"{h}.{signal}"), f"{h}.{signal}")
        for signal in ("position_measured", "force_measured"):
            builder.ExportOutput(hand.GetOutputPort(f"{h}.{signal}"), f"{h}.{signal}")
        builder.BuildInto(self)
        self.set_name("station")
        self.hand_system, self.arm_driver = hand, arm

    def close(self) -> None:
        """Nothing to close (the same interface as ``HardwareStation``)."""

    def __enter__(self) -> "EmulatedStation":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def make_emulated_station(
    scenario: Scenario, *, hand_contact: np.ndarray | None = None
) -> EmulatedStation:
    """The pure-simulation twin of ``make_station(scenario, hardware=True)``."""
    return EmulatedStation(scenario=scenario, hand_contact=hand_contact)
