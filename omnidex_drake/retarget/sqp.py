"""The trust-region SQP of ``GraspRetargeter`` (``retargeter.py`` explains the problem).

At each iterate the plant's C++ kinematics give the weighted fingertip residuals and their
Jacobians, SceneGraph gives every hand–object/table geometry pair within its bound +
``influence_distance`` with its witness points, and each pair becomes one linearised distance
constraint. The quadratic program (the exact Gauss-Newton Hessian of the fingertip cost, the
joint limits and the trust region as bounds, elastic rows for the constraints violated now) is
a Drake ``MathematicalProgram`` solved by Clarabel. Steps are accepted on an L1 merit function;
its penalty grows tenfold whenever a step would leave a violation in place (a steering rule: the
fit never trades a penetration for fingertip cost), a second-order correction pulls a step
back onto curved surfaces, and a held wrist that may back off starts backed off all the way
when its start violates a bound. Residuals and distances are in mm inside the SQP.

``SqpMixin`` holds the methods; ``GraspRetargeter`` provides the plant, its context and the
geometry maps they read.
"""

import dataclasses as dc
import math

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.tree import JacobianWrtVariable
from pydrake.solvers import ClarabelSolver, MathematicalProgram

# The SQP's unknowns in scaled units, so that one trust region fits them all: a unit step of
# a finger joint is 1 rad (about 5 cm at a fingertip); of the wrist 1/3 rad of rotation or
# 5 cm of translation, which move the fingertips about as far.
_ROTATION_UNIT = 1.0 / 3.0
_TRANSLATION_UNIT = 0.05
_MM = 1000.0  # the SQP's residuals and distances are in mm (well-scaled QPs)
# The trust region may grow to this multiple of RetargetConfig.trust_region.
_LARGEST_REGION = 3.0
# A held wrist that may back off pays for it, in mm² of fingertip cost per mm: it backs off
# only while that buys the fingertips more (and as the distance bounds need).
_BACKOFF_PRICE = 50.0
# The SQP raises the L1 penalty tenfold at a time, up to this multiple of
# RetargetConfig.penalty, while its steps leave a constraint violation in place.
_PENALTY_GROWTH = 1000.0


@dc.dataclass(kw_only=True)
class _Problem:
    """One solve's fixed data, as the SQP uses it."""

    groups: list  # (body frame, 3×k points in it) of the target frames, body by body
    targets: np.ndarray  # (n, 3) in group order
    sqrt_w: np.ndarray  # (3n,)
    bound: float  # signed-distance bound (m) ...
    link_bounds: dict[int, float]  # ... and the links (body index) with another bound
    B: np.ndarray  # wrist twist [w; v] in O per scaled wrist unknown, 6×k
    T: np.ndarray  # generalised velocities per unknown, nv×(k + actuators)
    lower: np.ndarray  # bounds of the unknowns (scaled wrist coordinates, then actuators)
    upper: np.ndarray
    linear: np.ndarray  # a linear cost on the unknowns (mm² per unit): the back-off's price


def _exp_so3(w: np.ndarray) -> np.ndarray:
    """The rotation matrix of the rotation vector ``w`` (Rodrigues)."""
    theta = float(np.linalg.norm(w))
    K = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    if theta < 1e-12:
        return np.eye(3) + K
    return np.eye(3) + np.sin(theta) / theta * K + (1 - np.cos(theta)) / theta**2 * (K @ K)


