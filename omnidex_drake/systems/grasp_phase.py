"""The phases of one grasp execution, shared by the sequencer and the hand controller.

The sequencer publishes the phase on its ``phase`` port as a 1-vector holding the enum value;
the hand controller maps it to what the fingers do (``hand_mode``).
"""

import enum


class Phase(enum.IntEnum):
    """Grasp-execution phases, in order; values ≥ 10 are terminal failures."""

    MOVE_TO_PREGRASP = 0  # arm to the pre-grasp pose; hand holds its initial posture
    OPEN = 1  # arm holds; hand opens to q_pre
    ADVANCE = 2  # arm advances in a straight line to the grasp pose; hand at q_pre, shaping
    # toward q_grasp over the advance's last stretch when the grasp has a backed-off pre-grasp
    CLOSE = 3  # arm holds; fingers close under force control
    LIFT = 4  # arm lifts; fingers hold (unlocked ones keep closing toward q_squeeze)
    HOLD = 5  # arm holds the lifted pose
    DONE = 6  # success of the sequence (the outcome judges the object)
    FAILED_IK = 10  # no feasible arm plan: no motion at all
    FAILED_NO_CONTACT = 11  # the fingers closed without touching anything: hand opens
    FAILED_DROPPED = 12  # the finger forces vanished while lifting or holding: hand opens
    FAILED_TIMEOUT = 13  # the arm did not reach a segment's end in time: arm stops

    @property
    def failed(self) -> bool:
        return self.value >= 10

    @property
    def terminal(self) -> bool:
        return self is Phase.DONE or self.failed


class HandMode(enum.IntEnum):
    """What the force-aware hand controller does in a phase."""

    HOLD_INITIAL = 0  # command the hand's initial posture
    OPEN = 1  # command q_pre; forget any finger locks
    CLOSE = 2  # close from q_pre toward q_squeeze, locking fingers at F_target
    RELEASE = 3  # command q_pre (after a failure)
    FREEZE = 4  # keep the last command (the whole robot stops)
    PRESHAPE = 5  # q_pre, moving toward q_grasp on the controller's preshape schedule


def hand_mode(phase: Phase) -> HandMode:
    """The hand controller's behaviour in ``phase``."""
    if phase in (Phase.MOVE_TO_PREGRASP, Phase.FAILED_IK):
        return HandMode.HOLD_INITIAL
    if phase is Phase.FAILED_TIMEOUT:
        return HandMode.FREEZE
    if phase is Phase.OPEN:
        return HandMode.OPEN
    if phase is Phase.ADVANCE:
        return HandMode.PRESHAPE
    if phase in (Phase.CLOSE, Phase.LIFT, Phase.HOLD, Phase.DONE):
        return HandMode.CLOSE
    return HandMode.RELEASE
