"""The standard hardware-in-the-loop grasp (issue 7, item 5): the force-aware hand controller
against the emulated Inspire hand over one of its transports, in real time.

``run_hil_grasp`` starts an ``InspireEmulator`` serving one link, with a virtual object that
every finger touches half-way between open and closed (``contact_angle_for``; the thumb
rotation touches nothing), and builds::

    ConstantVectorSource(Phase.CLOSE) ──► phase
    ForceAwareHandController.position ──────► <hand>.position
    ConstantVectorSource(force ceiling) ───► <hand>.force_limit   InspireHandDriverSystem
    <hand>.position_measured ──► ForceAwareHandController.position_measured
    <hand>.force_measured ─────► ForceAwareHandController.force_measured

wired as ``evaluation/grasp_episode.py`` wires the controller to the simulated station (the same
port names; the sequencer is replaced by a constant CLOSE phase, so the fingers close from
q_pre = open to q_squeeze = closed, each locking at F_target, paper Eq. 3). The diagram runs at
real-time rate 1 for ``duration_s``; when ``inject`` names a fault it is injected through the
emulator at ``fault_time_s`` (sim time, from the simulator's monitor, which runs right after
an update; the wall time of the injection is recorded). After the run the link faults are
cleared and a few more periods run, so that a safe command lost on a dead link reaches the
device once it answers again.

``run_sim_grasp`` runs the same grasp (the same controller, force ceiling, virtual object, period
and duration, built by the same code) with ``EmulatedHandSystem``, the emulator's device model
on sim time, in place of driver + transport + emulator: no link, no wall clock, as fast as the
CPU allows, deterministic. ``compare_hil_to_sim`` compares the two runs' logged finger forces,
positions and lock times sample by sample (``SimComparison``; the tolerances ``SIM_MATCH_*``
are derived below); a clean ``run_hil_grasp`` with ``compare_with_sim`` does so itself.

The outcome (``HilOutcome``, also ``outcome.json`` and ``forces.png`` in ``out_dir``):

* ``success``: without a fault, every finger locked with its final force in its band
  (``final_force_band_n``: from F_target − ``force_tolerance_n`` to F_target +
  ``force_tolerance_n`` + one period of closing's force, the latency allowance of the
  comparison below: a finger locks at the first reading at or above F_target, and a reading
  taken a period late, as a loaded real-time loop can, holds one period's step higher) and no
  fault; with an injected fault, the safe state
  commanded within two control periods of the fault (for a stalled actuator, of the moment
  the device reports it, ``stall_detect_s`` after the stall began); and in both cases
  ``commands_beyond_limits == 0``;
* ``loop_rate_hz`` (the driver's updates per wall second) beside ``theoretical_rate_hz``
  (1 / period);
* ``faults`` (the driver's fault reasons), ``safe_state_reached``, ``safe_state_latency_ms``
  (fault → safe command, wall clock);
* ``commands_beyond_limits``: every ANGLE_SET and FORCE_SET element the emulator received (each
  frame it logged, applied or not) outside its register's range, or a FORCE_SET above the
  configured force ceiling;
* ``sim_comparison`` (``SimComparison`` as a dict) and ``matches_sim``: a clean run against the
  pure simulation; an empty dict and None when not compared (a fault was injected, or
  ``compare_with_sim`` is off). ``success`` does not depend on them.

``hil_command`` is the ``omnidex hil`` command (exit 0 success, 1 failure, 2 bad input).
"""

import dataclasses as dc
import gc
import json
import math
import time
from pathlib import Path

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, EventStatus
from pydrake.systems.primitives import ConstantVectorSource, LogVectorOutput, VectorLogSink

from omnidex_drake.hands.spec import HandSpec, load_hand_spec
from omnidex_drake.hardware.emulated_hand_system import (
    EmulatedHandSystem,
    EmulatedHandSystemConfig,
)
from omnidex_drake.hardware.inspire_emulator import (
    TRANSPORTS,
    EmulatedHandConfig,
    Fault,
    InspireEmulator,
    InspireEmulatorConfig,
    contact_angle_for,
)
from omnidex_drake.hardware.inspire_registers import (
    ErrorBit,
    InspireCodec,
    grams_to_newtons,
)
from omnidex_drake.hardware.inspire_system import InspireHandDriverConfig, InspireHandDriverSystem
from omnidex_drake.hardware.inspire_transports import InspireHand, make_transport
from omnidex_drake.systems.force_aware_controller import ForceAwareHandController
from omnidex_drake.systems.grasp_phase import Phase

