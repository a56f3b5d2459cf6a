"""One force-aware grasp execution in simulation: a ``RobotGrasp`` in, a ``GraspOutcome`` out.

``run_grasp`` checks the grasp against the scenario (hand, joint names, finite values), puts
the object where the scenario says, starts the arm at ``start_configuration`` with the hand at
the grasp's q_pre, plans the arm motion (``planning.plan_grasp_motion``: approach to the
pre-grasp 10 cm back along the palm normal, straight advance, 10 cm lift) for the hand pose
X_WH = X_WO · X_OH — when the grasp's pre-grasp wrist pose X_OH_pre is backed off from X_OH,
the hand shapes from q_pre to q_grasp over that last stretch of the advance, checked at every
waypoint, and the closing continues from q_grasp — and builds the execution diagram::

                 ┌─────────────────┐ arm.position  ┌──────────┐
          ┌─────►│ GraspSequencer  ├──────────────►│          │
          │      └──┬──────────────┘               │          │
          │   phase │     ▲ locked, progress       │ station  │
          │         ▼     │                        │ (sim or  │
          │      ┌────────┴──────────────┐ hand.   │ hardware)│
          │      │ ForceAwareHand-       ├────────►│          │
          │      │ Controller            │position │          │
          │      └───────────────────────┘         └────┬─────┘
          └── arm.position_measured, hand.position_measured, hand.force_measured

then simulates until the sequencer ends (DONE or a failure) and judges the result
(``outcome.py``). Problems with the input (a grasp for another hand, NaNs, unknown joints) raise
``GraspInputError`` before anything is built; an infeasible plan returns a failed outcome
without any motion. With ``out_dir`` it writes ``outcome.json``, ``forces.png`` (per-finger
force with the F_target lines), ``joints.png``, the diagram picture and, with a Meshcat,
``recording.html``.
"""

import copy
import dataclasses as dc
import time
from pathlib import Path

import numpy as np
from pydrake.common.schema import Transform
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.math import SpatialForce
from pydrake.multibody.plant import ExternallyAppliedSpatialForce
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput, VectorLogSink
from rich.progress import Progress

from omnidex_drake.arms import load_arm_spec
from omnidex_drake.evaluation.contact_parts import hand_contacts_by_part
from omnidex_drake.evaluation.outcome import SLIP_LIMIT_M, DisturbanceResult, GraspOutcome
from omnidex_drake.generation import TargetForceConfig, physics_target_force
from omnidex_drake.hands import load_hand_spec
from omnidex_drake.objects import ObjectSpec, load_object_spec
from omnidex_drake.perception.object_pose import pose_error
from omnidex_drake.perception.transfer import as_rigid_transform
from omnidex_drake.planning import PlanningConfig, PlanningError, PlanningPlant, plan_grasp_motion
from omnidex_drake.retarget.robot_grasp import RobotGrasp
from omnidex_drake.station import Scenario, hand_joint_limits, make_station, station_plant
from omnidex_drake.station.diagram_picture import write_diagram_picture
from omnidex_drake.systems import (
    ForceAwareHandController,
    GraspSequencer,
    Phase,
    SequencerConfig,
)


class GraspInputError(ValueError):
    """A grasp that cannot be executed in this scenario; the message names the problem."""


