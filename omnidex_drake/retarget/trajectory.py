"""Trajectory retargeting: a sequence of human hand poses (teleoperation, video) mapped frame by
frame onto the robot hand with its wrist fixed, fast enough for a real-time loop.

The hand base H is held; each frame's human keypoints are expressed in that frame's human wrist
frame M and carried into H through the spec's fixed X_MH (optionally scaled human → robot).
The unknowns are the actuated joints only: every coupler follower is computed from its
leader, so couplers hold exactly, and the leaders' bounds are the intersection of their own
limits with those their followers impose, so no joint ever leaves its limits. Each frame is a
bounded Gauss-Newton (Levenberg-Marquardt) fit of the weighted correspondence residuals plus
an optional smoothing term toward the previous frame, warm-started from it, with the plant's
C++ kinematics and Jacobians.
"""

import dataclasses as dc
import time

import numpy as np
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import JacobianWrtVariable

from omnidex_drake.hands import HandSpec, load_hand_spec
from omnidex_drake.human import FINGER_KEYPOINTS, FINGERS, HumanHand
from omnidex_drake.paths import make_parser
from omnidex_drake.station.sim_station import hand_joint_limits


@dc.dataclass(kw_only=True)
class TrajectoryConfig:
    """Settings of the trajectory retargeter."""

    # Human → robot finger scale: each human finger is scaled about its base (MCP; the
    # thumb's CMC) before it is mapped, since robot fingers are longer or shorter than human
    # ones; None = the hand spec's finger_scale.
    scale: float | None = None
    # Weight of the squared change from the previous frame's solution (m²/rad²); 0 = none.
    smoothing: float = 1e-4
    # Scale on the spec weights of correspondences that are not fingertips.
    intermediate_weight: float = 1.0
    # Levenberg-Marquardt iterations per frame at most (rejected trial steps count too).
    max_iterations: int = 8
    # A joint step below this (rad), or an accepted step moving no correspondence point more
    # than tip_tolerance (m), ends the frame.
    step_tolerance: float = 1e-3
    tip_tolerance: float = 2e-4
    # An accepted step lowering the cost by less than this fraction also ends the frame (the
    # large-residual case: a finger that cannot reach its target converges only linearly).
    cost_tolerance: float = 1e-2
    # Initial Levenberg-Marquardt damping (m²); it grows tenfold on a step that raises the
    # cost and shrinks threefold (down to this value) on one that lowers it.
    damping: float = 1e-6
    # Largest change of any joint in one iteration (rad).
    max_step: float = 0.2


@dc.dataclass(kw_only=True)
class FrameResult:
    """One retargeted frame."""

    q_actuated: np.ndarray
    fingertip_error_m: dict[str, float]
    solve_time_s: float
    iterations: int


