"""``make_station``: the simulated station Diagram built from a ``Scenario``.

The diagram holds a discrete ``MultibodyPlant`` (SAP) and ``SceneGraph`` with the arm, wrist
adapter, hand, table and objects; the arm and the hand are driven by the plant's implicit PD
controllers (gains from the arm and hand specs); a ``SimHandServo`` gives the hand its on-board
force ceiling; a ``FingerForceSensor`` makes ``hand.force_measured``; RGB-D cameras render with
VTK. Exported ports (``<arm>``/``<hand>`` are the scenario's instance names, "arm"/"hand" by
default):

==============================  ====  ======================================================
port                            dir   contents
==============================  ====  ======================================================
``<arm>.position``              in    arm joint set-points (rad), clamped to the joint limits
``<arm>.position_measured``     out   arm joint positions (rad)
``<arm>.velocity_estimated``    out   arm joint velocities (rad/s)
``<arm>.torque_measured``       out   arm actuator torques (N·m)
``<hand>.position``             in    hand actuator set-points (rad), spec order
``<hand>.force_limit``          in    per-actuator force ceiling (N)
``<hand>.position_measured``    out   hand actuated-joint positions (rad)
``<hand>.force_measured``       out   per-finger force (N), spec finger order
``<camera>.rgb_image``          out   ImageRgba8U
``<camera>.depth_image``        out   ImageDepth32F (m)
``contact_results``             out   sim-only ground truth
``applied_spatial_force``       in    sim-only: external forces on bodies (disturbance tests;
                                      may stay unconnected)
``body_poses``                  out   sim-only ground truth
``query_object``                out   sim-only ground truth
``<object>.pose``               out   sim-only: RigidTransform X_WO per object
``object.pose``                 out   sim-only: X_WO of the scenario's target object
==============================  ====  ======================================================
"""

import numpy as np
from pydrake.geometry import (
    CollisionFilterDeclaration,
    MakeRenderEngineVtk,
    Meshcat,
    RenderEngineVtkParams,
    SceneGraph,
)
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import (
    AddModel,
    AddWeld,
    ModelDirective,
    ModelDirectives,
    ProcessModelDirectives,
)
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlant
from pydrake.multibody.tree import ModelInstanceIndex, PdControllerGains
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.lcm import ApplyLcmBusConfig
from pydrake.systems.primitives import (
    MatrixGain,
    Saturation,
    StateInterpolatorWithDiscreteDerivative,
)
from pydrake.systems.sensors import RgbdSensor, RgbdSensorDiscrete
from pydrake.visualization import ApplyVisualizationConfig

from omnidex_drake.arms import ArmSpec, load_arm_spec
from omnidex_drake.hands import HandSpec, load_hand_spec
from omnidex_drake.objects import load_object_spec
from omnidex_drake.paths import make_parser
from omnidex_drake.station.scenario import Scenario
from omnidex_drake.systems import BodyPoseSource, FingerForceSensor, SimHandServo

ADAPTER_MODEL = "package://omnidex/adapters/gen3_wrist_adapter.urdf"
TABLE_MODEL = "package://omnidex/scenes/table.sdf"


def scenario_directives(scenario: Scenario) -> ModelDirectives:
    """The Drake model directives that add and weld the scenario's models."""
    arm, hand = load_arm_spec(scenario.arm.model), load_hand_spec(scenario.hand.model)
    a, h = scenario.arm.name, scenario.hand.name
    d = [
        ModelDirective(add_model=AddModel(file=arm.model, name=a)),
        ModelDirective(
            add_weld=AddWeld(parent="world", child=f"{a}::{arm.base_link}", X_PC=scenario.arm.X_WR)
        ),
        ModelDirective(add_model=AddModel(file=ADAPTER_MODEL, name="adapter")),
        ModelDirective(
            add_weld=AddWeld(parent=f"{a}::{arm.end_effector_frame}", child="adapter::adapter")
        ),
        ModelDirective(add_model=AddModel(file=hand.model, name=h)),
        ModelDirective(
            add_weld=AddWeld(
                parent="adapter::adapter", child=f"{h}::{hand.base_link}", X_PC=hand.X_EH
            )
        ),
    ]
    if scenario.table.enabled:
        d += [
            ModelDirective(add_model=AddModel(file=TABLE_MODEL, name="table")),
            ModelDirective(
                add_weld=AddWeld(parent="world", child="table::__model__", X_PC=scenario.table.X_WT)
            ),
        ]
    for o in scenario.objects:
        spec = load_object_spec(o.model)
        d.append(
            ModelDirective(
                add_model=AddModel(
                    file=spec.model,
                    name=o.instance_name,
                    default_free_body_pose={spec.body: o.X_WO},
                )
            )
        )
    return ModelDirectives(directives=d)


