"""The offline human-grasp source: human hand grasps of an object, from its geometry alone.

It stands in for the image generator and hand reconstruction of the paper (Sec. III-C) when no
model is reachable. A grasp is built the way a person reaches: the palm approaches the object
along a direction (by default horizontally, toward the object's axis, with the thumb up: a
side power grasp), the palm stops ``palm_gap`` short of the surface, and each finger of the
project's skeleton (``human.skeleton``) curls — all its joints together — until it touches the
surface. The thumb takes, of the oppositions and curls that put it on the surface pushing
against the fingers, the one that opposes them most squarely, its tip nearest the index tip's
antipode across the object; where none opposes them, it stays off the surface. Of the hand's
rolls about the approach axis, the one with the most fingers touching and the fingertips
nearest the surface is kept. The palm heads for the named part (the whole object when none is
named), but the fingers and the thumb close onto the whole object: a finger stops on whatever
part it meets first (a mug's body behind its handle) and never passes through one part to reach
another; the roll's score counts the fingertips' distances to the named part. Where that
leaves a finger off the surface and ``ProposerConfig.fingertip_gap`` is set (2 cm by default),
a fingertip grasp (the palm held that far off, so that the fingers meet the surface with their
tips) competes with it, tried again twice as far off while it still leaves a finger off the part
(``fingertip_steps``, 2: long fingers reach past a cap seen from above). Where no thumb pose
touches the part pushing against the fingers, the thumb is held off the object where it comes
nearest the index tip's antipode (never curled into it). The result is a ``HumanHand`` in the
object frame O (21 keypoints, metres), with per-finger contact flags.

Frames: O the object, M the human wrist frame (``human.keypoints``: +x toward the middle
finger, +z out of the palm, right hand: thumb toward −y).
"""

import dataclasses as dc

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from omnidex_drake.human import (
    DEFAULT_SKELETON,
    FINGER_KEYPOINTS,
    FingerAngles,
    HumanHand,
    HumanHandError,
    keypoints_from_angles,
)
from omnidex_drake.objects.geometry import ObjectGeometry

LONG_FINGERS = ("index", "middle", "ring", "pinky")


@dc.dataclass(kw_only=True)
class ProposerConfig:
    """How the offline source shapes a grasp."""

    # Size of the proposing hand relative to the project skeleton's adult hand: a robot hand's
    # HandSpec.finger_scale proposes grasps its fingers can reach (the palm and finger
    # thicknesses below scale with it).
    hand_scale: float = 1.0
    # Gap between the palm's skin and the object surface along the approach (m).
    palm_gap: float = 0.005
    # Where the power grasp leaves a finger off the surface, a fingertip grasp is tried with
    # the palm this far from it (m; 0: never): the fingers then meet the surface with their
    # tips, as a person takes a cap, a handle or a neck that the palm cannot wrap. The
    # better-scoring of the two is kept. 2 cm: over the six-task suite's 72 full-method jobs
    # it turned 3 failures into successes and 1 success into a drop (22 against 20;
    # diagrams/eval_history.md, "fingertip grasps on").
    fingertip_gap: float = 0.02
    # While the fingertip grasp still leaves a finger off the part, it is tried again with the
    # palm farther off, at 2, 3, … times fingertip_gap up to this many times (1: once): long
    # fingers reach past a small part (a cap seen from above) onto what lies below it.
    fingertip_steps: int = 2
    # Half-thickness of the palm and of a finger around its keypoints (the keypoints are joint
    # centres), m; anthropometric, adult hand.
    palm_half_thickness: float = 0.012
    finger_radius: float = 0.008
    # Fully curled joint angles (rad) of a long finger (MCP, PIP, DIP) and of the thumb
    # (CMC, MCP, IP); a finger's curl s ∈ [0, 1] scales them together.
    finger_curl: tuple[float, float, float] = (1.4, 1.6, 1.2)
    thumb_curl: tuple[float, float, float] = (0.7, 0.9, 1.0)
    # Thumb opposition (abduction at the CMC, rad) and curl candidates (negative curl extends
    # the thumb away from the palm).
    thumb_abductions: tuple[float, ...] = tuple(np.round(np.linspace(-1.0, 1.2, 12), 3))
    thumb_curls: tuple[float, ...] = tuple(np.round(np.linspace(-0.6, 1.6, 23), 3))
    # The thumb must push against the fingers: the cosine between its tip's inward surface
    # normal and the resultant of the touching fingertips' stays below this (0: at least a
    # right angle; a thumb beside the fingers squeezes nothing).
    max_thumb_cosine: float = 0.0
    # A finger counts as touching when its skin is within this of the surface (m).
    touch_tolerance: float = 0.003
    # Roll of the hand about the approach axis (deg) tried around the thumb-up pose.
    rolls_deg: tuple[float, ...] = (-60.0, -30.0, 0.0, 30.0, 60.0)
    # Curl search resolution.
    curl_steps: int = 40
    # Clearance (m) of every finger's skin above the support plane z_O = 0 (catalogue objects
    # rest on it: O sits at the footprint centre); a hand that would dip below is raised.
    support_clearance: float = 0.015


