"""Grasp execution in simulation: bad input refused before motion, an infeasible plan gives no
motion, and a short episode runs the sequence with every command inside its bounds."""

import dataclasses as dc
import json

import numpy as np
import pytest

from omnidex_drake.evaluation.grasp_episode import (
    GraspInputError,
    GraspRunConfig,
    run_grasp,
    symmetric_grasp_poses,
)
from omnidex_drake.evaluation.station_grasp import demo_scenario, station_grasp
from omnidex_drake.systems import SequencerConfig


@pytest.fixture(scope="module")
def inspire_can():
    s = demo_scenario("inspire", "can")
    return s, station_grasp(s)


def test_a_grasp_for_another_hand_is_refused(inspire_can):
    s, g = inspire_can
    with pytest.raises(GraspInputError, match="grasp is for the 'leap' hand"):
        run_grasp(scenario=s, grasp=dc.replace(g, hand="leap"))


def test_nan_in_a_grasp_is_refused(inspire_can):
    s, g = inspire_can
    bad = dc.replace(g, actuators_squeeze=[np.nan] + g.actuators_squeeze[1:])
    with pytest.raises(GraspInputError, match="actuators_squeeze contains NaN"):
        run_grasp(scenario=s, grasp=bad)
    X = np.array(g.X_OH)
    X[0, 0] = 2.0
    with pytest.raises(GraspInputError, match="not a 4×4 rigid transform"):
        run_grasp(scenario=s, grasp=dc.replace(g, X_OH=X.tolist()))


def test_a_grasp_of_another_object_is_refused(inspire_can):
    s, g = inspire_can
    with pytest.raises(GraspInputError, match="grasp is of a 'mug'"):
        run_grasp(scenario=s, grasp=dc.replace(g, object="mug"))


def test_unknown_finger_in_target_forces_is_refused(inspire_can):
    s, g = inspire_can
    with pytest.raises(GraspInputError, match="unknown fingers"):
        run_grasp(scenario=s, grasp=g, config=GraspRunConfig(target_force_N={"toe": 1.0}))


def test_an_unreachable_grasp_fails_without_motion(inspire_can, tmp_path):
    s, g = inspire_can
    X = np.array(g.X_OH)
    X[:3, 3] += [2.5, 0.0, 0.0]  # 2.5 m beyond the object: out of the arm's reach
    outcome = run_grasp(scenario=s, grasp=dc.replace(g, X_OH=X.tolist()), out_dir=tmp_path)
    assert not outcome.success
    assert outcome.failure.startswith("ik_infeasible")
    assert outcome.sim_time_s == 0.0 and outcome.final_phase == "FAILED_IK"
    assert json.loads((tmp_path / "outcome.json").read_text())["success"] is False


def test_symmetric_alternatives_put_the_natural_reach_first(inspire_can):
    from pydrake.math import RigidTransform

    X_WO = RigidTransform([0.6, 0.0, 0.0])
    poses = symmetric_grasp_poses(
        X_WO=X_WO, X_OH=RigidTransform(), symmetry="continuous", p_WR=[0, 0, 0], count=8
    )
    assert len(poses) == 8
    z = [X.rotation().matrix()[:, 2] for X in poses]
    # the first has the fingers (+z_H) pointing away from the base (+x here)
    assert z[0] @ [1.0, 0.0, 0.0] == pytest.approx(max(v @ [1.0, 0.0, 0.0] for v in z))
    assert (
        len(
            symmetric_grasp_poses(X_WO=X_WO, X_OH=RigidTransform(), symmetry="none", p_WR=[0, 0, 0])
        )
        == 1
    )
    assert (
        len(
            symmetric_grasp_poses(
                X_WO=X_WO, X_OH=RigidTransform(), symmetry="n-fold:2", p_WR=[0, 0, 0]
            )
        )
        == 2
    )


@pytest.mark.parametrize("force_feedback", [True, False])
def test_an_episode_runs_the_sequence_within_bounds(inspire_can, tmp_path, force_feedback):
    s, g = inspire_can
    config = GraspRunConfig(
        force_feedback=force_feedback,
        close_time=0.6,
        sequencer=SequencerConfig(hold_time=0.3, close_timeout=2.0),
    )
    outcome = run_grasp(scenario=s, grasp=g, config=config, out_dir=tmp_path)
    phases = list(outcome.phase_times_s)
    assert phases[:4] == ["MOVE_TO_PREGRASP", "OPEN", "ADVANCE", "CLOSE"]
    times = list(outcome.phase_times_s.values())
    assert times == sorted(times)
    assert outcome.final_phase in ("DONE", "FAILED_DROPPED", "FAILED_NO_CONTACT")
    assert max(outcome.max_finger_force_N.values()) > 0.5  # the fingers touched the can
    if not force_feedback:
        assert outcome.locked_fingers == []
    for name in ("outcome.json", "forces.png", "joints.png"):
        assert (tmp_path / name).is_file()
    saved = json.loads((tmp_path / "outcome.json").read_text())
    assert saved["force_feedback"] is force_feedback
    assert saved["real_time_factor"] > 0