DEVICE_FAULTS = ("error-bits", "stalled-actuator")
"""Faults set on the emulated hand itself (not on the link)."""

FAULTS = tuple(f.value.replace(" ", "-") for f in Fault) + DEVICE_FAULTS
"""The fault names ``HilConfig.inject`` accepts (spaces or underscores also accepted)."""

DEFAULT_TIMEOUT_S = {"serial": 0.015, "modbus-rtu": 0.03, "modbus-tcp": 0.03, "can": 0.03}
"""Per-link transaction timeout (s), sized for fault detection at the 40 ms period: below the
period, so a lost reply is known in the same update. On a loaded machine the in-process
emulator can answer later than this; clean runs there set ``HilConfig.timeout_s``, ``retries``
and ``stale_periods`` higher (tests/emulator_links.py)."""

# ---- how closely a clean HIL run must follow the pure simulation (compare_hil_to_sim) ---------
#
# Both runs are the same diagram on the same sim-time grid, and the device model is the same
# code; what differs is *when* the device is read relative to the command it was sent. In the
# pure simulation an update writes ANGLE_SET and polls at one sim instant, so each poll shows
# the previous command, reached. Over a link the poll comes a transaction or more after the
# write, with the actuator already moving toward the new command (the emulated actuator covers
# a period's step in ~8 ms at SPEED_SET 1000); and when the real-time loop runs an update late
# and the next one at once to catch up, the poll may come before the previous command was
# reached. Either way the device stands between the previous and the new command: within one
# period of commanded motion of the simulated reading.

SIM_MATCH_LATENCY_PERIODS = 1.0
"""Position tolerance, in periods of commanded motion ((upper − lower) · period / close_time
per actuator): the HIL poll may come up to one period of motion ahead of, or behind, the
simulated one (the comment above)."""

SIM_MATCH_LOCK_PERIODS = 1.0
"""Lock-time tolerance, in periods: a finger locks at the first update whose force reading is at
or above F_target, so a reading up to one period of motion off moves that update by at most one
period. A finger that locks one period apart then also holds a position up to one more period of
motion apart (it locks where it is read), so the position tolerance adds this to
``SIM_MATCH_LATENCY_PERIODS`` once the first of the two runs has locked the finger."""

SIM_MATCH_QUANTIZATION_COUNTS = 2.0
"""Added to the position tolerance, in ANGLE counts: ANGLE_SET and ANGLE_ACT are whole counts,
rounded once on each side of the comparison."""

# Force tolerance: the only force is the virtual object's spring, stiffness · (contact − ANGLE),
# so a position within Δ counts of the simulated one has a force within stiffness · Δ of it
# (FORCE_ACT's rounding to whole grams, 5 mN, is inside the quantization counts); the tolerance
# is the position tolerance in counts times EmulatedHandConfig.stiffness_g_per_count.


def normalize_fault(*, name: str) -> str:
    """``name`` as one of ``FAULTS`` ("" stays ""); ValueError naming the allowed values."""
    key = name.strip().lower().replace("_", "-").replace(" ", "-")
    if key and key not in FAULTS:
        raise ValueError(f"unknown fault {name!r}; one of: {', '.join(FAULTS)}")
    return key