@dc.dataclass(kw_only=True)
class HumanGraspProposal:
    """A proposed human grasp and how it was made."""

    hand: HumanHand  # in the object frame O
    X_OM: RigidTransform  # the wrist frame
    approach_O: np.ndarray  # unit vector from the hand into the object
    contact_point_O: np.ndarray  # where the approach axis meets the surface
    curl: dict[str, float]  # per finger, the curl s at contact (1.0 = no contact)
    touching: dict[str, bool]


def _sample_finger(points: np.ndarray, spacing: float = 0.005) -> np.ndarray:
    out = [points[0]]
    for a, b in zip(points[:-1], points[1:], strict=True):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / spacing)))
        out.extend(a + (b - a) * t for t in np.linspace(0, 1, n + 1)[1:])
    return np.array(out)


class HumanGraspProposer:
    """Proposes human grasps of one object (module docstring)."""

    def __init__(self, *, geometry: ObjectGeometry, config: ProposerConfig | None = None):
        self.geometry = geometry
        self.config = config or ProposerConfig()
        if not self.config.fingertip_gap >= 0.0:
            raise ValueError(f"fingertip_gap must be >= 0, got {self.config.fingertip_gap}")
        if not self.config.fingertip_steps >= 1:
            raise ValueError(f"fingertip_steps must be >= 1, got {self.config.fingertip_steps}")
        self._skeleton = DEFAULT_SKELETON.scaled(self.config.hand_scale)

    def _hand(self, curl: dict[str, float], abduction: float) -> HumanHand:
        c = self.config
        angles = {
            f: FingerAngles(flexion=tuple(curl[f] * v for v in c.finger_curl)) for f in LONG_FINGERS
        }
        angles["thumb"] = FingerAngles(
            flexion=tuple(curl["thumb"] * v for v in c.thumb_curl), abduction=abduction
        )
        return keypoints_from_angles(angles, skeleton=self._skeleton)

    def _finger_clearance(
        self, k_O: np.ndarray, finger: str, part: str | None = None, *, first: int = 0
    ) -> float:
        """Smallest surface distance of the finger's skin from its keypoint ``first`` (0: the
        MCP, or the thumb's CMC) to the tip, to ``part`` (None: the whole object)."""
        samples = _sample_finger(k_O[list(FINGER_KEYPOINTS[finger])[first:]])
        d = self.geometry.signed_distances(samples, part=part)
        return float(d.min() - self.config.finger_radius * self.config.hand_scale)

    def propose(
        self,
        *,
        approach_O=(1.0, 0.0, 0.0),
        up_O=(0.0, 0.0, 1.0),
        target_O=None,
        part: str | None = None,
    ) -> HumanGraspProposal:
        """A power grasp with the palm approaching along ``approach_O`` (from the hand into
        the object) toward ``target_O`` (default: the centre of the object's or the part's
        bounding box), the thumb toward ``up_O`` (projected perpendicular to the approach)."""
        d = np.asarray(approach_O, float)
        if d.shape != (3,) or not np.all(np.isfinite(d)) or np.linalg.norm(d) < 1e-9:
            raise ValueError(f"approach_O must be a nonzero 3-vector, got {approach_O}")
        d = d / np.linalg.norm(d)
        up = np.asarray(up_O, float)
        up = up - (up @ d) * d
        if np.linalg.norm(up) < 1e-6:
            raise ValueError("up_O is parallel to the approach direction")
        up /= np.linalg.norm(up)
        if target_O is None:
            lo, hi = self.geometry.bounding_box(part=part)
            target = 0.5 * (lo + hi)
        else:
            target = np.asarray(target_O, float)
        hit = self.geometry.ray_hit(target - 0.5 * d, d, part=part, max_length=1.0)
        if hit is None:
            raise ValueError(
                f"the approach toward {target} along {d} misses the {part or 'object'}"
            )
        best = self._best_roll(d=d, up=up, hit=hit, part=part, gap=self.config.palm_gap)
        for step in range(1, self.config.fingertip_steps + 1):
            if self.config.fingertip_gap <= 0.0 or (best is not None and all(best[1][3].values())):
                break
            gap = step * self.config.fingertip_gap
            tips = self._best_roll(d=d, up=up, hit=hit, part=part, gap=gap)
            if tips is not None and (best is None or tips[0] > best[0]):
                best = tips
        if best is None:
            raise ValueError(f"no grasp of the {part or self.geometry.name} along {d}")
        k_O, X_OM, curl, touching = best[1]
        return HumanGraspProposal(
            hand=HumanHand(keypoints=k_O, handedness="right", frame="object"),
            X_OM=X_OM,
            approach_O=d,
            contact_point_O=hit,
            curl=curl,
            touching=touching,
        )

    def _best_roll(self, *, d, up, hit, part, gap):
        """(score, closed hand) of the best roll about the approach axis with the palm ``gap``
        off the surface; None when no roll closes."""
        best = None
        for roll in self.config.rolls_deg:
            c, s_ = np.cos(np.radians(roll)), np.sin(np.radians(roll))
            up_r = c * up + s_ * np.cross(d, up)  # up rolled about the approach axis
            candidate, contact = None, hit
            for _ in range(3):  # raise the hand off the support plane, re-closing each time
                candidate = self._close(d=d, up=up_r, hit=contact, part=part, gap=gap)
                if candidate is None:
                    break
                low = candidate[0][:, 2].min() - self.config.finger_radius
                if low >= self.config.support_clearance - 1e-4:
                    break
                raised = self.geometry.ray_hit(
                    contact + [0.0, 0.0, self.config.support_clearance - low] - 0.5 * d,
                    d,
                    part=part,
                    max_length=1.0,
                )
                if raised is None:
                    candidate = None
                    break
                contact = raised
            if candidate is None:
                continue
            k = candidate[0]
            # the fingertips' skin on the surface (gaps in cm), every finger touching first
            gaps = self.geometry.signed_distances(k[[4, 8, 12, 16, 20]], part=part)
            gaps = np.abs(gaps - self.config.finger_radius) * 100.0
            score = 10.0 * sum(candidate[3].values()) - float(np.sum(gaps))
            if best is None or score > best[0]:
                best = (score, candidate)
        return best

    def _close(
        self, *, d: np.ndarray, up: np.ndarray, hit: np.ndarray, part: str | None, gap: float
    ):
        """Places the palm ``gap`` from the surface point ``hit`` (thumb toward ``up``) and
        closes the fingers onto the object: (keypoints in O, X_OM, curl, touching), a finger
        touching where it stops on ``part`` (None: anywhere on the object)."""
        # wrist frame: z_M = approach (palm toward the object), thumb (−y_M) toward up
        y_M = -up
        x_M = np.cross(y_M, d)
        R_OM = RotationMatrix(np.column_stack([x_M, y_M, d]))
        flat = self._hand({f: 0.0 for f in ("thumb", *LONG_FINGERS)}, 0.0)
        k_M = flat.X_FM.inverse().multiply(flat.keypoints.T).T
        palm_M = k_M[[0, 5, 9, 13, 17]].mean(axis=0)
        standoff = gap + self.config.palm_half_thickness * self.config.hand_scale
        X_OM = RigidTransform(R_OM, hit - standoff * d - R_OM.multiply(palm_M))

        def in_O(h: HumanHand) -> np.ndarray:
            return X_OM.multiply(h.X_FM.inverse()).multiply(h.keypoints.T).T

        steps = np.linspace(0.0, 1.0, self.config.curl_steps + 1)
        curl = {f: 1.0 for f in ("thumb", *LONG_FINGERS)}
        touching = {f: False for f in curl}
        tol = self.config.touch_tolerance
        for f in LONG_FINGERS:
            for n, s in enumerate(steps):
                trial = {**{g: 0.0 for g in curl}, f: s}
                k = in_O(self._hand(trial, 0.0))
                if self._finger_clearance(k, f) <= 0.0:  # it meets the object, any part
                    if n == 0:  # the straight finger is already inside: the palm is misplaced
                        return None
                    curl[f] = float(s)
                    # on the named part (any part counts when none is named)
                    touching[f] = part is None or self._finger_clearance(k, f, part) <= tol
                    break
        # the thumb: of the (opposition, curl) pairs that put its distal phalanx on the part
        # (and no bit of it into any part), the one that pushes most squarely against the
        # fingers (its tip's inward surface normal against the resultant of theirs), then whose
        # tip lands nearest the index tip's antipode across the approach axis (where a pinch of
        # the object would put it). A thumb that cannot push against the fingers at all stays
        # off the surface: a thumb beside the fingers squeezes nothing.
        k_curled = in_O(self._hand(curl, 0.0))
        index_tip = k_curled[8]
        across = np.cross(up, d)
        antipode = index_tip - 2.0 * ((index_tip - hit) @ across) * across
        push = np.zeros(3)
        for f, tip in zip(LONG_FINGERS, (8, 12, 16, 20), strict=True):
            if touching[f]:
                push -= self.geometry.nearest(k_curled[tip], part=part)[2]
        push = push / np.linalg.norm(push) if np.linalg.norm(push) > 1e-9 else None
        poses = []
        for a in self.config.thumb_abductions:
            for s in self.config.thumb_curls:
                try:
                    poses.append((a, float(s), in_O(self._hand({**curl, "thumb": s}, a))))
                except HumanHandError:  # a thumb bent behind the palm: no human hand
                    continue
        best = None
        for a, s, k in poses:
            # touching the part with the distal phalanx, nothing of the thumb from its MCP on
            # inside the object (its base, the thenar, may rest on it)
            if abs(self._finger_clearance(k, "thumb", part, first=2)) > tol:
                continue
            if self._finger_clearance(k, "thumb", first=1) < -tol:
                continue
            miss = float(np.linalg.norm(k[4] - antipode))
            cosine = 0.0
            if push is not None:
                cosine = float(-self.geometry.nearest(k[4], part=part)[2] @ push)
                if cosine >= self.config.max_thumb_cosine:
                    continue
            # opposition first: 1 cm of miss weighs as much as 0.01 of cosine
            score = cosine + miss
            if best is None or score < best[0]:
                best = (score, a, s)
        abduction = 0.0
        if best is not None:
            abduction, curl["thumb"], touching["thumb"] = best[1], best[2], True
        else:  # no thumb pose pushes against the fingers: held off the object, nearest the
            # antipode (nearest first, the first clear one taken)
            for a, s, k in sorted(poses, key=lambda pose: np.linalg.norm(pose[2][4] - antipode)):
                if self._finger_clearance(k, "thumb", first=1) >= -tol:
                    abduction, curl["thumb"] = a, s
                    break
        return in_O(self._hand(curl, abduction)), X_OM, curl, touching