def _actuator_names(plant: MultibodyPlant, instance: ModelInstanceIndex) -> list[str]:
    return [
        plant.get_joint_actuator(i).name()
        for i in plant.GetJointActuatorIndices()
        if plant.get_joint_actuator(i).model_instance() == instance
    ]


def _set_pd_gains(
    plant: MultibodyPlant, instance: ModelInstanceIndex, names: list[str], kp, kd
) -> None:
    """Sets implicit PD gains (pre-Finalize) and checks the model's actuator order."""
    model_names = _actuator_names(plant, instance)
    if model_names != list(names):
        raise ValueError(
            f"the actuators of model instance {plant.GetModelInstanceName(instance)!r} are "
            f"{model_names} in the model but {list(names)} in the spec; they must match in order"
        )
    for name, p, d in zip(names, kp, kd, strict=True):
        plant.GetJointActuatorByName(name, instance).set_controller_gains(
            PdControllerGains(p=p, d=d)
        )


def _position_selector(plant: MultibodyPlant, joints: list) -> np.ndarray:
    """Rows selecting the given joints' positions out of the full plant state."""
    S = np.zeros((len(joints), plant.num_multibody_states()))
    for row, joint in enumerate(joints):
        S[row, joint.position_start()] = 1.0
    return S


def _velocity_selector(plant: MultibodyPlant, joints: list) -> np.ndarray:
    S = np.zeros((len(joints), plant.num_multibody_states()))
    for row, joint in enumerate(joints):
        S[row, plant.num_positions() + joint.velocity_start()] = 1.0
    return S


def _set_default_positions(
    plant: MultibodyPlant,
    arm_instance: ModelInstanceIndex,
    arm_spec: ArmSpec,
    arm_q: list[float],
    hand_instance: ModelInstanceIndex,
    hand_spec: HandSpec,
    hand_q: np.ndarray,
) -> None:
    for name, q in zip(arm_spec.joints, arm_q, strict=True):
        plant.GetJointByName(name, arm_instance).set_default_positions([q])
    leaders = {}
    for actuator, q in zip(hand_spec.actuators, hand_q, strict=True):
        plant.GetJointByName(actuator.joint, hand_instance).set_default_positions([q])
        leaders[actuator.joint] = q
    for c in hand_spec.couplers:
        q_leader = leaders.get(c.leader)
        if q_leader is None:  # a leader that is itself unactuated: read its default
            q_leader = plant.GetJointByName(c.leader, hand_instance).default_positions()[0]
        plant.GetJointByName(c.follower, hand_instance).set_default_positions(
            [c.ratio * q_leader + c.offset]
        )


def _place_objects_at_grasp_center(
    plant: MultibodyPlant, scenario: Scenario, hand: ModelInstanceIndex, hand_spec: HandSpec
) -> None:
    """Puts each ``place_at_grasp_center`` object upright on the table under the grasp centre."""
    placed = [o for o in scenario.objects if o.place_at_grasp_center]
    if not placed:
        return
    context = plant.CreateDefaultContext()
    X_WH = plant.EvalBodyPoseInWorld(context, plant.GetBodyByName(hand_spec.base_link, hand))
    p_WG = X_WH.multiply(np.asarray(hand_spec.grasp_center_H, float))
    table_z = (
        scenario.table.X_WT.GetDeterministicValue().translation()[2]
        if scenario.table.enabled
        else 0.0
    )
    for o in placed:
        yaw = RollPitchYaw(o.X_WO.GetDeterministicValue().rotation()).yaw_angle()
        body = plant.GetBodyByName(
            load_object_spec(o.model).body, plant.GetModelInstanceByName(o.instance_name)
        )
        plant.SetDefaultFloatingBaseBodyPose(
            body, RigidTransform(RollPitchYaw(0.0, 0.0, yaw), [p_WG[0], p_WG[1], table_z])
        )


