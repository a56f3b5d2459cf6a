"""Rehearsal (``evaluation/rehearsal.py``): the believed scene moves only the target object;
a rehearsal on the true pose predicts the execution; a rehearsal cannot see a wrong belief;
the main job executes the first rehearsed grasp that held, the first rehearsed one when none
did, and never rehearses with ``rehearsals`` 0; a firmer rehearsal raises the target force
under the hand's ceiling and a fragile object's limit, and the grasp runs at the force that
held."""

import dataclasses as dc
from types import SimpleNamespace

import numpy as np
import pytest
from pydrake.math import RigidTransform

from omnidex_drake.evaluation import pipeline
from omnidex_drake.evaluation import rehearsal as rehearsal_module
from omnidex_drake.evaluation.grasp_episode import (
    EpisodePlan,
    GraspRunConfig,
    execute_plan,
    plan_episode,
    target_forces,
)
from omnidex_drake.evaluation.outcome import GraspOutcome
from omnidex_drake.evaluation.pipeline import JobConfig, JobInputError, job_scenario, run_job
from omnidex_drake.evaluation.rehearsal import (
    Rehearsal,
    believed_plan,
    rehearse,
    rehearse_firmer,
)
from omnidex_drake.evaluation.station_grasp import demo_scenario, station_grasp
from omnidex_drake.objects import load_object_spec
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


def _job(
    monkeypatch,
    tmp_path,
    *,
    held: list[bool],
    rehearsals: int = 20,
    firmer: list[bool] | None = None,
    configs: list | None = None,
    **job,
):
    """Runs the default job with rehearsals whose verdicts are ``held`` in turn (False once
    they run out) and executions that succeed; with ``firmer``, the firmer rehearsals'
    verdicts in turn (off without). Returns the report and the grasps rehearsed and executed,
    in order; ``configs`` collects the execution settings each execution ran with; ``job``
    sets other JobConfig fields."""
    rehearsed, executed, firmed = [], [], []

    def fake_rehearse(*, grasp, config, **_):
        ok = held[len(rehearsed)] if len(rehearsed) < len(held) else False
        rehearsed.append(grasp)
        plan = SimpleNamespace(motion=object())
        outcome = _outcome(ok, "" if ok else "failed_dropped")
        return Rehearsal(plan=plan, outcome=outcome, config=config)

    def fake_firmer(*, rehearsal, factors, log, **_):
        if rehearsal.held:
            return rehearsal
        ok = firmer[len(firmed)] if len(firmed) < len(firmer) else False
        firmed.append(factors)
        config = dc.replace(
            rehearsal.config,
            target_force=dc.replace(rehearsal.config.target_force, safety_factor=6.0),
        )
        firm = Rehearsal(
            plan=rehearsal.plan,
            outcome=_outcome(ok, "" if ok else "failed_dropped"),
            config=config,
            firmer_by=2.0,
        )
        log(firm.summary())
        return firm if ok else dc.replace(rehearsal, firmer_failed=[firm.summary()])

    def fake_execute(*, plan, grasp, config, **_):
        executed.append(grasp)
        if configs is not None:
            configs.append(config)
        return _outcome(True)

    monkeypatch.setattr(pipeline, "rehearse", fake_rehearse)
    monkeypatch.setattr(pipeline, "rehearse_firmer", fake_firmer)
    monkeypatch.setattr(pipeline, "execute_plan", fake_execute)
    monkeypatch.setattr(
        pipeline, "run_grasp", lambda **_: pytest.fail("an unrehearsed grasp was executed")
    )
    config = JobConfig(
        max_candidates=5,
        rehearsals=rehearsals,
        firmer_factors=[2.0, 4.0] if firmer is not None else [],
        **job,
    )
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