@dc.dataclass(kw_only=True)
class GraspRunConfig:
    """Settings of one grasp execution."""

    # Arm configuration the execution starts from (a named configuration of the arm spec).
    start_configuration: str = "home"
    # Force-aware closing (True) or open-loop position control to q_squeeze (False: the
    # paper's "without force" ablation, Table III).
    force_feedback: bool = True
    # What a finger holds once its force reaches F_target: its current "command" or its
    # "measured" position (systems/force_aware_controller.py explains the difference).
    hold_at: str = "command"
    # How long a finger's force must stay at or above F_target before it locks (s).
    lock_dwell: float = 0.02
    # A locked finger whose force falls below this share of F_target closes on until it is
    # back at F_target, never past q_squeeze (0: a locked finger never moves again, the
    # literal paper Eq. 3). The grip's forces fall off after the locks as the object settles
    # in the hand; 0.5 kept the six-task results and added successes (2026-12-21,
    # diagrams/eval_history.md).
    regrip_fraction: float = 0.5
    # Close through the grasp pose q_grasp (all fingers touch together) rather than straight
    # from q_pre to q_squeeze.
    through_grasp: bool = True
    # Time the fingers take from q_pre to q_squeeze (s).
    close_time: float = 1.2
    # Rate of the sequencer and the hand controller (s).
    control_period: float = 0.005
    # Per-finger target force (N), overriding the physics default; empty = the default.
    target_force_N: dict[str, float] = dc.field(default_factory=dict)
    # The physics default of the target force.
    target_force: TargetForceConfig = dc.field(default_factory=TargetForceConfig)
    # Per-finger force ceiling (N) of the hand's own servo (the station's hand.force_limit;
    # Inspire FORCE_SET, Leap Goal Current), overriding the spec's default_force_limit; it
    # also caps F_target. Empty = the spec's defaults.
    force_limit_N: dict[str, float] = dc.field(default_factory=dict)
    # Arm planning (pre-grasp distance, lift height, tolerances).
    planning: PlanningConfig = dc.field(default_factory=PlanningConfig)
    # Phase timing and thresholds.
    sequencer: SequencerConfig = dc.field(default_factory=SequencerConfig)
    # After a successful hold, push the object along ±x, ±y, ±z (world) in turn.
    disturbance: bool = False
    # Disturbance force per kilogram of object (N/kg) and how long each push lasts (s)
    # (BODex: 10·m N; reference/pipeline_and_evaluation.md).
    disturbance_force_per_kg: float = 10.0
    disturbance_duration: float = 1.0
    # Keep the scenario's cameras rendering during the execution (nothing reads them; they
    # cost 0.15-0.2 s per RGB-D frame on a 2-core CPU).
    cameras: bool = False
    # The arm stops this far (m) short of the grasp pose, back along the palm normal, so that
    # the open hand does not brush the object while the arm tracks the advance; the fingers
    # close the gap (the squeeze pose lies 1 cm beyond the grasp).
    standoff: float = 0.0
    # For a symmetric object (ObjectSpec.symmetry), how many rotations of the grasp about the
    # object's axis may be planned, the most natural reach first, until one is feasible.
    symmetry_candidates: int = 12
    # Simulated time after a failure, to show the clean stop (s).
    failure_tail: float = 0.5


def check_grasp(grasp: RobotGrasp, scenario: Scenario) -> None:
    """Raises ``GraspInputError`` when ``grasp`` does not fit the scenario's hand (another
    hand, unknown joints, non-finite values, a malformed X_OH) or the scenario has no object."""
    spec = load_hand_spec(scenario.hand.model)
    if grasp.hand != spec.name:
        raise GraspInputError(
            f"the grasp is for the {grasp.hand!r} hand but the scenario's hand is {spec.name!r}"
        )
    if list(grasp.actuator_names) != spec.actuator_names:
        raise GraspInputError(
            f"the grasp's actuators {grasp.actuator_names} are not the {spec.name} hand's "
            f"{spec.actuator_names}"
        )
    for field in ("q_pre", "q_grasp", "q_squeeze"):
        if len(getattr(grasp, field)) != len(grasp.joint_names):
            raise GraspInputError(
                f"{field} has {len(getattr(grasp, field))} entries for "
                f"{len(grasp.joint_names)} joint names"
            )
    numbers = {
        "X_OH": grasp.X_OH,
        **{f: getattr(grasp, f) for f in ("q_pre", "q_grasp", "q_squeeze")},
        **{f: getattr(grasp, f) for f in ("actuators_pre", "actuators_grasp", "actuators_squeeze")},
    }
    for field, value in numbers.items():
        a = np.asarray(value, float)
        if not np.all(np.isfinite(a)):
            raise GraspInputError(f"the grasp's {field} contains NaN or infinity")
    X = np.asarray(grasp.X_OH, float)
    if X.shape != (4, 4) or not np.allclose(X[:3, :3] @ X[:3, :3].T, np.eye(3), atol=1e-6):
        raise GraspInputError("the grasp's X_OH is not a 4×4 rigid transform")
    if not scenario.objects:
        raise GraspInputError("the scenario has no object to grasp")


def episode_scenario(
    *,
    scenario: Scenario,
    grasp: RobotGrasp,
    start_configuration: str,
    keep_cameras: bool = False,
) -> tuple[Scenario, RigidTransform]:
    """The scenario of the execution: objects fixed where ``scenario`` puts them (resolving
    ``place_at_grasp_center``), the arm at ``start_configuration``, the hand at q_pre; and X_WO
    of the target object."""
    placed = PlanningPlant(scenario=scenario)
    plant, ctx = placed.plant, placed.plant.CreateDefaultContext()
    s = copy.deepcopy(scenario)
    target = None
    for o in s.objects:
        body = plant.GetBodyByName(
            load_object_spec(o.model).body, plant.GetModelInstanceByName(o.instance_name)
        )
        X_WO = plant.EvalBodyPoseInWorld(ctx, body)
        o.X_WO, o.place_at_grasp_center = Transform(X_WO), False
        if o.instance_name == scenario.target_instance:
            target = X_WO
    s.arm.initial_position, s.arm.initial_configuration = [], start_configuration
    s.hand.initial_position = [float(v) for v in grasp.actuators_pre]
    if not keep_cameras:  # the execution reads no image; rendering would dominate its time
        s.drivers = {k: v for k, v in s.drivers.items() if k not in s.cameras}
        s.cameras = {}
    s.validate()
    return s, target


