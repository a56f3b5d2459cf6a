"""Rehearsal (``evaluation/rehearsal.py``): the believed scene moves only the target object;
a rehearsal on the true pose predicts the execution; a rehearsal cannot see a wrong belief;
the main job executes the first rehearsed grasp that held, the first rehearsed one when none
did, and never rehearses with ``rehearsals`` 0."""

import dataclasses as dc
from types import SimpleNamespace

import numpy as np
import pytest
from pydrake.math import RigidTransform

from omnidex_drake.evaluation import pipeline
from omnidex_drake.evaluation.grasp_episode import GraspRunConfig, execute_plan, plan_episode
from omnidex_drake.evaluation.outcome import GraspOutcome
from omnidex_drake.evaluation.pipeline import JobConfig, JobInputError, job_scenario, run_job
from omnidex_drake.evaluation.rehearsal import Rehearsal, believed_plan, rehearse
from omnidex_drake.evaluation.station_grasp import demo_scenario, station_grasp
from omnidex_drake.systems import SequencerConfig

SHORT = GraspRunConfig(close_time=0.6, sequencer=SequencerConfig(hold_time=0.3))


@pytest.fixture(scope="module")
def inspire_can():
    s = demo_scenario("inspire", "can")
    return s, station_grasp(s)


def _pose(scenario, instance: str) -> RigidTransform:
    (o,) = [o for o in scenario.objects if o.instance_name == instance]
    return o.X_WO.GetDeterministicValue()


def test_the_believed_plan_moves_only_the_target_object():
    scene = job_scenario(JobConfig(clutter=["bottle"]), object_model="can")
    grasp = station_grasp(demo_scenario("inspire", "can"))
    plan = plan_episode(scenario=scene, grasp=grasp, config=SHORT)
    target = plan.scenario.target_instance
    others = [o.instance_name for o in plan.scenario.objects if o.instance_name != target]
    assert others, "the scene should hold a clutter object"
    X_true = _pose(plan.scenario, target)
    X_believed = RigidTransform(X_true.rotation(), X_true.translation() + [0.03, -0.01, 0.0])
    b = believed_plan(plan=plan, X_WO_believed=X_believed)
    assert np.allclose(_pose(b.scenario, target).GetAsMatrix4(), X_believed.GetAsMatrix4())
    assert np.allclose(b.X_WO.GetAsMatrix4(), X_believed.GetAsMatrix4())
    for name in others:
        assert np.allclose(
            _pose(b.scenario, name).GetAsMatrix4(), _pose(plan.scenario, name).GetAsMatrix4()
        )
    # the original plan is untouched, the motion shared
    assert np.allclose(_pose(plan.scenario, target).GetAsMatrix4(), X_true.GetAsMatrix4())
    assert b.motion is plan.motion
    assert b.base["planned_object_error"] == [0.0, 0.0]
    with pytest.raises(ValueError, match="X_WO_believed"):
        believed_plan(plan=plan, X_WO_believed=np.full((4, 4), np.nan))


def test_a_rehearsal_on_the_true_pose_predicts_the_execution(inspire_can):
    s, g = inspire_can
    # no tail after a failure, as in the rehearsal, so that the end states compare
    config = GraspRunConfig(failure_tail=0.0, sequencer=SequencerConfig(hold_time=0.5))
    r = rehearse(scenario=s, grasp=g, config=config)
    assert r.plan.motion is not None
    real = execute_plan(plan=r.plan, grasp=g, config=config)
    assert r.held == real.success
    assert r.outcome.final_phase == real.final_phase
    assert abs(r.outcome.lift_height_m - real.lift_height_m) < 1e-3
    assert r.summary().startswith("held" if r.held else r.outcome.failure)


def test_a_rehearsal_cannot_see_a_wrong_belief(inspire_can):
    """Believing the can 8 cm to the side of where it stands: the rehearsal closes on the
    believed can, the real hand on air."""
    s, g = inspire_can
    X_WO = _pose(s, s.target_instance)
    wrong = RigidTransform(X_WO.rotation(), X_WO.translation() + [0.0, 0.08, 0.0])
    r = rehearse(scenario=s, grasp=g, config=SHORT, X_WO_planned=wrong)
    assert r.plan.motion is not None
    assert r.outcome.max_finger_force_N and max(r.outcome.max_finger_force_N.values()) > 0.5
    real = execute_plan(plan=r.plan, grasp=g, config=SHORT)
    assert not real.success
    assert max(real.max_finger_force_N.values()) < 0.5  # nothing there to touch


