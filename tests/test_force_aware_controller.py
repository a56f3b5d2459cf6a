"""ForceAwareHandController: per-finger locking at F_target, holding, never past q_squeeze."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from omnidex_drake.systems.force_aware_controller import ForceAwareHandController
from omnidex_drake.systems.grasp_phase import Phase

# three actuators: finger 0 has actuators 0 and 1, finger 1 has actuator 2 (closing negative)
Q_PRE = np.array([0.0, 0.1, 0.0])
Q_SQ = np.array([1.0, 0.9, -1.2])
LOWER, UPPER = np.array([0.0, 0.0, -1.5]), np.array([1.5, 1.5, 0.0])


def controller(**overrides) -> ForceAwareHandController:
    """The test controller; ``overrides`` replace its arguments."""
    kw = dict(
        q_initial=np.array([0.2, 0.2, -0.1]),
        q_pre=Q_PRE,
        q_squeeze=Q_SQ,
        lower=LOWER,
        upper=UPPER,
        target_force=np.array([2.0, 3.0]),
        actuator_finger=[0, 0, 1],
        close_time=1.0,
        update_period=0.01,
    )
    return ForceAwareHandController(**{**kw, **overrides})


def make(force_feedback=True, close_time=1.0, hold_at="measured", lock_dwell=0.0):
    c = controller(
        close_time=close_time,
        force_feedback=force_feedback,
        hold_at=hold_at,
        lock_dwell=lock_dwell,
    )
    sim = Simulator(c)
    ctx = sim.get_mutable_context()
    c.GetInputPort("phase").FixValue(ctx, [float(Phase.MOVE_TO_PREGRASP)])
    c.GetInputPort("position_measured").FixValue(ctx, np.zeros(3))
    c.GetInputPort("force_measured").FixValue(ctx, np.zeros(2))
    sim.Initialize()
    return c, sim, ctx


def out(c, ctx, name="position"):
    return c.GetOutputPort(name).Eval(ctx).copy()


def set_inputs(c, ctx, *, phase=None, q=None, f=None):
    if phase is not None:
        c.GetInputPort("phase").FixValue(ctx, [float(phase)])
    if q is not None:
        c.GetInputPort("position_measured").FixValue(ctx, np.asarray(q, float))
    if f is not None:
        c.GetInputPort("force_measured").FixValue(ctx, np.asarray(f, float))


def test_holds_initial_then_opens_to_q_pre():
    c, sim, ctx = make()
    sim.AdvanceTo(0.1)
    assert out(c, ctx) == pytest.approx([0.2, 0.2, -0.1])
    set_inputs(c, ctx, phase=Phase.OPEN)
    sim.AdvanceTo(0.2)
    assert out(c, ctx) == pytest.approx(Q_PRE)


def test_fingers_lock_independently_and_hold():
    c, sim, ctx = make()
    set_inputs(c, ctx, phase=Phase.OPEN)
    sim.AdvanceTo(0.1)
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.4)  # ~30 % closed, no force yet
    cmd = out(c, ctx)
    assert np.all(np.abs(cmd - Q_PRE) > 0.1)
    assert out(c, ctx, "locked") == pytest.approx([0.0, 0.0])
    # finger 0 touches: its force crosses 2 N at the measured position
    q_touch = np.array([0.3, 0.35, -0.4])
    set_inputs(c, ctx, q=q_touch, f=[2.5, 0.5])
    sim.AdvanceTo(0.42)
    assert out(c, ctx, "locked") == pytest.approx([1.0, 0.0])
    cmd = out(c, ctx)
    assert cmd[:2] == pytest.approx(q_touch[:2])  # paper Eq. 3: hold the current position
    # finger 1 keeps closing; finger 0 stays put even when its force drops again
    set_inputs(c, ctx, f=[0.0, 0.5])
    sim.AdvanceTo(0.7)
    cmd2 = out(c, ctx)
    assert cmd2[:2] == pytest.approx(q_touch[:2])
    assert cmd2[2] < cmd[2] - 0.2
    # finger 1 locks later at its own target
    set_inputs(c, ctx, q=[0.3, 0.35, -0.8], f=[0.0, 3.1])
    sim.AdvanceTo(0.72)
    assert out(c, ctx, "locked") == pytest.approx([1.0, 1.0])
    assert out(c, ctx)[2] == pytest.approx(-0.8)
    # lifting keeps the locks
    set_inputs(c, ctx, phase=Phase.LIFT, f=[0.0, 0.0])
    sim.AdvanceTo(1.5)
    assert out(c, ctx) == pytest.approx([0.3, 0.35, -0.8])


def test_never_commands_past_q_squeeze():
    c, sim, ctx = make(close_time=0.3)
    set_inputs(c, ctx, phase=Phase.CLOSE)
    # a measured position beyond q_squeeze (overshoot) at the moment of locking is clamped
    set_inputs(c, ctx, q=[1.4, 1.2, -1.4])
    sim.AdvanceTo(0.5)
    assert out(c, ctx) == pytest.approx(Q_SQ)
    assert out(c, ctx, "progress")[0] == pytest.approx(1.0)
    set_inputs(c, ctx, f=[5.0, 5.0])
    for t in np.arange(0.51, 1.0, 0.05):
        sim.AdvanceTo(t)
        cmd = out(c, ctx)
        assert np.all(cmd >= np.minimum(Q_PRE, Q_SQ) - 1e-12)
        assert np.all(cmd <= np.maximum(Q_PRE, Q_SQ) + 1e-12)
        assert np.all((cmd >= LOWER) & (cmd <= UPPER))


def test_without_force_feedback_it_closes_to_q_squeeze():
    c, sim, ctx = make(force_feedback=False)
    set_inputs(c, ctx, phase=Phase.CLOSE, f=[50.0, 50.0])
    sim.AdvanceTo(1.2)
    assert out(c, ctx, "locked") == pytest.approx([0.0, 0.0])
    assert out(c, ctx) == pytest.approx(Q_SQ)


def test_release_after_a_failure_opens_and_timeout_freezes():
    c, sim, ctx = make()
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.5)
    set_inputs(c, ctx, phase=Phase.FAILED_DROPPED)
    sim.AdvanceTo(0.6)
    assert out(c, ctx) == pytest.approx(Q_PRE)
    c, sim, ctx = make()
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.5)
    frozen = out(c, ctx)
    set_inputs(c, ctx, phase=Phase.FAILED_TIMEOUT, f=[9.0, 9.0])
    sim.AdvanceTo(0.8)
    assert out(c, ctx) == pytest.approx(frozen)


def test_bad_parameters_are_refused():
    with pytest.raises(ValueError, match="q_squeeze has NaN"):
        controller(q_squeeze=np.array([1.0, np.nan, 0.0]))
    with pytest.raises(ValueError, match="target_force must be positive"):
        controller(target_force=np.array([2.0, -1.0]))
    with pytest.raises(ValueError, match="one per actuator"):
        controller(q_pre=np.zeros(2))
    with pytest.raises(ValueError, match="out of range"):
        controller(actuator_finger=[0, 0, 2])


def test_nan_force_is_an_error():
    c, sim, ctx = make()
    set_inputs(c, ctx, phase=Phase.CLOSE, f=[np.nan, 0.0])
    with pytest.raises(ValueError, match="force_measured contains NaN"):
        sim.AdvanceTo(0.05)


def test_hold_at_command_keeps_the_last_command():
    c, sim, ctx = make(hold_at="command")
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.3)
    before = out(c, ctx)
    set_inputs(c, ctx, q=[0.05, 0.1, -0.05], f=[2.5, 0.0])  # the finger lags its command
    sim.AdvanceTo(0.31)
    after = out(c, ctx)
    assert after[:2] == pytest.approx(before[:2])  # holds the command, not the lagging joint
    assert after[2] < before[2]  # the other finger keeps closing
    with pytest.raises(ValueError, match="hold_at"):
        make(hold_at="somewhere")


def test_a_lock_holds_the_command_of_the_moment_the_force_reached_its_target():
    """With a dwell, the finger locks only after its force stayed up for it; what it holds is
    the command of the moment its force first reached the target, not the one the closing had
    reached by the lock (which would press on past the target through the dwell)."""
    c, sim, ctx = make(hold_at="command", lock_dwell=0.05)
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.3)
    set_inputs(c, ctx, f=[2.5, 0.0])
    sim.AdvanceTo(0.305)  # the first update that sees the force
    at_contact = out(c, ctx)
    sim.AdvanceTo(0.36)  # 5 updates above the target: locked
    assert out(c, ctx, "locked") == pytest.approx([1.0, 0.0])
    sim.AdvanceTo(0.5)
    q = out(c, ctx)
    assert q[:2] == pytest.approx(at_contact[:2], abs=0.011)  # within one update's step
    assert np.all(np.abs(q[:2] - Q_PRE[:2]) < np.abs(at_contact[:2] - Q_PRE[:2]) + 0.011)
    assert q[2] < at_contact[2] - 0.1  # the other finger kept closing


def test_a_force_spike_shorter_than_the_dwell_does_not_lock():
    c, sim, ctx = make(lock_dwell=0.05)
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.2)
    set_inputs(c, ctx, f=[5.0, 0.0])  # an impact spike: 3 updates above the target
    sim.AdvanceTo(0.23)
    set_inputs(c, ctx, f=[0.5, 0.0])
    sim.AdvanceTo(0.3)
    assert out(c, ctx, "locked") == pytest.approx([0.0, 0.0])
    set_inputs(c, ctx, f=[5.0, 0.0])  # a steady force: locks after 5 updates
    sim.AdvanceTo(0.34)
    assert out(c, ctx, "locked") == pytest.approx([0.0, 0.0])
    sim.AdvanceTo(0.36)
    assert out(c, ctx, "locked") == pytest.approx([1.0, 0.0])


def test_closing_passes_through_the_grasp_pose_at_constant_speed():
    q_grasp = np.array([0.5, 0.5, -0.6])
    c = controller(q_initial=Q_PRE, q_grasp=q_grasp)
    # the largest way: pre -> grasp 0.6 rad, grasp -> squeeze 0.6 rad: q_grasp at s = 0.5
    assert c._reference(0.5) == pytest.approx(q_grasp)
    assert c._reference(1.0) == pytest.approx(Q_SQ)
    assert c._reference(0.25) == pytest.approx(0.5 * (Q_PRE + q_grasp))
    # q_grasp = q_pre (no way to go before contact): the straight line, same speed
    c2 = controller(q_initial=Q_PRE, q_grasp=Q_PRE)
    assert c2._reference(0.5) == pytest.approx(Q_PRE + 0.5 * (Q_SQ - Q_PRE))


def test_the_advance_shapes_the_hand_from_q_pre_to_q_grasp_on_schedule():
    """A preshape schedule (a backed-off pre-grasp) moves the reference q_pre → q_grasp over
    the advance; the closing then continues from q_grasp, never past q_squeeze."""
    q_grasp = np.array([0.5, 0.5, -0.6])
    c = controller(
        q_grasp=q_grasp, preshape_times=[0.0, 0.2, 0.4], preshape_fraction=[0.0, 0.0, 1.0]
    )
    sim = Simulator(c)
    ctx = sim.get_mutable_context()
    set_inputs(c, ctx, phase=Phase.ADVANCE, q=np.zeros(3), f=np.zeros(2))
    sim.Initialize()
    sim.AdvanceTo(0.15)
    np.testing.assert_allclose(out(c, ctx), Q_PRE, atol=1e-9)  # 0 until the pre-grasp pose
    sim.AdvanceTo(0.305)  # halfway through the shaping
    np.testing.assert_allclose(out(c, ctx), Q_PRE + 0.5 * (q_grasp - Q_PRE), atol=0.03)
    sim.AdvanceTo(0.6)
    np.testing.assert_allclose(out(c, ctx), q_grasp, atol=1e-9)
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.63)  # closing resumes from q_grasp toward q_squeeze
    q = out(c, ctx)
    assert np.all(np.abs(q - q_grasp) < 0.1) and np.all(np.abs(Q_SQ - q) < np.abs(Q_SQ - q_grasp))
    sim.AdvanceTo(3.0)
    np.testing.assert_allclose(out(c, ctx), Q_SQ, atol=1e-9)


def test_without_a_preshape_schedule_the_advance_holds_q_pre():
    c, sim, ctx = make()
    set_inputs(c, ctx, phase=Phase.ADVANCE)
    sim.AdvanceTo(0.5)
    np.testing.assert_allclose(out(c, ctx), Q_PRE)


@pytest.mark.parametrize(
    "kw",
    [
        dict(preshape_times=[0.0, 1.0], preshape_fraction=[0.0, 1.0]),  # no q_grasp
        dict(q_grasp=Q_PRE, preshape_times=[0.0, 1.0], preshape_fraction=[0.0, 1.5]),
        dict(q_grasp=Q_PRE, preshape_times=[1.0, 0.0], preshape_fraction=[0.0, 1.0]),
        dict(q_grasp=Q_PRE, preshape_times=[0.0, 1.0], preshape_fraction=[0.0]),
        dict(q_grasp=Q_PRE, preshape_times=[0.0, np.nan], preshape_fraction=[0.0, 1.0]),
    ],
)
def test_a_bad_preshape_schedule_is_refused(kw):
    with pytest.raises(ValueError, match="preshape"):
        controller(**kw)


def make_regrip(fraction):
    c = controller(regrip_fraction=fraction, hold_at="command", lock_dwell=0.02)
    sim = Simulator(c)
    ctx = sim.get_mutable_context()
    set_inputs(c, ctx, phase=Phase.OPEN, q=np.zeros(3), f=np.zeros(2))
    sim.Initialize()
    sim.AdvanceTo(0.1)
    set_inputs(c, ctx, phase=Phase.CLOSE)
    sim.AdvanceTo(0.4)
    set_inputs(c, ctx, f=[2.5, 0.0])  # finger 0 at its target: it locks
    sim.AdvanceTo(0.5)
    assert out(c, ctx, "locked") == pytest.approx([1.0, 0.0])
    return c, sim, ctx


def test_a_locked_finger_that_loses_its_grip_closes_on_until_the_force_is_back():
    c, sim, ctx = make_regrip(0.5)
    held = out(c, ctx)[:2]
    set_inputs(c, ctx, f=[1.5, 0.0])  # 75 % of the target: above the re-grip threshold
    sim.AdvanceTo(0.7)
    assert out(c, ctx)[:2] == pytest.approx(held)
    set_inputs(c, ctx, f=[0.5, 0.0])  # the object shifted: the grip fell below half
    sim.AdvanceTo(0.8)
    moved = out(c, ctx)[:2]
    # closing on at the closing speed (1 / close_time of q_pre → q_squeeze per second)
    assert np.all(moved > held)
    assert moved - held == pytest.approx(0.08 * (Q_SQ - Q_PRE)[:2], abs=0.02)
    set_inputs(c, ctx, f=[1.5, 0.0])  # still short of the target: it keeps closing
    sim.AdvanceTo(0.9)
    assert np.all(out(c, ctx)[:2] > moved)
    set_inputs(c, ctx, f=[2.2, 0.0])  # back at the target: it holds there
    sim.AdvanceTo(0.95)
    again = out(c, ctx)[:2]
    sim.AdvanceTo(1.2)
    assert out(c, ctx)[:2] == pytest.approx(again)
    assert out(c, ctx, "locked") == pytest.approx([1.0, 0.0])
    # a grip that never comes back ends at q_squeeze, never past it
    set_inputs(c, ctx, f=[0.0, 0.0])
    sim.AdvanceTo(3.0)
    assert out(c, ctx)[:2] == pytest.approx(Q_SQ[:2])


def test_without_regrip_a_locked_finger_never_moves_again():
    c, sim, ctx = make_regrip(0.0)
    held = out(c, ctx)[:2]
    set_inputs(c, ctx, f=[0.0, 0.0])
    sim.AdvanceTo(1.5)
    assert out(c, ctx)[:2] == pytest.approx(held)


def test_regrip_fraction_outside_zero_to_one_is_refused():
    for bad in (-0.1, 1.0, float("nan")):
        with pytest.raises(ValueError, match="regrip_fraction"):
            controller(regrip_fraction=bad)
