"""The hand-closing simulation: the station's hand closes on an object while the arm holds.

This is the main job of the foundation: build a scenario's station, hold the arm at its initial
configuration, ramp the hand from open to closed with each actuator under its force ceiling,
and report what happened (``ClosingSummary``): timings and real-time factor, per-finger forces,
the object's motion and the coupler error. Optionally writes a Meshcat HTML recording, force
and joint plots, the diagram picture and ``summary.json``.
"""

import dataclasses as dc
import json
import time
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.analysis import ApplySimulatorConfig, Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial
from rich.progress import Progress

from omnidex_drake.arms import load_arm_spec
from omnidex_drake.hands import load_hand_spec
from omnidex_drake.station import (
    Scenario,
    closed_hand_position,
    hand_joint_limits,
    make_station,
    station_plant,
)
from omnidex_drake.station.diagram_picture import write_diagram_picture


@dc.dataclass(kw_only=True)
class ClosingSummary:
    """What a hand-closing simulation did (SI units)."""

    arm: str
    hand: str
    object: str
    time_step_s: float
    sim_time_s: float
    wall_time_s: float
    real_time_factor: float
    finger_names: list[str]
    final_finger_force_N: dict[str, float]
    max_finger_force_N: dict[str, float]
    force_limit_N: dict[str, float]
    object_initial_xyz_m: list[float]
    object_final_xyz_m: list[float]
    object_final_rpy_deg: list[float]
    object_displacement_m: float
    max_coupler_error_rad: float
    fingers_in_contact: list[str]
    files: dict[str, str] = dc.field(default_factory=dict)

    def to_json(self) -> str:
        return json.dumps(dc.asdict(self), indent=2)


def _coupler_error(plant, plant_context, hand, spec) -> float:
    err = 0.0
    for c in spec.couplers:
        qf = plant.GetJointByName(c.follower, hand).get_angle(plant_context)
        ql = plant.GetJointByName(c.leader, hand).get_angle(plant_context)
        err = max(err, abs(qf - (c.ratio * ql + c.offset)))
    return err


