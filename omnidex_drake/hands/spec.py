"""Robot hand specifications: everything the rest of the project knows about a hand.

A hand is one model file under ``models/hands/`` plus one spec YAML under
``omnidex_drake/hands/specs/<name>.yaml`` that this module loads with Drake's
``yaml_load_typed``. The spec names the actuators and the leader joints they drive, the coupler
table (it must agree with the model's ``<mimic>`` tags; a test checks), the fingertip frames,
the links whose contact forces make each finger's force reading, the human-keypoint
correspondences used by retargeting, and the hardware conventions (raw position and force
encodings). Nothing else in the code mentions a particular hand, so adding a hand is a model and
a spec.

Frames (monogram notation): ``H`` is the hand's base frame, the body frame of ``base_link``. By
the project's convention +z_H points from the wrist toward the fingers and ``palm_normal_H``
gives the direction the palm faces. ``E`` is the arm's end-effector (tool flange) frame and
``X_EH`` the pose at which the wrist adapter holds the hand.
"""

import dataclasses as dc
from functools import cache
from pathlib import Path

import numpy as np
from pydrake.common.schema import Transform
from pydrake.common.yaml import yaml_load_typed

from omnidex_drake.paths import resolve_uri

SPEC_DIR = Path(__file__).resolve().parent / "specs"

FINGER_NAMES = ("thumb", "index", "middle", "ring", "pinky")
"""Finger names in the order of the human 21-keypoint skeleton (MediaPipe / OpenPose)."""


@dc.dataclass(kw_only=True)
class LinearEncoding:
    """An affine map between a model quantity (rad or N) and a raw device value.

    The raw value at ``model_a`` is ``raw_a`` and at ``model_b`` is ``raw_b``; raw values are
    clamped to ``[raw_min, raw_max]``. Example (Inspire ANGLE_SET, manual S1 §2.6.11): the joint's
    lower limit (open) is raw 1000 and its upper limit (closed) raw 0.
    """

    # Two model-side values (rad for positions, N for forces) ...
    model_a: float = 0.0
    model_b: float = 1.0
    # ... and the raw device values that correspond to them.
    raw_a: float = 0.0
    raw_b: float = 1.0
    # The device's valid raw range; conversions clamp to it.
    raw_min: float = -np.inf
    raw_max: float = np.inf

    def to_raw(self, value: np.ndarray | float) -> np.ndarray:
        """Converts model values (rad or N) to raw device values, rounded and clamped."""
        scale = (self.raw_b - self.raw_a) / (self.model_b - self.model_a)
        raw = self.raw_a + (np.asarray(value, dtype=float) - self.model_a) * scale
        return np.clip(np.rint(raw), self.raw_min, self.raw_max)

    def from_raw(self, raw: np.ndarray | float) -> np.ndarray:
        """Converts raw device values to model values (rad or N)."""
        scale = (self.model_b - self.model_a) / (self.raw_b - self.raw_a)
        return self.model_a + (np.asarray(raw, dtype=float) - self.raw_a) * scale


@dc.dataclass(kw_only=True)
class ActuatorSpec:
    """One actuated degree of freedom of the hand."""

    # Actuator name; the model declares a transmission/actuator of this name.
    name: str = ""
    # The (leader) joint the actuator drives.
    joint: str = ""
    # The finger this actuator moves (one of FINGER_NAMES), whose force reading limits it;
    # empty for an actuator that moves no finger (a wrist joint).
    finger: str = ""
    # +1 if increasing the joint position closes the finger, -1 if it opens it.
    closing_sign: float = 1.0
    # Proportional gain of the implicit PD position servo (N·m/rad).
    kp: float = 0.0
    # Derivative gain of the implicit PD position servo (N·m·s/rad).
    kd: float = 0.0
    # Default per-finger force ceiling applied through hand.force_limit (N).
    default_force_limit: float = 0.0
    # Raw position register encoding (e.g. Inspire ANGLE 0-1000); None if the hand has none.
    position_encoding: LinearEncoding | None = None
    # The human joint whose flexion retargeting's copy-init copies to this actuator
    # ("index_mcp", "index_pip", "index_dip", "thumb_cmc", "thumb_mcp", "thumb_ip", ...);
    # empty for actuators that are not a flexion (abduction, wrist, thumb rotation).
    human_flexion: str = ""
    # Index of this actuator in the device's register groups (Inspire: 0 little, 1 ring,
    # 2 middle, 3 index, 4 thumb bend, 5 thumb rotation); -1 if the driver uses spec order.
    device_index: int = -1


@dc.dataclass(kw_only=True)
class CouplerSpec:
    """A joint coupling: q_follower = ratio · q_leader + offset (URDF ``<mimic>``)."""

    follower: str = ""
    leader: str = ""
    ratio: float = 1.0
    offset: float = 0.0


