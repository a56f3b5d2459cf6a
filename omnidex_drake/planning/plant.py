"""``PlanningPlant``: a MultibodyPlant + SceneGraph diagram of a scenario for arm planning.

It holds the same models as the station (``scenario_directives`` through
``add_scenario_models``, which also filters collisions within the robot: arm, wrist adapter,
hand) at the same default poses (``set_scenario_defaults``, which puts the
``place_at_grasp_center`` objects under the grasp centre). For planning, collisions among the
environment (table and objects, which stay where they are) are filtered too, so every signed
distance left is robot ↔ environment. A second context also filters robot ↔ target object,
for poses where the hand legitimately comes close to what it grasps.

Frames: ``W`` world, ``H`` the hand base (the hand spec's ``base_link`` body frame in the hand
model instance). Arm joint vectors are in arm spec order; hand joint vectors in the hand
instance's position order (``hand_joint_names``) unless joint names are given.
"""

from collections.abc import Sequence
from itertools import pairwise

import numpy as np
from pydrake.geometry import CollisionFilterDeclaration, GeometrySet, SceneGraph
from pydrake.math import RigidTransform
from pydrake.multibody.plant import AddMultibodyPlant, MultibodyPlant
from pydrake.systems.framework import Context, Diagram, DiagramBuilder

from omnidex_drake.arms import ArmSpec, load_arm_spec
from omnidex_drake.hands import HandSpec, load_hand_spec
from omnidex_drake.station.scenario import Scenario
from omnidex_drake.station.sim_station import add_scenario_models, set_scenario_defaults

# Range (rad) random seeds draw continuous (unlimited) joints from.
_CONTINUOUS_RANGE = np.pi
# Largest coupler violation (rad) of a given hand vector that is corrected rather than refused
# (retargeting solves its couplers to SNOPT's ~1e-6 feasibility tolerance).
_COUPLER_TOLERANCE = 1e-3