@dc.dataclass(kw_only=True)
class HilConfig:
    """The standard HIL grasp."""

    # Link to the emulated hand: "serial", "modbus-rtu", "modbus-tcp" or "can".
    transport: str = "serial"
    # Fault to inject (FAULTS: "no-reply", "error-bits", ...); "" = a clean run.
    inject: str = ""
    # Sim time (s) at which the fault is injected: while every finger is still closing.
    fault_time_s: float = 0.6
    # Control and polling period (s) of the controller and the driver.
    period_s: float = 0.04
    # Transaction timeout (s) of the link; 0 = DEFAULT_TIMEOUT_S of the transport.
    timeout_s: float = 0.0
    # Retries of a failed transaction before it is a fault (the link's own retries).
    retries: int = 0
    # Stale data: successive successful polls this many periods apart (wall time) is a fault
    # (InspireHandDriverConfig.stale_periods).
    stale_periods: int = 2
    # Real-time run length (s).
    duration_s: float = 2.4
    # Per-finger force target F_target (N), one value for every finger.
    target_force_n: float = 4.0
    # Seconds the controller's reference takes from open to closed (the object is half-way).
    close_time_s: float = 3.0
    # Per-actuator force ceiling (N): the controller's hand.force_limit and the driver's
    # force_ceiling_n (FORCE_SET is never written above it).
    force_ceiling_n: float = 6.0
    # A locked finger's final force must lie within this of F_target (N), plus above it one
    # period of closing's force (the latency allowance; module docstring, ``success``).
    force_tolerance_n: float = 1.5
    # Where the virtual object sits, as the share of the way open → closed (0..1).
    contact_fraction: float = 0.5
    # What the hand does on a fault: "hold" or "open".
    safe_action: str = "hold"
    # Device index (0 little .. 5 thumb rotation) that gets the error bits or the stall.
    fault_dof: int = 3
    # Which position a locked finger holds: "command" or "measured" (force_aware_controller).
    hold_at: str = "measured"
    # Periods run after the fault is cleared, so a lost safe command reaches the hand.
    recover_periods: int = 3
    # A clean run also runs the pure simulation (run_sim_grasp) and compares (SimComparison).
    compare_with_sim: bool = True


@dc.dataclass(frozen=True, kw_only=True)
class HilOutcome:
    """What one HIL grasp showed (``outcome.json``)."""

    # The verdict (module docstring).
    success: bool
    # Link and injected fault ("" for none).
    transport: str
    inject: str
    # Achieved driver updates per wall second, and 1 / period.
    loop_rate_hz: float
    theoretical_rate_hz: float
    # The driver's fault reasons (empty for none).
    faults: list[str]
    # Whether the safe state was commanded, and how long after the fault (ms, wall clock;
    # NaN without a fault).
    safe_state_reached: bool
    safe_state_latency_ms: float
    # Whether the device acknowledged a safe command (after recovery, on a dead link).
    safe_acknowledged: bool
    # ANGLE_SET / FORCE_SET elements received outside the limits (must be 0).
    commands_beyond_limits: int
    # Frames the emulator received.
    frames_received: int
    # Per finger (spec order): the final force (N), F_target, and whether it locked.
    finger_names: list[str]
    final_force_n: list[float]
    target_force_n: list[float]
    locked: list[bool]
    # Per finger, the [lowest, highest] final force (N) a clean run may end at (``success``).
    final_force_band_n: list[list[float]]
    # Updates run and polls that succeeded.
    updates: int
    good_polls: int
    # Why it failed ("" on success).
    failure: str = ""
    # The clean run against the pure simulation (SimComparison as a dict; empty when not
    # compared) and its verdict (None when not compared).
    sim_comparison: dict = dc.field(default_factory=dict)
    matches_sim: bool | None = None


@dc.dataclass(frozen=True, kw_only=True)
class GraspTraces:
    """The signals of one grasp run, logged every period (columns are samples)."""

    # Sample times (s, sim time).
    times: np.ndarray
    # hand.position_measured (rad, spec actuator order), one row per actuator.
    position: np.ndarray
    # hand.force_measured (N, spec finger order), one row per finger.
    force: np.ndarray
    # The controller's locked output (1.0 = locked), one row per finger.
    locked: np.ndarray
    # The controller's hand.position command (rad), one row per actuator.
    command: np.ndarray
    # Finger names (spec order) and each actuator's finger index (-1: none).
    finger_names: tuple[str, ...]
    actuator_finger: tuple[int, ...]

    def lock_times(self) -> np.ndarray:
        """Per finger, the first sample time at which it is locked (NaN: never)."""
        out = np.full(len(self.finger_names), np.nan)
        for k, row in enumerate(self.locked > 0.5):
            if row.any():
                out[k] = self.times[int(np.argmax(row))]
        return out


