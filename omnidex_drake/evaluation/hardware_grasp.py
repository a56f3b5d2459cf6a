"""One force-aware grasp on the hardware station: ``omnidex grasp --hardware``.

``run_hardware_grasp`` checks the grasp against the scenario before anything moves, opens the
station on the scenario's drivers (``make_station(scenario, hardware=True)``; where a driver
says ``emulate: true`` its device emulator is started, and an emulated Inspire hand's virtual
object is put where the grasp's fingers touch, q_grasp), reads where the arm is, plans the
arm motion from there (``plan_episode``: the same planning as the simulated run, with the
object where the scenario, or ``X_WO_planned``, puts it), and runs the same execution
diagram as the simulation (``build_execution_diagram`` with the hardware station) in real
time until the sequencer ends or the hand driver reports a fault; the devices are closed at
the end whatever happens.

The outcome (``HardwareGraspOutcome``, ``outcome.json``) holds what hardware can tell: the
phases reached, per-finger forces (max, final, locked), the faults and whether the safe state
was reached, the hand driver's achieved loop rate beside its theoretical one, and, against an
emulated hand, every command element beyond the limits that reached it. The object's lift
cannot be measured by the station (no object pose on hardware); success means the sequence
reached DONE with no fault and no command beyond limits. ``forces.png`` and ``joints.png``
are the same plots as in simulation.
"""

import dataclasses as dc
import gc
import json
import math
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform
from pydrake.systems.analysis import Simulator
from rich.progress import Progress

from omnidex_drake.evaluation.grasp_episode import (
    GraspInputError,
    GraspRunConfig,
    build_execution_diagram,
    check_grasp,
    plan_episode,
    preshape_schedule,
)
from omnidex_drake.evaluation.rehearsal import rehearse_firmer, rehearse_plan
from omnidex_drake.hands import load_hand_spec
from omnidex_drake.hardware.hil import json_safe
from omnidex_drake.hardware.inspire_registers import InspireCodec
from omnidex_drake.retarget.robot_grasp import RobotGrasp
from omnidex_drake.station import Scenario
from omnidex_drake.station.emulated_station import EmulatedStation, make_emulated_station
from omnidex_drake.station.hardware_station import (
    HardwareStation,
    make_hardware_station,
    required_drivers,
)
from omnidex_drake.systems import Phase

# The run checks the phase and the hand driver's faults this often (s of sim time): the
# resolution of the phase times.
_CHUNK_S = 0.01

HARDWARE_RUN_CONFIG = dict(hold_at="measured", close_time=2.4)
"""``GraspRunConfig`` settings ``omnidex grasp --hardware`` uses: the hand's force is known
once per poll (20-40 ms over its links, against the simulation's 5 ms), so a locked finger
holds where its force was read ("measured", as the HIL grasp does), and the fingers close half
as fast as in simulation, which halves how far they travel between two readings (the 2.4 s of
fragile objects in the main job)."""


