"""The paper's evaluation (Table III): six tasks over the object set and the three hands, with
the ablations "w/o force" and "w/o transfer" (``run_evaluation``; ``omnidex eval``).

The suite is data (``SUITE``): per task (``generation.intent.TASKS``) a list of
``TrialSpec``s, each an object, a prompt and what the prompt means (the part to hold, the part
to leave free), so that the evaluation scores a grasp against the user's intent, not against
what the parser made of it. The first trial of each task is its representative (``quick``).

A trial becomes a main-job request (``pipeline.JobConfig``) for one hand and variant in
``trial_job_config``, which also makes the prompts that are not text:

* a **point** or **mask** prompt (region / point task) marks the part where the user would:
  rays cast from the camera through the pixels around the part (``ObjectGeometry.ray_hit``, at
  the object's placement in the job's scene) find the pixels whose first surface is the part;
  of those, the ones whose surface the offline source can reach (some of its approach
  directions come into the surface, ``SourceConfig.min_facing``; the camera looks at the side
  away from the robot) make the mask, and the one nearest their centre is the point;
* a **demo** (one-shot) is a human hand grasping the object, made with the offline proposer
  (``grasp_proposer.HumanGraspProposer``) at a person's hand size along the trial's own
  approach, saved in the object frame (``human.save_hands``).

Variants: ``full`` (transfer and force feedback), ``no_force`` (open-loop closing to
q_squeeze) and ``no_transfer`` (the generated hand taken as if the generated image were the
real one). The generator hallucinates in every variant (``EvalConfig.hallucination``: the
object moved up to 3 cm and turned up to 20°, as image models do; without it "w/o transfer"
would change nothing), with one seed per trial and repetition, the same for every hand and
variant so that the ablations see the same generated images.

``run_evaluation`` runs every (hand, variant, trial, repetition) as one ``run_job`` in a
process pool (spawn), each into ``DIR/trials/<id>/`` (its ``job.yaml``, ``log.txt`` and the
job's own files). A trial that raises, or whose worker process dies, becomes a row with the
error (a failure of the system: no success, the lowest intent), never a crash of the
evaluation; a job the source has no human grasp for at all is an ordinary failure
(``run_job`` reports ``no_grasp``). It
writes ``results.csv`` (one row per trial, rewritten as trials finish),
``results.md`` (Table III's layout, success per object category, failure reasons) and plots
(``six_task_report``).
"""

import dataclasses as dc
import math
import time
import traceback
import zlib
from collections import deque
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from multiprocessing import get_context
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_dump_typed
from pydrake.math import RigidTransform

from omnidex_drake.evaluation.grasp_episode import GraspRunConfig
from omnidex_drake.evaluation.pipeline import JobConfig, job_scenario, run_job
from omnidex_drake.evaluation.rehearsal import firmer_factors_valid
from omnidex_drake.generation.human_grasp_source import (
    HallucinationConfig,
    SourceConfig,
)
from omnidex_drake.generation.intent import (
    CLUTTER,
    FRAGILE,
    HANDOVER,
    ONE_SHOT,
    REGION_POINT,
    SEMANTIC,
    TASKS,
)

VARIANTS = ("full", "no_force", "no_transfer")
"""The method variants: the full method and the paper's two ablations."""
VARIANT_LABELS = {"full": "OmniDexGrasp", "no_force": "w/o force", "no_transfer": "w/o transfer"}
"""Each variant as Table III names it."""
PROMPT_KINDS = ("", "point", "mask", "demo")
"""What a trial's prompt is besides its text: nothing, a pixel, a region mask, a demo hand."""


