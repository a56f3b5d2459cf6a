"""Object pose and metric scale from one rendered D455-like depth view (omnidex_drake.perception).

The views come from tests/perception_fixtures.py: each catalogue object on a table, rendered by
Drake's VTK renderer with the D455 depth intrinsics, with D455-like depth noise. Acceptance: pose
error <= 5 mm and <= 5 degrees (modulo the object's symmetry) for every object; scale within 3 %
from a mesh scaled by 0.5-2x; clear errors for bad input.
"""

import json
import math
import warnings

import cv2
import numpy as np
import pytest
import trimesh
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.math import RigidTransform, RollPitchYaw

from omnidex_drake.objects import available_objects
from omnidex_drake.objects.visual_mesh import object_mesh
from omnidex_drake.perception import (
    CameraIntrinsics,
    PoseEstimationConfig,
    approximate_mesh_from_depth,
    depth_to_points,
    estimate_object_pose,
    from_camera_config,
    load_depth_png,
    load_intrinsics,
    pose_error,
)
from omnidex_drake.station.scenario import d455_camera_config
from tests.perception_fixtures import ObjectViewRenderer

# The acceptance thresholds.
MAX_TRANSLATION_M = 0.005
MAX_ROTATION_DEG = 5.0
MAX_SCALE_ERROR = 0.03


@pytest.fixture(scope="module")
def renderer() -> ObjectViewRenderer:
    return ObjectViewRenderer()


@pytest.fixture(scope="module")
def views(renderer):
    """One view per catalogue object at D455 noise (seed 0)."""
    return {name: renderer.render(name) for name in available_objects()}


@pytest.fixture(scope="module")
def estimates(views):
    """The full pipeline's estimate per object (computed once, on first use)."""
    cache = {}

    def estimate(name):
        if name not in cache:
            view = views[name]
            cache[name] = estimate_object_pose(
                depth=view.depth,
                intrinsics=view.intrinsics,
                mesh=object_mesh(name),
                symmetry=view.symmetry,
            )
        return cache[name]

    return estimate


def _assert_pose(estimate, view):
    t, r = pose_error(estimate.X_CO, view.X_CO, symmetry=view.symmetry)
    assert t <= MAX_TRANSLATION_M and r <= MAX_ROTATION_DEG, (
        f"{view.name}: pose error {1000 * t:.2f} mm, {r:.2f} deg (limits 5 mm, 5 deg)"
    )


# ----------------------------------------------------------------------------------------------
# Camera intrinsics and depth images

D455 = dict(fx=384.9, fy=384.9, ppx=320.2, ppy=242.3, width=640, height=480)


def test_load_intrinsics_json_and_official_yaml(tmp_path):
    (tmp_path / "camera.json").write_text(json.dumps(D455 | {"depth_scale": 0.0001}))
    k = load_intrinsics(tmp_path / "camera.json")
    assert (k.fx, k.ppy, k.width, k.depth_scale) == (384.9, 242.3, 640, 0.0001)
    # the official OmniDexGrasp camera.yaml: the intrinsics plus the prompt fields
    official = "\n".join(f"{key}: {value}" for key, value in D455.items())
    official += "\nobj_description: a red mug\ngrasp_intention: pick it up by the handle\n"
    (tmp_path / "camera.yaml").write_text(official)
    k = load_intrinsics(tmp_path / "camera.yaml")
    assert k == CameraIntrinsics(**D455)  # depth_scale defaults to 0.001 (millimetres)
    # pydrake's typed YAML reads the same dataclass
    assert yaml_load_typed(schema=CameraIntrinsics, data=yaml_dump_typed(k)) == k


