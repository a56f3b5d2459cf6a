"""``object_mesh``: a triangle mesh of a catalogue object's visual geometry in its frame O.

The catalogue objects are SDF models built of primitives (boxes, cylinders, spheres, ellipsoids,
capsules) or mesh files; perception needs them as one ``trimesh.Trimesh`` (registration against
a depth image, rendering a silhouette). The pieces are concatenated, not merged, so the mesh is
open where they overlap, like a mesh of merged convex pieces.
"""

from functools import cache

import trimesh
from pydrake.geometry import Box, Capsule, Convex, Cylinder, Ellipsoid, Mesh, Role, Sphere
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from omnidex_drake.objects.spec import load_object_spec
from omnidex_drake.paths import make_parser


def _shape_mesh(shape) -> trimesh.Trimesh:
    if isinstance(shape, Box):
        return trimesh.creation.box(extents=shape.size())
    if isinstance(shape, Cylinder):
        return trimesh.creation.cylinder(radius=shape.radius(), height=shape.length(), sections=64)
    if isinstance(shape, Sphere):
        return trimesh.creation.icosphere(subdivisions=4, radius=shape.radius())
    if isinstance(shape, Ellipsoid):
        m = trimesh.creation.icosphere(subdivisions=4, radius=1.0)
        m.apply_scale([shape.a(), shape.b(), shape.c()])
        return m
    if isinstance(shape, Capsule):
        return trimesh.creation.capsule(height=shape.length(), radius=shape.radius())
    if isinstance(shape, Mesh | Convex):
        m = trimesh.load(shape.filename(), force="mesh")
        m.apply_scale(shape.scale3())
        return m
    raise TypeError(f"no mesh for a {type(shape).__name__}")


@cache
def _object_mesh(name: str) -> trimesh.Trimesh:
    spec = load_object_spec(name)
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
    (instance,) = make_parser(plant).AddModels(url=spec.model)
    body = plant.GetBodyByName(spec.body, instance)
    plant.Finalize()
    inspector = scene_graph.model_inspector()
    frame = plant.GetBodyFrameIdOrThrow(body.index())
    pieces = []
    for g in inspector.GetGeometries(frame, Role.kPerception):
        m = _shape_mesh(inspector.GetShape(g))
        m.apply_transform(inspector.GetPoseInFrame(g).GetAsMatrix4())
        pieces.append(m)
    if not pieces:
        raise ValueError(f"object {name!r} has no visual geometry")
    return trimesh.util.concatenate(pieces)


def object_mesh(name: str) -> trimesh.Trimesh:
    """The visual geometry of catalogue object ``name`` as one mesh in its frame O (metres; a
    fresh copy the caller may change). Unknown names raise ValueError listing the catalogue."""
    return _object_mesh(name).copy()