@pytest.mark.slow
def test_force_feedback_spares_a_fragile_object_that_open_loop_crushes():
    """Paper Table III's "without force" ablation on the paper cup (3 N): the force-aware
    closing stays under the limit; open-loop position control to q_squeeze exceeds it."""
    s = demo_scenario("inspire", "paper_cup")
    g = station_grasp(s)
    aware = run_grasp(scenario=s, grasp=g, config=GraspRunConfig(force_feedback=True))
    blind = run_grasp(scenario=s, grasp=g, config=GraspRunConfig(force_feedback=False))
    assert aware.fragility_limit_N == pytest.approx(3.0)
    assert max(aware.max_finger_force_N.values()) < 3.0 and not aware.damage
    assert blind.damage or blind.failure == "failed_dropped"
    assert max(blind.max_finger_force_N.values()) > 3.0


@pytest.mark.slow
def test_the_station_grasp_lifts_and_holds_the_bottle():
    s = demo_scenario("inspire", "bottle")
    outcome = run_grasp(scenario=s, grasp=station_grasp(s))
    assert outcome.success, outcome.failure
    assert outcome.lift_height_m >= 0.08
    assert outcome.phase_times_s["DONE"] - outcome.phase_times_s["HOLD"] >= 2.0 - 1e-6
    assert outcome.slip_m < 0.02


@pytest.mark.slow
def test_a_retargeted_human_grasp_lifts_and_holds_the_can(tmp_path):
    """The whole transfer in simulation: a human grasp of the can (the offline proposer: the
    hand reaching in from above the side at 45°), retargeted to the Inspire with its
    pre-grasp (wrist backed off) and squeeze (2 cm) poses, executed on Gen3 + Inspire: the hand
    shapes over the end of the advance, closes under force feedback and lifts the can 8 cm or
    more, holding it 2 s without slipping 2 cm (issue 4's end-to-end criterion)."""
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    # the squeeze 2 cm in: the simulated Inspire servo (kp 2 N·m/rad, hands/specs/inspire.yaml)
    # is far more compliant than the real lead screws, and 1 cm of squeeze builds only 2-4 N
    # against the 3.4 N target there, too little to lift the can
    grasp = offline_robot_grasp(hand="inspire", object_name="can", squeeze_offset=0.02).grasp
    assert grasp.diagnostics["grasp"].success
    assert grasp.X_OH_pre is not None  # the wrist backs off: the advance shapes the hand
    outcome = run_grasp(scenario=demo_scenario("inspire", "can"), grasp=grasp, out_dir=tmp_path)
    assert outcome.success, outcome.failure
    assert outcome.lift_height_m >= 0.08
    assert outcome.phase_times_s["DONE"] - outcome.phase_times_s["HOLD"] >= 2.0 - 1e-6
    assert outcome.slip_m < 0.02
    # the force-aware closing locked the thumb and most fingers at their targets
    assert "thumb" in outcome.locked_fingers and len(outcome.locked_fingers) >= 3
    assert (tmp_path / "forces.png").exists() and (tmp_path / "outcome.json").exists()


@pytest.mark.slow
def test_3_ms_steps_give_the_same_grasps_as_1_ms():
    """The faster setting (plant time step 3 ms, 1.5-2.5x real time in benchmarks/
    grasp_execution.py): the retargeted Inspire grasp of the can still lifts it and holds it,
    and force feedback still spares the paper cup, with forces within 0.5 N of the 1 ms runs
    of the same grasps (measured at 3 / 1 ms, 2026-12-20: 6.2 / 6.2 N on the can, 1.2 / 1.3 N on
    the cup)."""
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    for obj, limit in (("can", None), ("paper_cup", 3.0)):
        grasp = offline_robot_grasp(hand="inspire", object_name=obj, squeeze_offset=0.02).grasp
        runs = {}
        for dt in (0.001, 0.003):
            s = demo_scenario("inspire", obj)
            s.plant_config.time_step = dt
            runs[dt] = run_grasp(scenario=s, grasp=grasp)
        fast, fine = runs[0.003], runs[0.001]
        assert fast.success and fine.success, (obj, fast.failure, fine.failure)
        assert fast.lift_height_m >= 0.08 and fast.slip_m < 0.02
        assert (
            abs(max(fast.max_finger_force_N.values()) - max(fine.max_finger_force_N.values())) < 0.5
        )
        assert limit is None or max(fast.max_finger_force_N.values()) < limit
        assert fast.real_time_factor > fine.real_time_factor