def test_a_demo_runs_first_and_its_grasp_from_nearby_approaches_after_it(monkeypatch, tmp_path):
    from omnidex_drake.evaluation.six_tasks import SUITE, EvalConfig, TrialRun, trial_job_config

    (trial,) = [t for t in SUITE["one_shot"] if t.name == "can_demo"]
    run = TrialRun(id="can_demo", hand="inspire", variant="full", trial=trial, repeat=0, seed=0)
    demo = trial_job_config(run=run, config=EvalConfig(), prompt_dir=tmp_path / "prompt").demo
    report, rehearsed, executed = _job(monkeypatch, tmp_path, held=[False, True], demo=demo)
    # the demo is rehearsed before any other candidate is gathered to rank against it
    assert report.rejected_candidates[0].startswith("demo: rehearsed: failed_dropped")
    assert len(rehearsed) == 2 and executed == [rehearsed[1]]
    assert report.success and report.candidate.startswith("demo, tilt ")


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


def test_the_job_runs_a_grasp_at_the_firmer_force_that_held(monkeypatch, tmp_path):
    configs = []
    report, rehearsed, executed = _job(
        monkeypatch, tmp_path, held=[], firmer=[False, True], configs=configs
    )
    assert len(rehearsed) == 2 and executed == [rehearsed[1]]
    assert configs[0].target_force.safety_factor == 6.0  # the firmer rehearsal's settings
    assert report.success and "at 2x the safety factor" in report.rehearsal
    (first,) = [r for r in report.rejected_candidates if ": rehearsed: " in r]
    assert "; firmer: failed_dropped" in first and "at 2x the safety factor" in first
    assert any(k.startswith("rehearse_0_firmer_0") for k in report.timings_s)


def test_when_no_firmer_rehearsal_holds_the_first_grasp_runs_as_planned(monkeypatch, tmp_path):
    configs = []
    report, rehearsed, executed = _job(monkeypatch, tmp_path, held=[], firmer=[], configs=configs)
    assert executed == [rehearsed[0]]
    assert configs[0].target_force.safety_factor == GraspRunConfig().target_force.safety_factor
    assert report.rehearsal.startswith("failed_dropped") and "2x" not in report.rehearsal


@pytest.mark.parametrize("factors", [[1.0], [2.0, float("nan")], [0.5]])
def test_firmer_factors_that_do_not_raise_the_force_are_refused(factors, tmp_path):
    from omnidex_drake.evaluation.six_tasks import EvalConfig

    with pytest.raises(JobInputError, match="firmer_factors must each exceed 1"):
        run_job(config=JobConfig(firmer_factors=factors), out_dir=tmp_path)
    with pytest.raises(ValueError, match="firmer_factors must each exceed 1"):
        EvalConfig(firmer_factors=factors).validate()
    r = Rehearsal(plan=None, outcome=_outcome(False, "failed_dropped"), config=GraspRunConfig())
    with pytest.raises(ValueError, match="factors must each exceed 1"):
        rehearse_firmer(rehearsal=r, grasp=None, factors=factors)


def test_firmer_factors_round_trip_the_job_yaml():
    from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed

    config = dc.replace(JobConfig(), firmer_factors=[1.5, 3.0])
    back = yaml_load_typed(schema=JobConfig, data=yaml_dump_typed(config, schema=JobConfig))
    assert back.firmer_factors == [1.5, 3.0]
    assert JobConfig().firmer_factors == [2.0, 4.0]


def _planned(grasp, object_name: str, config: GraspRunConfig) -> EpisodePlan:
    """A plan of ``grasp`` on ``object_name`` without a scenario (for the force arithmetic)."""
    spec = load_object_spec(object_name)
    forces = target_forces(grasp=grasp, config=config, object_spec=spec)
    return EpisodePlan(
        scenario=None,
        X_WO=RigidTransform(),
        motion=object(),
        failure="",
        forces=forces,
        base={"target_force_N": forces},
        obj_spec=spec,
    )


def _firmer_calls(monkeypatch, *, held: bool = False) -> list[dict[str, float]]:
    """Replaces the rehearsal's simulation: each firmer rehearsal ``held`` or dropped; returns
    the target forces each was run with."""
    calls = []

    def fake(*, plan, config, **_):
        calls.append(plan.forces)
        o = _outcome(held, "" if held else "failed_dropped")
        o.target_force_N = plan.forces
        return Rehearsal(plan=plan, outcome=o, config=config)

    monkeypatch.setattr(rehearsal_module, "rehearse_plan", fake)
    return calls


