"""RGB-D frame sources and their driver: ``RealSenseCamera`` against a stand-in of pyrealsense2,
``RecordedFrames`` (round trip and every validation error), ``CameraDriverSystem`` in a
simulated Diagram, and a recording of the simulated default scene played back through it."""

import sys
import types

import numpy as np
import pytest
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from omnidex_drake.hardware.camera_driver import CameraDriverConfig, CameraDriverSystem
from omnidex_drake.hardware.realsense import (
    REALSENSE_INSTALL,
    CameraError,
    CameraFrame,
    RealSenseCamera,
    RealSenseConfig,
    RecordedFrames,
    RecordedFramesConfig,
    load_recorded_frames,
    record_frames_from_scenario,
    save_recorded_frames,
)
from omnidex_drake.perception.camera import CameraIntrinsics

# ---------------------------------------------------------------------------------------------
# RealSenseCamera against a stand-in of pyrealsense2


class FakeRealSense:
    """A stand-in for the pyrealsense2 module: one D455 with the given serial number, depth
    scale and stream intrinsics; records the calls made to it. ``timeout_after``: frame sets
    delivered before wait_for_frames times out."""

    def __init__(
        self,
        *,
        serials=("215122251234",),
        depth_scale=0.001,
        width=64,
        height=48,
        color=(380.0, 379.0, 31.5, 24.25),
        depth=(385.0, 385.0, 32.0, 23.5),
        raw_depth=None,
        timeout_after=None,
        start_error=None,
    ):
        self.calls = []
        self.stream = types.SimpleNamespace(depth="depth", color="color")
        self.format = types.SimpleNamespace(z16="z16", rgb8="rgb8")
        self.camera_info = types.SimpleNamespace(name="name", serial_number="serial_number")
        fake = self
        w, h = width, height
        if raw_depth is None:
            raw_depth = np.arange(w * h, dtype=np.uint16).reshape(h, w)
        rgb = np.zeros((h, w, 3), np.uint8)
        rgb[..., 0] = 200
        rgb[: h // 2, :, 1] = 100
        self.rgb, self.raw_depth = rgb, raw_depth
        delivered = [0]

        def intrinsics(fx, fy, ppx, ppy):
            return types.SimpleNamespace(
                fx=fx,
                fy=fy,
                ppx=ppx,
                ppy=ppy,
                width=w,
                height=h,
                model="distortion.inverse_brown_conrady",
                coeffs=[-0.0565, 0.0688, -0.0007, -0.00003, -0.0224],
            )

        class Device:
            def __init__(self, serial):
                self.serial = serial

            def supports(self, key):
                return True

            def get_info(self, key):
                return {"name": "Intel RealSense D455", "serial_number": self.serial}[key]

            def first_depth_sensor(self):
                return types.SimpleNamespace(get_depth_scale=lambda: depth_scale)

        class Context:
            def query_devices(self):
                return [Device(s) for s in serials]

        class Config:
            def enable_device(self, serial):
                fake.calls.append(("enable_device", serial))

            def enable_stream(self, *args):
                fake.calls.append(("enable_stream", args))

        class Stream:
            def __init__(self, numbers):
                self.numbers = numbers

            def as_video_stream_profile(self):
                return self

            def get_intrinsics(self):
                return intrinsics(*self.numbers)

        class Profile:
            def get_device(self):
                return Device(fake.started_serial)

            def get_stream(self, stream):
                return Stream(color if stream == "color" else depth)

        class Frame:
            def __init__(self, data):
                self.data = data

            def get_data(self):
                return self.data

        class FrameSet:
            def __init__(self, number, aligned=False):
                self.number, self.aligned = number, aligned

            def get_depth_frame(self):
                return Frame(raw_depth)

            def get_color_frame(self):
                return Frame(rgb)

            def get_timestamp(self):
                return 1.7e12 + 33.3 * self.number  # ms

            def get_frame_number(self):
                return 1000 + self.number

        class Pipeline:
            def start(self, config):
                fake.calls.append(("start", None))
                if start_error:
                    raise RuntimeError(start_error)
                requested = [c[1] for c in fake.calls if c[0] == "enable_device"]
                fake.started_serial = requested[-1] if requested else serials[0]
                return Profile()

            def wait_for_frames(self, timeout_ms):
                fake.calls.append(("wait_for_frames", timeout_ms))
                if timeout_after is not None and delivered[0] >= timeout_after:
                    raise RuntimeError(f"Frame didn't arrive within {timeout_ms}")
                delivered[0] += 1
                return FrameSet(delivered[0])

            def stop(self):
                fake.calls.append(("stop", None))

        class Align:
            def __init__(self, stream):
                fake.calls.append(("align", stream))

            def process(self, frames):
                return FrameSet(frames.number, aligned=True)

        self.context, self.config, self.pipeline, self.align = Context, Config, Pipeline, Align

    def module(self) -> types.ModuleType:
        m = types.ModuleType("pyrealsense2")
        for k in ("stream", "format", "camera_info", "context", "config", "pipeline", "align"):
            setattr(m, k, getattr(self, k))
        return m

    def names(self) -> list[str]:
        return [c[0] for c in self.calls]


@pytest.fixture
def fake_rs(monkeypatch):
    def install(**kwargs) -> FakeRealSense:
        fake = FakeRealSense(**kwargs)
        monkeypatch.setitem(sys.modules, "pyrealsense2", fake.module())
        return fake

    return install


def test_missing_pyrealsense2_says_how_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyrealsense2", None)  # import raises ImportError
    import omnidex_drake.hardware.realsense  # noqa: F401 - the module imports without it

    with pytest.raises(CameraError, match="pip install pyrealsense2") as e:
        RealSenseCamera().open()
    assert str(e.value) == REALSENSE_INSTALL and "USB 3" in REALSENSE_INSTALL
    assert isinstance(e.value.__cause__, ImportError)


def test_streams_requested_and_warm_up(fake_rs):
    fake = fake_rs(serials=("111", "215122251234"))
    config = RealSenseConfig(serial_number="215122251234", width=64, height=48, fps=15)
    config.warmup_frames, config.timeout_ms = 5, 250
    with RealSenseCamera(config=config) as camera:
        assert camera.is_open and camera.name == "Intel RealSense D455"
        assert camera.serial_number == "215122251234"
        assert ("enable_device", "215122251234") in fake.calls
        streams = [c[1] for c in fake.calls if c[0] == "enable_stream"]
        assert sorted(streams) == [("color", 64, 48, "rgb8", 15), ("depth", 64, 48, "z16", 15)]
        assert ("align", "color") in fake.calls
        # the warm-up frames are discarded, each waited for with the configured timeout
        assert fake.calls.count(("wait_for_frames", 250)) == 5
        frame = camera.read()
    # the device's frame number and timestamp (ms): the 6th frame set since the start
    assert frame.index == 1006 and frame.time_s - 1.7e9 == pytest.approx(6 * 0.0333, abs=1e-5)
    np.testing.assert_array_equal(frame.rgb, fake.rgb)
    assert frame.rgb.dtype == np.uint8 and frame.depth.dtype == np.float32
    assert fake.names()[-1] == "stop" and not camera.is_open


def test_intrinsics_come_from_the_device(fake_rs):
    fake_rs(color=(379.5, 379.2, 31.9, 24.0), depth=(384.9, 384.9, 32.2, 24.3), depth_scale=0.001)
    config = RealSenseConfig(width=64, height=48, warmup_frames=0)
    with RealSenseCamera(config=config) as camera:
        frame = camera.read()
        model, coeffs = camera.distortion
    expected = CameraIntrinsics(
        fx=379.5, fy=379.2, ppx=31.9, ppy=24.0, width=64, height=48, depth_scale=0.001
    )
    # aligned depth is in the colour camera's image: the colour stream's intrinsics
    assert frame.intrinsics == expected == camera.color_intrinsics
    assert "brown_conrady" in model and coeffs[0] == pytest.approx(-0.0565)
    # without alignment the depth camera's own intrinsics
    fake = fake_rs(color=(379.5, 379.2, 31.9, 24.0), depth=(384.9, 384.9, 32.2, 24.3))
    config.align_depth_to_color = False
    with RealSenseCamera(config=config) as camera:
        frame = camera.read()
    assert "align" not in fake.names()
    assert (frame.intrinsics.fx, frame.intrinsics.ppx, frame.intrinsics.ppy) == (384.9, 32.2, 24.3)


def test_depth_scale_applied(fake_rs):
    raw = np.zeros((48, 64), np.uint16)
    raw[10, 20], raw[11, 21], raw[12, 22] = 4000, 65535, 0
    fake_rs(depth_scale=0.0001, raw_depth=raw)  # 0.1 mm units
    config = RealSenseConfig(width=64, height=48, warmup_frames=0)
    with RealSenseCamera(config=config) as camera:
        depth = camera.read().depth
        assert camera.depth_scale == 0.0001 and camera.intrinsics.depth_scale == 0.0001
    assert depth[10, 20] == pytest.approx(0.4) and depth[11, 21] == pytest.approx(6.5535)
    assert depth[12, 22] == 0.0 and np.count_nonzero(depth) == 2  # 0 stays "no data"
    config.max_depth_m = 6.0
    with RealSenseCamera(config=config) as camera:
        depth = camera.read().depth
    assert depth[11, 21] == 0.0 and depth[10, 20] == pytest.approx(0.4)


def test_timeout_is_a_clear_error(fake_rs):
    fake = fake_rs(serials=("215122251234",), timeout_after=2)
    camera = RealSenseCamera(config=RealSenseConfig(width=64, height=48, warmup_frames=1))
    camera.open()
    camera.read()
    with pytest.raises(CameraError, match=r"D455 \(215122251234\): no frame within 1000 ms"):
        camera.read()
    camera.close()
    assert fake.names()[-1] == "stop"
    # a warm-up that times out stops the pipeline and says so
    fake = fake_rs(timeout_after=0)
    with pytest.raises(CameraError, match="no frame within 1000 ms"):
        RealSenseCamera(config=RealSenseConfig(width=64, height=48)).open()
    assert fake.names()[-1] == "stop"


def test_device_problems_are_named(fake_rs):
    fake_rs(serials=())
    with pytest.raises(CameraError, match="no RealSense device is connected"):
        RealSenseCamera().open()
    fake_rs(serials=("111", "222"))
    with pytest.raises(CameraError, match=r"serial number '333'.*\['111', '222'\]"):
        RealSenseCamera(config=RealSenseConfig(serial_number="333")).open()
    fake_rs(serials=("111",), start_error="Couldn't resolve requests")
    with pytest.raises(CameraError, match=r"RealSense 111: cannot start.*640x480 30 fps.*resolve"):
        RealSenseCamera().open()
    with pytest.raises(CameraError, match="not open"):
        RealSenseCamera().read()
    with pytest.raises(CameraError, match="fps must be a positive integer"):
        RealSenseCamera(config=RealSenseConfig(fps=0)).open()


def test_configs_round_trip_yaml():
    for config in (
        RealSenseConfig(serial_number="215122251234", width=1280, height=720, max_depth_m=6.0),
        RecordedFramesConfig(path="/data/scene.npz", loop=False),
        CameraDriverConfig(name="wrist", period_s=0.05, stale_periods=5),
    ):
        text = yaml_dump_typed(config)
        assert yaml_load_typed(schema=type(config), data=text) == config
        assert yaml_load_typed(schema=type(config), data="{}") == type(config)()
    assert CameraDriverConfig().period_s == pytest.approx(1 / 30)


# ---------------------------------------------------------------------------------------------
# Recorded frames

W, H = 8, 6
K = np.array([[50.0, 0.0, 3.5], [0.0, 51.0, 2.5], [0.0, 0.0, 1.0]])
INTRINSICS = CameraIntrinsics(fx=50.0, fy=51.0, ppx=3.5, ppy=2.5, width=W, height=H)


def _frames(n: int = 3) -> list[CameraFrame]:
    rng = np.random.default_rng(0)
    return [
        CameraFrame(
            rgb=rng.integers(0, 256, (H, W, 3), dtype=np.uint8),
            depth=rng.uniform(0.0, 2.0, (H, W)).astype(np.float32),
            intrinsics=INTRINSICS,
            time_s=0.1 * i,
            index=i,
        )
        for i in range(n)
    ]


def _arrays(n: int = 3) -> dict:
    frames = _frames(n)
    return {
        "rgb": np.stack([f.rgb for f in frames]),
        "depth": np.stack([f.depth for f in frames]),
        "K": K.copy(),
        "times": np.array([f.time_s for f in frames]),
    }


def test_recorded_frames_round_trip(tmp_path):
    frames = _frames(3)
    X_WC = RigidTransform(RollPitchYaw(0.1, -0.2, 0.3), [1.0, 2.0, 0.5])
    path = save_recorded_frames(path=tmp_path / "sub" / "rec.npz", frames=frames, X_WC=X_WC)
    assert path.is_file()
    with RecordedFrames(config=RecordedFramesConfig(path=str(path))) as source:
        assert source.num_frames == 3 and source.intrinsics == INTRINSICS
        np.testing.assert_allclose(source.X_WC.GetAsMatrix4(), X_WC.GetAsMatrix4(), atol=1e-12)
        read = [source.read() for _ in range(7)]
    for i, f in enumerate(read):
        np.testing.assert_array_equal(f.rgb, frames[i % 3].rgb)
        np.testing.assert_array_equal(f.depth, frames[i % 3].depth)
        assert f.intrinsics == INTRINSICS and f.time_s == frames[i % 3].time_s
        assert f.index == i  # keeps counting when the recording loops
    # other suffixes are kept; no pose stays None
    other = save_recorded_frames(path=tmp_path / "rec.frames", frames=frames[:1])
    assert other.name == "rec.frames"
    with RecordedFrames(config=RecordedFramesConfig(path=str(other), loop=False)) as source:
        assert source.X_WC is None
        source.read()
        with pytest.raises(
            CameraError, match="recording exhausted: all 1 frames of '.*rec.frames'"
        ):
            source.read()


def test_in_memory_recording():
    frames = _frames(2)
    source = RecordedFrames.from_frames(frames=frames, X_WC=np.eye(4), loop=False)
    with source:
        assert source.num_frames == 2 and source.X_WC.IsExactlyIdentity()
        np.testing.assert_array_equal(source.read().depth, frames[0].depth)
        assert source.read().index == 1
        with pytest.raises(CameraError, match="recording exhausted: all 2 frames of '<in memory>'"):
            source.read()
    source.open()  # opens again from memory, from the first frame
    np.testing.assert_array_equal(source.read().rgb, frames[0].rgb)
    with pytest.raises(CameraError, match="<in memory>.*X_WC must be a rigid transform"):
        RecordedFrames.from_frames(frames=frames, X_WC=2 * np.eye(4))


def test_save_checks_frames(tmp_path):
    with pytest.raises(CameraError, match="no frames"):
        save_recorded_frames(path=tmp_path / "a.npz", frames=[])
    frames = _frames(2)
    other = CameraIntrinsics(fx=60.0, fy=51.0, ppx=3.5, ppy=2.5, width=W, height=H)
    frames[1] = CameraFrame(
        rgb=frames[1].rgb, depth=frames[1].depth, intrinsics=other, time_s=0.1, index=1
    )
    with pytest.raises(CameraError, match="frame 1 has intrinsics"):
        save_recorded_frames(path=tmp_path / "a.npz", frames=frames)
    small = CameraFrame(
        rgb=np.zeros((H, W - 1, 3), np.uint8),
        depth=np.zeros((H, W), np.float32),
        intrinsics=INTRINSICS,
        time_s=0.0,
        index=0,
    )
    with pytest.raises(CameraError, match=r"frame 0 has rgb \(6, 7, 3\)"):
        save_recorded_frames(path=tmp_path / "a.npz", frames=[small])
    bad = dc_replace_depth(_frames(1)[0], np.float32("nan"))
    with pytest.raises(CameraError, match="NaN or infinite"):
        save_recorded_frames(path=tmp_path / "a.npz", frames=[bad])


def dc_replace_depth(frame: CameraFrame, value) -> CameraFrame:
    depth = frame.depth.copy()
    depth[1, 2] = value
    return CameraFrame(rgb=frame.rgb, depth=depth, intrinsics=frame.intrinsics, time_s=0.0, index=0)


def _set(key, value):
    def change(a):
        a[key] = value(a) if callable(value) else value

    return change


def _pixel(key, value):
    def change(a):
        a[key] = a[key].copy()
        a[key][1, 2, 3] = value

    return change


INVALID = [
    ("missing rgb", lambda a: a.pop("rgb"), r"missing \['rgb'\]"),
    ("missing K and times", lambda a: [a.pop("K"), a.pop("times")], r"missing \['K', 'times'\]"),
    ("unknown key", _set("X_wc", np.eye(4)), r"unknown keys \['X_wc'\]"),
    ("rgb 3-D", _set("rgb", lambda a: a["rgb"][0]), r"rgb must have shape \(N, H, W, 3\)"),
    ("rgb rgba", _set("rgb", np.zeros((3, H, W, 4), np.uint8)), r"\(N, H, W, 3\), not"),
    ("rgb float", _set("rgb", lambda a: a["rgb"].astype(np.float32)), "rgb must be uint8"),
    ("no frame", lambda a: a.update({k: a[k][:0] for k in ("rgb", "depth", "times")}), "no frame"),
    ("depth 4-D", _set("depth", lambda a: a["depth"][..., None]), r"depth must have shape"),
    (
        "depth uint16",
        _set("depth", lambda a: (a["depth"] * 1000).astype(np.uint16)),
        "depth must be float32 metres, not uint16",
    ),
    ("N mismatch", _set("depth", lambda a: a["depth"][:2]), "depth has 2 frames but rgb has 3"),
    ("size mismatch", _set("depth", lambda a: a["depth"][:, :, :5]), "depth frames are"),
    ("times shape", _set("times", np.zeros(2)), r"times must have shape \(3,\)"),
    ("times nan", _set("times", np.array([0.0, np.nan, 0.2])), "times must be finite"),
    ("times decrease", _set("times", np.array([0.0, 0.2, 0.1])), "times must not decrease"),
    (
        "depth nan",
        _pixel("depth", np.nan),
        r"depth has 1 NaN or infinite pixels \(first in frame 1",
    ),
    ("depth inf", _pixel("depth", np.inf), "depth has 1 NaN or infinite"),
    ("depth negative", _pixel("depth", -0.5), r"depth has 1 negative pixels \(first in frame 1"),
    ("K shape", _set("K", np.eye(4)), r"K must be a 3x3 camera matrix, not shape \(4, 4\)"),
    ("K nan", _set("K", lambda a: np.where(np.eye(3) > 0, np.nan, a["K"])), "K must be finite"),
    (
        "K inf",
        _set("K", lambda a: a["K"] + [[np.inf, 0, 0], [0, 0, 0], [0, 0, 0]]),
        "K must be finite",
    ),
    ("K skew", _set("K", lambda a: a["K"] + [[0, 1, 0], [0, 0, 0], [0, 0, 0]]), "pinhole matrix"),
    ("K last row", _set("K", lambda a: a["K"] * 2), "pinhole matrix"),
    ("K fx", _set("K", lambda a: a["K"] * [[-1], [1], [1]]), "fx must be a positive"),
    ("X_WC shape", _set("X_WC", np.eye(3)), "X_WC must be a 4x4 homogeneous transform"),
    ("X_WC nan", _set("X_WC", np.full((4, 4), np.nan)), "X_WC must be finite"),
    ("X_WC scaled", _set("X_WC", np.diag([2.0, 1, 1, 1])), "X_WC must be a rigid transform"),
    ("X_WC mirror", _set("X_WC", np.diag([-1.0, 1, 1, 1])), "reflection"),
    ("depth_scale", _set("depth_scale", np.zeros(2)), "depth_scale must be a float scalar"),
    ("depth_scale 0", _set("depth_scale", np.float64(0.0)), "depth_scale must be a positive"),
]


@pytest.mark.parametrize("change, message", [c[1:] for c in INVALID], ids=[c[0] for c in INVALID])
def test_invalid_recording_is_named(tmp_path, change, message):
    arrays = _arrays()
    change(arrays)
    path = tmp_path / "bad.npz"
    np.savez(path, **arrays)
    with pytest.raises(CameraError, match=message) as e:
        RecordedFrames(config=RecordedFramesConfig(path=str(path))).open()
    assert "bad.npz" in str(e.value)


def test_unreadable_recordings(tmp_path):
    with pytest.raises(CameraError, match="set RecordedFramesConfig.path"):
        RecordedFrames().open()
    with pytest.raises(CameraError, match="nowhere.npz.*does not exist"):
        load_recorded_frames(tmp_path / "nowhere.npz")
    empty = tmp_path / "empty.npz"
    empty.write_bytes(b"")
    with pytest.raises(CameraError, match="empty.npz.*cannot be read as an NPZ file"):
        load_recorded_frames(empty)
    garbage = tmp_path / "garbage.npz"
    garbage.write_bytes(b"PK\x03\x04 this is no zip archive" * 10)
    with pytest.raises(CameraError, match="garbage.npz.*cannot be read as an NPZ file"):
        load_recorded_frames(garbage)
    npy = tmp_path / "array.npz"
    with open(npy, "wb") as f:
        np.save(f, np.zeros(3))  # a single .npy, not an archive
    with pytest.raises(CameraError, match="array.npz.*cannot be read as an NPZ file"):
        load_recorded_frames(npy)
    with pytest.raises(CameraError, match="not open"):
        RecordedFrames(config=RecordedFramesConfig(path=str(empty))).read()


# ---------------------------------------------------------------------------------------------
# CameraDriverSystem


class ListSource:
    """Frames from a list; from ``fail_from`` on, each read raises CameraError; ``repeat``
    re-delivers the last frame (same index) instead."""

    def __init__(self, frames, *, fail_from=None, repeat=False):
        self.frames, self.fail_from, self.repeat = frames, fail_from, repeat
        self.intrinsics = frames[0].intrinsics
        self.reads = 0

    def read(self) -> CameraFrame:
        i = self.reads
        self.reads += 1
        if self.fail_from is not None and i >= self.fail_from:
            raise CameraError("camera unplugged")
        return self.frames[min(i, len(self.frames) - 1) if self.repeat else i % len(self.frames)]


def _simulate(source, t: float, config: CameraDriverConfig | None = None):
    builder = DiagramBuilder()
    driver = builder.AddSystem(CameraDriverSystem(source=source, config=config))
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    simulator.AdvanceTo(t)
    return driver, driver.GetMyContextFromRoot(simulator.get_context())


def _outputs(driver, context, name="camera"):
    rgba = driver.GetOutputPort(f"{name}.rgb_image").Eval(context)
    depth = driver.GetOutputPort(f"{name}.depth_image").Eval(context)
    fault = driver.GetOutputPort(f"{name}.fault").Eval(context)[0]
    return np.array(rgba.data), np.array(depth.data)[:, :, 0], fault


def test_driver_outputs_the_source_frames():
    frames = _frames(5)
    config = CameraDriverConfig(name="wrist", period_s=0.1)
    source = ListSource(frames)
    driver, context = _simulate(source, 0.0, config)
    assert {driver.get_output_port(i).get_name() for i in range(driver.num_output_ports())} == {
        "wrist.rgb_image",
        "wrist.depth_image",
        "wrist.intrinsics",
        "wrist.fault",
    }
    rgba, depth, fault = _outputs(driver, context, "wrist")
    assert rgba.shape == (H, W, 4) and depth.shape == (H, W) and fault == 0.0
    np.testing.assert_array_equal(rgba[:, :, :3], frames[0].rgb)  # the initialization read
    assert np.all(rgba[:, :, 3] == 255)
    np.testing.assert_array_equal(depth, frames[0].depth)
    assert driver.GetOutputPort("wrist.intrinsics").Eval(context) == INTRINSICS
    # one poll per period after that
    builder = DiagramBuilder()
    driver = builder.AddSystem(CameraDriverSystem(source=ListSource(frames), config=config))
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    for k in (1, 2, 3):
        simulator.AdvanceTo(0.1 * k + 1e-6)
        context = driver.GetMyContextFromRoot(simulator.get_context())
        rgba, depth, fault = _outputs(driver, context, "wrist")
        np.testing.assert_array_equal(rgba[:, :, :3], frames[k].rgb)
        np.testing.assert_array_equal(depth, frames[k].depth)
        assert fault == 0.0 and driver.status(context).frame.index == k


def test_driver_faults_on_a_failing_source_and_keeps_the_last_frame():
    frames = _frames(3)
    driver, context = _simulate(ListSource(frames, fail_from=2), 0.25)  # 30 Hz: 7 polls after init
    rgba, depth, fault = _outputs(driver, context)
    assert fault == 1.0 and "camera unplugged" in driver.status(context).error
    np.testing.assert_array_equal(rgba[:, :, :3], frames[1].rgb)
    np.testing.assert_array_equal(depth, frames[1].depth)
    # failing from the first read: black, alpha 255, no depth, fault
    driver, context = _simulate(ListSource(frames, fail_from=0), 0.0)
    rgba, depth, fault = _outputs(driver, context)
    assert fault == 1.0 and driver.status(context).frame is None
    assert not rgba[:, :, :3].any() and np.all(rgba[:, :, 3] == 255) and not depth.any()


def test_driver_faults_on_a_stale_frame():
    frames = _frames(2)
    config = CameraDriverConfig(period_s=0.1, stale_periods=3)
    # the second frame arrives at 0.1 s; the same frame again at 0.2, 0.3 s ...
    for t, expected in ((0.25, 0.0), (0.35, 0.0), (0.45, 1.0)):
        driver, context = _simulate(ListSource(frames, repeat=True), t, config)
        assert _outputs(driver, context)[2] == expected, t
        assert driver.status(context).missed == round((t - 0.15) / 0.1)


def test_driver_rejects_a_wrong_frame_size_and_an_unopened_source():
    frames = _frames(2)
    small = CameraFrame(
        rgb=np.zeros((H, W - 2, 3), np.uint8),
        depth=np.zeros((H, W - 2), np.float32),
        intrinsics=INTRINSICS,
        time_s=0.0,
        index=7,
    )
    source = ListSource([frames[0], small])
    driver, context = _simulate(source, 0.05)
    assert _outputs(driver, context)[2] == 1.0
    assert "rgb is uint8 (6, 6, 3); expected uint8 (6, 8, 3)" in driver.status(context).error
    with pytest.raises(ValueError, match="open it before building the driver"):
        CameraDriverSystem(source=RecordedFrames())


# ---------------------------------------------------------------------------------------------
# A recording of the simulated default scene


@pytest.fixture(scope="module")
def sim_recording(tmp_path_factory):
    from omnidex_drake.station import Scenario

    path = tmp_path_factory.mktemp("sim") / "scene.npz"
    frames, X_WC = record_frames_from_scenario(scenario=Scenario(), count=2, path=path)
    return path, frames, X_WC


def test_sim_recording_feeds_the_driver_at_the_station_camera_size(sim_recording):
    from omnidex_drake.station import Scenario, make_station

    path, frames, X_WC = sim_recording
    scenario = Scenario()
    camera = scenario.cameras["camera"]
    assert [f.index for f in frames] == [0, 1]
    assert frames[1].time_s == pytest.approx(1.0 / camera.fps)
    assert not np.array_equal(frames[0].depth, frames[1].depth)  # each frame its own noise
    station = make_station(scenario)
    station_context = station.CreateDefaultContext()
    sim_rgb = station.GetOutputPort("camera.rgb_image").Eval(station_context)
    sim_depth = station.GetOutputPort("camera.depth_image").Eval(station_context)
    with RecordedFrames(config=RecordedFramesConfig(path=str(path))) as source:
        np.testing.assert_allclose(source.X_WC.GetAsMatrix4(), X_WC.GetAsMatrix4())
        np.testing.assert_allclose(
            X_WC.GetAsMatrix4(), camera.X_PB.GetDeterministicValue().GetAsMatrix4()
        )
        driver, context = _simulate(source, 0.04)
        rgba = driver.GetOutputPort("camera.rgb_image").Eval(context)
        depth = driver.GetOutputPort("camera.depth_image").Eval(context)
        assert (rgba.width(), rgba.height()) == (sim_rgb.width(), sim_rgb.height()) == (640, 480)
        assert (depth.width(), depth.height()) == (sim_depth.width(), sim_depth.height())
        np.testing.assert_array_equal(np.array(rgba.data)[:, :, :3], frames[1].rgb)
        np.testing.assert_array_equal(np.array(depth.data)[:, :, 0], frames[1].depth)
        assert driver.GetOutputPort("camera.fault").Eval(context)[0] == 0.0
        intrinsics = driver.GetOutputPort("camera.intrinsics").Eval(context)
    assert intrinsics == frames[0].intrinsics and intrinsics.fx == pytest.approx(384.9)
    # the scene is there: the objects and table lie within the D455's range
    valid = frames[0].depth[frames[0].depth > 0]
    assert valid.size > 0.3 * frames[0].depth.size and 0.4 < np.median(valid) < 2.0
