"""The ``omnidex`` command line.

    omnidex diagram [--scenario FILE] [--hand NAME] [--arm NAME] --out DIR   (station, execution)
    omnidex sim     [--scenario FILE] [--hand NAME] [--arm NAME] [--duration S] --out DIR
    omnidex grasp   --grasp ROBOT_GRASP.json (--scenario FILE | [--hand NAME]
                    [--object NAME | --mesh PATH --mass KG]) [--object-pose X Y YAW_DEG]
                    [--no-force] [--disturbance] --out DIR
    omnidex retarget --hand NAME --human FILE (--object NAME | --mesh PATH) [--trajectory] --out F
    omnidex perceive --rgb FILE --depth FILE --intrinsics FILE (--object NAME | --mesh PATH)
                    [--mask FILE] [--scale] --out FILE
    omnidex run     [--hand NAME] [--object NAME | --mesh PATH --mass KG] [--prompt TEXT]
                    [--point U V | --mask FILE | --demo FILE] [--task NAME] [--no-force]
                    [--no-transfer] [--hallucinate] --out DIR       (the main job)
    omnidex eval    [--hand NAMES] [--task NAMES] [--object NAMES] [--trial NAMES]
                    [--variants LIST] [--trials N] [--processes N] [--quick] [--list-trials]
                    --out DIR                                          (the six tasks)
    omnidex hil     [--transport serial|modbus-rtu|modbus-tcp|can] [--inject FAULT] --out DIR
    omnidex list

Without ``--scenario`` the embedded default scenario is used (Gen3 7-DoF + Inspire over a soup
can); ``--hand`` and ``--arm`` override its hand and arm.
"""

import dataclasses
import sys
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from omnidex_drake.services import ServiceError
from omnidex_drake.station.scenario import Scenario, ScenarioError, load_scenario

app = typer.Typer(add_completion=False, no_args_is_help=True, help=__doc__.split("\n\n")[0])
console = Console()

# ``omnidex run`` and ``omnidex eval``: the job's firmer rehearsals (JobConfig.firmer_factors)
_FirmerOption = Annotated[
    bool,
    typer.Option(
        help="Repeat a force-aware rehearsal that dropped the object, let it slip or held it "
        "with 1 cm of slip with a firmer target force (--no-firmer: off)."
    ),
]

ScenarioOpt = Annotated[
    Path | None, typer.Option("--scenario", help="Scenario YAML; default: the embedded default.")
]
HandOpt = Annotated[
    str | None, typer.Option("--hand", help="Override the hand: inspire|leap|shadow.")
]
ArmOpt = Annotated[str | None, typer.Option("--arm", help="Override the arm: gen3_6dof|gen3_7dof.")]
OutOpt = Annotated[Path, typer.Option("--out", help="Output folder (created if missing).")]


def _scenario(scenario: Path | None, hand: str | None, arm: str | None) -> Scenario:
    from omnidex_drake.arms import available_arms, load_arm_spec
    from omnidex_drake.hands import available_hands

    s = load_scenario(filename=scenario, validate=False) if scenario else Scenario()
    if hand is not None and hand not in available_hands():
        raise ScenarioError(f"--hand: unknown hand {hand!r}; allowed values: {available_hands()}")
    if arm is not None and arm not in available_arms():
        raise ScenarioError(f"--arm: unknown arm {arm!r}; allowed values: {available_arms()}")
    if hand is not None:
        s.hand.model = hand
        s.hand.initial_position = []  # per hand: the new hand starts preshaped, or open
        s.hand.initial_configuration = ""
    if arm is not None:
        s.arm.model = arm
        s.arm.initial_position = []
        if s.arm.initial_configuration not in load_arm_spec(arm).configurations:
            s.arm.initial_configuration = "side_grasp"
    s.validate()
    return s