@dc.dataclass(kw_only=True)
class HardwareGraspOutcome:
    """One grasp on the hardware station (module docstring)."""

    success: bool
    # Why it failed ("" on success): the sequencer's failure phase, "ik_infeasible: ...",
    # "hand fault: ...", "did not finish ...", "... beyond the limits ...".
    failure: str
    hand: str
    object: str
    force_feedback: bool
    # Which drivers ran against emulators ("arm", "hand", camera names).
    emulated: list[str]
    final_phase: str
    phase_times_s: dict[str, float]
    target_force_N: dict[str, float]
    max_finger_force_N: dict[str, float]
    final_finger_force_N: dict[str, float]
    locked_fingers: list[str]
    # The hand driver's fault reasons, whether it commanded the safe state, and the arm stop.
    faults: list[str]
    safe_state_reached: bool
    arm_stopped: bool
    # The hand driver's achieved updates per wall second, and 1 / its period.
    loop_rate_hz: float
    theoretical_rate_hz: float
    # ANGLE_SET / FORCE_SET elements beyond their limits that reached an emulated hand (None
    # against a real one: only the emulator sees every frame).
    commands_beyond_limits: int | None
    # Per finger, the fastest rise of its force while closing (N/s): how much force one poll
    # period of closing adds (compare_with_device_simulation's tolerance).
    closing_force_rate_N_per_s: dict[str, float]
    planning_time_s: float
    sim_time_s: float
    wall_time_s: float
    real_time_factor: float
    files: dict[str, str] = dc.field(default_factory=dict)
    # With ``rehearse``: what the plan's rehearsal in simulation did ("held (lift ...)");
    # "" when it was not rehearsed.
    rehearsal: str = ""

    def summary_lines(self) -> list[str]:
        """A short human-readable summary."""
        forces = ", ".join(f"{k} {v:.1f}" for k, v in self.max_finger_force_N.items())
        lines = [
            f"{'SUCCESS' if self.success else 'FAILED'}: {self.hand} grasping the {self.object} "
            f"on hardware ({', '.join(self.emulated) or 'nothing'} emulated), final phase "
            f"{self.final_phase}" + (f" ({self.failure})" if self.failure else ""),
            f"  max finger force (N): {forces}; locked: {', '.join(self.locked_fingers) or '-'}",
            f"  hand loop {self.loop_rate_hz:.1f} Hz of {self.theoretical_rate_hz:.1f} Hz, "
            f"real-time factor {self.real_time_factor:.2f}, commands beyond limits: "
            f"{'n/a' if self.commands_beyond_limits is None else self.commands_beyond_limits}",
        ]
        if self.faults:
            lines.append(
                f"  faults: {'; '.join(self.faults)} (safe state "
                f"{'reached' if self.safe_state_reached else 'NOT reached'}, arm "
                f"{'stopped' if self.arm_stopped else 'not stopped'})"
            )
        return lines

    def save(self, path: Path) -> None:
        Path(path).write_text(json.dumps(json_safe(dc.asdict(self)), indent=2) + "\n")


def run_hardware_grasp(
    *,
    scenario: Scenario,
    grasp: RobotGrasp,
    config: GraspRunConfig | None = None,
    out_dir: Path | None = None,
    X_WO_planned: RigidTransform | None = None,
    progress: bool = False,
    simulate_devices: bool = False,
    rehearse: bool = False,
    firmer_factors: Sequence[float] = (),
) -> HardwareGraspOutcome:
    """Executes ``grasp`` on the scenario's hardware station (module docstring); with
    ``simulate_devices`` on its pure-simulation twin instead (``station/emulated_station.py``:
    the emulators' device models in sim time, no links, not in real time). With
    ``rehearse`` the plan is first simulated with the object's model at ``X_WO_planned``
    (``rehearsal.rehearse_plan``) and the devices get no motion unless it held the object;
    with ``firmer_factors`` as well, a rehearsal that dropped the object or let it slip is
    repeated with the target force's safety factor times each in turn
    (``rehearsal.rehearse_firmer``; F_target stays under the hand's ceiling and a fragile
    object's limit) and the devices run the plan at the first force that held.

    Raises:
        GraspInputError: a grasp that does not fit the scenario (before anything opens).
        ScenarioError: missing or unfitting driver configs.
        HardwareError: a device that cannot be opened.
    """
    config = config or GraspRunConfig()
    scenario.validate()
    check_grasp(grasp, scenario)
    if config.disturbance:
        raise GraspInputError("the disturbance test is simulation-only (it pushes the object)")
    spec = load_hand_spec(scenario.hand.model)
    required_drivers(scenario)
    # the station renders no image for the grasp: leave the cameras out
    bare = dc.replace(
        scenario,
        cameras={},
        drivers={k: v for k, v in scenario.drivers.items() if k not in scenario.cameras},
    )
    q_contact = np.asarray(grasp.actuators_grasp, float)
    make = make_emulated_station if simulate_devices else make_hardware_station
    with make(bare, hand_contact=q_contact) as station:
        q_arm, _, _ = station.arm_device.read_joint_state()
        plan = plan_episode(
            scenario=bare,
            grasp=grasp,
            config=config,
            X_WO_planned=X_WO_planned,
            q_arm_current=q_arm,
        )
        emulated = [
            k for k, d in bare.drivers.items() if simulate_devices or getattr(d, "emulate", False)
        ]
        rehearsal = None
        if rehearse and plan.motion is not None:
            rehearsal = rehearse_plan(
                plan=plan, grasp=grasp, config=config, X_WO_believed=X_WO_planned
            )
            if firmer_factors:
                rehearsal = rehearse_firmer(
                    rehearsal=rehearsal,
                    grasp=grasp,
                    factors=list(firmer_factors),
                    X_WO_believed=X_WO_planned,
                )
            if rehearsal.held:  # the plan and settings that held, firmer ones included
                plan, config = rehearsal.plan, rehearsal.config
        if plan.motion is None or (rehearsal is not None and not rehearsal.held):
            outcome = _no_motion(plan=plan, spec=spec, station=station, emulated=emulated)
            if rehearsal is not None:
                outcome.failure = f"rehearsal did not hold the object: {rehearsal.summary()}"
                outcome.final_phase = "NOT_STARTED"
                outcome.phase_times_s = {}
        else:
            outcome = _execute(
                plan=plan,
                grasp=grasp,
                station=station,
                config=config,
                emulated=emulated,
                out_dir=out_dir,
                progress=progress,
            )
    if rehearsal is not None:
        outcome.rehearsal = rehearsal.summary()
    if out_dir is not None:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        outcome.files["outcome"] = "outcome.json"
        outcome.save(Path(out_dir) / "outcome.json")
    return outcome


