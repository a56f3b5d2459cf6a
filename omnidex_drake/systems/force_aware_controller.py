"""``ForceAwareHandController``: closes the fingers from q_pre toward q_squeeze and stops each
finger where its measured force reaches its target (paper Sec. III-D, Eq. 3).

In the CLOSE mode (see ``grasp_phase.hand_mode``) a closing progress s rises from 0 to 1 at
``1 / close_time`` per second and every actuator's reference is q_pre + s·(q_squeeze − q_pre),
or, given the grasp pose q_grasp, piecewise linear through it (every finger reaches its
contact at the same moment, as the pre-grasp → grasp → squeeze poses are meant), at the
progress that keeps the closing speed the same.
Per finger, once ``force_measured`` has stayed ≥ F_target for ``lock_dwell`` (an impact spike
does not count), the finger locks: its actuators' current positions, clamped to the
q_pre–q_squeeze segment, become its held target for the rest of the grasp.

"Current position" is, by ``hold_at``, the actuators' command at the moment the force first
reached the target ("command", the default: the closing during the dwell adds no squeeze) or
their measured position when the finger locks ("measured", the literal Eq. 3). The two agree
on a stiff, non-backdrivable hand like the Inspire, whose lead screws keep the finger, and so
its force, where it stopped. Under a PD servo the gap between command and measurement is
what presses; holding the measurement lets the finger relax and the grip force fall off, so
"command" is the faithful choice for the simulated hand too.

During the ADVANCE (mode PRESHAPE) the hand holds q_pre, unless a preshape schedule is given
(``preshape_times``, ``preshape_fraction``: the share b ∈ [0, 1] of the way q_pre → q_grasp at
those times after the advance began, e.g. 0 until the arm passes a backed-off pre-grasp wrist
pose, then rising to 1 at the grasp pose): then the reference follows the first leg of the
closing reference to b, and the closing continues from there.

With ``regrip_fraction`` r > 0 a locked finger keeps its grip: when its force falls below
r·F_target for ``lock_dwell`` (the object shifted in the hand, or the lift's load moved it),
its held target advances toward q_squeeze at the closing speed until the force is back at
F_target, then holds again — what a force-limited finger servo such as the Inspire's does on
its own. r = 0 is the literal Eq. 3: a locked finger never moves again.

A finger that never reaches its target ends at q_squeeze. With ``force_feedback=False`` no
finger ever locks: open-loop position control to q_squeeze, the paper's "without force"
ablation (Table III). Every command lies, per actuator, between q_pre and q_squeeze and inside
the joint limits; nothing is ever commanded past q_squeeze.
"""

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem

from omnidex_drake.systems.grasp_phase import HandMode, Phase, hand_mode