def target_forces(
    *, grasp: RobotGrasp, config: GraspRunConfig, object_spec: ObjectSpec | None = None
) -> dict[str, float]:
    """F_target per finger: the config's override, else the physics default for the object
    (``object_spec``; default: the catalogue entry the grasp names)."""
    spec = load_hand_spec(grasp.hand)
    fingers = spec.finger_names
    unknown = set(config.target_force_N) - set(fingers)
    if unknown:
        raise GraspInputError(
            f"target_force_N names unknown fingers {sorted(unknown)}; "
            f"the {spec.name} hand's fingers are {fingers}"
        )
    obj = object_spec or load_object_spec(grasp.object)
    ceiling = finger_force_limits(spec=spec, config=config)
    forces = {}
    for f in fingers:
        if f in config.target_force_N:
            forces[f] = float(config.target_force_N[f])
        else:
            forces[f] = physics_target_force(
                mass_kg=obj.mass_kg,
                friction=obj.friction,
                num_contacts=len(fingers),
                fragility_limit_N=obj.fragility_limit_N,
                hand_force_limit_N=float(ceiling[f]),
                # the thumb opposes the other fingers and carries their sum
                opposed_by=max(1, len(fingers) - 1),
                config=config.target_force,
            )
        if not (np.isfinite(forces[f]) and forces[f] > 0):
            raise GraspInputError(f"target force of {f} must be positive, got {forces[f]}")
    return forces


def finger_force_limits(*, spec, config: GraspRunConfig) -> dict[str, float]:
    """The force ceiling (N) per finger: the config's override, else the smallest
    ``default_force_limit`` of the finger's actuators."""
    unknown = set(config.force_limit_N) - set(spec.finger_names)
    if unknown:
        raise GraspInputError(
            f"force_limit_N names unknown fingers {sorted(unknown)}; "
            f"the {spec.name} hand's fingers are {spec.finger_names}"
        )
    limits = {}
    for f in spec.finger_names:
        if f in config.force_limit_N:
            limits[f] = float(config.force_limit_N[f])
            if not (np.isfinite(limits[f]) and limits[f] > 0):
                raise GraspInputError(f"force limit of {f} must be positive, got {limits[f]}")
        else:
            limits[f] = min(
                (a.default_force_limit for a in spec.actuators if a.finger == f), default=np.inf
            )
    return limits


def _contacts(station, station_context, plant, hand, obj, obj_spec) -> dict[str, int]:
    return hand_contacts_by_part(
        query_object=station.GetOutputPort("query_object").Eval(station_context),
        plant=plant,
        hand=hand,
        obj=obj,
        object_spec=obj_spec,
    )


def _min_hand_object_distance(station, station_context, plant, hand, obj) -> float | None:
    query = station.GetOutputPort("query_object").Eval(station_context)
    inspector = query.inspector()
    mine = {
        g
        for b in plant.GetBodyIndices(hand)
        for g in plant.GetCollisionGeometriesForBody(plant.get_body(b))
    }
    theirs = {
        g
        for b in plant.GetBodyIndices(obj)
        for g in plant.GetCollisionGeometriesForBody(plant.get_body(b))
    }
    best = None
    for a in mine:
        for b in theirs:
            if not inspector.CollisionFiltered(a, b):
                try:
                    d = query.ComputeSignedDistancePairClosestPoints(a, b).distance
                except RuntimeError:  # a pair SceneGraph has no signed distance for
                    continue
                best = d if best is None else min(best, d)
    return best


@dc.dataclass
class EpisodePlan:
    """What ``plan_episode`` decided: the episode's scenario, the object poses, the arm
    motion (None when no plan was found, with ``failure`` saying why) and the outcome fields
    known before any motion."""

    scenario: Scenario
    X_WO: RigidTransform
    motion: object  # planning.GraspMotion | None
    failure: str
    forces: dict[str, float]
    base: dict
    obj_spec: ObjectSpec


