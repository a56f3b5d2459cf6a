"""Human grasps of every catalogue object, retargeted to every hand: the result never
penetrates the object by more than 0.5 mm, and limits and couplers hold; their pre-grasps open
every fingertip 4.5 cm from the surface and their squeezes keep to their bounds."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from omnidex_drake.hands import available_hands
from omnidex_drake.human import FingerAngles, HumanHand, keypoints_from_angles
from omnidex_drake.objects import available_objects
from omnidex_drake.retarget import GraspRetargeter
from tests.test_retarget import _check_limits_and_couplers


def human_side_grasp(rt: GraspRetargeter) -> HumanHand:
    """A right hand beside the object, palm toward it (+x_O) at mid-height, fingers curled."""
    top = rt.surface_point(np.array([0.0, 0.0, 0.5]))[1][2]
    height = 0.5 * top
    near = rt.surface_point(np.array([-0.3, 0.0, height]))[1][0]  # the object's -x side
    local = keypoints_from_angles(
        {f: FingerAngles(flexion=(0.7, 0.9, 0.5)) for f in ("index", "middle", "ring", "pinky")}
        | {"thumb": FingerAngles(flexion=(0.3, 0.4, 0.3))}
    )
    R_OM = RotationMatrix(np.column_stack([[0, -1.0, 0], [0, 0, -1.0], [1.0, 0, 0]]))
    # the palm (about 6 cm along the fingers from the wrist, 2 cm palmar) 1.5 cm off the surface
    p_OM = np.array([near - 0.035, 0.06, height])
    X_OL = RigidTransform(R_OM, p_OM).multiply(local.X_FM.inverse())
    return local.transformed(X_OL, frame="object")


@pytest.mark.slow
@pytest.mark.parametrize("hand", available_hands())
def test_object_set_grasps_do_not_penetrate(hand):
    failures = []
    for name in available_objects():
        rt = GraspRetargeter(hand=hand, object_name=name, table=True)
        result = rt.retarget(human_side_grasp(rt))
        _check_limits_and_couplers(rt, result)
        if result.success:
            assert result.min_distance_m >= -0.5e-3, (name, result.min_distance_m)
        else:
            failures.append((name, result.status))
    assert len(failures) <= 1, failures  # failures are reported, never a penetrating success


@pytest.mark.slow
@pytest.mark.parametrize("hand", available_hands())
def test_object_set_pre_grasps_open_every_fingertip_4_5_cm(hand):
    """The pre-grasp criterion on every catalogue object; the squeeze keeps its bounds."""
    from omnidex_drake.retarget import grasp_poses

    short = []
    for name in available_objects():
        rt = GraspRetargeter(hand=hand, object_name=name, table=True)
        result = rt.retarget(human_side_grasp(rt))
        if not result.success:
            continue  # reported by the test above
        G = grasp_poses(rt, result, object_name=name)
        pre, squeeze = G.diagnostics["pre"], G.diagnostics["squeeze"]
        assert pre.success and pre.min_distance_mm >= -0.5, (name, pre.status)
        assert squeeze.success and squeeze.min_distance_mm >= -10.5, (name, squeeze.status)
        if min(pre.fingertip_surface_distance_mm.values()) < 45.0:
            short.append((name, pre.fingertip_surface_distance_mm))
        assert pre.wrist_backoff_mm <= 100.0 + 1e-6
        for key in ("q_pre", "q_squeeze"):
            _check_limits_and_couplers(rt, joint_names=G.joint_names, q=getattr(G, key))
    assert not short, short
