"""How hard a robot grasp's fingertips must press to carry the object's weight.

The fingertip contacts of a grasp (``RobotGrasp.contact_points`` and ``contact_normals``,
object frame O; the fingers counted as touching by ``retarget.grasp_balance``) hold the lifted
object only if contact forces inside their friction cones balance its weight, force and torque
about its centre of mass together. ``holding_force`` finds the smallest largest normal force
that does it: a linear program over each contact's friction cone, linearised as a pyramid of
``cone_edges`` edges (inscribed, so a little conservative), solved with Drake's
``MathematicalProgram``:

    minimise s  over  f_i = Σ_j λ_ij (n_i + μ t_ij),  λ_ij >= 0
    subject to  Σ_i f_i = -m g,   Σ_i (p_i - c) × f_i = 0,   Σ_j λ_ij <= s  for each i,

with n_i the inward normal, t_ij the unit tangents of the pyramid, μ the friction, m the mass,
g gravity in O and c the centre of mass. The contacts are frictional points: a grasp whose
thumb–finger axis passes beside the centre of mass cannot hold the object without torsional
friction (the answer is then infinite), and one with the fingers spread along the object needs
the less force the farther they spread. The palm and the fingers' other links are not
modelled, so a grasp that leans on them may hold with less than this figure says.

Why it matters: with every finger locked at F_target (``generation.target_force``) a grasp
whose ``holding_force`` exceeds F_target lets the object turn or slide in the hand as it is
lifted. A box pinched at one end of its top edge, 3.5 cm beside its centre of mass, swung 29°
in the Inspire's grip and counted as slipped (the cracker-box trials of the 2026-12-22
evaluation).
"""

import dataclasses as dc
import math

import numpy as np
from pydrake.solvers import MathematicalProgram, Solve

from omnidex_drake.retarget.grasp_balance import grasp_balance
from omnidex_drake.retarget.robot_grasp import RobotGrasp

# Gravity in the world frame (m/s²): MultibodyPlant's default, which the station keeps.
GRAVITY_W = np.array([0.0, 0.0, -9.81])


@dc.dataclass(kw_only=True)
class HoldingForce:
    """The least force per fingertip that carries the object (module docstring)."""

    # The smallest largest normal force among the touching fingertips that balances the
    # object's weight (N); infinite where no contact forces within the cones do.
    force_N: float
    # The fingers counted as touching (``retarget.grasp_balance``).
    touching: list[str]
    # The normal force of each touching finger in that least-force solution (N; empty when
    # infinite).
    normal_forces_N: dict[str, float] = dc.field(default_factory=dict)

    @property
    def holds(self) -> bool:
        """Whether any contact forces within the friction cones carry the object."""
        return math.isfinite(self.force_N)


