"""A picture of a retargeted grasp: the robot hand, the object and the human keypoints (red
dots), rendered with Drake's VTK renderer from a camera looking at the object."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from pydrake.geometry import (  # noqa: E402
    MakeRenderEngineVtk,
    PerceptionProperties,
    RenderEngineVtkParams,
    RenderLabel,
    Rgba,
    Sphere,
)
from pydrake.math import RigidTransform  # noqa: E402
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph  # noqa: E402
from pydrake.systems.framework import DiagramBuilder  # noqa: E402
from pydrake.systems.sensors import CameraConfig, RgbdSensor  # noqa: E402

from omnidex_drake.hands import load_hand_spec  # noqa: E402
from omnidex_drake.human import HumanHand  # noqa: E402
from omnidex_drake.objects import load_object_spec  # noqa: E402
from omnidex_drake.paths import make_parser  # noqa: E402
from omnidex_drake.station.scenario import look_at  # noqa: E402


def render_grasp(
    *,
    hand: str,
    X_OH: RigidTransform,
    joint_positions: dict[str, float],
    path: str | Path,
    object_name: str | None = None,
    human: HumanHand | None = None,
    width: int = 640,
    height: int = 480,
    view_offset=(0.22, -0.28, 0.2),
) -> Path:
    """Renders the hand at X_OH with the given joint angles (and the object) to a PNG, seen
    from ``view_offset`` (m, in O) off the middle of the hand and the object."""
    spec = load_hand_spec(hand)
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
    parser = make_parser(plant)
    (model,) = parser.AddModels(url=spec.model)
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName(spec.base_link, model), X_OH)
    if object_name is not None:
        o = load_object_spec(object_name)
        (obj,) = parser.AddModels(url=o.model)
        plant.WeldFrames(plant.world_frame(), plant.GetBodyByName(o.body, obj).body_frame())
    plant.Finalize()
    if human is not None:
        source = plant.get_source_id()
        props = PerceptionProperties()
        props.AddProperty("phong", "diffuse", Rgba(0.9, 0.1, 0.1, 1.0))
        props.AddProperty("label", "id", RenderLabel(1))
        from pydrake.geometry import GeometryInstance

        for i, p in enumerate(human.keypoints):
            g = GeometryInstance(RigidTransform(p), Sphere(0.004), f"keypoint_{i}")
            g.set_perception_properties(props)
            scene_graph.RegisterAnchoredGeometry(source, g)
    scene_graph.AddRenderer("vtk", MakeRenderEngineVtk(RenderEngineVtkParams()))
    target = np.zeros(3) if object_name is not None else X_OH.translation()
    center = X_OH.translation() + np.array([0.0, 0.0, 0.05])
    eye = 0.5 * (center + target) + np.asarray(view_offset, float)
    config = CameraConfig(width=width, height=height, renderer_name="vtk")
    config.focal = CameraConfig.FovDegrees(y=50.0)
    color, depth = config.MakeCameras()
    X_WB = look_at(p_WC=eye.tolist(), p_WT=(0.5 * (center + target)).tolist())
    sensor = builder.AddSystem(
        RgbdSensor(
            parent_id=scene_graph.world_frame_id(),
            X_PB=X_WB.GetDeterministicValue(),
            color_camera=color,
            depth_camera=depth,
        )
    )
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    for name, q in joint_positions.items():
        plant.GetJointByName(name, model).set_angle(plant_context, float(q))
    image = sensor.color_image_output_port().Eval(sensor.GetMyContextFromRoot(context))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    plt.imsave(path, image.data[:, :, :3])
    return path
