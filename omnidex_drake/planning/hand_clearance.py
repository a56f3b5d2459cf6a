"""``HandClearance``: how close the hand comes to the environment at a pose, without the arm.

The bodies outboard of the arm's last joint (its end-effector link, the wrist adapter and the
hand) sit rigidly at X_WH once the hand joints are fixed, whatever the arm's joints are. So
their signed distance to the environment at a desired hand pose is known before any IK: if it
is under the IK's ``min_distance`` by more than the IK's pose tolerances can move them, no arm
configuration reaches that pose. ``plan_grasp_motion`` asks this for its pre-grasp, advance
and lift poses before any IK, and ``solve_arm_ik`` after its first seed fails, instead of
trying every other seed (about 0.3 s each where collisions block the pose; 13 seeds for each
of 12 symmetric alternatives on a cluttered table).

A standalone ``SceneGraph`` holds copies of the planning plant's collision shapes: the
environment's (table and objects) anchored at their scenario poses, the hand side's on one
frame per body, posed per query from X_WH and the hand's forward kinematics. Frames: ``W``
world, ``H`` the hand base, ``B`` a hand-side body.
"""

import dataclasses as dc

import numpy as np
from pydrake.geometry import (
    Box,
    Capsule,
    CollisionFilterDeclaration,
    Convex,
    Cylinder,
    Ellipsoid,
    FramePoseVector,
    GeometryFrame,
    GeometryInstance,
    GeometrySet,
    Mesh,
    ProximityProperties,
    SceneGraph,
    Shape,
    Sphere,
)
from pydrake.math import RigidTransform


@dc.dataclass(kw_only=True)
class Clearance:
    """The closest hand-side ↔ environment pair at a hand pose."""

    # Signed distance (m; negative: overlapping; inf: nothing within the query's range).
    distance: float
    # The hand-side geometry's name and the environment geometry's name.
    hand_geometry: str
    other_geometry: str
    # Radius (m) about H's origin of a sphere holding every hand-side geometry at that hand
    # configuration: a rotation of the pose by θ moves no hand-side point more than θ · radius.
    radius: float


def _bounding_radius(shape: Shape) -> float:
    """Radius (m) of a sphere about the shape's frame origin that contains the shape."""
    if isinstance(shape, Box):
        return 0.5 * float(np.linalg.norm([shape.width(), shape.depth(), shape.height()]))
    if isinstance(shape, Sphere):
        return shape.radius()
    if isinstance(shape, Cylinder):
        return float(np.hypot(shape.radius(), 0.5 * shape.length()))
    if isinstance(shape, Capsule):
        return shape.radius() + 0.5 * shape.length()
    if isinstance(shape, Ellipsoid):
        return max(shape.a(), shape.b(), shape.c())
    if isinstance(shape, Mesh | Convex):
        vertices = shape.GetConvexHull().vertices()
        return float(max(np.linalg.norm(v) for v in vertices))
    raise ValueError(f"HandClearance: no bounding radius for a {type(shape).__name__} shape")