class ForceAwareHandController(LeafSystem):
    """Per-finger force-threshold closing.

    .. pydrake_system::

        name: ForceAwareHandController
        input_ports:
        - phase
        - position_measured
        - force_measured
        output_ports:
        - position
        - locked
        - progress

    ``phase`` is the sequencer's ``Phase`` value (1-vector); ``position_measured`` and the
    output ``position`` have one entry per actuator (rad, hand spec order); ``force_measured``
    and ``locked`` (1.0 = locked) one per finger (N, spec finger order); ``progress`` is the
    closing progress s ∈ [0, 1]. ``actuator_finger`` maps each actuator to its finger (-1: no
    finger, e.g. a wrist: it follows the reference, which is constant when q_pre = q_squeeze
    there). Updated every ``update_period`` s (the controller rate); outputs are state, so they
    lag the inputs by one period as on a real controller. A finger locks after its force stayed
    at or above its target for ``lock_dwell`` seconds (debouncing impact spikes). Discrete
    state: [s, mode, locked (nf), held position (nu), last command (nu), updates above the
    target in a row (nf), time in the current mode (s), updates below the re-grip threshold
    in a row (nf), re-gripping (nf)].
    """

    def __init__(
        self,
        *,
        q_initial: np.ndarray,
        q_pre: np.ndarray,
        q_squeeze: np.ndarray,
        lower: np.ndarray,
        upper: np.ndarray,
        target_force: np.ndarray,
        actuator_finger: list[int],
        close_time: float,
        update_period: float,
        force_feedback: bool = True,
        hold_at: str = "command",
        lock_dwell: float = 0.02,
        q_grasp: np.ndarray | None = None,
        preshape_times: np.ndarray | None = None,
        preshape_fraction: np.ndarray | None = None,
        regrip_fraction: float = 0.0,
    ):
        super().__init__()
        if hold_at not in ("command", "measured"):
            raise ValueError(f"hold_at must be 'command' or 'measured', got {hold_at!r}")
        self._hold_measured = hold_at == "measured"
        arrays = [np.asarray(v, float) for v in (q_initial, q_pre, q_squeeze, lower, upper)]
        q_initial, q_pre, q_squeeze, lower, upper = arrays
        n = len(q_pre)
        if any(v.shape != (n,) for v in arrays) or len(actuator_finger) != n:
            raise ValueError(
                "ForceAwareHandController: q_initial, q_pre, q_squeeze, lower, upper and "
                f"actuator_finger must all have {n} entries (one per actuator)"
            )
        for name, v in zip(("q_initial", "q_pre", "q_squeeze"), arrays[:3], strict=True):
            if not np.all(np.isfinite(v)):
                raise ValueError(f"ForceAwareHandController: {name} has NaN or infinity: {v}")
        target_force = np.asarray(target_force, float)
        if target_force.ndim != 1 or not np.all(np.isfinite(target_force) & (target_force > 0)):
            raise ValueError(
                f"ForceAwareHandController: target_force must be positive and finite per "
                f"finger, got {target_force}"
            )
        finger = np.asarray(actuator_finger, int)
        nf = len(target_force)
        if np.any(finger >= nf) or np.any(finger < -1):
            raise ValueError("ForceAwareHandController: actuator_finger index out of range")
        if not (close_time > 0 and update_period > 0):
            raise ValueError("ForceAwareHandController: close_time and update_period must be > 0")
        clamp = lambda q: np.clip(q, lower, upper)  # noqa: E731
        self._q_initial, self._q_pre, self._q_sq = clamp(q_initial), clamp(q_pre), clamp(q_squeeze)
        self._seg_lo = np.minimum(self._q_pre, self._q_sq)
        self._seg_hi = np.maximum(self._q_pre, self._q_sq)
        # the reference passes through q_grasp (where every finger should just touch), so the
        # fingers arrive together instead of one pushing the object before the others
        self._q_grasp = None
        if q_grasp is not None:
            q_grasp = np.asarray(q_grasp, float)
            if q_grasp.shape != (n,) or not np.all(np.isfinite(q_grasp)):
                raise ValueError(
                    f"ForceAwareHandController: q_grasp must be {n} finite numbers, got {q_grasp}"
                )
            self._q_grasp = np.clip(q_grasp, self._seg_lo, self._seg_hi)
            # the progress at which the reference passes q_grasp: in proportion to the way
            # there, so the closing speed stays the same
            first = np.max(np.abs(self._q_grasp - self._q_pre))
            second = np.max(np.abs(self._q_sq - self._q_grasp))
            self._s_grasp = first / (first + second) if first + second > 0 else 0.0
        self._preshape = None
        if preshape_times is not None or preshape_fraction is not None:
            times = np.asarray(preshape_times, float).reshape(-1)
            share = np.asarray(preshape_fraction, float).reshape(-1)
            if self._q_grasp is None:
                raise ValueError("ForceAwareHandController: a preshape schedule needs q_grasp")
            if (
                times.shape != share.shape
                or len(times) < 1
                or not np.all(np.isfinite(times) & np.isfinite(share))
                or np.any(np.diff(times) < 0)
                or np.any((share < 0) | (share > 1))
            ):
                raise ValueError(
                    "ForceAwareHandController: preshape_times (non-decreasing) and "
                    "preshape_fraction (in [0, 1]) must be finite and of one length"
                )
            self._preshape = (times, share)
        self._target, self._finger, self._nf, self._n = target_force, finger, nf, n
        self._period = update_period
        self._rate = update_period / close_time
        if not lock_dwell >= 0:
            raise ValueError("ForceAwareHandController: lock_dwell must be >= 0")
        # updates in a row with the force at or above F_target before a finger locks
        self._dwell = max(1, int(np.ceil(lock_dwell / update_period - 1e-9)))
        self._feedback = bool(force_feedback)
        if not 0.0 <= regrip_fraction < 1.0:
            raise ValueError(
                "ForceAwareHandController: regrip_fraction must be in [0, 1), "
                f"got {regrip_fraction}"
            )
        self._regrip = float(regrip_fraction)
        self._step = self._rate * (self._q_sq - self._q_pre)  # the closing's step per update
        # the actuators of each finger
        self._members = [np.flatnonzero(finger == f) for f in range(nf)]

        self._phase = self.DeclareVectorInputPort("phase", 1)
        self._position_measured = self.DeclareVectorInputPort("position_measured", n)
        self._force_measured = self.DeclareVectorInputPort("force_measured", nf)
        x0 = np.concatenate(
            [
                [0.0, float(HandMode.HOLD_INITIAL)],
                np.zeros(nf),
                self._q_initial,
                self._q_initial,
                np.zeros(nf),
                [0.0],
                np.zeros(2 * nf),
            ]
        )
        self._state = self.DeclareDiscreteState(x0)
        self.DeclarePeriodicDiscreteUpdateEvent(update_period, 0.0, self._update)
        self.DeclareVectorOutputPort("position", n, self._calc_position, {self.xd_ticket()})
        self.DeclareVectorOutputPort("locked", nf, self._calc_locked, {self.xd_ticket()})
        self.DeclareVectorOutputPort("progress", 1, self._calc_progress, {self.xd_ticket()})

    # -- state layout ---------------------------------------------------------------------
    def _split(self, x: np.ndarray):
        nf, n = self._nf, self._n
        locked = x[2 : 2 + nf] > 0.5
        held, last = x[2 + nf : 2 + nf + n], x[2 + nf + n : 2 + nf + 2 * n]
        return x[0], int(round(x[1])), locked, held, last, x[2 + nf + 2 * n : 2 + 2 * nf + 2 * n]

    def _regrip_state(self, x: np.ndarray):
        """(updates below the re-grip threshold in a row, re-gripping) per finger."""
        nf = self._nf
        return x[-2 * nf : -nf], x[-nf:] > 0.5

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        x_now = context.get_discrete_state(self._state).value()
        s, previous, locked, held, last, above = self._split(x_now)
        held, locked, above = held.copy(), locked.copy(), above.copy()
        below, regrip = (v.copy() for v in self._regrip_state(x_now))
        mode = hand_mode(Phase(int(round(self._phase.Eval(context)[0]))))
        elapsed = x_now[-1 - 2 * self._nf] + self._period if mode == previous else 0.0
        if mode is HandMode.HOLD_INITIAL:
            cmd = self._q_initial
        elif mode in (HandMode.OPEN, HandMode.RELEASE) or (
            mode is HandMode.PRESHAPE and self._preshape is None
        ):
            s, locked[:], above[:], below[:], regrip[:] = 0.0, False, 0.0, 0.0, False
            cmd = self._q_pre
        elif mode is HandMode.PRESHAPE:
            locked[:], above[:], below[:], regrip[:] = False, 0.0, 0.0, False
            # the progress at which the reference reaches q_grasp, times the schedule's share
            s = float(np.interp(elapsed, *self._preshape)) * float(np.clip(self._s_grasp, 0, 1))
            cmd = self._reference(s)
        elif mode is HandMode.FREEZE:
            cmd = last
        else:  # CLOSE
            if self._feedback:
                force = self._force_measured.Eval(context)
                if not np.all(np.isfinite(force)):
                    raise ValueError(f"hand.force_measured contains NaN or infinity: {force}")
                # a finger locks once its force has stayed at or above its target for the dwell
                # (an impact spike as it hits the object does not count); "command" holds the
                # command of the moment the force first reached the target (the dwell's start),
                # so the closing during the dwell adds no squeeze
                above = np.where(force >= self._target, above + 1.0, 0.0)
                for f in np.flatnonzero(~locked & (above == 1.0)):
                    held[self._members[f]] = last[self._members[f]]
                measured = self._position_measured.Eval(context) if self._hold_measured else None
                for f in np.flatnonzero(~locked & (above >= self._dwell)):
                    m = self._members[f]
                    if measured is not None:  # paper Eq. 3, literally
                        held[m] = measured[m]
                    locked[f] = True
                if self._regrip > 0.0:
                    # a locked finger whose force stayed below r·F_target for the dwell closes
                    # on from its held target at the closing speed until F_target is back
                    low = locked & (force < self._regrip * self._target)
                    below = np.where(low, below + 1.0, 0.0)
                    regrip = locked & (regrip | (below >= self._dwell)) & (force < self._target)
                    for f in np.flatnonzero(regrip):
                        m = self._members[f]
                        held[m] = np.clip(held[m] + self._step[m], self._seg_lo[m], self._seg_hi[m])
            s = min(1.0, s + self._rate)
            cmd = self._reference(s)
            is_locked = np.where(self._finger >= 0, locked[np.maximum(self._finger, 0)], False)
            cmd = np.where(is_locked, held, cmd)
        # never past q_squeeze, never outside the limits (q_pre, q_squeeze are clamped)
        if mode in (HandMode.CLOSE, HandMode.PRESHAPE):
            cmd = np.clip(cmd, self._seg_lo, self._seg_hi)
        x = np.concatenate(
            [[s, float(mode)], locked.astype(float), held, cmd, above, [elapsed], below, regrip]
        )
        discrete_state.set_value(int(self._state), x)

    def _reference(self, s: float) -> np.ndarray:
        """The closing reference at progress s: linear q_pre → q_squeeze, or piecewise linear
        through q_grasp when it is given."""
        if self._q_grasp is None or self._s_grasp <= 0.0 or self._s_grasp >= 1.0:
            return self._q_pre + s * (self._q_sq - self._q_pre)
        g = self._s_grasp
        if s <= g:
            return self._q_pre + (s / g) * (self._q_grasp - self._q_pre)
        return self._q_grasp + ((s - g) / (1.0 - g)) * (self._q_sq - self._q_grasp)

    def _calc_position(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector(self._split(context.get_discrete_state(self._state).value())[4])

    def _calc_locked(self, context: Context, output: BasicVector) -> None:
        locked = self._split(context.get_discrete_state(self._state).value())[2]
        output.SetFromVector(locked.astype(float))

    def _calc_progress(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector([self._split(context.get_discrete_state(self._state).value())[0]])
