"""Rehearsing a planned grasp on the robot's model of the scene before it runs for real.

The planner knows the target object's catalogue model (its meshes, mass and friction: the
same facts the target force is computed from) and its perceived pose X_WO_planned; the arm
plans with that pose. ``rehearse`` plans the episode once (``plan_episode``) and simulates it
(``execute_plan``: the same arm motion, force-aware closing, lift and hold) on a copy of the
episode's scenario whose target object stands at the perceived pose instead of the true one
— the scene as the robot believes it to be. The job (``pipeline.run_job``,
``JobConfig.rehearsals``) executes only a grasp whose rehearsal held the object and otherwise
goes on to its next candidate; where none holds, the first rehearsed grasp runs anyway.
``omnidex grasp --hardware --rehearse`` (``hardware_grasp.run_hardware_grasp``) moves the
robot only after the plan, made from the arm's measured joints, held in its rehearsal.

A force-aware rehearsal that drops the object or lets it slip out of the palm can be repeated
firmer (``rehearse_firmer``): the same plan with the target force's safety factor raised by
each of a few multipliers in turn, F_target still capped by the hand's force ceiling and a
fragile object's limit, until one holds. The grasp then runs at the force that held, found
before the robot moves: the model-based stand-in for the paper's language-model force.

The believed scene has nothing the planner lacks: the object's true pose and the observation's
depth noise stay with the station. The other objects stand where the scenario puts them, as
they do in the planning plant's collision model (``planning.PlanningPlant``). In this
project's simulated evaluation the rehearsal and the "real" execution share the physics engine
and the object model, so a rehearsal predicts the outcome far better there than against
hardware, whose friction, masses and finger forces the model only approximates.
"""

import copy
import dataclasses as dc

import numpy as np
from pydrake.common.schema import Transform
from pydrake.math import RigidTransform

from omnidex_drake.evaluation.grasp_episode import (
    EpisodePlan,
    GraspRunConfig,
    execute_plan,
    plan_episode,
    target_forces,
)
from omnidex_drake.evaluation.outcome import GraspOutcome
from omnidex_drake.perception.transfer import as_rigid_transform
from omnidex_drake.retarget.robot_grasp import RobotGrasp
from omnidex_drake.station import Scenario


@dc.dataclass(kw_only=True)
class Rehearsal:
    """A planned grasp and what its rehearsal did."""

    # The plan on the real scenario: ``execute_plan(plan=...)`` runs it.
    plan: EpisodePlan
    # The rehearsal's outcome; an infeasible plan's failed outcome when there is no motion.
    outcome: GraspOutcome
    # The execution settings the plan's target forces come from: ``execute_plan`` runs the
    # plan with these.
    config: GraspRunConfig
    # How many times the planned target force's safety factor this rehearsal pressed with
    # (1: as planned; rehearse_firmer raises it).
    firmer_by: float = 1.0
    # The summaries of the firmer rehearsals of the same plan that did not take its place.
    firmer_failed: list[str] = dc.field(default_factory=list)

    @property
    def held(self) -> bool:
        return self.outcome.success

    def summary(self) -> str:
        """One line: "held" or why not, with the lift and slip, and how much firmer than
        planned the grip was where a firmer rehearsal raised it."""
        o = self.outcome
        verdict = "held" if o.success else (o.failure or "failed")
        line = f"{verdict} (lift {100 * o.lift_height_m:.1f} cm, slip {1000 * o.slip_m:.0f} mm)"
        if self.firmer_by != 1.0:
            line += (
                f" at {self.firmer_by:g}x the safety factor, F_target up to "
                f"{max(o.target_force_N.values()):.1f} N"
            )
        return line


def firmer_factors_valid(factors) -> bool:
    """Whether each multiplier raises the force: finite and above 1."""
    return all(np.isfinite(f) and f > 1.0 for f in factors)


# The rehearsal failures a firmer grip can mend: the object fell out of the hand or moved in
# it (grasp_episode's failure names). Not a grasp that never touched or one that broke it.
FIRMER_MENDS = ("failed_dropped", "slipped")


def believed_plan(*, plan: EpisodePlan, X_WO_believed: RigidTransform) -> EpisodePlan:
    """``plan`` on the scene as the robot believes it: the target object at
    ``X_WO_believed``, everything else as it is."""
    X = as_rigid_transform(X_WO_believed, name="X_WO_believed")
    s: Scenario = copy.deepcopy(plan.scenario)
    target = [o for o in s.objects if o.instance_name == s.target_instance]
    if len(target) != 1:
        raise ValueError(f"the scenario has no target object {s.target_instance!r}")
    target[0].X_WO = Transform(X)
    s.validate()
    # the rehearsal plans with what it believes to be the truth
    base = dict(plan.base, planned_object_error=[0.0, 0.0])
    return dc.replace(plan, scenario=s, X_WO=X, base=base)


