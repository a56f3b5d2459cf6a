"""The embedded default's human-grasp source: what an image generator and a hand reconstruction
would hand the pipeline, made offline from the object's geometry.

The paper (Sec. III-C) asks an image model to draw a human hand grasping the object in the
observed scene, then reconstructs that hand (HaMeR) and the object (MegaPose) in the generated
image's camera frame Cg. Offline, ``OfflineHumanGraspSource`` makes the same two outputs:

* the human grasp, from ``grasp_proposer.HumanGraspProposer`` (a power grasp closed onto the
  object with the project's hand skeleton), as a person standing where the robot is would
  reach: candidate approach directions come from the robot base toward the object, tilted down
  by ``tilts_deg`` and turned by ``yaws_deg``; with a named part (or a prompt's 3-D target
  point) the approach must also come into that part's surface (against its outward normal)
  and the palm heads for it (for a part whose bounding-box centre the approach passes without
  meeting the part, as through a handle's opening, for the part's own material nearest that
  centre: ``part_aim_inset_m``); for a handover the fingers keep ``free_clearance_m`` from the part
  the receiver needs; a demo (one-shot) carries the demo's hand over in the object frame, and
  then, as an image model given the demo draws the same grasp again, proposes the demo's grasp
  (the part it holds, the point its palm heads for) from approaches turned a little away from
  the demo's (``demo_variants_deg``);
* the object where the generator drew it, X_CgO: the observed pose X_CO, or, with the
  ``HallucinationConfig``, moved on the table and turned about its vertical axis as image
  models do; the hand reconstruction can carry a depth error along the camera ray (what a
  monocular hand estimate gets wrong most).

Candidates come lazily, the most natural reach first (``candidates``), so that the pipeline
can take the next one when retargeting or the arm's IK rejects a grasp.

Frames: W world, R robot base (at p_WR), C the real camera, Cg the generated image's camera
(the same as C: generators keep the camera), O the object, M the human wrist.
"""

import dataclasses as dc
from collections.abc import Iterator

import numpy as np
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RigidTransform, RotationMatrix

from omnidex_drake.generation.grasp_proposer import (
    HumanGraspProposal,
    HumanGraspProposer,
    ProposerConfig,
)
from omnidex_drake.human import HumanHand
from omnidex_drake.objects.geometry import ObjectGeometry


class GraspSourceError(ValueError):
    """A request the source cannot take (an unknown part, a demo hand in the wrong frame)."""


class NoGraspError(GraspSourceError):
    """The request is fine but no approach gives a human grasp; the message says why each
    failed."""


@dc.dataclass(kw_only=True)
class HallucinationConfig:
    """How far the offline 'generator' moves the object and misjudges the hand's depth."""

    # Perturb the generated image at all.
    enabled: bool = False
    # Largest shift of the object on the table (m, in O's x-y plane) and turn about its
    # vertical axis (deg); each drawn uniformly within ±.
    max_shift_m: float = 0.03
    max_yaw_deg: float = 20.0
    # The hand reconstruction's depth error along the camera ray through the wrist (m;
    # positive: the hand is placed too far from the camera).
    hand_depth_error_m: float = 0.0
    # Seed of the draws.
    seed: int = 0