def _no_motion(
    *, plan, spec, station: HardwareStation | EmulatedStation, emulated
) -> HardwareGraspOutcome:
    zero = {f: 0.0 for f in spec.finger_names}
    period = station.hand_period_s
    return HardwareGraspOutcome(
        success=False,
        failure=plan.failure,
        hand=spec.name,
        object=plan.base["object"],
        force_feedback=plan.base["force_feedback"],
        emulated=emulated,
        final_phase=Phase.FAILED_IK.name,
        phase_times_s={Phase.FAILED_IK.name: 0.0},
        target_force_N=plan.forces,
        max_finger_force_N=zero,
        final_finger_force_N=dict(zero),
        locked_fingers=[],
        faults=[],
        safe_state_reached=False,
        arm_stopped=False,
        loop_rate_hz=math.nan,
        theoretical_rate_hz=1.0 / period,
        commands_beyond_limits=_beyond_limits(station),
        closing_force_rate_N_per_s=dict(zero),
        planning_time_s=plan.base["planning_time_s"],
        sim_time_s=0.0,
        wall_time_s=0.0,
        real_time_factor=0.0,
    )


def _beyond_limits(station: HardwareStation | EmulatedStation) -> int | None:
    emulator = getattr(getattr(station, "devices", None), "hand_emulator", None)
    if emulator is None:  # a real hand, or the device simulation: no frames to check
        return None
    codec = InspireCodec(spec=station.devices.hand.spec)
    ceiling = station.force_ceiling_n
    return emulator.commands_beyond_limits(
        ceiling_raw=codec.force_limits_to_raw(forces_n=ceiling).raw
    )


