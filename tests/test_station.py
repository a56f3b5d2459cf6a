"""Smoke tests of the simulated station: it builds and steps for every hand on both arms,
objects rest, the camera's depth is right, and the hand closes on the default object."""

import numpy as np
import pytest
from pydrake.common.schema import Transform
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator

from omnidex_drake.arms import available_arms
from omnidex_drake.hands import available_hands, load_hand_spec
from omnidex_drake.station import (
    ObjectConfig,
    Scenario,
    load_scenario,
    look_at,
    make_station,
    station_plant,
)
from omnidex_drake.station.scenario import d455_camera_config


def _fix_inputs(station, context, scenario):
    plant = station_plant(station)
    pc = plant.GetMyContextFromRoot(context)
    arm = plant.GetModelInstanceByName(scenario.arm.name)
    hand = plant.GetModelInstanceByName(scenario.hand.name)
    spec = load_hand_spec(scenario.hand.model)
    q_arm = plant.GetPositions(pc, arm)
    q_hand = [plant.GetJointByName(a.joint, hand).get_angle(pc) for a in spec.actuators]
    station.GetInputPort(f"{scenario.arm.name}.position").FixValue(context, q_arm)
    station.GetInputPort(f"{scenario.hand.name}.position").FixValue(context, q_hand)
    station.GetInputPort(f"{scenario.hand.name}.force_limit").FixValue(
        context, [a.default_force_limit for a in spec.actuators]
    )
    return q_arm, np.array(q_hand)


@pytest.mark.parametrize("arm", available_arms())
@pytest.mark.parametrize("hand", available_hands())
def test_station_builds_and_simulates_for_every_hand_and_arm(arm, hand):
    s = load_scenario(
        data=f"{{arm: {{model: {arm}, initial_configuration: home}}, hand: {{model: {hand}}}, "
        "cameras: {}}"
    )
    station = make_station(s)
    spec = load_hand_spec(hand)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    q_arm, q_hand = _fix_inputs(station, context, s)
    simulator.AdvanceTo(0.05)
    n_act, n_fingers = len(spec.actuators), len(spec.fingers)
    out = {
        n: station.GetOutputPort(n).Eval(context)
        for n in (
            "arm.position_measured",
            "arm.velocity_estimated",
            "arm.torque_measured",
            "hand.position_measured",
            "hand.force_measured",
        )
    }
    assert out["arm.position_measured"].shape == (len(q_arm),)
    assert out["arm.torque_measured"].shape == (len(q_arm),)
    assert out["hand.position_measured"].shape == (n_act,)
    assert out["hand.force_measured"].shape == (n_fingers,)
    # the servos hold the commanded pose
    np.testing.assert_allclose(out["arm.position_measured"], q_arm, atol=2e-3)
    np.testing.assert_allclose(out["hand.position_measured"], q_hand, atol=2e-2)
    assert isinstance(station.GetOutputPort("object.pose").Eval(context), RigidTransform)


def test_an_object_resting_on_the_table_drifts_less_than_1mm_in_1s():
    s = Scenario()
    s.cameras = {}
    s.objects = [ObjectConfig(model="can", X_WO=Transform(translation=[0.6, 0.3, 0.0]))]
    station = make_station(s)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    _fix_inputs(station, context, s)
    X0 = RigidTransform(station.GetOutputPort("object.pose").Eval(context))
    simulator.AdvanceTo(1.0)
    X1 = station.GetOutputPort("object.pose").Eval(context)
    assert np.linalg.norm(X1.translation() - X0.translation()) < 1e-3