@pytest.mark.slow
def test_shadow_lifts_the_paper_cup_intact_where_open_loop_crushes_it():
    """A retargeted offline human grasp of the paper cup (3 N) on the Shadow hand: under force
    feedback (every finger's target 0.375 N: the fragility cap shared by the four fingers the
    thumb balances) the cup is lifted 8 cm or more and held 2 s intact; open-loop closing to
    the same q_squeeze exceeds the limit."""
    from omnidex_drake.evaluation.pipeline import JobConfig
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    # closing in 2.4 s, as the main job closes on fragile objects: at 1.2 s the thumb peaks
    # at 3.0-3.2 N, at the limit (a locked finger keeps loading while its servo catches up)
    close_time = JobConfig().fragile_close_time
    grasp = offline_robot_grasp(hand="shadow", object_name="paper_cup", squeeze_offset=0.02).grasp
    s = demo_scenario("shadow", "paper_cup")
    aware = run_grasp(
        scenario=s, grasp=grasp, config=GraspRunConfig(force_feedback=True, close_time=close_time)
    )
    assert aware.success and not aware.damage, aware.failure
    assert aware.lift_height_m >= 0.08 and aware.slip_m < 0.02
    assert aware.phase_times_s["DONE"] - aware.phase_times_s["HOLD"] >= 2.0 - 1e-6
    assert max(aware.max_finger_force_N.values()) < 3.0
    blind = run_grasp(
        scenario=s, grasp=grasp, config=GraspRunConfig(force_feedback=False, close_time=close_time)
    )
    assert blind.damage and max(blind.max_finger_force_N.values()) > 3.0


@pytest.mark.slow
def test_leap_lifts_the_paper_cup_intact_where_open_loop_crushes_it():
    """The Leap on the paper cup (3 N), a retargeted offline grasp closing in 2.4 s (the main
    job's fragile_close_time: at 1.2 s a locked finger keeps loading while its servo catches
    up, measured 3.0 N on the middle finger): under force feedback the cup is lifted 8 cm or
    more and held intact; open-loop closing to the same q_squeeze exceeds the limit or drops
    it."""
    from omnidex_drake.evaluation.pipeline import JobConfig
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    close_time = JobConfig().fragile_close_time
    # reaching 30° down: since the proposer's thumb pushes against the fingers, the Leap's
    # grasp from the default 45° has no arm IK along the advance (2026-12-21); from 30° it
    # holds at 0.85-1.5 N per finger, and open loop crushes it (7.1 N)
    grasp = offline_robot_grasp(
        hand="leap", object_name="paper_cup", squeeze_offset=0.02, approach_O=(0.0, 0.866, -0.5)
    ).grasp
    s = demo_scenario("leap", "paper_cup")
    aware = run_grasp(
        scenario=s, grasp=grasp, config=GraspRunConfig(force_feedback=True, close_time=close_time)
    )
    assert aware.success and not aware.damage, aware.failure
    assert aware.lift_height_m >= 0.08 and aware.slip_m < 0.02
    assert max(aware.max_finger_force_N.values()) < 3.0
    blind = run_grasp(
        scenario=s, grasp=grasp, config=GraspRunConfig(force_feedback=False, close_time=close_time)
    )
    assert not blind.success and (blind.damage or blind.failure == "failed_dropped")
    assert max(blind.max_finger_force_N.values()) > 3.0


def test_unknown_or_bad_finger_force_limits_are_refused(inspire_can):
    s, g = inspire_can
    with pytest.raises(GraspInputError, match="force_limit_N names unknown fingers"):
        run_grasp(scenario=s, grasp=g, config=GraspRunConfig(force_limit_N={"sixth": 5.0}))
    with pytest.raises(GraspInputError, match="force limit of index must be positive"):
        run_grasp(scenario=s, grasp=g, config=GraspRunConfig(force_limit_N={"index": -1.0}))


@pytest.mark.slow
def test_leap_lifts_the_can_under_force_feedback_with_a_higher_current_limit():
    """The Leap's default 3 N ceiling (the API's default Goal Current) caps F_target too low
    to hold the can; at 8 N per finger (about 0.75 N·m, under the XC330's 0.93 N·m stall,
    hands/specs/leap.yaml) the retargeted offline grasp from above lifts it 8 cm or more and
    holds it (at 3 N the same grasp drops it). Since the proposer's thumb pushes against the
    fingers (2026-12-21), the Leap's 45° and 60° grasps of the can drop it at 8 N as well."""
    from omnidex_drake.generation.offline_grasp import offline_robot_grasp

    grasp = offline_robot_grasp(
        hand="leap",
        object_name="can",
        squeeze_offset=0.02,
        approach_O=(0.0, 0.0, -1.0),
        up_O=(0.0, 1.0, 0.0),
    ).grasp
    config = GraspRunConfig(force_limit_N={f: 8.0 for f in ("thumb", "index", "middle", "ring")})
    outcome = run_grasp(scenario=demo_scenario("leap", "can"), grasp=grasp, config=config)
    assert outcome.success, outcome.failure
    assert outcome.lift_height_m >= 0.08 and outcome.slip_m < 0.02
    assert outcome.phase_times_s["DONE"] - outcome.phase_times_s["HOLD"] >= 2.0 - 1e-6
    assert max(outcome.target_force_N.values()) > 3.0  # the ceiling no longer caps it at 3 N
