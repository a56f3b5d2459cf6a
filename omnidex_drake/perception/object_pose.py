"""An object's pose (and metric scale) from one depth image and its mesh.

``estimate_object_pose`` takes a depth image (m), the camera intrinsics and the object's mesh
and returns ``ObjectPoseEstimate``: X_CO, the pose of the MESH FILE's own frame O in the camera
frame C (nothing is re-centred: a point p_O of the file is at X_CO * (scale * p_O) in C), the
scale, and a score. The steps, each timed (``timings_s``):

1. back-projection of the valid depth (``camera.depth_to_points``);
2. segmentation: the pixels of ``mask`` if one is given; otherwise the dominant plane (the
   table, open3d ``segment_plane``) and the points less than ``table_clearance_m`` above it are
   removed and the DBSCAN cluster nearest the image centre is kept; then statistical outlier
   removal. The table plane, when one is found (outside a given mask too), gives the upright
   hypotheses below;
3. dense samples of the mesh surface (trimesh), less those hidden inside another closed piece
   of the mesh (a mesh of merged convex pieces): open or non-watertight meshes are normal
   input, with a warning only when such pieces are open, since finding what they hide needs a
   closed surface;
4. when ``estimate_scale``: the initial scale, the ratio of the largest extents of the observed
   cluster's and the mesh's minimal oriented bounding boxes (what the official OmniDexGrasp code
   does, ``utils/pointcloud.py: compute_obj_scale``; shared/reference/pipeline_and_evaluation.md
   section 1.3; the paper cites Any6D instead);
5. hypotheses of two families. Free: global registration with FPFH features and RANSAC (open3d
   ``registration_ransac_based_on_feature_matching``, seeded runs), and the mesh at the 24
   rotations of the octahedral group (FPFH finds little on a featureless shape). Upright (when
   a table
   was found and ``config.upright_prior``): the mesh standing on the table (O's +z along its
   normal, the mesh's lowest point on it) at ``upright_yaw_samples`` yaws over one symmetry
   period, and the best few free hypotheses stood upright;
6. refinement, coarse to fine: free hypotheses by point-to-plane ICP (open3d, observed points
   to the mesh samples, Tukey kernel); upright ones by point-to-plane ICP with only the
   translation and the yaw free plus a support residual (scipy ``least_squares``). Each is
   scored by rendering the mesh at the hypothesis (open3d ray casting) and comparing with the
   observed depth: object pixels the mesh does not explain and pixels where the mesh would hide
   a farther observed surface both cost. The best few distinct hypotheses of each family go on;
7. when ``estimate_scale``: scale and pose together, on the best few of each family. Free:
   alternating a similarity (Umeyama) step (open3d point-to-point ICP with scaling) with
   point-to-plane ICP at fixed scale, then a 1-D golden-section search over the scale that
   minimises the rendered score, with ICP at each scale (point-to-plane alone lets a box seen on
   three faces trade scale for translation; its silhouette does not). Upright: the scale joins
   the upright least squares, where the table fixes it;
8. the best of each family is refined on all points; the lower score wins, but an upright one
   within ``config.tie_tolerance`` of the free one wins: a symmetric object's flips (a box or
   a can upside down, the egg rolled about its long axis, the screwdriver about its shaft) fit
   the depth as well as the true pose, and only the table tells them apart.

``pose_error`` measures a pose error modulo the object's rotational symmetry about O's z axis
(the catalogue's convention: "none", "continuous", "n-fold:<n>").
``approximate_mesh_from_depth`` makes an approximate mesh from observed points when no mesh is
given (a convex hull, or open3d's Poisson reconstruction).

Determinism: every random step is seeded (``config.seed``), and open3d runs on one thread
during the call (``config.deterministic``)."""

import dataclasses as dc
import math
import time
import warnings
from pathlib import Path

import numpy as np
import open3d as o3d
import trimesh
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RigidTransform, RotationMatrix
from scipy.optimize import least_squares
from scipy.spatial import cKDTree

from omnidex_drake.perception.camera import CameraIntrinsics, _back_project, check_depth

_reg = o3d.pipelines.registration