def holding_force(
    *,
    grasp: RobotGrasp,
    mass_kg: float,
    p_OScm: np.ndarray,
    friction: float,
    gravity_O: np.ndarray | None = None,
    touch_distance_m: float = 0.015,
    cone_edges: int = 8,
) -> HoldingForce:
    """The least fingertip force with which ``grasp`` carries the object (module docstring).

    ``mass_kg`` and ``p_OScm`` (the centre of mass in O) describe the object, ``friction`` the
    Coulomb coefficient at the fingertips (the object's own errs on the firm side: Drake
    combines it with the pads' as 2·μ₁·μ₂ / (μ₁ + μ₂), at least the object's value for pads of
    higher friction); ``gravity_O`` is gravity expressed in O (default: -9.81 m/s² along z_O,
    an object standing upright)."""
    if not (math.isfinite(mass_kg) and mass_kg > 0):
        raise ValueError(f"mass_kg must be a positive number, got {mass_kg}")
    if not (math.isfinite(friction) and friction > 0):
        raise ValueError(f"friction must be a positive number, got {friction}")
    if cone_edges < 3:
        raise ValueError(f"cone_edges must be at least 3, got {cone_edges}")
    c = np.asarray(p_OScm, float)
    g = GRAVITY_W if gravity_O is None else np.asarray(gravity_O, float)
    for name, v in (("p_OScm", c), ("gravity_O", g)):
        if v.shape != (3,) or not np.all(np.isfinite(v)):
            raise ValueError(f"{name} must be a finite 3-vector, got {v}")
    touching = grasp_balance(grasp=grasp, touch_distance_m=touch_distance_m).touching
    if not touching:
        return HoldingForce(force_N=math.inf, touching=[])
    for f in touching:
        p = np.asarray(grasp.contact_points.get(f, []), float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise ValueError(f"the contact point of {f} is not a finite 3-vector: {p}")

    # the force and torque (about c) of one unit of each cone edge, contacts stacked
    columns, ranges = [], {}
    for f in touching:
        n = -np.asarray(grasp.contact_normals[f], float)
        n /= np.linalg.norm(n)
        # two unit tangents spanning the contact plane
        a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        t1 = np.cross(n, a)
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(n, t1)
        r = np.asarray(grasp.contact_points[f], float) - c
        ranges[f] = slice(len(columns), len(columns) + cone_edges)
        for q in 2 * np.pi * np.arange(cone_edges) / cone_edges:
            edge = n + friction * (np.cos(q) * t1 + np.sin(q) * t2)  # normal component 1
            columns.append(np.concatenate([edge, np.cross(r, edge)]))
    A = np.array(columns).T  # 6 x (contacts * edges)
    prog = MathematicalProgram()
    s = prog.NewContinuousVariables(1, "s")
    lam = prog.NewContinuousVariables(A.shape[1], "lambda")
    prog.AddBoundingBoxConstraint(0.0, np.inf, lam)
    prog.AddLinearEqualityConstraint(A, np.concatenate([-mass_kg * g, np.zeros(3)]), lam)
    for k in ranges.values():  # each contact's normal force (its weights' sum) <= s
        row = np.zeros((1, A.shape[1] + 1))
        row[0, k], row[0, -1] = 1.0, -1.0
        prog.AddLinearConstraint(row, [-np.inf], [0.0], np.concatenate([lam, s]))
    prog.AddLinearCost([1.0], 0.0, s)
    result = Solve(prog)
    if not result.is_success():
        return HoldingForce(force_N=math.inf, touching=touching)
    weights = result.GetSolution(lam)
    return HoldingForce(
        force_N=float(result.GetSolution(s)[0]),
        touching=touching,
        normal_forces_N={f: float(np.sum(weights[k])) for f, k in ranges.items()},
    )


def recentring_shift(
    *,
    grasp: RobotGrasp,
    touching: list[str],
    p_OScm: np.ndarray,
    gravity_O: np.ndarray,
    max_shift_m: float,
    thumb: str = "thumb",
) -> np.ndarray | None:
    """The sideways shift (O, m) that moves ``grasp``'s thumb–fingers axis over the centre of
    mass, so that gravity has no torque about it.

    The axis runs from the thumb's contact point to the centroid of the other touching
    fingers'; the shift is horizontal (perpendicular to ``gravity_O``) and perpendicular to the
    axis, scaled down to ``max_shift_m`` where it is longer. None where the thumb or every other
    finger is not touching, the axis is vertical, or the shift is under 1 mm."""
    others = [f for f in touching if f != thumb]
    if thumb not in touching or not others:
        return None
    p_t = np.asarray(grasp.contact_points[thumb], float)
    p_f = np.mean([np.asarray(grasp.contact_points[f], float) for f in others], axis=0)
    if np.linalg.norm(p_f - p_t) < 1e-6:
        return None
    a = (p_f - p_t) / np.linalg.norm(p_f - p_t)
    g = np.asarray(gravity_O, float) / np.linalg.norm(gravity_O)
    w = np.cross(g, a)  # horizontal, perpendicular to the axis
    if np.linalg.norm(w) < 1e-3:
        return None
    # gravity's torque about the axis per unit weight, a · ((c - p_t) × g), falls by e · w for
    # contacts moved by e; e along w zeroes it
    tau = float(a @ np.cross(np.asarray(p_OScm, float) - p_t, g))
    e = tau * w / float(w @ w)
    length = float(np.linalg.norm(e))
    if length < 1e-3:
        return None
    return e if length <= max_shift_m else e * (max_shift_m / length)