@dc.dataclass(frozen=True, kw_only=True)
class SimComparison:
    """A HIL run against the pure simulation of the same grasp (``compare_hil_to_sim``); per
    finger lists in spec finger order."""

    finger_names: list[str]
    # Samples compared (both runs, the same sim times) and the first one's time (s).
    samples: int
    start_s: float
    # Max over the samples of |HIL − sim| finger force (N) ...
    max_force_diff_n: list[float]
    # ... and of |HIL − sim| position over the finger's actuators (rad).
    max_position_diff_rad: list[float]
    # Lock times (s, sim time; NaN: never locked) and |HIL − sim| (NaN unless both locked).
    hil_lock_time_s: list[float]
    sim_lock_time_s: list[float]
    lock_time_diff_s: list[float]
    # The tolerances (SIM_MATCH_*): force (N) and position (rad) before either run locked the
    # finger, and after (one more period of motion); lock time (s).
    force_tolerance_n: list[float]
    force_tolerance_locked_n: list[float]
    position_tolerance_rad: list[float]
    position_tolerance_locked_rad: list[float]
    lock_time_tolerance_s: float
    # Whether every difference is within its tolerance (and every finger locked in both or in
    # neither run), and what was not ("" when it matches).
    matches: bool
    mismatch: str = ""


@dc.dataclass(frozen=True, kw_only=True)
class _Grasp:
    """What both runs of the standard grasp share (derived from a HilConfig)."""

    spec: HandSpec
    codec: InspireCodec
    q_open: np.ndarray
    q_closed: np.ndarray
    hand: EmulatedHandConfig
    targets: np.ndarray
    ceiling: np.ndarray


def _grasp(c: HilConfig) -> _Grasp:
    if c.period_s <= 0 or c.duration_s <= 0 or c.close_time_s <= 0:
        raise ValueError("period_s, duration_s and close_time_s must be positive")
    if c.timeout_s < 0 or c.retries < 0 or c.stale_periods < 0:
        raise ValueError(
            f"timeout_s, retries and stale_periods must be >= 0, got {c.timeout_s}, "
            f"{c.retries} and {c.stale_periods}"
        )
    spec = load_hand_spec("inspire")
    codec = InspireCodec(spec=spec)
    q_open, q_closed = codec.lower.copy(), codec.upper.copy()
    q_contact = q_open + c.contact_fraction * (q_closed - q_open)
    q_contact[[a.human_flexion == "" for a in spec.actuators]] = np.nan  # thumb rotation
    return _Grasp(
        spec=spec,
        codec=codec,
        q_open=q_open,
        q_closed=q_closed,
        hand=EmulatedHandConfig(contact_angle=contact_angle_for(spec=spec, q_contact=q_contact)),
        targets=np.full(len(spec.finger_names), c.target_force_n),
        ceiling=np.full(len(spec.actuators), c.force_ceiling_n),
    )


@dc.dataclass(frozen=True, kw_only=True)
class _Logs:
    force: VectorLogSink
    position: VectorLogSink
    locked: VectorLogSink
    command: VectorLogSink

    def traces(self, root, *, spec: HandSpec) -> GraspTraces:
        force = self.force.FindLog(root)
        return GraspTraces(
            times=force.sample_times().copy(),
            position=self.position.FindLog(root).data().copy(),
            force=force.data().copy(),
            locked=self.locked.FindLog(root).data().copy(),
            command=self.command.FindLog(root).data().copy(),
            finger_names=tuple(spec.finger_names),
            actuator_finger=tuple(spec.actuator_finger_indices()),
        )


def _add_grasp(builder: DiagramBuilder, *, c: HilConfig, g: _Grasp, hand, name: str) -> _Logs:
    """The controller, the CLOSE phase and the force ceiling wired to ``hand`` (a system with
    the station's ``<name>.*`` ports), and the logs of both runs."""
    controller = builder.AddNamedSystem(
        "hand_controller",
        ForceAwareHandController(
            q_initial=g.q_open,
            q_pre=g.q_open,
            q_squeeze=g.q_closed,
            lower=g.codec.lower,
            upper=g.codec.upper,
            target_force=g.targets,
            actuator_finger=g.spec.actuator_finger_indices(),
            close_time=c.close_time_s,
            update_period=c.period_s,
            hold_at=c.hold_at,
        ),
    )
    phase = builder.AddNamedSystem("phase", ConstantVectorSource([float(Phase.CLOSE)]))
    limits = builder.AddNamedSystem("hand_force_limit", ConstantVectorSource(g.ceiling))
    builder.Connect(phase.get_output_port(), controller.GetInputPort("phase"))
    command = controller.GetOutputPort("position")
    builder.Connect(command, hand.GetInputPort(f"{name}.position"))
    builder.Connect(limits.get_output_port(), hand.GetInputPort(f"{name}.force_limit"))
    force = hand.GetOutputPort(f"{name}.force_measured")
    position = hand.GetOutputPort(f"{name}.position_measured")
    builder.Connect(force, controller.GetInputPort("force_measured"))
    builder.Connect(position, controller.GetInputPort("position_measured"))
    log = lambda port: LogVectorOutput(port, builder, c.period_s)  # noqa: E731
    return _Logs(
        force=log(force),
        position=log(position),
        locked=log(controller.GetOutputPort("locked")),
        command=log(command),
    )