@dc.dataclass(kw_only=True)
class SourceConfig:
    """The offline source's reach."""

    # Approach directions below the horizontal (deg; 90 = from straight above, for objects
    # lying down or too small to wrap from the side), and turns about the vertical away from
    # the straight reach from the robot base (deg), tried in this order (tilt-major).
    tilts_deg: list[float] = dc.field(default_factory=lambda: [45.0, 30.0, 60.0, 90.0])
    yaws_deg: list[float] = dc.field(default_factory=lambda: [0.0, 25.0, -25.0, 50.0, -50.0])
    # An object lower than this (m) is approached from above first (steepest tilt first): a
    # hand cannot wrap it from the side without touching the table.
    low_object_m: float = 0.07
    # A named part on top of the object is approached from above first, as a person takes a
    # cap: one whose direction from the object's centre (bounding-box centres) is at a cosine
    # of at least this to the vertical (0.7: within 45°; above 1: never). Not for a prompt's
    # target point, whose approaches ``min_facing`` already restricts. Tried on the six-task
    # trials (2026-12-22): the Shadow dropped the bottle by its cap from 45° and held it
    # from above; the rule applied to target points too lost the Inspire's can at the
    # marked point (held from 45°, slipped from above).
    above_facing_min: float = 0.7
    # With no part or point, the palm heads for this fraction of the object's height.
    height_fraction: float = 0.7
    # An approach must come into a target point's surface: cos(angle to the inward normal) ≥
    # this (a named part's approach must instead reach the part before any other part).
    min_facing: float = 0.2
    # The palm heads for a named part's bounding-box centre; where the approach through it
    # misses the part (the centre of a loop handle lies in its opening), it heads instead for
    # the part's surface point nearest that centre, moved this far (m) into the part's
    # material (a mug handle's grip bar is 8 mm thick: 3 mm lands inside it).
    part_aim_inset_m: float = 0.003
    # Handover: every keypoint of the fingers keeps this far from the receiver's part (m).
    free_clearance_m: float = 0.01
    # The proposer's fingertip grasp where the power grasp leaves a finger off the surface
    # (ProposerConfig.fingertip_gap, m; 0: power grasps only).
    fingertip_gap: float = ProposerConfig.fingertip_gap
    # How many times the fingertip grasp is tried, the palm farther off each time
    # (ProposerConfig.fingertip_steps).
    fingertip_steps: int = ProposerConfig.fingertip_steps
    # After a demo (one-shot) as it is, the demo's grasp from these approaches: [tilt, yaw]
    # (deg) added to the demo approach's tilt below the horizontal (clamped to 0..90) and to
    # its heading about the vertical, in this order; the palm heads for the point the demo's
    # palm faces, on the part it holds. Empty: the demo only. In the six-task evaluation's 36
    # one-shot rows these gained 7 trials and lost none (2026-12-24, diagrams/eval_history.md).
    demo_variants_deg: list[list[float]] = dc.field(
        default_factory=lambda: [
            [0.0, 25.0], [0.0, -25.0], [-15.0, 0.0], [15.0, 0.0], [0.0, 50.0], [0.0, -50.0],
            [-15.0, 25.0], [-15.0, -25.0], [15.0, 25.0], [15.0, -25.0],
        ]
    )  # fmt: skip
    # The generated image's perturbation.
    hallucination: HallucinationConfig = dc.field(default_factory=HallucinationConfig)


@dc.dataclass(kw_only=True)
class GeneratedGrasp:
    """One human grasp as an image model plus reconstruction would give it."""

    # The human hand in the generated image's camera frame Cg.
    hand_Cg: HumanHand
    # Where the generator drew the object (the truth of the generated image).
    X_CgO: RigidTransform
    # The grasp in the object frame as proposed (None for a demo hand).
    proposal: HumanGraspProposal | None
    # The approach direction in O (from the hand into the object).
    approach_O: np.ndarray
    # What this candidate is, in words ("tilt 45°, yaw +25°", "demo").
    description: str
    # Whether the job runs it before gathering others to rank against it: the grasp the
    # prompt itself gave (a demo as it is).
    preferred: bool = False