def _execute(*, plan, grasp, station, config, emulated, out_dir, progress):
    spec = load_hand_spec(plan.scenario.hand.model)
    motion = plan.motion
    parts = build_execution_diagram(
        scenario=plan.scenario,
        grasp=grasp,
        segments={seg.name: seg.trajectory for seg in motion.segments},
        q_arm_initial=motion.approach.waypoints[0],
        forces=plan.forces,
        config=config,
        preshape=preshape_schedule(motion),
        station=station,
    )
    diagram, sequencer, controller = parts.diagram, parts.sequencer, parts.controller
    # the hand driver on hardware; None on the device simulation (no link, no driver faults)
    driver = getattr(station, "hand_driver", None)
    simulator = Simulator(diagram)
    simulator.set_target_realtime_rate(1.0 if driver is not None else 0.0)
    context = simulator.get_mutable_context()
    cfg = config.sequencer
    horizon = (
        motion.duration + cfg.open_time + cfg.close_timeout + cfg.hold_time + cfg.arrive_timeout
    )
    gc.collect()  # no collector pause inside the real-time loop
    simulator.Initialize()
    seq_context = sequencer.GetMyContextFromRoot(context)
    hand_context = driver.GetMyContextFromRoot(context) if driver is not None else None
    arm_context = station.arm_driver.GetMyContextFromRoot(context)
    phase_times = {Phase.MOVE_TO_PREGRASP.name: 0.0}
    failure = ""
    wall0 = time.perf_counter()
    with Progress(disable=not progress, transient=True) as bar:
        task = bar.add_task("grasp on hardware", total=horizon)
        while context.get_time() < horizon - 1e-9:
            simulator.AdvanceTo(min(horizon, context.get_time() + _CHUNK_S))
            bar.update(task, completed=context.get_time())
            phase = sequencer.phase(seq_context)
            if phase.name not in phase_times:
                phase_times[phase.name] = round(float(context.get_time()), 4)
            status = driver.status(hand_context) if driver is not None else None
            if status is not None and status.fault:
                failure = f"hand fault: {status.reason}"
                # a few periods more: the safe command reaches the hand, the arm has stopped
                simulator.AdvanceTo(context.get_time() + 3 * station.hand_period_s)
                break
            if phase.terminal:
                break
    wall = time.perf_counter() - wall0
    final = sequencer.phase(seq_context)
    status = driver.status(hand_context) if driver is not None else None
    force_log = parts.force_log.FindLog(context)
    f_data = force_log.data()
    fingers = spec.finger_names
    f_max = f_data.max(axis=1) if f_data.size else np.zeros(len(fingers))
    f_final = station.GetOutputPort(f"{plan.scenario.hand.name}.force_measured").Eval(
        station.GetMyContextFromRoot(context)
    )
    rate = _closing_force_rate(force_log, phase_times)
    locked = controller.GetOutputPort("locked").Eval(controller.GetMyContextFromRoot(context))
    beyond = _beyond_limits(station)
    if not failure and final.failed:
        failure = final.name.lower()
    if not failure and final is not Phase.DONE:
        failure = f"did not finish in {horizon:.1f} s (phase {final.name})"
    if beyond:
        failure = f"{beyond} command element(s) beyond the limits reached the hand" + (
            f"; {failure}" if failure else ""
        )
    sim_time = float(context.get_time())
    outcome = HardwareGraspOutcome(
        success=not failure,
        failure=failure,
        hand=spec.name,
        object=grasp.object,
        force_feedback=config.force_feedback,
        emulated=emulated,
        final_phase=final.name,
        phase_times_s=phase_times,
        target_force_N=plan.forces,
        max_finger_force_N={f: float(v) for f, v in zip(fingers, f_max, strict=True)},
        final_finger_force_N={f: float(v) for f, v in zip(fingers, f_final, strict=True)},
        locked_fingers=[f for f, v in zip(fingers, locked, strict=True) if v > 0.5],
        faults=[status.reason] if status is not None and status.reason else [],
        safe_state_reached=bool(
            status is not None and status.fault and math.isfinite(status.safe_wall_time)
        ),
        arm_stopped=station.arm_driver.stopped(arm_context),
        loop_rate_hz=float(status.loop_rate_hz) if status is not None else math.nan,
        theoretical_rate_hz=1.0 / station.hand_period_s,
        closing_force_rate_N_per_s={f: float(v) for f, v in zip(fingers, rate, strict=True)},
        commands_beyond_limits=beyond,
        planning_time_s=plan.base["planning_time_s"],
        sim_time_s=sim_time,
        wall_time_s=wall,
        real_time_factor=sim_time / wall if wall > 0 else math.inf,
    )
    if out_dir is not None:
        _write_plots(Path(out_dir), outcome=outcome, parts=parts, context=context, spec=spec)
    return outcome


def _closing_force_rate(log, phase_times: dict[str, float]) -> np.ndarray:
    """Per finger, the fastest rise of the logged force (N/s) from the start of CLOSE to the
    start of LIFT (or the end)."""
    t, f = log.sample_times(), log.data()
    start = phase_times.get(Phase.CLOSE.name)
    if start is None or t.size < 2:
        return np.zeros(f.shape[0])
    end = phase_times.get(Phase.LIFT.name, t[-1])
    keep = (t[1:] >= start) & (t[1:] <= end)
    if not np.any(keep):
        return np.zeros(f.shape[0])
    return np.max(np.diff(f, axis=1)[:, keep] / np.diff(t)[keep], axis=1).clip(min=0.0)


