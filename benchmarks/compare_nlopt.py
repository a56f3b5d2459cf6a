"""Benchmark: our trajectory retargeter against dex-retargeting's NLopt + Pinocchio retargeter.

Both retarget the same 600-frame human sequence (benchmarks/data/human_sequence.npz) onto each
hand with the wrist fixed, warm-started frame to frame from the same start, on the same
correspondence targets in H (the hand URDF's base link frame):

- ours: ``omnidex_drake.retarget.trajectory.TrajectoryRetargeter`` (bounded Levenberg-Marquardt
  on the actuated joints, Drake kinematics, weighted correspondences, smoothing);
- nlopt: dex-retargeting's ``PositionOptimizer`` driven by its ``SeqRetargeting`` (NLopt
  LD_SLSQP, mean Huber loss on link positions, no per-link weights), built through its public
  ``RetargetingConfig`` with the URDF's ``<mimic>`` joints handled by its
  ``MimicJointKinematicAdaptor``, in three variants: ``position`` on all our correspondences,
  ``position`` on the fingertips only (the form of dex-retargeting's own position configs), and
  ``vector`` (its ``VectorOptimizer``) with every vector from the base link to a correspondence.

The reference runs with dex-retargeting's own settings (as in dex_retargeting 0.5.0,
optimizer.py / seq_retarget.py / retargeting_config.py): ``SmoothL1Loss(beta=huber_delta)``
averaged over the coordinates (vector mode: over the vectors' distances), huber_delta 0.02 m,
norm_delta 4e-3 (added to the gradient only, not to the objective's value), ftol_abs 1e-5
(position) or 1e-6 (vector), no iteration or time cap, bounds = the leaders' URDF limits widened
by 1e-3 rad, followers unbounded (they follow their <mimic> leaders). Its start is set to ours
(SeqRetargeting itself would start at the middle of the limits). Ours weights the
correspondences (spec weights: tips 1, others 0.1-0.3) and bounds the leaders by the
intersection of their own and their followers' limits; our timing includes computing the
frame's targets (``targets_H``), the reference's does not (they are precomputed).

Three stages, so that the reference never needs Drake:

1. ``export`` (the project's venv): per hand, the per-frame targets, the correspondence frames,
   weights, tip rows, joint limits, couplers, and our results on the same frames, to
   ``WORK/<hand>_export.npz``;
2. ``reference`` (a venv with dex-retargeting, without Drake): the URDF copied with each Drake
   ``<frame>`` turned into a link on a fixed joint (Pinocchio and yourdfpy ignore ``<frame>``),
   the three variants run and timed per ``retarget`` call, fingertip errors from Pinocchio FK,
   to ``WORK/<hand>_reference.npz``; it then prints the report;
3. ``report`` (any of the two): the table per hand: median / p95 ms per frame, mean and max
   fingertip error, mean error over all correspondences, and the frames with a joint outside its
   limits (> 1e-6 rad) or a coupler off (> 1e-6 rad), for ours and each reference variant.

Setup of the reference venv (dex-retargeting 0.5.0 imports torch and six without declaring
them; a CPU build of torch is enough):

    python3.11 -m venv /work/dexrt-venv
    /work/dexrt-venv/bin/pip install dex_retargeting torch six

Usage, from the repository root:

    .venv/bin/python benchmarks/compare_nlopt.py export
    /work/dexrt-venv/bin/python benchmarks/compare_nlopt.py reference

(options: ``--work DIR`` (default /tmp/omnidex_compare_nlopt), ``--hands inspire leap``; on
export ``--frames N`` and ``--sequence FILE``; ``.venv/bin/python benchmarks/compare_nlopt.py
report`` prints the table again).
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
import xml.etree.ElementTree as ET
from importlib.metadata import version
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_WORK = Path("/tmp/omnidex_compare_nlopt")
DEFAULT_SEQUENCE = ROOT / "benchmarks" / "data" / "human_sequence.npz"
HANDS = ("inspire", "leap", "shadow")
VARIANTS = ("position", "position_tips", "vector")
TOLERANCE = 1e-6  # rad: a joint this far outside its limits, or off its coupler, is a violation


# --------------------------------------------------------------------------------------------
# export (Drake)
# --------------------------------------------------------------------------------------------


def export_hand(hand: str, sequence: Path, frames: int | None, out: Path) -> None:
    """Runs our retargeter over the sequence and writes the targets and results to ``out``."""
    from omnidex_drake.human import load_hands
    from omnidex_drake.paths import resolve_uri
    from omnidex_drake.retarget.trajectory import TrajectoryRetargeter

    humans = load_hands(sequence)[:frames]
    rt = TrajectoryRetargeter(hand=hand)
    plant, spec = rt._plant, rt.spec
    # targets_H, rt._frames and rt._weights are all in the retargeter's body-grouped row order
    weights = np.asarray(rt._weights, float)
    targets = np.stack([rt.targets_H(h) for h in humans])
    q0 = rt._u.copy()
    results = rt.retarget(humans)
    fingers = list(rt._tip_rows)
    joints = [plant.get_joint(j) for j in plant.GetJointIndices(rt._hand)]
    joints = sorted((j for j in joints if j.num_positions() == 1), key=lambda j: j.position_start())
    if len(joints) != plant.num_positions():
        raise ValueError(f"{hand}: only one-position joints are supported")
    np.savez(
        out,
        hand=hand,
        urdf=str(resolve_uri(spec.model)),
        base_link=spec.base_link,
        sequence=str(sequence),
        drake_version=version("drake"),
        ours_config=repr(rt.config),
        targets=targets,
        frame_names=np.array([f.name() for f in rt._frames]),
        frame_bodies=np.array([f.body().name() for f in rt._frames]),
        weights=weights,
        tip_fingers=np.array(fingers),
        tip_rows=np.array([rt._tip_rows[f] for f in fingers]),
        joint_names=np.array([j.name() for j in joints]),
        joint_lower=np.array([j.position_lower_limits()[0] for j in joints]),
        joint_upper=np.array([j.position_upper_limits()[0] for j in joints]),
        actuated_joints=np.array([a.joint for a in spec.actuators]),
        coupler_follower=np.array([c.follower for c in spec.couplers], dtype=str),
        coupler_leader=np.array([c.leader for c in spec.couplers], dtype=str),
        coupler_ratio=np.array([c.ratio for c in spec.couplers], dtype=float),
        coupler_offset=np.array([c.offset for c in spec.couplers], dtype=float),
        q0_actuated=q0,
        ours_q=np.stack([rt.joint_positions(r.q_actuated) for r in results]),
        ours_tip_error=np.array([[r.fingertip_error_m[f] for f in fingers] for r in results]),
        ours_time=np.array([r.solve_time_s for r in results]),
        ours_iterations=np.array([r.iterations for r in results]),
    )
    t = np.array([r.solve_time_s for r in results]) * 1e3
    print(f"{hand}: {len(humans)} frames, ours median {np.median(t):.2f} ms -> {out}", flush=True)


# --------------------------------------------------------------------------------------------
# reference (dex-retargeting, Pinocchio, NLopt; no Drake)
# --------------------------------------------------------------------------------------------


def pinocchio_urdf(urdf: Path, models: Path, out_dir: Path) -> Path:
    """A copy of ``urdf`` that Pinocchio and yourdfpy read as Drake does: each Drake
    ``<frame name link xyz rpy>`` becomes a link of that name on a fixed joint, the geometry and
    Drake's own elements go, and any ``package://omnidex/`` URI becomes a path under ``models``."""
    ET.register_namespace("drake", "http://drake.mit.edu")
    tree = ET.parse(urdf)
    robot = tree.getroot()
    for frame in robot.findall("frame"):
        name = frame.get("name")
        robot.remove(frame)
        ET.SubElement(robot, "link", name=name)
        joint = ET.SubElement(robot, "joint", name=f"{name}_frame_joint", type="fixed")
        ET.SubElement(joint, "origin", xyz=frame.get("xyz", "0 0 0"), rpy=frame.get("rpy", "0 0 0"))
        ET.SubElement(joint, "parent", link=frame.get("link"))
        ET.SubElement(joint, "child", link=name)
    # geometry plays no part in the kinematics, and yourdfpy rejects Drake's <capsule>
    for link in robot.findall("link"):
        for element in link.findall("visual") + link.findall("collision"):
            link.remove(element)
    for element in list(robot):
        if element.tag.startswith("{http://drake.mit.edu}"):
            robot.remove(element)
    for element in robot.iter():
        uri = element.get("filename")
        if uri and uri.startswith("package://omnidex/"):
            element.set("filename", str(models / uri.removeprefix("package://omnidex/")))
    path = out_dir / urdf.name
    tree.write(path, xml_declaration=True, encoding="utf-8")
    return path