@dc.dataclass(kw_only=True)
class TrialSpec:
    """One trial of the suite: an object, a prompt and what the prompt means. Round-trips
    YAML."""

    # Short name, unique within its task ("mug_handle").
    name: str = ""
    # The task the trial belongs to (one of generation.intent.TASKS); the prompt must read as
    # it (tests check the parser).
    task: str = SEMANTIC
    # The catalogue object to grasp.
    object: str = "can"
    # The prompt's text.
    prompt: str = ""
    # What the user means: the part to hold (None: the whole object) and the part to leave
    # free (None: none). The intent score counts the hand's contacts on ``part``.
    part: str | None = None
    free_part: str | None = None
    # The prompt besides the text (PROMPT_KINDS): a point or a mask on ``part`` (the whole
    # object when None), or a demo hand holding ``part``.
    kind: str = ""
    # A demo's approach: tilt below the horizontal and turn away from the straight reach from
    # the robot base (deg).
    demo_approach_deg: list[float] = dc.field(default_factory=lambda: [45.0, 0.0])
    # Other catalogue objects around the target (pipeline.CLUTTER_OFFSETS_M, in this order).
    clutter: list[str] = dc.field(default_factory=list)
    # The object's turn about the vertical (deg) where it stands (the job's default place for
    # the hand): None leaves it as its model stands (the mug's handle toward +x, away from
    # the robot and toward the camera).
    yaw_deg: float | None = None

    @property
    def key(self) -> str:
        """``<task>/<name>``, unique in the suite."""
        return f"{self.task}/{self.name}"


def _t(task: str, name: str, object: str, prompt: str, **kw) -> TrialSpec:
    return TrialSpec(task=task, name=name, object=object, prompt=prompt, **kw)


SUITE: dict[str, list[TrialSpec]] = {
    SEMANTIC: [
        _t(SEMANTIC, "mug_handle", "mug", "grasp the mug by its handle", part="handle",
           yaw_deg=-90.0),
        _t(SEMANTIC, "bottle_cap", "bottle", "grasp the bottle by its cap", part="cap"),
        _t(SEMANTIC, "spray_bottle_body", "spray_bottle",
           "pick up the spray bottle by its body", part="body"),
        _t(SEMANTIC, "cracker_box", "cracker_box", "pick up the cracker box"),
        _t(SEMANTIC, "screwdriver_handle", "screwdriver",
           "grasp the screwdriver by its handle", part="handle"),
    ],
    REGION_POINT: [
        _t(REGION_POINT, "can_point", "can", "grasp the can here", kind="point"),
        _t(REGION_POINT, "bottle_cap_point", "bottle", "grasp the bottle here", part="cap",
           kind="point"),
        _t(REGION_POINT, "mug_handle_mask", "mug", "grasp the mug in the marked region",
           part="handle", kind="mask", yaw_deg=-90.0),
        _t(REGION_POINT, "cracker_box_mask", "cracker_box", "grasp the box in the marked region",
           kind="mask"),
    ],
    CLUTTER: [
        _t(CLUTTER, "can_among_three", "can", "pick up the soup can among the other objects",
           clutter=["mug", "bottle", "cracker_box"]),
        _t(CLUTTER, "bottle_next_to_can", "bottle", "grasp the bottle next to the can",
           clutter=["can", "spray_bottle"]),
        _t(CLUTTER, "mug_body_clutter", "mug", "grab the mug by its body from the clutter",
           part="body", clutter=["can", "cracker_box"]),
        _t(CLUTTER, "cracker_box_not_bottle", "cracker_box",
           "pick up the cracker box, not the bottle", clutter=["bottle", "can"]),
    ],
    HANDOVER: [
        _t(HANDOVER, "mug", "mug", "hand me the mug", part="body", free_part="handle"),
        _t(HANDOVER, "bottle", "bottle", "pass me the bottle", part="neck", free_part="body"),
        _t(HANDOVER, "spray_bottle", "spray_bottle", "hand me the spray bottle", part="body",
           free_part="trigger"),
        _t(HANDOVER, "screwdriver", "screwdriver", "give me the screwdriver", part="shaft",
           free_part="handle"),
    ],
    ONE_SHOT: [
        _t(ONE_SHOT, "can_demo", "can", "grasp the can like in the demonstration", kind="demo"),
        _t(ONE_SHOT, "bottle_body_demo", "bottle", "grasp the bottle the same way as the demo",
           part="body", kind="demo"),
        _t(ONE_SHOT, "mug_handle_demo", "mug", "grasp the mug like this", part="handle",
           kind="demo", demo_approach_deg=[45.0, 50.0], yaw_deg=-90.0),
        _t(ONE_SHOT, "cracker_box_demo", "cracker_box", "copy this grasp of the cracker box",
           kind="demo", demo_approach_deg=[30.0, 25.0]),
    ],
    FRAGILE: [
        _t(FRAGILE, "paper_cup", "paper_cup", "pick up the paper cup gently"),
        _t(FRAGILE, "egg", "egg", "grasp the egg carefully without cracking it"),
        _t(FRAGILE, "paper_cup_no_crush", "paper_cup",
           "hold the paper cup by its body without crushing it", part="body"),
    ],
}  # fmt: skip
"""The six tasks' trials (module docstring), the first of each task its representative."""


