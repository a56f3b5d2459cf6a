"""RGB-D frame sources for the station's ``<camera>.*`` ports: an Intel RealSense D455 through
pyrealsense2 (``RealSenseCamera``) and frames recorded to an NPZ file (``RecordedFrames``).

Both have the same interface, ``open()`` / ``read() -> CameraFrame`` / ``close()`` (and are
context managers), and ``CameraDriverSystem`` (``camera_driver``) puts either behind the ports.
A ``CameraFrame`` holds RGB (H×W×3 uint8), depth (H×W float32 metres, 0 = no data, the
convention of ``perception.camera``) and the ``CameraIntrinsics`` of the depth image.

``RealSenseCamera`` imports ``pyrealsense2`` only when it opens (``pip install pyrealsense2``;
``REALSENSE_INSTALL``). It streams colour (rgb8) and depth (z16), aligns the depth to the
colour camera (``rs.align``) so that one set of intrinsics serves both images, converts depth
units to metres with the depth sensor's ``get_depth_scale()`` and reads the intrinsics from
the device's stream profile: every unit's factory calibration differs
(shared/reference/models_and_hardware.md §6). Written from the pyrealsense2 API; no camera was
available to run it against (tests use a stand-in of the module).

A recording (``save_recorded_frames``, ``record_frames_from_scenario`` for the simulated scene)
is an NPZ file with the arrays::

    rgb          (N, H, W, 3) uint8
    depth        (N, H, W)    float32, metres (0 = no data)
    K            (3, 3)       pinhole camera matrix [[fx, 0, ppx], [0, fy, ppy], [0, 0, 1]]
    times        (N,)         seconds, non-decreasing
    X_WC         (4, 4)       optional: the camera's pose in the world
    depth_scale  ()           optional: metres per depth unit of the camera (0.001)
"""

# No `from __future__ import annotations` here: pydrake's yaml_load_typed reads the dataclass
# annotations at run time.

import dataclasses as dc
import importlib
import math
import typing
import zipfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from pydrake.math import RigidTransform

from omnidex_drake.perception.camera import CameraIntrinsics

if typing.TYPE_CHECKING:
    from omnidex_drake.station.scenario import Scenario

REALSENSE_INSTALL = (
    "The Intel RealSense SDK's Python module pyrealsense2 is not installed: run "
    "`pip install pyrealsense2` (wheels for x86-64 Linux, Windows and macOS bundle Intel's "
    "librealsense; on a Jetson / aarch64 build librealsense with its Python bindings, "
    "github.com/IntelRealSense/librealsense). On Linux install Intel's udev rules "
    "(librealsense's scripts/setup_udev_rules.sh) to open the camera without root. Connect the "
    "D455 to a USB 3 port with a USB 3 cable: on USB 2 it offers only low resolutions and "
    "frame rates."
)


class CameraError(RuntimeError):
    """A camera or recording that cannot deliver frames; the message names it and the problem."""


@dc.dataclass(frozen=True, kw_only=True, eq=False)
class CameraFrame:
    """One RGB-D frame (module docstring); frames compare by identity."""

    # H×W×3 uint8 RGB.
    rgb: np.ndarray
    # H×W float32 depth (m); 0 = no data.
    depth: np.ndarray
    # The depth image's intrinsics (with aligned depth, also the RGB image's); depth_scale is
    # the camera's metres per depth unit (informative: depth is already in metres).
    intrinsics: CameraIntrinsics
    # Capture time (s): the device's timestamp, or the recording's time of this frame.
    time_s: float
    # Frame number: the device's, or the count of frames a recording has delivered.
    index: int