def build_reference(variant: str, urdf: Path, data: Any) -> Any:
    """dex-retargeting's SeqRetargeting for one variant, through its RetargetingConfig (which
    also attaches the MimicJointKinematicAdaptor for the URDF's <mimic> joints)."""
    from dex_retargeting.retargeting_config import RetargetingConfig

    links = [str(n) for n in data["frame_names"]]
    if variant == "position_tips":
        links = [links[i] for i in data["tip_rows"]]
    # The optimizer settings are dex-retargeting's (0.5.0): normal_delta 4e-3 and huber_delta
    # 2e-2 are RetargetingConfig's defaults; ftol_abs 1e-5 (PositionOptimizer.__init__) or 1e-6
    # (VectorOptimizer.__init__) and the 1e-3 rad bound widening (Optimizer.set_joint_limit)
    # are set inside the library; nothing here overrides them.
    common = dict(
        urdf_path=str(urdf),
        # the leaders only: dex-retargeting refuses mimic followers among the target joints
        target_joint_names=[str(n) for n in data["actuated_joints"]],
        add_dummy_free_joint=False,  # the wrist is fixed, as in ours
        low_pass_alpha=-1.0,  # outside [0, 1]: no low-pass filter on the output
    )
    if variant == "vector":
        base = str(data["base_link"])
        config = RetargetingConfig(
            type="vector",
            target_origin_link_names=[base] * len(links),
            target_task_link_names=links,
            target_link_human_indices=np.zeros((2, len(links)), dtype=int),
            scaling_factor=1.0,  # the targets are already scaled human -> robot
            **common,
        )
    else:
        config = RetargetingConfig(
            type="position",
            target_link_names=links,
            target_link_human_indices=np.arange(len(links)),
            **common,
        )
    return config.build()