class OfflineHumanGraspSource:
    """Human grasps of one object (module docstring)."""

    def __init__(
        self,
        *,
        geometry: ObjectGeometry,
        hand_scale: float = 1.0,
        config: SourceConfig | None = None,
    ):
        self.geometry = geometry
        self.config = config or SourceConfig()
        self._proposer = HumanGraspProposer(
            geometry=geometry,
            config=ProposerConfig(
                hand_scale=hand_scale,
                fingertip_gap=self.config.fingertip_gap,
                fingertip_steps=self.config.fingertip_steps,
            ),
        )

    def _approaches_W(
        self, *, X_WO: RigidTransform, p_WR, facing_O=None
    ) -> list[tuple[np.ndarray, np.ndarray, str]]:
        """(approach, thumb-up direction, description) in W, in the config's order, the
        steepest tilt first for a low object or a part in the direction ``facing_O`` (O) that
        faces up (``SourceConfig.above_facing_min``). From above (tilt near 90°) the thumb
        points along the turned reach instead of up."""
        reach = X_WO.translation() - np.asarray(p_WR, float)
        reach[2] = 0.0
        if np.linalg.norm(reach) < 1e-6:
            reach = np.array([1.0, 0.0, 0.0])
        reach /= np.linalg.norm(reach)
        out = []
        tilts = list(self.config.tilts_deg)
        lo, hi = self.geometry.bounding_box()
        up_facing = facing_O is not None and (
            float(X_WO.rotation().multiply(facing_O)[2]) >= self.config.above_facing_min
        )
        if hi[2] - lo[2] < self.config.low_object_m or up_facing:  # from above first
            tilts.sort(reverse=True)
        for tilt in tilts:
            for yaw in self.config.yaws_deg:
                c, s = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
                r = np.array([c * reach[0] - s * reach[1], s * reach[0] + c * reach[1], 0.0])
                d = _tilted(r, np.radians(tilt))
                up = np.array([0.0, 0.0, 1.0]) if tilt < 80.0 else r
                out.append((d, up, f"tilt {tilt:g}°, yaw {yaw:+g}°"))
        return out

    def _hallucinated(self, X_CO: RigidTransform) -> RigidTransform:
        h = self.config.hallucination
        if not h.enabled:
            return X_CO
        rng = np.random.default_rng(h.seed)
        shift = rng.uniform(-h.max_shift_m, h.max_shift_m, size=2)
        yaw = np.radians(rng.uniform(-h.max_yaw_deg, h.max_yaw_deg))
        return X_CO @ RigidTransform(RotationMatrix.MakeZRotation(yaw), [*shift, 0.0])

    def _in_generated_image(self, hand_O: HumanHand, X_CgO: RigidTransform) -> HumanHand:
        hand = hand_O.transformed(X_CgO, "generated_camera")
        e = self.config.hallucination.hand_depth_error_m
        if self.config.hallucination.enabled and e != 0.0:
            ray = hand.keypoints[0] / np.linalg.norm(hand.keypoints[0])
            hand = HumanHand(
                keypoints=hand.keypoints + e * ray, handedness=hand.handedness, frame=hand.frame
            )
        return hand

    def candidates(
        self,
        *,
        X_CO: RigidTransform,
        X_WC: RigidTransform,
        p_WR,
        part: str | None = None,
        target_O=None,
        free_part: str | None = None,
        demo_hand_O: HumanHand | None = None,
    ) -> Iterator[GeneratedGrasp]:
        """Human grasps of the object observed at ``X_CO`` by the camera at ``X_WC``, reached
        from the robot base at ``p_WR`` (module docstring), best first.

        Args:
            part: the part the grasp must hold (None: the whole object).
            target_O: a point in O the palm heads for (a point or mask prompt's 3-D target).
            free_part: the part a handover's receiver needs; no finger comes near it.
            demo_hand_O: a demo's human hand in the object frame (one-shot): carried over as
                it is first (``preferred``), then its grasp from the ``demo_variants_deg``
                approaches (``part``, ``target_O`` and ``free_part`` are not used).
        Raises:
            GraspSourceError: for an unknown part or a bad demo hand.
            NoGraspError: when no approach gives a grasp (raised when the iteration ends
                without having yielded anything).
        """
        X_CgO = self._hallucinated(X_CO)
        if demo_hand_O is not None:
            if demo_hand_O.frame != "object":
                raise GraspSourceError(
                    f"the demo hand must be in the object frame, got frame {demo_hand_O.frame!r}"
                )
            M = demo_hand_O.X_FM
            yield GeneratedGrasp(
                hand_Cg=self._in_generated_image(demo_hand_O, X_CgO),
                X_CgO=X_CgO,
                proposal=None,
                approach_O=np.array(M.rotation().matrix()[:, 2]),  # the palm faces the object
                description="demo",
                preferred=True,
            )
            yield from self._demo_variants(demo=demo_hand_O, X_WO=X_WC @ X_CO, X_CgO=X_CgO)
            return
        for name in (part, free_part):
            if name is not None and name not in self.geometry.parts:
                raise GraspSourceError(
                    f"{self.geometry.name} has no part {name!r}; its parts are "
                    f"{sorted(self.geometry.parts) or 'none (a mesh without parts)'}"
                )
        if free_part is not None and free_part == part:
            raise GraspSourceError(f"the grasp cannot both hold and leave free the {part}")
        X_WO = X_WC @ X_CO
        R_OW = X_WO.rotation().inverse()
        target, n_O = self._target(part=part, target_O=target_O)
        inner = self._inner_aim(target=target, part=part) if n_O is None else target
        produced, reasons = 0, []
        facing_O = self._part_direction(part) if n_O is None else None
        for d_W, up_W, what in self._approaches_W(X_WO=X_WO, p_WR=p_WR, facing_O=facing_O):
            d_O, up_O = R_OW.multiply(d_W), R_OW.multiply(up_W)
            if n_O is not None and -float(d_O @ n_O) < self.config.min_facing:
                reasons.append(f"{what}: does not come into the target point's surface")
                continue
            aim = target
            if part is not None and self._misses(target=target, d_O=d_O, part=part):
                aim = inner  # through the part's opening: its own material instead
            if part is not None and self._blocked(target=aim, d_O=d_O, part=part):
                reasons.append(f"{what}: another part is in the way of the {part}")
                continue
            try:
                proposal = self._proposer.propose(
                    approach_O=d_O, up_O=up_O, target_O=aim, part=part
                )
            except ValueError as e:
                reasons.append(f"{what}: {e}")
                continue
            if free_part is not None:
                gap = float(
                    np.min(self.geometry.signed_distances(proposal.hand.keypoints, part=free_part))
                )
                if gap < self.config.free_clearance_m:
                    reasons.append(f"{what}: a finger comes {1000 * gap:.0f} mm from {free_part}")
                    continue
            produced += 1
            yield self._generated(proposal, X_CgO=X_CgO, what=what)
        if produced == 0:
            raise NoGraspError(
                f"no human grasp of the {part or self.geometry.name}: " + "; ".join(reasons[:6])
            )

    def _demo_variants(
        self, *, demo: HumanHand, X_WO: RigidTransform, X_CgO: RigidTransform
    ) -> Iterator[GeneratedGrasp]:
        """The demo's grasp proposed from the ``demo_variants_deg`` approaches (module
        docstring): the palm heads for the surface point the demo's palm faces, on the part
        there; an approach that does not come into that surface (``min_facing``), meets
        another part first, or closes no grasp is left out."""
        if not self.config.demo_variants_deg:
            return
        R_WO = X_WO.rotation()
        # the wrist frame's axes in O, copied (col() views memory a temporary may free)
        x_M, y_M, z_M = (np.array(demo.X_FM.rotation().matrix()[:, i]) for i in range(3))
        d_W = R_WO.multiply(z_M)
        k = demo.keypoints
        part = self._part_held(k[[4, 8, 12, 16, 20]])
        palm = k[[0, 5, 9, 13, 17]].mean(axis=0)
        target = self.geometry.ray_hit(palm - 0.05 * z_M, z_M, part=part, max_length=0.3)
        if target is None:  # the palm faces past the part (a handle's opening): its material
            _, surface, n = self.geometry.nearest(palm, part=part)
            target = surface - self.config.part_aim_inset_m * n
        n_O = self.geometry.nearest(target, part=part)[2]
        # the thumb's side of the demo (right hand: -y_M), turned with the approach
        thumb_W = R_WO.multiply(y_M * (-1.0 if demo.handedness == "right" else 1.0))
        tilt0 = np.degrees(np.arcsin(np.clip(-d_W[2], -1.0, 1.0)))
        # the approach's heading about the vertical (from straight above: the fingers')
        ahead_W = d_W if np.hypot(d_W[0], d_W[1]) > 1e-3 else R_WO.multiply(x_M)
        heading0 = np.degrees(np.arctan2(ahead_W[1], ahead_W[0]))
        R_OW = R_WO.inverse()
        seen = [(d_W, thumb_W)]  # approach and thumb directions already taken
        for dtilt, dyaw in self.config.demo_variants_deg:
            tilt = np.radians(np.clip(tilt0 + dtilt, 0.0, 90.0))
            heading = np.radians(heading0 + dyaw)
            v_W = _tilted(np.array([np.cos(heading), np.sin(heading), 0.0]), tilt)
            what = f"demo, tilt {dtilt:+g}°, yaw {dyaw:+g}°"
            v_O = R_OW.multiply(v_W)
            if -float(v_O @ n_O) < self.config.min_facing:
                continue
            if part is not None and self._blocked(target=target, d_O=v_O, part=part):
                continue
            up_W = _turned(thumb_W, a=d_W, b=v_W)
            if tilt > np.radians(90.0) - 1e-9:  # from straight above the yaw turns the thumb
                up_W = RotationMatrix.MakeZRotation(np.radians(dyaw)).multiply(up_W)
            if any(
                np.allclose(v_W, v, atol=1e-6) and np.allclose(up_W, u, atol=1e-6) for v, u in seen
            ):
                continue  # a clamped tilt gave an approach already taken
            seen.append((v_W, up_W))
            try:
                proposal = self._proposer.propose(
                    approach_O=v_O, up_O=R_OW.multiply(up_W), target_O=target, part=part
                )
            except ValueError:
                continue
            yield self._generated(proposal, X_CgO=X_CgO, what=what)

    def _generated(
        self, proposal: HumanGraspProposal, *, X_CgO: RigidTransform, what: str
    ) -> GeneratedGrasp:
        """The proposal as the generated image shows it."""
        return GeneratedGrasp(
            hand_Cg=self._in_generated_image(proposal.hand, X_CgO),
            X_CgO=X_CgO,
            proposal=proposal,
            approach_O=proposal.approach_O,
            description=what,
        )

    def _part_held(self, tips_O: np.ndarray) -> str | None:
        """The part nearest most of the fingertips (None for an object without parts)."""
        if not self.geometry.parts:
            return None
        names = sorted(self.geometry.parts)
        gaps = np.array([np.abs(self.geometry.signed_distances(tips_O, part=q)) for q in names])
        votes = np.bincount(np.argmin(gaps, axis=0), minlength=len(names))
        return names[int(np.argmax(votes))]

    def _target(self, *, part: str | None, target_O) -> tuple[np.ndarray, np.ndarray | None]:
        """The point the palm heads for and, for a target point, the outward normal there."""
        if target_O is not None:
            p = np.asarray(target_O, float)
            if p.shape != (3,) or not np.all(np.isfinite(p)):
                raise GraspSourceError(f"target_O must be 3 finite numbers, got {target_O}")
            distance, surface, n = self.geometry.nearest(p, part=part)
            if abs(distance) > 0.02:
                raise GraspSourceError(
                    f"the target point {np.round(p, 3)} is {1000 * abs(distance):.0f} mm from "
                    f"the {part or self.geometry.name}'s surface (at most 20 mm)"
                )
            return surface, n
        lo, hi = self.geometry.bounding_box(part=part)
        target = 0.5 * (lo + hi)
        if part is None:
            target[2] = lo[2] + self.config.height_fraction * (hi[2] - lo[2])
        return target, None

    def _part_direction(self, part: str | None) -> np.ndarray | None:
        """The unit direction (O) from the centre of the object's bounding box to that of
        ``part``'s; None for the whole object or a part centred within 1 cm of it."""
        if part is None:
            return None
        lo, hi = self.geometry.bounding_box()
        lo_p, hi_p = self.geometry.bounding_box(part=part)
        v = 0.5 * (lo_p + hi_p) - 0.5 * (lo + hi)
        return v / np.linalg.norm(v) if np.linalg.norm(v) > 0.01 else None

    def _inner_aim(self, *, target: np.ndarray, part: str | None) -> np.ndarray:
        """``target``, or where it lies outside ``part`` the part's surface point nearest it
        moved ``part_aim_inset_m`` into the part."""
        if part is None:
            return target
        distance, surface, n = self.geometry.nearest(target, part=part)
        return target if distance <= 0.0 else surface - self.config.part_aim_inset_m * n

    def _misses(self, *, target: np.ndarray, d_O: np.ndarray, part: str) -> bool:
        """Whether the approach through ``target`` passes the part without meeting it."""
        return self.geometry.ray_hit(target - 0.5 * d_O, d_O, part=part, max_length=1.0) is None

    def _blocked(self, *, target: np.ndarray, d_O: np.ndarray, part: str) -> bool:
        """Whether another part stands in front of ``part`` along the approach."""
        start = target - 0.5 * d_O
        on_part = self.geometry.ray_hit(start, d_O, part=part, max_length=1.0)
        first = self.geometry.ray_hit(start, d_O, max_length=1.0)
        return on_part is None or first is None or float(np.linalg.norm(on_part - first)) > 0.005


def _turned(v: np.ndarray, *, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``v`` turned by the smallest rotation that takes the unit vector ``a`` to ``b``."""
    axis = np.cross(a, b)
    s, c = float(np.linalg.norm(axis)), float(np.clip(a @ b, -1.0, 1.0))
    if s < 1e-9:
        return np.asarray(v, float)
    R = RotationMatrix(AngleAxis(np.arctan2(s, c), axis / s))
    return R.multiply(np.asarray(v, float))


def _tilted(r: np.ndarray, tilt: float) -> np.ndarray:
    """The horizontal unit direction ``r`` tilted down by ``tilt`` (rad)."""
    return np.cos(tilt) * r + np.sin(tilt) * np.array([0.0, 0.0, -1.0])