def six_task_suite() -> dict[str, list[TrialSpec]]:
    """A copy of ``SUITE``, in the paper's task order."""
    return {task: [dc.replace(t, clutter=list(t.clutter)) for t in SUITE[task]] for task in TASKS}


@dc.dataclass(kw_only=True)
class EvalConfig:
    """One evaluation (``run_evaluation``). Round-trips YAML."""

    # Robot hands (see: omnidex list).
    hands: list[str] = dc.field(default_factory=lambda: ["inspire", "leap", "shadow"])
    # Tasks (generation.intent.TASKS names); empty: all six.
    tasks: list[str] = dc.field(default_factory=list)
    # Only the trials whose target is one of these catalogue objects; empty: every object.
    objects: list[str] = dc.field(default_factory=list)
    # Only the suite trials of these names (``TrialSpec.name``, e.g. "can_point"; every task's
    # trial of that name); empty: every trial. For re-running a few trials of a table.
    trial_names: list[str] = dc.field(default_factory=list)
    # Method variants (VARIANTS).
    variants: list[str] = dc.field(default_factory=lambda: list(VARIANTS))
    # Trials per cell: repetitions of each suite trial for every hand and variant, each with
    # its own seed (depth noise and hallucination).
    trials: int = 1
    # Worker processes running trials side by side (each trial takes one core for 1-2 min).
    processes: int = 2
    # Base seed; a repetition's seed comes from it, the trial and the repetition number.
    seed: int = 0
    # A small representative subset: the first trial of each task (after the objects filter)
    # with the first hand of ``hands`` only.
    quick: bool = False
    # The generator's hallucination, the same model in every variant (its seed is set per
    # trial; ``enabled`` False turns it off everywhere).
    hallucination: HallucinationConfig = dc.field(
        default_factory=lambda: HallucinationConfig(
            enabled=True, max_shift_m=0.03, max_yaw_deg=20.0
        )
    )
    # Depth noise of the observations (1 = D455-like).
    depth_noise_scale: float = 1.0
    # A demo hand's size relative to the project skeleton's adult hand (a person's demo is
    # human-sized, whatever robot hand carries it out).
    demo_hand_scale: float = 1.0
    # Grasp candidates a job may try when retargeting or the arm's IK rejects one (the main
    # job's default, JobConfig.max_candidates).
    max_candidates: int = JobConfig.max_candidates
    # Checked candidates a job gathers before executing the best (JobConfig.rank_candidates).
    rank_candidates: int = JobConfig.rank_candidates
    # Grasps a job may rehearse on its model of the scene before executing one
    # (JobConfig.rehearsals; 0: off, the paper's method).
    rehearsals: int = JobConfig.rehearsals
    # Multipliers of the target force's safety factor a dropped or slipping force-aware
    # rehearsal is repeated with (JobConfig.firmer_factors; empty: off).
    firmer_factors: list[float] = dc.field(default_factory=lambda: list(JobConfig().firmer_factors))
    # ... and a rehearsal that held with this much slip in the palm (m;
    # JobConfig.firmer_slip_margin_m; 0: off).
    firmer_slip_margin_m: float = JobConfig.firmer_slip_margin_m
    # The execution of every trial (force_feedback is set by the variant).
    execution: GraspRunConfig = dc.field(default_factory=GraspRunConfig)

    def validate(self) -> None:
        """Raises ValueError naming every unknown hand, task, object or variant."""
        from omnidex_drake.hands import available_hands
        from omnidex_drake.objects import available_objects

        problems = []
        for what, given, known in (
            ("hand", self.hands, available_hands()),
            ("task", self.tasks, list(TASKS)),
            ("object", self.objects, available_objects()),
            ("variant", self.variants, list(VARIANTS)),
            (
                "trial name",
                self.trial_names,
                sorted({t.name for ts in SUITE.values() for t in ts}),
            ),
        ):
            bad = [g for g in given if g not in known]
            if bad:
                problems.append(f"unknown {what}(s) {bad}; known: {list(known)}")
        if not self.hands:
            problems.append("no hands to evaluate")
        if not self.variants:
            problems.append("no variants to evaluate")
        if self.trials < 1:
            problems.append(f"trials must be at least 1, got {self.trials}")
        if self.processes < 1:
            problems.append(f"processes must be at least 1, got {self.processes}")
        if self.rehearsals < 0:
            problems.append(f"rehearsals must be 0 or more, got {self.rehearsals}")
        if not firmer_factors_valid(self.firmer_factors):
            problems.append(f"firmer_factors must each exceed 1, got {list(self.firmer_factors)}")
        if not (math.isfinite(self.firmer_slip_margin_m) and self.firmer_slip_margin_m >= 0):
            problems.append(
                f"firmer_slip_margin_m must be 0 or more, got {self.firmer_slip_margin_m}"
            )
        if problems:
            raise ValueError("invalid evaluation: " + "; ".join(problems))