def run_reference(data: Any, models: Path, out: Path) -> None:
    """Runs the dex-retargeting variants over the exported targets and writes ``out``."""
    import pinocchio as pin

    hand, base_link = str(data["hand"]), str(data["base_link"])
    targets, tip_rows, q_ours = data["targets"], data["tip_rows"], data["ours_q"]
    saved: dict[str, Any] = {
        "dex_retargeting_version": version("dex_retargeting"),
        "pin_version": pin.__version__,
        "nlopt_version": version("nlopt"),
        "torch_version": version("torch"),
    }
    with tempfile.TemporaryDirectory(prefix="compare_nlopt-") as tmp:
        urdf = pinocchio_urdf(Path(str(data["urdf"])), models, Path(tmp))
        for variant in VARIANTS:
            retargeting = build_reference(variant, urdf, data)
            opt = retargeting.optimizer
            model = opt.robot.model
            pin_data = model.createData()
            frames = [model.getFrameId(str(n), pin.BODY) for n in data["frame_names"]]
            # q (Pinocchio order) = q_ours[:, pin_to_ours]
            ours_to_pin = [opt.robot.dof_joint_names.index(str(n)) for n in data["joint_names"]]
            pin_to_ours = np.argsort(ours_to_pin)

            if variant == VARIANTS[0]:
                # H is Pinocchio's world (the URDF root), in which the targets are given
                pin.framesForwardKinematics(model, pin_data, pin.randomConfiguration(model))
                X_WH = pin_data.oMf[model.getFrameId(base_link, pin.BODY)].homogeneous
                if not np.allclose(X_WH, np.eye(4)):
                    raise ValueError(f"{hand}: {base_link} is not the URDF's root link")
                saved["ours_corr_error_pinocchio"] = correspondence_errors(
                    model, pin_data, frames, q_ours[:, pin_to_ours], targets
                )
                saved["mimic_adaptor"] = type(opt.adaptor).__name__ if opt.adaptor else "none"
                lower = data["joint_lower"][[ours_to_pin.index(j) for j in opt.idx_pin2target]]
                saved["bound_widening"] = lower - np.array(opt.opt.get_lower_bounds())
            # the same start as ours (SeqRetargeting itself starts at the middle of the limits)
            retargeting.last_qpos = data["q0_actuated"].astype(np.float32)
            q_all, times, evals, codes = [], [], [], []
            for target in targets:
                # vector mode: base -> correspondence vectors, i.e. the targets (H's origin is
                # the base link's)
                ref = target[tip_rows] if variant == "position_tips" else target
                start = time.perf_counter()
                q = retargeting.retarget(ref)
                times.append(time.perf_counter() - start)
                evals.append(opt.opt.get_numevals())
                codes.append(opt.opt.last_optimize_result())
                q_all.append(np.asarray(q, float)[ours_to_pin])
            q_all = np.array(q_all)
            corr = correspondence_errors(model, pin_data, frames, q_all[:, pin_to_ours], targets)
            saved |= {
                f"{variant}_q": q_all,
                f"{variant}_time": np.array(times),
                f"{variant}_corr_error": corr,
                f"{variant}_tip_error": corr[:, tip_rows],
                f"{variant}_evals": np.array(evals),
                f"{variant}_result": np.array(codes),
            }
            print(
                f"{hand} {variant}: median {np.median(times) * 1e3:.2f} ms, "
                f"{np.mean(evals):.1f} evaluations per frame, "
                f"{np.sum(np.array(codes) < 0)} NLopt failures",
                flush=True,
            )
    np.savez(out, **saved)


