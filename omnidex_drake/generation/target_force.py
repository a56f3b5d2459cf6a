"""The target grip force per finger: the physics default of the force-aware grasp.

Lifting an object of mass m with n fingertip contacts of friction coefficient μ needs the
friction they can carry to exceed the weight: n·μ·F ≥ m·g, so each finger presses with
F = s·m·g / (μ·n), with a safety factor s for the lift's acceleration, off-centre mass and
model error. The object's own friction coefficient is used as μ: Drake combines it with the
finger pads' (μ = 2·μ₁·μ₂ / (μ₁ + μ₂)), which for pads of μ ≥ the object's is at least the
object's value, so the estimate errs on the firm side. F is raised to a floor a finger force
sensor resolves reliably, and capped at a fraction of the object's fragility limit and at the
hand's own force ceiling; the fragility cap is shared among the fingers one contact balances
(``opposed_by``: a thumb across from n − 1 fingers carries, at equilibrium, the sum of their
pushes, so each may press with at most the cap / (n − 1) for the thumb to stay under it);
when the floor and the caps conflict the caps win (the fragile object comes first). The paper
predicts F with a language model; that path lives beside this one.
"""

import dataclasses as dc
import math

# Standard gravity (m/s²), the 1901 CGPM value.
G = 9.80665


@dc.dataclass(kw_only=True)
class TargetForceConfig:
    """Settings of the physics default."""

    # Multiplier on the force that just balances the weight (lift acceleration, off-centre
    # mass, model error, contacts that do not all oppose). 3: once a locked finger holds the
    # command of the moment its force reached the target (no squeeze added during the lock's
    # dwell), 2 let the retargeted Inspire grasp of the can slip out during the lift in
    # simulation, and 3 and 4 both held it (tests/test_grasp_episode.py).
    safety_factor: float = 3.0
    # Smallest target (N): below this a fingertip force reading is mostly noise.
    min_force_N: float = 1.0
    # Fraction of a fragile object's limit the target may reach.
    fragility_margin: float = 0.5

    def validate(self) -> None:
        if not (self.safety_factor >= 1.0 and math.isfinite(self.safety_factor)):
            raise ValueError(f"safety_factor must be >= 1, got {self.safety_factor}")
        if not self.min_force_N > 0:
            raise ValueError(f"min_force_N must be > 0, got {self.min_force_N}")
        if not 0 < self.fragility_margin <= 1:
            raise ValueError(f"fragility_margin must be in (0, 1], got {self.fragility_margin}")


def physics_target_force(
    *,
    mass_kg: float,
    friction: float,
    num_contacts: int,
    fragility_limit_N: float | None = None,
    hand_force_limit_N: float | None = None,
    opposed_by: int = 1,
    config: TargetForceConfig | None = None,
) -> float:
    """The per-finger target force (N) for lifting the object (module docstring)."""
    cfg = config or TargetForceConfig()
    cfg.validate()
    if not (math.isfinite(mass_kg) and mass_kg > 0):
        raise ValueError(f"mass_kg must be a positive number, got {mass_kg}")
    if not (math.isfinite(friction) and friction > 0):
        raise ValueError(f"friction must be a positive number, got {friction}")
    if num_contacts < 1:
        raise ValueError(f"num_contacts must be >= 1, got {num_contacts}")
    if opposed_by < 1:
        raise ValueError(f"opposed_by must be >= 1, got {opposed_by}")
    force = max(cfg.safety_factor * mass_kg * G / (friction * num_contacts), cfg.min_force_N)
    if fragility_limit_N is not None:
        force = min(force, cfg.fragility_margin * fragility_limit_N / opposed_by)
    if hand_force_limit_N is not None:
        force = min(force, hand_force_limit_N)
    return float(force)
