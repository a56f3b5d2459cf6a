"""Pinhole depth-camera intrinsics, depth images and back-projection to camera-frame points.

``CameraIntrinsics`` holds the fields of the official OmniDexGrasp ``camera.yaml`` (fx, fy,
ppx, ppy, width, height; pixels) plus ``depth_scale`` (metres per depth unit; 0.001, the
librealsense default for D400 cameras, shared/reference/models_and_hardware.md section 6).
It is read from JSON or YAML (``load_intrinsics``) or made from a Drake ``CameraConfig``
(``from_camera_config``). ``load_depth_png`` reads a 16-bit depth PNG to metres and
``depth_to_points`` back-projects a depth image to points in the camera frame C.

Conventions: Drake's camera frame and librealsense's agree: +z forward (the optical axis),
+x right, +y down; pixel (u, v) = (column, row) with integer coordinates at pixel centres, so
p_C = ((u - ppx) z / fx, (v - ppy) z / fy, z). A depth of 0 means "no measurement".
"""

# No `from __future__ import annotations` here: pydrake's yaml_load_typed reads the dataclass
# annotations at run time.

import dataclasses as dc
import json
import math
import numbers
from pathlib import Path

import numpy as np

# The official camera.yaml also carries these (the GSAM text prompt and the grasp intention,
# shared/reference/pipeline_and_evaluation.md section 1.3), and librealsense dumps carry the
# distortion model; they are not intrinsics and are ignored.
_IGNORED_KEYS = frozenset({"obj_description", "grasp_intention", "model", "coeffs"})
_REQUIRED_KEYS = ("fx", "fy", "ppx", "ppy", "width", "height")


@dc.dataclass(kw_only=True)
class CameraIntrinsics:
    """A pinhole depth camera (module docstring); pixels, and metres per depth unit."""

    # Focal lengths (pixels).
    fx: float = 0.0
    fy: float = 0.0
    # Principal point (pixels; integer coordinates at pixel centres).
    ppx: float = 0.0
    ppy: float = 0.0
    # Image size (pixels).
    width: int = 0
    height: int = 0
    # Metres per unit of a 16-bit depth image (0.001: millimetres, the D400 default).
    depth_scale: float = 0.001

    def validate(self) -> None:
        """Raises ValueError naming every invalid field."""
        problems = []
        for name in ("fx", "fy", "depth_scale"):
            v = getattr(self, name)
            if not (isinstance(v, numbers.Real) and math.isfinite(v) and v > 0):
                problems.append(f"{name} must be a positive finite number, not {v!r}")
        for name in ("width", "height"):
            v = getattr(self, name)
            if not (isinstance(v, numbers.Integral) and not isinstance(v, bool) and v > 0):
                problems.append(f"{name} must be a positive integer, not {v!r}")
        for name in ("ppx", "ppy"):
            v = getattr(self, name)
            if not (isinstance(v, numbers.Real) and math.isfinite(v)):
                problems.append(f"{name} must be a finite number, not {v!r}")
        if problems:
            raise ValueError("invalid camera intrinsics: " + "; ".join(problems))

    def check_image(self, image: np.ndarray, what: str = "depth image") -> None:
        """Raises ValueError unless ``image`` is height x width (x channels)."""
        shape = np.shape(image)
        if len(shape) < 2 or tuple(shape[:2]) != (self.height, self.width):
            raise ValueError(
                f"{what} is {'x'.join(map(str, shape))} but the intrinsics are "
                f"{self.width}x{self.height} (width x height): expected shape "
                f"({self.height}, {self.width})"
            )

    def K(self) -> np.ndarray:
        """The 3x3 camera matrix."""
        return np.array([[self.fx, 0.0, self.ppx], [0.0, self.fy, self.ppy], [0.0, 0.0, 1.0]])


