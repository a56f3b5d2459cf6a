"""``EmulatedHandSystem``: the emulated Inspire hand's device model (``EmulatedHand``) as a Drake
LeafSystem behind exactly the station ports of ``InspireHandDriverSystem``, with no transport
and no wall clock: the pure-simulation twin of the hardware-in-the-loop grasp.

Each period one unrestricted update does what the driver's update does to the device, in the
same units and order, through the same ``InspireCodec`` functions that ``InspireHand`` applies
to the registers it reads and writes:

1. FORCE_SET ← ``<hand>.force_limit`` clamped to ``force_ceiling_n``
   (``force_limits_to_raw``), ANGLE_SET ← ``<hand>.position`` (``angles_to_raw``: clamped to
   the joint limits, device order), written as register bytes (``Register.encode``) into the
   hand's memory;
2. polls ANGLE_ACT and FORCE_ACT (``raw_to_angles``, ``raw_to_finger_forces``: radians in spec
   actuator order, newtons in spec finger order).

The hand's clock is the sim time of the update, so the model advances exactly one period
between updates (motion toward ANGLE_SET at SPEED_SET, the virtual object's spring, the
FORCE_SET stop; ``inspire_emulator``): the run is deterministic and as fast as the CPU allows.
As in the driver, an initialization event polls the hand once before the first update, and the
outputs are the last poll (they lag the inputs by one period).

The device lives in Drake abstract state (a copy of ``EmulatedHand`` that Drake clones with
``copy.deepcopy``), the last poll in discrete state ``[position (n), force (nf)]``.

Port diagram (``<hand>`` is the scenario's hand instance name)::

                          ┌────────────────────┐
    <hand>.position    ──►│                    ├──► <hand>.position_measured
    <hand>.force_limit ──►│ EmulatedHandSystem ├──► <hand>.force_measured
                          └────────────────────┘
"""

import copy
import dataclasses as dc
import threading

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, Context, LeafSystem, State

from omnidex_drake.hands.spec import load_hand_spec
from omnidex_drake.hardware.inspire_emulator import EmulatedHand, EmulatedHandConfig
from omnidex_drake.hardware.inspire_registers import InspireCodec, register

_LOCK_TYPE = type(threading.RLock())


@dc.dataclass(kw_only=True)
class EmulatedHandSystemConfig:
    """The simulated device and how it is polled (as ``InspireHandDriverConfig``)."""

    # Hand instance name: the ports are "<name>.position", ... (the scenario's hand.name).
    name: str = "hand"
    # The hand spec (a name or YAML path for load_hand_spec): ANGLE encodings, device order,
    # force encoding; as InspireHandConfig.hand.
    hand_spec: str = "inspire"
    # Polling and command period (s), as InspireHandDriverConfig.period_s.
    period_s: float = 0.02
    # Per-actuator force ceiling (N, spec order) applied to hand.force_limit before it is
    # written to FORCE_SET; empty = the register's range only (as the driver's).
    force_ceiling_n: list[float] = dc.field(default_factory=list)
    # The device model: virtual object, spring, speeds (as the emulator's).
    hand: EmulatedHandConfig = dc.field(default_factory=EmulatedHandConfig)


class SimTimeHand(EmulatedHand):
    """An ``EmulatedHand`` whose clock reads ``now`` (s, set before each access), copyable by
    ``copy.deepcopy`` (a copy gets its own lock and a clock reading its own ``now``)."""

    def __init__(self, *, config: EmulatedHandConfig, now: float = 0.0):
        self.now = float(now)
        super().__init__(config=config, clock=self._read_clock)

    def _read_clock(self) -> float:
        return self.now

    def __deepcopy__(self, memo: dict) -> "SimTimeHand":
        new = object.__new__(type(self))
        memo[id(self)] = new
        for key, value in vars(self).items():
            # the bound clock method is rebound to the copy through memo
            fresh = threading.RLock() if isinstance(value, _LOCK_TYPE) else None
            setattr(new, key, fresh if fresh is not None else copy.deepcopy(value, memo))
        return new


