"""The physics default of the target grip force."""

import pytest

from omnidex_drake.generation import TargetForceConfig, physics_target_force
from omnidex_drake.objects import load_object_spec


def test_balances_the_weight_with_the_safety_factor():
    can = load_object_spec("can")
    f = physics_target_force(mass_kg=can.mass_kg, friction=can.friction, num_contacts=5)
    # n·μ·F = s·m·g with s = 3
    assert 5 * can.friction * f == pytest.approx(3.0 * can.mass_kg * 9.80665)


def _five_finger_cup_force(cup, **kw) -> float:
    """The physics default for the paper cup under five fingertips."""
    return physics_target_force(
        mass_kg=cup.mass_kg,
        friction=cup.friction,
        num_contacts=5,
        fragility_limit_N=cup.fragility_limit_N,
        **kw,
    )


def test_floor_and_fragility_cap():
    cup = load_object_spec("paper_cup")
    f = _five_finger_cup_force(cup)
    assert f == pytest.approx(1.0)  # the floor: the cup weighs 7 g
    # a heavy fragile object: the cap (half the limit) wins over the weight
    f = physics_target_force(mass_kg=2.0, friction=0.3, num_contacts=2, fragility_limit_N=3.0)
    assert f == pytest.approx(1.5)
    f = physics_target_force(mass_kg=2.0, friction=0.3, num_contacts=2, hand_force_limit_N=10.0)
    assert f == pytest.approx(10.0)


def test_the_fragility_cap_is_shared_by_the_fingers_the_thumb_balances():
    """A thumb across from four fingers carries their sum: each may press with a quarter of
    the cap, below the sensor floor (the caps win), and the thumb's load stays at the cap."""
    cup = load_object_spec("paper_cup")
    f = _five_finger_cup_force(cup, opposed_by=4)
    assert f == pytest.approx(0.5 * cup.fragility_limit_N / 4)
    assert 4 * f <= 0.5 * cup.fragility_limit_N + 1e-12
    # no fragility limit: nothing to share
    f = physics_target_force(mass_kg=2.0, friction=0.3, num_contacts=5, opposed_by=4)
    assert f == pytest.approx(3.0 * 2.0 * 9.80665 / (0.3 * 5))


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(mass_kg=-1.0, friction=0.5, num_contacts=2), "mass_kg"),
        (dict(mass_kg=float("nan"), friction=0.5, num_contacts=2), "mass_kg"),
        (dict(mass_kg=1.0, friction=0.0, num_contacts=2), "friction"),
        (dict(mass_kg=1.0, friction=0.5, num_contacts=0), "num_contacts"),
        (dict(mass_kg=1.0, friction=0.5, num_contacts=2, opposed_by=0), "opposed_by"),
        (
            dict(
                mass_kg=1.0,
                friction=0.5,
                num_contacts=2,
                config=TargetForceConfig(safety_factor=0.5),
            ),
            "safety_factor",
        ),
    ],
)
def test_bad_input_is_named(kw, match):
    with pytest.raises(ValueError, match=match):
        physics_target_force(**kw)
