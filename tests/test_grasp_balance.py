"""grasp_balance: how far equal fingertip forces of a robot grasp are from cancelling."""

import numpy as np
import pytest

from omnidex_drake.retarget import GraspBalance, grasp_balance
from tests.grasp_fixtures import fingertip_grasp


def _grasp(normals: dict[str, list[float]], gaps_mm: dict[str, float] | None = None):
    return fingertip_grasp(normals=normals, gaps_mm=gaps_mm)


def test_a_pinch_across_the_object_is_balanced():
    b = grasp_balance(grasp=_grasp({"thumb": [1.0, 0.0, 0.0], "index": [-1.0, 0.0, 0.0]}))
    assert isinstance(b, GraspBalance)
    assert b.net_normal == pytest.approx(0.0, abs=1e-12)
    assert b.thumb_opposition == pytest.approx(-1.0)
    assert b.touching == ["thumb", "index"]


def test_four_fingers_against_one_thumb_push_with_three_fingers_force():
    normals = {"thumb": [1.0, 0.0, 0.0]} | {f: [-1.0, 0.0, 0.0] for f in ("i", "m", "r", "p")}
    b = grasp_balance(grasp=_grasp(normals))
    assert b.net_normal == pytest.approx(3.0)
    # the object is pushed toward the thumb (+x), the inward normals summing to (+3, 0, 0)
    assert b.net_normal_O == pytest.approx([3.0, 0.0, 0.0])
    assert b.thumb_opposition == pytest.approx(-1.0)


def test_a_thumb_at_right_angles_and_fingers_off_the_surface():
    normals = {"thumb": [0.0, 1.0, 0.0], "index": [-1.0, 0.0, 0.0], "middle": [1.0, 0.0, 0.0]}
    b = grasp_balance(grasp=_grasp(normals, {"thumb": 4.0, "index": 6.0, "middle": 40.0}))
    assert b.touching == ["thumb", "index"]  # the middle fingertip is 4 cm away
    assert b.thumb_opposition == pytest.approx(0.0, abs=1e-12)
    assert b.net_normal == pytest.approx(np.sqrt(2.0))
    # without the thumb touching there is no opposition to speak of
    assert (
        grasp_balance(grasp=_grasp(normals, {"thumb": 40.0, "index": 6.0})).thumb_opposition is None
    )


def test_bad_grasps_are_refused_by_name():
    with pytest.raises(ValueError, match="contact normal of index"):
        grasp_balance(grasp=_grasp({"thumb": [1.0, 0, 0], "index": [float("nan"), 0, 0]}))
    g = _grasp({"thumb": [1.0, 0, 0]})
    g.diagnostics = {}
    with pytest.raises(ValueError, match="no grasp diagnostics"):
        grasp_balance(grasp=g)
    with pytest.raises(ValueError, match="touch_distance_m"):
        grasp_balance(grasp=_grasp({"thumb": [1.0, 0, 0]}), touch_distance_m=0.0)


def test_the_offline_inspire_grasp_of_the_can_is_far_from_balance():
    """Measured 2026-12-20: the retargeted offline grasp of the can (which the Inspire lifts,
    its palm taking the fingers' push) has its five inward normals summing to 2.7 finger
    forces, the thumb 49° off straight against the others."""
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    grasp = offline_robot_grasp(hand="inspire", object_name="can", squeeze_offset=0.02).grasp
    b = grasp_balance(grasp=grasp)
    assert len(b.touching) == 5
    assert 2.0 < b.net_normal < 3.5
    assert -0.9 < b.thumb_opposition < -0.4


def test_the_job_passes_over_grasps_whose_thumb_does_not_oppose_the_fingers():
    from omnidex_drake.evaluation.pipeline import JobConfig, no_thumb_opposition

    c = JobConfig()
    check = dict(max_cosine=c.max_thumb_opposition, min_touching=c.min_touching_fingers)
    pinch = _grasp({"thumb": [1.0, 0.0, 0.0], "index": [-1.0, 0.0, 0.0]})
    assert no_thumb_opposition(pinch, **check) == ""
    # thumb and index on the same face: both push the object the same way
    same_side = _grasp({"thumb": [1.0, 0.0, 0.0], "index": [0.9, 0.1, 0.0]})
    assert "the thumb does not oppose the fingers (cosine +0.99" in no_thumb_opposition(
        same_side, **check
    )
    # a thumb on a face at right angles to the fingers' (a box's edge) opposes nothing
    right_angle = _grasp({"thumb": [0.0, 1.0, 0.0], "index": [-1.0, 0.0, 0.0]})
    assert "cosine +0.00" in no_thumb_opposition(right_angle, **check)
    # a little past the right angle is an opposition, however weak
    slanted = _grasp({"thumb": [0.2, 1.0, 0.0], "index": [-1.0, 0.0, 0.0]})
    assert no_thumb_opposition(slanted, **check) == ""
    # one fingertip on the surface (the others 2-4 cm off) squeezes nothing
    one = _grasp(
        {"thumb": [1.0, 0.0, 0.0], "index": [-1.0, 0.0, 0.0], "middle": [-1.0, 0.0, 0.0]},
        {"thumb": 5.0, "index": 25.0, "middle": 40.0},
    )
    assert no_thumb_opposition(one, **check) == (
        "1 fingertip(s) on the surface at the grasp pose (fewer than 2)"
    )
    # a grasp without a touching thumb (fingers against the palm) is not judged here
    palm = _grasp(
        {"thumb": [1.0, 0.0, 0.0], "index": [-1.0, 0.0, 0.0], "middle": [-1.0, 0.0, 0.0]},
        {"thumb": 30.0, "index": 5.0, "middle": 5.0},
    )
    assert no_thumb_opposition(palm, **check) == ""