@dc.dataclass(kw_only=True)
class KeypointCorrespondence:
    """A robot frame matched to one of the 21 human keypoints during retargeting."""

    # Index in the 21-keypoint MediaPipe/OpenPose order (0 wrist, 4 thumb tip, 8 index tip...).
    keypoint: int = -1
    # Frame in the hand model whose origin is matched to that keypoint.
    frame: str = ""
    # Weight of the squared distance in the retargeting cost.
    weight: float = 1.0


@dc.dataclass(kw_only=True)
class FingerSpec:
    """One finger: its fingertip, force-sensing links and retargeting correspondences."""

    # One of FINGER_NAMES.
    name: str = ""
    # Frame at the fingertip (the point retargeting matches to the human fingertip).
    tip_frame: str = ""
    # Optional frame at the centre of the distal pad surface, +z its outward normal.
    pad_frame: str = ""
    # Outward normal of the fingertip pad, expressed in the tip frame.
    tip_normal: list[float] = dc.field(default_factory=lambda: [1.0, 0.0, 0.0])
    # Links whose contact forces (against anything outside the hand) sum to the finger's
    # force reading, hand.force_measured.
    force_links: list[str] = dc.field(default_factory=list)
    # Human keypoints matched to robot frames (fingertip first).
    correspondences: list[KeypointCorrespondence] = dc.field(default_factory=list)


@dc.dataclass(kw_only=True)
class ForceEncoding:
    """How the device reports and accepts finger forces."""

    # Raw force units per newton (Inspire FTP: grams, 1 N = 101.97 g).
    raw_per_newton: float = 1.0
    # Valid raw range of the force set-point register (e.g. Inspire FORCE_SET 0..3000).
    set_min: float = -np.inf
    set_max: float = np.inf
    # Valid raw range of the measured-force register (e.g. Inspire FORCE_ACT -4000..4000).
    measured_min: float = -np.inf
    measured_max: float = np.inf

    def newtons_to_raw(self, force_n: np.ndarray | float) -> np.ndarray:
        """Converts a force set-point in N to raw units, rounded and clamped."""
        raw = np.rint(np.asarray(force_n, dtype=float) * self.raw_per_newton)
        return np.clip(raw, self.set_min, self.set_max)

    def raw_to_newtons(self, raw: np.ndarray | float) -> np.ndarray:
        """Converts a raw measured force to N."""
        return np.asarray(raw, dtype=float) / self.raw_per_newton