@app.command()
def diagram(
    out: OutOpt, scenario: ScenarioOpt = None, hand: HandOpt = None, arm: ArmOpt = None
) -> None:
    """Write the station and grasp-execution diagram pictures (.dot, and .svg with Graphviz)."""
    from omnidex_drake.evaluation.grasp_episode import (
        GraspRunConfig,
        build_execution_diagram,
        target_forces,
    )
    from omnidex_drake.evaluation.station_grasp import station_grasp
    from omnidex_drake.objects import load_object_spec
    from omnidex_drake.planning import PlanningPlant
    from omnidex_drake.station import make_station
    from omnidex_drake.station.diagram_picture import write_diagram_picture

    s = _scenario(scenario, hand, arm)
    station = make_station(s)
    for path in write_diagram_picture(station, out_dir=out, stem="station"):
        console.print(f"wrote {path}")
    if s.objects:  # the execution diagram: station + sequencer + force-aware hand controller
        g = station_grasp(s)
        config = GraspRunConfig()
        execution = build_execution_diagram(
            scenario=s,
            grasp=g,
            segments=None,
            q_arm_initial=PlanningPlant(scenario=s).default_arm_q,
            forces=target_forces(
                grasp=g,
                config=config,
                object_spec=load_object_spec(
                    next(o.model for o in s.objects if o.instance_name == s.target_instance)
                ),
            ),
            config=config,
        )
        for path in write_diagram_picture(execution.diagram, out_dir=out, stem="grasp_execution"):
            console.print(f"wrote {path}")


@app.command()
def sim(
    out: OutOpt,
    scenario: ScenarioOpt = None,
    hand: HandOpt = None,
    arm: ArmOpt = None,
    duration: Annotated[float, typer.Option(help="Simulated seconds.")] = 3.0,
    recording: Annotated[bool, typer.Option(help="Write the Meshcat recording.html.")] = True,
) -> None:
    """Simulate the hand closing on the object; write recording.html and summary.json."""
    from omnidex_drake.evaluation import run_hand_closing

    s = _scenario(scenario, hand, arm)
    meshcat = None
    if recording:
        from pydrake.geometry import Meshcat

        meshcat = Meshcat()
    summary = run_hand_closing(
        scenario=s, duration=duration, out_dir=out, meshcat=meshcat, progress=True
    )
    table = Table(title=f"{summary.arm} + {summary.hand} closing on {summary.object}")
    table.add_column("finger")
    table.add_column("final force (N)", justify="right")
    table.add_column("max force (N)", justify="right")
    table.add_column("ceiling (N)", justify="right")
    for n in summary.finger_names:
        table.add_row(
            n,
            f"{summary.final_finger_force_N[n]:.2f}",
            f"{summary.max_finger_force_N[n]:.2f}",
            f"{summary.force_limit_N[n]:.1f}",
        )
    console.print(table)
    console.print(
        f"sim {summary.sim_time_s:.2f} s in {summary.wall_time_s:.2f} s wall "
        f"(real-time factor {summary.real_time_factor:.2f}); object moved "
        f"{summary.object_displacement_m * 1000:.1f} mm; coupler error "
        f"{summary.max_coupler_error_rad:.1e} rad"
    )
    for key, name in summary.files.items():
        console.print(f"  {key}: {out / name}")


