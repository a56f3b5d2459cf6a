"""Benchmark: retargeting speed and accuracy per hand.

(a) trajectory mode over the shipped 600-frame human hand sequence (benchmarks/data, made by
    make_human_sequence.py: power grasps, independent fingers, spreading, pinches, 2 mm
    keypoint noise), wrist fixed;
(b) single grasps with collision constraints: for each of several catalogue objects, the
    fingertip targets of a half-closed side grasp moved onto the object's surface (+2 mm),
    solved from a start 2 cm back (GraspRetargeter: the trust-region SQP by default, or
    --solver SNOPT|IPOPT for the InverseKinematics program alone).
Prints median / p95 solve time, mean fingertip error and, for (b), the worst penetration
(measured), the solved count, the median SQP iterations and how many grasps a fallback solved.
Usage: .venv/bin/python benchmarks/retarget_speed.py [--frames 600] [--only-grasps]
       [--solver SQP|SNOPT|IPOPT]
"""

import argparse
import platform
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from omnidex_drake.hands import available_hands
from omnidex_drake.human import load_hands
from omnidex_drake.retarget import GraspRetargeter, RetargetConfig
from omnidex_drake.retarget.trajectory import TrajectoryRetargeter

# The 600-frame teleoperation-like sequence (benchmarks/make_human_sequence.py).
SEQUENCE = Path(__file__).resolve().parent / "data" / "human_sequence.npz"

OBJECTS = ("can", "bottle", "cracker_box", "mug")


def side_grasp_targets(rt: GraspRetargeter, height: float):
    spec = rt.spec
    n_H, z_H = np.asarray(spec.palm_normal_H, float), np.array([0.0, 0.0, 1.0])
    B = np.column_stack([n_H, np.cross(z_H, n_H), z_H])
    M = np.column_stack([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]])
    R_OH = M @ B.T
    # palm toward +x_O, the grasp centre 6 cm in front of the object's axis at the given height
    p = np.array([-0.06, 0.0, height]) - R_OH @ np.asarray(spec.grasp_center_H, float)
    X = RigidTransform(RotationMatrix(R_OH), p)
    lo, hi = rt._lower, rt._upper
    sign = np.array([a.closing_sign for a in spec.actuators])
    q_open = np.where(sign > 0, lo, hi)
    rt.set_state(X, q_open + 0.5 * (np.where(sign > 0, hi, lo) - q_open))
    tips = [f.tip_frame for f in spec.fingers]
    targets = {}
    for frame, p_tip in zip(tips, rt.frame_positions(tips), strict=True):
        _, c, n = rt.surface_point(p_tip)
        targets[frame] = (c + 0.002 * n, 1.0)
    back = X.rotation().matrix() @ n_H
    return targets, RigidTransform(X.rotation(), X.translation() - 0.02 * back), q_open


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=600, help="(a): frames of the sequence")
    parser.add_argument("--only-grasps", action="store_true", help="skip part (a)")
    parser.add_argument("--solver", default="SQP", help="(b): SQP, SNOPT or IPOPT")
    args = parser.parse_args()
    print(f"machine: {platform.machine()}, python {platform.python_version()}")
    if not args.only_grasps:
        trajectories(args.frames)
    grasps(args.solver)


def trajectories(frames: int) -> None:
    seq = load_hands(SEQUENCE)[:frames]
    print(f"(a) trajectory, {len(seq)} frames of {SEQUENCE.name}")
    print(f"{'hand':>8} {'median ms':>10} {'p95 ms':>8} {'mean tip error mm':>18}")
    for hand in available_hands():
        res = TrajectoryRetargeter(hand=hand).retarget(seq)
        t = np.array([r.solve_time_s for r in res]) * 1000
        e = np.mean([np.mean(list(r.fingertip_error_m.values())) for r in res]) * 1000
        print(
            f"{hand:>8} {np.median(t):>10.2f} {np.percentile(t, 95):>8.2f} {e:>18.1f}", flush=True
        )


def grasps(solver: str) -> None:
    # SNOPT / IPOPT alone: the InverseKinematics program as before the SQP (IPOPT fallback)
    fallback = "SNOPT" if solver == "SQP" else ("IPOPT" if solver == "SNOPT" else "")
    config = RetargetConfig(solver=solver, fallback_solver=fallback)
    print(
        f"(b) single grasps with collision constraints, objects {', '.join(OBJECTS)}; "
        f"solver {solver}, fallback {fallback or 'none'}"
    )
    print(
        f"{'hand':>8} {'median ms':>10} {'p95 ms':>8} {'mean tip error mm':>18} "
        f"{'worst penetration mm':>21} {'solved':>7} {'iterations':>11} {'fallback':>9}"
    )
    for hand in available_hands():
        times, errors, worst, solved, iterations, fell_back = [], [], 0.0, 0, [], 0
        for name in OBJECTS:
            rt = GraspRetargeter(hand=hand, object_name=name, table=False, config=config)
            for height in (0.04, 0.07):
                targets, X0, q0 = side_grasp_targets(rt, height)
                r = rt.solve(targets=targets, X_OH_init=X0, q_init=q0)
                times.append(r.solve_time_s * 1000)
                errors.append(np.mean(list(r.fingertip_error_m.values())) * 1000)
                worst = min(worst, r.min_distance_m * 1000)
                solved += r.success
                iterations.append(r.iterations)
                fell_back += r.solver != solver
        print(
            f"{hand:>8} {np.median(times):>10.1f} {np.percentile(times, 95):>8.1f} "
            f"{np.mean(errors):>18.1f} {-worst:>21.2f} {solved:>4}/{len(times)} "
            f"{np.median(iterations):>11.0f} {fell_back:>9}",
            flush=True,
        )


if __name__ == "__main__":
    main()