@dc.dataclass(kw_only=True)
class RealSenseConfig:
    """Which RealSense and how it streams. The defaults are the D455 at 640×480, 30 fps, the
    resolution of the simulated camera (d455_camera_config) and of one unit's factory
    intrinsics (shared/reference/models_and_hardware.md §6: depth up to 1280×720 at 30 fps, RGB
    up to 1280×800 at 30 fps, 90 fps at lower resolutions)."""

    # The device's serial number (as printed by `rs-enumerate-devices`); "" takes the first.
    serial_number: str = ""
    # Image size (pixels) of both streams; 640×480, 848×480 and 1280×720 are D455 modes.
    width: int = 640
    height: int = 480
    # Frame rate of both streams (Hz): 5, 15, 30, 60 (and 90 for depth at low resolutions).
    fps: int = 30
    # Align the depth image to the colour camera (rs.align), so that the RGB and depth pixels
    # correspond and the colour stream's intrinsics serve both. False keeps the depth camera's
    # own image and intrinsics (the RGB is then not registered to it).
    align_depth_to_color: bool = True
    # How long read() waits for a frame (ms) before it raises CameraError.
    timeout_ms: int = 1000
    # Frames discarded after the stream starts, while auto exposure settles (1 s at 30 fps).
    warmup_frames: int = 30
    # Depth beyond this (m) is reported as no data (0); 0 keeps everything. The D455 is
    # specified to 6 m (optimal 0.6-6 m, §6).
    max_depth_m: float = 0.0

    def validate(self) -> None:
        """Raises CameraError naming every invalid field."""
        problems = []
        for name in ("width", "height", "fps", "timeout_ms"):
            v = getattr(self, name)
            if not (isinstance(v, int) and not isinstance(v, bool) and v > 0):
                problems.append(f"{name} must be a positive integer, not {v!r}")
        if not (isinstance(self.warmup_frames, int) and self.warmup_frames >= 0):
            problems.append(f"warmup_frames must be >= 0, not {self.warmup_frames!r}")
        if not (math.isfinite(self.max_depth_m) and self.max_depth_m >= 0):
            problems.append(f"max_depth_m must be >= 0 (0: no limit), not {self.max_depth_m!r}")
        if problems:
            raise CameraError("invalid RealSenseConfig: " + "; ".join(problems))


