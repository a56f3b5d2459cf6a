"""The six-task evaluation: the suite's trials and prompts, the plan of runs, Table III's
aggregation and files from hand-made rows, crashed trials as error rows, and one small
end-to-end evaluation (slow)."""

import csv
import os
from pathlib import Path

import cv2
import numpy as np
import pytest
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed

from omnidex_drake.evaluation import six_task_report as report
from omnidex_drake.evaluation.pipeline import job_scenario
from omnidex_drake.evaluation.six_tasks import (
    PROMPT_KINDS,
    ROW_FIELDS,
    VARIANTS,
    EvalConfig,
    TrialRun,
    TrialSpec,
    error_row,
    execute_runs,
    plan_runs,
    run_trial,
    six_task_suite,
    trial_job_config,
)
from omnidex_drake.generation.intent import ONE_SHOT, REGION_POINT, TASKS, parse_intent
from omnidex_drake.generation.prompts import MaskPrompt, PointPrompt
from omnidex_drake.human import load_hands
from omnidex_drake.objects import available_objects, load_object_spec
from omnidex_drake.objects.geometry import ObjectGeometry
from omnidex_drake.station.observation import observe

SUITE = six_task_suite()
ALL_TRIALS = [t for trials in SUITE.values() for t in trials]


def _run(trial: TrialSpec, hand: str = "inspire", variant: str = "full") -> TrialRun:
    return TrialRun(
        id=f"{hand}-{variant}-{trial.task}-{trial.name}-0",
        trial=trial,
        hand=hand,
        variant=variant,
        repeat=0,
        seed=3,
    )


def test_every_task_has_trials_of_catalogue_objects_and_their_parts():
    assert list(SUITE) == list(TASKS)
    for task, trials in SUITE.items():
        assert trials, task
        assert len({t.name for t in trials}) == len(trials), task
        for t in trials:
            assert t.task == task and t.kind in PROMPT_KINDS
            assert t.object in available_objects(), t.key
            parts = [p.name for p in load_object_spec(t.object).parts]
            for p in (t.part, t.free_part):
                assert p is None or p in parts, (t.key, p)
            assert all(c in available_objects() for c in t.clutter), t.key
    assert {t.object for t in ALL_TRIALS} == set(available_objects())
    # the tasks' own prompts: visual ones in the region task, demos in one-shot
    assert {t.kind for t in SUITE[REGION_POINT]} == {"point", "mask"}
    assert {t.kind for t in SUITE[ONE_SHOT]} == {"demo"}


@pytest.mark.parametrize("trial", ALL_TRIALS, ids=lambda t: t.key)
def test_each_prompt_reads_as_its_task_object_and_parts(trial):
    if trial.kind in ("point", "mask"):
        visual = PointPrompt(u=320.0, v=240.0, text=trial.prompt)
        intent = parse_intent(text=trial.prompt, prompt=visual)
    else:
        intent = parse_intent(text=trial.prompt)  # a demo's words say one-shot by themselves
    assert intent.object_name == trial.object
    assert intent.task == trial.task
    if trial.kind == "":  # a visual prompt or a demo, not the words, shows the part
        assert (intent.part, intent.free_part) == (trial.part, trial.free_part)