def plan_episode(
    *,
    scenario: Scenario,
    grasp: RobotGrasp,
    config: GraspRunConfig,
    X_WO_planned: RigidTransform | None = None,
    q_arm_current: np.ndarray | None = None,
) -> EpisodePlan:
    """Checks the grasp against the scenario and plans the arm motion (module docstring),
    from ``q_arm_current`` (e.g. the arm's measured joints on hardware) or from
    ``config.start_configuration``. Raises ``GraspInputError`` for bad input; an infeasible
    plan is an ``EpisodePlan`` without motion."""
    scenario.validate()
    check_grasp(grasp, scenario)
    obj_spec = load_object_spec(_target_model(scenario))
    if grasp.object != obj_spec.name:
        raise GraspInputError(
            f"the grasp is of a {grasp.object!r} but the scenario's target object is a "
            f"{obj_spec.name!r}"
        )
    forces = target_forces(grasp=grasp, config=config, object_spec=obj_spec)
    spec = load_hand_spec(scenario.hand.model)
    s, X_WO = episode_scenario(
        scenario=scenario,
        grasp=grasp,
        start_configuration=config.start_configuration,
        keep_cameras=config.cameras,
    )
    if q_arm_current is not None:
        q = np.asarray(q_arm_current, float)
        if q.shape != (len(load_arm_spec(s.arm.model).joints),) or not np.all(np.isfinite(q)):
            raise GraspInputError(f"q_arm_current: not a finite arm configuration: {q.tolist()}")
        s.arm.initial_position = q.tolist()

    t_plan = time.perf_counter()
    planning = PlanningPlant(scenario=s)
    motion, failure, tried = None, "", []
    p_WR = planning.plant.EvalBodyPoseInWorld(
        planning.plant.CreateDefaultContext(),
        planning.plant.GetBodyByName(planning.arm_spec.base_link, planning.arm),
    ).translation()
    # a pre-grasp wrist backed off from the grasp pose: the hand shapes from q_pre to q_grasp
    # over the advance's last stretch, that long
    preshape = float(
        np.linalg.norm(grasp.X_OH_pre_transform.translation() - grasp.X_OH_transform.translation())
    )
    X_WO_plan = (
        X_WO if X_WO_planned is None else as_rigid_transform(X_WO_planned, name="X_WO_planned")
    )
    for X_WH in symmetric_grasp_poses(
        X_WO=X_WO_plan,
        X_OH=grasp.X_OH_transform,
        symmetry=obj_spec.symmetry,
        p_WR=p_WR,
        count=config.symmetry_candidates,
    ):
        # stop short of the grasp by the standoff, back along the palm normal: the open hand
        # must not brush the object while the arm tracks the advance
        n_W = X_WH.rotation().multiply(np.asarray(spec.palm_normal_H, float))
        X_WH = RigidTransform(X_WH.rotation(), X_WH.translation() - config.standoff * n_W)
        try:
            motion = plan_grasp_motion(
                plant=planning,
                q_current=planning.default_arm_q,
                X_WH_grasp=X_WH,
                q_hand=np.asarray(grasp.q_pre),
                q_hand_lift=np.asarray(grasp.q_squeeze),
                hand_joint_names=list(grasp.joint_names),
                config=config.planning,
                q_hand_grasp=np.asarray(grasp.q_grasp) if preshape > 0 else None,
                preshape_distance=preshape,
            )
            break
        except PlanningError as e:
            tried.append(str(e))
    if motion is None:
        failure = f"ik_infeasible: {tried[0]}" + (
            f" (and {len(tried) - 1} symmetric alternatives)" if len(tried) > 1 else ""
        )
    base = dict(
        hand=spec.name,
        object=grasp.object,
        force_feedback=config.force_feedback,
        target_force_N=forces,
        fragility_limit_N=obj_spec.fragility_limit_N,
        planning_time_s=time.perf_counter() - t_plan,
        advance_min_distance_m=None if motion is None else motion.advance_min_distance,
        planned_object_error=[
            round(v, 6) for v in pose_error(X_WO_plan, X_WO, symmetry=obj_spec.symmetry)
        ],
    )
    return EpisodePlan(
        scenario=s,
        X_WO=X_WO,
        motion=motion,
        failure=failure,
        forces=forces,
        base=base,
        obj_spec=obj_spec,
    )


def run_grasp(
    *,
    scenario: Scenario,
    grasp: RobotGrasp,
    config: GraspRunConfig | None = None,
    out_dir: Path | None = None,
    meshcat: Meshcat | None = None,
    progress: bool = False,
    monitor=None,
    X_WO_planned: RigidTransform | None = None,
) -> GraspOutcome:
    """Executes ``grasp`` on the scenario's target object (module docstring).

    ``X_WO_planned`` is the object pose the arm plans with, e.g. the perceived one
    (X_WC · X_CO from a depth image): the hand goes to X_WO_planned · X_OH while the object is
    where the scenario puts it. Default: the true pose.

    ``monitor``, if given, is called as ``monitor(root_context, station, phase)`` every 50 ms
    of simulated time (custom metrics, debugging)."""
    config = config or GraspRunConfig()
    plan = plan_episode(scenario=scenario, grasp=grasp, config=config, X_WO_planned=X_WO_planned)
    return execute_plan(
        plan=plan,
        grasp=grasp,
        config=config,
        out_dir=out_dir,
        meshcat=meshcat,
        progress=progress,
        monitor=monitor,
    )


