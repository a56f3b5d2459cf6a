"""Rendered RGB-D test views of catalogue objects, with RealSense D455-like depth noise.

``ObjectViewRenderer`` builds one Drake diagram (a ``MultibodyPlant`` holding every catalogue
object as a free body, a table box and an ``RgbdSensor`` with the D455 depth intrinsics,
rendered by ``RenderEngineVtk``) and renders one object at a time on the table, the others
parked out of view. ``render`` returns the depth image (float32 metres, 0 = invalid) with D455
noise, the clean depth, the object's mask from the label image and the true pose X_CO.
Object meshes for the estimator come from ``omnidex_drake.objects.visual_mesh.object_mesh``
(an object's visual geometry in its frame O).

Used by tests/test_perception_pose.py and benchmarks/perception_pose.py.
"""

import dataclasses as dc

import numpy as np
from pydrake.geometry import (
    Box,
    MakeRenderEngineVtk,
    RenderEngineVtkParams,
)
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.sensors import RgbdSensor

from omnidex_drake.objects import available_objects, load_object_spec
from omnidex_drake.paths import make_parser
from omnidex_drake.perception import CameraIntrinsics, from_camera_config
from omnidex_drake.station.scenario import d455_camera_config, look_at

# D455 depth noise. Intel's depth RMS-error model for its stereo cameras (Grunnet-Jepsen et al.,
# "Tuning Depth Cameras for Best Performance", Intel RealSense white paper, as recalled):
# RMS(z) = z^2 * subpixel / (f * baseline), subpixel ~0.08 px for a well-textured scene, f the
# depth focal length in pixels (384.9 at 640x480, shared/reference/models_and_hardware.md
# section 6) and the 95 mm baseline (same section). At 4 m this gives 35 mm (0.9 %), within
# the datasheet's "<= 2 % at 4 m"; at 0.65 m, 0.9 mm.
D455_SUBPIXEL = 0.08
D455_BASELINE_M = 0.095
# Fraction of valid pixels dropped at random (stereo matching failures), and the depth jump
# (m) between 4-neighbours above which both sides of an occlusion edge are invalid (stereo
# cameras return no depth at occlusion boundaries). Assumed values.
INVALID_FRACTION = 0.01
EDGE_JUMP_M = 0.02
# Where the parked objects wait, far out of the camera's view.
_PARK = np.array([50.0, 50.0, 0.0])


def d455_sigma(z, *, fx: float, noise_scale: float = 1.0):
    """Depth noise standard deviation (m) at depth ``z`` (m); see D455_SUBPIXEL."""
    return noise_scale * np.asarray(z) ** 2 * D455_SUBPIXEL / (fx * D455_BASELINE_M)


def add_d455_noise(
    depth: np.ndarray, *, intrinsics: CameraIntrinsics, noise_scale: float = 1.0, seed: int = 0
) -> np.ndarray:
    """Returns ``depth`` (m, 0 or inf = no return) with D455-like noise: Gaussian with
    ``d455_sigma``, quantised to the depth scale, invalid (0) at occlusion edges, at random
    ``INVALID_FRACTION`` of the pixels and outside Drake's z range (too close = 0, too far =
    inf, as a sensor reports 0)."""
    rng = np.random.default_rng(seed)
    z = np.where(np.isfinite(depth), depth, 0.0).astype(np.float64)
    valid = z > 0
    pad = np.pad(z, 1, mode="edge")
    jump = np.zeros_like(z)
    for du, dv in ((0, 1), (1, 0), (2, 1), (1, 2)):
        jump = np.maximum(jump, np.abs(pad[du : du + z.shape[0], dv : dv + z.shape[1]] - z))
    valid &= jump < EDGE_JUMP_M
    valid &= rng.random(z.shape) >= INVALID_FRACTION
    noisy = z + rng.normal(size=z.shape) * d455_sigma(z, fx=intrinsics.fx, noise_scale=noise_scale)
    noisy = np.round(noisy / intrinsics.depth_scale) * intrinsics.depth_scale
    return np.where(valid, noisy, 0.0).astype(np.float32)