class HandClearance:
    """Signed distance hand side ↔ environment at a hand pose (module docstring)."""

    def __init__(self, planning) -> None:
        """``planning``: the scenario's ``PlanningPlant`` (its shapes, its default poses)."""
        plant = planning.plant
        # the environment stays at its scenario pose in every planning context
        query = plant.get_geometry_query_input_port().Eval(planning.context())
        inspector = query.inspector()
        last_joint = planning.arm_joints[-1]
        outboard = plant.GetBodiesKinematicallyAffectedBy([last_joint.index()])
        self._planning = planning
        self._scene_graph = scene_graph = SceneGraph()
        self._source = scene_graph.RegisterSource("hand_clearance")
        # (Body, FrameId, [(X_BG, bounding radius of G)]) per hand-side body with geometry
        self._frames: list[tuple[object, object, list]] = []
        hand_side, names = [], {}
        for index in outboard:
            body = plant.get_body(index)
            geometries = plant.GetCollisionGeometriesForBody(body)
            if not geometries:
                continue
            frame = scene_graph.RegisterFrame(
                self._source, GeometryFrame(f"{body.name()}@{int(index)}")
            )
            shapes = []
            self._frames.append((body, frame, shapes))
            for g in geometries:
                instance = GeometryInstance(
                    inspector.GetPoseInFrame(g), inspector.GetShape(g), inspector.GetName(g)
                )
                instance.set_proximity_properties(ProximityProperties())
                new = scene_graph.RegisterGeometry(self._source, frame, instance)
                hand_side.append(new)
                names[new] = inspector.GetName(g)
                shapes.append(
                    (inspector.GetPoseInFrame(g), _bounding_radius(inspector.GetShape(g)))
                )
        self._target: set = set()
        target_bodies = set()
        if planning.target_object:
            instance = plant.GetModelInstanceByName(planning.target_object)
            target_bodies = {int(b) for b in plant.GetBodyIndices(instance)}
        mine = {g for b, _, _ in self._frames for g in plant.GetCollisionGeometriesForBody(b)}
        for g in inspector.GetAllGeometryIds():
            if g in mine or inspector.GetProximityProperties(g) is None:
                continue
            body = plant.GetBodyFromFrameId(inspector.GetFrameId(g))
            if body is None or body.model_instance() not in planning.environment_instances:
                continue  # the arm's own links are not part of the environment
            instance = GeometryInstance(
                query.GetPoseInWorld(g), inspector.GetShape(g), inspector.GetName(g)
            )
            instance.set_proximity_properties(ProximityProperties())
            new = scene_graph.RegisterAnchoredGeometry(self._source, instance)
            names[new] = inspector.GetName(g)
            if int(body.index()) in target_bodies:
                self._target.add(new)
        scene_graph.collision_filter_manager().Apply(
            CollisionFilterDeclaration().ExcludeWithin(GeometrySet(hand_side))
        )
        self._names = names
        self._hand_ids = set(hand_side)
        self._context = scene_graph.CreateDefaultContext()

    def closest(
        self,
        *,
        X_WH: RigidTransform,
        q_hand: np.ndarray,
        exclude_target: bool = False,
        max_distance: float = 0.1,
    ) -> Clearance:
        """The closest hand-side ↔ environment pair with the hand base at ``X_WH`` and the
        hand joints at ``q_hand`` (``PlanningPlant.hand_joint_names`` order); a distance of
        inf when none is within ``max_distance``. ``exclude_target`` leaves the target object
        out, as ``PlanningPlant.context(exclude_target=True)`` does."""
        planning = self._planning
        context = planning.context()
        planning.plant.SetPositions(
            context, planning.full_q(q_arm=planning.default_arm_q, q_hand=q_hand)
        )
        X_HW = planning.hand_frame.CalcPoseInWorld(context).inverse()
        poses = FramePoseVector()
        radius = 0.0
        for body, frame, shapes in self._frames:
            X_HB = X_HW.multiply(planning.plant.EvalBodyPoseInWorld(context, body))
            poses.set_value(frame, X_WH.multiply(X_HB))
            for X_BG, r in shapes:
                p_HG = X_HB.multiply(X_BG.translation())
                radius = max(radius, float(np.linalg.norm(p_HG)) + r)
        self._scene_graph.get_source_pose_port(self._source).FixValue(self._context, poses)
        query = self._scene_graph.get_query_output_port().Eval(self._context)
        best = Clearance(distance=float("inf"), hand_geometry="", other_geometry="", radius=radius)
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(max_distance):
            if exclude_target and (pair.id_A in self._target or pair.id_B in self._target):
                continue
            if pair.distance < best.distance:
                a, b = self._names[pair.id_A], self._names[pair.id_B]
                if pair.id_A not in self._hand_ids:
                    a, b = b, a
                best = Clearance(
                    distance=float(pair.distance), hand_geometry=a, other_geometry=b, radius=radius
                )
        return best
