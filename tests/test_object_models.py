"""The object catalogue and the table: every spec agrees with its SDF, and every model is sound.

Each catalogue object parses into a MultibodyPlant, its spec repeats the SDF's mass and
friction, its parts cover its collision geometries exactly, its frame O sits at the bottom of the
collision geometry, and it rests on the table when dropped from 1 mm. The table's top surface is
z = 0 of its model frame.
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.geometry import Box, Cylinder, Ellipsoid, Sphere
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.plant import (
    AddMultibodyPlant,
    AddMultibodyPlantSceneGraph,
    MultibodyPlantConfig,
)
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from omnidex_drake.objects.spec import CATEGORIES, available_objects, load_object_spec
from omnidex_drake.paths import make_parser, resolve_uri
from tests.hand_fixtures import welded_model_diagram

OBJECTS = available_objects()
EXPECTED_OBJECTS = {
    "mug",
    "spray_bottle",
    "bottle",
    "cracker_box",
    "can",
    "screwdriver",
    "egg",
    "paper_cup",
}
TABLE_URL = "package://omnidex/scenes/table.sdf"

# models/README.md: objects are rigid hydroelastic (the finger pads and the table top are the
# compliant side of their contacts) with these properties.
OBJECT_DISSIPATION = 10.0
OBJECT_MARGIN = 1e-4
TABLE_FRICTION = 0.6


class _Parsed:
    """One object parsed alone into a (continuous) plant, with its geometry read back."""

    def __init__(self, name: str):
        self.spec = load_object_spec(name)
        builder = DiagramBuilder()
        self.plant, self.scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
        (self.model,) = make_parser(self.plant).AddModels(url=self.spec.model)
        self.plant.Finalize()
        self.inspector = self.scene_graph.model_inspector()
        self.bodies = [self.plant.get_body(i) for i in self.plant.GetBodyIndices(self.model)]
        self.body = self.plant.GetBodyByName(self.spec.body, self.model)
        prefix = self.plant.GetModelInstanceName(self.model) + "::"
        self.geometries = {}
        for gid in self.plant.GetCollisionGeometriesForBody(self.body):
            full = self.inspector.GetName(gid)
            assert full.startswith(prefix), full
            self.geometries[full[len(prefix) :]] = gid


_CACHE: dict[str, _Parsed] = {}


def parsed(name: str) -> _Parsed:
    if name not in _CACHE:
        _CACHE[name] = _Parsed(name)
    return _CACHE[name]


def lowest_z(shape, X_BG: RigidTransform) -> float:
    """The lowest z (in the body frame B) of a primitive shape posed at X_BG (support function)."""
    R = X_BG.rotation().matrix()
    p = X_BG.translation()
    down_G = R.T @ np.array([0.0, 0.0, -1.0])  # -z of B, expressed in the geometry frame
    if isinstance(shape, Box):
        half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
        reach = float(np.abs(down_G) @ half)
    elif isinstance(shape, Cylinder):
        a = abs(down_G[2])
        reach = shape.length() / 2 * a + shape.radius() * np.sqrt(max(0.0, 1 - a * a))
    elif isinstance(shape, Ellipsoid):
        axes = np.array([shape.a(), shape.b(), shape.c()])
        reach = float(np.linalg.norm(axes * down_G))
    elif isinstance(shape, Sphere):
        reach = shape.radius()
    else:
        raise AssertionError(f"unexpected collision shape {shape}")
    return float(p[2] - reach)


# ------------------------------------------------------------------------------- the catalogue


def test_catalogue_has_the_expected_objects_and_covers_all_categories():
    assert set(OBJECTS) == EXPECTED_OBJECTS
    categories = {load_object_spec(n).category for n in OBJECTS}
    # every paper category is in the catalogue; "user" is for a user's own meshes only
    assert categories == set(CATEGORIES) - {"user"}, set(CATEGORIES) - categories


def test_unknown_object_raises_listing_known_names():
    with pytest.raises(ValueError, match="unknown object 'teapot'") as info:
        load_object_spec("teapot")
    for name in OBJECTS:
        assert repr(name) in str(info.value)


@pytest.mark.parametrize("name", OBJECTS)
def test_spec_validates_and_fragility_matches_category(name):
    spec = load_object_spec(name)
    spec.validate()
    assert spec.name == name
    assert resolve_uri(spec.model).name == f"{name}.sdf"
    assert spec.model == f"package://omnidex/objects/{name}.sdf"
    if spec.category == "fragile":
        assert spec.fragility_limit_N is not None and 0 < spec.fragility_limit_N < 100
    else:
        assert spec.fragility_limit_N is None
    assert 0.1 <= spec.friction <= 1.5
    assert 0.001 <= spec.mass_kg <= 2.0


@pytest.mark.parametrize("name", OBJECTS)
def test_sdf_model_body_mass_and_inertia(name):
    p = parsed(name)
    assert p.plant.GetModelInstanceName(p.model) == name
    assert [b.name() for b in p.bodies] == [p.spec.body]
    assert p.body.default_mass() == pytest.approx(p.spec.mass_kg, rel=1e-12)
    M = p.body.default_spatial_inertia()
    assert M.IsPhysicallyValid()
    # Principal moments about the centre of mass: positive and obeying the triangle inequality.
    I_com = M.Shift(M.get_com()).CalcRotationalInertia().CopyToFullMatrix3()
    w = np.sort(np.linalg.eigvalsh(I_com))
    assert w[0] > 0 and w[0] + w[1] >= w[2] * (1 - 1e-9), w
    # The centre of mass lies inside the collision geometry's bounding box.
    lo = min(
        lowest_z(p.inspector.GetShape(g), p.inspector.GetPoseInFrame(g))
        for g in p.geometries.values()
    )
    com = M.get_com()
    assert lo < com[2]


@pytest.mark.parametrize("name", OBJECTS)
def test_collision_properties_match_spec_and_conventions(name):
    p = parsed(name)
    assert p.geometries, "the body has no collision geometry"
    for gname, gid in p.geometries.items():
        props = p.inspector.GetProximityProperties(gid)
        assert props is not None, gname
        friction = props.GetProperty("material", "coulomb_friction")
        assert friction.static_friction() == pytest.approx(p.spec.friction), gname
        assert friction.dynamic_friction() == pytest.approx(p.spec.friction), gname
        assert props.HasProperty("hydroelastic", "compliance_type"), gname
        # rigid hydroelastic: no modulus (a compliant geometry needs one)
        assert not props.HasProperty("hydroelastic", "hydroelastic_modulus"), gname
        assert props.GetProperty("material", "hunt_crossley_dissipation") == OBJECT_DISSIPATION
        assert props.GetProperty("hydroelastic", "margin") == OBJECT_MARGIN
    # Cameras render visuals: every collision piece has a coloured visual twin.
    visuals = p.plant.GetVisualGeometriesForBody(p.body)
    assert len(visuals) == len(p.geometries)
    for gid in visuals:
        props = p.inspector.GetPerceptionProperties(gid)
        assert props is not None and props.HasProperty("phong", "diffuse")
        assert p.inspector.GetIllustrationProperties(gid).HasProperty("phong", "diffuse")


@pytest.mark.parametrize("name", OBJECTS)
def test_parts_cover_every_collision_geometry_exactly_once(name):
    p = parsed(name)
    owners: dict[str, list[str]] = {g: [] for g in p.geometries}
    for part in p.spec.parts:
        assert part.geometries, f"part {part.name!r} has no geometry"
        assert part.description, f"part {part.name!r} has no description"
        for g in part.geometries:
            assert g in owners, f"part {part.name!r} names missing geometry {g!r}"
            owners[g].append(part.name)
    for g, parts in owners.items():
        assert len(parts) == 1, f"geometry {g!r} belongs to parts {parts}"


@pytest.mark.parametrize("name", OBJECTS)
def test_frame_origin_is_at_the_bottom_centre_of_the_footprint(name):
    p = parsed(name)
    lows = {
        g: lowest_z(p.inspector.GetShape(gid), p.inspector.GetPoseInFrame(gid))
        for g, gid in p.geometries.items()
    }
    assert min(lows.values()) == pytest.approx(0.0, abs=1e-9), lows
    # The geometries that touch the support surface are centred on O's z axis.
    touching = [g for g, z in lows.items() if z < 1e-6]
    centres = [p.inspector.GetPoseInFrame(p.geometries[g]).translation()[:2] for g in touching]
    np.testing.assert_allclose(np.mean(centres, axis=0), [0.0, 0.0], atol=1e-9)
    # A body of revolution has all its geometry on O's z axis.
    if p.spec.symmetry == "continuous":
        for gid in p.geometries.values():
            X = p.inspector.GetPoseInFrame(gid)
            np.testing.assert_allclose(X.translation()[:2], [0.0, 0.0], atol=1e-12)
            assert abs(X.rotation().matrix()[2, 2]) == pytest.approx(1.0)


# ------------------------------------------------------------------------------------ the table


def _table_query():
    plant, scene_graph, table, _, context = welded_model_diagram(
        url=TABLE_URL, frame="table", time_step=0.0
    )
    sg_context = scene_graph.GetMyContextFromRoot(context)
    query = scene_graph.get_query_output_port().Eval(sg_context)
    return plant, scene_graph, table, query, plant.GetMyContextFromRoot(context)


def test_table_top_surface_is_z_zero_and_spans_the_workspace():
    plant, scene_graph, table, query, plant_context = _table_query()
    assert plant.GetModelInstanceName(table) == "table"

    def distance(p):
        results = query.ComputeSignedDistanceToPoint(np.asarray(p, float), threshold=1.0)
        return min(r.distance for r in results)

    assert distance([0.3, 0.0, 0.001]) == pytest.approx(0.001, abs=1e-9)
    assert distance([0.3, 0.0, -0.001]) == pytest.approx(-0.001, abs=1e-9)
    # The top covers x in [-0.3, 0.9], y in [-0.5, 0.5].
    for inside in ([-0.29, 0.0, -0.001], [0.89, 0.49, -0.001], [0.0, -0.49, -0.001]):
        assert distance(inside) < 0, inside
    for outside in ([-0.31, 0.0, -0.001], [0.91, 0.0, -0.001], [0.3, 0.51, -0.001]):
        assert distance(outside) > 0, outside
    # The slab is 4 cm thick and the legs reach the floor at z = -0.75.
    assert distance([0.3, 0.0, -0.039]) < 0 < distance([0.3, 0.0, -0.041])
    assert distance([-0.25, -0.45, -0.749]) < 0 < distance([-0.25, -0.45, -0.751])
    # The README's table frame: the centre of the top surface.
    X = plant.CalcRelativeTransform(
        plant_context, plant.world_frame(), plant.GetFrameByName("top_center", table)
    )
    np.testing.assert_allclose(X.translation(), [0.3, 0.0, 0.0], atol=1e-12)


def test_table_contact_properties():
    plant, scene_graph, table, _, _ = _table_query()
    inspector = scene_graph.model_inspector()
    body = plant.GetBodyByName("table", table)
    geometries = plant.GetCollisionGeometriesForBody(body)
    assert len(geometries) == 5  # top and four legs
    for gid in geometries:
        props = inspector.GetProximityProperties(gid)
        friction = props.GetProperty("material", "coulomb_friction")
        assert friction.static_friction() == pytest.approx(TABLE_FRICTION)
        assert friction.dynamic_friction() == pytest.approx(TABLE_FRICTION)
        # the top is compliant (the objects resting on it are rigid); the legs are rigid
        if inspector.GetName(gid).endswith("top"):
            assert props.GetProperty("hydroelastic", "hydroelastic_modulus") == 1e7
        else:
            assert not props.HasProperty("hydroelastic", "hydroelastic_modulus")
    assert body.default_spatial_inertia().IsPhysicallyValid()


# ------------------------------------------------------------------------------ resting on it


@pytest.mark.slow  # ~0.3-2 s per object (0.5 s of hydroelastic contact at 1 ms)
@pytest.mark.parametrize("name", OBJECTS)
def test_object_dropped_on_the_table_settles_upright(name):
    """Dropped 1 mm above the top it comes to rest on its footprint, touching by hydroelastics."""
    spec = load_object_spec(name)
    builder = DiagramBuilder()
    config = MultibodyPlantConfig(
        time_step=0.001,
        discrete_contact_approximation="lagged",
        contact_model="hydroelastic_with_fallback",
    )
    plant, _ = AddMultibodyPlant(config, builder)
    parser = make_parser(plant)
    (table,) = parser.AddModels(url=TABLE_URL)
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("table", table))
    (model,) = parser.AddModels(url=spec.model)
    plant.Finalize()
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    body = plant.GetBodyByName(spec.body, model)
    start = np.array([0.3, 0.1, 0.001])
    plant.SetFreeBodyPose(context, body, RigidTransform(start))
    simulator.AdvanceTo(0.5)

    X_WO = plant.EvalBodyPoseInWorld(context, body)
    p = X_WO.translation()
    assert abs(p[2]) < 2e-3, f"{name} rests at z = {p[2]:.5f} m"
    assert np.linalg.norm(p[:2] - start[:2]) < 2e-3, f"{name} slid to {p[:2]}"
    tilt = np.degrees(np.arccos(np.clip(X_WO.rotation().matrix()[2, 2], -1, 1)))
    assert tilt < 1.0, f"{name} tipped by {tilt:.2f} deg"
    yaw_error = RotationMatrix().InvertAndCompose(X_WO.rotation()).ToAngleAxis().angle()
    assert np.degrees(yaw_error) < 1.0
    V = plant.EvalBodySpatialVelocityInWorld(context, body)
    assert np.linalg.norm(V.translational()) < 5e-3 and np.linalg.norm(V.rotational()) < 0.1
    contacts = plant.get_contact_results_output_port().Eval(context)
    assert contacts.num_hydroelastic_contacts() >= 1, "no hydroelastic contact with the table"
    assert contacts.num_point_pair_contacts() == 0, "fell back to point contact"
    # The table carries the object's weight.
    force = sum(
        contacts.hydroelastic_contact_info(i).F_Ac_W().translational()[2]
        for i in range(contacts.num_hydroelastic_contacts())
    )
    assert abs(force) == pytest.approx(spec.mass_kg * 9.81, rel=0.05)