def rehearse_plan(
    *,
    plan: EpisodePlan,
    grasp: RobotGrasp,
    config: GraspRunConfig,
    X_WO_believed: RigidTransform | None = None,
) -> Rehearsal:
    """Simulates ``plan`` (``plan_episode``'s, with the same ``grasp`` and ``config``) on the
    scene with the target object at ``X_WO_believed`` (default: where the plan's scenario
    has it); a plan without motion gives its failed outcome at once."""
    believed = believed_plan(
        plan=plan, X_WO_believed=plan.X_WO if X_WO_believed is None else X_WO_believed
    )
    # the verdict is all a rehearsal gives: no tail after a failure, no pushes after the hold
    quick = dc.replace(config, failure_tail=0.0, disturbance=False)
    outcome = execute_plan(plan=believed, grasp=grasp, config=quick)
    return Rehearsal(plan=plan, outcome=outcome, config=config)


def with_target_forces(*, plan: EpisodePlan, grasp: RobotGrasp, config: GraspRunConfig):
    """``plan`` with the target forces ``config`` gives ``grasp`` (the motion is shared)."""
    forces = target_forces(grasp=grasp, config=config, object_spec=plan.obj_spec)
    return dc.replace(plan, forces=forces, base=dict(plan.base, target_force_N=forces))


def rehearse_firmer(
    *,
    rehearsal: Rehearsal,
    grasp: RobotGrasp,
    factors: list[float],
    X_WO_believed: RigidTransform | None = None,
    slip_margin_m: float = 0.0,
    log=None,
) -> Rehearsal:
    """Repeats a force-aware ``rehearsal`` that dropped the object or let it slip
    (``FIRMER_MENDS``) with the target force's safety factor times each of ``factors`` in
    turn, skipping a multiplier whose capped F_target is no higher than one already tried;
    returns the first firmer rehearsal that held, else ``rehearsal`` itself with the firmer
    ones' summaries in ``firmer_failed``. With ``slip_margin_m`` > 0, a rehearsal that held
    with the object moving at least that far in the palm is repeated too, and a firmer one
    replaces it only where it held with less slip. ``log``, if given, is called with each
    firmer summary."""
    config = rehearsal.config
    if not firmer_factors_valid(factors):
        raise ValueError(f"the firmer rehearsals' factors must each exceed 1, got {factors}")
    slipping = rehearsal.held and 0 < slip_margin_m <= rehearsal.outcome.slip_m
    if (
        rehearsal.plan.motion is None
        or not config.force_feedback
        or not (slipping or (not rehearsal.held and rehearsal.outcome.failure in FIRMER_MENDS))
    ):
        return rehearsal
    tried = [rehearsal.plan.forces]
    failed = []
    for factor in factors:
        firm_force = dc.replace(
            config.target_force, safety_factor=factor * config.target_force.safety_factor
        )
        firm = dc.replace(config, target_force=firm_force)
        plan = with_target_forces(plan=rehearsal.plan, grasp=grasp, config=firm)
        if any(all(plan.forces[f] <= t[f] + 1e-9 for f in t) for t in tried):
            continue  # capped: no firmer than a force already rehearsed
        tried.append(plan.forces)
        r = rehearse_plan(plan=plan, grasp=grasp, config=firm, X_WO_believed=X_WO_believed)
        r.firmer_by = float(factor)
        if log is not None:
            log(r.summary())
        if r.held and (not slipping or r.outcome.slip_m < rehearsal.outcome.slip_m):
            r.firmer_failed = failed
            return r
        failed.append(r.summary())
    return dc.replace(rehearsal, firmer_failed=failed)


def rehearse(
    *,
    scenario: Scenario,
    grasp: RobotGrasp,
    config: GraspRunConfig,
    X_WO_planned: RigidTransform | None = None,
) -> Rehearsal:
    """Plans ``grasp`` on ``scenario`` with the object at ``X_WO_planned`` (default: the true
    pose) and simulates the plan on the believed scene (module docstring)."""
    plan = plan_episode(scenario=scenario, grasp=grasp, config=config, X_WO_planned=X_WO_planned)
    return rehearse_plan(plan=plan, grasp=grasp, config=config, X_WO_believed=X_WO_planned)