@pytest.mark.parametrize(
    "text, message",
    [
        ("fx: 1\nfy: 1\nppx: 1\nppy: 1\nwidth: 640\n", "missing ['height']"),
        ("fx: 1\nfy: 1\ncx: 1\nppx: 1\nppy: 1\nwidth: 64\nheight: 48\n", "unknown keys ['cx']"),
        ("fx: -1\nfy: 1\nppx: 1\nppy: 1\nwidth: 64\nheight: 48\n", "fx must be a positive"),
        ("fx: 1\nfy: 1\nppx: 1\nppy: 1\nwidth: 64.5\nheight: 48\n", "width must be a positive"),
        ("fx: [1, 2\n", "cannot be read"),
        ("- 1\n- 2\n", "must hold a mapping"),
    ],
)
def test_load_intrinsics_errors(tmp_path, text, message):
    path = tmp_path / "camera.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        load_intrinsics(path)
    with pytest.raises(FileNotFoundError):
        load_intrinsics(tmp_path / "nope.yaml")


def test_from_camera_config_back_projects_the_vtk_render_exactly(views):
    """The clean depth of the table (z_W = 0) back-projected with from_camera_config's
    intrinsics lies on the table; without the half-pixel correction it does not."""
    view = views["can"]
    table = np.isfinite(view.depth_clean) & ~view.mask & (view.depth_clean > 0)
    X_WC = view.X_WC.GetAsMatrix4()
    config = d455_camera_config()
    errors = {}
    for half_pixel in (True, False):
        k = from_camera_config(config, render_half_pixel=half_pixel)
        p_C = depth_to_points(np.where(table, view.depth_clean, 0.0), k)
        errors[half_pixel] = np.max(np.abs(p_C @ X_WC[2, :3] + X_WC[2, 3]))
    assert errors[True] < 1e-4, errors
    assert errors[False] > 3e-4, errors
    k = from_camera_config(config)
    assert (k.fx, k.ppx, k.ppy, k.width, k.height) == (384.9, 319.7, 241.8, 640, 480)