@dc.dataclass(kw_only=True)
class PoseEstimationConfig:
    """Settings of ``estimate_object_pose``; lengths in metres. The defaults suit a table-top
    object 3-30 cm across seen by a RealSense D455 from 0.4-1.5 m."""

    # Registration voxel (m); 0 = automatic: the (scaled) mesh's largest extent divided by
    # voxel_divisor, clamped to [voxel_min_m, voxel_max_m].
    voxel_size_m: float = 0.0
    voxel_divisor: float = 30.0
    voxel_min_m: float = 0.002
    voxel_max_m: float = 0.01
    # Points sampled on the mesh surface (the model for ICP and the score).
    mesh_samples: int = 20000
    # Table plane: RANSAC inlier distance, iterations, the voxel of the cloud it is fitted to,
    # and the least fraction of that cloud a plane must hold to count as the table.
    plane_distance_m: float = 0.005
    plane_iterations: int = 1000
    plane_voxel_m: float = 0.01
    plane_min_fraction: float = 0.2
    # Without a mask, points less than this above the table are dropped as table points.
    table_clearance_m: float = 0.006
    # DBSCAN clustering (without a mask): the voxel of the clustered cloud, eps and min points.
    cluster_voxel_m: float = 0.004
    cluster_eps_m: float = 0.012
    cluster_min_points: int = 10
    # Fewest object points to go on with.
    min_object_points: int = 30
    # Statistical outlier removal of the object's points (neighbours, std ratio).
    outlier_neighbors: int = 20
    outlier_std_ratio: float = 2.0
    # Normal and FPFH feature radii, and the RANSAC inlier distance, in voxels.
    normal_radius_voxels: float = 2.0
    feature_radius_voxels: float = 5.0
    ransac_distance_voxels: float = 1.5
    # RANSAC iterations and confidence per run, and the number of seeded runs.
    ransac_max_iterations: int = 10000
    ransac_confidence: float = 0.999
    ransac_runs: int = 2
    # Also try the mesh at the 24 rotations of the octahedral group (module docstring): RANSAC
    # on FPFH features finds little on a featureless shape (a box lying on its side).
    rotation_grid: bool = True
    # Upright hypotheses on the table (module docstring): on/off, yaws per symmetry period.
    upright_prior: bool = True
    upright_yaw_samples: int = 12
    # An upright hypothesis scoring within this fraction of the best one wins: a symmetric
    # object's flips (a box upside down) and an object of revolution's roll (an egg on its side)
    # fit the depth as well as the true pose, and only the table tells them apart.
    tie_tolerance: float = 0.3
    # Correspondence updates per distance of the upright refinement, least-squares evaluations
    # per update, and the weight of its support residual (the mesh's lowest point on the
    # table) as a fraction of the points.
    upright_iterations: int = 6
    upright_evaluations: int = 6
    support_weight: float = 0.1
    # Coarse-to-fine ICP correspondence distances (voxels) and iterations per stage; every
    # hypothesis gets all stages but the last, the best refine_hypotheses distinct ones the last.
    icp_distances_voxels: list[float] = dc.field(default_factory=lambda: [4.0, 2.0, 1.0])
    icp_max_iterations: int = 30
    refine_hypotheses: int = 4
    # Most observed points in the coarse (voxel) and fine (half-voxel) subsamples.
    coarse_points: int = 600
    fine_points: int = 2500
    # Distance (m) within which an observed point is explained by the model (fitness, RMSE and
    # the truncation of the rendered-depth score).
    inlier_distance_m: float = 0.005
    # Scale: hypotheses of each family refined with scale (a family whose best scores more than
    # scale_family_ratio times the other's is not), similarity-ICP alternations, the +-
    # fraction of the golden-section search around the similarity result and its evaluations
    # (free family only), and the range a scale must lie in.
    scale_hypotheses: int = 2
    scale_family_ratio: float = 2.0
    scale_alternations: int = 4
    scale_search_fraction: float = 0.06
    scale_search_evaluations: int = 8
    scale_min: float = 1e-3
    scale_max: float = 1e3
    # Seed of every random step (open3d's RANSAC, plane fit; mesh sampling).
    seed: int = 0
    # Run open3d on one thread during the call (its previous limit is restored after): its
    # multi-threaded reductions (ICP) sum in a varying order, and an ill-conditioned fit (the
    # yaw of an egg) then differs from run to run. On the 2-core test machine one thread was as
    # fast as two.
    deterministic: bool = True

    def validate(self) -> None:
        """Raises ValueError naming every invalid setting."""
        problems = []
        positive = (
            "voxel_divisor voxel_min_m voxel_max_m plane_distance_m plane_voxel_m cluster_voxel_m "
            "cluster_eps_m outlier_std_ratio normal_radius_voxels feature_radius_voxels "
            "ransac_distance_voxels ransac_confidence inlier_distance_m scale_min scale_max "
            "support_weight scale_family_ratio"
        ).split()
        for name in positive:
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                problems.append(f"{name} must be positive")
        for name in (
            "mesh_samples plane_iterations cluster_min_points min_object_points "
            "outlier_neighbors ransac_max_iterations upright_yaw_samples icp_max_iterations "
            "refine_hypotheses upright_iterations upright_evaluations coarse_points fine_points"
        ).split():
            if getattr(self, name) < 1:
                problems.append(f"{name} must be at least 1")
        for name in ("ransac_runs", "scale_hypotheses", "scale_alternations"):
            if getattr(self, name) < 0:
                problems.append(f"{name} must not be negative")
        if self.voxel_size_m < 0:
            problems.append("voxel_size_m must be 0 (automatic) or positive")
        if self.voxel_min_m > self.voxel_max_m:
            problems.append("voxel_min_m must not exceed voxel_max_m")
        if len(self.icp_distances_voxels) < 2 or min(self.icp_distances_voxels) <= 0:
            problems.append("icp_distances_voxels must be at least 2 positive numbers")
        if not 0 <= self.plane_min_fraction <= 1:
            problems.append("plane_min_fraction must be in [0, 1]")
        if not 0 <= self.scale_search_fraction < 1:
            problems.append("scale_search_fraction must be in [0, 1)")
        if self.ransac_runs == 0 and not self.upright_prior and not self.rotation_grid:
            problems.append("ransac_runs is 0 and upright_prior and rotation_grid are off")
        if problems:
            raise ValueError("invalid PoseEstimationConfig: " + "; ".join(problems))


@dc.dataclass(kw_only=True)
class ObjectPoseEstimate:
    """What ``estimate_object_pose`` found (module docstring)."""

    # Pose of the mesh file's frame O in the camera frame C; a mesh point p_O lies at
    # X_CO * (scale * p_O). No re-centring.
    X_CO: RigidTransform
    # Metric scale of the mesh (1 unless estimate_scale), and its initial OBB-ratio guess.
    scale: float
    scale_initial: float
    # Fraction of the observed object points within config.inlier_distance_m of the model
    # (the fraction of the observation the model explains), and their RMS distance (m; inf if
    # there is none).
    fitness: float
    inlier_rmse_m: float
    # Fraction of the model's pixels visible at X_CO (rendered) where the observed depth agrees
    # within config.inlier_distance_m (pixels where something nearer hides the model or the
    # depth is missing are left out).
    model_coverage: float
    # The rendered-depth score that chose the hypothesis (lower is better; m^2).
    score: float
    # Observed object points used.
    num_points: int
    # Hypotheses generated (RANSAC runs, the rotation grid, upright yaws).
    num_hypotheses: int
    # The table plane in C, (a, b, c, d) with a x + b y + c z + d = 0, the unit normal
    # (a, b, c) toward the camera; None if none was found.
    table_plane_C: list[float] | None
    # Whether the result is an upright hypothesis: O's z axis exactly along the table normal.
    upright: bool
    symmetry: str
    # Seconds per step.
    timings_s: dict[str, float]

    def to_json_dict(self) -> dict:
        """A JSON-serialisable dict; X_CO as a 4x4 nested list."""
        return {
            "X_CO": self.X_CO.GetAsMatrix4().tolist(),
            "scale": float(self.scale),
            "scale_initial": float(self.scale_initial),
            "fitness": float(self.fitness),
            "inlier_rmse_m": float(self.inlier_rmse_m),
            "model_coverage": float(self.model_coverage),
            "score": float(self.score),
            "num_points": int(self.num_points),
            "num_hypotheses": int(self.num_hypotheses),
            "table_plane_C": None if self.table_plane_C is None else list(self.table_plane_C),
            "upright": bool(self.upright),
            "symmetry": self.symmetry,
            "timings_s": {k: float(v) for k, v in self.timings_s.items()},
        }


# ----------------------------------------------------------------------------------------------
# Symmetry and pose error


def _symmetry_order(symmetry: str) -> int:
    """1 for "none", 0 for "continuous", n for "n-fold:<n>"; ValueError otherwise."""
    if symmetry == "none":
        return 1
    if symmetry == "continuous":
        return 0
    if isinstance(symmetry, str) and symmetry.startswith("n-fold:") and symmetry[7:].isdigit():
        n = int(symmetry[7:])
        if n >= 1:
            return n
    raise ValueError(f"symmetry {symmetry!r} is not none, continuous or n-fold:<n> (n >= 1)")


def _as_matrix(X) -> np.ndarray:
    if isinstance(X, RigidTransform):
        return X.GetAsMatrix4()
    X = np.asarray(X, float)
    if X.shape != (4, 4):
        raise ValueError(f"a pose must be a RigidTransform or a 4x4 matrix, not shape {X.shape}")
    return X


def _angle(R: np.ndarray) -> float:
    return math.degrees(math.acos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)))


