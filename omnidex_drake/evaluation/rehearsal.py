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

The believed scene has nothing the planner lacks: the object's true pose and the observation's
depth noise stay with the station. The other objects stand where the scenario puts them, as
they do in the planning plant's collision model (``planning.PlanningPlant``). In this
project's simulated evaluation the rehearsal and the "real" execution share the physics engine
and the object model, so a rehearsal predicts the outcome far better there than against
hardware, whose friction, masses and finger forces the model only approximates.
"""

import copy
import dataclasses as dc

from pydrake.common.schema import Transform
from pydrake.math import RigidTransform

from omnidex_drake.evaluation.grasp_episode import (
    EpisodePlan,
    GraspRunConfig,
    execute_plan,
    plan_episode,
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

    @property
    def held(self) -> bool:
        return self.outcome.success

    def summary(self) -> str:
        """One line: "held" or why not, with the lift and slip."""
        o = self.outcome
        verdict = "held" if o.success else (o.failure or "failed")
        return f"{verdict} (lift {100 * o.lift_height_m:.1f} cm, slip {1000 * o.slip_m:.0f} mm)"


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
    return Rehearsal(plan=plan, outcome=execute_plan(plan=believed, grasp=grasp, config=quick))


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