@dc.dataclass(kw_only=True)
class TrialRun:
    """One job of an evaluation: a trial with one hand, variant and repetition."""

    # Folder name under DIR/trials and the results' row id.
    id: str
    # The suite's trial, the robot hand and the variant (VARIANTS).
    trial: TrialSpec
    hand: str
    variant: str
    # Which repetition of the trial (0, 1, ...), and its seed (``trial_seed``).
    repeat: int
    seed: int


def trial_seed(*, trial: TrialSpec, repeat: int, base: int = 0) -> int:
    """The seed of a trial's repetition: the same for every hand and variant."""
    return (zlib.crc32(f"{trial.key}#{repeat}".encode()) + 7919 * base) % 2**31


def plan_runs(*, config: EvalConfig) -> list[TrialRun]:
    """Every job of the evaluation, hand-major, then variant, task (paper order), trial and
    repetition."""
    config.validate()
    suite = six_task_suite()
    tasks = [t for t in TASKS if not config.tasks or t in config.tasks]
    hands = config.hands[:1] if config.quick else list(config.hands)
    runs = []
    for hand in hands:
        for variant in config.variants:
            for task in tasks:
                trials = [
                    t
                    for t in suite[task]
                    if (not config.objects or t.object in config.objects)
                    and (not config.trial_names or t.name in config.trial_names)
                ]
                if config.quick:
                    trials = trials[:1]
                for trial in trials:
                    for k in range(config.trials):
                        runs.append(
                            TrialRun(
                                id=f"{hand}-{variant}-{task}-{trial.name}-{k}",
                                trial=trial,
                                hand=hand,
                                variant=variant,
                                repeat=k,
                                seed=trial_seed(trial=trial, repeat=k, base=config.seed),
                            )
                        )
    return runs


# ---------------------------------------------------------------------------------------------
# A trial as a main-job request, with its point, mask or demo


def trial_job_config(*, run: TrialRun, config: EvalConfig, prompt_dir: Path) -> JobConfig:
    """The main job's request for ``run``; a mask or demo prompt is
    written into ``prompt_dir`` (module docstring)."""
    trial = run.trial
    if trial.kind not in PROMPT_KINDS:
        raise ValueError(f"trial {trial.key}: unknown prompt kind {trial.kind!r}")
    hallucination = dc.replace(config.hallucination, seed=run.seed)
    job = JobConfig(
        hand=run.hand,
        object=trial.object,
        prompt=trial.prompt,
        clutter=list(trial.clutter),
        transfer=run.variant != "no_transfer",
        force_feedback=run.variant != "no_force",
        depth_noise_scale=config.depth_noise_scale,
        seed=run.seed,
        max_candidates=config.max_candidates,
        rank_candidates=config.rank_candidates,
        rehearsals=config.rehearsals,
        firmer_factors=list(config.firmer_factors),
        firmer_slip_margin_m=config.firmer_slip_margin_m,
        source=SourceConfig(hallucination=hallucination),
        execution=dc.replace(config.execution),
    )
    if trial.yaw_deg is not None or trial.kind:
        scene = job_scenario(job, object_model=trial.object)
        X_WO = scene.objects[0].X_WO.GetDeterministicValue()
        if trial.yaw_deg is not None:
            x, y, _ = X_WO.translation()
            job.object_pose = [float(x), float(y), float(trial.yaw_deg)]
            scene = job_scenario(job, object_model=trial.object)
            X_WO = scene.objects[0].X_WO.GetDeterministicValue()
        prompt_dir = Path(prompt_dir)
        if trial.kind in ("point", "mask"):
            region = part_region(scenario=scene, object_name=trial.object, part=trial.part)
            if trial.kind == "point":
                job.point = [float(v) for v in region.point]
            else:
                job.mask = str(prompt_dir / "mask.png")
                write_mask(path=Path(job.mask), mask=region.mask)
        elif trial.kind == "demo":
            job.demo = str(prompt_dir / "demo.json")
            write_demo(
                path=Path(job.demo),
                object_name=trial.object,
                part=trial.part,
                X_WO=X_WO,
                p_WR=scene.arm.X_WR.GetDeterministicValue().translation(),
                tilt_deg=trial.demo_approach_deg[0],
                yaw_deg=trial.demo_approach_deg[1],
                hand_scale=config.demo_hand_scale,
            )
    return job