class RealSenseCamera:
    """A RealSense (D455) through pyrealsense2 (module docstring).

    After ``open()``: ``intrinsics`` (of the frames' depth image), ``color_intrinsics``,
    ``distortion`` (the colour stream's model name and coefficients; the frames are not
    undistorted: the D455's colour distortion is small, §6), ``depth_scale``, ``name`` and
    ``serial_number``.
    """

    def __init__(self, *, config: RealSenseConfig | None = None):
        self.config = config or RealSenseConfig()
        self._pipeline = None
        self._align = None
        self.intrinsics: CameraIntrinsics | None = None
        self.color_intrinsics: CameraIntrinsics | None = None
        self.distortion: tuple[str, tuple[float, ...]] = ("", ())
        self.depth_scale = 0.0
        self.name = ""
        self.serial_number = self.config.serial_number

    def __enter__(self) -> "RealSenseCamera":
        self.open()
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def is_open(self) -> bool:
        return self._pipeline is not None

    def _device_name(self) -> str:
        serial = self.serial_number or "first device"
        return f"RealSense {self.name or 'camera'} ({serial})"

    def open(self) -> None:
        """Starts the streams and reads the device's depth scale and intrinsics.

        Raises:
            CameraError: with ``REALSENSE_INSTALL`` when pyrealsense2 is missing; when no (or
                not the configured) device is connected, the streams cannot start or the
                warm-up frames do not arrive.
        """
        if self.is_open:
            return
        c = self.config
        c.validate()
        try:
            rs = importlib.import_module("pyrealsense2")
        except ImportError as e:
            raise CameraError(REALSENSE_INSTALL) from e
        serials = self._connected_serials(rs)
        if not serials:
            raise CameraError(
                "no RealSense device is connected (check the USB 3 cable and port, and that "
                "`rs-enumerate-devices` lists the camera)"
            )
        if c.serial_number and c.serial_number not in serials:
            raise CameraError(
                f"no RealSense with serial number {c.serial_number!r} is connected; connected: "
                f"{serials}"
            )
        rs_config = rs.config()
        if c.serial_number:
            rs_config.enable_device(c.serial_number)
        rs_config.enable_stream(rs.stream.depth, c.width, c.height, rs.format.z16, c.fps)
        rs_config.enable_stream(rs.stream.color, c.width, c.height, rs.format.rgb8, c.fps)
        pipeline = rs.pipeline()
        try:
            profile = pipeline.start(rs_config)
        except RuntimeError as e:
            raise CameraError(
                f"RealSense {c.serial_number or serials[0]}: cannot start depth z16 and colour "
                f"rgb8 at {c.width}x{c.height} {c.fps} fps: {e} (is the mode one the camera "
                "offers? on USB 2 a D455 offers only low resolutions and rates)"
            ) from e
        try:
            device = profile.get_device()
            self.name = _info(rs, device, "name")
            self.serial_number = _info(rs, device, "serial_number") or c.serial_number
            self.depth_scale = float(device.first_depth_sensor().get_depth_scale())
            if not (math.isfinite(self.depth_scale) and self.depth_scale > 0):
                raise CameraError(
                    f"{self._device_name()}: the depth sensor reports depth scale "
                    f"{self.depth_scale!r}"
                )
            color = profile.get_stream(rs.stream.color).as_video_stream_profile()
            depth = profile.get_stream(rs.stream.depth).as_video_stream_profile()
            color_intr = color.get_intrinsics()
            self.color_intrinsics = _to_intrinsics(color_intr, self.depth_scale)
            self.distortion = (str(color_intr.model), tuple(float(x) for x in color_intr.coeffs))
            if c.align_depth_to_color:
                self.intrinsics = self.color_intrinsics
                self._align = rs.align(rs.stream.color)
            else:
                self.intrinsics = _to_intrinsics(depth.get_intrinsics(), self.depth_scale)
                self._align = None
            for what in (self.color_intrinsics, self.intrinsics):
                try:
                    what.validate()
                except ValueError as e:
                    raise CameraError(f"{self._device_name()}: {e}") from e
            self._pipeline = pipeline
            for _ in range(c.warmup_frames):
                self._wait()
        except BaseException:
            self._pipeline = None
            pipeline.stop()
            raise

    @staticmethod
    def _connected_serials(rs) -> list[str]:
        devices = rs.context().query_devices()
        return [_info(rs, d, "serial_number") for d in devices]

    def close(self) -> None:
        """Stops the streams (does nothing when not open)."""
        if self._pipeline is not None:
            pipeline, self._pipeline = self._pipeline, None
            pipeline.stop()

    def _wait(self):
        try:
            frames = self._pipeline.wait_for_frames(self.config.timeout_ms)
        except RuntimeError as e:
            raise CameraError(
                f"{self._device_name()}: no frame within {self.config.timeout_ms} ms ({e}); "
                "is the camera still connected?"
            ) from e
        if self._align is not None:
            frames = self._align.process(frames)
        return frames

    def read(self) -> CameraFrame:
        """Waits for the next frame set (at most ``timeout_ms``).

        Raises:
            CameraError: when not open, when no frame arrives in time, or when a frame set
                lacks its depth or colour frame or has the wrong size.
        """
        if self._pipeline is None:
            raise CameraError(f"{self._device_name()}: not open (call open() first)")
        frames = self._wait()
        depth_frame, color_frame = frames.get_depth_frame(), frames.get_color_frame()
        if not depth_frame or not color_frame:
            missing = "depth" if not depth_frame else "colour"
            raise CameraError(f"{self._device_name()}: the frame set has no {missing} frame")
        raw = np.asanyarray(depth_frame.get_data())
        rgb = np.array(np.asanyarray(color_frame.get_data()), dtype=np.uint8)
        intr = self.intrinsics
        if raw.shape != (intr.height, intr.width) or rgb.shape != (intr.height, intr.width, 3):
            raise CameraError(
                f"{self._device_name()}: frames of shape depth {raw.shape}, colour {rgb.shape}; "
                f"expected {intr.width}x{intr.height}"
            )
        depth = raw.astype(np.float32) * np.float32(self.depth_scale)
        if self.config.max_depth_m > 0:
            depth[depth > self.config.max_depth_m] = 0.0
        return CameraFrame(
            rgb=rgb,
            depth=depth,
            intrinsics=intr,
            time_s=float(frames.get_timestamp()) / 1000.0,
            index=int(frames.get_frame_number()),
        )


def _info(rs, device, field: str) -> str:
    key = getattr(rs.camera_info, field)
    if hasattr(device, "supports") and not device.supports(key):
        return ""
    return str(device.get_info(key))


def _to_intrinsics(intr, depth_scale: float) -> CameraIntrinsics:
    """librealsense's rs2_intrinsics (pixels; its principal point has pixel centres at
    integers, like ``CameraIntrinsics``) as ``CameraIntrinsics``."""
    return CameraIntrinsics(
        fx=float(intr.fx),
        fy=float(intr.fy),
        ppx=float(intr.ppx),
        ppy=float(intr.ppy),
        width=int(intr.width),
        height=int(intr.height),
        depth_scale=float(depth_scale),
    )


# ---------------------------------------------------------------------------------------------
# Recordings


@dc.dataclass(kw_only=True)
class RecordedFramesConfig:
    """Frames recorded to an NPZ file (module docstring), played back."""

    # The recording (save_recorded_frames writes one).
    path: str = ""
    # At the end of the recording start again from its first frame; False raises CameraError.
    loop: bool = True