def correspondence_errors(
    model: Any, pin_data: Any, frames: list[int], q: np.ndarray, targets: np.ndarray
) -> np.ndarray:
    """Distance of each correspondence frame from its target in each frame, shape (F, n), by
    Pinocchio FK at the full joint positions ``q`` (F × nq, Pinocchio order)."""
    import pinocchio as pin

    errors = []
    for qi, target in zip(q, targets, strict=True):
        pin.framesForwardKinematics(model, pin_data, qi)
        p = np.array([pin_data.oMf[i].translation for i in frames])
        errors.append(np.linalg.norm(p - target, axis=1))
    return np.array(errors)


# --------------------------------------------------------------------------------------------
# report (numpy only)
# --------------------------------------------------------------------------------------------


def violations(q: np.ndarray, data: Any) -> dict[str, Any]:
    """For joint positions ``q`` (frames × joints, export order): the frames with a joint
    outside its limits and with a coupler off (each by more than TOLERANCE), the largest
    excesses, and the frame count of each joint outside its limits."""
    excess = np.maximum(data["joint_lower"] - q, q - data["joint_upper"])
    names = [str(n) for n in data["joint_names"]]
    follower = [names.index(str(n)) for n in data["coupler_follower"]]
    leader = [names.index(str(n)) for n in data["coupler_leader"]]
    coupled = q[:, leader] * data["coupler_ratio"] + data["coupler_offset"]
    off = np.abs(q[:, follower] - coupled).max(axis=1, initial=0.0)
    outside = (excess > TOLERANCE).sum(axis=0)
    return {
        "limit_frames": int(np.sum(excess.max(axis=1) > TOLERANCE)),
        "limit_max": float(max(excess.max(), 0.0)),
        "coupler_frames": int(np.sum(off > TOLERANCE)),
        "coupler_max": float(off.max()),
        "limit_joints": ", ".join(f"{names[j]}: {outside[j]}" for j in np.flatnonzero(outside)),
    }