def _write_plots(out_dir: Path, *, outcome, parts, context, spec) -> None:
    from omnidex_drake.evaluation.plots import plot_finger_forces, plot_joint_tracking

    out_dir.mkdir(parents=True, exist_ok=True)
    force_log = parts.force_log.FindLog(context)
    q_log, cmd_log = parts.q_log.FindLog(context), parts.cmd_log.FindLog(context)
    plot_finger_forces(
        times=force_log.sample_times(),
        forces=force_log.data(),
        finger_names=spec.finger_names,
        limits=outcome.target_force_N if outcome.force_feedback else None,
        path=out_dir / "forces.png",
        title=f"{outcome.hand} on hardware ({', '.join(outcome.emulated) or 'no'} emulated): "
        "finger forces (dashed: F_target)",
        phases=outcome.phase_times_s,
    )
    plot_joint_tracking(
        times=q_log.sample_times(),
        commanded=cmd_log.data(),
        measured=q_log.data(),
        joint_names=spec.actuator_names,
        path=out_dir / "joints.png",
    )
    outcome.files.update(forces="forces.png", joints="joints.png")


@dc.dataclass(kw_only=True)
class DeviceSimComparison:
    """A grasp on the hardware station against the same grasp on its pure-simulation twin
    (``compare_with_device_simulation``); per-finger values keyed by finger name."""

    # Both runs went through the same phases (and ended in the same one).
    same_phases: bool
    # Largest |hardware − simulation| phase start time (s), and its tolerance: one arm period
    # (the sequencer sees the arm arrive at the arm driver's updates) plus one hand period (a
    # lock shows one poll later or earlier) plus the run's phase-check resolution.
    max_phase_time_diff_s: float
    phase_time_tolerance_s: float
    # |hardware − simulation| final and peak finger force (N), and the tolerance per finger:
    # the force one hand period of closing adds at the simulation's fastest force rise (a
    # poll that lands one period earlier or later locks the finger that much lower or
    # higher).
    final_force_diff_N: dict[str, float]
    max_force_diff_N: dict[str, float]
    force_tolerance_N: dict[str, float]
    # Both runs locked the same fingers.
    same_locked_fingers: bool
    matches: bool
    mismatch: str


def compare_with_device_simulation(
    *, hardware: HardwareGraspOutcome, simulation: HardwareGraspOutcome, scenario: Scenario
) -> DeviceSimComparison:
    """Compares a run of ``run_hardware_grasp`` with ``simulate_devices=True`` run of the same
    grasp and scenario (``DeviceSimComparison`` states the tolerances)."""
    hand_cfg, arm_cfg = required_drivers(scenario)
    hand_period = hand_cfg.driver.period_s
    problems = []
    same_phases = list(hardware.phase_times_s) == list(simulation.phase_times_s)
    if not same_phases:
        problems.append(
            f"phases {list(hardware.phase_times_s)} against {list(simulation.phase_times_s)}"
        )
    common = [k for k in hardware.phase_times_s if k in simulation.phase_times_s]
    dt = max(
        (abs(hardware.phase_times_s[k] - simulation.phase_times_s[k]) for k in common),
        default=0.0,
    )
    dt_tol = arm_cfg.period_s + hand_period + _CHUNK_S + 1e-9
    if dt > dt_tol:
        problems.append(f"a phase starts {dt:.3f} s apart (tolerance {dt_tol:.3f} s)")
    tol, d_final, d_max = {}, {}, {}
    for f, rate in simulation.closing_force_rate_N_per_s.items():
        tol[f] = rate * hand_period + 1e-6
        d_final[f] = abs(hardware.final_finger_force_N[f] - simulation.final_finger_force_N[f])
        d_max[f] = abs(hardware.max_finger_force_N[f] - simulation.max_finger_force_N[f])
        if d_final[f] > tol[f] or d_max[f] > tol[f]:
            problems.append(
                f"{f}: force off by {max(d_final[f], d_max[f]):.2f} N (tolerance {tol[f]:.2f} N)"
            )
    same_locked = sorted(hardware.locked_fingers) == sorted(simulation.locked_fingers)
    if not same_locked:
        problems.append(
            f"locked {sorted(hardware.locked_fingers)} against {sorted(simulation.locked_fingers)}"
        )
    return DeviceSimComparison(
        same_phases=same_phases,
        max_phase_time_diff_s=float(dt),
        phase_time_tolerance_s=float(dt_tol),
        final_force_diff_N=d_final,
        max_force_diff_N=d_max,
        force_tolerance_N=tol,
        same_locked_fingers=same_locked,
        matches=not problems,
        mismatch="; ".join(problems),
    )