def execute_plan(
    *,
    plan: EpisodePlan,
    grasp: RobotGrasp,
    config: GraspRunConfig,
    out_dir: Path | None = None,
    meshcat: Meshcat | None = None,
    progress: bool = False,
    monitor=None,
) -> GraspOutcome:
    """Simulates ``plan`` (from ``plan_episode`` with the same ``grasp`` and ``config``) on
    its scenario; a plan without motion gives the failed outcome at once (``run_grasp``)."""
    spec = load_hand_spec(plan.scenario.hand.model)
    if plan.motion is None:  # no motion at all
        outcome = GraspOutcome(
            success=False,
            failure=plan.failure,
            final_phase=Phase.FAILED_IK.name,
            phase_times_s={Phase.FAILED_IK.name: 0.0},
            object_position_at_phase_m={Phase.FAILED_IK.name: _rounded(plan.X_WO.translation())},
            object_in_hand_at_phase_m={},
            lift_height_m=0.0,
            slip_m=0.0,
            max_finger_force_N={f: 0.0 for f in spec.finger_names},
            final_finger_force_N={f: 0.0 for f in spec.finger_names},
            locked_fingers=[],
            damage=False,
            min_hand_object_distance_m=None,
            sim_time_s=0.0,
            wall_time_s=0.0,
            real_time_factor=0.0,
            **plan.base,
        )
        if out_dir is not None:
            Path(out_dir).mkdir(parents=True, exist_ok=True)
            outcome.files["outcome"] = "outcome.json"
            outcome.save(Path(out_dir) / "outcome.json")
        return outcome
    return _simulate(
        scenario=plan.scenario,
        grasp=grasp,
        obj_spec=plan.obj_spec,
        motion=plan.motion,
        forces=plan.forces,
        config=config,
        base=plan.base,
        out_dir=out_dir,
        meshcat=meshcat,
        progress=progress,
        monitor=monitor,
    )


def symmetric_grasp_poses(
    *, X_WO: RigidTransform, X_OH: RigidTransform, symmetry: str, p_WR, count: int = 12
) -> list[RigidTransform]:
    """The hand poses X_WH equivalent to ``X_OH`` under the object's symmetry about z_O
    ("continuous": ``count`` rotations; "n-fold:<n>": n; "none": the pose itself), the most
    natural reach first: the fingers (+z_H) pointing away from the robot base at ``p_WR``."""
    if symmetry == "continuous":
        angles = np.linspace(0.0, 2 * np.pi, count, endpoint=False)
    elif symmetry.startswith("n-fold:"):
        n = int(symmetry.split(":")[1])
        angles = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    else:
        angles = np.zeros(1)
    radial = X_WO.translation() - np.asarray(p_WR, float)
    radial[2] = 0.0
    radial = radial / (np.linalg.norm(radial) + 1e-12)
    poses = [
        X_WO.multiply(RigidTransform(RotationMatrix.MakeZRotation(a), [0.0, 0.0, 0.0])).multiply(
            X_OH
        )
        for a in angles
    ]
    # stable sort: the given pose first among equals
    return sorted(poses, key=lambda X: -float(X.rotation().matrix()[:, 2] @ radial))


def preshape_schedule(motion) -> tuple[np.ndarray, np.ndarray] | None:
    """The hand controller's preshape schedule of a planned motion: (advance waypoint
    times, the hand's share of q_pre → q_grasp there), or None when the
    hand holds q_pre through the advance."""
    share = motion.advance_hand_fraction
    if share is None or not np.any(share > 0):
        return None
    return np.asarray(motion.advance.trajectory.get_segment_times()), np.asarray(share)


def _rounded(v) -> list[float]:
    return [round(float(x), 5) for x in v]


def _target_model(scenario: Scenario) -> str:
    for o in scenario.objects:
        if o.instance_name == scenario.target_instance:
            return o.model
    raise GraspInputError(f"target object {scenario.target_instance!r} is not in the scenario")


@dc.dataclass
class ExecutionDiagram:
    """The execution diagram and the systems in it that a run reads."""

    diagram: Diagram
    station: Diagram
    controller: ForceAwareHandController
    sequencer: GraspSequencer
    force_log: VectorLogSink
    q_log: VectorLogSink
    cmd_log: VectorLogSink


