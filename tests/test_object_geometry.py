"""ObjectGeometry: signed distances, nearest points, rays and boxes on catalogue objects and
user meshes, by part."""

import numpy as np
import pytest
import trimesh

from omnidex_drake.objects.geometry import ObjectGeometry

R, H = 0.0329, 0.101  # the soup can (models/objects/can.sdf)


@pytest.fixture(scope="module")
def can():
    return ObjectGeometry(object_name="can")


def test_signed_distance_and_nearest_point(can):
    d, p, n = can.nearest([0.1, 0.0, 0.05])
    assert d == pytest.approx(0.1 - R, abs=1e-6)
    assert p == pytest.approx([R, 0.0, 0.05], abs=1e-6)
    assert n == pytest.approx([1.0, 0.0, 0.0], abs=1e-6)
    assert can.signed_distances([[0.0, 0.0, 0.05]])[0] == pytest.approx(-R, abs=1e-6)


def test_ray_hit_and_bounding_box(can):
    hit = can.ray_hit([-0.3, 0.0, 0.03], [1.0, 0.0, 0.0])
    assert hit == pytest.approx([-R, 0.0, 0.03], abs=2e-5)
    assert can.ray_hit([-0.3, 0.0, 0.3], [1.0, 0.0, 0.0]) is None  # above the can
    lo, hi = can.bounding_box()
    assert lo == pytest.approx([-R, -R, 0.0], abs=1e-3)
    assert hi == pytest.approx([R, R, H], abs=1e-3)


def test_mass_and_centre_of_mass_come_from_the_model(can):
    # models/objects/can.sdf: 0.349 kg, centre of mass at half the can's height
    assert can.mass_kg == pytest.approx(0.349)
    assert can.p_OScm == pytest.approx([0.0, 0.0, 0.0505])


def test_parts_restrict_the_queries():
    mug = ObjectGeometry(object_name="mug")
    lo_body, hi_body = mug.bounding_box(part="body")
    lo_all, hi_all = mug.bounding_box()
    assert hi_all[0] - lo_all[0] > hi_body[0] - lo_body[0] + 0.01  # the handle sticks out
    with pytest.raises(ValueError, match="has no part 'spout'"):
        mug.nearest([0.0, 0.0, 0.2], part="spout")


def test_a_user_mesh(tmp_path):
    path = tmp_path / "box.obj"
    trimesh.creation.box(extents=[0.04, 0.06, 0.1]).export(path)
    box = ObjectGeometry(object_mesh=path)
    assert box.nearest([0.1, 0.0, 0.0])[0] == pytest.approx(0.08, abs=1e-6)
    assert box.parts == {}
    assert box.mass_kg is None and box.p_OScm is None  # a bare mesh has no inertial


def test_bad_input_is_named(can, tmp_path):
    with pytest.raises(ValueError, match="exactly one"):
        ObjectGeometry()
    with pytest.raises(FileNotFoundError, match="does not exist"):
        ObjectGeometry(object_mesh=tmp_path / "missing.obj")
    with pytest.raises(ValueError, match="3 finite numbers"):
        can.nearest([np.nan, 0.0, 0.0])


def test_visual_mesh_matches_the_collision_geometry_and_refuses_unknown_names():
    from omnidex_drake.objects.visual_mesh import object_mesh

    for name in ("can", "mug", "bottle"):
        mesh = object_mesh(name)
        lo, hi = ObjectGeometry(object_name=name).bounding_box()
        assert len(mesh.faces) > 0
        np.testing.assert_allclose(mesh.bounds, [lo, hi], atol=0.004)  # visual ≈ collision
    mesh = object_mesh("can")
    mesh.apply_translation([1.0, 0.0, 0.0])  # a copy: the cached mesh is untouched
    assert object_mesh("can").bounds[0][0] < 0.0
    with pytest.raises(ValueError, match="unknown object"):
        object_mesh("anvil")