@dc.dataclass(kw_only=True)
class PartRegion:
    """Where a part shows in the camera image."""

    # The pixels whose first surface is the part and which the source's approaches can come
    # into (H x W bool); all visible pixels of the part when none can be reached.
    mask: np.ndarray
    # The pixel (u, v) of ``mask`` nearest the centre of its pixels.
    point: np.ndarray
    # How many (sampled) pixels see the part, and how many of them are reachable.
    visible_px: int
    reachable_px: int


def source_approaches_W(*, X_WO: RigidTransform, p_WR, config: SourceConfig | None = None):
    """The offline source's approach directions (unit, world; from the hand into the object):
    from the robot base toward the object, tilted down and turned as
    ``human_grasp_source.OfflineHumanGraspSource`` tries them."""
    config = config or SourceConfig()
    reach = X_WO.translation() - np.asarray(p_WR, float)
    reach[2] = 0.0
    reach = reach / np.linalg.norm(reach) if np.linalg.norm(reach) > 1e-6 else np.array([1, 0, 0])
    out = []
    for tilt in np.radians(config.tilts_deg):
        for yaw in np.radians(config.yaws_deg):
            c, s = np.cos(yaw), np.sin(yaw)
            r = np.array([c * reach[0] - s * reach[1], s * reach[0] + c * reach[1], 0.0])
            out.append(np.cos(tilt) * r - np.sin(tilt) * np.array([0.0, 0.0, 1.0]))
    return np.array(out)