def build_execution_diagram(
    *,
    scenario: Scenario,
    grasp: RobotGrasp,
    segments: dict | None,
    q_arm_initial: np.ndarray,
    forces: dict[str, float],
    config: GraspRunConfig,
    meshcat: Meshcat | None = None,
    preshape: tuple[np.ndarray, np.ndarray] | None = None,
    station: Diagram | None = None,
) -> ExecutionDiagram:
    """Station + sequencer + force-aware hand controller + loggers (module docstring's
    picture). ``segments`` are the arm trajectories ("approach", "advance", "lift"); None
    builds the same diagram with no plan (the sequencer starts in FAILED_IK). ``preshape``:
    (times after the advance began, share of q_pre → q_grasp) for the hand controller.
    ``station``: a station already built (e.g. ``make_station(scenario, hardware=True)``);
    default: the simulated one of ``scenario``."""
    spec = load_hand_spec(scenario.hand.model)
    a, h = scenario.arm.name, scenario.hand.name
    builder = DiagramBuilder()
    if station is None:
        station = make_station(scenario, meshcat=meshcat)
    station = builder.AddNamedSystem("station", station)
    if hasattr(station, "hand_limits"):  # the hardware station: the driver's limits
        lower, upper = station.hand_limits
    else:
        plant = station_plant(station)
        lower, upper = hand_joint_limits(plant, plant.GetModelInstanceByName(h), spec)
    fingers = spec.finger_names
    q_pre = np.asarray(grasp.actuators_pre, float)
    controller = builder.AddNamedSystem(
        "hand_controller",
        ForceAwareHandController(
            q_initial=q_pre,
            q_pre=q_pre,
            q_squeeze=np.asarray(grasp.actuators_squeeze, float),
            lower=lower,
            upper=upper,
            target_force=np.array([forces[f] for f in fingers]),
            actuator_finger=spec.actuator_finger_indices(),
            close_time=config.close_time,
            update_period=config.control_period,
            force_feedback=config.force_feedback,
            hold_at=config.hold_at,
            lock_dwell=config.lock_dwell,
            regrip_fraction=config.regrip_fraction,
            q_grasp=(
                np.asarray(grasp.actuators_grasp, float)
                if config.through_grasp or preshape is not None
                else None
            ),
            preshape_times=None if preshape is None else preshape[0],
            preshape_fraction=None if preshape is None else preshape[1],
        ),
    )
    sequencer = builder.AddNamedSystem(
        "sequencer",
        GraspSequencer(
            q_arm_initial=q_arm_initial,
            segments=segments,
            num_fingers=len(fingers),
            update_period=config.control_period,
            config=config.sequencer,
        ),
    )
    finger_force_limits(spec=spec, config=config)  # checks the override
    limits = np.array(
        [config.force_limit_N.get(a.finger, a.default_force_limit) for a in spec.actuators]
    )
    limit_source = builder.AddNamedSystem("hand_force_limit", ConstantVectorSource(limits))
    builder.Connect(sequencer.GetOutputPort("arm_position"), station.GetInputPort(f"{a}.position"))
    builder.Connect(sequencer.GetOutputPort("phase"), controller.GetInputPort("phase"))
    builder.Connect(controller.GetOutputPort("position"), station.GetInputPort(f"{h}.position"))
    builder.Connect(limit_source.get_output_port(), station.GetInputPort(f"{h}.force_limit"))
    builder.Connect(
        station.GetOutputPort(f"{a}.position_measured"),
        sequencer.GetInputPort("arm_position_measured"),
    )
    force = station.GetOutputPort(f"{h}.force_measured")
    builder.Connect(force, sequencer.GetInputPort("force_measured"))
    builder.Connect(force, controller.GetInputPort("force_measured"))
    builder.Connect(
        station.GetOutputPort(f"{h}.position_measured"),
        controller.GetInputPort("position_measured"),
    )
    builder.Connect(controller.GetOutputPort("locked"), sequencer.GetInputPort("locked"))
    builder.Connect(controller.GetOutputPort("progress"), sequencer.GetInputPort("progress"))
    period = 0.01
    force_log = LogVectorOutput(force, builder, period)
    q_log = LogVectorOutput(station.GetOutputPort(f"{h}.position_measured"), builder, period)
    cmd_log = LogVectorOutput(controller.GetOutputPort("position"), builder, period)
    diagram = builder.Build()
    diagram.set_name("grasp_execution")
    return ExecutionDiagram(
        diagram=diagram,
        station=station,
        controller=controller,
        sequencer=sequencer,
        force_log=force_log,
        q_log=q_log,
        cmd_log=cmd_log,
    )


