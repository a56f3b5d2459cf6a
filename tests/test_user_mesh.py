"""A user's own mesh becomes an object every stage can load: convex pieces, SDF, spec, placed
on the table; bad meshes are refused with the reason."""

import numpy as np
import pytest
import trimesh

from omnidex_drake.objects import load_object_spec
from omnidex_drake.objects.geometry import ObjectGeometry
from omnidex_drake.objects.user_mesh import make_user_object
from omnidex_drake.station import Scenario, make_station, station_plant
from omnidex_drake.station.scenario import ObjectConfig


@pytest.fixture(scope="module")
def mug_like(tmp_path_factory):
    """A hollow cylinder (not convex) off the origin, in metres."""
    d = tmp_path_factory.mktemp("mesh")
    m = trimesh.creation.annulus(r_min=0.03, r_max=0.04, height=0.1)
    m.apply_translation([0.2, -0.1, 0.3])
    m.export(d / "cup.obj")
    return make_user_object(mesh=d / "cup.obj", mass_kg=0.2, out_dir=d / "out")


def test_the_mesh_is_recentred_explicitly_and_decomposed(mug_like):
    assert mug_like.p_OM == pytest.approx([-0.2, 0.1, -0.25], abs=1e-6)
    assert mug_like.num_pieces > 1  # a hollow cylinder is not one convex piece
    spec = load_object_spec(str(mug_like.spec_path))
    assert spec.name == "cup" and spec.category == "user" and spec.mass_kg == 0.2
    geometry = ObjectGeometry(object_name=str(mug_like.spec_path))
    lo, hi = geometry.bounding_box()
    assert lo == pytest.approx([-0.04, -0.04, 0.0], abs=3e-3)
    assert hi == pytest.approx([0.04, 0.04, 0.1], abs=3e-3)
    # the hole stays open: the axis is outside the object
    assert geometry.nearest([0.0, 0.0, 0.05])[0] > 0.01


def test_the_station_rests_it_on_the_table(mug_like):
    s = Scenario(objects=[ObjectConfig(model=str(mug_like.spec_path), place_at_grasp_center=True)])
    s.cameras = {}
    station = make_station(s)
    plant = station_plant(station)
    body = plant.GetBodyByName("body", plant.GetModelInstanceByName("cup"))
    assert body.default_mass() == pytest.approx(0.2)
    X_WO = plant.EvalBodyPoseInWorld(plant.CreateDefaultContext(), body)
    assert X_WO.translation()[2] == pytest.approx(0.0, abs=1e-9)


def test_bad_meshes_are_refused(tmp_path):
    with pytest.raises(FileNotFoundError, match="does not exist"):
        make_user_object(mesh=tmp_path / "nope.obj", mass_kg=0.1, out_dir=tmp_path)
    big = trimesh.creation.box(extents=[40.0, 60.0, 100.0])  # millimetres, not metres
    big.export(tmp_path / "mm.obj")
    with pytest.raises(ValueError, match="scale the mesh to metres"):
        make_user_object(mesh=tmp_path / "mm.obj", mass_kg=0.1, out_dir=tmp_path)
    trimesh.creation.box(extents=[0.04, 0.06, 0.1]).export(tmp_path / "box.obj")
    with pytest.raises(ValueError, match="mass_kg must be a positive"):
        make_user_object(mesh=tmp_path / "box.obj", mass_kg=np.nan, out_dir=tmp_path)
    (tmp_path / "junk.obj").write_text("this is not a mesh\n")
    with pytest.raises(ValueError, match="junk.obj"):
        make_user_object(mesh=tmp_path / "junk.obj", mass_kg=0.1, out_dir=tmp_path)