@app.command()
def retarget(
    hand: Annotated[str, typer.Option(help="Robot hand: inspire|leap|shadow.")],
    human: Annotated[Path, typer.Option(help="Human hand keypoints (.json/.npz, metres).")],
    out: Annotated[Path, typer.Option(help="Result JSON file.")],
    object_name: Annotated[
        str | None, typer.Option("--object", help="Catalogue object the keypoints grasp (frame O).")
    ] = None,
    mesh: Annotated[
        Path | None, typer.Option(help="A mesh of the object instead (frame O).")
    ] = None,
    trajectory: Annotated[
        bool, typer.Option(help="Teleoperation mode: the wrist fixed, frame after frame.")
    ] = False,
    table: Annotated[bool, typer.Option(help="Keep the hand above the table (z = 0 in O).")] = True,
    picture: Annotated[
        Path | None,
        typer.Option(help="Grasp mode: a PNG of the first grasp (hand, object, keypoints)."),
    ] = None,
    squeeze_depth: Annotated[
        float,
        typer.Option(help="Grasp mode: how far (m) the squeeze presses the fingers in."),
    ] = 0.01,
) -> None:
    """Retarget human hand keypoints to a robot hand; write the result and a summary."""
    import json

    import numpy as np

    from omnidex_drake.hands import available_hands
    from omnidex_drake.human import load_hands
    from omnidex_drake.retarget.report import frame_record, summary

    if hand not in available_hands():
        raise ScenarioError(f"--hand: unknown hand {hand!r}; allowed values: {available_hands()}")
    hands = load_hands(human)
    result: dict = {"hand": hand, "mode": "trajectory" if trajectory else "grasp"}
    frames = []
    if trajectory:
        from omnidex_drake.retarget.trajectory import TrajectoryRetargeter

        rt = TrajectoryRetargeter(hand=hand)
        lo, hi = rt.bounds
        for r in rt.retarget(hands):
            frames.append(
                frame_record(
                    solve_time_s=r.solve_time_s,
                    fingertip_error_m=r.fingertip_error_m,
                    min_distance_m=None,
                    status="solved",
                    success=True,
                    actuators=dict(zip(rt.spec.actuator_names, r.q_actuated.tolist(), strict=True)),
                    limit_violation=bool(np.any(r.q_actuated < lo) or np.any(r.q_actuated > hi)),
                )
            )
    else:
        from omnidex_drake.retarget import GraspRetargeter, grasp_poses

        rt = GraspRetargeter(
            hand=hand,
            object_name=object_name,
            object_mesh=str(mesh) if mesh else None,
            table=table,
        )
        grasps, results = [], []
        for h in hands:
            r = rt.retarget(h)
            results.append(r)
            lo, hi = rt.joint_limits()
            frames.append(
                frame_record(
                    solve_time_s=r.solve_time_s,
                    fingertip_error_m=r.fingertip_error_m,
                    min_distance_m=r.min_distance_m,
                    status=r.status,
                    success=r.success,
                    actuators=dict(zip(r.actuator_names, r.q_actuated.tolist(), strict=True)),
                    limit_violation=bool(np.any(r.q < lo - 1e-9) or np.any(r.q > hi + 1e-9)),
                )
            )
            if object_name or mesh:
                name = object_name or str(mesh)
                grasps.append(
                    dataclasses.asdict(
                        grasp_poses(rt, r, object_name=name, squeeze_offset=squeeze_depth)
                    )
                )
        if grasps:
            result["grasps"] = grasps
        if picture is not None:
            from omnidex_drake.retarget.picture import render_grasp

            first = results[0]
            render_grasp(
                hand=hand,
                X_OH=first.X_OH,
                joint_positions=dict(zip(first.joint_names, first.q, strict=True)),
                path=picture,
                object_name=object_name,
                human=hands[0],
            )
            console.print(f"picture: {picture}")
    result["frames"] = frames
    result["summary"] = summary(frames)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2))
    s = result["summary"]
    console.print(
        f"{s['frames']} frame(s): median {s['median_solve_time_ms']:.2f} ms, p95 "
        f"{s['p95_solve_time_ms']:.2f} ms, mean fingertip error "
        f"{s['mean_fingertip_error_mm']:.1f} mm, {s['failures']} failed, "
        f"{s['limit_violations']} limit violations -> {out}"
    )


