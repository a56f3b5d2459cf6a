"""Writes ``benchmarks/data/human_sequence.npz``: the benchmark's 600-frame human hand sequence.

No recorded human trajectory can be shipped here, so this makes one with the project skeleton
that exercises what a teleoperation recording does (30 fps, 20 s): a power grasp closing and
opening, each finger flexing on its own phase, spreading, thumb-to-finger pinches (thumb
opposition toward index, middle, ring, pinky in turn), the wrist turning and drifting in the
camera frame, and 2 mm Gaussian keypoint noise (a hand-pose estimator's error; seeded). The
keypoints are in the camera frame ``C`` (metres), as a detector gives them.
Usage: .venv/bin/python benchmarks/make_human_sequence.py [--frames 600] [--out PATH]
"""

import argparse
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform, RollPitchYaw

from omnidex_drake.human import FingerAngles, HumanHand, keypoints_from_angles, save_hands

OUT = Path(__file__).resolve().parent / "data" / "human_sequence.npz"
LONG = ("index", "middle", "ring", "pinky")


def smooth_step(x: float) -> float:
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


def angles_at(t: float) -> dict[str, FingerAngles]:
    """The hand's joint angles at time t (s): 0–6 s power grasp, 6–12 s independent fingers
    and spread, 12–20 s pinches."""
    a: dict[str, FingerAngles] = {}
    if t < 6.0:
        c = 0.5 - 0.5 * np.cos(2 * np.pi * t / 3.0)
        for f in LONG:
            a[f] = FingerAngles(flexion=(0.9 * c, 1.2 * c, 0.7 * c))
        a["thumb"] = FingerAngles(flexion=(0.5 * c, 0.5 * c, 0.4 * c), abduction=0.3 * c)
    elif t < 12.0:
        for i, f in enumerate(LONG):
            c = 0.5 - 0.5 * np.cos(2 * np.pi * (t - 6.0) / 2.0 + i * np.pi / 2)
            spread = 0.15 * np.sin(2 * np.pi * (t - 6.0) / 4.0) * (i - 1.5) / 1.5
            a[f] = FingerAngles(flexion=(0.8 * c, 1.0 * c, 0.6 * c), abduction=spread)
        c = 0.5 - 0.5 * np.cos(2 * np.pi * (t - 6.0) / 3.0)
        a["thumb"] = FingerAngles(flexion=(0.3 * c, 0.4 * c, 0.3 * c), abduction=0.2 * c)
    else:
        k, phase = divmod((t - 12.0) / 2.0, 1.0)  # one pinch every 2 s
        partner = LONG[int(k) % 4]
        c = smooth_step(2.0 * phase) * (1.0 - smooth_step(2.0 * phase - 1.0))
        for f in LONG:
            g = c if f == partner else 0.15 * c
            a[f] = FingerAngles(flexion=(0.7 * g, 0.8 * g, 0.4 * g))
        reach = LONG.index(partner) / 3.0
        a["thumb"] = FingerAngles(
            flexion=(0.5 * c + 0.3 * reach * c, 0.3 * c, 0.3 * c), abduction=0.6 * c
        )
    return a


def human_sequence(*, frames: int = 600, fps: float = 30.0, seed: int = 0) -> list[HumanHand]:
    """The sequence, in the camera frame."""
    rng = np.random.default_rng(seed)
    hands = []
    for n in range(frames):
        t = n / fps
        h = keypoints_from_angles(angles_at(t))
        # the wrist ~45 cm in front of the camera, turning and drifting slowly
        X_CM = RigidTransform(
            RollPitchYaw(0.3 * np.sin(0.4 * t), 0.2 * np.sin(0.3 * t), 0.5 * np.sin(0.25 * t)),
            [0.05 * np.sin(0.5 * t), 0.03 * np.cos(0.35 * t), 0.45 + 0.05 * np.sin(0.2 * t)],
        )
        k = X_CM.multiply(h.keypoints.T).T + rng.normal(0.0, 0.002, (21, 3))
        hands.append(HumanHand(keypoints=k, handedness="right", frame="camera"))
    return hands


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=600)
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    save_hands(args.out, human_sequence(frames=args.frames))
    print(f"wrote {args.frames} frames to {args.out}")


if __name__ == "__main__":
    main()
