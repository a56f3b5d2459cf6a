"""Unit tests of SimHandServo: clamping, force-ceiling latch, release and bad input."""

import numpy as np
import pytest

from omnidex_drake.systems import SimHandServo


def make_servo(**kwargs):
    # two actuators on two fingers; the second closes with decreasing q
    servo = SimHandServo(
        lower=np.array([0.0, -1.0]),
        upper=np.array([1.5, 0.0]),
        closing_sign=np.array([1.0, -1.0]),
        actuator_finger=[0, 1],
        num_fingers=2,
        update_period=0.001,
        **kwargs,
    )
    context = servo.CreateDefaultContext()
    return servo, context


def fix(servo, context, *, q, limit, q_meas, force):
    servo.GetInputPort("position").FixValue(context, np.asarray(q, float))
    servo.GetInputPort("force_limit").FixValue(context, np.asarray(limit, float))
    servo.GetInputPort("position_measured").FixValue(context, np.asarray(q_meas, float))
    servo.GetInputPort("force_measured").FixValue(context, np.asarray(force, float))


def step(servo, context):
    update = servo.EvalUniquePeriodicDiscreteUpdate(context)
    context.SetDiscreteState(update)


def desired(servo, context):
    """The set-point after one servo update (the output is a state read)."""
    step(servo, context)
    return servo.GetOutputPort("desired_state").Eval(context)


def test_the_initial_set_point_is_held_until_the_first_update():
    servo, context = make_servo()
    servo.set_initial_position(context, [0.4, 0.5])
    np.testing.assert_array_equal(
        servo.GetOutputPort("desired_state").Eval(context), [0.4, 0.0, 0.0, 0.0]
    )
    with_default, default_context = make_servo(initial_position=np.array([0.7, -0.2]))
    np.testing.assert_array_equal(
        with_default.GetOutputPort("desired_state").Eval(default_context), [0.7, -0.2, 0.0, 0.0]
    )


def test_commands_are_clamped_to_the_joint_limits():
    servo, context = make_servo()
    fix(servo, context, q=[2.0, -3.0], limit=[10, 10], q_meas=[0, 0], force=[0, 0])
    np.testing.assert_array_equal(desired(servo, context), [1.5, -1.0, 0.0, 0.0])


def test_force_at_the_ceiling_holds_the_set_point_per_finger():
    servo, context = make_servo()
    servo.set_initial_position(context, [0.7, -0.5])  # the set-point the servo applies now
    fix(servo, context, q=[1.2, -0.8], limit=[5, 5], q_meas=[0.6, -0.3], force=[5.0, 1.0])
    q_d = desired(servo, context)[:2]
    # finger 0 reached its ceiling: it keeps the set-point it had (0.1 rad past where it
    # is: the PD gap that presses), not its measured position, nor the new command
    assert q_d[0] == pytest.approx(0.7)
    assert q_d[1] == pytest.approx(-0.8)  # finger 1 did not: still commanded
    # It keeps holding when the command closes on and the force later drops (the held
    # set-point does not creep).
    fix(servo, context, q=[1.4, -0.8], limit=[5, 5], q_meas=[0.61, -0.5], force=[3.0, 1.0])
    assert desired(servo, context)[0] == pytest.approx(0.7)


def test_a_held_set_point_is_never_beyond_the_command():
    servo, context = make_servo()
    servo.set_initial_position(context, [0.9, -0.5])
    # the command opened to 0.8 (still past the measured 0.6) as the force hit the ceiling:
    # the finger holds the command, not the earlier, more closed set-point
    fix(servo, context, q=[0.8, -0.8], limit=[5, 5], q_meas=[0.6, -0.3], force=[5.0, 0.0])
    assert desired(servo, context)[0] == pytest.approx(0.8)


def test_an_opening_command_releases_the_latch():
    servo, context = make_servo()
    servo.set_initial_position(context, [0.7, -0.5])
    fix(servo, context, q=[1.2, -0.8], limit=[5, 5], q_meas=[0.6, -0.3], force=[5.0, 5.0])
    np.testing.assert_allclose(desired(servo, context)[:2], [0.7, -0.5])
    # commands that open past the held positions go through and release the latch
    fix(servo, context, q=[0.2, -0.1], limit=[5, 5], q_meas=[0.6, -0.3], force=[5.0, 5.0])
    np.testing.assert_allclose(desired(servo, context)[:2], [0.2, -0.1])
    held = context.get_discrete_state(0).get_value()[:2]
    np.testing.assert_array_equal(held, [0.0, 0.0])


def test_no_latch_when_the_command_does_not_close_further():
    servo, context = make_servo()
    fix(servo, context, q=[0.3, -0.1], limit=[5, 5], q_meas=[0.6, -0.3], force=[9.0, 9.0])
    np.testing.assert_allclose(desired(servo, context)[:2], [0.3, -0.1])


def test_nan_commands_and_limits_are_refused():
    servo, context = make_servo()
    fix(servo, context, q=[np.nan, 0.0], limit=[5, 5], q_meas=[0, 0], force=[0, 0])
    with pytest.raises(ValueError, match="hand.position contains NaN"):
        desired(servo, context)
    fix(servo, context, q=[0.1, 0.0], limit=[np.nan, 5], q_meas=[0, 0], force=[0, 0])
    with pytest.raises(ValueError, match="hand.force_limit contains NaN"):
        desired(servo, context)


def test_mismatched_sizes_are_refused():
    with pytest.raises(ValueError, match="differ in size"):
        SimHandServo(
            lower=np.zeros(2),
            upper=np.ones(3),
            closing_sign=np.ones(2),
            actuator_finger=[0, 1],
            num_fingers=2,
            update_period=0.001,
        )


def test_an_actuator_that_moves_no_finger_is_never_force_limited():
    servo = SimHandServo(
        lower=np.array([0.0, -1.0]),
        upper=np.array([1.5, 1.0]),
        closing_sign=np.array([1.0, 1.0]),
        actuator_finger=[0, -1],  # the second is a wrist
        num_fingers=1,
        update_period=0.001,
    )
    context = servo.CreateDefaultContext()
    servo.set_initial_position(context, [0.6, 0.3])
    fix(servo, context, q=[1.0, 0.8], limit=[9, 5], q_meas=[0.5, 0.2], force=[9.0])
    np.testing.assert_allclose(desired(servo, context)[:2], [0.6, 0.8])