@app.command()
def grasp(
    grasp_file: Annotated[
        Path, typer.Option("--grasp", help="RobotGrasp JSON (omnidex retarget --out).")
    ],
    out: OutOpt,
    scenario: ScenarioOpt = None,
    hand: HandOpt = None,
    object_name: Annotated[
        str | None, typer.Option("--object", help="Catalogue object to grasp (see: omnidex list).")
    ] = None,
    mesh: Annotated[
        Path | None,
        typer.Option(
            help="Your own object mesh (metres) instead: decomposed into convex pieces (CoACD) "
            "and rested on the table."
        ),
    ] = None,
    mass: Annotated[float | None, typer.Option(help="--mesh: the object's mass (kg).")] = None,
    object_pose: Annotated[
        tuple[float, float, float] | None,
        typer.Option(
            help="Object on the table at x y (m, world) and yaw (deg); default: under the grasp "
            "centre of the arm's side-grasp configuration."
        ),
    ] = None,
    force: Annotated[
        bool, typer.Option(help="Force-aware closing; --no-force: open loop to q_squeeze.")
    ] = True,
    disturbance: Annotated[
        bool, typer.Option(help="After the hold, push the object along ±x, ±y, ±z.")
    ] = False,
    recording: Annotated[bool, typer.Option(help="Write the Meshcat recording.html.")] = True,
    hardware: Annotated[
        bool,
        typer.Option(
            help="Run on the scenario's hardware drivers in real time (needs --scenario with "
            "drivers, e.g. diagrams/hil.yaml; emulate: true drivers start their emulators)."
        ),
    ] = False,
    rehearse: Annotated[
        bool,
        typer.Option(
            help="--hardware: simulate the plan with the object's model first and move the "
            "robot only if that held the object."
        ),
    ] = False,
    firmer: Annotated[
        bool,
        typer.Option(
            help="--rehearse: repeat a rehearsal that dropped the object or let it slip at 2x "
            "and 4x the target force's safety factor (under the hand's ceiling and the "
            "object's fragility limit) and run at the first that held."
        ),
    ] = False,
) -> None:
    """Execute a robot grasp in simulation (or --hardware on the drivers): approach, close
    under force control, lift, hold."""
    if hardware:
        _hardware_grasp(
            grasp_file=grasp_file,
            out=out,
            scenario=scenario,
            force=force,
            rehearse=rehearse,
            firmer=firmer,
        )
        return
    from pydrake.common.schema import Transform
    from pydrake.math import RigidTransform, RollPitchYaw

    from omnidex_drake.evaluation.grasp_episode import GraspRunConfig, run_grasp
    from omnidex_drake.objects import available_objects
    from omnidex_drake.retarget.robot_grasp import RobotGrasp
    from omnidex_drake.station.scenario import ObjectConfig

    robot_grasp = RobotGrasp.load(grasp_file)
    s = _scenario(scenario, hand or (None if scenario else robot_grasp.hand), None)
    if mesh is not None:
        from omnidex_drake.objects.user_mesh import make_user_object

        if object_name is not None:
            raise ScenarioError("give --object or --mesh, not both")
        if mass is None:
            raise ScenarioError("--mesh needs --mass KG")
        user = make_user_object(
            mesh=mesh, mass_kg=mass, out_dir=out / "object", name=robot_grasp.object
        )
        console.print(
            f"{mesh}: {user.num_pieces} convex pieces, re-centred by p_OM = "
            f"{[round(v, 4) for v in user.p_OM]} m -> {user.spec_path}"
        )
        s.objects = [ObjectConfig(model=str(user.spec_path), place_at_grasp_center=True)]
        s.target_object = ""
    elif object_name is not None or scenario is None:
        name = object_name or robot_grasp.object
        if name not in available_objects():
            raise ScenarioError(
                f"--object: unknown object {name!r}; allowed values: {available_objects()}"
            )
        s.objects = [ObjectConfig(model=name, place_at_grasp_center=True)]
        s.target_object = ""
    if object_pose is not None:
        x, y, yaw = object_pose
        target = next(o for o in s.objects if o.instance_name == s.target_instance)
        target.place_at_grasp_center = False
        z = s.table.X_WT.GetDeterministicValue().translation()[2] if s.table.enabled else 0.0
        target.X_WO = Transform(RigidTransform(RollPitchYaw(0.0, 0.0, np.radians(yaw)), [x, y, z]))
    s.validate()
    meshcat = None
    if recording:
        from pydrake.geometry import Meshcat

        meshcat = Meshcat()
    outcome = run_grasp(
        scenario=s,
        grasp=robot_grasp,
        config=GraspRunConfig(force_feedback=force, disturbance=disturbance),
        out_dir=out,
        meshcat=meshcat,
        progress=True,
    )
    _report_outcome(outcome, out)


