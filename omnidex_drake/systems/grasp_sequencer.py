"""``GraspSequencer``: runs one grasp execution phase by phase and commands the arm.

Phases (``grasp_phase.Phase``): move to the pre-grasp → open the hand to q_pre → advance to the
grasp → close under force control → lift → hold → done. The arm follows the planned joint
trajectories of the approach, advance and lift segments (each timed from the start of its
phase) and holds the end of the last one otherwise. Transitions and failures:

- a segment ends when its duration has passed and the measured arm joints are within
  ``arrive_tolerance`` of its end; not within ``arrive_timeout`` after → FAILED_TIMEOUT (the
  arm holds where it is, the hand freezes);
- no plan (the IK was infeasible) → FAILED_IK from the start: the arm holds its initial
  position, the hand its initial posture; nothing moves;
- CLOSE ends once every finger is locked, or when the closing has run its course and
  ``settle_time`` passed; if then no finger force reaches ``contact_force`` → FAILED_NO_CONTACT
  (the hand opens, the arm holds); ``close_timeout`` bounds the phase;
- in LIFT and HOLD, a total finger force below ``drop_force``, or below ``drop_fraction`` of
  the total at the start of the lift, for ``drop_time`` → FAILED_DROPPED (the hand opens, the
  arm holds).

It reads only controller-side signals (measured arm joints, finger forces, the hand
controller's locks and progress), never simulation ground truth, so it runs on hardware too.
"""

import dataclasses as dc

import numpy as np
from pydrake.systems.framework import BasicVector, Context, DiscreteValues, LeafSystem
from pydrake.trajectories import Trajectory

from omnidex_drake.systems.grasp_phase import Phase

# the phases in which the arm follows a planned segment, and the segment's name
SEGMENT_OF_PHASE = {
    Phase.MOVE_TO_PREGRASP: "approach",
    Phase.ADVANCE: "advance",
    Phase.LIFT: "lift",
}


@dc.dataclass(kw_only=True)
class SequencerConfig:
    """Timing and thresholds of the grasp sequence."""

    # Time to open the hand from its initial posture to q_pre (s).
    open_time: float = 0.6
    # Largest arm joint error (rad) at which a segment counts as reached.
    arrive_tolerance: float = 0.02
    # Time after a segment's duration within which the arm must arrive (s).
    arrive_timeout: float = 2.0
    # Time the fingers get, after the closing ran its course, to build force (s).
    settle_time: float = 0.3
    # Longest CLOSE phase (s).
    close_timeout: float = 6.0
    # A finger force above this (N) counts as contact.
    contact_force: float = 0.2
    # The object counts as dropped when the total finger force stays, for drop_time (s), below
    # drop_force (N) or below drop_fraction of the total when the lift began.
    drop_force: float = 0.2
    drop_fraction: float = 0.2
    drop_time: float = 0.15
    # Time the lifted object is held (s); DESIGN.md: hold 2 s.
    hold_time: float = 2.0