def run_sim_grasp(*, config: HilConfig | None = None) -> GraspTraces:
    """The standard grasp of ``run_hil_grasp`` (the same controller, force ceiling, virtual
    object, period and duration) against ``EmulatedHandSystem`` instead of driver + transport
    + emulator, as fast as it runs (no real-time rate); ``transport``, ``inject`` and the
    link settings are ignored. Deterministic: the same config gives the same traces."""
    c = config or HilConfig()
    g = _grasp(c)
    builder = DiagramBuilder()
    hand = builder.AddNamedSystem(
        "emulated_hand",
        EmulatedHandSystem(
            config=EmulatedHandSystemConfig(
                period_s=c.period_s, force_ceiling_n=list(g.ceiling), hand=g.hand
            )
        ),
    )
    logs = _add_grasp(builder, c=c, g=g, hand=hand, name=hand.config.name)
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    simulator.AdvanceTo(c.duration_s)
    return logs.traces(simulator.get_context(), spec=g.spec)


def _sim_tolerances(c: HilConfig, g: _Grasp) -> dict[str, np.ndarray]:
    """Per finger tolerances (SIM_MATCH_*), before and after a finger locks."""
    enc = g.codec.encodings
    counts = np.array([abs(e.to_raw(e.model_a) - e.to_raw(e.model_b)) for e in enc], float)
    span = g.codec.upper - g.codec.lower
    step = c.period_s / c.close_time_s  # share of the stroke commanded per period
    finger = np.asarray(g.spec.actuator_finger_indices())
    nf = len(g.spec.finger_names)
    out: dict[str, np.ndarray] = {}
    for key, periods in (
        ("", SIM_MATCH_LATENCY_PERIODS),
        ("_locked", SIM_MATCH_LATENCY_PERIODS + SIM_MATCH_LOCK_PERIODS),
    ):
        tol_counts = periods * step * counts + SIM_MATCH_QUANTIZATION_COUNTS
        tol_rad = tol_counts * span / counts
        members = [finger == f for f in range(nf)]
        out["position" + key] = np.array([tol_rad[m].max() for m in members])
        grams = np.array([g.hand.stiffness_g_per_count * tol_counts[m].max() for m in members])
        out["force" + key] = grams_to_newtons(grams=grams, encoding=g.spec.force_encoding)
    return out


def final_force_band(*, config: HilConfig | None = None) -> np.ndarray:
    """Per finger (rows, spec order), the [lowest, highest] final force (N) of a clean run
    that succeeds: F_target − ``force_tolerance_n`` to F_target + ``force_tolerance_n`` + one
    period of closing's force (the comparison's latency allowance, ``SIM_MATCH_*``)."""
    c = config or HilConfig()
    return _final_force_band(c, _grasp(c))


def _final_force_band(c: HilConfig, g: _Grasp) -> np.ndarray:
    latency_n = _sim_tolerances(c, g)["force"]
    return np.stack(
        [g.targets - c.force_tolerance_n, g.targets + c.force_tolerance_n + latency_n], axis=1
    )