def _report_outcome(outcome, out: Path) -> None:
    """Prints a grasp outcome's summary and files; exit code 1 when it failed."""
    for line in outcome.summary_lines():
        console.print(line)
    for key, name in outcome.files.items():
        console.print(f"  {key}: {out / name}")
    if not outcome.success:
        raise typer.Exit(code=1)


def _hardware_grasp(
    *,
    grasp_file: Path,
    out: Path,
    scenario: Path | None,
    force: bool,
    rehearse: bool,
    firmer: bool,
) -> None:
    from omnidex_drake.evaluation.grasp_episode import GraspRunConfig
    from omnidex_drake.evaluation.hardware_grasp import HARDWARE_RUN_CONFIG, run_hardware_grasp
    from omnidex_drake.evaluation.pipeline import JobConfig
    from omnidex_drake.retarget.robot_grasp import RobotGrasp

    if scenario is None:
        raise ScenarioError("--hardware needs --scenario FILE with drivers (see diagrams/hil.yaml)")
    robot_grasp = RobotGrasp.load(grasp_file)
    s = load_scenario(filename=scenario)
    config = GraspRunConfig(**{**HARDWARE_RUN_CONFIG, "force_feedback": force})
    if firmer and not rehearse:
        raise ScenarioError("--firmer makes a rehearsal firmer: it needs --rehearse")
    # the job's default multipliers (pipeline.JobConfig.firmer_factors)
    factors = JobConfig().firmer_factors if firmer else []
    outcome = run_hardware_grasp(
        scenario=s,
        grasp=robot_grasp,
        config=config,
        out_dir=out,
        progress=True,
        rehearse=rehearse,
        firmer_factors=factors,
    )
    moved = outcome.final_phase != "NOT_STARTED"  # a failed rehearsal moves nothing
    if moved and all(getattr(d, "emulate", False) for d in s.drivers.values()):
        # against emulators: the same grasp on the devices' pure simulation, for comparison
        import json

        from omnidex_drake.evaluation.hardware_grasp import compare_with_device_simulation
        from omnidex_drake.hardware.hil import json_safe

        # rehearsed the same way, so that it runs at the same target force
        sim = run_hardware_grasp(
            scenario=s,
            grasp=robot_grasp,
            config=config,
            simulate_devices=True,
            rehearse=rehearse,
            firmer_factors=factors,
        )
        match = compare_with_device_simulation(hardware=outcome, simulation=sim, scenario=s)
        (out / "device_simulation.json").write_text(
            json.dumps(
                json_safe(
                    {"comparison": dataclasses.asdict(match), "simulation": dataclasses.asdict(sim)}
                ),
                indent=2,
            )
            + "\n"
        )
        console.print(
            f"  vs. the devices' pure simulation: {'matches' if match.matches else 'DIFFERS'}"
            f" (phases within {match.max_phase_time_diff_s:.3f} s, final forces within "
            f"{max(match.final_force_diff_N.values(), default=0.0):.2f} N)"
            + (f": {match.mismatch}" if match.mismatch else "")
        )
        outcome.files["device_simulation"] = "device_simulation.json"
    _report_outcome(outcome, out)