@dc.dataclass(kw_only=True)
class RenderedView:
    """One rendered view of one object."""

    name: str
    # Depth (m, float32, 0 = invalid) with D455-like noise, and without (inf = too far).
    depth: np.ndarray
    depth_clean: np.ndarray
    # The object's pixels (from the label image; bool, height x width).
    mask: np.ndarray
    intrinsics: CameraIntrinsics
    # True pose of O in the camera frame C, and of C in the world.
    X_CO: RigidTransform
    X_WC: RigidTransform
    symmetry: str
    noise_scale: float


def default_object_pose(name: str) -> RigidTransform:
    """The object's pose on the table (top at z = 0): at the origin, yawed 20 degrees so that a
    handle, nozzle or shaft along +x faces the camera's side."""
    del name
    return RigidTransform(RollPitchYaw(0.0, 0.0, np.radians(20.0)), [0.0, 0.0, 0.0])


def default_camera_pose(*, distance_m: float = 0.65, p_WT=(0.0, 0.0, 0.06)) -> RigidTransform:
    """A camera 0.65 m from a point 6 cm above the table's origin, 40 degrees above the table,
    at azimuth -50 degrees (D455 optimal range starts at 0.6 m, section 6 of the reference)."""
    az, el = np.radians(-50.0), np.radians(40.0)
    p_WT = np.asarray(p_WT, float)
    p_WC = p_WT + distance_m * np.array(
        [np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)]
    )
    return look_at(p_WC=p_WC.tolist(), p_WT=p_WT.tolist()).GetDeterministicValue()


class ObjectViewRenderer:
    """Renders catalogue objects on a table with a D455 camera (module docstring)."""

    def __init__(self, *, X_WC: RigidTransform | None = None, objects: list[str] | None = None):
        self.X_WC = default_camera_pose() if X_WC is None else X_WC
        names = available_objects() if objects is None else list(objects)
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
        parser = make_parser(plant)
        self._bodies = {}
        self._symmetry = {}
        for name in names:
            spec = load_object_spec(name)
            (instance,) = parser.AddModels(url=spec.model)
            self._bodies[name] = plant.GetBodyByName(spec.body, instance)
            self._symmetry[name] = spec.symmetry
        # a 1 m x 1 m table whose top is at z = 0
        plant.RegisterVisualGeometry(
            plant.world_body(),
            RigidTransform([0.0, 0.0, -0.02]),
            Box(1.0, 1.0, 0.04),
            "table",
            np.array([0.6, 0.5, 0.4, 1.0]),
        )
        plant.Finalize()
        scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
        config = d455_camera_config(name="d455")
        self.intrinsics = from_camera_config(config)
        color, depth = config.MakeCameras()
        self._sensor = builder.AddSystem(
            RgbdSensor(
                parent_id=scene_graph.world_frame_id(),
                X_PB=self.X_WC,
                color_camera=color,
                depth_camera=depth,
            )
        )
        builder.Connect(scene_graph.get_query_output_port(), self._sensor.query_object_input_port())
        self._plant = plant
        self._diagram = builder.Build()
        self._context = self._diagram.CreateDefaultContext()

    def render(
        self,
        name: str,
        *,
        X_WO: RigidTransform | None = None,
        noise_scale: float = 1.0,
        seed: int = 0,
    ) -> RenderedView:
        """Renders object ``name`` at X_WO (default ``default_object_pose``)."""
        X_WO = default_object_pose(name) if X_WO is None else X_WO
        plant_context = self._plant.GetMyMutableContextFromRoot(self._context)
        for i, (other, body) in enumerate(self._bodies.items()):
            X = X_WO if other == name else RigidTransform(_PARK + [i, 0.0, 0.0])
            self._plant.SetFreeBodyPose(plant_context, body, X)
        sensor_context = self._sensor.GetMyContextFromRoot(self._context)
        depth = np.array(self._sensor.depth_image_32F_output_port().Eval(sensor_context).data)
        label = np.array(self._sensor.label_image_output_port().Eval(sensor_context).data)
        depth, label = depth[:, :, 0], label[:, :, 0]
        mask = label == int(self._bodies[name].index())
        return RenderedView(
            name=name,
            depth=add_d455_noise(
                depth, intrinsics=self.intrinsics, noise_scale=noise_scale, seed=seed
            ),
            depth_clean=depth,
            mask=mask,
            intrinsics=self.intrinsics,
            X_CO=self.X_WC.inverse() @ X_WO,
            X_WC=self.X_WC,
            symmetry=self._symmetry[name],
            noise_scale=noise_scale,
        )