class SqpMixin:
    """The SQP methods of ``GraspRetargeter`` (module docstring)."""

    def _problem(self, targets, fix_wrist, bound, links, axis, backoff) -> _Problem:
        p = self._plant
        groups: dict[int, list] = {}
        for frame_name, (point, weight) in targets.items():
            frame = p.GetFrameByName(frame_name, self._hand)
            entry = groups.setdefault(int(frame.body().index()), [frame.body().body_frame()])
            entry.append((frame.GetFixedPoseInBodyFrame().translation(), point, weight))
        order = [item for g in groups.values() for item in g[1:]]
        if not fix_wrist:
            B = np.diag([_ROTATION_UNIT] * 3 + [_TRANSLATION_UNIT] * 3)
            w_lo, w_hi = np.full(6, -np.inf), np.full(6, np.inf)
        elif backoff > 0:
            B = np.concatenate([np.zeros(3), _TRANSLATION_UNIT * axis])[:, None]
            w_lo, w_hi = np.zeros(1), np.array([backoff / _TRANSLATION_UNIT])
            price = _BACKOFF_PRICE * _TRANSLATION_UNIT * _MM
        else:
            B, w_lo, w_hi = np.zeros((6, 0)), np.zeros(0), np.zeros(0)
        if not (fix_wrist and backoff > 0):
            price = 0.0
        T = np.zeros((p.num_velocities(), B.shape[1] + len(self._u_lower)))
        T[self._v_base : self._v_base + 6, : B.shape[1]] = B
        T[:, B.shape[1] :] = self._S_v
        return _Problem(
            groups=[(g[0], np.column_stack([item[0] for item in g[1:]])) for g in groups.values()],
            targets=np.array([item[1] for item in order], float).reshape(-1, 3),
            sqrt_w=np.repeat(np.sqrt([item[2] for item in order]), 3),
            bound=bound,
            link_bounds=links,
            B=B,
            T=T,
            lower=np.concatenate([w_lo, self._u_lower]),
            upper=np.concatenate([w_hi, self._u_upper]),
            linear=np.concatenate([np.full(B.shape[1], price), np.zeros(len(self._u_lower))]),
        )

    def _evaluate(self, prob: _Problem, X: RigidTransform, x: np.ndarray):
        """At the wrist pose X and unknowns x: the weighted fingertip residuals and their
        Jacobian (mm), and for every hand-environment pair within its bound + influence
        distance its distance minus its bound and the gradient of its distance (mm)."""
        p, ctx = self._plant, self._plant_context
        world, kv = p.world_frame(), JacobianWrtVariable.kV
        k = prob.B.shape[1]
        p.SetPositions(ctx, self._positions(X, x[k:]))
        points = [p.CalcPointsPositions(ctx, f, P, world) for f, P in prob.groups]
        points = np.hstack(points) if points else np.zeros((3, 0))
        r = prob.sqrt_w * (points.T - prob.targets).reshape(-1) * _MM
        rows = [np.zeros((0, p.num_velocities()))] + [
            p.CalcJacobianTranslationalVelocity(ctx, kv, f, P, world, world) for f, P in prob.groups
        ]
        n_tip = len(r)
        excess, by_body = [], {}
        if self._has_environment:
            reach = self.config.influence_distance
            info = self._hand_geometry_info
            table = self._table_bound(prob.bound)
            for pair in self._query().ComputeSignedDistancePairwiseClosestPoints(
                max([table, *prob.link_bounds.values()]) + reach
            ):
                a, b = info.get(pair.id_A.get_value()), info.get(pair.id_B.get_value())
                if (a is None) == (b is None):
                    continue
                body, frame, R_BG, p_BG = a or b
                # a link's own bound holds against the object; against the table, the default
                if (pair.id_B if a else pair.id_A).get_value() in self._object_geometries:
                    e = pair.distance - prob.link_bounds.get(body, prob.bound)
                else:
                    e = pair.distance - table
                if e > reach:
                    continue
                # the hand's witness point in its geometry frame, and the direction in which
                # moving it increases the distance
                p_GC, n = (pair.p_ACa, pair.nhat_BA_W) if a else (pair.p_BCb, -pair.nhat_BA_W)
                if not math.isfinite(n[0]):  # no defined normal (e.g. touching edges)
                    n = np.zeros(3)
                entry = by_body.get(body)
                if entry is None:
                    entry = by_body[body] = (frame, [], [], [])
                entry[1].append(R_BG @ p_GC + p_BG)
                entry[2].append(n)
                entry[3].append(len(excess))
                excess.append(e)
        order = []
        for frame, points_B, normals, index in by_body.values():
            Jc = p.CalcJacobianTranslationalVelocity(
                ctx, kv, frame, np.column_stack(points_B), world, world
            ).reshape(len(index), 3, -1)
            rows.append(np.einsum("ki,kij->kj", np.array(normals), Jc))
            order += index
        J_all = np.vstack(rows) @ prob.T  # per generalised velocity → per unknown
        J = (prob.sqrt_w * _MM)[:, None] * J_all[:n_tip]
        G = np.empty((len(excess), J.shape[1]))
        G[order] = J_all[n_tip:] * _MM
        return r, J, np.array(excess) * _MM, G

    def _sqp(self, targets, X0, u0, fix_wrist, bound, links, axis, backoff):
        """The trust-region SQP (module docstring) from (X0, u0); returns (plant positions,
        status, iterations)."""
        cfg = self.config
        prob = self._problem(targets, fix_wrist, bound, links, axis, backoff)
        k = prob.B.shape[1]
        margin, rho = cfg.margin * _MM, cfg.penalty * _MM  # mm; mm² of cost per mm
        rho_max = _PENALTY_GROWTH * rho
        largest = _LARGEST_REGION * cfg.trust_region

        def merit(r, e, x):
            return 0.5 * r @ r + prob.linear @ x + rho * np.sum(np.maximum(0.0, -e))

        def moved(X, x, x_new):
            if k == 0:
                return X
            tw = prob.B @ (x_new[:k] - x[:k])
            R = RotationMatrix(_exp_so3(tw[:3]) @ X.rotation().matrix())
            return RigidTransform(R, X.translation() + tw[3:])

        X, x = X0, np.concatenate([np.zeros(k), np.clip(u0, self._u_lower, self._u_upper)])
        r, J, e, G = self._evaluate(prob, X, x)
        if fix_wrist and k and np.any(e < -1e-3):
            # a held wrist that may back off and starts in violation starts backed off all
            # the way: from there the cost pulls it in while the constraints hold, which a
            # local method does far better than climbing out of a deep violation
            x_far = np.concatenate([prob.upper[:k], x[k:]])
            X_far = moved(X, x, x_far)
            far = self._evaluate(prob, X_far, x_far)
            if np.sum(np.maximum(0, -far[2])) < np.sum(np.maximum(0, -e)):
                X, x, (r, J, e, G) = X_far, x_far, far
        phi, delta, cap = merit(r, e, x), cfg.trust_region, largest
        best = (phi, X, x) if np.all(e >= -1e-3) else None  # the best iterate clear of all
        status, iteration = "iteration limit", 0
        while iteration < cfg.max_iterations:
            iteration += 1
            dz = self._qp_step(
                J, r, prob.linear, G, e - margin, prob.lower - x, prob.upper - x, delta, rho
            )
            if dz is None:  # the QP solver failed: try a smaller region
                delta *= 0.25
                if delta < 1e-6:
                    status = "QP failed"
                    break
                continue
            violation = np.sum(np.maximum(0.0, -e))
            if (
                violation > 1e-3
                and rho < rho_max
                and np.sum(np.maximum(0.0, -(e + G @ dz))) > 0.9 * violation
            ):
                # the step trades the violation for the cost: weigh the violation more (a
                # steering rule for the L1 penalty) and solve the step again
                rho = min(10.0 * rho, rho_max)
                phi = merit(r, e, x)
                continue
            pred = phi - (
                0.5 * np.sum((r + J @ dz) ** 2)
                + prob.linear @ (x + dz)
                + rho * np.sum(np.maximum(0, -(e + G @ dz)))
            )
            # a step's predicted change of the RMS fingertip distance is pred / √(2φn)
            negligible = cfg.tip_tolerance * _MM * np.sqrt(2 * max(phi, 1e-12) * len(r))
            if pred < negligible and np.all(e >= -1e-3):  # clear, and nothing left to gain
                status = "converged"
                break
            x_new = np.clip(x + dz, prob.lower, prob.upper)
            X_new = moved(X, x, x_new)
            trial = self._evaluate(prob, X_new, x_new)
            phi_new = merit(trial[0], trial[2], x_new)
            if phi_new > phi and np.sum(np.maximum(0, -trial[2])) > np.sum(np.maximum(0, -e)):
                # a second-order correction: back onto the violated constraints' linearisation
                # at the trial point (the surfaces curve away under a tangential step)
                bad = trial[2] < margin
                G_bad = trial[3][bad]
                if len(G_bad):
                    w = np.linalg.lstsq(G_bad @ G_bad.T, margin - trial[2][bad], rcond=None)[0]
                    x_soc = np.clip(x_new + G_bad.T @ w, prob.lower, prob.upper)
                    X_soc = moved(X, x, x_soc)
                    soc = self._evaluate(prob, X_soc, x_soc)
                    phi_soc = merit(soc[0], soc[2], x_soc)
                    if phi_soc < phi_new:
                        x_new, X_new, trial, phi_new = x_soc, X_soc, soc, phi_soc
            ratio = (phi - phi_new) / pred if pred > 0 else -1.0
            if ratio > 1e-3:  # accepted
                step = np.abs(x_new - x).max()
                X, x, (r, J, e, G), phi = X_new, x_new, trial, phi_new
                if np.all(e >= -1e-3) and (best is None or phi < best[0]):
                    best = (phi, X, x)
                if ratio > 0.75 and step > 0.9 * delta:
                    delta = min(2 * delta, cap)  # no further than below the last failure
                cap = min(1.5 * cap, largest)
                if pred < cfg.tip_tolerance * _MM * np.sqrt(2 * max(phi, 1e-12) * len(r)):
                    if np.all(e >= -1e-3):
                        status = "converged"  # the step just taken gained next to nothing
                        break
                    if rho >= rho_max:
                        status = "stalled in violation"
                        break
                    rho = min(10.0 * rho, rho_max)  # stalled in violation: weigh it more
                    phi = merit(r, e, x)
            else:
                cap = 0.7 * min(delta, np.abs(dz).max())
                delta = 0.4 * min(delta, np.abs(dz).max())
                if delta < 1e-5:
                    status = "converged (no further progress)"
                    break
        if np.any(e < -1e-3) and best is not None:
            _, X, x = best
            status += ", best clear iterate"
        return self._positions(X, x[k:]), status, iteration

    @staticmethod
    def _qp_step(J, r, linear, G, c, lower, upper, delta, rho) -> np.ndarray | None:
        """min ½|r + J z|² + linear·z s.t. c + G z ≥ 0 (elastic for rows violated now),
        lower ≤ z ≤ upper, |z|∞ ≤ delta; None when the QP solver fails."""
        n = J.shape[1]
        prog = MathematicalProgram()
        z = prog.NewContinuousVariables(n, "z")
        prog.AddQuadraticCost(J.T @ J + 1e-9 * np.eye(n), J.T @ r + linear, z, is_convex=True)
        prog.AddBoundingBoxConstraint(np.maximum(lower, -delta), np.minimum(upper, delta), z)
        ok, bad = c >= 0, c < 0
        if np.any(ok):
            prog.AddLinearConstraint(G[ok], -c[ok], np.full(int(ok.sum()), np.inf), z)
        if np.any(bad):
            m = int(bad.sum())
            s = prog.NewContinuousVariables(m, "s")
            prog.AddLinearCost(rho * np.ones(m), 0.0, s)
            prog.AddBoundingBoxConstraint(0.0, np.inf, s)
            prog.AddLinearConstraint(
                np.hstack([G[bad], np.eye(m)]), -c[bad], np.full(m, np.inf), np.concatenate([z, s])
            )
        result = ClarabelSolver().Solve(prog)
        return result.GetSolution(z) if result.is_success() else None