@app.command()
def perceive(
    rgb: Annotated[Path, typer.Option(help="Colour image (PNG/JPG) of the observation.")],
    depth: Annotated[Path, typer.Option(help="Depth image: 16-bit PNG × the depth scale.")],
    intrinsics: Annotated[
        Path, typer.Option(help="JSON/YAML: fx, fy, ppx, ppy, width, height, depth_scale.")
    ],
    out: Annotated[Path, typer.Option(help="Result JSON file.")],
    object_name: Annotated[
        str | None, typer.Option("--object", help="Catalogue object (its visual geometry).")
    ] = None,
    mesh: Annotated[Path | None, typer.Option(help="The object's mesh file instead.")] = None,
    mask: Annotated[
        Path | None, typer.Option(help="Object mask image (nonzero = object); default: found.")
    ] = None,
    scale: Annotated[
        bool, typer.Option(help="Estimate the mesh's metric scale with the pose.")
    ] = False,
    symmetry: Annotated[
        str | None,
        typer.Option(help="none | continuous | n-fold:N about the mesh z; default: the spec's."),
    ] = None,
) -> None:
    """Estimate the object's pose X_CO (and scale) from one RGB-D observation; write JSON."""
    import json

    import cv2

    from omnidex_drake.perception import estimate_object_pose, load_depth_png, load_intrinsics

    if (object_name is None) == (mesh is None):
        raise ValueError("give exactly one of --object or --mesh")
    K = load_intrinsics(intrinsics)
    image = cv2.imread(str(rgb), cv2.IMREAD_UNCHANGED)
    if image is None:
        raise ValueError(f"{rgb}: not a readable image")
    K.check_image(image, "colour image")
    d = load_depth_png(depth, intrinsics=K)
    m = None
    if mask is not None:
        raw = cv2.imread(str(mask), cv2.IMREAD_UNCHANGED)
        if raw is None:
            raise ValueError(f"{mask}: not a readable image")
        m = (raw[..., 0] if raw.ndim == 3 else raw) > 0
    if object_name is not None:
        from omnidex_drake.objects import load_object_spec
        from omnidex_drake.objects.visual_mesh import object_mesh

        the_mesh, sym = object_mesh(object_name), load_object_spec(object_name).symmetry
    else:
        the_mesh, sym = mesh, "none"
    estimate = estimate_object_pose(
        depth=d,
        intrinsics=K,
        mesh=the_mesh,
        mask=m,
        symmetry=symmetry or sym,
        estimate_scale=scale,
    )
    result = {"object": object_name or str(mesh), **estimate.to_json_dict()}
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2))
    p = estimate.X_CO.translation()
    console.print(
        f"X_CO translation [{p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}] m, scale {estimate.scale:.3f} "
        f"(initial {estimate.scale_initial:.3f}), fitness {estimate.fitness:.2f}, "
        f"{estimate.timings_s['total']:.2f} s → {out}"
    )