def run_hand_closing(
    *,
    scenario: Scenario,
    duration: float = 3.0,
    close_start: float = 0.25,
    close_time: float = 1.5,
    out_dir: Path | None = None,
    meshcat: Meshcat | None = None,
    progress: bool = False,
) -> ClosingSummary:
    """Simulates the hand closing on the scenario's target object for ``duration`` seconds.

    The hand command ramps linearly from open to closed between ``close_start`` and
    ``close_start + close_time``; ``hand.force_limit`` holds each actuator's default ceiling.
    With ``out_dir``, writes ``summary.json``, ``forces.png``, ``joints.png``,
    ``station.dot``/``.svg``, ``hand_closing.dot``/``.svg`` and, with ``meshcat``,
    ``recording.html``.
    """
    if not (np.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a positive number of seconds, got {duration}")
    hand_spec = load_hand_spec(scenario.hand.model)
    arm_spec = load_arm_spec(scenario.arm.model)
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", make_station(scenario, meshcat=meshcat))
    plant = station_plant(station)
    arm = plant.GetModelInstanceByName(scenario.arm.name)
    hand = plant.GetModelInstanceByName(scenario.hand.name)
    a, h = scenario.arm.name, scenario.hand.name

    default_context = plant.CreateDefaultContext()
    arm_q0 = np.array(
        [plant.GetJointByName(j, arm).get_angle(default_context) for j in arm_spec.joints]
    )
    hand_q0 = np.array(
        [
            plant.GetJointByName(x.joint, hand).get_angle(default_context)
            for x in hand_spec.actuators
        ]
    )
    lower, upper = hand_joint_limits(plant, hand, hand_spec)
    hand_q1 = closed_hand_position(hand_spec, lower, upper)
    fingerless = np.array([not x.finger for x in hand_spec.actuators])
    hand_q1 = np.where(fingerless, hand_q0, hand_q1)  # a wrist stays where it starts
    times = [0.0, close_start, close_start + close_time]
    command = PiecewisePolynomial.FirstOrderHold(
        times, np.column_stack([hand_q0, hand_q0, hand_q1])
    )
    hand_source = builder.AddNamedSystem("hand_command", TrajectorySource(command))
    arm_source = builder.AddNamedSystem("arm_command", ConstantVectorSource(arm_q0))
    limits = np.array([x.default_force_limit for x in hand_spec.actuators])
    limit_source = builder.AddNamedSystem("hand_force_limit", ConstantVectorSource(limits))
    builder.Connect(arm_source.get_output_port(), station.GetInputPort(f"{a}.position"))
    builder.Connect(hand_source.get_output_port(), station.GetInputPort(f"{h}.position"))
    builder.Connect(limit_source.get_output_port(), station.GetInputPort(f"{h}.force_limit"))
    period = 0.01
    force_log = LogVectorOutput(station.GetOutputPort(f"{h}.force_measured"), builder, period)
    q_log = LogVectorOutput(station.GetOutputPort(f"{h}.position_measured"), builder, period)
    cmd_log = LogVectorOutput(hand_source.get_output_port(), builder, period)
    diagram = builder.Build()
    diagram.set_name("hand_closing")

    simulator = Simulator(diagram)
    ApplySimulatorConfig(scenario.simulator_config, simulator)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyContextFromRoot(context)
    station_context = station.GetMyContextFromRoot(context)
    X_WO0 = (
        RigidTransform(station.GetOutputPort("object.pose").Eval(station_context))
        if scenario.objects
        else None
    )

    if meshcat is not None and out_dir is not None:
        meshcat.StartRecording(frames_per_second=32.0, set_visualizations_while_recording=False)
    simulator.Initialize()
    max_coupler = _coupler_error(plant, plant_context, hand, hand_spec)
    steps = max(1, int(np.ceil(duration / 0.05)))
    wall0 = time.perf_counter()
    with Progress(disable=not progress, transient=True) as bar:
        task = bar.add_task(f"simulating {duration:g} s", total=steps)
        for k in range(1, steps + 1):
            simulator.AdvanceTo(min(duration, k * duration / steps))
            max_coupler = max(max_coupler, _coupler_error(plant, plant_context, hand, hand_spec))
            bar.advance(task)
    wall = time.perf_counter() - wall0

    forces = force_log.FindLog(context)
    f_final = station.GetOutputPort(f"{h}.force_measured").Eval(station_context)
    names = hand_spec.finger_names
    f_max = forces.data().max(axis=1) if forces.num_samples() else np.zeros(len(names))
    finger_limit = {n: float("inf") for n in names}
    for x in hand_spec.actuators:
        if x.finger:
            finger_limit[x.finger] = min(finger_limit[x.finger], x.default_force_limit)
    obj_initial, obj_final, obj_rpy, displacement = [], [], [], 0.0
    if X_WO0 is not None:
        X_WO1 = station.GetOutputPort("object.pose").Eval(station_context)
        obj_initial = X_WO0.translation().tolist()
        obj_final = X_WO1.translation().tolist()
        obj_rpy = np.degrees(RollPitchYaw(X_WO1.rotation()).vector()).tolist()
        displacement = float(np.linalg.norm(X_WO1.translation() - X_WO0.translation()))
    summary = ClosingSummary(
        arm=scenario.arm.model,
        hand=scenario.hand.model,
        object=scenario.target_instance,
        time_step_s=scenario.plant_config.time_step,
        sim_time_s=float(context.get_time()),
        wall_time_s=wall,
        real_time_factor=float(context.get_time()) / wall if wall > 0 else float("inf"),
        finger_names=names,
        final_finger_force_N={n: float(v) for n, v in zip(names, f_final, strict=True)},
        max_finger_force_N={n: float(v) for n, v in zip(names, f_max, strict=True)},
        force_limit_N=finger_limit,
        object_initial_xyz_m=obj_initial,
        object_final_xyz_m=obj_final,
        object_final_rpy_deg=obj_rpy,
        object_displacement_m=displacement,
        max_coupler_error_rad=float(max_coupler),
        fingers_in_contact=[n for n, v in zip(names, f_final, strict=True) if v > 0.05],
    )
    if out_dir is not None:
        _write_outputs(
            out_dir=Path(out_dir),
            summary=summary,
            station=station,
            diagram=diagram,
            meshcat=meshcat,
            force_log=forces,
            q_log=q_log.FindLog(context),
            cmd_log=cmd_log.FindLog(context),
            hand_spec=hand_spec,
        )
    return summary


def _write_outputs(
    *, out_dir, summary, station, diagram, meshcat, force_log, q_log, cmd_log, hand_spec
) -> None:
    from omnidex_drake.evaluation.plots import (
        plot_finger_forces,
        plot_joint_tracking,
        write_recording,
    )

    out_dir.mkdir(parents=True, exist_ok=True)
    files = summary.files
    if meshcat is not None:
        files["recording"] = write_recording(meshcat, out_dir).name
    for path in write_diagram_picture(station, out_dir=out_dir, stem="station"):
        files[f"station_{path.suffix[1:]}"] = path.name
    for path in write_diagram_picture(diagram, out_dir=out_dir, stem="hand_closing"):
        files[f"hand_closing_{path.suffix[1:]}"] = path.name
    plot_finger_forces(
        times=force_log.sample_times(),
        forces=force_log.data(),
        finger_names=summary.finger_names,
        limits=summary.force_limit_N,
        path=out_dir / "forces.png",
        title=f"{summary.hand} closing on {summary.object}: finger forces (dashed: ceilings)",
    )
    files["forces"] = "forces.png"
    plot_joint_tracking(
        times=q_log.sample_times(),
        commanded=cmd_log.data(),
        measured=q_log.data(),
        joint_names=hand_spec.actuator_names,
        path=out_dir / "joints.png",
    )
    files["joints"] = "joints.png"
    files["summary"] = "summary.json"
    (out_dir / "summary.json").write_text(summary.to_json())
