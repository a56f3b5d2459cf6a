"""``ObjectGeometry``: signed-distance queries on one object's collision geometry, in its frame O.

Built from a catalogue name (the object's SDF, parts by name) or from a user's mesh (its convex
hull; Drake computes signed distances to convex shapes). Answers what the grasp stages ask of
an object without a robot: the signed distance of points (negative inside), the nearest surface
point with its outward normal, the first surface hit along a ray, and the object's bounding box,
optionally restricted to the geometries of one named part.
"""

from pathlib import Path

import numpy as np
from pydrake.geometry import SceneGraph
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder

from omnidex_drake.objects.spec import load_object_spec
from omnidex_drake.paths import make_parser


def mesh_sdf(path: str | Path) -> str:
    """An SDF model of a user's mesh (its frame = O) for collision: Drake uses the mesh's
    convex hull for distance queries (a non-convex mesh should be decomposed first)."""
    mesh = Path(path).expanduser().resolve()
    if not mesh.is_file():
        raise FileNotFoundError(f"mesh {str(path)!r} does not exist")
    if mesh.suffix.lower() not in (".obj", ".vtk", ".gltf", ".glb"):
        raise ValueError(f"mesh {str(path)!r}: Drake reads .obj, .vtk, .gltf or .glb meshes")
    return f"""<?xml version="1.0"?>
<sdf version="1.7" xmlns:drake="http://drake.mit.edu">
  <model name="user_mesh"><link name="body">
    <collision name="hull"><geometry><mesh><uri>file://{mesh}</uri><drake:declare_convex/>
    </mesh></geometry></collision>
  </link></model>
</sdf>"""


class ObjectGeometry:
    """Distance queries on one object in its own frame O (module docstring)."""

    def __init__(self, *, object_name: str | None = None, object_mesh: str | Path | None = None):
        if (object_name is None) == (object_mesh is None):
            raise ValueError("give exactly one of object_name or object_mesh")
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
        parser = make_parser(plant)
        self.parts: dict[str, list[str]] = {}
        if object_mesh is not None:
            (instance,) = parser.AddModelsFromString(mesh_sdf(object_mesh), "sdf")
            body = plant.GetBodyByName("body", instance)
            self.name = Path(object_mesh).stem
        else:
            spec = load_object_spec(object_name)
            (instance,) = parser.AddModels(url=spec.model)
            body = plant.GetBodyByName(spec.body, instance)
            self.parts = {p.name: list(p.geometries) for p in spec.parts}
            self.name = spec.name
        # The mass (kg) and centre of mass in O of the model's inertial; None for a bare mesh,
        # whose model has none.
        self.mass_kg: float | None = None if object_mesh is not None else body.default_mass()
        self.p_OScm: np.ndarray | None = (
            None if object_mesh is not None else np.asarray(body.default_com(), float)
        )
        plant.WeldFrames(plant.world_frame(), body.body_frame())
        plant.Finalize()
        self._scene_graph: SceneGraph = scene_graph
        self._diagram = builder.Build()
        self._context = self._diagram.CreateDefaultContext()
        inspector = self._query().inspector()
        self._ids: dict[str, int] = {}
        for g in plant.GetCollisionGeometriesForBody(body):
            # SceneGraph names a geometry "<model>::<name>"; the parts list the bare names
            self._ids[inspector.GetName(g).split("::")[-1]] = g.get_value()
        for part, names in self.parts.items():
            missing = set(names) - set(self._ids)
            if missing:
                raise ValueError(f"{self.name}: part {part!r} names unknown geometries {missing}")

    def _query(self):
        return self._scene_graph.get_query_output_port().Eval(
            self._scene_graph.GetMyContextFromRoot(self._context)
        )

    def _geometry_ids(self, part: str | None) -> set[int]:
        if part is None:
            return set(self._ids.values())
        if part not in self.parts:
            raise ValueError(
                f"{self.name} has no part {part!r}; its parts are {sorted(self.parts)}"
            )
        return {self._ids[n] for n in self.parts[part]}

    def nearest(self, p_O, *, part: str | None = None) -> tuple[float, np.ndarray, np.ndarray]:
        """(signed distance, nearest surface point, outward normal) of the point ``p_O``."""
        p = np.asarray(p_O, float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise ValueError(f"a point must be 3 finite numbers, got {p_O}")
        ids, best = self._geometry_ids(part), None
        for d in self._query().ComputeSignedDistanceToPoint(p, 10.0):
            if d.id_G.get_value() in ids and (best is None or d.distance < best.distance):
                best = d
        if best is None:
            raise ValueError(f"no surface of {self.name} within 10 m of {p}")
        n = np.asarray(best.grad_W, float)
        return float(best.distance), p - best.distance * n, n

    def signed_distances(self, points_O, *, part: str | None = None) -> np.ndarray:
        """Signed distance (m) of each of the points (n, 3)."""
        return np.array([self.nearest(p, part=part)[0] for p in np.asarray(points_O, float)])

    def ray_hit(
        self, origin_O, direction_O, *, part: str | None = None, max_length: float = 2.0
    ) -> np.ndarray | None:
        """The first surface point along the ray (sphere tracing), or None if it misses."""
        o, d = np.asarray(origin_O, float), np.asarray(direction_O, float)
        d = d / np.linalg.norm(d)
        t = 0.0
        while t < max_length:
            dist = self.nearest(o + t * d, part=part)[0]
            if dist < 1e-5:
                return o + t * d
            t += dist
        return None

    def bounding_box(self, *, part: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """An axis-aligned box (lower, upper corners in O) around the object or the part, from
        rays cast at its nearest-surface points from the six sides (accurate to about 1 mm for
        the catalogue's convex pieces)."""
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        for axis in range(3):
            for sign in (-1.0, 1.0):
                p = np.zeros(3)
                p[axis] = sign
                # the extreme point of the surface toward this side
                for _ in range(3):
                    _, s, _ = self.nearest(p, part=part)
                    step = np.zeros(3)
                    step[axis] = sign * 0.5
                    p = s + step
                v = s[axis]
                lo[axis], hi[axis] = min(lo[axis], v), max(hi[axis], v)
        return lo, hi