def _Rz(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def pose_error(X_est, X_true, *, symmetry: str = "none") -> tuple[float, float]:
    """(translation error (m), rotation error (degrees)) of the pose X_est of O against X_true
    (RigidTransforms or 4x4 matrices, both in the same frame), the rotation error modulo O's
    rotational symmetry about its z axis: "none", "continuous" (only the tilt of the z axis
    counts) or "n-fold:<n>" (the least error over the n equivalent poses). The symmetry axis
    passes through O's origin, so the translation error is the distance between the origins.
    """
    n = _symmetry_order(symmetry)
    A, B = _as_matrix(X_est), _as_matrix(X_true)
    translation = float(np.linalg.norm(A[:3, 3] - B[:3, 3]))
    R_est, R_true = A[:3, :3], B[:3, :3]
    if n == 0:
        cos = float(np.clip(R_est[:, 2] @ R_true[:, 2], -1.0, 1.0))
        return translation, math.degrees(math.acos(cos))
    R_err = R_true.T @ R_est
    return translation, min(_angle(_Rz(2 * math.pi * k / n).T @ R_err) for k in range(n))


# ----------------------------------------------------------------------------------------------
# Mesh


def _load_mesh(mesh) -> trimesh.Trimesh:
    if isinstance(mesh, str | Path):
        path = Path(mesh).expanduser()
        if not path.is_file():
            raise FileNotFoundError(f"mesh {str(mesh)!r} does not exist")
        try:
            loaded = trimesh.load(path, force="mesh")
        except Exception as e:  # noqa: BLE001 - trimesh raises many kinds; rethrown with the path
            raise ValueError(f"mesh {str(mesh)!r} cannot be read: {e}") from e
        what = f"mesh {str(mesh)!r}"
    elif isinstance(mesh, trimesh.Trimesh):
        loaded, what = mesh, "mesh"
    else:
        raise TypeError(f"mesh must be a trimesh.Trimesh or a path, not {type(mesh).__name__}")
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise ValueError(f"{what} has no faces (a point cloud or an empty file?)")
    vertices = np.asarray(loaded.vertices, float)
    if not np.all(np.isfinite(vertices)):
        raise ValueError(f"{what} has NaN or infinite vertices")
    # process=True merges duplicated vertices (an STL repeats them per face), so that the
    # mesh's connected pieces are its real ones; the vertices stay in the file's frame
    m = trimesh.Trimesh(vertices=vertices, faces=np.asarray(loaded.faces), process=True)
    m.remove_unreferenced_vertices()
    if len(m.faces) == 0:
        raise ValueError(f"{what} has no faces left after removing degenerate ones")
    if not (m.area > 0 and np.max(m.extents) > 0):
        raise ValueError(f"{what} has no surface (all its faces are degenerate)")
    return m


def _obb_extent(points: np.ndarray, max_hull_points: int = 400) -> float:
    """The largest extent of the minimal oriented bounding box of ``points`` (trimesh, on the
    convex hull). trimesh's cost grows with the hull's size (0.5 s for a 2562-vertex sphere), so
    a larger hull is thinned to every k-th vertex, leaving about ``max_hull_points``."""
    from scipy.spatial import ConvexHull, QhullError

    points = np.asarray(points, float)
    try:
        hull = points[ConvexHull(points).vertices]
        hull = hull[:: math.ceil(len(hull) / max_hull_points)]
        _, extents = trimesh.bounds.oriented_bounds(hull)
    except (QhullError, ValueError):  # flat or degenerate points: PCA extents
        centred = points - points.mean(axis=0)
        axes = np.linalg.svd(centred, full_matrices=False)[2]
        extents = np.ptp(centred @ axes.T, axis=0)
    return float(np.max(extents))


class _MeshModel:
    """The mesh (unscaled, in O): dense surface samples with normals, a KD-tree, a ray-casting
    scene, its vertices' lowest point and its minimal oriented bounding box."""

    def __init__(self, mesh: trimesh.Trimesh, config: PoseEstimationConfig):
        self.mesh = mesh
        points, faces = trimesh.sample.sample_surface(mesh, config.mesh_samples, seed=config.seed)
        # plain arrays (trimesh's cached arrays are slow to compute with)
        points = np.array(points, dtype=float)
        normals = np.array(mesh.face_normals, dtype=float)[faces]
        keep = self._visible_samples(mesh, points)
        self.points, self.normals = points[keep], normals[keep]
        self.tree = cKDTree(self.points)
        self.scene = o3d.t.geometry.RaycastingScene()
        self.scene.add_triangles(
            o3d.core.Tensor(np.asarray(mesh.vertices, np.float32)),
            o3d.core.Tensor(np.asarray(mesh.faces, np.uint32)),
        )
        self.extent = float(np.max(mesh.extents))
        self.centroid = self.points.mean(axis=0)
        self.z_min = float(np.min(mesh.vertices[:, 2]))

    @staticmethod
    def _visible_samples(mesh: trimesh.Trimesh, points: np.ndarray) -> np.ndarray:
        """False for samples inside another closed piece of the mesh (a mesh of overlapping
        convex pieces has such hidden surfaces); an open piece hides nothing we can tell."""
        keep = np.ones(len(points), bool)
        pieces = mesh.split(only_watertight=False, repair=False)  # repair needs networkx
        if len(pieces) < 2:
            return keep
        open_pieces = 0
        for piece in pieces:
            if not piece.is_watertight:
                open_pieces += 1
                continue
            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(
                o3d.core.Tensor(np.asarray(piece.vertices, np.float32)),
                o3d.core.Tensor(np.asarray(piece.faces, np.uint32)),
            )
            query = o3d.core.Tensor(points.astype(np.float32))
            inside = scene.compute_occupancy(query).numpy() > 0.5
            inside &= scene.compute_distance(query).numpy() > 1e-4 * max(piece.extents)
            keep &= ~inside
        if open_pieces:
            warnings.warn(
                f"the mesh has {open_pieces} open piece(s) of {len(pieces)}: surfaces hidden "
                "inside them cannot be found (that needs a closed surface) and stay in the model",
                stacklevel=5,
            )
        return keep

    def obb_extent(self) -> float:
        """The largest extent of the mesh's minimal oriented bounding box (``_obb_extent``)."""
        return _obb_extent(np.asarray(self.mesh.vertices))

    def cloud(self, scale: float, voxel: float = 0.0) -> o3d.geometry.PointCloud:
        """The samples scaled by ``scale``, with normals; down-sampled to ``voxel`` if > 0."""
        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(scale * self.points))
        pc.normals = o3d.utility.Vector3dVector(self.normals)
        if voxel > 0:
            pc = pc.voxel_down_sample(voxel)
            pc.normalize_normals()
        return pc


# ----------------------------------------------------------------------------------------------
# Segmentation


def _cloud(points: np.ndarray) -> o3d.geometry.PointCloud:
    return o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(points, float)))