def _simulate(
    *, scenario, grasp, obj_spec, motion, forces, config, base, out_dir, meshcat, progress, monitor
):
    spec = load_hand_spec(scenario.hand.model)
    h = scenario.hand.name
    parts = build_execution_diagram(
        scenario=scenario,
        grasp=grasp,
        segments={seg.name: seg.trajectory for seg in motion.segments},
        q_arm_initial=motion.approach.waypoints[0],
        forces=forces,
        config=config,
        meshcat=meshcat,
        preshape=preshape_schedule(motion),
    )
    diagram, station = parts.diagram, parts.station
    controller, sequencer = parts.controller, parts.sequencer
    force_log, q_log, cmd_log = parts.force_log, parts.q_log, parts.cmd_log
    plant = station_plant(station)
    hand = plant.GetModelInstanceByName(h)
    obj = plant.GetModelInstanceByName(scenario.target_instance)
    fingers = spec.finger_names

    simulator = Simulator(diagram)
    ApplySimulatorConfig(scenario.simulator_config, simulator)
    context = simulator.get_mutable_context()
    station_context = station.GetMyContextFromRoot(context)
    seq_context = sequencer.GetMyContextFromRoot(context)
    plant_context = plant.GetMyContextFromRoot(context)
    hand_body = plant.GetBodyByName(spec.base_link, hand)
    obj_body = plant.GetBodyByName(obj_spec.body, obj)

    def poses():
        return (
            plant.EvalBodyPoseInWorld(plant_context, hand_body),
            plant.EvalBodyPoseInWorld(plant_context, obj_body),
        )

    cfg = config.sequencer
    horizon = (
        motion.duration
        + cfg.open_time
        + cfg.close_timeout
        + cfg.hold_time
        + 3 * cfg.arrive_timeout
        + 1.0
    )
    if meshcat is not None and out_dir is not None:
        meshcat.StartRecording(frames_per_second=32.0, set_visualizations_while_recording=False)
    simulator.Initialize()
    X_WO0 = poses()[1]
    phase_times = {Phase.MOVE_TO_PREGRASP.name: 0.0}
    object_at_phase = {Phase.MOVE_TO_PREGRASP.name: _rounded(X_WO0.translation())}
    palm_at_phase = {
        Phase.MOVE_TO_PREGRASP.name: _rounded(poses()[0].inverse().multiply(X_WO0.translation()))
    }
    p_HO_lift, contacts = None, None
    chunk = 0.05
    wall0 = time.perf_counter()
    t_end = horizon
    with Progress(disable=not progress, transient=True) as bar:
        task = bar.add_task("grasp execution", total=horizon)
        while context.get_time() < t_end - 1e-9:
            simulator.AdvanceTo(min(t_end, context.get_time() + chunk))
            bar.update(task, completed=context.get_time())
            phase = sequencer.phase(seq_context)
            if monitor is not None:
                monitor(context, station, phase)
            if phase.name not in phase_times:
                phase_times[phase.name] = round(float(context.get_time()), 4)
                X_WH, X_WO = poses()
                object_at_phase[phase.name] = _rounded(X_WO.translation())
                palm_at_phase[phase.name] = _rounded(X_WH.inverse().multiply(X_WO.translation()))
                if phase is Phase.LIFT:
                    p_HO_lift = X_WH.inverse().multiply(X_WO.translation())
                if phase is Phase.HOLD:
                    contacts = _contacts(station, station_context, plant, hand, obj, obj_spec)
            if phase.terminal and t_end == horizon:
                t_end = context.get_time() + (0.0 if phase is Phase.DONE else config.failure_tail)
    X_WH1, X_WO1 = poses()
    if contacts is None:  # the grasp never reached the hold: what touches at the end
        contacts = _contacts(station, station_context, plant, hand, obj, obj_spec)
    disturbance = []
    final = sequencer.phase(seq_context)
    if config.disturbance and final is Phase.DONE:
        disturbance = _disturb(simulator, station, plant, plant_context, obj_body, poses, config)
    wall = time.perf_counter() - wall0

    f_data = force_log.FindLog(context).data()
    f_max = f_data.max(axis=1) if f_data.size else np.zeros(len(fingers))
    f_final = station.GetOutputPort(f"{h}.force_measured").Eval(station_context)
    locked = controller.GetOutputPort("locked").Eval(controller.GetMyContextFromRoot(context))
    slip = (
        float(np.linalg.norm(X_WH1.inverse().multiply(X_WO1.translation()) - p_HO_lift))
        if p_HO_lift is not None
        else 0.0
    )
    limit = base["fragility_limit_N"]
    damage = bool(limit is not None and np.max(f_max) > limit)
    failure = final.name.lower() if final.failed else ""
    if not failure and final is not Phase.DONE:
        failure = f"did not finish in {horizon:.1f} s (phase {final.name})"
    if not failure and slip >= SLIP_LIMIT_M:
        failure = "slipped"
    if not failure and damage:
        failure = "damage"
    sim_time = float(context.get_time())
    outcome = GraspOutcome(
        success=not failure,
        failure=failure,
        final_phase=final.name,
        phase_times_s=phase_times,
        object_position_at_phase_m=object_at_phase,
        object_in_hand_at_phase_m=palm_at_phase,
        lift_height_m=float(X_WO1.translation()[2] - X_WO0.translation()[2]),
        slip_m=slip,
        max_finger_force_N={f: float(v) for f, v in zip(fingers, f_max, strict=True)},
        final_finger_force_N={f: float(v) for f, v in zip(fingers, f_final, strict=True)},
        locked_fingers=[f for f, v in zip(fingers, locked, strict=True) if v > 0.5],
        damage=damage,
        min_hand_object_distance_m=_min_hand_object_distance(
            station, station_context, plant, hand, obj
        ),
        sim_time_s=sim_time,
        wall_time_s=wall,
        real_time_factor=sim_time / wall if wall > 0 else float("inf"),
        disturbance=disturbance,
        contacts_by_part=contacts,
        **base,
    )
    if out_dir is not None:
        _write_outputs(
            out_dir=Path(out_dir),
            outcome=outcome,
            diagram=diagram,
            meshcat=meshcat,
            force_log=force_log.FindLog(context),
            q_log=q_log.FindLog(context),
            cmd_log=cmd_log.FindLog(context),
            spec=spec,
        )
    return outcome