def hand_joint_limits(
    plant: MultibodyPlant, instance: ModelInstanceIndex, spec: HandSpec
) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper position limits of the hand's actuated joints, in spec order."""
    joints = [plant.GetJointByName(a.joint, instance) for a in spec.actuators]
    lower = np.array([j.position_lower_limits()[0] for j in joints])
    upper = np.array([j.position_upper_limits()[0] for j in joints])
    return lower, upper


def open_hand_position(spec: HandSpec, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """The fully open actuator positions: each finger actuator at its opening limit, each
    actuator that moves no finger (a wrist) at zero, or the limit nearest to it."""
    sign = np.array([a.closing_sign for a in spec.actuators])
    fingerless = np.array([not a.finger for a in spec.actuators])
    return np.where(fingerless, np.clip(0.0, lower, upper), np.where(sign > 0, lower, upper))


def closed_hand_position(spec: HandSpec, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """The fully closed actuator positions: each finger actuator at its closing limit; the
    actuators that move no finger as in ``open_hand_position``."""
    sign = np.array([a.closing_sign for a in spec.actuators])
    fingerless = np.array([not a.finger for a in spec.actuators])
    return np.where(fingerless, np.clip(0.0, lower, upper), np.where(sign > 0, upper, lower))


def add_scenario_models(
    *, plant: MultibodyPlant, scene_graph: SceneGraph, scenario: Scenario
) -> None:
    """Adds the scenario's models to ``plant`` (before Finalize) and excludes collisions among
    the robot's own geometries (arm, wrist adapter and hand), as the station does."""
    ProcessModelDirectives(scenario_directives(scenario), plant, make_parser(plant))
    robot = [
        plant.GetModelInstanceByName(n) for n in (scenario.arm.name, "adapter", scenario.hand.name)
    ]
    robot_bodies = [plant.get_body(b) for m in robot for b in plant.GetBodyIndices(m)]
    scene_graph.collision_filter_manager().Apply(
        CollisionFilterDeclaration().ExcludeWithin(plant.CollectRegisteredGeometries(robot_bodies))
    )


def set_scenario_defaults(*, plant: MultibodyPlant, scenario: Scenario) -> np.ndarray:
    """Sets the finalized ``plant``'s default arm and hand positions from the scenario and puts
    the ``place_at_grasp_center`` objects under the grasp centre; returns the hand's initial
    actuator positions (rad, spec order, clamped to the joint limits)."""
    arm_spec = load_arm_spec(scenario.arm.model)
    hand_spec = load_hand_spec(scenario.hand.model)
    arm = plant.GetModelInstanceByName(scenario.arm.name)
    hand = plant.GetModelInstanceByName(scenario.hand.name)
    lower, upper = hand_joint_limits(plant, hand, hand_spec)
    if scenario.hand.initial_position:
        hand_q0 = np.asarray(scenario.hand.initial_position, float)
    elif scenario.hand.configuration_name(hand_spec) == "open":
        hand_q0 = open_hand_position(hand_spec, lower, upper)
    else:
        hand_q0 = np.asarray(hand_spec.configurations[scenario.hand.configuration_name(hand_spec)])
    hand_q0 = np.clip(hand_q0, lower, upper)
    arm_q0 = scenario.arm.initial_position or arm_spec.configuration(
        scenario.arm.initial_configuration
    )
    _set_default_positions(plant, arm, arm_spec, arm_q0, hand, hand_spec, hand_q0)
    _place_objects_at_grasp_center(plant, scenario, hand, hand_spec)
    return hand_q0


def _add_cameras(builder: DiagramBuilder, scenario: Scenario, plant, scene_graph) -> None:
    for name, config in scenario.cameras.items():
        if not scene_graph.HasRenderer(config.renderer_name):
            scene_graph.AddRenderer(
                config.renderer_name, MakeRenderEngineVtk(RenderEngineVtkParams())
            )
        color, depth = config.MakeCameras()
        X_WB = config.X_PB.GetDeterministicValue()
        sensor = RgbdSensor(
            parent_id=scene_graph.world_frame_id(),
            X_PB=X_WB,
            color_camera=color,
            depth_camera=depth,
        )
        camera = builder.AddNamedSystem(
            f"rgbd_sensor_{name}",
            RgbdSensorDiscrete(sensor=sensor, period=1.0 / config.fps, render_label_image=False),
        )
        builder.Connect(scene_graph.get_query_output_port(), camera.query_object_input_port())
        if config.rgb:
            builder.ExportOutput(camera.color_image_output_port(), f"{name}.rgb_image")
        if config.depth:
            builder.ExportOutput(camera.depth_image_32F_output_port(), f"{name}.depth_image")


def make_station(
    scenario: Scenario, *, meshcat: Meshcat | None = None, hardware: bool = False
) -> Diagram:
    """Builds the simulated station Diagram of ``scenario`` (see the module docstring), or
    with ``hardware`` the station on the scenario's drivers (``hardware_station.py``: the
    same port names, without the sim-only ones; close it when done).

    Everything is validated before anything is built. With ``meshcat``, the scene is drawn
    there (illustration, proximity geometry and contact forces per
    ``scenario.visualization``; simulation only).

    Raises:
        ScenarioError: for an invalid scenario (or, with ``hardware``, missing drivers).
        HardwareError: with ``hardware``, a device that cannot be opened.
    """
    if hardware:
        from omnidex_drake.station.hardware_station import make_hardware_station

        return make_hardware_station(scenario)
    scenario.validate()
    arm_spec = load_arm_spec(scenario.arm.model)
    hand_spec = load_hand_spec(scenario.hand.model)

    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(scenario.plant_config, builder)
    add_scenario_models(plant=plant, scene_graph=scene_graph, scenario=scenario)
    arm = plant.GetModelInstanceByName(scenario.arm.name)
    hand = plant.GetModelInstanceByName(scenario.hand.name)
    adapter = plant.GetModelInstanceByName("adapter")

    # Pre-Finalize: implicit PD servos, gravity compensation.
    _set_pd_gains(plant, arm, arm_spec.joints, arm_spec.kp, arm_spec.kd)
    _set_pd_gains(
        plant,
        hand,
        hand_spec.actuator_names,
        [a.kp for a in hand_spec.actuators],
        [a.kd for a in hand_spec.actuators],
    )
    if scenario.gravity_compensation:
        for instance in (arm, adapter, hand):
            plant.set_gravity_enabled(instance, False)
    plant.Finalize()

    lower, upper = hand_joint_limits(plant, hand, hand_spec)
    hand_q0 = set_scenario_defaults(plant=plant, scenario=scenario)

    lcm_buses = ApplyLcmBusConfig(scenario.lcm_buses, builder)
    a, h = scenario.arm.name, scenario.hand.name
    dt = scenario.plant_config.time_step

    # Arm: clamp → (q, v) by discrete differentiation → the plant's implicit PD.
    arm_joints = [plant.GetJointByName(n, arm) for n in arm_spec.joints]
    arm_lower = np.array([j.position_lower_limits()[0] for j in arm_joints])
    arm_upper = np.array([j.position_upper_limits()[0] for j in arm_joints])
    clamp = builder.AddNamedSystem(f"{a}.clamp", Saturation(arm_lower, arm_upper))
    interpolator = builder.AddNamedSystem(
        f"{a}.interpolator",
        StateInterpolatorWithDiscreteDerivative(
            len(arm_joints), dt, suppress_initial_transient=True
        ),
    )
    builder.Connect(clamp.get_output_port(), interpolator.get_input_port())
    builder.Connect(interpolator.get_output_port(), plant.get_desired_state_input_port(arm))
    builder.ExportInput(clamp.get_input_port(), f"{a}.position")
    arm_q = builder.AddNamedSystem(
        f"{a}.position_selector", MatrixGain(_position_selector(plant, arm_joints))
    )
    arm_v = builder.AddNamedSystem(
        f"{a}.velocity_selector", MatrixGain(_velocity_selector(plant, arm_joints))
    )
    for selector in (arm_q, arm_v):
        builder.Connect(plant.get_state_output_port(), selector.get_input_port())
    builder.ExportOutput(arm_q.get_output_port(), f"{a}.position_measured")
    builder.ExportOutput(arm_v.get_output_port(), f"{a}.velocity_estimated")
    builder.ExportOutput(plant.get_net_actuation_output_port(arm), f"{a}.torque_measured")

    # Hand: servo with force ceiling → the plant's implicit PD; force sensor from contacts.
    hand_joints = [plant.GetJointByName(act.joint, hand) for act in hand_spec.actuators]
    hand_q = builder.AddNamedSystem(
        f"{h}.position_selector", MatrixGain(_position_selector(plant, hand_joints))
    )
    builder.Connect(plant.get_state_output_port(), hand_q.get_input_port())
    sensor = builder.AddNamedSystem(
        f"{h}.force_sensor", FingerForceSensor(plant=plant, hand=hand, spec=hand_spec)
    )
    builder.Connect(
        plant.get_contact_results_output_port(), sensor.get_contact_results_input_port()
    )
    servo = builder.AddNamedSystem(
        f"{h}.servo",
        SimHandServo(
            lower=lower,
            upper=upper,
            closing_sign=np.array([act.closing_sign for act in hand_spec.actuators]),
            actuator_finger=hand_spec.actuator_finger_indices(),
            num_fingers=len(hand_spec.fingers),
            update_period=max(dt, scenario.hand.servo_period),
            initial_position=hand_q0,
        ),
    )
    builder.Connect(hand_q.get_output_port(), servo.GetInputPort("position_measured"))
    builder.Connect(sensor.GetOutputPort("force_measured"), servo.GetInputPort("force_measured"))
    builder.Connect(servo.GetOutputPort("desired_state"), plant.get_desired_state_input_port(hand))
    builder.ExportInput(servo.GetInputPort("position"), f"{h}.position")
    builder.ExportInput(servo.GetInputPort("force_limit"), f"{h}.force_limit")
    builder.ExportOutput(hand_q.get_output_port(), f"{h}.position_measured")
    builder.ExportOutput(sensor.GetOutputPort("force_measured"), f"{h}.force_measured")

    _add_cameras(builder, scenario, plant, scene_graph)

    # Sim-only ground truth.
    builder.ExportOutput(plant.get_contact_results_output_port(), "contact_results")
    builder.ExportInput(plant.get_applied_spatial_force_input_port(), "applied_spatial_force")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")
    for o in scenario.objects:
        body = plant.GetBodyByName(
            load_object_spec(o.model).body, plant.GetModelInstanceByName(o.instance_name)
        )
        pose = builder.AddNamedSystem(
            f"{o.instance_name}.pose_source", BodyPoseSource(body_index=body.index())
        )
        builder.Connect(plant.get_body_poses_output_port(), pose.get_input_port())
        builder.ExportOutput(pose.get_output_port(), f"{o.instance_name}.pose")
        if o.instance_name == scenario.target_instance:
            builder.ExportOutput(pose.get_output_port(), "object.pose")

    if meshcat is not None:
        ApplyVisualizationConfig(
            scenario.visualization, builder, lcm_buses, plant, scene_graph, meshcat=meshcat
        )

    diagram = builder.Build()
    diagram.set_name("station")
    return diagram


def station_plant(station: Diagram) -> MultibodyPlant:
    """The MultibodyPlant inside a station built by ``make_station``."""
    return station.GetSubsystemByName("plant")
