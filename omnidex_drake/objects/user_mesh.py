"""A user's own mesh as a graspable object: convex pieces for contact, an SDF and an object spec.

``make_user_object`` reads a mesh (any format trimesh reads), re-centres it by an explicit,
reported translation so that its frame O sits at the centre of its footprint with +z up and
its lowest point at z = 0 (it then rests on a table at the table's height, as catalogue
objects do), decomposes it into convex pieces with CoACD (Wei et al., SIGGRAPH 2022; each piece
a rigid-hydroelastic ``drake:declare_convex`` collision geometry), takes the inertia of a
uniform solid of the given mass, and writes ``<name>.sdf``, the pieces and ``<name>.yaml``, an
``ObjectSpec`` that every stage loads by its path (``load_object_spec("…/name.yaml")``). The
whole object is one part, "whole"; a watertight mesh is needed for its inertia, otherwise its
convex hull's is used (and the spec says so).
"""

import dataclasses as dc
import math
from pathlib import Path

import numpy as np
import trimesh
from pydrake.common.yaml import yaml_dump_typed

from omnidex_drake.objects.spec import ObjectPart, ObjectSpec


@dc.dataclass(kw_only=True)
class UserObject:
    """What ``make_user_object`` wrote."""

    spec_path: Path
    sdf_path: Path
    # The translation (m) added to the mesh's vertices to express them in O.
    p_OM: list[float]
    num_pieces: int
    watertight: bool


def _load(mesh: Path) -> trimesh.Trimesh:
    try:
        m = trimesh.load(mesh, force="mesh")
    except Exception as e:  # noqa: BLE001 - trimesh raises many kinds; rethrown with the path
        raise ValueError(f"mesh {str(mesh)!r} cannot be read: {e}") from e
    if not isinstance(m, trimesh.Trimesh) or len(m.faces) == 0:
        raise ValueError(f"mesh {str(mesh)!r} has no triangles")
    if not np.all(np.isfinite(m.vertices)):
        raise ValueError(f"mesh {str(mesh)!r} has NaN or infinite vertices")
    extent = float(np.max(m.extents))
    if not 0.005 <= extent <= 1.0:
        raise ValueError(
            f"mesh {str(mesh)!r} is {extent:.3g} units across; a graspable object in metres is "
            "0.005-1 m (scale the mesh to metres first)"
        )
    return m


def make_user_object(
    *,
    mesh: str | Path,
    mass_kg: float,
    out_dir: str | Path,
    friction: float = 0.5,
    name: str | None = None,
    threshold: float = 0.05,
) -> UserObject:
    """Writes the object's SDF, convex pieces and spec into ``out_dir`` (module docstring).

    ``threshold`` is CoACD's concavity threshold (smaller: more, finer pieces).
    """
    mesh = Path(mesh).expanduser().resolve()
    if not mesh.is_file():
        raise FileNotFoundError(f"mesh {str(mesh)!r} does not exist")
    if not (math.isfinite(mass_kg) and mass_kg > 0):
        raise ValueError(f"mass_kg must be a positive number, got {mass_kg}")
    if not (math.isfinite(friction) and friction > 0):
        raise ValueError(f"friction must be a positive number, got {friction}")
    name = name or mesh.stem
    if not name.isidentifier():
        raise ValueError(f"object name {name!r} must be an identifier (letters, digits, _)")
    m = _load(mesh)
    lo, hi = m.bounds
    p_OM = np.array([-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2]])
    m.apply_translation(p_OM)  # the explicit re-centring, reported as p_OM
    out = Path(out_dir).expanduser().resolve()
    out.mkdir(parents=True, exist_ok=True)

    import coacd  # a compiled dependency, imported only when a mesh is decomposed

    coacd.set_log_level("error")
    pieces = coacd.run_coacd(coacd.Mesh(m.vertices, m.faces), threshold=threshold)
    piece_files = []
    for i, (v, f) in enumerate(pieces):
        path = out / f"{name}_piece_{i}.obj"
        trimesh.Trimesh(v, f).export(path)
        piece_files.append(path)
    visual = out / f"{name}_visual.obj"
    m.export(visual)

    solid = m if m.is_watertight else m.convex_hull
    com = solid.center_mass
    inertia = solid.moment_inertia * (mass_kg / solid.mass)  # about the centre of mass
    collisions = "\n".join(
        f"""      <collision name="piece_{i}">
        <geometry><mesh><uri>file://{p}</uri><drake:declare_convex/></mesh></geometry>
        <drake:proximity_properties>
          <drake:rigid_hydroelastic/>
          <drake:hydroelastic_margin>1e-4</drake:hydroelastic_margin>
          <drake:mu_dynamic>{friction}</drake:mu_dynamic>
          <drake:mu_static>{friction}</drake:mu_static>
        </drake:proximity_properties>
      </collision>"""
        for i, p in enumerate(piece_files)
    )
    sdf = out / f"{name}.sdf"
    sdf.write_text(
        f"""<?xml version="1.0"?>
<!-- {name}: written by omnidex_drake/objects/user_mesh.py from {mesh}.
  Frame O = the mesh's frame translated by p_OM = {p_OM.round(6).tolist()} m (footprint
  centre at the origin, lowest point at z = 0). {len(piece_files)} CoACD convex pieces
  (threshold {threshold}); inertia of a uniform solid of {mass_kg} kg
  ({"the mesh" if m.is_watertight else "its convex hull: the mesh is not watertight"}). -->
<sdf version="1.7" xmlns:drake="http://drake.mit.edu">
  <model name="{name}">
    <link name="body">
      <inertial>
        <pose>{com[0]:.6g} {com[1]:.6g} {com[2]:.6g} 0 0 0</pose>
        <mass>{mass_kg}</mass>
        <inertia>
          <ixx>{inertia[0, 0]:.6g}</ixx><ixy>{inertia[0, 1]:.6g}</ixy>
          <ixz>{inertia[0, 2]:.6g}</ixz><iyy>{inertia[1, 1]:.6g}</iyy>
          <iyz>{inertia[1, 2]:.6g}</iyz><izz>{inertia[2, 2]:.6g}</izz>
        </inertia>
      </inertial>
      <visual name="visual">
        <geometry><mesh><uri>file://{visual}</uri></mesh></geometry>
      </visual>
{collisions}
    </link>
  </model>
</sdf>
"""
    )
    spec = ObjectSpec(
        name=name,
        category="user",
        description=(
            f"A user's mesh ({mesh.name}), {mass_kg} kg, friction {friction} assumed; "
            f"{len(piece_files)} convex pieces; re-centred by p_OM = {p_OM.round(6).tolist()} m."
        ),
        model=f"file://{sdf}",
        body="body",
        mass_kg=float(mass_kg),
        friction=float(friction),
        fragility_limit_N=None,
        symmetry="none",
        parts=[
            ObjectPart(
                name="whole",
                geometries=[f"piece_{i}" for i in range(len(piece_files))],
                description="the whole object",
            )
        ],
    )
    spec.validate()
    spec_path = out / f"{name}.yaml"
    spec_path.write_text(yaml_dump_typed(spec))
    return UserObject(
        spec_path=spec_path,
        sdf_path=sdf,
        p_OM=p_OM.tolist(),
        num_pieces=len(piece_files),
        watertight=bool(m.is_watertight),
    )
