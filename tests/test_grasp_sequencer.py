"""GraspSequencer: the phase sequence, arm segments, and every failure state."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator
from pydrake.trajectories import PiecewisePolynomial

from omnidex_drake.systems.grasp_phase import HandMode, Phase, hand_mode
from omnidex_drake.systems.grasp_sequencer import GraspSequencer, SequencerConfig

Q0, Q_PRE, Q_GRASP, Q_LIFT = (np.full(2, v) for v in (0.0, 1.0, 1.2, 1.1))


def line(a, b, duration):
    return PiecewisePolynomial.FirstOrderHold([0.0, duration], np.column_stack([a, b]))


SEGMENTS = {
    "approach": line(Q0, Q_PRE, 1.0),
    "advance": line(Q_PRE, Q_GRASP, 0.5),
    "lift": line(Q_GRASP, Q_LIFT, 0.5),
}
CONFIG = SequencerConfig(
    open_time=0.2, arrive_timeout=0.5, settle_time=0.1, close_timeout=1.0, hold_time=0.5
)


class Rig:
    """The sequencer alone; the test plays arm, hand and controller through its inputs."""

    def __init__(self, segments=SEGMENTS):
        self.seq = GraspSequencer(
            q_arm_initial=Q0,
            segments=segments,
            num_fingers=2,
            update_period=0.01,
            config=CONFIG,
        )
        self.sim = Simulator(self.seq)
        self.ctx = self.sim.get_mutable_context()
        self.set(q=Q0, f=[0.0, 0.0], locked=[0.0, 0.0], progress=0.0)
        self.sim.Initialize()

    def set(self, *, q=None, f=None, locked=None, progress=None):
        for name, v in (
            ("arm_position_measured", q),
            ("force_measured", f),
            ("locked", locked),
            ("progress", None if progress is None else [progress]),
        ):
            if v is not None:
                self.seq.GetInputPort(name).FixValue(self.ctx, np.asarray(v, float))

    def phase(self):
        return self.seq.phase(self.ctx)

    def arm(self):
        return self.seq.GetOutputPort("arm_position").Eval(self.ctx)

    def run_until(self, phase, t_max, *, follow=True):
        """Advances, feeding back the commanded arm position as measured, until ``phase``."""
        t = self.ctx.get_time()
        while self.phase() is not phase and t < t_max:
            t += 0.01
            self.sim.AdvanceTo(t)
            if follow:
                self.set(q=self.arm())
        assert self.phase() is phase, f"stuck in {self.phase().name} at t={t:.2f}"


def test_the_full_sequence_succeeds():
    r = Rig()
    assert r.phase() is Phase.MOVE_TO_PREGRASP
    r.sim.AdvanceTo(0.5)
    assert r.arm() == pytest.approx(0.5 * Q_PRE)  # halfway along the approach segment
    r.run_until(Phase.OPEN, 1.2)
    assert r.arm() == pytest.approx(Q_PRE)
    r.run_until(Phase.ADVANCE, 1.5)
    r.run_until(Phase.CLOSE, 2.1)
    assert r.arm() == pytest.approx(Q_GRASP)
    t_close = r.ctx.get_time()
    r.sim.AdvanceTo(t_close + 0.3)
    assert r.phase() is Phase.CLOSE  # waits for locks or full closing
    r.set(f=[2.0, 3.0], locked=[1.0, 1.0])
    r.run_until(Phase.LIFT, t_close + 0.6)
    r.run_until(Phase.HOLD, r.ctx.get_time() + 0.7)
    assert r.arm() == pytest.approx(Q_LIFT)
    r.run_until(Phase.DONE, r.ctx.get_time() + 0.7)
    assert r.phase().terminal and not r.phase().failed


def test_closing_completes_without_every_finger_locked():
    r = Rig()
    r.run_until(Phase.CLOSE, 2.1)
    r.set(f=[0.0, 1.5], locked=[0.0, 0.0], progress=1.0)  # one finger touching, none locked
    r.run_until(Phase.LIFT, r.ctx.get_time() + 0.3)


def test_no_plan_means_failed_ik_and_no_motion():
    r = Rig(segments=None)
    assert r.phase() is Phase.FAILED_IK
    r.sim.AdvanceTo(1.0)
    assert r.phase() is Phase.FAILED_IK
    assert r.arm() == pytest.approx(Q0)
    assert hand_mode(Phase.FAILED_IK) is HandMode.HOLD_INITIAL


def test_no_contact_fails_cleanly():
    r = Rig()
    r.run_until(Phase.CLOSE, 2.1)
    r.set(progress=1.0)  # closed all the way, nothing touched
    r.run_until(Phase.FAILED_NO_CONTACT, r.ctx.get_time() + 0.3)
    assert r.arm() == pytest.approx(Q_GRASP)  # the arm holds
    assert hand_mode(Phase.FAILED_NO_CONTACT) is HandMode.RELEASE


def test_close_timeout_without_contact():
    r = Rig()
    r.run_until(Phase.CLOSE, 2.1)
    r.run_until(Phase.FAILED_NO_CONTACT, r.ctx.get_time() + 1.1)


def test_a_dropped_object_fails_during_lift():
    r = Rig()
    r.run_until(Phase.CLOSE, 2.1)
    r.set(f=[2.0, 3.0], locked=[1.0, 1.0])
    r.run_until(Phase.LIFT, r.ctx.get_time() + 0.3)
    r.sim.AdvanceTo(r.ctx.get_time() + 0.1)
    r.set(f=[0.05, 0.0])  # forces vanish: the object slipped out
    r.run_until(Phase.FAILED_DROPPED, r.ctx.get_time() + 0.3)
    held = r.arm().copy()
    r.sim.AdvanceTo(r.ctx.get_time() + 0.5)
    assert r.arm() == pytest.approx(held)  # the arm stops where it was


def test_a_short_force_dip_is_not_a_drop():
    r = Rig()
    r.run_until(Phase.CLOSE, 2.1)
    r.set(f=[2.0, 3.0], locked=[1.0, 1.0])
    r.run_until(Phase.LIFT, r.ctx.get_time() + 0.3)
    r.set(f=[0.0, 0.0])
    r.sim.AdvanceTo(r.ctx.get_time() + 0.05)  # shorter than drop_time
    r.set(f=[2.0, 3.0])
    r.run_until(Phase.DONE, r.ctx.get_time() + 1.5)


def test_an_arm_that_does_not_arrive_times_out():
    r = Rig()
    r.set(q=Q0)  # the arm never moves
    r.run_until(Phase.FAILED_TIMEOUT, 1.7, follow=False)
    assert r.ctx.get_time() == pytest.approx(1.0 + CONFIG.arrive_timeout, abs=0.02)
    assert r.arm() == pytest.approx(Q0)  # holds where it is


def test_bad_segments_are_refused():
    with pytest.raises(ValueError, match="lack"):
        GraspSequencer(
            q_arm_initial=Q0,
            segments={"approach": SEGMENTS["approach"]},
            num_fingers=2,
            update_period=0.01,
        )
    with pytest.raises(ValueError, match="expected 3×1"):
        GraspSequencer(
            q_arm_initial=np.zeros(3), segments=SEGMENTS, num_fingers=2, update_period=0.01
        )


def test_forces_falling_well_below_their_lift_level_are_a_drop():
    r = Rig()
    r.run_until(Phase.CLOSE, 2.1)
    r.set(f=[20.0, 20.0], locked=[1.0, 1.0])
    r.run_until(Phase.LIFT, r.ctx.get_time() + 0.3)
    r.set(f=[2.0, 1.0])  # far above drop_force, but 7.5 % of the 40 N at the lift's start
    r.run_until(Phase.FAILED_DROPPED, r.ctx.get_time() + 0.3)