def load_intrinsics(path: str | Path) -> CameraIntrinsics:
    """Reads intrinsics from a JSON (``.json``) or YAML (``.yaml``/``.yml``) file.

    The file is a mapping with fx, fy, ppx, ppy, width, height (required) and depth_scale
    (optional, default 0.001; also accepted nested as ``scale: {depth_scale: ...}``). The
    official camera.yaml's obj_description and grasp_intention are ignored.

    Raises:
        FileNotFoundError: if the file does not exist.
        ValueError: for an unreadable file, a missing, unknown or invalid field.
    """
    path = Path(path).expanduser()
    if not path.is_file():
        raise FileNotFoundError(f"intrinsics file {str(path)!r} does not exist")
    text = path.read_text()
    suffix = path.suffix.lower()
    try:
        if suffix == ".json":
            data = json.loads(text)
        elif suffix in (".yaml", ".yml"):
            import yaml

            data = yaml.safe_load(text)
        else:
            raise ValueError(f"unknown suffix {suffix!r} (use .json, .yaml or .yml)")
    except ValueError as e:
        raise ValueError(f"intrinsics file {str(path)!r} cannot be read: {e}") from e
    except Exception as e:  # noqa: BLE001 - yaml's errors; rethrown with the path
        raise ValueError(f"intrinsics file {str(path)!r} cannot be read: {e}") from e
    if not isinstance(data, dict):
        raise ValueError(f"intrinsics file {str(path)!r} must hold a mapping, not {data!r:.60}")
    data = dict(data)
    scale = data.pop("scale", None)
    if isinstance(scale, dict) and "depth_scale" in scale and "depth_scale" not in data:
        data["depth_scale"] = scale["depth_scale"]
    missing = [k for k in _REQUIRED_KEYS if k not in data]
    fields = {f.name for f in dc.fields(CameraIntrinsics)}
    unknown = sorted(set(data) - fields - _IGNORED_KEYS)
    if missing or unknown:
        problems = []
        if missing:
            problems.append(f"missing {missing}")
        if unknown:
            problems.append(f"unknown keys {unknown}")
        raise ValueError(
            f"intrinsics file {str(path)!r}: {'; '.join(problems)} (fields: {sorted(fields)})"
        )
    values = {k: data[k] for k in fields if k in data}
    for k in ("width", "height"):
        if isinstance(values[k], float) and values[k].is_integer():
            values[k] = int(values[k])
    intrinsics = CameraIntrinsics(**values)
    try:
        intrinsics.validate()
    except ValueError as e:
        raise ValueError(f"intrinsics file {str(path)!r}: {e}") from e
    return intrinsics


def from_camera_config(
    config, *, depth_scale: float = 0.001, render_half_pixel: bool = True
) -> CameraIntrinsics:
    """The intrinsics of the images a ``pydrake.systems.sensors.CameraConfig`` renders (its
    depth and colour cameras share them).

    ``render_half_pixel``: Drake's ``CameraInfo`` documents pixel (0, 0)'s centre at
    (u, v) = (0, 0), but ``RenderEngineVtk`` (Drake 1.51) casts pixel (u, v) through
    (u + 0.5, v + 0.5): fitting the depth of a tilted plane rendered with center_x = 320.2,
    330 or 319.5 gives a principal point 0.5 px lower in both axes (to 1e-4 px;
    tests/test_perception_pose.py checks it). With True (default) ppx, ppy = center - 0.5, so
    that back-projecting a rendered image is exact; False gives the config's numbers.
    """
    ppx, ppy = config.principal_point()
    offset = 0.5 if render_half_pixel else 0.0
    intrinsics = CameraIntrinsics(
        fx=float(config.focal_x()),
        fy=float(config.focal_y()),
        ppx=float(ppx) - offset,
        ppy=float(ppy) - offset,
        width=int(config.width),
        height=int(config.height),
        depth_scale=depth_scale,
    )
    intrinsics.validate()
    return intrinsics


