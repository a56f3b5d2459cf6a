"""``offline_robot_grasp``: a robot grasp of a catalogue object from the offline human-grasp
source, end to end without any model: the proposer's human grasp (``grasp_proposer``, sized to
the robot hand's fingers), retargeted (``retarget.GraspRetargeter``, the table kept clear) and
given its pre-grasp and squeeze poses (``retarget.grasp_poses``).

The approach is a direction in the object frame O, from the hand into the object; the target
point the palm heads for is the centre of the object's (or a part's) bounding box, raised to
``height_fraction`` of its height. Failures say which stage failed (``OfflineGraspError``).
"""

import dataclasses as dc

from omnidex_drake.generation.grasp_proposer import (
    HumanGraspProposal,
    HumanGraspProposer,
    ProposerConfig,
)
from omnidex_drake.objects.geometry import ObjectGeometry
from omnidex_drake.retarget import GraspRetargeter, RobotGrasp, grasp_poses


class OfflineGraspError(ValueError):
    """No robot grasp: the message names the stage (proposal, retargeting) and why."""


@dc.dataclass(kw_only=True)
class OfflineGrasp:
    """A robot grasp and the human grasp it came from."""

    grasp: RobotGrasp
    proposal: HumanGraspProposal


def offline_robot_grasp(
    *,
    hand: str,
    object_name: str,
    approach_O=(0.0, 0.7, -0.7),
    up_O=(0.0, 0.0, 1.0),
    height_fraction: float = 0.7,
    part: str | None = None,
    squeeze_offset: float = 0.01,
) -> OfflineGrasp:
    """The module docstring's pipeline for ``hand`` on ``object_name``. The default approach
    comes from above the object's side at 45°, thumb up, the palm heading for 70 % of its
    height: a reach the Gen3 makes from its home configuration for the catalogue's short
    objects (a horizontal side grasp of the 12 cm can puts the wrist too low for it)."""
    if not 0.0 <= height_fraction <= 1.0:
        raise ValueError(f"height_fraction must be in [0, 1], got {height_fraction}")
    geometry = ObjectGeometry(object_name=object_name)
    lo, hi = geometry.bounding_box(part=part)
    target = 0.5 * (lo + hi)
    target[2] = lo[2] + height_fraction * (hi[2] - lo[2])
    retargeter = GraspRetargeter(hand=hand, object_name=object_name, table=True)
    proposer = HumanGraspProposer(
        geometry=geometry, config=ProposerConfig(hand_scale=retargeter.spec.finger_scale)
    )
    try:
        proposal = proposer.propose(approach_O=approach_O, up_O=up_O, target_O=target, part=part)
    except ValueError as e:
        raise OfflineGraspError(f"proposal: {e}") from e
    result = retargeter.retarget(proposal.hand)
    if not result.success:
        raise OfflineGraspError(
            f"retargeting: {result.status} (min distance {1000 * result.min_distance_m:.1f} mm)"
        )
    grasp = grasp_poses(retargeter, result, object_name=object_name, squeeze_offset=squeeze_offset)
    return OfflineGrasp(grasp=grasp, proposal=proposal)