class PlanningPlant:
    """The scenario's plant for IK and motion planning (see the module docstring)."""

    def __init__(self, *, scenario: Scenario):
        scenario.validate()
        self.scenario = scenario
        self.arm_spec: ArmSpec = load_arm_spec(scenario.arm.model)
        self.hand_spec: HandSpec = load_hand_spec(scenario.hand.model)
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlant(scenario.plant_config, builder)
        add_scenario_models(plant=plant, scene_graph=scene_graph, scenario=scenario)
        self.arm = plant.GetModelInstanceByName(scenario.arm.name)
        self.hand = plant.GetModelInstanceByName(scenario.hand.name)
        robot = [self.arm, plant.GetModelInstanceByName("adapter"), self.hand]
        environment = [plant.GetModelInstanceByName(o.instance_name) for o in scenario.objects]
        if scenario.table.enabled:
            environment.append(plant.GetModelInstanceByName("table"))
        self.environment_instances = list(environment)
        robot_geometries = self._geometries(plant, robot)
        environment_geometries = self._geometries(plant, environment)
        scene_graph.collision_filter_manager().Apply(
            CollisionFilterDeclaration().ExcludeWithin(environment_geometries)
        )
        plant.Finalize()
        set_scenario_defaults(plant=plant, scenario=scenario)
        self.diagram: Diagram = builder.Build()
        self.plant: MultibodyPlant = plant
        self.scene_graph: SceneGraph = scene_graph

        self.hand_frame = plant.GetBodyByName(self.hand_spec.base_link, self.hand).body_frame()
        self.arm_joints = [plant.GetJointByName(n, self.arm) for n in self.arm_spec.joints]
        self.arm_position_indices = np.array([j.position_start() for j in self.arm_joints])
        self.arm_lower = np.array([j.position_lower_limits()[0] for j in self.arm_joints])
        self.arm_upper = np.array([j.position_upper_limits()[0] for j in self.arm_joints])
        self.arm_continuous = ~(np.isfinite(self.arm_lower) & np.isfinite(self.arm_upper))
        hand_joints = [
            plant.get_joint(j)
            for j in plant.GetJointIndices(self.hand)
            if plant.get_joint(j).num_positions() == 1
        ]
        self.hand_joint_names: list[str] = [j.name() for j in hand_joints]
        self.hand_position_indices = np.array([j.position_start() for j in hand_joints])

        self._contexts: dict[bool, Context] = {False: self.diagram.CreateDefaultContext()}
        self._contexts[True] = self.diagram.CreateDefaultContext()
        self.target_object = scenario.target_instance
        if self.target_object:
            target = self._geometries(plant, [plant.GetModelInstanceByName(self.target_object)])
            scene_graph.collision_filter_manager(
                scene_graph.GetMyMutableContextFromRoot(self._contexts[True])
            ).Apply(CollisionFilterDeclaration().ExcludeBetween(robot_geometries, target))
        self.default_q: np.ndarray = plant.GetPositions(
            plant.GetMyContextFromRoot(self._contexts[False])
        )
        self.p_W_shoulder, self.reach = self._reach()
        self._hand_clearance = None

    def _reach(self) -> tuple[np.ndarray, float]:
        """The first arm joint's origin in W and an upper bound of the distance from it to the
        hand base origin: the sum of the (configuration-independent) distances between
        successive joint origins, and from the last one to H's origin."""
        context = self.plant.GetMyContextFromRoot(self._contexts[False])
        points = [
            j.frame_on_child().CalcPoseInWorld(context).translation() for j in self.arm_joints
        ]
        points.append(self.hand_frame.CalcPoseInWorld(context).translation())
        return points[0], float(sum(np.linalg.norm(b - a) for a, b in pairwise(points)))

    @staticmethod
    def _geometries(plant: MultibodyPlant, instances: list) -> GeometrySet:
        bodies = [plant.get_body(b) for m in instances for b in plant.GetBodyIndices(m)]
        return plant.CollectRegisteredGeometries(bodies)

    # ---- vectors ---------------------------------------------------------------------------
    @property
    def arm_joint_names(self) -> list[str]:
        return list(self.arm_spec.joints)

    @property
    def default_arm_q(self) -> np.ndarray:
        """The scenario's initial arm configuration (rad, arm spec order)."""
        return self.default_q[self.arm_position_indices].copy()

    @property
    def default_hand_q(self) -> np.ndarray:
        """The scenario's initial hand joint vector (rad, ``hand_joint_names`` order)."""
        return self.default_q[self.hand_position_indices].copy()

    @property
    def velocity_limits(self) -> np.ndarray:
        """The arm spec's planning velocity limits (rad/s, arm spec order)."""
        return np.asarray(self.arm_spec.planning_velocity_limits, float)

    @property
    def acceleration_limits(self) -> np.ndarray:
        """The arm spec's planning acceleration limits (rad/s², arm spec order)."""
        return np.asarray(self.arm_spec.planning_acceleration_limits, float)

    def check_arm_q(self, q_arm, *, name: str = "q_arm") -> np.ndarray:
        """Returns ``q_arm`` as a float vector; raises ValueError for a wrong size or NaN."""
        q = np.asarray(q_arm, float).reshape(-1)
        if q.size != len(self.arm_joints):
            raise ValueError(f"{name}: expected {len(self.arm_joints)} arm joints, got {q.size}")
        if not np.all(np.isfinite(q)):
            raise ValueError(f"{name}: contains NaN or infinity: {q.tolist()}")
        return q

    def hand_q(self, q_hand, *, joint_names: Sequence[str] | None = None) -> np.ndarray:
        """The hand joint vector in ``hand_joint_names`` order from ``q_hand`` (in
        ``joint_names`` order if given, e.g. a RobotGrasp's ``joint_names``).

        Raises:
            ValueError: for a wrong size, unknown joint names, or NaN.
        """
        q = np.asarray(q_hand, float).reshape(-1)
        if joint_names is not None:
            names = list(joint_names)
            if sorted(names) != sorted(self.hand_joint_names) or len(names) != q.size:
                raise ValueError(
                    f"q_hand: joint names {names} (with {q.size} values) do not match the hand's "
                    f"joints {self.hand_joint_names}"
                )
            q = q[[names.index(n) for n in self.hand_joint_names]]
        if q.size != len(self.hand_joint_names):
            raise ValueError(
                f"q_hand: expected {len(self.hand_joint_names)} hand joints "
                f"{self.hand_joint_names}, got {q.size}"
            )
        if not np.all(np.isfinite(q)):
            raise ValueError(f"q_hand: contains NaN or infinity: {q.tolist()}")
        return self._on_couplers(q)

    def _on_couplers(self, q: np.ndarray) -> np.ndarray:
        """Puts each coupler follower exactly on q_follower = ratio · q_leader + offset (IK
        holds the hand fixed and imposes the couplers too, so they must agree exactly)."""
        q = q.copy()
        index = {n: i for i, n in enumerate(self.hand_joint_names)}
        for c in self.hand_spec.couplers:
            expected = c.ratio * q[index[c.leader]] + c.offset
            if abs(q[index[c.follower]] - expected) > _COUPLER_TOLERANCE:
                raise ValueError(
                    f"q_hand: {c.follower} = {q[index[c.follower]]:.4f} rad breaks its coupler "
                    f"({c.ratio} · {c.leader} + {c.offset} = {expected:.4f} rad)"
                )
            q[index[c.follower]] = expected
        return q

    def full_q(self, *, q_arm: np.ndarray, q_hand: np.ndarray | None = None) -> np.ndarray:
        """The plant's position vector: the arm at ``q_arm``, the hand at ``q_hand`` (default:
        the scenario's), the objects at their scenario poses."""
        q = self.default_q.copy()
        q[self.arm_position_indices] = q_arm
        if q_hand is not None:
            q[self.hand_position_indices] = q_hand
        return q

    # ---- kinematics and distances ----------------------------------------------------------
    def context(self, *, exclude_target: bool = False) -> Context:
        """The plant's context inside the diagram context whose collision filters also exclude
        robot ↔ target object when ``exclude_target`` (IK programs write into it)."""
        return self.plant.GetMyMutableContextFromRoot(self._contexts[exclude_target])

    def hand_pose(self, *, q_arm: np.ndarray, q_hand: np.ndarray | None = None) -> RigidTransform:
        """X_WH: the hand base in the world at the given arm (and hand) configuration."""
        context = self.context()
        self.plant.SetPositions(context, self.full_q(q_arm=q_arm, q_hand=q_hand))
        return self.hand_frame.CalcPoseInWorld(context)

    def min_distance(
        self,
        *,
        q_arm: np.ndarray,
        q_hand: np.ndarray | None = None,
        exclude_target: bool = False,
        max_distance: float = 0.1,
    ) -> float:
        """Smallest signed distance (m) robot ↔ environment at the configuration; ``inf`` when
        no pair is closer than ``max_distance``."""
        return self.closest_pair(
            q_arm=q_arm, q_hand=q_hand, exclude_target=exclude_target, max_distance=max_distance
        )[0]

    def closest_pair(
        self,
        *,
        q_arm: np.ndarray,
        q_hand: np.ndarray | None = None,
        exclude_target: bool = False,
        max_distance: float = 0.1,
    ) -> tuple[float, str, str]:
        """The closest robot ↔ environment geometry pair: (signed distance in m, the two
        geometry names); (inf, "", "") when no pair is closer than ``max_distance``."""
        context = self.context(exclude_target=exclude_target)
        self.plant.SetPositions(context, self.full_q(q_arm=q_arm, q_hand=q_hand))
        query = self.plant.get_geometry_query_input_port().Eval(context)
        pairs = query.ComputeSignedDistancePairwiseClosestPoints(max_distance)
        if not pairs:
            return float("inf"), "", ""
        closest = min(pairs, key=lambda p: p.distance)
        inspector = query.inspector()
        return (
            float(closest.distance),
            inspector.GetName(closest.id_A),
            inspector.GetName(closest.id_B),
        )

    def hand_clearance(
        self, *, X_WH: RigidTransform, q_hand: np.ndarray, exclude_target: bool = False
    ):
        """The closest pair between the bodies outboard of the arm's last joint (placed with
        the hand base at ``X_WH``, the hand joints at ``q_hand``) and the environment, with no
        arm configuration involved: a ``hand_clearance.Clearance``."""
        if self._hand_clearance is None:
            from omnidex_drake.planning.hand_clearance import HandClearance

            self._hand_clearance = HandClearance(self)
        return self._hand_clearance.closest(X_WH=X_WH, q_hand=q_hand, exclude_target=exclude_target)

    def random_arm_q(self, rng: np.random.Generator) -> np.ndarray:
        """A uniform random arm configuration within the joint limits (continuous joints in
        [-pi, pi])."""
        lower = np.where(self.arm_continuous, -_CONTINUOUS_RANGE, self.arm_lower)
        upper = np.where(self.arm_continuous, _CONTINUOUS_RANGE, self.arm_upper)
        return rng.uniform(lower, upper)

    def wrap_toward(self, q_arm: np.ndarray, q_reference: np.ndarray) -> np.ndarray:
        """``q_arm`` with each continuous joint moved by whole turns to lie within pi of
        ``q_reference`` (the same pose, the shortest motion)."""
        turns = np.round((q_arm - q_reference) / (2 * np.pi))
        return np.where(self.arm_continuous, q_arm - 2 * np.pi * turns, q_arm)