@app.command()
def run(
    out: Annotated[Path, typer.Option("--out", help="Output folder (created if missing).")] = Path(
        "out/run"
    ),
    hand: Annotated[str, typer.Option(help="Robot hand: inspire|leap|shadow.")] = "inspire",
    object_name: Annotated[
        str, typer.Option("--object", help="Catalogue object (see: omnidex list).")
    ] = "can",
    mesh: Annotated[
        Path | None,
        typer.Option(help="Your own object mesh (metres) instead; needs --mass."),
    ] = None,
    mass: Annotated[float | None, typer.Option(help="--mesh: the object's mass (kg).")] = None,
    prompt: Annotated[
        str, typer.Option(help='Text prompt, e.g. "hand me the mug"; default: pick up the object.')
    ] = "",
    point: Annotated[
        tuple[float, float] | None,
        typer.Option(help="Point prompt: the pixel U V of the camera image to grasp at."),
    ] = None,
    mask: Annotated[
        Path | None, typer.Option(help="Mask prompt: a PNG of the camera image's size.")
    ] = None,
    demo: Annotated[
        Path | None, typer.Option(help="One-shot demo: a human hand JSON in the object frame.")
    ] = None,
    task: Annotated[str, typer.Option(help="Override the task the prompt implies.")] = "",
    object_pose: Annotated[
        tuple[float, float, float] | None,
        typer.Option(help="Object on the table at x y (m, world) and yaw (deg)."),
    ] = None,
    force: Annotated[bool, typer.Option(help="--no-force: the 'w/o force' ablation.")] = True,
    transfer: Annotated[
        bool, typer.Option(help="--no-transfer: the 'w/o transfer' ablation.")
    ] = True,
    hallucinate: Annotated[
        bool, typer.Option(help="The offline generator moves the object (3 cm, 20°).")
    ] = False,
    seed: Annotated[int, typer.Option(help="Seed of the depth noise and the hallucination.")] = 0,
    rehearsals: Annotated[
        int,
        typer.Option(
            help="Grasps that may be rehearsed on the model of the scene before one runs "
            "(0: off, the paper's method)."
        ),
    ] = 20,
    firmer: _FirmerOption = True,
    recording: Annotated[bool, typer.Option(help="Write the Meshcat recording.html.")] = True,
) -> None:
    """The main job: prompt + RGB-D observation → human grasp → perception → transfer →
    retargeting → force-aware execution in simulation; writes outcome.json and summary.md."""
    from omnidex_drake.evaluation.pipeline import JobConfig, run_job

    config = JobConfig(
        hand=hand,
        object=object_name,
        mesh=str(mesh) if mesh else "",
        mass_kg=mass or 0.0,
        prompt=prompt,
        point=list(point) if point else [],
        mask=str(mask) if mask else "",
        demo=str(demo) if demo else "",
        task=task,
        object_pose=list(object_pose) if object_pose else [],
        transfer=transfer,
        force_feedback=force,
        seed=seed,
        rehearsals=rehearsals,
    )
    if not firmer:
        config.firmer_factors = []
    config.source.hallucination.enabled = hallucinate
    config.source.hallucination.seed = seed
    meshcat = None
    if recording:
        from pydrake.geometry import Meshcat

        meshcat = Meshcat()
    report = run_job(config=config, out_dir=out, meshcat=meshcat, progress=True, log=console.print)
    for line in report.summary_lines():
        console.print(line)
    for key, name in report.files.items():
        console.print(f"  {key}: {out / name}")
    if not report.success:
        raise typer.Exit(code=1)


def _names(values: list[str] | None) -> list[str]:
    """Repeated and comma-separated option values as one list ("a,b" -c → [a, b, c])."""
    return [v.strip() for value in values or [] for v in value.split(",") if v.strip()]


