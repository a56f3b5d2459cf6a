"""The station: the scenario description and the Diagram built from it (simulated, or on the
scenario's hardware drivers)."""

from omnidex_drake.station.drivers import (
    InspireHandDriver,
    KinovaArmDriver,
    RealSenseDriver,
    RecordedFramesDriver,
)
from omnidex_drake.station.scenario import (
    ArmConfig,
    HandConfig,
    ObjectConfig,
    Scenario,
    ScenarioError,
    TableConfig,
    d455_camera_config,
    load_scenario,
    look_at,
    save_scenario,
)
from omnidex_drake.station.sim_station import (
    closed_hand_position,
    hand_joint_limits,
    make_station,
    open_hand_position,
    scenario_directives,
    station_plant,
)

__all__ = [
    "InspireHandDriver",
    "KinovaArmDriver",
    "RealSenseDriver",
    "RecordedFramesDriver",
    "ArmConfig",
    "HandConfig",
    "ObjectConfig",
    "Scenario",
    "ScenarioError",
    "TableConfig",
    "closed_hand_position",
    "d455_camera_config",
    "hand_joint_limits",
    "load_scenario",
    "look_at",
    "make_station",
    "open_hand_position",
    "save_scenario",
    "scenario_directives",
    "station_plant",
]