def report(work: Path, hands: list[str]) -> None:
    """Prints the comparison table per hand from the stage outputs in ``work``."""
    print(f"machine: {platform.machine()}, python {platform.python_version()}")
    print(
        "columns: per-frame solve time; 'iter/eval' = our Levenberg-Marquardt iterations or "
        "NLopt objective+gradient evaluations per frame; fingertip error mean and max, mean "
        "error over all correspondences (mm); frames with a joint outside its URDF limits "
        f"(> {TOLERANCE:g} rad) and with a coupler (URDF <mimic>) off (> {TOLERANCE:g} rad)"
    )
    versions_shown = False
    for hand in hands:
        export_path, ref_path = work / f"{hand}_export.npz", work / f"{hand}_reference.npz"
        if not export_path.is_file():
            print(f"{hand}: no {export_path}; run the export stage first")
            continue
        data = np.load(export_path)
        ref = np.load(ref_path) if ref_path.is_file() else None
        if not versions_shown:
            print(f"ours: drake {data['drake_version']}, {data['ours_config']}")
            if ref is not None:
                print(
                    f"reference: dex-retargeting {ref['dex_retargeting_version']}, "
                    f"pin {ref['pin_version']}, nlopt {ref['nlopt_version']}, "
                    f"torch {ref['torch_version']}"
                )
            versions_shown = True
        n_frames, n_corr = data["targets"].shape[:2]
        print(
            f"\n{hand}: {n_frames} frames, {n_corr} correspondences "
            f"({len(data['tip_rows'])} tips), {len(data['actuated_joints'])} actuated of "
            f"{len(data['joint_names'])} joints, {len(data['coupler_follower'])} couplers"
        )
        print(
            f"{'method':<20} {'median ms':>9} {'p95 ms':>7} {'iter/eval':>9} {'tip mm':>7} "
            f"{'tip max':>8} {'corr mm':>8} {'limit frames (max rad)':>23} "
            f"{'coupler frames (max)':>21}"
        )
        rows = [
            (
                "ours (LM, Drake)",
                data["ours_time"],
                data["ours_iterations"],
                data["ours_tip_error"],
                None if ref is None else ref["ours_corr_error_pinocchio"],
                data["ours_q"],
            )
        ]
        for variant in VARIANTS if ref is not None else ():
            rows.append(
                (
                    f"nlopt {variant}",
                    ref[f"{variant}_time"],
                    ref[f"{variant}_evals"],
                    ref[f"{variant}_tip_error"],
                    ref[f"{variant}_corr_error"],
                    ref[f"{variant}_q"],
                )
            )
        notes = []
        for label, times, iterations, tip, corr, q in rows:
            v = violations(q, data)
            ms = np.asarray(times) * 1e3
            corr_mm = "-" if corr is None else f"{np.mean(corr) * 1e3:.2f}"
            print(
                f"{label:<20} {np.median(ms):>9.2f} {np.percentile(ms, 95):>7.2f} "
                f"{np.mean(iterations):>9.1f} {np.mean(tip) * 1e3:>7.2f} "
                f"{np.max(tip) * 1e3:>8.2f} {corr_mm:>8} "
                f"{v['limit_frames']:>13d} ({v['limit_max']:.1e}) "
                f"{v['coupler_frames']:>13d} ({v['coupler_max']:.0e})"
            )
            if v["limit_joints"]:
                notes.append(f"  {label}, frames outside limits per joint: {v['limit_joints']}")
        if ref is not None:
            check = ref["ours_corr_error_pinocchio"][:, data["tip_rows"]] - data["ours_tip_error"]
            notes.append(
                f"  check: our fingertip errors by Pinocchio FK on the converted URDF differ from "
                f"Drake's by at most {np.abs(check).max() * 1e3:.1e} mm; reference couplers: "
                f"{ref['mimic_adaptor']}; reference bounds = URDF limits widened by "
                f"{np.max(ref['bound_widening']):.0e} rad"
            )
        print("\n".join(notes))


# --------------------------------------------------------------------------------------------


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("stage", choices=("export", "reference", "report"))
    parser.add_argument("--work", type=Path, default=DEFAULT_WORK, help="folder of the npz files")
    parser.add_argument("--hands", nargs="+", default=list(HANDS), choices=HANDS)
    parser.add_argument("--sequence", type=Path, default=DEFAULT_SEQUENCE)
    parser.add_argument("--frames", type=int, default=None, help="first N frames only")
    args = parser.parse_args()
    args.work.mkdir(parents=True, exist_ok=True)
    if args.stage == "export":
        for hand in args.hands:
            export_hand(hand, args.sequence, args.frames, args.work / f"{hand}_export.npz")
    elif args.stage == "reference":
        for hand in args.hands:
            data = np.load(args.work / f"{hand}_export.npz")
            run_reference(data, ROOT / "models", args.work / f"{hand}_reference.npz")
        report(args.work, args.hands)
    else:
        report(args.work, args.hands)


if __name__ == "__main__":
    main()
