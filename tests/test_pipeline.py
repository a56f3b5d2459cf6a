"""The main job (``omnidex run``): bad requests fail before anything runs, naming the problem;
the embedded default grasps its object end to end (slow)."""

import json

import cv2
import numpy as np
import pytest
from typer.testing import CliRunner

from omnidex_drake.cli import app
from omnidex_drake.evaluation.pipeline import JobConfig, JobInputError, run_job


@pytest.mark.parametrize(
    "config, message",
    [
        (JobConfig(object="teapot"), "unknown object 'teapot'"),
        (JobConfig(prompt="grasp the can by its handle"), "handle"),
        (JobConfig(prompt="pick up the mug"), "names the mug, but the scene holds the can"),
        (JobConfig(point=[700.0, 10.0]), "outside the 640x480 image"),
        (JobConfig(point=[1.0, 2.0], demo="x.json"), "at most one of"),
        (JobConfig(clutter=["teapot"]), "clutter: unknown object 'teapot'"),
        (JobConfig(mesh="nothing.obj"), "needs its mass"),
        (JobConfig(object_pose=[0.5, 0.0]), "object_pose must be x, y"),
    ],
)
def test_bad_requests_are_named(config, message, tmp_path):
    with pytest.raises(ValueError, match=message):
        run_job(config=config, out_dir=tmp_path)


def test_an_empty_mask_and_a_demo_without_a_hand_are_named(tmp_path):
    empty = tmp_path / "mask.png"
    cv2.imwrite(str(empty), np.zeros((480, 640), np.uint8))
    with pytest.raises(JobInputError, match="the mask is empty"):
        run_job(config=JobConfig(mask=str(empty)), out_dir=tmp_path / "a")
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps({"frame": "object", "handedness": "right"}))
    with pytest.raises(JobInputError, match="holds no human hand"):
        run_job(config=JobConfig(demo=str(demo)), out_dir=tmp_path / "b")
    with pytest.raises(JobInputError, match="does not exist"):
        run_job(config=JobConfig(demo=str(tmp_path / "none.json")), out_dir=tmp_path / "c")


def test_no_human_grasp_is_a_failed_report_not_an_error(tmp_path):
    # the mug's handle faces away from the robot (+x of O toward +x of W), and the one
    # approach allowed, straight from the robot at 45°, meets the body first
    config = JobConfig(
        object="mug", prompt="grasp the mug by its handle", object_pose=[0.55, 0.0, 0.0]
    )
    config.source.tilts_deg, config.source.yaws_deg = [45.0], [0.0]
    report = run_job(config=config, out_dir=tmp_path)
    assert not report.success and report.failure.startswith("no_grasp: ")
    assert "another part is in the way of the handle" in report.failure
    assert report.execution is None and report.intent_score == 0.0
    assert (tmp_path / "outcome.json").is_file()


def test_cli_run_reports_a_bad_request_and_exits_2(tmp_path):
    import sys

    from omnidex_drake.cli import main

    argv = sys.argv
    sys.argv = ["omnidex", "run", "--object", "teapot", "--out", str(tmp_path)]
    try:
        with pytest.raises(SystemExit) as e:
            main()
    finally:
        sys.argv = argv
    assert e.value.code == 2


@pytest.mark.slow
def test_omnidex_run_grasps_the_default_object(tmp_path):
    """The README's main job: no arguments but the output folder."""
    result = CliRunner().invoke(app, ["run", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    report = json.loads((tmp_path / "outcome.json").read_text())
    assert report["success"] and report["failure"] == ""
    assert report["object"] == "can" and report["hand"] == "inspire"
    assert report["lift_height_m"] > 0.08
    assert report["intent_score"] == 1.0  # a whole-object prompt, touched
    assert report["object_pose_error"][0] < 0.005 and report["object_pose_error"][1] < 5.0
    assert not report["damage"]
    stages = report["timings_s"]
    for stage in ("scene", "intent", "observe", "perceive", "execute", "total"):
        assert stage in stages
    for name in (
        "outcome.json",
        "summary.md",
        "observation.png",
        "forces.png",
        "joints.png",
        "recording.html",
        "robot_grasp.json",
    ):
        assert (tmp_path / name).is_file(), name
    assert "SUCCESS" in (tmp_path / "summary.md").read_text()


def test_ranked_candidates_run_those_that_carry_the_object_then_the_best_opposed_first(
    tmp_path, monkeypatch
):
    """``rank_candidates``: of the checked grasps gathered, those whose fingertips carry the
    object with at most ``rank_hold_ratio`` F_target (1.5 here; off by default) run first,
    each group the one whose thumb pushes most squarely against the fingers first; 1 keeps
    the source's order. The arm's plan is replaced by an IK rejection so that every checked
    grasp is executed in turn (without rehearsals, tests/test_rehearsal.py)."""
    from types import SimpleNamespace

    from omnidex_drake.evaluation import pipeline
    from omnidex_drake.evaluation.grasp_episode import target_forces
    from omnidex_drake.retarget import grasp_balance

    needs = {}
    real_holding_force = pipeline.holding_force

    def recording_holding_force(*, grasp, **kw):
        needs[id(grasp)] = real_holding_force(grasp=grasp, **kw)
        return needs[id(grasp)]

    monkeypatch.setattr(pipeline, "holding_force", recording_holding_force)

    def executed_keys(rank: int) -> list[tuple[bool, float]]:
        seen = []
        config = JobConfig(
            max_candidates=8,
            rank_candidates=rank,
            rank_hold_ratio=1.5,
            recentre_max_m=0.04,
            rehearsals=0,
        )

        def rejecting_run_grasp(*, grasp, config: object, **_):
            need = needs[id(grasp)]
            forces = target_forces(grasp=grasp, config=config)
            ratio = need.force_N / min(forces[f] for f in need.touching or forces)
            cos = grasp_balance(grasp=grasp).thumb_opposition
            seen.append((bool(ratio > 1.5), 1.0 if cos is None else cos))
            return SimpleNamespace(failure="ik_infeasible: (test) no arm motion")

        monkeypatch.setattr(pipeline, "run_grasp", rejecting_run_grasp)
        report = run_job(config=config, out_dir=tmp_path / f"rank{rank}")
        assert report.failure.startswith("no_grasp: ") and report.execution is None
        assert sum("(test) no arm motion" in r for r in report.rejected_candidates) == len(seen)
        return seen

    in_order = executed_keys(1)
    ranked = executed_keys(3)
    assert len(in_order) >= 3, "the can's first candidates should pass the checks"
    assert sorted(ranked) == sorted(in_order)  # the same grasps, another order
    assert ranked[0] == min(in_order[:3])
    # each pass after the third executes the best of three; the two left run best first
    assert ranked[-2] <= ranked[-1]


def test_candidate_counts_below_one_are_refused(tmp_path):
    for name in ("max_candidates", "rank_candidates"):
        with pytest.raises(JobInputError, match=f"{name} must be at least 1, got 0"):
            run_job(config=JobConfig(**{name: 0}), out_dir=tmp_path)
