"""The ``Scenario``: one YAML-loadable description of a station (arm, hand, objects, camera, sim).

Loaded with Drake's ``yaml_load_typed`` and written back with ``yaml_dump_typed``; every field has
a default, and the defaults are the embedded default scene: a Kinova Gen3 7-DoF with the Inspire
hand over a soup can on the table, seen by a RealSense D455. ``load_scenario`` validates the
result (unknown arm / hand / object names, missing model files, malformed values) before
anything is built, so a bad file fails with an error that names the field and the allowed values.

Frames: ``W`` world; the table top and the arm base ``R`` sit at z = 0 by default.
"""

import dataclasses as dc
import math
import typing
from pathlib import Path

import numpy as np
from pydrake.common.schema import Transform
from pydrake.common.yaml import yaml_dump_typed, yaml_load_typed
from pydrake.lcm import DrakeLcmParams
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.plant import MultibodyPlantConfig
from pydrake.systems.analysis import SimulatorConfig
from pydrake.systems.sensors import CameraConfig
from pydrake.visualization import VisualizationConfig

from omnidex_drake.arms import available_arms, load_arm_spec
from omnidex_drake.hands import available_hands, load_hand_spec
from omnidex_drake.objects import available_objects, load_object_spec
from omnidex_drake.station.drivers import (
    CameraDriver,
    Driver,
    InspireHandDriver,
    KinovaArmDriver,
)


class ScenarioError(ValueError):
    """A scenario that cannot be built; the message names the field and the allowed values."""


