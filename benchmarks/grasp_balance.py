"""Benchmark: how far the offline grasps' equal fingertip forces are from cancelling, and what
the simulated grasp does (retarget.grasp_balance; the lead for issue 6's dropped grasps).

For each hand and object, the offline human grasp (``generation.offline_robot_grasp``: the
proposer's 45° reach, retargeted, 2 cm squeeze) is scored by ``grasp_balance`` (|Σ n_i| over
the touching fingertips in finger forces, and the cosine of the thumb against the others:
−1 straight against them) and by ``grasp_wrench.holding_force`` (the least fingertip force
that carries the object's weight with frictional point contacts, N; inf where none does);
with ``--simulate`` it is also executed (``run_grasp``, force
feedback on, a fragile object closing over the main job's ``fragile_close_time``) and its
outcome printed. Usage:
    .venv/bin/python benchmarks/grasp_balance.py [--hands inspire,leap,shadow]
        [--objects can,mug,bottle,paper_cup] [--simulate]
"""

import argparse
import platform

from omnidex_drake.evaluation.grasp_episode import run_grasp
from omnidex_drake.evaluation.pipeline import JobConfig, execution_config
from omnidex_drake.evaluation.station_grasp import demo_scenario
from omnidex_drake.generation.offline_grasp import OfflineGraspError, offline_robot_grasp
from omnidex_drake.objects import load_object_spec
from omnidex_drake.objects.geometry import ObjectGeometry
from omnidex_drake.retarget import grasp_balance
from omnidex_drake.retarget.grasp_wrench import holding_force


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--hands", default="inspire,leap,shadow")
    parser.add_argument("--objects", default="can,mug,bottle,paper_cup")
    parser.add_argument("--simulate", action="store_true")
    args = parser.parse_args()
    print(f"machine: {platform.machine()}, python {platform.python_version()}")
    print(
        f"{'hand':>8} {'object':>10} {'touching':>8} {'|Σn|':>6} {'thumb cos':>9} "
        f"{'hold N':>7}  outcome"
    )
    for obj in args.objects.split(","):
        geometry = ObjectGeometry(object_name=obj)
        friction = load_object_spec(obj).friction
        for hand in args.hands.split(","):
            try:
                grasp = offline_robot_grasp(hand=hand, object_name=obj, squeeze_offset=0.02).grasp
            except OfflineGraspError as e:
                print(f"{hand:>8} {obj:>10} no grasp: {e}")
                continue
            b = grasp_balance(grasp=grasp)
            cos = "-" if b.thumb_opposition is None else f"{b.thumb_opposition:+.2f}"
            hold = holding_force(
                grasp=grasp, mass_kg=geometry.mass_kg, p_OScm=geometry.p_OScm, friction=friction
            ).force_N
            line = (
                f"{hand:>8} {obj:>10} {len(b.touching):>8} {b.net_normal:>6.2f} {cos:>9} "
                f"{hold:>7.2f}"
            )
            if args.simulate:
                fragile = load_object_spec(obj).fragility_limit_N is not None
                o = run_grasp(
                    scenario=demo_scenario(hand, obj),
                    grasp=grasp,
                    config=execution_config(JobConfig(), fragile=fragile),
                )
                peak = max(o.max_finger_force_N.values())
                line += (
                    f"  {'success' if o.success else o.failure[:40]}, lift "
                    f"{100 * o.lift_height_m:.1f} cm, max {peak:.1f} N"
                )
            print(line, flush=True)


if __name__ == "__main__":
    main()