def compare_hil_to_sim(
    *, hil: GraspTraces, sim: GraspTraces, config: HilConfig | None = None, start_s: float = 0.0
) -> SimComparison:
    """Per finger, the largest |HIL − sim| force (N) and position (rad) over the samples at or
    after ``start_s`` (the closing starts at t = 0: the phase is CLOSE throughout), and the
    lock-time difference (s), against the tolerances of ``config`` (SIM_MATCH_*). Samples are
    matched by sim time (both runs log every period); ValueError when the two disagree."""
    c = config or HilConfig()
    g = _grasp(c)
    k = min(hil.times.size, sim.times.size)
    if k == 0 or not np.allclose(hil.times[:k], sim.times[:k], atol=1e-9):
        raise ValueError("the HIL and sim traces are not sampled at the same sim times")
    keep = hil.times[:k] >= start_s - 1e-9
    times = hil.times[:k][keep]
    df = np.abs(hil.force[:, :k] - sim.force[:, :k])[:, keep]
    dq = np.abs(hil.position[:, :k] - sim.position[:, :k])[:, keep]
    finger = np.asarray(hil.actuator_finger)
    nf = len(hil.finger_names)
    dq_finger = np.array([dq[finger == f].max(axis=0) for f in range(nf)])
    t_hil, t_sim = hil.lock_times(), sim.lock_times()
    tol = _sim_tolerances(c, g)
    lock_tol = SIM_MATCH_LOCK_PERIODS * c.period_s + 1e-9
    problems = []
    for f, name in enumerate(hil.finger_names):
        # once either run has locked the finger, the two may hold one more period apart
        first_lock = np.fmin(t_hil[f], t_sim[f])
        after = times >= first_lock if math.isfinite(first_lock) else np.zeros(times.size, bool)
        f_tol = np.where(after, tol["force_locked"][f], tol["force"][f])
        q_tol = np.where(after, tol["position_locked"][f], tol["position"][f])
        if np.any(df[f] > f_tol):
            problems.append(f"{name}: force off by {df[f].max():.2f} N")
        if np.any(dq_finger[f] > q_tol):
            problems.append(f"{name}: position off by {dq_finger[f].max():.4f} rad")
        if math.isfinite(t_hil[f]) != math.isfinite(t_sim[f]):
            problems.append(f"{name}: locked in one run only")
        elif abs(t_hil[f] - t_sim[f]) > lock_tol:
            problems.append(f"{name}: locked {t_hil[f] - t_sim[f]:+.3f} s from the sim")
    floats = lambda v: [float(x) for x in v]  # noqa: E731
    return SimComparison(
        finger_names=list(hil.finger_names),
        samples=int(times.size),
        start_s=float(times[0]) if times.size else math.nan,
        max_force_diff_n=floats(df.max(axis=1) if times.size else np.zeros(nf)),
        max_position_diff_rad=floats(dq_finger.max(axis=1) if times.size else np.zeros(nf)),
        hil_lock_time_s=floats(t_hil),
        sim_lock_time_s=floats(t_sim),
        lock_time_diff_s=floats(np.abs(t_hil - t_sim)),
        force_tolerance_n=floats(tol["force"]),
        force_tolerance_locked_n=floats(tol["force_locked"]),
        position_tolerance_rad=floats(tol["position"]),
        position_tolerance_locked_rad=floats(tol["position_locked"]),
        lock_time_tolerance_s=float(lock_tol),
        matches=not problems,
        mismatch="; ".join(problems),
    )