def test_a_firmer_rehearsal_skips_factors_the_hands_ceiling_caps(monkeypatch, inspire_can):
    """The can's default F_target on the Inspire is 5.1 N; at 2x the safety factor it reaches
    the 10 N ceiling, so 4x would press no harder and is not rehearsed."""
    _, g = inspire_can
    calls = _firmer_calls(monkeypatch)
    plan = _planned(g, "can", GraspRunConfig())
    r = Rehearsal(plan=plan, outcome=_outcome(False, "failed_dropped"), config=GraspRunConfig())
    back = rehearse_firmer(rehearsal=r, grasp=g, factors=[2.0, 4.0])
    assert len(calls) == 1 and set(calls[0].values()) == {10.0}
    assert 5.0 < max(plan.forces.values()) < 6.0  # the planned forces are untouched
    assert back.plan is plan and not back.held
    assert len(back.firmer_failed) == 1 and "at 2x the safety factor" in back.firmer_failed[0]


def test_a_fragile_objects_limit_caps_the_firmer_rehearsals(monkeypatch, inspire_can):
    """The paper cup's F_target is capped by its 3 N limit shared among four fingers, so no
    firmer rehearsal is run: the fragility cap stays the ceiling of every rehearsal."""
    _, g = inspire_can
    calls = _firmer_calls(monkeypatch, held=True)
    plan = _planned(g, "paper_cup", GraspRunConfig())
    assert max(plan.forces.values()) == pytest.approx(0.5 * 3.0 / 4)
    r = Rehearsal(plan=plan, outcome=_outcome(False, "slipped"), config=GraspRunConfig())
    assert rehearse_firmer(rehearsal=r, grasp=g, factors=[2.0, 4.0, 8.0]).plan is plan
    assert calls == []


@pytest.mark.parametrize(
    "failure, success, force_feedback, motion",
    [
        ("failed_no_contact", False, True, True),  # never touched: force cannot mend it
        ("damage", False, True, True),  # too hard already
        ("", True, True, True),  # held
        ("failed_dropped", False, False, True),  # open-loop: no target force to raise
        ("failed_dropped", False, True, False),  # no motion
    ],
)
def test_firmer_rehearsals_leave_alone_what_force_cannot_mend(
    monkeypatch, inspire_can, failure, success, force_feedback, motion
):
    _, g = inspire_can
    calls = _firmer_calls(monkeypatch, held=True)
    config = GraspRunConfig(force_feedback=force_feedback)
    plan = _planned(g, "can", config)
    if not motion:
        plan = dc.replace(plan, motion=None)
    r = Rehearsal(plan=plan, outcome=_outcome(success, failure), config=config)
    assert rehearse_firmer(rehearsal=r, grasp=g, factors=[2.0]) is r
    assert calls == []


def test_a_firmer_rehearsal_holds_what_the_planned_force_dropped(retargeted_can):
    """The retargeted Inspire can grasp at the hardware settings (a locked finger holds where
    its force was read, 2.4 s closing) drops the can at the planned 5.1 N; at twice the safety
    factor (F_target at the 10 N ceiling) the rehearsal holds it, and so does the execution
    of that plan."""
    from omnidex_drake.evaluation.hardware_grasp import HARDWARE_RUN_CONFIG

    s = demo_scenario("inspire", "can")
    config = GraspRunConfig(**HARDWARE_RUN_CONFIG)
    r = rehearse(scenario=s, grasp=retargeted_can, config=config)
    assert r.outcome.failure == "failed_dropped"
    lines = []
    firm = rehearse_firmer(rehearsal=r, grasp=retargeted_can, factors=[2.0, 4.0], log=lines.append)
    assert firm.held and firm.firmer_by == 2.0 and firm.firmer_failed == []
    assert lines == [firm.summary()] and "F_target up to 10.0 N" in firm.summary()
    assert set(firm.plan.forces.values()) == {10.0}
    assert firm.plan.base["target_force_N"] == firm.plan.forces
    assert firm.plan.motion is r.plan.motion  # the same arm motion, a firmer grip
    assert firm.config.target_force.safety_factor == 2 * config.target_force.safety_factor
    assert max(r.plan.forces.values()) < 6.0
    real = execute_plan(plan=firm.plan, grasp=retargeted_can, config=firm.config)
    assert real.success and real.target_force_N == firm.plan.forces