def test_load_depth_png(tmp_path):
    k = CameraIntrinsics(**D455)
    depth_mm = np.zeros((480, 640), np.uint16)
    depth_mm[100:200, 300:400] = 650
    cv2.imwrite(str(tmp_path / "depth.png"), depth_mm)
    depth = load_depth_png(tmp_path / "depth.png", intrinsics=k)
    assert depth.dtype == np.float64 and depth[150, 350] == pytest.approx(0.65)
    assert np.count_nonzero(depth) == 100 * 100
    cv2.imwrite(str(tmp_path / "small.png"), depth_mm[:240, :320])
    with pytest.raises(ValueError, match="intrinsics are 640x480"):
        load_depth_png(tmp_path / "small.png", intrinsics=k)
    cv2.imwrite(str(tmp_path / "8bit.png"), (depth_mm // 10).astype(np.uint8))
    with pytest.raises(ValueError, match="not 16-bit"):
        load_depth_png(tmp_path / "8bit.png", intrinsics=k)
    cv2.imwrite(str(tmp_path / "rgb.png"), np.zeros((480, 640, 3), np.uint16))
    with pytest.raises(ValueError, match="channels"):
        load_depth_png(tmp_path / "rgb.png", intrinsics=k)
    (tmp_path / "junk.png").write_bytes(b"not a png")
    with pytest.raises(ValueError, match="cannot be read"):
        load_depth_png(tmp_path / "junk.png", intrinsics=k)
    with pytest.raises(FileNotFoundError):
        load_depth_png(tmp_path / "missing.png", intrinsics=k)


def test_depth_to_points_frame_and_errors():
    k = CameraIntrinsics(fx=100.0, fy=200.0, ppx=1.0, ppy=2.0, width=4, height=5)
    depth = np.zeros((5, 4))
    depth[2, 3] = 2.0  # right of the principal point, on its row
    depth[0, 1] = 1.0  # above it, on its column
    p = depth_to_points(depth, k)
    np.testing.assert_allclose(p, [[0.0, -0.01, 1.0], [0.04, 0.0, 2.0]])  # +x right, +y down
    mask = np.zeros((5, 4), bool)
    mask[2, 3] = True
    np.testing.assert_allclose(depth_to_points(depth, k, mask), [[0.04, 0.0, 2.0]])
    with pytest.raises(ValueError, match="no valid pixel"):
        depth_to_points(np.zeros((5, 4)), k)
    with pytest.raises(ValueError, match="NaN or infinite"):
        depth_to_points(np.where(depth > 1, np.nan, depth), k)
    with pytest.raises(ValueError, match="NaN or infinite"):
        depth_to_points(np.where(depth > 1, np.inf, depth), k)
    with pytest.raises(ValueError, match="negative"):
        depth_to_points(-depth, k)
    with pytest.raises(ValueError, match=r"expected shape \(5, 4\)"):
        depth_to_points(np.ones((4, 5)), k)
    with pytest.raises(ValueError, match="mask"):
        depth_to_points(depth, k, np.ones((4, 4), bool))
    with pytest.raises(ValueError, match="inside the mask"):
        depth_to_points(depth, k, ~mask & (depth == 0))


# ----------------------------------------------------------------------------------------------
# Pose error and config


def test_pose_error_modulo_symmetry():
    X = RigidTransform(RollPitchYaw(0.1, -0.2, 0.3), [0.1, 0.2, 0.7])

    def turned(roll=0.0, yaw=0.0):
        return X @ RigidTransform(RollPitchYaw(roll, 0.0, yaw), [0.0, 0.0, 0.0])

    assert pose_error(turned(yaw=1.27), X, symmetry="continuous")[1] == pytest.approx(0, abs=1e-5)
    assert pose_error(turned(roll=0.2), X, symmetry="continuous")[1] == pytest.approx(
        math.degrees(0.2)
    )
    assert pose_error(turned(yaw=math.pi), X, symmetry="n-fold:2")[1] == pytest.approx(0, abs=1e-5)
    assert pose_error(turned(yaw=math.pi / 2), X, symmetry="n-fold:2")[1] == pytest.approx(90)
    assert pose_error(turned(yaw=math.pi / 2), X, symmetry="n-fold:4")[1] == pytest.approx(
        0, abs=1e-5
    )
    assert pose_error(turned(yaw=math.pi), X.GetAsMatrix4())[1] == pytest.approx(180)
    moved = RigidTransform(X.rotation(), X.translation() + [0.003, 0.0, 0.004])
    assert pose_error(moved, X, symmetry="none") == pytest.approx((0.005, 0.0), abs=1e-6)
    with pytest.raises(ValueError, match="symmetry"):
        pose_error(X, X, symmetry="n-fold:x")


def test_config_yaml_round_trip_and_validation():
    config = PoseEstimationConfig(voxel_size_m=0.003, icp_distances_voxels=[3.0, 1.0], seed=7)
    loaded = yaml_load_typed(schema=PoseEstimationConfig, data=yaml_dump_typed(config))
    assert loaded == config and loaded != PoseEstimationConfig()
    with pytest.raises(ValueError, match="inlier_distance_m must be positive"):
        PoseEstimationConfig(inlier_distance_m=0.0).validate()
    with pytest.raises(ValueError, match="icp_distances_voxels"):
        PoseEstimationConfig(icp_distances_voxels=[1.0]).validate()


# ----------------------------------------------------------------------------------------------
# The acceptance criteria


@pytest.mark.parametrize("name", available_objects())
def test_pose_of_each_object(views, estimates, name):
    """The full pipeline (table removal, clustering, registration) on each object."""
    view = views[name]
    estimate = estimates(name)
    _assert_pose(estimate, view)
    assert estimate.fitness > 0.95 and estimate.inlier_rmse_m < 0.002
    assert estimate.scale == 1.0 == estimate.scale_initial
    assert estimate.table_plane_C is not None and estimate.upright
    assert estimate.num_points == pytest.approx(np.count_nonzero(view.mask & (view.depth > 0)), 0.2)


@pytest.mark.parametrize("name, suffix", [("mug", "obj"), ("spray_bottle", "stl")])
def test_pose_with_mask_and_mesh_file(views, tmp_path, name, suffix):
    view = views[name]
    path = tmp_path / f"{name}.{suffix}"
    object_mesh(name).export(path)
    estimate = estimate_object_pose(
        depth=view.depth,
        intrinsics=view.intrinsics,
        mesh=path,
        mask=view.mask,
        symmetry=view.symmetry,
    )
    _assert_pose(estimate, view)
    data = json.loads(json.dumps(estimate.to_json_dict()))
    np.testing.assert_allclose(data["X_CO"], estimate.X_CO.GetAsMatrix4())
    assert set(data["timings_s"]) >= {"segment", "global_registration", "icp", "total"}


@pytest.mark.parametrize("name, k", [("mug", 0.5), ("cracker_box", 1.5), ("can", 2.0)])
def test_scale_from_a_scaled_mesh(views, name, k):
    """The mesh is k times the object's size: the scale found is 1 / k within 3 %; the pose of
    the mesh's frame (the object's frame, scaled about its origin) stays right."""
    view = views[name]
    mesh = object_mesh(name)
    mesh.apply_scale(k)
    estimate = estimate_object_pose(
        depth=view.depth,
        intrinsics=view.intrinsics,
        mesh=mesh,
        symmetry=view.symmetry,
        estimate_scale=True,
    )
    assert abs(estimate.scale * k - 1.0) <= MAX_SCALE_ERROR, (estimate.scale * k, k)
    # the OBB-ratio initial guess is reported, and the optimisation moved from it
    assert abs(estimate.scale_initial * k - 1.0) <= 0.25
    assert estimate.scale != estimate.scale_initial
    _assert_pose(estimate, view)


@pytest.mark.slow
def test_scale_without_the_table(views):
    """The free family's scale (similarity ICP and the 1-D search on the rendered score)."""
    view = views["spray_bottle"]
    mesh = object_mesh("spray_bottle")
    mesh.apply_scale(0.5)
    estimate = estimate_object_pose(
        depth=view.depth,
        intrinsics=view.intrinsics,
        mesh=mesh,
        mask=view.mask,
        estimate_scale=True,
        config=PoseEstimationConfig(upright_prior=False),
    )
    assert not estimate.upright
    assert abs(estimate.scale * 0.5 - 1.0) <= MAX_SCALE_ERROR
    _assert_pose(estimate, view)


def test_deterministic(views, estimates):
    """The egg's yaw is the least well-conditioned fit of the set: it repeats to the bit."""
    view = views["egg"]
    again = estimate_object_pose(
        depth=view.depth, intrinsics=view.intrinsics, mesh=object_mesh("egg"), symmetry="n-fold:2"
    )
    np.testing.assert_array_equal(again.X_CO.GetAsMatrix4(), estimates("egg").X_CO.GetAsMatrix4())


def test_open_meshes(views):
    """A scan-like open mesh (the can without its unseen bottom) is normal input, silently; a
    mesh of overlapping pieces with an open one warns that its hidden surfaces stay."""
    view = views["can"]
    can = object_mesh("can")
    keep = can.face_normals[:, 2] > -0.5  # drop the bottom cap
    scan = trimesh.Trimesh(can.vertices, can.faces[keep])
    assert not scan.is_watertight
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        estimate = estimate_object_pose(
            depth=view.depth, intrinsics=view.intrinsics, mesh=scan, symmetry="continuous"
        )
    _assert_pose(estimate, view)

    view = views["mug"]
    # open the handle's upper arm where it joins the body (its -x face, inside the body), as
    # merged pieces are: a hole that is never seen
    pieces = object_mesh("mug").split(only_watertight=False, repair=False)
    (arm,) = [i for i, p in enumerate(pieces) if np.isclose(p.bounds[0, 2], 0.061)]
    inner = pieces[arm].face_normals[:, 0] < -0.99
    assert np.count_nonzero(inner) == 2 and np.all(pieces[arm].triangles_center[inner, 0] < 0.046)
    pieces[arm] = trimesh.Trimesh(pieces[arm].vertices, pieces[arm].faces[~inner])
    with pytest.warns(UserWarning, match="open piece"):
        estimate = estimate_object_pose(
            depth=view.depth,
            intrinsics=view.intrinsics,
            mesh=trimesh.util.concatenate(pieces),
            symmetry="none",
        )
    _assert_pose(estimate, view)


# ----------------------------------------------------------------------------------------------
# Bad input


def test_bad_input_errors(views, renderer, tmp_path):
    view = views["can"]
    mesh = object_mesh("can")
    k = view.intrinsics

    def estimate(**kw):
        args = dict(depth=view.depth, intrinsics=k, mesh=mesh, symmetry="continuous") | kw
        return estimate_object_pose(**args)

    with pytest.raises(ValueError, match="no valid pixel"):
        estimate(depth=np.zeros_like(view.depth))
    with pytest.raises(ValueError, match="NaN or infinite"):
        estimate(depth=view.depth_clean)  # Drake's +inf for "too far"
    small = CameraIntrinsics(fx=k.fx, fy=k.fy, ppx=k.ppx, ppy=k.ppy, width=320, height=240)
    with pytest.raises(ValueError, match="intrinsics are 320x240"):
        estimate(intrinsics=small)
    with pytest.raises(ValueError, match="mask"):
        estimate(mask=view.mask[:100])
    with pytest.raises(ValueError, match="not in view"):
        estimate(mask=np.zeros_like(view.mask))
    empty_table = renderer.render("can", X_WO=RigidTransform([20.0, 0.0, 0.0]))
    with pytest.raises(ValueError, match="not in view"):
        estimate(depth=empty_table.depth)
    with pytest.raises(ValueError, match="no faces"):
        estimate(mesh=trimesh.Trimesh(vertices=mesh.vertices, faces=np.zeros((0, 3), int)))
    nan = mesh.copy()
    nan.vertices[0, 0] = np.nan
    with pytest.raises(ValueError, match="NaN or infinite vertices"):
        estimate(mesh=nan)
    trimesh.PointCloud(mesh.vertices).export(tmp_path / "points.ply")
    with pytest.raises(ValueError, match="no faces"):
        estimate(mesh=tmp_path / "points.ply")
    with pytest.raises(FileNotFoundError):
        estimate(mesh=tmp_path / "missing.obj")
    with pytest.raises(ValueError, match="symmetry"):
        estimate(symmetry="spherical")


# ----------------------------------------------------------------------------------------------
# A mesh when none is given


def test_approximate_mesh_from_depth(views):
    view = views["can"]
    points = depth_to_points(view.depth, view.intrinsics, view.mask)
    # the table z_W = 0 in C: n_C . p_C + d = z_W with n_C = R_WC^T z_W and d = p_WC.z
    X_WC = view.X_WC.GetAsMatrix4()
    table_C = [*X_WC[2, :3], X_WC[2, 3]]
    hull = approximate_mesh_from_depth(points=points, table_plane=table_C)
    assert hull.metadata["approximate"] is True and hull.metadata["method"] == "hull"
    assert hull.is_watertight
    can_volume = math.pi * 0.0329**2 * 0.101
    # the visible front of the can, extruded to the table: more than half the can, not more
    assert 0.5 * can_volume < hull.volume < 1.05 * can_volume
    front_only = approximate_mesh_from_depth(points=points)
    assert front_only.volume < hull.volume
    poisson = approximate_mesh_from_depth(points=points, method="poisson")
    assert poisson.metadata["approximate"] is True and len(poisson.faces) > 100
    with pytest.raises(ValueError, match="too few"):
        approximate_mesh_from_depth(points=points[:3])
    with pytest.raises(ValueError, match="NaN"):
        approximate_mesh_from_depth(points=np.where(points > 0.6, np.nan, points))
    with pytest.raises(ValueError, match="degenerate"):
        approximate_mesh_from_depth(points=np.column_stack([points[:, :2], np.ones(len(points))]))
    with pytest.raises(ValueError, match="method"):
        approximate_mesh_from_depth(points=points, method="magic")