@pytest.mark.parametrize(
    "trial", [t for t in SUITE[REGION_POINT] if t.kind in ("point", "mask")], ids=lambda t: t.key
)
def test_point_and_mask_prompts_lie_in_the_image_on_the_target_part(trial, tmp_path):
    job = trial_job_config(run=_run(trial), config=EvalConfig(), prompt_dir=tmp_path)
    scene = job_scenario(job, object_model=trial.object)
    obs = observe(scenario=scene, noise_scale=0.0)
    instance = scene.objects[0].instance_name
    on_object = obs.true_masks[instance]
    K = obs.intrinsics
    if trial.kind == "point":
        u, v = job.point
        assert 0 <= u < K.width and 0 <= v < K.height
        pixels = [(int(round(u)), int(round(v)))]
        assert on_object[pixels[0][1], pixels[0][0]]
        PointPrompt(u=u, v=v, text=trial.prompt).validate(width=K.width, height=K.height)
    else:
        mask = cv2.imread(job.mask, cv2.IMREAD_UNCHANGED) > 0
        assert mask.shape == (K.height, K.width) and mask.sum() >= 4
        assert (mask & on_object).sum() == mask.sum()  # every marked pixel on the object
        MaskPrompt(mask=mask, text=trial.prompt).validate(width=K.width, height=K.height)
        rows, cols = np.nonzero(mask)
        pixels = list(
            zip(cols[:: max(1, len(cols) // 20)], rows[:: max(1, len(rows) // 20)], strict=True)
        )
    # the pixels' surface (the clean depth, back-projected) is on the part the trial means
    geometry = ObjectGeometry(object_name=trial.object)
    X_OC = obs.true_X_WO[instance].inverse() @ obs.X_WC
    valid = [(c, r) for c, r in pixels if obs.depth[r, c] > 0]  # 0: no depth return there
    assert len(valid) >= len(pixels) / 2
    for col, row in valid:
        z = obs.depth[row, col]
        p_C = np.array([(col - K.ppx) * z / K.fx, (row - K.ppy) * z / K.fy, z])
        distance = geometry.nearest(X_OC.multiply(p_C), part=trial.part)[0]
        assert abs(distance) < 0.003, (trial.key, col, row, distance)


@pytest.mark.parametrize("trial", SUITE[ONE_SHOT], ids=lambda t: t.key)
def test_demo_files_hold_a_human_hand_on_the_part_in_the_object_frame(trial, tmp_path):
    job = trial_job_config(run=_run(trial), config=EvalConfig(), prompt_dir=tmp_path)
    assert Path(job.demo).parent == tmp_path
    (hand,) = load_hands(job.demo)
    assert hand.frame == "object" and hand.handedness == "right"
    geometry = ObjectGeometry(object_name=trial.object)
    tips = hand.keypoints[[4, 8, 12, 16, 20]]
    gaps = geometry.signed_distances(tips, part=trial.part)
    assert np.sum(gaps < 0.02) >= 3, gaps  # the fingertips on the part's surface


def test_variants_set_the_ablations_and_every_variant_hallucinates(tmp_path):
    trial = SUITE["semantic"][0]
    jobs = {
        v: trial_job_config(run=_run(trial, variant=v), config=EvalConfig(), prompt_dir=tmp_path)
        for v in VARIANTS
    }
    assert (jobs["full"].transfer, jobs["full"].force_feedback) == (True, True)
    assert (jobs["no_force"].transfer, jobs["no_force"].force_feedback) == (True, False)
    assert (jobs["no_transfer"].transfer, jobs["no_transfer"].force_feedback) == (False, True)
    for job in jobs.values():
        h = job.source.hallucination
        assert h.enabled and h.seed == 3 and job.seed == 3
        assert (h.max_shift_m, h.max_yaw_deg) == (0.03, 20.0)
    # the mug turned with its handle toward the robot's right, where the job would place it
    assert trial.yaw_deg == -90.0 and jobs["full"].object_pose[2] == -90.0
    assert jobs["full"].object_pose[:2] == pytest.approx([0.58, -0.006], abs=0.01)
    standing = trial_job_config(
        run=_run(SUITE["clutter"][0]), config=EvalConfig(), prompt_dir=tmp_path
    )
    assert standing.object_pose == [] and standing.clutter == ["mug", "bottle", "cracker_box"]


def test_the_plan_covers_hands_variants_tasks_and_repetitions():
    n = len(ALL_TRIALS)
    runs = plan_runs(config=EvalConfig(trials=2))
    assert len(runs) == 3 * 3 * n * 2
    assert len({r.id for r in runs}) == len(runs)
    # one seed per trial and repetition, shared by every hand and variant
    seeds = {}
    for r in runs:
        seeds.setdefault((r.trial.key, r.repeat), set()).add(r.seed)
    assert all(len(s) == 1 for s in seeds.values())
    assert len({next(iter(s)) for s in seeds.values()}) == len(seeds)
    quick = plan_runs(config=EvalConfig(quick=True))
    assert len(quick) == 6 * 3 and {r.hand for r in quick} == {"inspire"}
    assert [r.trial for r in quick[:6]] == [SUITE[t][0] for t in TASKS]
    mugs = plan_runs(config=EvalConfig(hands=["leap"], objects=["mug"], tasks=["handover"]))
    assert [(r.hand, r.trial.key) for r in mugs] == [("leap", "handover/mug")] * 3
    # by trial name: every task's trial of that name, with the other filters
    named = plan_runs(config=EvalConfig(trial_names=["can_point", "egg"], variants=["full"]))
    assert [r.id for r in named] == [
        f"{h}-full-{t}-0"
        for h in ("inspire", "leap", "shadow")
        for t in ("region_point-can_point", "fragile-egg")
    ]
    assert not plan_runs(config=EvalConfig(trial_names=["egg"], tasks=["semantic"]))


def test_eval_config_round_trips_yaml_and_rejects_unknown_names():
    config = EvalConfig(hands=["shadow"], tasks=["fragile"], variants=["full"], trials=3)
    config.hallucination.max_yaw_deg = 10.0
    text = yaml_dump_typed(config, schema=EvalConfig)
    assert yaml_load_typed(schema=EvalConfig, data=text) == config
    spec = SUITE["handover"][0]
    assert yaml_load_typed(schema=TrialSpec, data=yaml_dump_typed(spec)) == spec
    with pytest.raises(ValueError, match="unknown hand.*'robotiq'.*unknown task.*'juggle'"):
        EvalConfig(hands=["robotiq"], tasks=["juggle"]).validate()
    with pytest.raises(ValueError, match="unknown variant"):
        plan_runs(config=EvalConfig(variants=["no_camera"]))
    with pytest.raises(ValueError, match=r"unknown trial name\(s\) \['can_pont'\].*'can_point'"):
        plan_runs(config=EvalConfig(trial_names=["can_pont"]))


def _row(hand, variant, task, obj, success, rating, failure="", error="", damage=False):
    return {
        **dict.fromkeys(ROW_FIELDS, ""),
        "id": f"{hand}-{variant}-{task}-{obj}",
        "hand": hand,
        "variant": variant,
        "task": task,
        "object": obj,
        "category": load_object_spec(obj).category,
        "prompt": f"pick up the {obj}",
        "success": success,
        "failure": failure,
        "error": error,
        "intent_rating": rating,
        "lift_height_m": 0.09 if success else 0.0,
        "damage": damage,
    }


ROWS = [
    _row("inspire", "full", "semantic", "mug", True, 5.0),
    _row("inspire", "full", "semantic", "bottle", False, 1.0, "failed_dropped"),
    _row("inspire", "full", "handover", "mug", True, 4.2),
    _row("inspire", "no_force", "semantic", "mug", False, 1.0, "slipped", damage=True),
    _row("inspire", "no_force", "handover", "mug", False, 1.0, "error", "RuntimeError: boom"),
    _row("leap", "full", "semantic", "mug", False, 2.0, "no_grasp: tilt 45°: ik_infeasible"),
]


def test_table_iii_and_the_category_table_from_hand_made_rows():
    lines = report.table_iii(ROWS)
    assert lines[0] == (
        "| Hand | Method | Semantic Suc. | Semantic Inten. | Handover Suc. | Handover Inten. "
        "| Avg. Suc. | Avg. Inten. | n |"
    )
    body = lines[2:]
    # semantic 1/2 and rating (5 + 1)/2; handover 1/1 at 4.2; averages over the two tasks
    assert body[0] == "| inspire | OmniDexGrasp | 50.0 | 3.00 | 100.0 | 4.20 | 75.0 | 3.60 | 3 |"
    assert body[1] == "| inspire | w/o force | 0.0 | 1.00 | 0.0 | 1.00 | 0.0 | 1.00 | 2 |"
    assert body[2] == "| leap | OmniDexGrasp | 0.0 | 2.00 | – | – | 0.0 | 2.00 | 1 |"
    categories = report.category_table(ROWS)
    assert categories[0] == "| Hand | Method | handle | liquid_container |"
    assert categories[2] == "| inspire | OmniDexGrasp | 100.0 (2/2) | 0.0 (0/1) |"
    assert categories[4] == "| leap | OmniDexGrasp | 0.0 (0/1) | – |"
    failures = report.failure_table(ROWS)
    assert "| failed_dropped | 1 | 0 |" in failures and "| error | 0 | 1 |" in failures
    assert "| no_grasp | 1 | 0 |" in failures and "| slipped | 0 | 1 |" in failures
    assert failures[-1] == "| (damaged: over the fragility limit) | 0 | 1 |"
    assert report.failure_kind("no_grasp: tilt 45°: x") == "no_grasp"
    assert report.failure_kind("failed_dropped (slip 3 cm)") == "failed_dropped"


def test_the_writers_make_csv_markdown_and_plots_that_read_back_alike(tmp_path):
    files = report.write_results(rows=ROWS, out_dir=tmp_path, config=EvalConfig(), wall_s=90.0)
    for path in files.values():
        assert Path(path).is_file() and Path(path).stat().st_size > 0
    with open(tmp_path / "results.csv", newline="") as f:
        header = next(csv.reader(f))
    assert header == list(ROW_FIELDS)
    back = report.read_csv(tmp_path / "results.csv")
    assert len(back) == len(ROWS)
    assert report.table_iii(back) == report.table_iii(ROWS)  # strings aggregate the same
    md = (tmp_path / "results.md").read_text()
    assert "## Six tasks (Table III)" in md and "## Success per object category (%)" in md
    assert "| inspire | OmniDexGrasp | 50.0 | 3.00 | 100.0 | 4.20 | 75.0 | 3.60 | 3 |" in md
    assert "6 trials, 2 successes, 1 ended in an error" in md
    assert "Wall time 1.5 min" in md and "up to 3 cm, 20°" in md
    assert "Rehearsals: up to 20 grasps per trial" in md
    report.write_results(rows=ROWS, out_dir=tmp_path / "off", config=EvalConfig(rehearsals=0))
    assert "Rehearsals off (the paper's method" in (tmp_path / "off" / "results.md").read_text()


def test_a_trial_that_raises_becomes_an_error_row(tmp_path):
    bad = TrialSpec(task="semantic", name="nothing", object="can", prompt="grasp the unicorn")
    row = run_trial(run=_run(bad), config=EvalConfig(), out_dir=tmp_path / "t")
    assert row["success"] is False and row["failure"] == "error"
    assert "JobInputError" in row["error"] and "unicorn" in row["error"]
    assert row["intent_rating"] == 1.0 and row["category"] == "cylinder"
    assert "Traceback" in (tmp_path / "t" / "error.txt").read_text()
    assert (tmp_path / "t" / "log.txt").is_file()


def fake_worker(run: TrialRun, config: EvalConfig, out_dir: str) -> dict:
    """A stand-in for the trial worker: "crash" kills its process, "raise" raises."""
    if run.trial.name == "crash":
        os._exit(3)
    if run.trial.name == "raise":
        raise RuntimeError("a worker bug")
    row = error_row(run=run, out_dir=Path(out_dir), error="")
    row.update(success=True, failure="", intent_rating=5.0)
    return row


def test_a_crashed_or_raising_worker_is_an_error_row_and_the_others_still_run(tmp_path):
    names = ["crash", "a", "raise", "b"]  # the crash takes "a" down with it: "a" runs again
    runs = [_run(TrialSpec(task="semantic", name=n, object="can")) for n in names]
    seen = []
    rows = execute_runs(
        runs=runs,
        config=EvalConfig(processes=2),
        trials_dir=tmp_path,
        on_row=lambda r: seen.append(r["id"]),
        worker=fake_worker,
    )
    assert [r["id"] for r in rows] == [r.id for r in runs]
    assert sorted(seen) == sorted(r.id for r in runs)  # each reported once
    by_name = dict(zip(names, rows, strict=True))
    for n in ("a", "b"):
        assert by_name[n]["success"] is True and by_name[n]["error"] == ""
    assert "worker process died" in by_name["crash"]["error"]
    assert "a worker bug" in by_name["raise"]["error"]
    assert by_name["crash"]["failure"] == by_name["raise"]["failure"] == "error"


@pytest.mark.slow
def test_the_smallest_evaluation_runs_end_to_end(tmp_path):
    from omnidex_drake.evaluation.six_tasks import run_evaluation

    config = EvalConfig(
        hands=["inspire"], tasks=["fragile"], objects=["paper_cup"], variants=["full"],
        processes=1, quick=True,
    )  # fmt: skip
    rows = run_evaluation(config=config, out_dir=tmp_path, progress=False)
    assert len(rows) == 1
    (row,) = rows
    assert row["error"] == "", row["error"]
    assert row["task"] == "fragile" and row["object"] == "paper_cup"
    trial_dir = Path(row["out_dir"])
    assert trial_dir.parent == tmp_path / "trials"
    for name in ("job.yaml", "log.txt", "outcome.json", "summary.md"):
        assert (trial_dir / name).is_file(), name
    for name in ("results.csv", "results.md", "success_by_task.png", "intent_by_task.png"):
        assert (tmp_path / name).is_file(), name
    assert (tmp_path / "eval_config.yaml").is_file()
    back = report.read_csv(tmp_path / "results.csv")
    assert [r["id"] for r in back] == [row["id"]]
    md = (tmp_path / "results.md").read_text()
    assert "| inspire | OmniDexGrasp |" in md and "Fragile Suc." in md


def test_the_eval_command_refuses_unknown_names(tmp_path):
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, "-m", "omnidex_drake.cli", "eval", "--hand", "inspire,robotiq",
         "--task", "juggle", "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert result.returncode == 2
    assert "robotiq" in result.stderr and "juggle" in result.stderr
    assert not (tmp_path / "results.csv").exists()


def test_the_eval_command_lists_the_suite_and_filters_by_trial_name(tmp_path):
    from typer.testing import CliRunner

    from omnidex_drake.cli import app

    listed = CliRunner().invoke(app, ["eval", "--list-trials", "--out", str(tmp_path)])
    assert listed.exit_code == 0, listed.output
    for specs in SUITE.values():
        for t in specs:
            assert t.name in listed.output
    assert not (tmp_path / "results.csv").exists()
    bad = CliRunner().invoke(app, ["eval", "--trial", "can_pont", "--out", str(tmp_path)])
    assert bad.exit_code != 0 and "can_pont" in str(bad.output) + str(bad.exception)