def test_a_hardware_grasp_runs_at_the_firmer_force_its_rehearsal_found(retargeted_can):
    """At the hardware settings the planned force's rehearsal drops the can (the test above);
    with ``firmer_factors`` the devices' simulation runs the plan at the force that held."""
    from omnidex_drake.evaluation.hardware_grasp import HARDWARE_RUN_CONFIG, run_hardware_grasp
    from tests.test_hardware_station import _emulated

    ran = run_hardware_grasp(
        scenario=_emulated(demo_scenario("inspire", "can")),
        grasp=retargeted_can,
        config=GraspRunConfig(**HARDWARE_RUN_CONFIG),
        simulate_devices=True,
        rehearse=True,
        firmer_factors=[2.0, 4.0],
    )
    assert ran.rehearsal.startswith("held") and "at 2x the safety factor" in ran.rehearsal
    assert ran.final_phase != "NOT_STARTED" and "CLOSE" in ran.phase_times_s
    assert set(ran.target_force_N.values()) == {10.0}


def test_cli_firmer_needs_rehearse(retargeted_can, tmp_path, capsys, monkeypatch):
    import sys
    from pathlib import Path

    from omnidex_drake.cli import main

    path = tmp_path / "can.json"
    retargeted_can.save(path)
    hil = Path(__file__).parents[1] / "diagrams" / "scenarios" / "hil.yaml"
    argv = ["omnidex", "grasp", "--hardware", "--firmer", "--scenario", str(hil)]
    monkeypatch.setattr(sys, "argv", [*argv, "--grasp", str(path), "--out", str(tmp_path)])
    with pytest.raises(SystemExit) as e:
        main()
    assert e.value.code == 2
    captured = capsys.readouterr()
    assert "--firmer makes a rehearsal firmer: it needs --rehearse" in captured.err + captured.out


def test_a_slip_margin_makes_a_slipping_rehearsal_firmer(monkeypatch, inspire_can):
    """A rehearsal that held with 15 mm of slip: off by default; with a 1 cm margin it is
    repeated firmer, and the firmer one replaces it only where it slipped less."""
    _, g = inspire_can
    plan = _planned(g, "can", GraspRunConfig())
    slipping = _outcome(True)
    slipping.slip_m = 0.015
    r = Rehearsal(plan=plan, outcome=slipping, config=GraspRunConfig())
    calls = _firmer_calls(monkeypatch, held=True)
    assert rehearse_firmer(rehearsal=r, grasp=g, factors=[2.0]) is r and calls == []
    firm = rehearse_firmer(rehearsal=r, grasp=g, factors=[2.0], slip_margin_m=0.01)
    assert len(calls) == 1 and firm.firmer_by == 2.0  # the fake's slip is 0
    assert rehearse_firmer(rehearsal=r, grasp=g, factors=[2.0], slip_margin_m=0.02) is r

    def slips_more(*, plan, config, **_):
        o = _outcome(True)
        o.slip_m = 0.018
        return Rehearsal(plan=plan, outcome=o, config=config)

    monkeypatch.setattr(rehearsal_module, "rehearse_plan", slips_more)
    kept = rehearse_firmer(rehearsal=r, grasp=g, factors=[2.0], slip_margin_m=0.01)
    assert kept.plan is plan and kept.held and len(kept.firmer_failed) == 1


def test_a_negative_slip_margin_is_refused(tmp_path):
    from omnidex_drake.evaluation.six_tasks import EvalConfig

    with pytest.raises(JobInputError, match="firmer_slip_margin_m must be 0 or more, got -0.01"):
        run_job(config=JobConfig(firmer_slip_margin_m=-0.01), out_dir=tmp_path)
    with pytest.raises(ValueError, match="firmer_slip_margin_m must be 0 or more, got nan"):
        EvalConfig(firmer_slip_margin_m=float("nan")).validate()
    assert JobConfig().firmer_slip_margin_m == EvalConfig().firmer_slip_margin_m == 0.01