def _disturb(simulator, station, plant, plant_context, obj_body, poses, config):
    """Pushes the held object along ±x, ±y, ±z in turn (sim-only, through the station's
    ``applied_spatial_force`` port) and measures its motion relative to the palm."""
    context = simulator.get_mutable_context()
    port = station.GetInputPort("applied_spatial_force")
    station_context = station.GetMyContextFromRoot(context)
    mass = obj_body.get_mass(plant_context)
    magnitude = config.disturbance_force_per_kg * mass
    results = []
    for axis, name in ((0, "x"), (1, "y"), (2, "z")):
        for sign in (1.0, -1.0):
            X_WH0, X_WO0 = poses()
            X_HO0 = X_WH0.inverse().multiply(X_WO0)
            f = np.zeros(3)
            f[axis] = sign * magnitude
            push = ExternallyAppliedSpatialForce()
            push.body_index = obj_body.index()
            push.p_BoBq_B = obj_body.default_com()
            push.F_Bq_W = SpatialForce(np.zeros(3), f)
            port.FixValue(station_context, [push])
            simulator.AdvanceTo(context.get_time() + config.disturbance_duration)
            X_WH1, X_WO1 = poses()
            X_HO1 = X_WH1.inverse().multiply(X_WO1)
            moved = float(np.linalg.norm(X_HO1.translation() - X_HO0.translation()))
            turned = float(
                np.degrees(
                    (X_HO0.rotation().inverse().multiply(X_HO1.rotation())).ToAngleAxis().angle()
                )
            )
            port.FixValue(station_context, [])
            simulator.AdvanceTo(context.get_time() + 0.3)
            # thresholds: BODex's 5 cm / 15° (reference/pipeline_and_evaluation.md)
            results.append(
                DisturbanceResult(
                    direction=f"{'+' if sign > 0 else '-'}{name}",
                    force_N=float(magnitude),
                    displacement_m=moved,
                    rotation_deg=turned,
                    held=moved < 0.05 and turned < 15.0,
                )
            )
    return results


def _write_outputs(*, out_dir, outcome, diagram, meshcat, force_log, q_log, cmd_log, spec):
    from omnidex_drake.evaluation.plots import (
        plot_finger_forces,
        plot_joint_tracking,
        write_recording,
    )

    out_dir.mkdir(parents=True, exist_ok=True)
    files = outcome.files
    if meshcat is not None:
        files["recording"] = write_recording(meshcat, out_dir).name
    for path in write_diagram_picture(diagram, out_dir=out_dir, stem="grasp_execution"):
        files[f"diagram_{path.suffix[1:]}"] = path.name
    mode = "force-aware" if outcome.force_feedback else "without force feedback"
    plot_finger_forces(
        times=force_log.sample_times(),
        forces=force_log.data(),
        finger_names=spec.finger_names,
        limits=outcome.target_force_N if outcome.force_feedback else None,
        path=out_dir / "forces.png",
        title=f"{outcome.hand} grasping the {outcome.object} ({mode}): finger forces"
        + (" (dashed: F_target)" if outcome.force_feedback else ""),
        phases=outcome.phase_times_s,
        fragility_limit=outcome.fragility_limit_N,
    )
    files["forces"] = "forces.png"
    plot_joint_tracking(
        times=q_log.sample_times(),
        commanded=cmd_log.data(),
        measured=q_log.data(),
        joint_names=spec.actuator_names,
        path=out_dir / "joints.png",
    )
    files["joints"] = "joints.png"
    files["outcome"] = "outcome.json"
    outcome.save(out_dir / "outcome.json")