def load_depth_png(path: str | Path, *, intrinsics: CameraIntrinsics) -> np.ndarray:
    """Reads a single-channel 16-bit depth PNG to metres (value x depth_scale; 0 = invalid).

    Raises:
        FileNotFoundError: if the file does not exist.
        ValueError: if it is not a readable 16-bit single-channel image of the intrinsics' size.
    """
    import cv2

    intrinsics.validate()
    path = Path(path).expanduser()
    if not path.is_file():
        raise FileNotFoundError(f"depth image {str(path)!r} does not exist")
    image = cv2.imread(str(path), cv2.IMREAD_ANYDEPTH | cv2.IMREAD_UNCHANGED)
    if image is None:
        raise ValueError(f"depth image {str(path)!r} cannot be read as an image")
    if image.ndim != 2:
        raise ValueError(
            f"depth image {str(path)!r} has {image.shape[2]} channels; a depth PNG has one"
        )
    if image.dtype != np.uint16:
        raise ValueError(
            f"depth image {str(path)!r} is {image.dtype}, not 16-bit: a depth PNG holds uint16 "
            "depth units"
        )
    intrinsics.check_image(image, f"depth image {str(path)!r}")
    return image.astype(np.float64) * intrinsics.depth_scale


def check_depth(depth: np.ndarray, *, intrinsics: CameraIntrinsics) -> np.ndarray:
    """Returns ``depth`` as a float64 array after checking it (m, 0 = invalid).

    Raises:
        ValueError: for a wrong shape, NaN, infinite or negative values, or no valid pixel.
    """
    intrinsics.validate()
    depth = np.asarray(depth)
    if depth.ndim == 3 and depth.shape[2] == 1:
        depth = depth[:, :, 0]
    if depth.ndim != 2:
        raise ValueError(f"depth must be a 2-D image, not an array of shape {depth.shape}")
    intrinsics.check_image(depth)
    if not np.issubdtype(depth.dtype, np.number) or np.issubdtype(depth.dtype, np.complexfloating):
        raise ValueError(f"depth must be a real-valued image, not {depth.dtype}")
    depth = depth.astype(np.float64, copy=False)
    bad = ~np.isfinite(depth)
    if bad.any():
        raise ValueError(
            f"depth has {int(bad.sum())} NaN or infinite pixels; mark missing depth with 0 "
            "(Drake renders 'too far' as +inf: np.where(np.isfinite(d), d, 0))"
        )
    if (depth < 0).any():
        raise ValueError(f"depth has {int((depth < 0).sum())} negative pixels")
    if not (depth > 0).any():
        raise ValueError("depth has no valid pixel (it is empty or all 0)")
    return depth


def depth_to_points(
    depth: np.ndarray, intrinsics: CameraIntrinsics, mask: np.ndarray | None = None
) -> np.ndarray:
    """Back-projects the valid (> 0) pixels of ``depth`` (m), those in ``mask`` if given, to an
    (N, 3) array of points p_C in the camera frame (module docstring), row-major pixel order.

    Raises:
        ValueError: for a depth image or mask that does not match the intrinsics, NaN or
            infinite depth, or no valid pixel (in the mask).
    """
    points, _ = _back_project(depth, intrinsics, mask)
    return points


def _back_project(depth, intrinsics, mask=None) -> tuple[np.ndarray, np.ndarray]:
    """``depth_to_points`` that also returns the (N, 2) pixel (row, column) of each point."""
    depth = check_depth(depth, intrinsics=intrinsics)
    valid = depth > 0
    if mask is not None:
        mask = np.asarray(mask)
        intrinsics.check_image(mask, "mask")
        if mask.ndim != 2:
            raise ValueError(f"mask must be a 2-D image, not an array of shape {mask.shape}")
        valid &= mask.astype(bool)
        if not valid.any():
            raise ValueError(
                f"no valid depth inside the mask ({int(mask.astype(bool).sum())} mask pixels)"
            )
    v, u = np.nonzero(valid)
    z = depth[v, u]
    points = np.column_stack(
        [(u - intrinsics.ppx) * z / intrinsics.fx, (v - intrinsics.ppy) * z / intrinsics.fy, z]
    )
    return points, np.column_stack([v, u])
