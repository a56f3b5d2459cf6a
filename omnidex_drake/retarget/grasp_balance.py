"""Whether a robot grasp's fingertip forces cancel when every finger presses equally hard.

The force-aware closing locks every finger at the same F_target (``generation.target_force``).
On the object the contacts then push with F along each inward surface normal, so their sum
is F · Σ n_i. A grasp whose normals do not cancel pushes the object sideways: while it rests
on the table, friction there carries the push; once lifted, the object slides in the hand
until the contacts balance, often out of it. Two figures say how far a grasp is from balance:

- ``net_normal``: |Σ n_i| over the touching fingertips, in units of one finger's force
  (0: balanced; n: every finger pushes the same way);
- ``thumb_opposition``: the cosine between the thumb's inward normal and the other touching
  fingers' summed inward normals (−1: straight against them, as in a pinch across the
  object; 0: at a right angle; None without a thumb or other touching fingers).

The normals are ``RobotGrasp.contact_normals`` (object frame O), a finger counting as touching
where its fingertip frame lies within ``touch_distance_m`` of the surface at the grasp pose. The
palm is not modelled: a palm that takes the fingers' push balances a grasp these figures call
unbalanced.
"""

import dataclasses as dc

import numpy as np

from omnidex_drake.retarget.robot_grasp import RobotGrasp


@dc.dataclass(kw_only=True)
class GraspBalance:
    """How far equal fingertip forces are from cancelling (module docstring)."""

    # |Σ n_i| over the touching fingertips (units of one finger's force).
    net_normal: float
    # Σ n_i, the direction the grip pushes the object (O, units of one finger's force).
    net_normal_O: list[float]
    # cos(thumb's inward normal, the other touching fingers' summed inward normals).
    thumb_opposition: float | None
    # The fingers counted as touching.
    touching: list[str]


def grasp_balance(
    *, grasp: RobotGrasp, thumb: str = "thumb", touch_distance_m: float = 0.015
) -> GraspBalance:
    """The balance of ``grasp``'s fingertip contacts (module docstring)."""
    if not touch_distance_m > 0:
        raise ValueError(f"touch_distance_m must be positive, got {touch_distance_m}")
    grasp_diagnostics = grasp.diagnostics.get("grasp") if grasp.diagnostics else None
    if grasp_diagnostics is None:
        raise ValueError(f"the {grasp.hand} grasp of the {grasp.object} has no grasp diagnostics")
    gaps = grasp_diagnostics.fingertip_surface_distance_mm
    inward = {}
    for f, n in grasp.contact_normals.items():
        n = np.asarray(n, float)
        if n.shape != (3,) or not np.all(np.isfinite(n)) or np.linalg.norm(n) < 1e-9:
            raise ValueError(f"the contact normal of {f} is not a finite nonzero 3-vector: {n}")
        if f in gaps and gaps[f] / 1000.0 <= touch_distance_m:
            inward[f] = -n / np.linalg.norm(n)
    net = np.sum(list(inward.values()), axis=0) if inward else np.zeros(3)
    others = [v for f, v in inward.items() if f != thumb]
    opposition = None
    if thumb in inward and others:
        resultant = np.sum(others, axis=0)
        if np.linalg.norm(resultant) > 1e-9:
            opposition = float(inward[thumb] @ resultant / np.linalg.norm(resultant))
    return GraspBalance(
        net_normal=float(np.linalg.norm(net)),
        net_normal_O=net.tolist(),
        thumb_opposition=opposition,
        touching=list(inward),
    )