def _outcome(success: bool, failure: str = "") -> GraspOutcome:
    fingers = {"thumb": 1.0}
    return GraspOutcome(
        success=success,
        failure=failure,
        hand="inspire",
        object="can",
        force_feedback=True,
        final_phase="DONE" if success else "FAILED_DROPPED",
        phase_times_s={},
        object_position_at_phase_m={},
        object_in_hand_at_phase_m={},
        lift_height_m=0.1 if success else 0.0,
        slip_m=0.0,
        target_force_N=fingers,
        max_finger_force_N=fingers,
        final_finger_force_N=fingers,
        locked_fingers=[],
        fragility_limit_N=None,
        damage=False,
        min_hand_object_distance_m=None,
        sim_time_s=1.0,
        wall_time_s=1.0,
        real_time_factor=1.0,
        planning_time_s=0.0,
    )


def _job(monkeypatch, tmp_path, *, held: list[bool], rehearsals: int = 20):
    """Runs the default job with rehearsals whose verdicts are ``held`` in turn (False once
    they run out) and executions that succeed; returns the report and the grasps rehearsed
    and executed, in order."""
    rehearsed, executed = [], []

    def fake_rehearse(*, grasp, **_):
        ok = held[len(rehearsed)] if len(rehearsed) < len(held) else False
        rehearsed.append(grasp)
        plan = SimpleNamespace(motion=object())
        return Rehearsal(plan=plan, outcome=_outcome(ok, "" if ok else "failed_dropped"))

    def fake_execute(*, plan, grasp, **_):
        executed.append(grasp)
        return _outcome(True)

    monkeypatch.setattr(pipeline, "rehearse", fake_rehearse)
    monkeypatch.setattr(pipeline, "execute_plan", fake_execute)
    monkeypatch.setattr(
        pipeline, "run_grasp", lambda **_: pytest.fail("an unrehearsed grasp was executed")
    )
    config = JobConfig(max_candidates=5, rehearsals=rehearsals)
    return run_job(config=config, out_dir=tmp_path), rehearsed, executed


def test_the_job_executes_the_first_grasp_whose_rehearsal_held(monkeypatch, tmp_path):
    report, rehearsed, executed = _job(monkeypatch, tmp_path, held=[False, False, True])
    assert len(rehearsed) == 3 and executed == [rehearsed[2]]
    assert report.success and report.rehearsed == 3
    assert report.rehearsal.startswith("held")
    assert sum(": rehearsed: failed_dropped" in r for r in report.rejected_candidates) == 2
    assert "rehearse_" in " ".join(report.timings_s)


def test_when_no_rehearsal_holds_the_first_rehearsed_grasp_runs(monkeypatch, tmp_path):
    report, rehearsed, executed = _job(monkeypatch, tmp_path, held=[])
    assert len(rehearsed) >= 2  # every candidate that passed the checks was rehearsed
    assert executed == [rehearsed[0]]
    assert report.rehearsal.startswith("failed_dropped")
    assert report.rehearsed == len(rehearsed)


def test_the_rehearsals_stop_at_their_number(monkeypatch, tmp_path):
    report, rehearsed, executed = _job(monkeypatch, tmp_path, held=[], rehearsals=2)
    assert len(rehearsed) == 2 and executed == [rehearsed[0]]
    assert report.rehearsed == 2


def test_without_rehearsals_the_first_ranked_grasp_runs_unrehearsed(monkeypatch, tmp_path):
    calls = []

    def fake_run_grasp(*, grasp, **_):
        calls.append(grasp)
        return _outcome(True)

    monkeypatch.setattr(pipeline, "rehearse", lambda **_: pytest.fail("rehearsed"))
    monkeypatch.setattr(pipeline, "run_grasp", fake_run_grasp)
    report = run_job(config=JobConfig(max_candidates=5, rehearsals=0), out_dir=tmp_path)
    assert report.success and len(calls) == 1
    assert report.rehearsal == "" and report.rehearsed == 0