@app.command("eval")
def evaluate(
    out: Annotated[Path, typer.Option("--out", help="Output folder (created if missing).")] = Path(
        "out/eval"
    ),
    hand: Annotated[
        list[str] | None,
        typer.Option(help="Hands (repeat or comma list); default: inspire, leap, shadow."),
    ] = None,
    task: Annotated[
        list[str] | None,
        typer.Option(
            help="Tasks (repeat or comma list) of: semantic, region_point, clutter, handover, "
            "one_shot, fragile; default: all six."
        ),
    ] = None,
    object_name: Annotated[
        list[str] | None,
        typer.Option("--object", help="Only trials of these objects (repeat or comma list)."),
    ] = None,
    trial_name: Annotated[
        list[str] | None,
        typer.Option(
            "--trial",
            help="Only the suite trials of these names, e.g. can_point (repeat or comma list; "
            "omnidex eval --list-trials shows them).",
        ),
    ] = None,
    variants: Annotated[
        str, typer.Option(help="Method variants, a comma list of: full, no_force, no_transfer.")
    ] = "full,no_force,no_transfer",
    trials: Annotated[int, typer.Option(help="Repetitions of each trial (own seeds).")] = 1,
    processes: Annotated[int, typer.Option(help="Worker processes running trials.")] = 2,
    seed: Annotated[int, typer.Option(help="Base seed of the trials' seeds.")] = 0,
    rehearsals: Annotated[
        int,
        typer.Option(
            help="Grasps a job may rehearse on its model of the scene before one runs "
            "(0: off, the paper's method)."
        ),
    ] = 20,
    firmer: _FirmerOption = True,
    quick: Annotated[
        bool,
        typer.Option(help="A representative subset: the first trial of each task, one hand."),
    ] = False,
    list_trials: Annotated[
        bool, typer.Option("--list-trials", help="Print the suite's trials and exit.")
    ] = False,
) -> None:
    """The six-task evaluation (the paper's Table III) with the "w/o force" and "w/o transfer"
    ablations; writes results.csv, results.md and plots."""
    from omnidex_drake.evaluation.six_task_report import table_iii
    from omnidex_drake.evaluation.six_tasks import EvalConfig, run_evaluation, six_task_suite

    if list_trials:
        from rich.table import Table

        table = Table("task", "trial", "object", "prompt")
        for task_name, specs in six_task_suite().items():
            for t in specs:
                table.add_row(task_name, t.name, t.object, t.prompt)
        console.print(table)
        return

    hands = _names(hand)
    config = EvalConfig(
        tasks=_names(task),
        objects=_names(object_name),
        trial_names=_names(trial_name),
        variants=_names([variants]),
        trials=trials,
        processes=processes,
        seed=seed,
        quick=quick,
        rehearsals=rehearsals,
    )
    if not firmer:
        config.firmer_factors = []
    if hands:
        config.hands = hands
    elif quick:
        config.hands = ["inspire"]
    rows = run_evaluation(config=config, out_dir=out, progress=True)
    for line in table_iii(rows):
        console.print(line, markup=False, highlight=False, soft_wrap=True)
    ok = sum(bool(r["success"]) for r in rows)
    errors = sum(bool(r["error"]) for r in rows)
    console.print(f"{len(rows)} trials, {ok} successes, {errors} errors")
    for name in ("results.csv", "results.md", "success_by_task.png", "intent_by_task.png"):
        console.print(f"  {out / name}")


@app.command()
def hil(
    out: OutOpt,
    transport: Annotated[
        str, typer.Option(help="serial | modbus-rtu | modbus-tcp | can")
    ] = "serial",
    inject: Annotated[
        str,
        typer.Option(
            help="A device fault to inject mid-grasp: no-reply, late-reply, corrupt-checksum, "
            "truncated-reply, wrong-id, error-bits, stalled-actuator; empty: none."
        ),
    ] = "",
) -> None:
    """Hardware-in-the-loop: the force-aware closing against the Inspire emulator over a real
    transport, in real time; writes outcome.json (loop rate, faults, safe-state latency,
    commands beyond limits) and forces.png."""
    from omnidex_drake.hardware.hil import hil_command

    code = hil_command(transport=transport, inject=inject, out=out)
    if code:
        raise typer.Exit(code=code)


@app.command("list")
def list_models() -> None:
    """List the arms, hands and objects the scenarios can name."""
    from omnidex_drake.arms import available_arms
    from omnidex_drake.hands import available_hands
    from omnidex_drake.objects import available_objects, load_object_spec

    console.print(f"arms:    {', '.join(available_arms())}")
    console.print(f"hands:   {', '.join(available_hands())}")
    table = Table(title="objects")
    for col in ("name", "category", "mass (kg)", "friction", "fragility (N)", "parts"):
        table.add_column(col)
    for name in available_objects():
        o = load_object_spec(name)
        frag = "-" if o.fragility_limit_N is None else f"{o.fragility_limit_N:g}"
        parts = ", ".join(p.name for p in o.parts)
        table.add_row(name, o.category, f"{o.mass_kg:g}", f"{o.friction:g}", frag, parts)
    console.print(table)


def main() -> None:
    """Entry point of the ``omnidex`` console script."""
    try:
        app()
    except (ScenarioError, FileNotFoundError, ValueError, ServiceError) as e:
        Console(stderr=True).print(f"[bold red]error:[/] {e}")
        sys.exit(2)


if __name__ == "__main__":
    main()
