"""``station_grasp``: the grasp the station's own configuration makes, as a ``RobotGrasp``.

The hand base H where the scenario's initial arm configuration (by default ``side_grasp``)
puts it, around the target object as the scenario places it (``place_at_grasp_center``:
upright under the hand's grasp centre); q_pre = the scenario's initial hand posture; q_squeeze
= the closed hand (a wrist stays). A fixed, robot-native baseline grasp with no retargeting
behind it: for execution tests, benchmarks and the execution diagram's picture.
"""

import numpy as np

from omnidex_drake.hands import load_hand_spec
from omnidex_drake.objects import load_object_spec
from omnidex_drake.planning import PlanningPlant
from omnidex_drake.retarget.robot_grasp import PoseDiagnostics, RobotGrasp
from omnidex_drake.station import Scenario, closed_hand_position, hand_joint_limits
from omnidex_drake.station.scenario import HandConfig, ObjectConfig


def demo_scenario(hand: str = "inspire", obj: str = "can") -> Scenario:
    """The default scenario with ``hand`` and ``obj`` placed at the grasp centre."""
    return Scenario(
        hand=HandConfig(model=hand), objects=[ObjectConfig(model=obj, place_at_grasp_center=True)]
    )


def station_grasp(scenario: Scenario) -> RobotGrasp:
    """The grasp of the scenario's target object in its initial configuration (module
    docstring)."""
    pp = PlanningPlant(scenario=scenario)
    spec = load_hand_spec(scenario.hand.model)
    if not scenario.objects:
        raise ValueError("the scenario has no object to grasp")
    obj = next(o for o in scenario.objects if o.instance_name == scenario.target_instance)
    ctx = pp.plant.CreateDefaultContext()
    X_WH = pp.plant.EvalBodyPoseInWorld(ctx, pp.hand_frame.body())
    body = pp.plant.GetBodyByName(
        load_object_spec(obj.model).body, pp.plant.GetModelInstanceByName(obj.instance_name)
    )
    X_WO = pp.plant.EvalBodyPoseInWorld(ctx, body)
    lo, hi = hand_joint_limits(pp.plant, pp.hand, spec)
    names = pp.hand_joint_names
    u_pre = pp.default_hand_q[[names.index(a.joint) for a in spec.actuators]]
    fingerless = np.array([not a.finger for a in spec.actuators])
    u_sq = np.where(fingerless, u_pre, closed_hand_position(spec, lo, hi))

    def full(u):
        return spec.joint_positions(u, names).tolist()

    d = PoseDiagnostics(
        solver="none",
        status="station demo configuration",
        success=True,
        solve_time_ms=0.0,
        fingertip_error_mm={},
        min_distance_mm=0.0,
    )
    return RobotGrasp(
        hand=spec.name,
        object=load_object_spec(obj.model).name,
        joint_names=names,
        actuator_names=spec.actuator_names,
        X_OH=X_WO.inverse().multiply(X_WH).GetAsMatrix4().tolist(),
        q_pre=full(u_pre),
        q_grasp=full(u_pre),
        q_squeeze=full(u_sq),
        actuators_pre=u_pre.tolist(),
        actuators_grasp=u_pre.tolist(),
        actuators_squeeze=u_sq.tolist(),
        contact_points={},
        contact_normals={},
        diagnostics={"grasp": d},
    )