def test_a_negative_number_of_rehearsals_is_refused(tmp_path):
    with pytest.raises(JobInputError, match="rehearsals must be 0 or more, got -1"):
        run_job(config=JobConfig(rehearsals=-1), out_dir=tmp_path)


def test_the_cli_refuses_a_negative_number_of_rehearsals(tmp_path, capsys, monkeypatch):
    import sys

    from omnidex_drake.cli import main
    from omnidex_drake.evaluation.six_tasks import EvalConfig

    monkeypatch.setattr(sys, "argv", ["omnidex", "run", "--rehearsals=-1", "--out", str(tmp_path)])
    with pytest.raises(SystemExit) as e:
        main()
    assert e.value.code == 2
    captured = capsys.readouterr()
    assert "rehearsals must be 0 or more, got -1" in captured.out + captured.err
    with pytest.raises(ValueError, match="rehearsals must be 0 or more, got -2"):
        EvalConfig(rehearsals=-2).validate()


def test_rehearsals_round_trip_the_job_yaml():
    from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed

    config = dc.replace(JobConfig(), rehearsals=7)
    back = yaml_load_typed(schema=JobConfig, data=yaml_dump_typed(config, schema=JobConfig))
    assert back.rehearsals == 7


@pytest.fixture(scope="module")
def retargeted_can():
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    return offline_robot_grasp(hand="inspire", object_name="can", squeeze_offset=0.02).grasp


def test_a_hardware_grasp_moves_only_after_its_rehearsal_held(retargeted_can):
    """``run_hardware_grasp(rehearse=True)`` on the devices' simulation: the retargeted can
    grasp held in its rehearsal at the simulation's settings and then ran on the devices; at
    ``HARDWARE_RUN_CONFIG`` (a locked finger holds where its force was read, 2.4 s closing)
    the rehearsal dropped the can, and nothing moved."""
    from omnidex_drake.evaluation.hardware_grasp import HARDWARE_RUN_CONFIG, run_hardware_grasp
    from tests.test_hardware_station import _emulated

    s = _emulated(demo_scenario("inspire", "can"))
    ran = run_hardware_grasp(
        scenario=s,
        grasp=retargeted_can,
        config=GraspRunConfig(),
        simulate_devices=True,
        rehearse=True,
    )
    assert ran.rehearsal.startswith("held")
    assert ran.sim_time_s > 0 and "CLOSE" in ran.phase_times_s
    refused = run_hardware_grasp(
        scenario=s,
        grasp=retargeted_can,
        config=GraspRunConfig(**HARDWARE_RUN_CONFIG),
        simulate_devices=True,
        rehearse=True,
    )
    assert not refused.success
    assert refused.failure.startswith("rehearsal did not hold the object: failed_dropped")
    assert refused.final_phase == "NOT_STARTED" and refused.sim_time_s == 0.0
    assert refused.phase_times_s == {}
    unrehearsed = run_hardware_grasp(
        scenario=s, grasp=retargeted_can, config=GraspRunConfig(), simulate_devices=True
    )
    assert unrehearsed.rehearsal == ""


def test_cli_hardware_grasp_with_rehearse_refuses_a_grasp_that_drops(retargeted_can, tmp_path):
    """``omnidex grasp --hardware --rehearse`` on the emulators: the rehearsal at the hardware
    settings drops the can, so the command exits 1 before any motion."""
    import json
    from pathlib import Path

    from tests.test_cli import run

    path = tmp_path / "can.json"
    retargeted_can.save(path)
    hil = Path(__file__).parents[1] / "diagrams" / "scenarios" / "hil.yaml"
    out = tmp_path / "out"
    result = run(
        "grasp",
        "--hardware",
        "--rehearse",
        "--scenario",
        str(hil),
        "--grasp",
        str(path),
        "--out",
        str(out),
    )
    assert result.returncode == 1, result.stdout + result.stderr
    outcome = json.loads((out / "outcome.json").read_text())
    assert outcome["failure"].startswith("rehearsal did not hold the object")
    assert outcome["final_phase"] == "NOT_STARTED" and outcome["commands_beyond_limits"] == 0
    assert not (out / "device_simulation.json").exists()
