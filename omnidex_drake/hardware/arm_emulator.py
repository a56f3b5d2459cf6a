"""An emulated Kinova Gen3 behind the same interface as ``KortexArm`` (``kinova_system``), for
hardware-in-the-loop tests without the arm or the Kortex API.

``EmulatedGen3`` models joint position streaming at the high-level interface: each joint moves
toward its commanded position at most at the joint's velocity limit (from the arm model's URDF,
through the arm spec ``omnidex_drake/arms/``), clamped to the joint's position limits; it reports
positions, velocities and torques (a gravity-free model: zero torque at rest, none measured).
The state advances lazily to ``clock()`` whenever it is read or commanded.
"""

import dataclasses as dc
import threading
import time
from collections.abc import Callable

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from omnidex_drake.arms import load_arm_spec
from omnidex_drake.paths import make_parser


@dc.dataclass(kw_only=True)
class EmulatedGen3Config:
    """The emulated arm."""

    # Arm spec name (omnidex_drake/arms/specs): joints, model, named configurations.
    arm: str = "gen3_7dof"
    # The named configuration the arm starts in.
    initial_configuration: str = "home"
    # Initial joint positions (rad), one per joint; overrides initial_configuration.
    initial_position: list[float] = dc.field(default_factory=list)
    # Share of the URDF velocity limit the emulated servo uses (the Gen3 high-level joint
    # speed limit is below the hardware limit).
    velocity_scale: float = 1.0


def arm_joint_limits(*, arm: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(lower, upper, velocity limit) per joint of arm spec ``arm``, from its URDF; continuous
    joints get ±inf position limits."""
    spec = load_arm_spec(arm)
    plant = MultibodyPlant(0.0)
    (instance,) = make_parser(plant).AddModels(url=spec.model)
    plant.Finalize()
    joints = [plant.GetJointByName(n, instance) for n in spec.joints]
    lower = np.array([j.position_lower_limits()[0] for j in joints])
    upper = np.array([j.position_upper_limits()[0] for j in joints])
    velocity = np.array([j.velocity_upper_limits()[0] for j in joints])
    return lower, upper, velocity


class EmulatedGen3:
    """Joint position streaming to an emulated Gen3; thread-safe (the ``KortexArm`` API)."""

    def __init__(
        self,
        *,
        config: EmulatedGen3Config | None = None,
        clock: Callable[[], float] = time.monotonic,
    ):
        self.config = config or EmulatedGen3Config()
        spec = load_arm_spec(self.config.arm)
        self.joint_names = list(spec.joints)
        self.lower, self.upper, vmax = arm_joint_limits(arm=self.config.arm)
        self.velocity_limit = vmax * self.config.velocity_scale
        self._clock = clock
        self._lock = threading.Lock()
        if self.config.initial_position:
            q0 = np.asarray(self.config.initial_position, float)
            if q0.shape != (len(self.joint_names),) or not np.all(np.isfinite(q0)):
                raise ValueError(
                    f"initial_position needs {len(self.joint_names)} finite values, got "
                    f"{self.config.initial_position}"
                )
            self._q = np.clip(q0, self.lower, self.upper)
        else:
            self._q = np.asarray(spec.configuration(self.config.initial_configuration), float)
        self._target = self._q.copy()
        self._v = np.zeros_like(self._q)
        self._t = clock()
        # Every joint command received (time, clamped target), for tests.
        self.commands: list[tuple[float, np.ndarray]] = []
        self.connected = False

    @property
    def num_joints(self) -> int:
        return len(self.joint_names)

    def connect(self) -> None:
        self.connected = True

    def disconnect(self) -> None:
        self.connected = False

    def send_joint_positions(self, *, q) -> np.ndarray:
        """Streams a joint position command (rad); returns it clamped to the position limits."""
        q = np.asarray(q, float)
        if q.shape != self._q.shape or not np.all(np.isfinite(q)):
            raise ValueError(f"bad joint command {q.tolist()}")
        with self._lock:
            self._advance()
            self._target = np.clip(q, self.lower, self.upper)
            self.commands.append((self._t, self._target.copy()))
            return self._target.copy()

    def stop(self) -> None:
        """Holds the current position."""
        with self._lock:
            self._advance()
            self._target = self._q.copy()

    def read_joint_state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(positions rad, velocities rad/s, torques N·m)."""
        with self._lock:
            self._advance()
            return self._q.copy(), self._v.copy(), np.zeros_like(self._q)

    def _advance(self) -> None:
        now = self._clock()
        dt = now - self._t
        if dt <= 0:
            return
        self._t = now
        step = np.clip(self._target - self._q, -self.velocity_limit * dt, self.velocity_limit * dt)
        self._q = self._q + step
        self._v = step / dt