class EmulatedHandSystem(LeafSystem):
    """The emulated Inspire hand behind the station's ``<hand>.*`` ports, on sim time (module
    docstring)."""

    def __init__(self, *, config: EmulatedHandSystemConfig | None = None):
        super().__init__()
        self._config = config = config or EmulatedHandSystemConfig()
        if config.period_s <= 0:
            raise ValueError("period_s must be positive")
        self._codec = codec = InspireCodec(spec=load_hand_spec(config.hand_spec))
        n, nf = len(codec.actuator_names), len(codec.finger_names)
        self._n = n
        ceiling = np.asarray(config.force_ceiling_n, float)
        if ceiling.size not in (0, n):
            raise ValueError(f"force_ceiling_n needs {n} entries (or none), got {ceiling.size}")
        self._ceiling = ceiling if ceiling.size else np.full(n, np.inf)
        self._angle_set, self._force_set = register(name="ANGLE_SET"), register(name="FORCE_SET")
        h = config.name
        self._position_in = self.DeclareVectorInputPort(f"{h}.position", n)
        self._force_limit_in = self.DeclareVectorInputPort(f"{h}.force_limit", n)
        device = SimTimeHand(config=config.hand)
        self._hand_index = self.DeclareAbstractState(AbstractValue.Make(device))
        self._poll_index = self.DeclareDiscreteState(np.concatenate(self._poll(device)))
        self.DeclarePeriodicUnrestrictedUpdateEvent(config.period_s, 0.0, self._update)
        self.DeclareInitializationUnrestrictedUpdateEvent(self._initialize)
        deps = {self.discrete_state_ticket(self._poll_index)}
        self._position_out = self.DeclareVectorOutputPort(
            f"{h}.position_measured", n, self._calc_position, deps
        )
        self._force_out = self.DeclareVectorOutputPort(
            f"{h}.force_measured", nf, self._calc_force, deps
        )

    @property
    def config(self) -> EmulatedHandSystemConfig:
        return self._config

    @property
    def codec(self) -> InspireCodec:
        return self._codec

    def device(self, context: Context) -> EmulatedHand:
        """The device model in ``context`` (this system's context); read it, don't change it."""
        return context.get_abstract_state(self._hand_index).get_value()

    # ---- events -------------------------------------------------------------------------------
    def _initialize(self, context: Context, state: State) -> None:
        self._step(context, state, command=False)

    def _update(self, context: Context, state: State) -> None:
        self._step(context, state, command=True)

    def _step(self, context: Context, state: State, *, command: bool) -> None:
        hand = copy.deepcopy(self.device(context))
        hand.now = context.get_time()
        if command:
            f = np.minimum(np.asarray(self._force_limit_in.Eval(context), float), self._ceiling)
            q = np.asarray(self._position_in.Eval(context), float)
            for reg, raw in (
                (self._force_set, self._codec.force_limits_to_raw(forces_n=f).raw),
                (self._angle_set, self._codec.angles_to_raw(q=q).raw),
            ):
                if not hand.write_bytes(address=reg.address, data=reg.encode(values=raw)):
                    raise RuntimeError(f"the emulated hand refused a {reg.name} write")
        state.get_mutable_abstract_state(self._hand_index).set_value(hand)
        state.get_mutable_discrete_state(self._poll_index).set_value(
            np.concatenate(self._poll(hand))
        )

    # ---- helpers ----------------------------------------------------------------------------
    def _poll(self, hand: EmulatedHand) -> tuple[np.ndarray, np.ndarray]:
        """ANGLE_ACT and FORCE_ACT in the driver's units (InspireHand.read_state)."""
        position = self._codec.raw_to_angles(raw=hand.register_values(name="ANGLE_ACT"))
        force = self._codec.raw_to_finger_forces(raw=hand.register_values(name="FORCE_ACT"))
        return position, force

    # ---- outputs ----------------------------------------------------------------------------
    def _calc_position(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state(self._poll_index).value()[: self._n])

    def _calc_force(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(context.get_discrete_state(self._poll_index).value()[self._n :])