def part_region(
    *,
    scenario,
    object_name: str,
    part: str | None,
    camera: str = "camera",
    stride_px: int = 2,
    source: SourceConfig | None = None,
    facing_margin: float = 0.1,
) -> PartRegion:
    """The pixels of ``scenario``'s camera that see ``part`` of the target object (the
    scenario's first object) (module docstring), sampled every ``stride_px``. A pixel is
    reachable when one of the source's approaches comes into its surface with
    ``source.min_facing`` + ``facing_margin`` (the margin for the depth noise and the surface
    the job finds near the pixel). Raises ValueError when the part is not in view."""
    import cv2

    from omnidex_drake.objects.geometry import ObjectGeometry
    from omnidex_drake.perception.camera import from_camera_config

    source = source or SourceConfig()
    cam = scenario.cameras[camera]
    K = from_camera_config(cam)
    X_WC = cam.X_PB.GetDeterministicValue() @ cam.X_BC.GetDeterministicValue()
    X_WO = scenario.objects[0].X_WO.GetDeterministicValue()
    X_OC = X_WO.inverse() @ X_WC
    geometry = ObjectGeometry(object_name=object_name)
    approaches_O = (
        X_WO.rotation()
        .inverse()
        .multiply(
            source_approaches_W(
                X_WO=X_WO, p_WR=scenario.arm.X_WR.GetDeterministicValue().translation()
            ).T
        )
        .T
    )
    # the pixels around the part's bounding box, projected
    lo, hi = geometry.bounding_box(part=part)
    corners = np.array(
        [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    )
    p_C = X_OC.inverse().multiply(corners.T).T
    if np.any(p_C[:, 2] <= 0):
        raise ValueError(f"the {part or object_name} is behind the camera")
    u = K.fx * p_C[:, 0] / p_C[:, 2] + K.ppx
    v = K.fy * p_C[:, 1] / p_C[:, 2] + K.ppy
    u0, u1 = int(max(0, np.floor(u.min()) - 2)), int(min(K.width - 1, np.ceil(u.max()) + 2))
    v0, v1 = int(max(0, np.floor(v.min()) - 2)), int(min(K.height - 1, np.ceil(v.max()) + 2))
    if u0 > u1 or v0 > v1:
        raise ValueError(f"the {part or object_name} is outside the camera image")
    origin = X_OC.translation()
    R_OC = X_OC.rotation()
    visible = np.zeros((K.height, K.width), bool)
    reachable = np.zeros_like(visible)
    half = stride_px // 2
    for row in range(v0, v1 + 1, stride_px):
        for col in range(u0, u1 + 1, stride_px):
            ray_O = R_OC.multiply(np.array([(col - K.ppx) / K.fx, (row - K.ppy) / K.fy, 1.0]))
            hit = geometry.ray_hit(origin, ray_O, max_length=3.0)
            if hit is None:
                continue
            if part is not None and geometry.nearest(hit, part=part)[0] > 1e-3:
                continue
            _, _, n = geometry.nearest(hit)
            block = (
                slice(row - half, row - half + stride_px),
                slice(col - half, col - half + stride_px),
            )
            visible[block] = True
            if np.max(-approaches_O @ n) >= source.min_facing + facing_margin:
                reachable[block] = True
    if not visible.any():
        raise ValueError(f"no pixel of the camera image sees the {part or object_name}")
    chosen = reachable if reachable.any() else visible
    # keep off the silhouette's edges, where depth mixes surfaces
    eroded = cv2.erode(chosen.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    mask = eroded if eroded.sum() >= 4 else chosen
    rows, cols = np.nonzero(mask)
    centre = np.array([cols.mean(), rows.mean()])
    k = int(np.argmin((cols - centre[0]) ** 2 + (rows - centre[1]) ** 2))
    return PartRegion(
        mask=mask,
        point=np.array([float(cols[k]), float(rows[k])]),
        visible_px=int(visible.sum()),
        reachable_px=int(reachable.sum()),
    )


def write_mask(*, path: Path, mask: np.ndarray) -> Path:
    """Writes a mask prompt PNG (255 = the region)."""
    import cv2

    path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), np.where(mask, 255, 0).astype(np.uint8)):
        raise OSError(f"could not write {path}")
    return path