def _fit_table(points: np.ndarray, config: PoseEstimationConfig) -> np.ndarray | None:
    """The dominant plane (a, b, c, d), normal toward the camera (d > 0), or None."""
    pc = _cloud(points).voxel_down_sample(config.plane_voxel_m)
    if len(pc.points) < 50:
        return None
    o3d.utility.random.seed(config.seed)
    plane, inliers = pc.segment_plane(
        distance_threshold=config.plane_distance_m,
        ransac_n=3,
        num_iterations=config.plane_iterations,
    )
    if len(inliers) < config.plane_min_fraction * len(pc.points):
        return None
    plane = np.asarray(plane, float)
    plane /= np.linalg.norm(plane[:3])
    return -plane if plane[3] < 0 else plane


def _segment(points, pixels, mask, intrinsics, config):
    """The object's points and pixels, and the table plane (or None)."""
    if mask is not None:
        inside = np.asarray(mask).astype(bool)[pixels[:, 0], pixels[:, 1]]
        if not inside.any():
            raise ValueError(
                "object not in view: no valid depth inside the mask "
                f"({int(np.asarray(mask).astype(bool).sum())} mask pixels)"
            )
        rest = points[~inside]
        plane = _fit_table(rest, config) if len(rest) else None
        return points[inside], pixels[inside], plane
    plane = _fit_table(points, config)
    candidates = np.arange(len(points))
    if plane is not None:
        candidates = np.nonzero(points @ plane[:3] + plane[3] > config.table_clearance_m)[0]
    if len(candidates) < config.min_object_points:
        raise ValueError(
            "object not in view: no points left after removing the table plane "
            f"({len(candidates)} points above it)"
        )
    down = _cloud(points[candidates]).voxel_down_sample(config.cluster_voxel_m)
    labels = np.asarray(
        down.cluster_dbscan(eps=config.cluster_eps_m, min_points=config.cluster_min_points)
    )
    if labels.size == 0 or labels.max() < 0:
        raise ValueError("object not in view: no cluster of points above the table")
    # every point takes the cluster of its nearest down-sampled point (within eps)
    dist, nearest = cKDTree(np.asarray(down.points)).query(points[candidates])
    point_labels = np.where(dist <= config.cluster_eps_m, labels[nearest], -1)
    centre = np.array([(intrinsics.height - 1) / 2.0, (intrinsics.width - 1) / 2.0])
    best, best_distance = -1, np.inf
    for label in range(labels.max() + 1):
        members = candidates[point_labels == label]
        if len(members) < config.min_object_points:
            continue
        d = np.linalg.norm(pixels[members].mean(axis=0) - centre)
        if d < best_distance:
            best, best_distance = label, d
    if best < 0:
        raise ValueError(
            f"object not in view: no cluster above the table has {config.min_object_points} points"
        )
    chosen = candidates[point_labels == best]
    return points[chosen], pixels[chosen], plane


# ----------------------------------------------------------------------------------------------
# Scoring by rendering


class _DepthComparer:
    """Renders the mesh at a hypothesis over a region of the image around the observed object
    and compares with the observed depth (module docstring, step 6)."""

    def __init__(self, depth, object_pixels, intrinsics: CameraIntrinsics, model, tau: float):
        v0, u0 = object_pixels.min(axis=0)
        v1, u1 = object_pixels.max(axis=0)
        mv, mu = (v1 - v0) // 2 + 2, (u1 - u0) // 2 + 2
        v0, v1 = max(0, v0 - mv), min(intrinsics.height - 1, v1 + mv)
        u0, u1 = max(0, u0 - mu), min(intrinsics.width - 1, u1 + mu)
        # at most about 40000 rays
        stride = max(1, math.ceil(math.sqrt((v1 - v0 + 1) * (u1 - u0 + 1) / 40000.0)))
        vv, uu = np.mgrid[v0 : v1 + 1 : stride, u0 : u1 + 1 : stride]
        vv, uu = vv.ravel(), uu.ravel()
        is_object = np.zeros(depth.shape, bool)
        is_object[object_pixels[:, 0], object_pixels[:, 1]] = True
        self.z_obs = depth[vv, uu]
        self.is_object = is_object[vv, uu]
        self.n_object = max(1, int(self.is_object.sum()))
        self.d_C = np.column_stack(
            [(uu - intrinsics.ppx) / intrinsics.fx, (vv - intrinsics.ppy) / intrinsics.fy]
            + [np.ones(len(uu))]
        )
        self.model = model
        self.tau = tau

    def render(self, X_CO: np.ndarray, scale: float) -> np.ndarray:
        """Model depth (m) along each ray; inf where the ray misses the mesh."""
        R, p = X_CO[:3, :3], X_CO[:3, 3]
        o_M = R.T @ (-p) / scale
        d_M = self.d_C @ R / scale
        rays = np.hstack([np.broadcast_to(o_M, d_M.shape), d_M]).astype(np.float32)
        t_hit = self.model.scene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
        return t_hit.astype(np.float64)  # d_C has z = 1: the ray parameter is the depth

    def score(self, X_CO: np.ndarray, scale: float) -> tuple[float, float]:
        """(cost (m^2, mean per object pixel), model coverage)."""
        tau = self.tau
        z_m = self.render(X_CO, scale)
        hit = np.isfinite(z_m)
        valid = self.z_obs > 0
        dz = np.abs(np.where(hit, z_m, 0.0) - self.z_obs)
        near = hit & valid & (dz <= tau)
        obj = self.is_object
        cost = np.sum(np.minimum(dz[obj & hit & valid], tau) ** 2)
        cost += tau**2 * np.count_nonzero(obj & ~hit)
        free_space = hit & valid & (self.z_obs > z_m + tau)
        cost += tau**2 * np.count_nonzero(free_space & ~obj)
        cost += np.sum(dz[near & ~obj] ** 2)
        seen = hit & valid & (self.z_obs >= z_m - tau)
        coverage = np.count_nonzero(near) / max(1, np.count_nonzero(seen))
        return float(cost / self.n_object), float(coverage)


# ----------------------------------------------------------------------------------------------
# Registration


def _voxel(model: _MeshModel, scale: float, config: PoseEstimationConfig) -> float:
    if config.voxel_size_m > 0:
        return config.voxel_size_m
    v = scale * model.extent / config.voxel_divisor
    return float(np.clip(v, config.voxel_min_m, config.voxel_max_m))


def _fpfh(pc: o3d.geometry.PointCloud, voxel: float, config: PoseEstimationConfig):
    return _reg.compute_fpfh_feature(
        pc,
        o3d.geometry.KDTreeSearchParamHybrid(
            radius=config.feature_radius_voxels * voxel, max_nn=100
        ),
    )