_REQUIRED = ("rgb", "depth", "K", "times")
_OPTIONAL = ("X_WC", "depth_scale")


class RecordedFrames:
    """A recording played back frame by frame (the interface of ``RealSenseCamera``).

    After ``open()``: ``intrinsics``, ``X_WC`` (RigidTransform or None), ``num_frames``.
    """

    def __init__(self, *, config: RecordedFramesConfig | None = None):
        self.config = config or RecordedFramesConfig()
        self.intrinsics: CameraIntrinsics | None = None
        self.X_WC: RigidTransform | None = None
        self._rgb = self._depth = self._times = None
        self._memory: dict | None = None  # from_frames: the checked arrays
        self._next = 0  # frames delivered so far

    @classmethod
    def from_frames(
        cls,
        *,
        frames: Sequence[CameraFrame],
        X_WC: RigidTransform | np.ndarray | None = None,
        loop: bool = True,
    ) -> "RecordedFrames":
        """A recording of ``frames`` held in memory (no file; e.g. frames rendered from the
        simulated scene, ``record_frames_from_scenario``), checked as a file is.

        Raises:
            CameraError: as ``save_recorded_frames``.
        """
        source = cls(config=RecordedFramesConfig(path="", loop=loop))
        source._memory = _check_arrays(
            "<in memory>", _frames_to_arrays("<in memory>", frames, X_WC)
        )
        return source

    def __enter__(self) -> "RecordedFrames":
        self.open()
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def is_open(self) -> bool:
        return self._rgb is not None

    @property
    def num_frames(self) -> int:
        return 0 if self._rgb is None else len(self._rgb)

    def open(self) -> None:
        """Loads and checks the recording (``load_recorded_frames``).

        Raises:
            CameraError: for a missing, unreadable or invalid recording, naming the field.
        """
        if self.is_open:
            return
        data = self._memory or load_recorded_frames(self.config.path)
        self._rgb, self._depth, self._times = data["rgb"], data["depth"], data["times"]
        self.intrinsics, self.X_WC = data["intrinsics"], data["X_WC"]
        self._next = 0

    def close(self) -> None:
        self._rgb = self._depth = self._times = None

    def _label(self) -> str:
        return "<in memory>" if self._memory is not None else self.config.path

    def read(self) -> CameraFrame:
        """The next frame of the recording (from the first again at its end with ``loop``).

        Raises:
            CameraError: when not open, or "recording exhausted" at its end without ``loop``.
        """
        if not self.is_open:
            raise CameraError(f"recording {self._label()!r}: not open (call open() first)")
        n = self.num_frames
        if self._next >= n and not self.config.loop:
            raise CameraError(
                f"recording exhausted: all {n} frames of {self._label()!r} were read (set "
                "loop: true to play it again)"
            )
        i = self._next % n
        self._next += 1
        return CameraFrame(
            rgb=self._rgb[i].copy(),
            depth=self._depth[i].copy(),
            intrinsics=self.intrinsics,
            time_s=float(self._times[i]),
            index=self._next - 1,
        )


def _fail(path, message: str) -> typing.NoReturn:
    raise CameraError(f"recording {str(path)!r}: {message}")