def test_camera_depth_at_the_object_centre_matches_the_true_distance():
    s = Scenario()
    p_WO = np.array([0.6, 0.3, 0.0])
    s.objects = [ObjectConfig(model="cracker_box", X_WO=Transform(translation=p_WO))]
    camera = d455_camera_config(X_WB=look_at(p_WC=[0.6, 0.3, 0.9], p_WT=[0.6, 0.3, 0.0]))
    s.cameras = {"camera": camera}
    station = make_station(s)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    _fix_inputs(station, context, s)
    simulator.AdvanceTo(0.002)  # the camera samples at t = 0 (30 Hz zero-order hold)
    depth = station.GetOutputPort("camera.depth_image").Eval(context)
    # project the top centre of the box into the image with the D455 intrinsics
    plant = station_plant(station)
    pc = plant.GetMyContextFromRoot(context)
    query = plant.get_geometry_query_input_port().Eval(pc)
    top_z = 0.5  # search down the object's axis for its top surface with a signed-distance probe
    for z in np.arange(0.5, 0.0, -0.0005):
        if any(d.distance < 0 for d in query.ComputeSignedDistanceToPoint([0.6, 0.3, z], 0.0)):
            top_z = z
            break
    X_WC = camera.X_PB.GetDeterministicValue()
    p_CQ = X_WC.inverse().multiply([0.6, 0.3, top_z])
    u = 384.9 * p_CQ[0] / p_CQ[2] + 320.2
    v = 384.9 * p_CQ[1] / p_CQ[2] + 242.3
    measured = depth.data[int(round(v)), int(round(u)), 0]
    assert measured == pytest.approx(p_CQ[2], abs=5e-3)
    assert 0.6 < measured < 0.75  # the box top, not the table (0.9 m) nor the clip range


@pytest.mark.slow
def test_the_default_hand_closes_on_the_default_object():
    from omnidex_drake.evaluation import run_hand_closing

    s = Scenario()
    s.cameras = {}
    summary = run_hand_closing(scenario=s, duration=2.2, close_start=0.1, close_time=1.5)
    # open-loop to the closed posture: every finger reaches its 10 N ceiling and holds it
    # there; the can settles against the thumb and at least two fingers (with the ceilings
    # held, the index ends off the can, which the others press 2.3 cm aside)
    contact = set(summary.fingers_in_contact)
    assert "thumb" in contact and len(contact - {"thumb"}) >= 2, contact
    assert all(8.0 < v < 40.0 for v in summary.max_finger_force_N.values())
    assert -3e-3 < summary.object_final_xyz_m[2] < 0.03  # squeezed, not thrown or sunk
    assert summary.object_displacement_m < 0.06  # still in the hand
    assert summary.max_coupler_error_rad < 1e-3


def test_the_clutter_scene_settles():
    from pathlib import Path

    s = load_scenario(filename=Path(__file__).parents[1] / "diagrams/scenarios/clutter.yaml")
    s.cameras = {}
    station = make_station(s)
    simulator = Simulator(station)
    context = simulator.get_mutable_context()
    _fix_inputs(station, context, s)
    names = [o.instance_name for o in s.objects]
    X0 = {n: RigidTransform(station.GetOutputPort(f"{n}.pose").Eval(context)) for n in names}
    simulator.AdvanceTo(0.3)
    for n in names:
        X1 = station.GetOutputPort(f"{n}.pose").Eval(context)
        assert np.linalg.norm(X1.translation() - X0[n].translation()) < 3e-3, n


@pytest.mark.parametrize("arm", available_arms())
@pytest.mark.parametrize("hand", available_hands())
def test_the_default_scene_puts_the_can_just_clear_of_the_open_hand(arm, hand):
    s = load_scenario(data=f"{{arm: {{model: {arm}}}, hand: {{model: {hand}}}, cameras: {{}}}}")
    station = make_station(s)
    context = station.CreateDefaultContext()
    query = station.GetOutputPort("query_object").Eval(context)
    inspector = query.inspector()
    can_hand, robot_table = np.inf, np.inf
    for p in query.ComputeSignedDistancePairwiseClosestPoints(0.05):
        a, b = sorted(inspector.GetName(g).split("::")[0] for g in (p.id_A, p.id_B))
        if (a, b) == ("can", "hand"):
            can_hand = min(can_hand, p.distance)
        if b == "table" and a in ("arm", "adapter", "hand"):
            robot_table = min(robot_table, p.distance)
    assert 1e-3 < can_hand < 0.02, f"can to {hand}: {can_hand:.4f} m"
    assert robot_table > 3e-3, f"{arm} + {hand} to the table: {robot_table:.4f} m"
