"""The RGB-D camera behind the station's ``<camera>.*`` ports: ``CameraDriverSystem`` polls a
frame source (``realsense.RealSenseCamera`` or ``realsense.RecordedFrames``, opened) and
outputs its latest frame as the simulated station's camera does.

Port diagram of ``CameraDriverSystem`` (``<camera>`` is the scenario's camera name)::

                     ┌────────────────────┐
                     │                    ├──► <camera>.rgb_image    ImageRgba8U
                     │ CameraDriverSystem ├──► <camera>.depth_image  ImageDepth32F (m)
                     │                    ├──► <camera>.intrinsics   CameraIntrinsics
                     │                    ├──► <camera>.fault        [0 or 1]
                     └────────────────────┘

An initialization event reads the first frame; then every ``period_s`` one unrestricted update
reads the next and keeps the latest good frame in abstract state (``CameraDriverStatus``).
``<camera>.rgb_image`` has alpha 255; ``<camera>.depth_image`` is metres with 0 where the
camera has no depth (a RealSense's "no data"; the simulated ``RgbdSensor`` gives 0 for too
close and +inf for too far, which the perception code maps to 0 as well). Both have the size of
the source's intrinsics. ``<camera>.fault`` is 1 while the last read failed, or no new frame
(frame index) came for ``stale_periods`` polls, or no frame came yet; the images then hold the
last good frame (black and 0 before the first). The fault is not latched: it clears when
frames come again.
"""

import dataclasses as dc
import typing

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, Context, LeafSystem, State
from pydrake.systems.sensors import ImageDepth32F, ImageRgba8U

from omnidex_drake.hardware.realsense import CameraFrame
from omnidex_drake.perception.camera import CameraIntrinsics


class FrameSource(typing.Protocol):
    """What ``CameraDriverSystem`` polls (``RealSenseCamera``, ``RecordedFrames``, opened)."""

    # The frames' intrinsics (known once open).
    intrinsics: CameraIntrinsics

    def read(self) -> CameraFrame: ...


@dc.dataclass(kw_only=True)
class CameraDriverConfig:
    """Settings of ``CameraDriverSystem``."""

    # Camera name: the ports are "<name>.rgb_image", ...
    name: str = "camera"
    # Polling period (s); the D455 streams at 30 fps by default.
    period_s: float = 1.0 / 30.0
    # Polls without a new frame after which the frame is stale (<name>.fault = 1).
    stale_periods: int = 3


@dc.dataclass(frozen=True, kw_only=True)
class CameraDriverStatus:
    """The driver's abstract state."""

    # The latest good frame (None before the first).
    frame: CameraFrame | None = None
    # The last read's failure ("" when it succeeded).
    error: str = ""
    # Consecutive polls that brought no new frame.
    missed: int = 0
    # Reads tried so far.
    polls: int = 0

    def __deepcopy__(self, memo) -> "CameraDriverStatus":
        # Immutable (the driver never writes into a frame's arrays): contexts share it instead
        # of copying a frame's images each time Drake copies the state.
        return self


class CameraDriverSystem(LeafSystem):
    """A frame source (``FrameSource``, opened) behind a station camera's ports (module
    docstring)."""

    def __init__(self, *, source: FrameSource, config: CameraDriverConfig | None = None):
        super().__init__()
        self._config = config = config or CameraDriverConfig()
        if not (config.period_s > 0):
            raise ValueError(f"CameraDriverConfig.period_s must be positive, not {config.period_s}")
        if not (config.stale_periods >= 1):
            raise ValueError(
                f"CameraDriverConfig.stale_periods must be at least 1, not {config.stale_periods}"
            )
        intrinsics = getattr(source, "intrinsics", None)
        if not isinstance(intrinsics, CameraIntrinsics):
            raise ValueError(
                f"the camera source {type(source).__name__} has no intrinsics (open it before "
                "building the driver)"
            )
        intrinsics.validate()
        self._source = source
        self._intrinsics = intrinsics
        w, h = intrinsics.width, intrinsics.height
        c = config.name
        self._status_index = self.DeclareAbstractState(AbstractValue.Make(CameraDriverStatus()))
        self.DeclareInitializationUnrestrictedUpdateEvent(self._update)
        self.DeclarePeriodicUnrestrictedUpdateEvent(config.period_s, config.period_s, self._update)
        deps = {self.abstract_state_ticket(self._status_index)}
        self._rgb_out = self.DeclareAbstractOutputPort(
            f"{c}.rgb_image", lambda: AbstractValue.Make(ImageRgba8U(w, h)), self._calc_rgb, deps
        )
        self._depth_out = self.DeclareAbstractOutputPort(
            f"{c}.depth_image",
            lambda: AbstractValue.Make(ImageDepth32F(w, h)),
            self._calc_depth,
            deps,
        )
        self._intrinsics_out = self.DeclareAbstractOutputPort(
            f"{c}.intrinsics",
            lambda: AbstractValue.Make(intrinsics),
            self._calc_intrinsics,
            {self.nothing_ticket()},
        )
        self._fault_out = self.DeclareVectorOutputPort(f"{c}.fault", 1, self._calc_fault, deps)

    @property
    def intrinsics(self) -> CameraIntrinsics:
        return self._intrinsics

    def status(self, context: Context) -> CameraDriverStatus:
        """The latest frame, the last failure and the stale count in ``context``."""
        return context.get_abstract_state(self._status_index).get_value()

    def faulted(self, context: Context) -> bool:
        s = self.status(context)
        return s.frame is None or bool(s.error) or s.missed >= self._config.stale_periods

    def _read(self) -> CameraFrame:
        frame = self._source.read()
        h, w = self._intrinsics.height, self._intrinsics.width
        rgb, depth = np.asarray(frame.rgb), np.asarray(frame.depth)
        if rgb.shape != (h, w, 3) or rgb.dtype != np.uint8:
            raise ValueError(f"rgb is {rgb.dtype} {rgb.shape}; expected uint8 ({h}, {w}, 3)")
        if depth.shape != (h, w) or depth.dtype != np.float32:
            raise ValueError(f"depth is {depth.dtype} {depth.shape}; expected float32 ({h}, {w})")
        return frame

    def _update(self, context: Context, state: State) -> None:
        old = self.status(context)
        try:
            frame = self._read()
        except (RuntimeError, OSError, ValueError) as e:  # CameraError is a RuntimeError
            new = dc.replace(
                old,
                error=f"{type(e).__name__}: {e}",
                missed=old.missed + 1,
                polls=old.polls + 1,
            )
        else:
            fresh = old.frame is None or frame.index != old.frame.index
            new = CameraDriverStatus(
                frame=frame,
                error="",
                missed=0 if fresh else old.missed + 1,
                polls=old.polls + 1,
            )
        state.get_mutable_abstract_state(self._status_index).set_value(new)

    def _calc_rgb(self, context: Context, output: AbstractValue) -> None:
        image = output.get_mutable_value()
        frame = self.status(context).frame
        data = image.mutable_data
        if frame is None:
            data[:, :, :3] = 0
        else:
            data[:, :, :3] = frame.rgb
        data[:, :, 3] = 255

    def _calc_depth(self, context: Context, output: AbstractValue) -> None:
        image = output.get_mutable_value()
        frame = self.status(context).frame
        image.mutable_data[:, :, 0] = 0.0 if frame is None else frame.depth

    def _calc_intrinsics(self, context: Context, output: AbstractValue) -> None:
        output.set_value(self._intrinsics)

    def _calc_fault(self, context: Context, output: BasicVector) -> None:
        output.SetFromVector([1.0 if self.faulted(context) else 0.0])