def look_at(*, p_WC: list[float], p_WT: list[float]) -> Transform:
    """Returns the pose of a Drake camera body at ``p_WC`` looking at the point ``p_WT``.

    Drake's camera frame looks along +z with +x right and +y down; the camera is kept level
    (its x axis horizontal).
    """
    p_WC_, p_WT_ = np.asarray(p_WC, float), np.asarray(p_WT, float)
    z = p_WT_ - p_WC_
    if np.linalg.norm(z) < 1e-9:
        raise ScenarioError("look_at: camera position and target coincide")
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-6:  # looking straight down or up
        x = np.array([0.0, -1.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = RotationMatrix(np.column_stack([x, y, z]))
    return Transform(RigidTransform(RollPitchYaw(R), p_WC_))


def d455_camera_config(
    *, name: str = "camera", X_WB: Transform | None = None, fps: float = 30.0
) -> CameraConfig:
    """An RGB-D camera with the intrinsics of a RealSense D455 depth stream at 640×480.

    fx = fy = 384.9, (cx, cy) = (320.2, 242.3) from one unit's librealsense dump [S24]; depth
    range 0.4-6 m [S25] (shared/reference/models_and_hardware.md section 6). Every unit
    differs; on hardware the driver reads the intrinsics from the device.
    """
    if X_WB is None:
        X_WB = look_at(p_WC=[1.15, 0.0, 0.55], p_WT=[0.55, 0.0, 0.05])
    return CameraConfig(
        name=name,
        width=640,
        height=480,
        fps=fps,
        focal=CameraConfig.FocalLength(x=384.9, y=384.9),
        center_x=320.2,
        center_y=242.3,
        clipping_near=0.05,
        clipping_far=10.0,
        z_near=0.4,
        z_far=6.0,
        X_PB=X_WB,
        renderer_name="vtk",
        renderer_class="RenderEngineVtk",
        rgb=True,
        depth=True,
        label=False,
        lcm_bus="default",
    )


@dc.dataclass(kw_only=True)
class ArmConfig:
    """Which arm, where, and how it starts."""

    # One of available_arms(): "gen3_7dof" or "gen3_6dof".
    model: str = "gen3_7dof"
    # Model instance name; the station's ports are "<name>.position", ...
    name: str = "arm"
    # Pose of the arm base R in the world.
    X_WR: Transform = dc.field(default_factory=Transform)
    # Named configuration of the arm spec to start in (used when initial_position is empty).
    initial_configuration: str = "side_grasp"
    # Initial joint positions (rad), one per arm joint; overrides initial_configuration.
    initial_position: list[float] = dc.field(default_factory=list)


@dc.dataclass(kw_only=True)
class HandConfig:
    """Which hand, and how it starts."""

    # One of available_hands(): "inspire", "leap" or "shadow".
    model: str = "inspire"
    # Model instance name; the station's ports are "<name>.position", ...
    name: str = "hand"
    # Named configuration of the hand spec to start in: "open" or one of the spec's
    # configurations (used when initial_position is empty); empty = the spec's
    # "power_preshape" if it has one, else "open".
    initial_configuration: str = ""
    # Initial actuator positions (rad), one per actuator; overrides initial_configuration.
    initial_position: list[float] = dc.field(default_factory=list)
    # Period of the simulated hand's on-board servo logic (position clamp, force ceiling), s;
    # at least the plant's time step. 5 ms = 200 Hz: faster than the Inspire's host interface
    # (FORCE_ACT read at ~98 Hz over Modbus RTU, reference models_and_hardware.md section 1.4,
    # "Observed loop rates"), slower than the 1 kHz plant, whose cost it then does not double.
    servo_period: float = 0.005

    def configuration_name(self, spec) -> str:
        """The configuration the hand starts in, resolving the empty default."""
        if self.initial_configuration:
            return self.initial_configuration
        return "power_preshape" if "power_preshape" in spec.configurations else "open"


@dc.dataclass(kw_only=True)
class ObjectConfig:
    """One free object from the catalogue."""

    # One of available_objects(), or the path of an object spec file (.yaml), e.g. a user's
    # mesh made by omnidex_drake.objects.user_mesh.make_user_object.
    model: str = "can"
    # Model instance name (unique in the scenario); empty = the model name.
    name: str = ""
    # Pose of the object frame O in the world (O sits at the footprint centre, so z = table
    # height rests it on the table).
    X_WO: Transform = dc.field(default_factory=Transform)
    # Put the object, upright, on the table under the hand's grasp centre (hand spec
    # grasp_center_H at the initial arm configuration), keeping X_WO's yaw; X_WO's
    # translation is then ignored.
    place_at_grasp_center: bool = False

    @property
    def instance_name(self) -> str:
        return self.name or (Path(self.model).stem if self.model.endswith(".yaml") else self.model)


@dc.dataclass(kw_only=True)
class TableConfig:
    """The table the arm stands on."""

    # Whether the scene has the table.
    enabled: bool = True
    # Pose of the table frame (on the top surface, under the arm base) in the world.
    X_WT: Transform = dc.field(default_factory=Transform)


def _default_plant_config() -> MultibodyPlantConfig:
    # DESIGN.md "Simulation settings that work": discrete SAP (lagged), 2 ms steps (DESIGN.md:
    # 1-2 ms for grasping; drake_notes.md section 3.7 recommends 2 ms), hydroelastic with
    # point-contact fallback, sap_near_rigid_threshold 0 for light fingers on a heavy arm
    # (RobotLocomotion/drake#19218, reference drake_notes.md section 3.2). 2 ms runs an episode
    # about twice as fast as 1 ms with the same outcomes: every grasp of
    # benchmarks/grasp_execution.py parts (b) and (c) (8 objects × force on/off, 3 hands × can,
    # mug, bottle) ended the same way at 1, 2 and 3 ms (2026-12-20).
    return MultibodyPlantConfig(
        time_step=0.002,
        contact_model="hydroelastic_with_fallback",
        discrete_contact_approximation="lagged",
        sap_near_rigid_threshold=0.0,
        contact_surface_representation="polygon",
    )


def _default_objects() -> list[ObjectConfig]:
    # A soup can on the table, in front of the palm of the hand's side-grasp configuration
    # (tests/test_station.py checks that the closing hand grips it).
    return [ObjectConfig(model="can", place_at_grasp_center=True)]


@dc.dataclass(kw_only=True)
class Scenario:
    """A complete station description; the defaults are the embedded default scene."""

    # The arm, mounted at X_WR.
    arm: ArmConfig = dc.field(default_factory=ArmConfig)
    # The hand, welded to the arm's end effector through the wrist adapter.
    hand: HandConfig = dc.field(default_factory=HandConfig)
    # The table.
    table: TableConfig = dc.field(default_factory=TableConfig)
    # The free objects.
    objects: list[ObjectConfig] = dc.field(default_factory=_default_objects)
    # Instance name of the object the task is about (exported as "object.pose"); empty = the
    # first object.
    target_object: str = ""
    # RGB-D cameras, keyed by name; ports "<name>.rgb_image" and "<name>.depth_image".
    cameras: dict[str, CameraConfig] = dc.field(
        default_factory=lambda: {"camera": d455_camera_config()}
    )
    # Plant settings (time step, contact model); see DESIGN.md.
    plant_config: MultibodyPlantConfig = dc.field(default_factory=_default_plant_config)
    # Simulator settings (the plant is discrete, so the integrator hardly matters).
    simulator_config: SimulatorConfig = dc.field(
        default_factory=lambda: SimulatorConfig(
            max_step_size=0.01, use_error_control=False, target_realtime_rate=0.0
        )
    )
    # Meshcat visualisation settings (used when a Meshcat is given).
    visualization: VisualizationConfig = dc.field(
        default_factory=lambda: VisualizationConfig(publish_contacts=True, publish_period=1 / 64)
    )
    # LCM buses; the default goes nowhere (memq://null), so nothing leaves the process.
    lcm_buses: dict[str, DrakeLcmParams] = dc.field(
        default_factory=lambda: {"default": DrakeLcmParams(lcm_url="memq://null")}
    )
    # Model perfect gravity compensation of the arm and hand controllers (as Kinova's and
    # Inspire's position servos do): gravity acts on the objects only.
    gravity_compensation: bool = True
    # Hardware drivers keyed by the model instance (arm.name, hand.name) or camera name they
    # drive, used by make_station(..., hardware=True): !KinovaArmDriver, !InspireHandDriver,
    # !RealSenseDriver, !RecordedFramesDriver (station/drivers.py). The simulation ignores them.
    drivers: dict[str, Driver] = dc.field(default_factory=dict)

    @property
    def target_instance(self) -> str:
        return self.target_object or (self.objects[0].instance_name if self.objects else "")

    def validate(self) -> None:
        """Checks names and values; raises ScenarioError naming the field and allowed values."""
        _validate(self)


def _check_transform(field: str, X: Transform) -> RigidTransform:
    try:
        X_ = X.GetDeterministicValue()
    except Exception as e:  # noqa: BLE001 - rethrown with the field name
        raise ScenarioError(f"{field}: not a deterministic transform ({e})") from e
    if not np.all(np.isfinite(X_.GetAsMatrix4())):
        raise ScenarioError(f"{field}: contains NaN or infinity")
    if X.base_frame not in (None, "", "world"):
        raise ScenarioError(f"{field}: base_frame must be the world, not {X.base_frame!r}")
    return X_


def _validate(s: Scenario) -> None:
    arms, hands, objects = available_arms(), available_hands(), available_objects()
    if s.arm.model not in arms:
        raise ScenarioError(f"arm.model: unknown arm {s.arm.model!r}; allowed values: {arms}")
    if s.hand.model not in hands:
        raise ScenarioError(f"hand.model: unknown hand {s.hand.model!r}; allowed values: {hands}")
    try:
        arm_spec = load_arm_spec(s.arm.model)
    except (FileNotFoundError, ValueError) as e:
        raise ScenarioError(f"arm.model: {e}") from e
    try:
        hand_spec = load_hand_spec(s.hand.model)
    except (FileNotFoundError, ValueError) as e:
        raise ScenarioError(f"hand.model: {e}") from e
    _check_transform("arm.X_WR", s.arm.X_WR)
    _check_transform("table.X_WT", s.table.X_WT)
    if s.arm.initial_position:
        _check_vector("arm.initial_position", s.arm.initial_position, len(arm_spec.joints))
    elif s.arm.initial_configuration not in arm_spec.configurations:
        raise ScenarioError(
            f"arm.initial_configuration: {s.arm.initial_configuration!r} is not a configuration "
            f"of {s.arm.model}; allowed values: {sorted(arm_spec.configurations)}"
        )
    if s.hand.initial_position:
        _check_vector("hand.initial_position", s.hand.initial_position, len(hand_spec.actuators))
    elif s.hand.configuration_name(hand_spec) not in ["open", *hand_spec.configurations]:
        raise ScenarioError(
            f"hand.initial_configuration: {s.hand.initial_configuration!r} is not a configuration "
            f"of {s.hand.model}; allowed values: {['open', *sorted(hand_spec.configurations)]}"
        )
    names = [s.arm.name, s.hand.name, "adapter"] + (["table"] if s.table.enabled else [])
    for i, o in enumerate(s.objects):
        if o.model not in objects and not o.model.endswith(".yaml"):
            raise ScenarioError(
                f"objects[{i}].model: unknown object {o.model!r}; allowed values: {objects} "
                "or the path of an object spec (.yaml)"
            )
        try:
            load_object_spec(o.model)
        except (FileNotFoundError, ValueError) as e:
            raise ScenarioError(f"objects[{i}].model: {e}") from e
        _check_transform(f"objects[{i}].X_WO", o.X_WO)
        names.append(o.instance_name)
    for field, name in (("arm.name", s.arm.name), ("hand.name", s.hand.name)):
        if not name.isidentifier():
            raise ScenarioError(f"{field}: {name!r} is not a valid instance name")
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise ScenarioError(f"model instance names repeat: {dupes}; give objects distinct names")
    if s.target_object and s.target_object not in [o.instance_name for o in s.objects]:
        raise ScenarioError(
            f"target_object: {s.target_object!r} is not an object of the scenario; allowed "
            f"values: {[o.instance_name for o in s.objects]}"
        )
    ts = s.plant_config.time_step
    if not (math.isfinite(ts) and ts > 0):
        raise ScenarioError(f"plant_config.time_step: must be positive (discrete SAP), got {ts}")
    if s.plant_config.discrete_contact_approximation not in ("lagged", "similar", "sap"):
        raise ScenarioError(
            "plant_config.discrete_contact_approximation: "
            f"{s.plant_config.discrete_contact_approximation!r} is not allowed (TAMSI drops the "
            "hand's couplers); allowed values: ['lagged', 'similar', 'sap']"
        )
    for cam_name, cam in s.cameras.items():
        if not cam_name.isidentifier():
            raise ScenarioError(f"cameras: {cam_name!r} is not a valid camera name")
        _check_transform(f"cameras.{cam_name}.X_PB", cam.X_PB)
    _validate_drivers(s)


def _validate_drivers(s: Scenario) -> None:
    kinds = {s.arm.name: (KinovaArmDriver,), s.hand.name: (InspireHandDriver,)}
    for cam_name in s.cameras:
        kinds[cam_name] = typing.get_args(CameraDriver)
    for key, driver in s.drivers.items():
        if key not in kinds:
            raise ScenarioError(
                f"drivers.{key}: names no model instance or camera of the scenario; allowed "
                f"keys: {sorted(kinds)}"
            )
        if not isinstance(driver, kinds[key]):
            raise ScenarioError(
                f"drivers.{key}: a {type(driver).__name__} cannot drive it; allowed: "
                f"{[k.__name__ for k in kinds[key]]}"
            )
        if isinstance(driver, InspireHandDriver) and s.hand.model != "inspire":
            raise ScenarioError(
                f"drivers.{key}: an InspireHandDriver drives the Inspire hand, but hand.model is "
                f"{s.hand.model!r} (the Leap and Shadow hands have no driver here)"
            )
        period = driver.period_s if isinstance(driver, KinovaArmDriver) else driver.driver.period_s
        if not (math.isfinite(period) and period > 0):
            raise ScenarioError(f"drivers.{key}: the period must be positive, got {period}")


def _check_vector(field: str, values: list[float], n: int) -> None:
    if len(values) != n:
        raise ScenarioError(f"{field}: expected {n} values, got {len(values)}")
    if not np.all(np.isfinite(values)):
        raise ScenarioError(f"{field}: contains NaN or infinity")


def load_scenario(
    *, filename: str | Path | None = None, data: str | None = None, validate: bool = True
) -> Scenario:
    """Loads a scenario from a YAML file and/or YAML text (text overrides the file).

    Fields that are absent keep the defaults of ``Scenario()``. Camera entries named in the
    YAML replace the default camera; ``cameras: {}`` removes it.

    Raises:
        ScenarioError: for a missing file, malformed YAML, an unknown field, or a value that
            fails ``Scenario.validate()``.
    """
    result = Scenario()
    try:
        if filename is not None:
            path = Path(filename)
            if not path.is_file():
                raise ScenarioError(f"scenario file {str(path)!r} does not exist")
            result = yaml_load_typed(
                schema=Scenario, filename=str(path), defaults=result, retain_map_defaults=False
            )
        if data is not None:
            result = yaml_load_typed(
                schema=Scenario, data=data, defaults=result, retain_map_defaults=False
            )
    except ScenarioError:
        raise
    except Exception as e:  # noqa: BLE001 - yaml errors become ScenarioError with the source
        source = str(filename) if filename is not None else "scenario text"
        raise ScenarioError(f"{source}: {e}") from e
    if validate:
        result.validate()
    return result


def save_scenario(scenario: Scenario, filename: str | Path) -> None:
    """Writes ``scenario`` as YAML that ``load_scenario`` reads back unchanged."""
    Path(filename).write_text(yaml_dump_typed(scenario, schema=Scenario))