def load_recorded_frames(path: str | Path) -> dict:
    """Reads and checks a recording (module docstring). Returns a dict with rgb (N,H,W,3)
    uint8, depth (N,H,W) float32, times (N,) float64, intrinsics (CameraIntrinsics) and X_WC
    (RigidTransform or None).

    Raises:
        CameraError: naming the file and the field: no path, missing or unreadable file,
            missing or unknown key, wrong shape or dtype, frame counts that differ, no frame,
            NaN/inf in K, times or depth, negative depth, an invalid K or X_WC.
    """
    if not str(path):
        raise CameraError("no recording: set RecordedFramesConfig.path to an NPZ file")
    p = Path(path).expanduser()
    if not p.is_file():
        _fail(path, "the file does not exist")
    try:
        loaded = np.load(p, allow_pickle=False)
        if not isinstance(loaded, np.lib.npyio.NpzFile):
            _fail(path, f"cannot be read as an NPZ file: it holds a single {type(loaded).__name__}")
        with loaded as npz:
            arrays = {k: npz[k] for k in npz.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as e:
        _fail(path, f"cannot be read as an NPZ file ({type(e).__name__}: {e})")
    return _check_arrays(path, arrays)


def _check_arrays(path, arrays: dict) -> dict:
    """``load_recorded_frames``'s checks of a recording's arrays (``path`` names it)."""
    missing = [k for k in _REQUIRED if k not in arrays]
    unknown = sorted(set(arrays) - set(_REQUIRED) - set(_OPTIONAL))
    if missing or unknown:
        problems = [f"missing {missing}"] if missing else []
        problems += [f"unknown keys {unknown}"] if unknown else []
        _fail(path, "; ".join(problems) + f" (keys: {list(_REQUIRED + _OPTIONAL)})")
    rgb, depth, K, times = (arrays[k] for k in _REQUIRED)
    if rgb.ndim != 4 or rgb.shape[3] != 3:
        _fail(path, f"rgb must have shape (N, H, W, 3), not {rgb.shape}")
    if rgb.dtype != np.uint8:
        _fail(path, f"rgb must be uint8, not {rgb.dtype}")
    n, h, w = rgb.shape[:3]
    if n == 0:
        _fail(path, "it holds no frame (rgb has N = 0)")
    if depth.ndim != 3:
        _fail(path, f"depth must have shape (N, H, W), not {depth.shape}")
    if depth.dtype not in (np.float32, np.float64):
        _fail(
            path,
            f"depth must be float32 metres, not {depth.dtype} (for 16-bit depth units "
            "multiply by the depth scale first)",
        )
    if depth.shape[0] != n:
        _fail(path, f"depth has {depth.shape[0]} frames but rgb has {n}")
    if depth.shape[1:] != (h, w):
        _fail(path, f"depth frames are {depth.shape[1:]} but rgb frames are {(h, w)} (H, W)")
    if times.shape != (n,):
        _fail(path, f"times must have shape ({n},) (one per frame), not {times.shape}")
    if not np.issubdtype(times.dtype, np.number) or not np.all(np.isfinite(times)):
        _fail(path, "times must be finite numbers (s)")
    if np.any(np.diff(times) < 0):
        _fail(path, "times must not decrease")
    bad = ~np.isfinite(depth)
    if bad.any():
        frame = int(np.argwhere(bad)[0][0])
        _fail(
            path,
            f"depth has {int(bad.sum())} NaN or infinite pixels (first in frame {frame}); "
            "mark missing depth with 0",
        )
    negative = depth < 0
    if negative.any():
        frame = int(np.argwhere(negative)[0][0])
        _fail(path, f"depth has {int(negative.sum())} negative pixels (first in frame {frame})")
    depth_scale = 0.001
    if "depth_scale" in arrays:
        s = arrays["depth_scale"]
        if s.shape != () or not np.issubdtype(s.dtype, np.floating):
            _fail(path, f"depth_scale must be a float scalar, not {s.dtype} {s.shape}")
        depth_scale = float(s)
    intrinsics = _intrinsics_from_K(path, K, width=w, height=h, depth_scale=depth_scale)
    X_WC = _pose(path, arrays["X_WC"]) if "X_WC" in arrays else None
    return {
        "rgb": rgb,
        "depth": depth.astype(np.float32, copy=False),
        "times": times.astype(np.float64),
        "intrinsics": intrinsics,
        "X_WC": X_WC,
    }


def _intrinsics_from_K(path, K, *, width: int, height: int, depth_scale: float):
    if K.shape != (3, 3):
        _fail(path, f"K must be a 3x3 camera matrix, not shape {K.shape}")
    if not np.issubdtype(K.dtype, np.number) or not np.all(np.isfinite(K)):
        _fail(path, f"K must be finite numbers, not {K.tolist()}")
    K = K.astype(np.float64)
    if K[0, 1] != 0 or K[1, 0] != 0 or K[2].tolist() != [0.0, 0.0, 1.0]:
        _fail(
            path,
            f"K must be a pinhole matrix [[fx, 0, ppx], [0, fy, ppy], [0, 0, 1]], not {K.tolist()}",
        )
    intrinsics = CameraIntrinsics(
        fx=float(K[0, 0]),
        fy=float(K[1, 1]),
        ppx=float(K[0, 2]),
        ppy=float(K[1, 2]),
        width=int(width),
        height=int(height),
        depth_scale=depth_scale,
    )
    try:
        intrinsics.validate()
    except ValueError as e:
        _fail(path, f"K or depth_scale: {e}")
    return intrinsics


def _pose(path, X) -> RigidTransform:
    if X.shape != (4, 4) or not np.issubdtype(X.dtype, np.number):
        _fail(path, f"X_WC must be a 4x4 homogeneous transform, not {X.dtype} {X.shape}")
    X = X.astype(np.float64)
    if not np.all(np.isfinite(X)):
        _fail(path, "X_WC must be finite")
    R = X[:3, :3]
    if not np.allclose(X[3], [0, 0, 0, 1]) or not np.allclose(R.T @ R, np.eye(3), atol=1e-6):
        _fail(path, "X_WC must be a rigid transform (rotation block orthonormal, last row 0 0 0 1)")
    if np.linalg.det(R) < 0:
        _fail(path, "X_WC's rotation block is a reflection (determinant -1)")
    return RigidTransform(X)


def _frames_to_arrays(path, frames: Sequence[CameraFrame], X_WC) -> dict:
    frames = list(frames)
    if not frames:
        _fail(path, "no frames")
    first = frames[0].intrinsics
    for i, f in enumerate(frames):
        if f.intrinsics != first:
            _fail(
                path,
                f"frame {i} has intrinsics {f.intrinsics} but frame 0 has {first}; a recording "
                "has one camera",
            )
        size = (first.height, first.width)
        if np.shape(f.rgb) != (*size, 3) or np.shape(f.depth) != size:
            _fail(
                path,
                f"frame {i} has rgb {np.shape(f.rgb)} and depth {np.shape(f.depth)}; the "
                f"intrinsics are {first.width}x{first.height}",
            )
    arrays = {
        "rgb": np.stack([np.asarray(f.rgb, dtype=np.uint8) for f in frames]),
        "depth": np.stack([np.asarray(f.depth, dtype=np.float32) for f in frames]),
        "K": first.K(),
        "times": np.array([f.time_s for f in frames], dtype=np.float64),
        "depth_scale": np.float64(first.depth_scale),
    }
    if X_WC is not None:
        arrays["X_WC"] = (
            X_WC.GetAsMatrix4() if isinstance(X_WC, RigidTransform) else np.asarray(X_WC, float)
        )
    return arrays


def save_recorded_frames(
    *,
    path: str | Path,
    frames: Sequence[CameraFrame],
    X_WC: RigidTransform | np.ndarray | None = None,
) -> Path:
    """Writes ``frames`` (same size and intrinsics) as a recording (module docstring); returns
    the path. ``X_WC``: the camera's pose in the world, if known.

    Raises:
        CameraError: for no frames, frames that differ in size or intrinsics, or frames that a
            recording cannot hold (NaN or negative depth, an invalid X_WC; nothing is written).
    """
    arrays = _frames_to_arrays(path, frames, X_WC)
    _check_arrays(path, arrays)
    path = Path(path).expanduser()
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:  # np.savez would append ".npz" to another suffix
        np.savez_compressed(f, **arrays)
    return path


def record_frames_from_scenario(
    *,
    scenario: "Scenario",
    camera: str = "camera",
    count: int = 1,
    noise_scale: float = 1.0,
    seed: int = 0,
    path: str | Path | None = None,
) -> tuple[list[CameraFrame], RigidTransform]:
    """``count`` frames of the scenario's camera ``camera`` looking at the scene at rest
    (``station.observation.observe``: the simulated station renders at t = 0 and D455-like
    noise is added, with seed ``seed + i`` for frame i; ``noise_scale`` 0 gives the clean
    depth). Frame i is at time i / fps of the camera. Returns the frames and the camera pose
    X_WC; with ``path`` also saves them there as a recording.

    Raises:
        ScenarioError: if the scenario has no such camera (fixed in the world) with depth.
        CameraError: for count < 1.
    """
    from omnidex_drake.station.observation import observe  # the station imports this module

    if count < 1:
        raise CameraError(f"count must be at least 1, not {count}")
    fps = float(scenario.cameras[camera].fps) if camera in scenario.cameras else 30.0
    frames, X_WC = [], None
    for i in range(count):
        obs = observe(scenario=scenario, camera=camera, noise_scale=noise_scale, seed=seed + i)
        X_WC = obs.X_WC
        frames.append(
            CameraFrame(
                rgb=obs.rgb,
                depth=np.asarray(obs.depth, dtype=np.float32),
                intrinsics=obs.intrinsics,
                time_s=i / fps,
                index=i,
            )
        )
    if path is not None:
        save_recorded_frames(path=path, frames=frames, X_WC=X_WC)
    return frames, X_WC