def write_demo(
    *,
    path: Path,
    object_name: str,
    part: str | None,
    X_WO: RigidTransform,
    p_WR,
    tilt_deg: float,
    yaw_deg: float,
    hand_scale: float = 1.0,
) -> Path:
    """Writes a demo: a human hand (size ``hand_scale``) grasping ``part`` of the object at
    ``X_WO``, approaching ``tilt_deg`` below the horizontal and ``yaw_deg`` away from the reach
    from the robot base at ``p_WR``; in the object frame (``human.save_hands``)."""
    from omnidex_drake.generation.grasp_proposer import HumanGraspProposer, ProposerConfig
    from omnidex_drake.human import save_hands
    from omnidex_drake.objects.geometry import ObjectGeometry

    (d_W,) = source_approaches_W(
        X_WO=X_WO, p_WR=p_WR, config=SourceConfig(tilts_deg=[tilt_deg], yaws_deg=[yaw_deg])
    )
    R_OW = X_WO.rotation().inverse()
    proposer = HumanGraspProposer(
        geometry=ObjectGeometry(object_name=object_name),
        config=ProposerConfig(hand_scale=hand_scale),
    )
    # the palm heads where the source's would: the part's middle, or high on the whole object
    lo, hi = proposer.geometry.bounding_box(part=part)
    target = 0.5 * (lo + hi)
    if part is None:
        target[2] = lo[2] + SourceConfig().height_fraction * (hi[2] - lo[2])
    proposal = proposer.propose(
        approach_O=R_OW.multiply(d_W),
        up_O=R_OW.multiply(np.array([0.0, 0.0, 1.0])),
        target_O=target,
        part=part,
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    save_hands(path, proposal.hand)
    return path


# ---------------------------------------------------------------------------------------------
# Running trials

ROW_FIELDS = (
    "id", "hand", "variant", "task", "trial", "object", "category", "prompt", "part",
    "free_part", "repeat", "seed", "success", "failure", "error", "intent_score",
    "intent_rating", "job_task", "job_part", "job_intent_score", "lift_height_m",
    "max_finger_force_N", "damage", "candidate", "object_pose_error_mm",
    "object_pose_error_deg", "generated_pose_error_mm", "generated_pose_error_deg", "wall_s",
    "out_dir",
)  # fmt: skip
"""The columns of ``results.csv``, in order."""


def _base_row(run: TrialRun, out_dir: Path) -> dict:
    from omnidex_drake.objects import load_object_spec

    t = run.trial
    row = dict.fromkeys(ROW_FIELDS, "")
    row.update(
        id=run.id,
        hand=run.hand,
        variant=run.variant,
        task=t.task,
        trial=t.name,
        object=t.object,
        category=load_object_spec(t.object).category,
        prompt=t.prompt,
        part=t.part or "",
        free_part=t.free_part or "",
        repeat=run.repeat,
        seed=run.seed,
        success=False,
        intent_score=0.0,
        intent_rating=1.0,
        damage=False,
        out_dir=str(out_dir),
    )
    return row


def error_row(*, run: TrialRun, out_dir: Path, error: str, wall_s: float = 0.0) -> dict:
    """The row of a trial that did not finish: a failure, with the error."""
    row = _base_row(run, out_dir)
    row.update(failure="error", error=error, wall_s=round(wall_s, 2))
    return row


def report_row(*, run: TrialRun, out_dir: Path, report, wall_s: float) -> dict:
    """The row of a finished trial (``report``: the job's ``JobReport``); the intent is scored
    against the trial's part, the one the user meant."""
    from omnidex_drake.evaluation.contact_parts import intent_rating, intent_score

    row = _base_row(run, out_dir)
    contacts = report.execution.contacts_by_part if report.execution is not None else {}
    score = intent_score(contacts_by_part=contacts, part=run.trial.part) if contacts else 0.0
    forces = list(report.max_finger_force_N.values())
    row.update(
        success=bool(report.success),
        failure=report.failure,
        intent_score=round(score, 4),
        intent_rating=round(intent_rating(score), 3),
        job_task=report.task,
        job_part=report.part or "",
        job_intent_score=report.intent_score,
        lift_height_m=round(float(report.lift_height_m), 4),
        max_finger_force_N=round(float(max(forces)), 3) if forces else "",
        damage=bool(report.damage),
        candidate=report.candidate,
        object_pose_error_mm=round(1000 * report.object_pose_error[0], 2),
        object_pose_error_deg=round(report.object_pose_error[1], 2),
        generated_pose_error_mm=round(1000 * report.generated_pose_error[0], 2),
        generated_pose_error_deg=round(report.generated_pose_error[1], 2),
        wall_s=round(wall_s, 2),
    )
    return row


def run_trial(*, run: TrialRun, config: EvalConfig, out_dir: Path) -> dict:
    """Runs one trial into ``out_dir`` (its request ``job.yaml``, ``log.txt``, the job's
    files) and returns its row; any exception becomes an error row (``error.txt`` holds the
    traceback)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    lines: list[str] = []
    try:
        job = trial_job_config(run=run, config=config, prompt_dir=out_dir / "prompt")
        (out_dir / "job.yaml").write_text(yaml_dump_typed(job, schema=JobConfig))
        report = run_job(
            config=job, out_dir=out_dir, meshcat=None, progress=False, log=lines.append
        )
        row = report_row(
            run=run, out_dir=out_dir, report=report, wall_s=time.perf_counter() - start
        )
    except Exception as e:  # every failure of a trial is a result
        row = _trial_error(run, out_dir, e, start)
    finally:
        (out_dir / "log.txt").write_text("\n".join(lines) + "\n")
    return row


def _trial_error(run: TrialRun, out_dir: Path, e: Exception, start: float) -> dict:
    (out_dir / "error.txt").write_text(
        "".join(traceback.format_exception(type(e), e, e.__traceback__))
    )
    message = f"{type(e).__name__}: {e}".replace("\n", " ")
    return error_row(run=run, out_dir=out_dir, error=message, wall_s=time.perf_counter() - start)


def _worker(run: TrialRun, config: EvalConfig, out_dir: str) -> dict:
    return run_trial(run=run, config=config, out_dir=Path(out_dir))


TRIALS_PER_WORKER = 12
"""Trials a worker process runs before a fresh one replaces it: a long-lived worker's memory
grows by about 50 MB a trial (9.8 GB after 191 trials of the full evaluation, 2026-12-20);
a fresh worker costs a few seconds of imports."""


def execute_runs(
    *,
    runs: list[TrialRun],
    config: EvalConfig,
    trials_dir: Path,
    on_row=None,
    worker=_worker,
) -> list[dict]:
    """Runs ``runs`` in a pool of ``config.processes`` spawned processes, at most that many at
    a time, and returns their rows in the order of ``runs``; ``on_row(row)`` is called as each
    finishes. When a worker process dies (the pool breaks), the trials that were running are
    run again one at a time in a fresh pool; one that kills its worker alone becomes an error
    row. ``worker(run, config, out_dir)`` is the function the processes run (a module-level
    function, for spawn)."""
    context = get_context("spawn")
    pending = deque((run, False) for run in runs)  # (run, whether it must run alone)
    rows: dict[str, dict] = {}

    def finish(row: dict) -> None:
        rows[row["id"]] = row
        if on_row is not None:
            on_row(row)

    while pending:
        with ProcessPoolExecutor(
            max_workers=config.processes,
            mp_context=context,
            max_tasks_per_child=TRIALS_PER_WORKER,
        ) as pool:
            in_flight: dict[Future, tuple[TrialRun, bool]] = {}
            broken: list[tuple[TrialRun, bool]] = []
            while (pending or in_flight) and not broken:
                while pending and len(in_flight) < config.processes:
                    if pending[0][1] and in_flight:
                        break  # a suspect runs alone
                    run, alone = pending.popleft()
                    out = trials_dir / run.id
                    in_flight[pool.submit(worker, run, config, str(out))] = (run, alone)
                    if alone:
                        break
                done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                for future in done:
                    run, alone = in_flight.pop(future)
                    try:
                        finish(future.result())
                    except BrokenProcessPool:
                        broken.append((run, alone))
                    except Exception as e:  # e.g. a result that did not pickle
                        finish(error_row(run=run, out_dir=trials_dir / run.id, error=repr(e)))
            if broken:
                # the pool is gone: every trial still in it has failed with it
                for future in list(in_flight):
                    broken.append(in_flight.pop(future))
                suspects = [(r, a) for r, a in broken]
                if len(suspects) == 1 or all(a for _, a in suspects):
                    for run, _ in suspects:
                        finish(
                            error_row(
                                run=run,
                                out_dir=trials_dir / run.id,
                                error="the worker process died (crash or out of memory)",
                            )
                        )
                else:
                    pending.extendleft((r, True) for r, _ in reversed(suspects))
    return [rows[run.id] for run in runs]


def run_evaluation(*, config: EvalConfig, out_dir: Path, progress: bool = True) -> list[dict]:
    """Runs the evaluation (module docstring) into ``out_dir``; returns one row per trial (the
    columns ``ROW_FIELDS``)."""
    from omnidex_drake.evaluation import six_task_report as report

    out_dir = Path(out_dir)
    runs = plan_runs(config=config)
    if not runs:
        raise ValueError("the evaluation has no trials: no suite trial matches the filters")
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "eval_config.yaml").write_text(yaml_dump_typed(config, schema=EvalConfig))
    start = time.perf_counter()
    done: list[dict] = []

    def record(row: dict) -> None:
        done.append(row)
        report.write_csv(rows=done, path=out_dir / "results.csv")

    if progress:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TextColumn,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        columns = (
            TextColumn("[bold]eval[/]"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[successes]} ok, {task.fields[errors]} errors"),
            TimeElapsedColumn(),
            TimeRemainingColumn(),
            TextColumn("{task.description}"),
        )
        with Progress(*columns) as bar:
            task = bar.add_task("", total=len(runs), successes=0, errors=0)

            def on_row(row: dict) -> None:
                record(row)
                bar.update(
                    task,
                    advance=1,
                    successes=sum(bool(r["success"]) for r in done),
                    errors=sum(bool(r["error"]) for r in done),
                    description=f"{row['id']}: "
                    + ("success" if row["success"] else str(row["failure"])[:40]),
                )

            rows = execute_runs(
                runs=runs, config=config, trials_dir=out_dir / "trials", on_row=on_row
            )
    else:
        rows = execute_runs(runs=runs, config=config, trials_dir=out_dir / "trials", on_row=record)
    report.write_results(
        rows=rows, out_dir=out_dir, config=config, wall_s=time.perf_counter() - start
    )
    return rows