def _ransac_hypotheses(observed, model, scale, voxel, config) -> list[np.ndarray]:
    """X_CO hypotheses from FPFH + RANSAC (model -> observed), one per seeded run."""
    source = model.cloud(scale).voxel_down_sample(voxel)
    source.normalize_normals()
    target = observed.voxel_down_sample(voxel)
    target.estimate_normals(
        o3d.geometry.KDTreeSearchParamHybrid(radius=config.normal_radius_voxels * voxel, max_nn=30)
    )
    target.orient_normals_towards_camera_location(np.zeros(3))
    if len(target.points) < 4:
        return []
    f_source, f_target = _fpfh(source, voxel, config), _fpfh(target, voxel, config)
    distance = config.ransac_distance_voxels * voxel
    hypotheses = []
    for run in range(config.ransac_runs):
        o3d.utility.random.seed(config.seed + run)
        result = _reg.registration_ransac_based_on_feature_matching(
            source,
            target,
            f_source,
            f_target,
            mutual_filter=False,
            max_correspondence_distance=distance,
            estimation_method=_reg.TransformationEstimationPointToPoint(False),
            ransac_n=3,
            checkers=[
                _reg.CorrespondenceCheckerBasedOnEdgeLength(0.9),
                _reg.CorrespondenceCheckerBasedOnDistance(distance),
            ],
            criteria=_reg.RANSACConvergenceCriteria(
                config.ransac_max_iterations, config.ransac_confidence
            ),
        )
        if result.fitness > 0:
            hypotheses.append(np.asarray(result.transformation).copy())
    return hypotheses


def _grid_hypotheses(points, model, scale) -> list[np.ndarray]:
    """X_CO hypotheses at the 24 rotations of the octahedral group (scipy; a cube's rotations),
    the mesh's centroid on the observed points' centroid pushed back along the view ray
    (the visible surface is the near side): RANSAC on FPFH features finds little on a
    featureless shape."""
    from scipy.spatial.transform import Rotation

    c = points.mean(axis=0)
    radius = 0.5 * scale * float(np.max(np.ptp(model.points, axis=0)))
    target = c + 0.3 * radius * c / np.linalg.norm(c)
    hypotheses = []
    for R in Rotation.create_group("O").as_matrix():
        X = np.eye(4)
        X[:3, :3], X[:3, 3] = R, target - R @ (scale * model.centroid)
        hypotheses.append(X)
    return hypotheses


def _upright_hypotheses(points, plane, model, scale, n_fold, config) -> list[np.ndarray]:
    """X_CO hypotheses with the mesh upright on the table at yaws over one symmetry period."""
    n = plane[:3]
    x = np.cross([0.0, 1.0, 0.0], n)  # any direction in the table plane
    if np.linalg.norm(x) < 1e-6:
        x = np.cross([1.0, 0.0, 0.0], n)
    x /= np.linalg.norm(x)
    R_CT = np.column_stack([x, np.cross(n, x), n])
    # the visible surface is the near side: put the model's axis half its radius farther away
    c = points.mean(axis=0)
    c_table = c - (c @ n + plane[3]) * n
    away = c_table - (c_table @ n) * n
    away = away / max(np.linalg.norm(away), 1e-9)
    radius = 0.5 * scale * np.max(np.ptp(model.points[:, :2], axis=0))
    target = c_table + 0.5 * radius * away
    period = 2 * math.pi / n_fold if n_fold else 2 * math.pi
    yaws = 1 if n_fold == 0 else config.upright_yaw_samples
    hypotheses = []
    for k in range(yaws):
        R = R_CT @ _Rz(k * period / yaws)
        anchor_O = scale * np.array([model.centroid[0], model.centroid[1], model.z_min])
        X = np.eye(4)
        X[:3, :3], X[:3, 3] = R, target - R @ anchor_O
        hypotheses.append(X)
    return hypotheses


def _icp(observed, target, X_CO, voxel, config, distances) -> np.ndarray:
    """Coarse-to-fine point-to-plane ICP (open3d, Tukey kernel) of the observed points onto the
    model samples ``target``, at correspondence distances ``distances`` (voxels); X_CO."""
    T = np.linalg.inv(X_CO)
    for d in distances:
        distance = d * voxel
        result = _reg.registration_icp(
            observed,
            target,
            distance,
            T,
            _reg.TransformationEstimationPointToPlane(_reg.TukeyLoss(k=distance)),
            _reg.ICPConvergenceCriteria(max_iteration=config.icp_max_iterations),
        )
        T = np.asarray(result.transformation).copy()
    return np.linalg.inv(T)


def _similarity_icp(observed, model, X_CO, scale, voxel, config) -> tuple[np.ndarray, float]:
    """Alternates a similarity ICP step (Umeyama, open3d point-to-point ICP with scaling) and
    point-to-plane ICP at fixed scale; returns (X_CO, scale)."""
    fine = config.icp_distances_voxels[-1:]
    for _ in range(config.scale_alternations):
        result = _reg.registration_icp(
            observed,
            model.cloud(scale),
            2.0 * fine[0] * voxel,
            np.linalg.inv(X_CO),
            _reg.TransformationEstimationPointToPoint(with_scaling=True),
            _reg.ICPConvergenceCriteria(max_iteration=config.icp_max_iterations),
        )
        T = np.asarray(result.transformation)
        c = float(np.cbrt(np.linalg.det(T[:3, :3])))
        if not (math.isfinite(c) and c > 0):
            break
        # p_Ms = c R p_C + t with p_Ms = scale * p_O, so p_C = (scale / c) R^T p_O - R^T t / c
        R, t = T[:3, :3] / c, T[:3, 3]
        new_scale = float(np.clip(scale / c, config.scale_min, config.scale_max))
        X_CO = np.eye(4)
        X_CO[:3, :3], X_CO[:3, 3] = R.T, -R.T @ t / c
        X_CO = _icp(observed, model.cloud(new_scale), X_CO, voxel, config, fine)
        converged = abs(new_scale / scale - 1.0) < 1e-4
        scale = new_scale
        if converged:
            break
    return X_CO, scale