@dc.dataclass(kw_only=True)
class HandSpec:
    """Everything the project knows about one robot hand."""

    # Short name used on the command line and in scenarios ("inspire", "leap", "shadow").
    name: str = ""
    # A sentence naming the hand and the sources of its numbers.
    description: str = ""
    # "right" or "left".
    handedness: str = "right"
    # package://omnidex/... URI of the URDF/SDF.
    model: str = ""
    # Body whose frame is the hand base frame H.
    base_link: str = ""
    # Direction the palm faces, in H (unit vector).
    palm_normal_H: list[float] = dc.field(default_factory=lambda: [1.0, 0.0, 0.0])
    # Point of H at the centre of the space the closing fingers enclose (a power grasp of a
    # ~65 mm cylinder); a scenario object with place_at_grasp_center is put there.
    grasp_center_H: list[float] = dc.field(default_factory=lambda: [0.0, 0.0, 0.0])
    # Pose of the robot hand base H in the human wrist frame M (human.keypoints) when the robot
    # hand imitates the human hand: retargeting's copy-init places the hand with it.
    X_MH: Transform = dc.field(default_factory=Transform)
    # Robot / human finger length (middle finger, MCP to tip): trajectory retargeting scales
    # each human finger about its base by this much.
    finger_scale: float = 1.0
    # Pose of H in the arm's end-effector frame E when mounted with the wrist adapter.
    X_EH: Transform = dc.field(default_factory=Transform)
    # Actuated degrees of freedom, in the order of the hand.position port.
    actuators: list[ActuatorSpec] = dc.field(default_factory=list)
    # Joint couplings (must match the model's <mimic> tags).
    couplers: list[CouplerSpec] = dc.field(default_factory=list)
    # Fingers, in the order of the hand.force_measured port.
    fingers: list[FingerSpec] = dc.field(default_factory=list)
    # Force reporting convention of the hardware; None if the hand has no force sensors.
    force_encoding: ForceEncoding | None = None
    # Named actuator configurations (rad, spec actuator order), e.g. "power_preshape"; "open"
    # (every actuator at its opening limit) is always available and needs no entry.
    configurations: dict[str, list[float]] = dc.field(default_factory=dict)

    # ---- derived views -------------------------------------------------------------------
    @property
    def actuator_names(self) -> list[str]:
        return [a.name for a in self.actuators]

    @property
    def actuated_joints(self) -> list[str]:
        return [a.joint for a in self.actuators]

    @property
    def finger_names(self) -> list[str]:
        return [f.name for f in self.fingers]

    def finger(self, name: str) -> FingerSpec:
        for f in self.fingers:
            if f.name == name:
                return f
        raise KeyError(f"hand {self.name!r} has no finger {name!r}; fingers: {self.finger_names}")

    def actuator_finger_indices(self) -> list[int]:
        """For each actuator, the index of its finger in ``fingers`` (-1: no finger)."""
        return [self.finger_names.index(a.finger) if a.finger else -1 for a in self.actuators]

    def joint_positions(self, q_actuated, joint_names: list[str]) -> np.ndarray:
        """The hand's joint vector (in ``joint_names`` order) for the actuator positions: each
        actuator's joint takes its value, each coupler follower ratio · leader + offset, every
        other joint 0."""
        q = np.zeros(len(joint_names))
        index = {n: i for i, n in enumerate(joint_names)}
        for a, v in zip(self.actuators, np.asarray(q_actuated, float), strict=True):
            q[index[a.joint]] = v
        for c in self.couplers:
            q[index[c.follower]] = c.ratio * q[index[c.leader]] + c.offset
        return q

    def validate(self) -> None:
        """Checks the spec's internal consistency; raises ValueError naming the problem."""
        problems = []
        for field in ("name", "model", "base_link"):
            if not getattr(self, field):
                problems.append(f"{field} is required")
        if not self.actuators or not self.fingers:
            problems.append("at least one actuator and one finger are required")
        if self.handedness not in ("right", "left"):
            problems.append(f"handedness must be 'right' or 'left', not {self.handedness!r}")
        names = self.finger_names
        for n in names:
            if n not in FINGER_NAMES:
                problems.append(f"finger {n!r} is not one of {list(FINGER_NAMES)}")
        if len(set(names)) != len(names):
            problems.append(f"finger names repeat: {names}")
        for a in self.actuators:
            if a.finger and a.finger not in names:
                problems.append(f"actuator {a.name!r} names finger {a.finger!r}, not in {names}")
            if a.closing_sign not in (1.0, -1.0):
                problems.append(f"actuator {a.name!r}: closing_sign must be +1 or -1")
            if not a.name or not a.joint:
                problems.append(f"actuator {a.name!r}: name and joint are required")
            if a.kp <= 0 or a.kd < 0 or a.default_force_limit <= 0:
                problems.append(f"actuator {a.name!r}: kp > 0, kd >= 0, force limit > 0 required")
        indices = [a.device_index for a in self.actuators if a.device_index >= 0]
        if indices and sorted(indices) != list(range(len(self.actuators))):
            problems.append(f"device_index values {indices} are not a permutation of 0..n-1")
        human_joints = {f"{f}_{j}" for f in FINGER_NAMES[1:] for j in ("mcp", "pip", "dip")}
        human_joints |= {"thumb_cmc", "thumb_mcp", "thumb_ip"}
        for a in self.actuators:
            if a.human_flexion and a.human_flexion not in human_joints:
                problems.append(
                    f"actuator {a.name!r}: human_flexion {a.human_flexion!r} is not one of "
                    f"{sorted(human_joints)}"
                )
        joints = self.actuated_joints
        if len(set(joints)) != len(joints):
            problems.append(f"two actuators drive the same joint: {joints}")
        for c in self.couplers:
            if c.follower in joints:
                problems.append(f"coupler follower {c.follower!r} is also actuated")
        for f in self.fingers:
            for k in f.correspondences:
                if not 0 <= k.keypoint <= 20:
                    problems.append(f"finger {f.name!r}: keypoint {k.keypoint} outside 0..20")
            if not f.tip_frame:
                problems.append(f"finger {f.name!r} has no tip_frame")
            if not f.force_links:
                problems.append(f"finger {f.name!r} has no force_links")
        for cname, q in self.configurations.items():
            if len(q) != len(self.actuators):
                problems.append(
                    f"configuration {cname!r} has {len(q)} entries for "
                    f"{len(self.actuators)} actuators"
                )
        if not (np.isfinite(self.finger_scale) and self.finger_scale > 0):
            problems.append("finger_scale must be positive")
        if not np.isclose(np.linalg.norm(self.palm_normal_H), 1.0, atol=1e-6):
            problems.append("palm_normal_H must be a unit vector")
        if problems:
            raise ValueError(f"hand spec {self.name!r} is invalid: " + "; ".join(problems))


def available_hands() -> list[str]:
    """Names of the hands with a spec file, sorted."""
    return sorted(p.stem for p in SPEC_DIR.glob("*.yaml"))


@cache
def _load_spec_file(path: str) -> HandSpec:
    spec = yaml_load_typed(schema=HandSpec, filename=path)
    spec.validate()
    resolve_uri(spec.model)  # the model file must exist
    return spec


def load_hand_spec(name: str) -> HandSpec:
    """Loads the spec of the hand ``name`` (see ``available_hands()``), or of a YAML path.

    Raises:
        ValueError: for an unknown hand name (the message lists the known ones).
    """
    path = Path(name)
    if path.suffix in (".yaml", ".yml") and path.is_file():
        return _load_spec_file(str(path.resolve()))
    known = available_hands()
    if name not in known:
        raise ValueError(f"unknown hand {name!r}; known hands: {known}")
    return _load_spec_file(str(SPEC_DIR / f"{name}.yaml"))