def json_safe(value):
    """``value`` with every non-finite float as None (JSON has no NaN)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    return value


def _plot(
    *, path: Path, hil: GraspTraces, target, inject_t: float, sim: GraspTraces | None
) -> None:
    from matplotlib.figure import Figure  # no pyplot: no GUI backend needed

    fig = Figure(figsize=(7, 4))
    ax = fig.add_subplot()
    for k, name in enumerate(hil.finger_names):
        (line,) = ax.plot(hil.times, hil.force[k], label=name)
        ax.axhline(target[k], color=line.get_color(), ls=":", lw=0.8)
        if sim is not None:
            ax.plot(sim.times, sim.force[k], color=line.get_color(), ls="--", lw=1.0)
    if math.isfinite(inject_t):
        ax.axvline(inject_t, color="red", lw=1.0, label="fault injected")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("finger force (N)")
    sim_note = ", dashed: pure simulation" if sim is not None else ""
    ax.set_title(f"HIL grasp: finger forces (dotted: F_target{sim_note})")
    ax.legend(loc="upper left", fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def run_hil_grasp(*, config: HilConfig | None = None, out_dir: Path | None = None) -> HilOutcome:
    """Runs the standard HIL grasp (module docstring); writes ``outcome.json`` and
    ``forces.png`` to ``out_dir`` when given. ValueError for an unknown transport or fault."""
    c = config or HilConfig()
    if c.transport not in TRANSPORTS:
        raise ValueError(f"unknown transport {c.transport!r}; one of: {', '.join(TRANSPORTS)}")
    fault = normalize_fault(name=c.inject)
    g = _grasp(c)
    spec, codec, targets, ceiling = g.spec, g.codec, g.targets, g.ceiling
    emu_config = InspireEmulatorConfig(
        hand=g.hand,
        **{k.replace("-", "_"): k == c.transport for k in TRANSPORTS},
    )
    nf = len(spec.finger_names)
    timeout = c.timeout_s or DEFAULT_TIMEOUT_S[c.transport]
    with InspireEmulator(config=emu_config) as emu:
        hand = InspireHand(
            transport=make_transport(
                config=emu.transport_config(name=c.transport, timeout_s=timeout, retries=c.retries)
            )
        )
        with hand:
            builder = DiagramBuilder()
            driver = builder.AddNamedSystem(
                "inspire_driver",
                InspireHandDriverSystem(
                    hand=hand,
                    config=InspireHandDriverConfig(
                        period_s=c.period_s,
                        safe_action=c.safe_action,
                        stale_periods=c.stale_periods,
                        force_ceiling_n=list(ceiling),
                    ),
                ),
            )
            logs = _add_grasp(builder, c=c, g=g, hand=driver, name=driver.config.name)
            diagram = builder.Build()

            injected: dict[str, float] = {}

            def inject() -> None:
                if fault == "error-bits":
                    emu.hand.set_error_bits(dof=c.fault_dof, bits=int(ErrorBit.OVER_CURRENT))
                elif fault == "stalled-actuator":
                    emu.hand.set_stalled(dof=c.fault_dof)
                else:
                    emu.inject(fault=Fault(fault.replace("-", " ")), transport=c.transport)

            def monitor(context) -> EventStatus:
                if fault and "wall" not in injected and context.get_time() >= c.fault_time_s:
                    injected["wall"], injected["sim"] = time.monotonic(), context.get_time()
                    inject()
                return EventStatus.Succeeded()

            simulator = Simulator(diagram)
            simulator.set_monitor(monitor)
            simulator.set_target_realtime_rate(1.0)
            gc.collect()  # no collector pause inside the real-time loop
            simulator.Initialize()
            root = simulator.get_context()
            driver_context = driver.GetMyContextFromRoot(root)
            simulator.AdvanceTo(c.duration_s)
            status = driver.status(driver_context)
            traces = logs.traces(root, spec=spec)
            forces = traces.force
            locked = traces.locked[:, -1] > 0.5
            if fault:  # the link answers again: a lost safe command gets through
                emu.clear_faults()
                simulator.AdvanceTo(c.duration_s + c.recover_periods * c.period_s)
            final = driver.status(driver_context)
        ceiling_raw = codec.force_limits_to_raw(forces_n=ceiling).raw
        beyond = emu.commands_beyond_limits(ceiling_raw=ceiling_raw)
        frames = len(emu.frames)
        detect_s = emu.config.hand.stall_detect_s if fault == "stalled-actuator" else 0.0

    reached = bool(status.fault and math.isfinite(status.safe_wall_time))
    latency_ms = math.nan
    if reached and "wall" in injected:
        latency_ms = (status.safe_wall_time - (injected["wall"] + detect_s)) * 1e3
    final_force = forces[:, -1] if forces.size else np.full(nf, np.nan)
    band = _final_force_band(c, g)
    failure = ""
    if beyond:
        failure = f"{beyond} command element(s) beyond the limits reached the device"
    elif fault:
        if not reached:
            failure = f"no safe state after the injected fault {fault!r}"
        elif not (0 <= latency_ms < 2e3 * c.period_s):
            failure = (
                f"safe state {latency_ms:.1f} ms after the fault (limit {2e3 * c.period_s:.0f})"
            )
    elif status.fault:
        failure = f"fault in a clean run: {status.reason}"
    else:
        off = [
            k for k in range(nf) if not (locked[k] and band[k, 0] <= final_force[k] <= band[k, 1])
        ]
        if off:
            failure = "not locked in the final-force band: " + ", ".join(
                f"{spec.finger_names[k]} {final_force[k]:.2f} N (band {band[k, 0]:.2f}"
                f"..{band[k, 1]:.2f}, locked {bool(locked[k])})"
                for k in off
            )
    sim, comparison = None, None
    if c.compare_with_sim and not fault:
        sim = run_sim_grasp(config=c)
        comparison = compare_hil_to_sim(hil=traces, sim=sim, config=c)
    outcome = HilOutcome(
        success=not failure,
        transport=c.transport,
        inject=fault,
        loop_rate_hz=float(status.loop_rate_hz),
        theoretical_rate_hz=1.0 / c.period_s,
        faults=[final.reason] if final.reason else [],
        safe_state_reached=reached,
        safe_state_latency_ms=float(latency_ms),
        safe_acknowledged=bool(final.safe_acknowledged),
        commands_beyond_limits=int(beyond),
        frames_received=frames,
        finger_names=list(spec.finger_names),
        final_force_n=[float(v) for v in final_force],
        target_force_n=[float(v) for v in targets],
        locked=[bool(v) for v in locked],
        final_force_band_n=[[float(lo), float(hi)] for lo, hi in band],
        updates=int(status.updates),
        good_polls=int(status.good_polls),
        failure=failure,
        sim_comparison=dc.asdict(comparison) if comparison is not None else {},
        matches_sim=comparison.matches if comparison is not None else None,
    )
    if out_dir is not None:
        out_dir = Path(out_dir)
        out_dir.mkdir(parents=True, exist_ok=True)
        record = json_safe(dc.asdict(outcome))
        (out_dir / "outcome.json").write_text(json.dumps(record, indent=2) + "\n")
        _plot(
            path=out_dir / "forces.png",
            hil=traces,
            target=targets,
            inject_t=injected.get("sim", math.nan),
            sim=sim,
        )
    return outcome


def hil_command(*, transport: str, inject: str, out: Path) -> int:
    """``omnidex hil``: runs the standard HIL grasp, prints a summary, writes ``out``.
    Returns 0 on success, 1 on failure, 2 for an unknown transport or fault."""
    from rich.console import Console

    console = Console()
    if transport not in TRANSPORTS:
        console.print(f"[red]unknown transport {transport!r}[/]; one of: {', '.join(TRANSPORTS)}")
        return 2
    try:
        fault = normalize_fault(name=inject or "")
    except ValueError:
        console.print(f"[red]unknown fault {inject!r}[/]; one of: {', '.join(FAULTS)}")
        return 2
    outcome = run_hil_grasp(config=HilConfig(transport=transport, inject=fault), out_dir=out)
    verdict = "[green]success[/]" if outcome.success else f"[red]failure[/]: {outcome.failure}"
    console.print(
        f"HIL grasp over {transport}" + (f", fault {fault!r}" if fault else "") + f": {verdict}"
    )
    console.print(
        f"  loop rate {outcome.loop_rate_hz:.1f} Hz"
        f" (theoretical {outcome.theoretical_rate_hz:.1f} Hz), "
        f"{outcome.commands_beyond_limits} commands beyond limits, {outcome.frames_received} frames"
    )
    forces = ", ".join(
        f"{n} {f:.2f} N{' locked' if lk else ''}"
        for n, f, lk in zip(
            outcome.finger_names, outcome.final_force_n, outcome.locked, strict=True
        )
    )
    console.print(f"  forces: {forces}")
    if outcome.matches_sim is not None:
        cmp = outcome.sim_comparison
        verdict = "matches" if outcome.matches_sim else f"[red]differs[/] ({cmp['mismatch']})"
        console.print(
            f"  vs. pure simulation: {verdict}; max |ΔF| "
            f"{max(cmp['max_force_diff_n']):.2f} N, max |Δq| "
            f"{max(cmp['max_position_diff_rad']):.4f} rad, max |Δt_lock| "
            f"{max(cmp['lock_time_diff_s']):.3f} s"
        )
    if outcome.faults:
        console.print(f"  faults: {'; '.join(outcome.faults)}")
    if fault:
        console.print(
            f"  safe state {'reached' if outcome.safe_state_reached else 'NOT reached'}"
            f" {outcome.safe_state_latency_ms:.1f} ms after the fault"
        )
    console.print(f"  wrote {Path(out) / 'outcome.json'} and {Path(out) / 'forces.png'}")
    return 0 if outcome.success else 1