class GraspSequencer(LeafSystem):
    """The grasp state machine and arm trajectory source.

    .. pydrake_system::

        name: GraspSequencer
        input_ports:
        - arm_position_measured
        - force_measured
        - locked
        - progress
        output_ports:
        - arm_position
        - phase

    ``arm_position_measured`` / ``arm_position``: arm joints (rad, arm spec order);
    ``force_measured`` and ``locked``: per finger (N, 1.0 = locked) from the station and the
    hand controller; ``progress``: the hand controller's closing progress; ``phase``: the
    ``Phase`` value (1-vector). ``segments`` maps "approach", "advance" and "lift" to joint
    trajectories timed from 0; ``None`` means no feasible plan (FAILED_IK). Discrete state:
    [phase, phase start time, a time mark (CLOSE: closing complete; LIFT/HOLD: start of low
    force; −1 = none), total finger force at the start of the lift, arm hold position (na)],
    updated every
    ``update_period`` s; ``arm_position`` is a function of that state and time.
    """

    def __init__(
        self,
        *,
        q_arm_initial: np.ndarray,
        segments: dict[str, Trajectory] | None,
        num_fingers: int,
        update_period: float,
        config: SequencerConfig | None = None,
    ):
        super().__init__()
        q0 = np.asarray(q_arm_initial, float)
        na = len(q0)
        if not np.all(np.isfinite(q0)):
            raise ValueError(f"GraspSequencer: q_arm_initial has NaN or infinity: {q0}")
        self._config = config or SequencerConfig()
        self._segments = None
        if segments is not None:
            missing = set(SEGMENT_OF_PHASE.values()) - set(segments)
            if missing:
                raise ValueError(f"GraspSequencer: segments lack {sorted(missing)}")
            for name, traj in segments.items():
                if traj.rows() != na or traj.cols() != 1:
                    raise ValueError(
                        f"GraspSequencer: segment {name!r} is {traj.rows()}×{traj.cols()}, "
                        f"expected {na}×1"
                    )
            self._segments = dict(segments)
        self._na, self._nf = na, num_fingers
        self._arm_measured = self.DeclareVectorInputPort("arm_position_measured", na)
        self._force = self.DeclareVectorInputPort("force_measured", num_fingers)
        self._locked = self.DeclareVectorInputPort("locked", num_fingers)
        self._progress = self.DeclareVectorInputPort("progress", 1)
        start = Phase.MOVE_TO_PREGRASP if self._segments is not None else Phase.FAILED_IK
        self._state = self.DeclareDiscreteState(
            np.concatenate([[float(start), 0.0, -1.0, 0.0], q0])
        )
        self.DeclarePeriodicDiscreteUpdateEvent(update_period, 0.0, self._update)
        self.DeclareVectorOutputPort(
            "arm_position", na, self._calc_arm_position, {self.xd_ticket(), self.time_ticket()}
        )
        self.DeclareVectorOutputPort("phase", 1, self._calc_phase, {self.xd_ticket()})

    def phase(self, context: Context) -> Phase:
        """The current phase, from this system's context."""
        return Phase(int(round(context.get_discrete_state(self._state).value()[0])))

    def _segment_end(self, phase: Phase) -> np.ndarray:
        traj = self._segments[SEGMENT_OF_PHASE[phase]]
        return traj.value(traj.end_time()).ravel()

    def _arm_command(self, phase: Phase, t_phase: float, q_hold: np.ndarray) -> np.ndarray:
        if phase in SEGMENT_OF_PHASE and self._segments is not None:
            traj = self._segments[SEGMENT_OF_PHASE[phase]]
            return traj.value(min(max(t_phase, 0.0), traj.end_time())).ravel()
        return q_hold

    def _update(self, context: Context, discrete_state: DiscreteValues) -> None:
        cfg, t = self._config, context.get_time()
        x = context.get_discrete_state(self._state).value()
        phase, t0, t_low, f_lift = Phase(int(round(x[0]))), x[1], float(x[2]), float(x[3])
        q_hold = x[4:].copy()
        t_phase = t - t0
        new = phase
        if phase in SEGMENT_OF_PHASE and self._segments is not None:
            duration = self._segments[SEGMENT_OF_PHASE[phase]].end_time()
            end = self._segment_end(phase)
            q_meas = self._arm_measured.Eval(context)
            if t_phase >= duration:
                if np.max(np.abs(q_meas - end)) <= cfg.arrive_tolerance:
                    new = {
                        Phase.MOVE_TO_PREGRASP: Phase.OPEN,
                        Phase.ADVANCE: Phase.CLOSE,
                        Phase.LIFT: Phase.HOLD,
                    }[phase]
                    q_hold = end
                elif t_phase >= duration + cfg.arrive_timeout:
                    new, q_hold = Phase.FAILED_TIMEOUT, q_meas.copy()
        elif phase is Phase.OPEN and t_phase >= cfg.open_time:
            new = Phase.ADVANCE
        elif phase is Phase.CLOSE:
            # the third state slot holds, in CLOSE, when the closing ran its course (or −1)
            locked = self._locked.Eval(context) > 0.5
            if t_low < 0 and self._progress.Eval(context)[0] >= 1.0:
                t_low = t
            settled = t_phase >= cfg.settle_time and locked.all()
            settled |= t_low >= 0 and t - t_low >= cfg.settle_time
            if settled or t_phase >= cfg.close_timeout:
                force = self._force.Eval(context)
                contact = np.any(force >= cfg.contact_force) or locked.any()
                new = Phase.LIFT if contact else Phase.FAILED_NO_CONTACT
        elif phase is Phase.HOLD and t_phase >= cfg.hold_time:
            new = Phase.DONE
        if phase in (Phase.LIFT, Phase.HOLD) and new is phase:
            total = float(np.sum(self._force.Eval(context)))
            if total < max(cfg.drop_force, cfg.drop_fraction * f_lift):
                t_low = t if t_low < 0 else t_low
                if t - t_low >= cfg.drop_time:
                    new = Phase.FAILED_DROPPED
                    q_hold = self._arm_command(phase, t_phase, q_hold)
            else:
                t_low = -1.0
        if new is not phase:
            t0, t_low = t, -1.0
            if new is Phase.LIFT:
                f_lift = float(np.sum(self._force.Eval(context)))
        discrete_state.set_value(
            int(self._state), np.concatenate([[float(new), t0, t_low, f_lift], q_hold])
        )

    def _calc_arm_position(self, context: Context, output: BasicVector) -> None:
        x = context.get_discrete_state(self._state).value()
        phase = Phase(int(round(x[0])))
        output.SetFromVector(self._arm_command(phase, context.get_time() - x[1], x[4:]))

    def _calc_phase(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector([context.get_discrete_state(self._state).value()[0]])
