"""Benchmark: simulated grasp executions (approach → close → lift → hold), with and without
force feedback.

(a) wall time and real-time factor of one full episode, Gen3 7-DoF + Inspire on the bottle
    (the station's side-grasp configuration as the grasp), at 1 ms, 2 ms (the scenario's
    default plant step) and 3 ms;
(b) success, lift, max finger force and damage with and without force feedback over the object
    set, each object placed at the side-grasp configuration's grasp centre and grasped from it
    (``evaluation.station_grasp``: a fixed, robot-native grasp, not a retargeted one).
(c) the same with retargeted grasps: for each hand and object (default: the can), the
    offline human grasp (``generation.offline_grasp``: proposer → retargeting → pre-grasp and
    squeeze poses, the squeeze ``--squeeze-depth`` in), with and without force feedback, and
    its real-time factor. A fragile object closes over the main job's
    ``JobConfig.fragile_close_time`` (2.4 s), as ``omnidex run`` does.
Prints a table per part. Usage:
    .venv/bin/python benchmarks/grasp_execution.py [--hand inspire] [--objects can,bottle]
        [--skip-timing] [--skip-objects] [--retargeted-hands inspire,leap,shadow]
        [--retargeted-objects can,mug] [--squeeze-depth 0.02] [--time-step 0.001]
"""

import argparse
import platform

from omnidex_drake.evaluation.grasp_episode import GraspRunConfig, run_grasp
from omnidex_drake.evaluation.pipeline import JobConfig, execution_config
from omnidex_drake.evaluation.station_grasp import demo_scenario, station_grasp
from omnidex_drake.generation.offline_grasp import OfflineGraspError, offline_robot_grasp
from omnidex_drake.objects import available_objects, load_object_spec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--hand", default="inspire")
    parser.add_argument("--objects", default=",".join(available_objects()))
    parser.add_argument("--skip-timing", action="store_true")
    parser.add_argument("--skip-objects", action="store_true")
    parser.add_argument("--retargeted-hands", default="inspire,leap,shadow")
    parser.add_argument("--retargeted-objects", default="can")
    parser.add_argument("--squeeze-depth", type=float, default=0.02)
    parser.add_argument(
        "--time-step",
        type=float,
        default=None,
        help="(b), (c): plant time step (s); the scenario's own (2 ms) unless given",
    )
    args = parser.parse_args()
    print(
        f"machine: {platform.machine()}, {platform.processor() or 'cpu'}, python "
        f"{platform.python_version()}"
    )
    if not args.skip_timing:
        print(f"(a) one episode, gen3_7dof + {args.hand} on the bottle")
        print(f"{'time step':>10} {'sim s':>7} {'wall s':>7} {'RTF':>6} {'result':>10}")
        for dt in (0.001, 0.002, 0.003):
            s = demo_scenario(args.hand, "bottle")
            s.plant_config.time_step = dt
            o = run_grasp(scenario=s, grasp=station_grasp(s))
            print(
                f"{dt * 1000:>8.0f}ms {o.sim_time_s:>7.2f} {o.wall_time_s:>7.1f} "
                f"{o.real_time_factor:>6.2f} {'success' if o.success else o.failure:>10}",
                flush=True,
            )
    header = (
        f"{'':>12} {'force':>6} {'success':>8} {'lift cm':>8} {'max F N':>8} "
        f"{'limit N':>8} {'damage':>7} {'RTF':>5} {'failure':>20}"
    )
    if not args.skip_objects:
        print("(b) the object set, with and without force feedback")
        print(header)
        for name in args.objects.split(","):
            s = demo_scenario(args.hand, name)
            if args.time_step:
                s.plant_config.time_step = args.time_step
            g = station_grasp(s)
            for feedback in (True, False):
                _row(name, run_grasp(scenario=s, grasp=g, config=_config(feedback)), feedback)
    hands = [h for h in args.retargeted_hands.split(",") if h]
    if hands:
        print(f"(c) retargeted offline human grasps, squeeze {args.squeeze_depth} m")
        print(header)
        for obj in args.retargeted_objects.split(","):
            for hand in hands:
                label = f"{hand} {obj}"
                try:
                    g = offline_robot_grasp(
                        hand=hand, object_name=obj, squeeze_offset=args.squeeze_depth
                    ).grasp
                except OfflineGraspError as e:
                    print(f"{label:>12} no grasp: {e}")
                    continue
                s = demo_scenario(hand, obj)
                if args.time_step:
                    s.plant_config.time_step = args.time_step
                fragile = load_object_spec(obj).fragility_limit_N is not None
                for feedback in (True, False):
                    o = run_grasp(scenario=s, grasp=g, config=_config(feedback, fragile))
                    _row(label, o, feedback)


def _config(feedback: bool, fragile: bool = False) -> GraspRunConfig:
    return execution_config(JobConfig(force_feedback=feedback), fragile=fragile)


def _row(name: str, o, feedback: bool) -> None:
    limit = "-" if o.fragility_limit_N is None else f"{o.fragility_limit_N:g}"
    print(
        f"{name:>12} {'on' if feedback else 'off':>6} {str(o.success):>8} "
        f"{100 * o.lift_height_m:>8.1f} {max(o.max_finger_force_N.values()):>8.1f} "
        f"{limit:>8} {str(o.damage):>7} {o.real_time_factor:>5.2f} {o.failure[:20]:>20}",
        flush=True,
    )


if __name__ == "__main__":
    main()
