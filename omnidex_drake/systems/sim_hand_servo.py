"""``SimHandServo``: the simulated hand's on-board servo logic (position + force ceiling).

Real dexterous hands close each actuator toward its position set-point and stop it when the
finger's force reaches the force set-point (Inspire: FORCE_SET; the actuator then holds, STATUS 3
"force-limit reached", manual S1, and its non-backdrivable lead screw keeps the finger, and so
its force, where it stopped). This system gives the simulated hand the same behaviour behind
the station's ``hand.position`` / ``hand.force_limit`` ports: it clamps every command to the
actuated joint's limits, and when a finger's measured force is at or above an actuator's
ceiling while the command asks to close further, it holds the actuator's set-point of that
moment (the command it was following, or the new command where that opens further) until the
command opens past it. It holds the set-point, not the measured position: under the plant's
PD the gap between the two is what presses, and holding the measurement let the grip relax
(the Leap's thumb and ring fell from their 3 N ceiling to 2.0 and 0.8 N before the lift of
its can at the marked point, 2026-12-22). The output feeds the plant's implicit PD (desired
state, zero desired velocity).
"""

import numpy as np
from pydrake.systems.framework import Context, DiscreteValues, LeafSystem


class SimHandServo(LeafSystem):
    """Position servo with a per-actuator force ceiling.

    .. pydrake_system::

        name: SimHandServo
        input_ports:
        - position
        - force_limit
        - position_measured
        - force_measured
        output_ports:
        - desired_state

    ``position``, ``force_limit`` and ``position_measured`` have one entry per actuator (rad,
    N, rad); ``force_measured`` one per finger (N); ``actuator_finger`` maps each actuator to
    its finger (-1: none, never force-limited); ``desired_state`` is [q_d; v_d] with
    v_d = 0. All of it is computed in a periodic discrete update every ``update_period``
    seconds (the servo rate), so the output is a plain state read with one period of latency,
    as on the real hand. Discrete state: group 0 = [held flag, held set-point] per actuator,
    group 1 = the desired state.
    """

    def __init__(
        self,
        *,
        lower: np.ndarray,
        upper: np.ndarray,
        closing_sign: np.ndarray,
        actuator_finger: list[int],
        num_fingers: int,
        update_period: float,
        initial_position: np.ndarray | None = None,
    ):
        super().__init__()
        self._lower = np.asarray(lower, float)
        self._upper = np.asarray(upper, float)
        self._sign = np.asarray(closing_sign, float)
        self._finger = np.asarray(actuator_finger, int)
        n = len(self._lower)
        if not (len(self._upper) == len(self._sign) == len(self._finger) == n):
            raise ValueError(
                "SimHandServo: lower, upper, closing_sign, actuator_finger differ in size"
            )
        if np.any(self._lower > self._upper):
            raise ValueError("SimHandServo: a lower limit exceeds its upper limit")
        self._n = n
        self._position = self.DeclareVectorInputPort("position", n)
        self._force_limit = self.DeclareVectorInputPort("force_limit", n)
        self._position_measured = self.DeclareVectorInputPort("position_measured", n)
        self._force_measured = self.DeclareVectorInputPort("force_measured", num_fingers)
        self._latch = self.DeclareDiscreteState(2 * n)
        q0 = np.zeros(n) if initial_position is None else np.asarray(initial_position, float)
        if q0.shape != (n,):
            raise ValueError(f"SimHandServo: initial_position must have {n} entries")
        q0 = np.clip(q0, self._lower, self._upper)
        # The set-point before the first update: the initial position (the default context).
        self._desired = self.DeclareDiscreteState(np.concatenate([q0, np.zeros(n)]))
        self.DeclarePeriodicDiscreteUpdateEvent(update_period, 0.0, self._update)
        self.DeclareStateOutputPort("desired_state", self._desired)

    def set_initial_position(self, context: Context, q: np.ndarray) -> None:
        """Starts the servo holding ``q`` (clamped to the limits) until the first update."""
        q = np.clip(np.asarray(q, float), self._lower, self._upper)
        context.get_mutable_discrete_state(self._desired).SetFromVector(
            np.concatenate([q, np.zeros(self._n)])
        )

    def _command(self, context: Context) -> np.ndarray:
        q = self._position.Eval(context)
        if not np.all(np.isfinite(q)):
            raise ValueError(f"hand.position contains NaN or infinity: {q}")
        return np.clip(q, self._lower, self._upper)

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x = context.get_discrete_state(self._latch).get_value()
        held, q_hold = x[: self._n] > 0.5, x[self._n :].copy()
        cmd = self._command(context)
        limit = self._force_limit.Eval(context)
        if np.any(np.isnan(limit)):
            raise ValueError(f"hand.force_limit contains NaN: {limit}")
        finger_force = self._force_measured.Eval(context)
        force = np.where(self._finger >= 0, finger_force[self._finger], 0.0)
        q_meas = np.clip(self._position_measured.Eval(context), self._lower, self._upper)
        # Release actuators whose command now opens past the held set-point.
        held &= self._sign * (cmd - q_hold) > 0
        # Hold the set-point of actuators whose finger force reached the ceiling while the
        # command still closes further: the one they were following, or the command where it
        # opens further (never beyond the command).
        latch = ~held & (force >= np.maximum(limit, 0.0)) & (self._sign * (cmd - q_meas) > 0)
        q_last = context.get_discrete_state(self._desired).get_value()[: self._n]
        q_set = np.where(self._sign * (cmd - q_last) >= 0, q_last, cmd)
        q_hold[latch] = q_set[latch]
        held |= latch
        discrete_state.set_value(int(self._latch), np.concatenate([held.astype(float), q_hold]))
        q_d = np.where(held, q_hold, cmd)
        discrete_state.set_value(int(self._desired), np.concatenate([q_d, np.zeros(self._n)]))