def _rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The least rotation taking unit vector a to unit vector b (identity if they are parallel;
    a half turn about an axis normal to a if they are opposite)."""
    axis = np.cross(a, b)
    sin, cos = float(np.linalg.norm(axis)), float(np.clip(a @ b, -1.0, 1.0))
    if sin < 1e-9:
        if cos > 0:
            return np.eye(3)
        axis = np.cross(a, [1.0, 0.0, 0.0])
        if np.linalg.norm(axis) < 1e-6:
            axis = np.cross(a, [0.0, 1.0, 0.0])
        sin = float(np.linalg.norm(axis))
    return RotationMatrix(AngleAxis(math.atan2(sin, cos), axis / sin)).matrix()


def _upright_refine(
    points, model, X_CO, scale, plane, distances_m, *, estimate_scale=False, config
) -> tuple[np.ndarray, float]:
    """X_CO turned about the model's centroid so that O's z axis is the normal of ``plane``
    (the table, (a, b, c, d)), then refined by point-to-plane ICP with only the translation,
    the yaw about the normal and, when ``estimate_scale``, the scale free: scipy's
    ``least_squares`` (soft-L1 loss) on the residuals to the nearest model samples, recomputed
    a few times per correspondence distance in ``distances_m``, plus one residual holding the
    mesh's lowest point on the table (weighted as config.support_weight of the points): the
    object rests on it. Returns (X_CO, scale)."""
    normal, d_plane = plane[:3], plane[3]
    R0, p0 = X_CO[:3, :3], X_CO[:3, 3]
    c_C = R0 @ (scale * model.centroid) + p0
    R1 = _rotation_between(R0[:, 2], normal) @ R0
    K = np.array(
        [[0, -normal[2], normal[1]], [normal[2], 0, -normal[0]], [-normal[1], normal[0], 0]]
    )

    def pose(x):
        Rn = np.eye(3) + math.sin(x[3]) * K + (1 - math.cos(x[3])) * K @ K
        R = Rn @ R1
        s = scale * math.exp(x[4]) if estimate_scale else scale
        return R, c_C + x[:3] - R @ (s * model.centroid), s

    x = np.zeros(5 if estimate_scale else 4)
    for distance in distances_m:
        for _ in range(config.upright_iterations):
            R, p, s = pose(x)
            d, j = model.tree.query((points - p) @ R / s)
            near = s * d <= distance
            if np.count_nonzero(near) < 10:
                break
            # r = n_C . (p_C - q_C) = n_O . R^T (p_C - c_C - t) - s n_O . (q_O - c_O)
            n_O, p_C = model.normals[j[near]], points[near]
            offset = np.sum(n_O * (model.points[j[near]] - model.centroid), axis=1)

            # support: the lowest point's height above the table, n . p_C(lowest) + d, is
            # n . (c_C + t) + s (z_min - c_O,z) + d since O's z axis is n
            weight = math.sqrt(config.support_weight * len(p_C))

            def residuals(x, n_O=n_O, p_C=p_C, offset=offset, weight=weight):
                R, _, s = pose(x)
                r = np.sum((n_O @ R.T) * (p_C - c_C - x[:3]), axis=1) - s * offset
                support = normal @ (c_C + x[:3]) + s * (model.z_min - model.centroid[2]) + d_plane
                return np.append(r, weight * support)

            def jacobian(x, n_O=n_O, p_C=p_C, offset=offset, weight=weight):
                R, _, s = pose(x)
                n_C, w = n_O @ R.T, p_C - c_C - x[:3]
                columns = [-n_C, -np.sum(n_C * np.cross(normal, w), axis=1)[:, None]]
                support = [weight * normal, [0.0]]
                if estimate_scale:
                    columns.append(-s * offset[:, None])
                    support.append([weight * s * (model.z_min - model.centroid[2])])
                return np.vstack([np.hstack(columns), np.concatenate(support)])

            # a few robust trust-region steps per correspondence update; x_scale: the typical
            # step (the correspondence distance; 0.1 rad of yaw, 10 % of scale)
            x_new = least_squares(
                residuals,
                x,
                jac=jacobian,
                loss="soft_l1",
                f_scale=0.5 * distance,
                x_scale=np.array([distance] * 3 + [0.1, 0.1])[: len(x)],
                max_nfev=config.upright_evaluations,
            ).x
            step, x = np.abs(x_new - x), x_new
            if np.all(step[:3] < 2e-5) and np.all(step[3:] < 2e-4):
                break
    R, p, s = pose(x)
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, p
    return X, float(np.clip(s, config.scale_min, config.scale_max))


def _at_most(pc: o3d.geometry.PointCloud, n: int) -> o3d.geometry.PointCloud:
    """Every k-th point, so that at most about n are left (deterministic)."""
    k = math.ceil(len(pc.points) / n)
    return pc.uniform_down_sample(k) if k > 1 else pc


@dc.dataclass
class _Hypothesis:
    X_CO: np.ndarray
    scale: float
    upright: bool
    cost: float = math.inf


class _Refiner:
    """Refines hypotheses of both families: free (6 DOF, open3d ICP; similarity ICP for the
    scale) and upright (translation and yaw on the table, ``_upright_refine``)."""

    def __init__(self, observed, model, comparer, voxel, plane, config):
        self.model, self.comparer, self.voxel, self.config = model, comparer, voxel, config
        self.plane = plane
        # clouds: voxel and half-voxel subsamples for hypotheses, all points for the winner
        self.clouds = {
            "coarse": _at_most(observed.voxel_down_sample(voxel), config.coarse_points),
            "fine": _at_most(observed.voxel_down_sample(0.5 * voxel), config.fine_points),
            "all": observed,
        }
        self.points = {k: np.asarray(c.points) for k, c in self.clouds.items()}
        self._targets = {}

    def _target(self, scale, voxel):
        key = (scale, voxel)
        if key not in self._targets:
            if len(self._targets) >= 4:  # the scale search makes a new scale at every step
                self._targets.clear()
            self._targets[key] = self.model.cloud(scale, voxel)
        return self._targets[key]

    def refine(self, h: _Hypothesis, stages: list[float], cloud: str) -> _Hypothesis:
        """ICP at fixed scale at the correspondence distances ``stages`` (voxels)."""
        if h.upright:
            distances = [d * self.voxel for d in stages]
            X, s = _upright_refine(
                self.points[cloud],
                self.model,
                h.X_CO,
                h.scale,
                self.plane,
                distances,
                config=self.config,
            )
        else:
            # the model at the voxel for the coarse stages, all samples for the fine one
            target = self._target(h.scale, self.voxel if cloud == "coarse" else 0.0)
            X, s = (
                _icp(self.clouds[cloud], target, h.X_CO, self.voxel, self.config, stages),
                h.scale,
            )
        return self.score(_Hypothesis(X, s, h.upright))

    def refine_scale(self, h: _Hypothesis, cloud: str) -> _Hypothesis:
        """Pose and scale together: similarity ICP (free) or ``_upright_refine`` with scale."""
        config = self.config
        if h.upright:
            distances = [d * self.voxel for d in config.icp_distances_voxels[-2:]]
            X, s = _upright_refine(
                self.points[cloud],
                self.model,
                h.X_CO,
                h.scale,
                self.plane,
                distances,
                estimate_scale=True,
                config=config,
            )
        else:
            X, s = _similarity_icp(
                self.clouds[cloud], self.model, h.X_CO, h.scale, self.voxel, config
            )
        h = self.score(_Hypothesis(X, s, h.upright))
        # the free family's point-to-plane fit leaves a box seen on three faces free to trade
        # scale for translation; its silhouette (the rendered score) is not (the upright family
        # has the table)
        search = config.scale_search_evaluations >= 2 and config.scale_search_fraction > 0
        if search and not h.upright:
            h = self._golden_scale(h, cloud)
        return h

    def _golden_scale(self, h: _Hypothesis, cloud: str) -> _Hypothesis:
        """1-D golden-section search of the scale around h.scale minimising the rendered-depth
        score, with ICP at fixed scale at each one."""
        config, fine = self.config, self.config.icp_distances_voxels[-1:]
        tried = [h]

        def evaluate(log_s):
            s = float(np.clip(math.exp(log_s), config.scale_min, config.scale_max))
            X = h.X_CO.copy()  # the pose follows the scale about the model's centroid
            X[:3, 3] += X[:3, :3] @ ((h.scale - s) * self.model.centroid)
            tried.append(self.refine(_Hypothesis(X, s, h.upright), fine, cloud))
            return tried[-1].cost

        f = config.scale_search_fraction
        lo, hi = math.log(h.scale * (1 - f)), math.log(h.scale * (1 + f))
        g = (math.sqrt(5) - 1) / 2
        a, b = hi - g * (hi - lo), lo + g * (hi - lo)
        fa, fb = evaluate(a), evaluate(b)
        for _ in range(config.scale_search_evaluations - 2):
            if fa < fb:
                hi, b, fb = b, a, fa
                a = hi - g * (hi - lo)
                fa = evaluate(a)
            else:
                lo, a, fa = a, b, fb
                b = lo + g * (hi - lo)
                fb = evaluate(b)
        return min(tried, key=lambda e: e.cost)

    def score(self, h: _Hypothesis) -> _Hypothesis:
        h.cost = self.comparer.score(h.X_CO, h.scale)[0]
        return h


def _distinct(hypotheses, n_fold, translation_m=0.003, angle_deg=3.0) -> list:
    """The hypotheses less any near-identical (modulo symmetry) to an earlier one."""
    symmetry = {0: "continuous", 1: "none"}.get(n_fold, f"n-fold:{n_fold}")
    kept = []
    for h in hypotheses:
        same = any(
            abs(h.scale / k.scale - 1) <= 0.01
            and all(
                e <= lim
                for e, lim in zip(
                    pose_error(h.X_CO, k.X_CO, symmetry=symmetry),
                    (translation_m, angle_deg),
                    strict=True,
                )
            )
            for k in kept
        )
        if not same:
            kept.append(h)
    return kept


# ----------------------------------------------------------------------------------------------
# The estimator


def estimate_object_pose(
    *,
    depth: np.ndarray,
    intrinsics: CameraIntrinsics,
    mesh,
    mask: np.ndarray | None = None,
    symmetry: str = "none",
    estimate_scale: bool = False,
    config: PoseEstimationConfig | None = None,
) -> ObjectPoseEstimate:
    """Estimates the pose X_CO of ``mesh`` (a trimesh.Trimesh or a path trimesh reads; its own
    frame is O) seen in ``depth`` (m, height x width, 0 = invalid), and its metric scale when
    ``estimate_scale`` (module docstring).

    Args:
        mask: the object's pixels (bool, height x width); without one the object is the cluster
            above the table nearest the image centre.
        symmetry: the object's rotational symmetry about O's z axis ("none", "continuous",
            "n-fold:<n>"); it limits the upright yaws tried (the result is one of the
            equivalent poses).

    Raises:
        ValueError: for a depth image or mask that does not match the intrinsics, NaN or
            infinite depth, an empty or all-invalid depth image, an object not in view (no
            points after segmentation), a mesh with no faces or non-finite vertices, an
            invalid symmetry or config.
        FileNotFoundError: for a mesh path that does not exist.
    """
    config = PoseEstimationConfig() if config is None else config
    config.validate()
    if not config.deterministic:
        return _estimate(depth, intrinsics, mesh, mask, symmetry, estimate_scale, config)
    threads = o3d.utility.get_max_threads()
    o3d.utility.set_max_threads(1)
    try:
        return _estimate(depth, intrinsics, mesh, mask, symmetry, estimate_scale, config)
    finally:
        o3d.utility.set_max_threads(threads)


def _estimate(depth, intrinsics, mesh, mask, symmetry, estimate_scale, config):
    timings: dict[str, float] = {}
    clock = time.perf_counter()
    start = clock

    def lap(name):
        nonlocal clock
        now = time.perf_counter()
        timings[name] = timings.get(name, 0.0) + now - clock
        clock = now

    n_fold = _symmetry_order(symmetry)
    depth = check_depth(depth, intrinsics=intrinsics)
    if mask is not None:
        intrinsics.check_image(np.asarray(mask), "mask")
        if np.asarray(mask).ndim != 2:
            raise ValueError(f"mask must be a 2-D image, not shape {np.shape(mask)}")
    mesh = _load_mesh(mesh)
    points, pixels = _back_project(depth, intrinsics)
    lap("back_project")

    obj_points, obj_pixels, plane = _segment(points, pixels, mask, intrinsics, config)
    observed = _cloud(obj_points)
    if len(obj_points) >= config.outlier_neighbors + 1:
        observed, kept = observed.remove_statistical_outlier(
            nb_neighbors=config.outlier_neighbors, std_ratio=config.outlier_std_ratio
        )
        obj_pixels = obj_pixels[np.asarray(kept, int)]
    if len(observed.points) < config.min_object_points:
        raise ValueError(
            f"object not in view: only {len(observed.points)} object points after segmentation "
            f"(at least {config.min_object_points} needed)"
        )
    obj_points = np.asarray(observed.points)
    lap("segment")

    model = _MeshModel(mesh, config)
    lap("mesh_sampling")

    scale_initial = 1.0
    if estimate_scale:
        scale_initial = _obb_extent(obj_points) / model.obb_extent()
        if not math.isfinite(scale_initial) or scale_initial <= 0:
            raise ValueError("the observed object has no extent: its scale cannot be guessed")
        scale_initial = float(np.clip(scale_initial, config.scale_min, config.scale_max))
    scale = scale_initial
    voxel = _voxel(model, scale, config)
    lap("scale_initial")

    observed.estimate_normals(
        o3d.geometry.KDTreeSearchParamHybrid(radius=config.normal_radius_voxels * voxel, max_nn=30)
    )
    observed.orient_normals_towards_camera_location(np.zeros(3))
    upright = plane is not None and config.upright_prior
    hypotheses = [
        _Hypothesis(X, scale, False)
        for X in _ransac_hypotheses(observed, model, scale, voxel, config)
    ]
    if upright:
        hypotheses += [
            _Hypothesis(X, scale, True)
            for X in _upright_hypotheses(obj_points, plane, model, scale, n_fold, config)
        ]
    if config.rotation_grid:
        hypotheses += [
            _Hypothesis(X, scale, False) for X in _grid_hypotheses(obj_points, model, scale)
        ]
    if not hypotheses:
        raise ValueError("no pose hypothesis: global registration found no match")
    num_hypotheses = len(hypotheses)
    lap("global_registration")

    # Every hypothesis gets the first coarse ICP stage on a voxel subsample and is scored; the
    # best distinct ones of each family the other coarse stages, the best few of those the fine
    # stage on a half-voxel subsample; the winners the fine stage on all points.
    tau = config.inlier_distance_m
    comparer = _DepthComparer(depth, obj_pixels, intrinsics, model, tau)
    refiner = _Refiner(observed, model, comparer, voxel, plane, config)
    stages = config.icp_distances_voxels

    def best_of(family, n=config.refine_hypotheses):
        ranked = sorted((h for h in hypotheses if h.upright == family), key=lambda h: h.cost)
        return _distinct(ranked, n_fold)[:n]

    # all hypotheses get the first stage, the best of each family the other coarse stages
    hypotheses = [refiner.refine(h, stages[:1], "coarse") for h in hypotheses]
    hypotheses = [
        refiner.refine(h, stages[1:-1], "coarse")
        for family in (False, True)
        for h in best_of(family, 2 * config.refine_hypotheses)
    ]
    if upright:
        # the best free hypotheses stood upright (a box found upside down, an egg rolled about
        # its axis: geometrically as good, and the table says which is right)
        hypotheses += [
            refiner.refine(_Hypothesis(h.X_CO, h.scale, True), stages[-2:-1], "coarse")
            for h in best_of(False)
        ]
    hypotheses = [refiner.refine(h, stages[-1:], "fine") for h in best_of(False) + best_of(True)]
    lap("icp")

    if estimate_scale:
        # the best few of each family, but not of a family scoring over scale_family_ratio
        # times worse than the other
        best_cost = min(h.cost for h in hypotheses)
        rescaled = []
        for family in (False, True):
            ranked = sorted((h for h in hypotheses if h.upright == family), key=lambda h: h.cost)
            if ranked and ranked[0].cost <= config.scale_family_ratio * best_cost:
                rescaled += [
                    refiner.refine_scale(h, "fine") for h in ranked[: config.scale_hypotheses]
                ]
        hypotheses = rescaled
        lap("scale")

    # the best of each family on all points; the lowest score wins, but an upright one within
    # tie_tolerance of it wins over a free one
    finalists = [
        refiner.refine(min(family, key=lambda h: h.cost), stages[-1:], "all")
        for family in (
            [h for h in hypotheses if not h.upright],
            [h for h in hypotheses if h.upright],
        )
        if family
    ]
    best = min(finalists, key=lambda h: h.cost)
    if finalists[-1].upright and finalists[-1].cost <= best.cost * (1 + config.tie_tolerance):
        best = finalists[-1]
    X_CO, scale, cost = best.X_CO, best.scale, best.cost
    lap("select")

    # final fit quality: observed points against the model surface samples
    R, p = X_CO[:3, :3], X_CO[:3, 3]
    p_O = (obj_points - p) @ R / scale
    distance = scale * model.tree.query(p_O)[0]
    inliers = distance <= tau
    fitness = float(np.mean(inliers))
    rmse = float(np.sqrt(np.mean(distance[inliers] ** 2))) if inliers.any() else math.inf
    _, coverage = comparer.score(X_CO, scale)
    lap("final_score")
    timings["total"] = time.perf_counter() - start
    return ObjectPoseEstimate(
        X_CO=RigidTransform(RotationMatrix.ProjectToRotationMatrix(R), p),
        scale=float(scale),
        scale_initial=float(scale_initial),
        fitness=fitness,
        inlier_rmse_m=rmse,
        model_coverage=coverage,
        score=float(cost),
        num_points=len(obj_points),
        num_hypotheses=num_hypotheses,
        table_plane_C=None if plane is None else [float(v) for v in plane],
        upright=best.upright,
        symmetry=symmetry,
        timings_s=timings,
    )


# ----------------------------------------------------------------------------------------------
# A mesh when none is given


def approximate_mesh_from_depth(
    *,
    points: np.ndarray,
    method: str = "hull",
    table_plane: np.ndarray | list[float] | None = None,
    poisson_depth: int = 7,
) -> trimesh.Trimesh:
    """An APPROXIMATE closed mesh of an object from its observed points (m, (N, 3), e.g. the
    camera-frame points of its mask), for when no mesh is given: only the visible surface was
    measured, the rest is guessed.

    ``method``: "hull" (default), the convex hull of the points; with ``table_plane``
    ((a, b, c, d) as in ``ObjectPoseEstimate.table_plane_C``) the points are also projected
    onto the table first, so the hull reaches down to it (the hidden back and underside are
    completed as the hull's faces). "poisson": open3d's screened Poisson reconstruction of the
    visible surface (smooth but it extrapolates the unseen side; density-trimmed).

    The mesh's ``metadata`` holds ``approximate = True`` and ``method``; it is in the frame of
    the points.

    Raises:
        ValueError: for fewer than 4 points, non-finite points, or points too flat for a hull.
    """
    points = np.asarray(points, float)
    if points.ndim != 2 or points.shape[1] != 3:
        raise ValueError(f"points must be an (N, 3) array, not shape {points.shape}")
    if len(points) < 4:
        raise ValueError(f"{len(points)} points are too few for a mesh (at least 4)")
    if not np.all(np.isfinite(points)):
        raise ValueError("points have NaN or infinite values")
    if table_plane is not None:
        plane = np.asarray(table_plane, float)
        if plane.shape != (4,) or not np.all(np.isfinite(plane)):
            raise ValueError("table_plane must be 4 finite numbers (a, b, c, d)")
        plane = plane / np.linalg.norm(plane[:3])
        heights = points @ plane[:3] + plane[3]
        points = np.vstack([points, points - np.outer(heights, plane[:3])])
    if method == "hull":
        try:
            mesh = trimesh.convex.convex_hull(points)
        except Exception as e:  # noqa: BLE001 - qhull's errors; rethrown with the cause
            raise ValueError(f"the points are degenerate (coplanar?): no convex hull: {e}") from e
        if len(mesh.faces) == 0 or mesh.volume <= 0:
            raise ValueError("the points are degenerate (coplanar?): their hull has no volume")
    elif method == "poisson":
        pc = _cloud(points)
        extent = float(np.max(np.ptp(points, axis=0)))
        pc.estimate_normals(
            o3d.geometry.KDTreeSearchParamHybrid(radius=max(extent / 20, 1e-3), max_nn=30)
        )
        pc.orient_normals_towards_camera_location(np.zeros(3))
        o3d_mesh, densities = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
            pc, depth=poisson_depth
        )
        densities = np.asarray(densities)
        o3d_mesh.remove_vertices_by_mask(densities < np.quantile(densities, 0.05))
        mesh = trimesh.Trimesh(
            vertices=np.asarray(o3d_mesh.vertices), faces=np.asarray(o3d_mesh.triangles)
        )
        if len(mesh.faces) == 0:
            raise ValueError("Poisson reconstruction made no surface from the points")
    else:
        raise ValueError(f"method {method!r} is not 'hull' or 'poisson'")
    mesh.metadata["approximate"] = True
    mesh.metadata["method"] = method
    return mesh