class TrajectoryRetargeter:
    """Maps human hand sequences onto one robot hand with a fixed wrist."""

    def __init__(self, *, hand: str | HandSpec, config: TrajectoryConfig | None = None):
        self.spec = hand if isinstance(hand, HandSpec) else load_hand_spec(hand)
        self.config = config or TrajectoryConfig()
        self._scale = self.spec.finger_scale if self.config.scale is None else self.config.scale
        if not (np.isfinite(self._scale) and self._scale > 0):
            raise ValueError(f"scale must be positive, got {self._scale}")
        if self.config.smoothing < 0 or self.config.max_iterations < 1:
            raise ValueError("smoothing must be >= 0 and max_iterations >= 1")
        plant = MultibodyPlant(0.0)
        (self._hand,) = make_parser(plant).AddModels(url=self.spec.model)
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName(self.spec.base_link, self._hand))
        plant.Finalize()
        self._plant, self._context = plant, plant.CreateDefaultContext()
        lower, upper = hand_joint_limits(plant, self._hand, self.spec)
        # u -> q: q = S u + s0 (followers through their couplers)
        nu, nq = len(self.spec.actuators), plant.num_positions()
        S, s0 = np.zeros((nq, nu)), np.zeros(nq)
        leader_col = {}
        for i, a in enumerate(self.spec.actuators):
            j = plant.GetJointByName(a.joint, self._hand)
            S[j.position_start(), i] = 1.0
            leader_col[a.joint] = i
        lo, hi = lower.copy(), upper.copy()
        for c in self.spec.couplers:
            if c.leader not in leader_col:
                raise ValueError(f"coupler leader {c.leader!r} is not actuated")
            i = leader_col[c.leader]
            f = plant.GetJointByName(c.follower, self._hand)
            S[f.position_start(), i] = c.ratio
            s0[f.position_start()] = c.offset
            # the follower's limits bound the leader (exact limits for every joint)
            f_lo = (f.position_lower_limits()[0] - c.offset) / c.ratio
            f_hi = (f.position_upper_limits()[0] - c.offset) / c.ratio
            lo[i] = max(lo[i], min(f_lo, f_hi))
            hi[i] = min(hi[i], max(f_lo, f_hi))
        if np.any(lo > hi):
            raise ValueError(f"hand {self.spec.name!r}: coupled joint limits leave no range")
        self._S, self._s0, self._lo, self._hi = S, s0, lo, hi
        self._u = np.clip(np.zeros(nu), lo, hi)  # the neutral (straight) hand
        self._X_HM = self.spec.X_MH.GetDeterministicValue().inverse()
        self._frames, self._weights, self._keypoints, self._tip_rows = [], [], [], {}
        for finger in self.spec.fingers:
            for k in finger.correspondences:
                scale = 1.0 if k.frame == finger.tip_frame else self.config.intermediate_weight
                if k.weight * scale <= 0:
                    continue
                if k.frame == finger.tip_frame:
                    self._tip_rows[finger.name] = len(self._frames)
                self._frames.append(plant.GetFrameByName(k.frame, self._hand))
                self._weights.append(k.weight * scale)
                self._keypoints.append(k.keypoint)
        # each correspondence keypoint's finger base (MCP; thumb CMC), about which it is scaled
        base_of = {k: FINGER_KEYPOINTS[f][0] for f in FINGERS for k in FINGER_KEYPOINTS[f]}
        base_of[0] = 0
        self._bases = np.array([base_of[k] for k in self._keypoints])
        self._keypoints = np.array(self._keypoints)
        # group the frames by body: one kinematics call per body for all its points, and the
        # correspondences reordered body by body so the calls' outputs stack in row order
        groups: dict[int, list[int]] = {}
        for n, frame in enumerate(self._frames):
            groups.setdefault(int(frame.body().index()), []).append(n)
        order = [n for rows in groups.values() for n in rows]
        self._frames = [self._frames[n] for n in order]
        self._keypoints, self._bases = self._keypoints[order], self._bases[order]
        self._weights = [self._weights[n] for n in order]
        self._sqrt_w = np.sqrt(np.repeat(self._weights, 3))
        self._tip_rows = {f: order.index(n) for f, n in self._tip_rows.items()}
        self._groups = [
            (
                self._frames[order.index(rows[0])].body().body_frame(),
                np.column_stack(
                    [
                        self._frames[order.index(r)].GetFixedPoseInBodyFrame().translation()
                        for r in rows
                    ]
                ),
            )
            for rows in groups.values()
        ]

    @property
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """The actuators' effective bounds (own limits ∩ the limits their followers impose)."""
        return self._lo.copy(), self._hi.copy()

    def reset(self, q_actuated: np.ndarray | None = None) -> None:
        """Forgets the previous frame (the next starts from ``q_actuated`` or the neutral,
        straight hand: every joint at zero, or the limit nearest to it)."""
        if q_actuated is None:
            q_actuated = np.zeros(len(self._u))
        self._u = np.clip(np.asarray(q_actuated, float), self._lo, self._hi)

    def targets_H(self, human: HumanHand) -> np.ndarray:
        """The correspondence targets in H for one human frame, shape (n, 3)."""
        k = human.keypoints
        base = k[self._bases]
        points = base + self._scale * (k[self._keypoints] - base)
        X_HF = self._X_HM.multiply(human.X_FM.inverse()).GetAsMatrix34()
        return points @ X_HF[:, :3].T + X_HF[:, 3]

    def _fk(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Correspondence points in H, shape (n, 3), and d(points)/du, shape (3n, nu)."""
        p, ctx = self._plant, self._context
        p.SetPositions(ctx, self._S @ u + self._s0)
        world, kqdot = p.world_frame(), JacobianWrtVariable.kQDot
        points = [p.CalcPointsPositions(ctx, frame, p_BQ, world) for frame, p_BQ in self._groups]
        # each Jacobian is (3k, nq) with rows point by point, x y z
        J = [
            p.CalcJacobianTranslationalVelocity(ctx, kqdot, frame, p_BQ, world, world)
            for frame, p_BQ in self._groups
        ]
        return np.hstack(points).T, np.vstack(J) @ self._S

    def step(self, human: HumanHand) -> FrameResult:
        """Retargets one frame, warm-started from the previous one."""
        start = time.perf_counter()
        cfg, lam, sqrt_w = self.config, self.config.smoothing, self._sqrt_w
        target = self.targets_H(human).reshape(-1)
        u_prev = self._u
        u = u_prev.copy()
        points, J = self._fk(u)
        r = sqrt_w * (points.reshape(-1) - target)
        cost = r @ r  # the objective: weighted residuals + smoothing (zero at u_prev)
        mu, diagonal = cfg.damping, np.diag_indices(len(u))
        iterations = 0
        while iterations < cfg.max_iterations:
            iterations += 1
            Jw = sqrt_w[:, None] * J
            H = Jw.T @ Jw
            H[diagonal] += lam + mu
            du = -np.linalg.solve(H, Jw.T @ r + lam * (u - u_prev))
            largest = np.abs(du).max()
            if largest > cfg.max_step:  # a trust region keeps Gauss-Newton sane
                du *= cfg.max_step / largest
            u_new = np.clip(u + du, self._lo, self._hi)
            step = u_new - u
            if np.abs(step).max() < cfg.step_tolerance:
                # a tiny last step: its first-order prediction is the new position (second-order
                # error < 1e-6 m), no need for another kinematics pass
                points = points + (J @ step).reshape(-1, 3)
                u = u_new
                break
            points_new, J_new = self._fk(u_new)
            r_new = sqrt_w * (points_new.reshape(-1) - target)
            d = u_new - u_prev
            cost_new = r_new @ r_new + lam * (d @ d)
            if cost_new >= cost:  # rejected: damp harder, same linearisation
                mu *= 10.0
                continue
            moved = np.abs(points_new - points).max()
            small_gain = cost - cost_new < cfg.cost_tolerance * cost
            u, points, J, r, cost = u_new, points_new, J_new, r_new, cost_new
            mu = max(mu / 3.0, cfg.damping)
            if moved < cfg.tip_tolerance or small_gain:
                break
        self._u = u
        elapsed = time.perf_counter() - start
        t = target.reshape(-1, 3)
        errors = {f: float(np.linalg.norm(points[i] - t[i])) for f, i in self._tip_rows.items()}
        return FrameResult(
            q_actuated=u.copy(),
            fingertip_error_m=errors,
            solve_time_s=elapsed,
            iterations=iterations,
        )

    def retarget(self, hands: list[HumanHand]) -> list[FrameResult]:
        """Retargets a whole sequence, frame after frame."""
        return [self.step(h) for h in hands]

    def joint_positions(self, q_actuated: np.ndarray) -> np.ndarray:
        """Every hand joint's position (plant order) for the actuator positions."""
        return self._S @ np.asarray(q_actuated, float) + self._s0
