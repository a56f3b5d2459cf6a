"""The hardware branch of ``make_station`` (issue 7, item 5): the scenario's driver configs as
tagged YAML variants, the station on the drivers with the simulated station's port names, the
devices opened and closed with it, and the full grasp sequence run in real time against the
emulators on every Inspire link (``omnidex grasp --hardware``)."""

import dataclasses as dc
import json
import threading
from pathlib import Path

import numpy as np
import pytest

from omnidex_drake.evaluation.grasp_episode import GraspInputError, GraspRunConfig
from omnidex_drake.evaluation.hardware_grasp import (
    HARDWARE_RUN_CONFIG,
    compare_with_device_simulation,
    run_hardware_grasp,
)
from omnidex_drake.evaluation.station_grasp import demo_scenario, station_grasp
from omnidex_drake.hardware.inspire_emulator import EmulatedHandConfig
from omnidex_drake.hardware.inspire_transports import (
    CanTransportConfig,
    ModbusRtuTransportConfig,
    ModbusTcpTransportConfig,
    SerialTransportConfig,
)
from omnidex_drake.hardware.kinova_system import KORTEX_INSTALL
from omnidex_drake.station import Scenario, ScenarioError, load_scenario, make_station
from omnidex_drake.station.drivers import (
    InspireHandDriver,
    KinovaArmDriver,
    RealSenseDriver,
    RecordedFramesDriver,
)
from omnidex_drake.station.hardware_station import HardwareError, HardwareStation
from omnidex_drake.station.scenario import save_scenario
from tests.emulator_links import CLEAN_RETRIES, CLEAN_STALE_PERIODS, CLEAN_TIMEOUT_S
from tests.test_cli import run

SCENARIOS = Path(__file__).parents[1] / "diagrams" / "scenarios"
# The emulators share the test's cores with the real-time loop, so a reply can miss its timeout
# and a poll can come late while nothing is wrong with the link: the clean runs wait longer
# than the fault-detecting defaults (tests/emulator_links). The fault tests below set their
# own (stale_periods = 2, a link that never answers).
TRANSPORTS = {
    "serial": SerialTransportConfig(timeout_s=CLEAN_TIMEOUT_S, retries=CLEAN_RETRIES),
    "modbus-rtu": ModbusRtuTransportConfig(timeout_s=CLEAN_TIMEOUT_S, retries=CLEAN_RETRIES),
    "modbus-tcp": ModbusTcpTransportConfig(timeout_s=CLEAN_TIMEOUT_S, retries=CLEAN_RETRIES),
    "can": CanTransportConfig(timeout_s=CLEAN_TIMEOUT_S, retries=CLEAN_RETRIES),
}


def _emulated(scenario: Scenario, transport="serial", period_s=0.04) -> Scenario:
    s = dc.replace(scenario, cameras={})
    hand = InspireHandDriver(transport=TRANSPORTS[transport], emulate=True)
    hand.driver.period_s = period_s
    hand.driver.stale_periods = CLEAN_STALE_PERIODS
    s.drivers = {"arm": KinovaArmDriver(emulate=True), "hand": hand}
    return s


@pytest.fixture(scope="module")
def can_grasp():
    return station_grasp(demo_scenario("inspire", "can"))


def test_the_shipped_hardware_scenarios_load_and_round_trip(tmp_path):
    hil = load_scenario(filename=SCENARIOS / "hil.yaml")
    assert isinstance(hil.drivers["arm"], KinovaArmDriver) and hil.drivers["arm"].emulate
    hand = hil.drivers["hand"]
    assert isinstance(hand, InspireHandDriver) and hand.emulate
    assert isinstance(hand.transport, SerialTransportConfig)
    real = load_scenario(filename=SCENARIOS / "hardware.yaml")
    assert isinstance(real.drivers["hand"].transport, ModbusTcpTransportConfig)
    assert real.drivers["hand"].transport.host == "192.168.11.210"
    assert isinstance(real.drivers["camera"], RealSenseDriver)
    assert not any(getattr(d, "emulate", False) for d in real.drivers.values())
    for s in (hil, real):
        save_scenario(s, tmp_path / "s.yaml")
        assert load_scenario(filename=tmp_path / "s.yaml").drivers == s.drivers


@pytest.mark.parametrize(
    "yaml, message",
    [
        ("drivers: {gripper: !KinovaArmDriver {}}", "drivers.gripper: names no model instance"),
        ("drivers: {arm: !InspireHandDriver {}}", "a InspireHandDriver cannot drive it"),
        ("drivers: {camera: !KinovaArmDriver {}}", "allowed: ['RealSenseDriver'"),
        (
            "hand: {model: leap}\ndrivers: {hand: !InspireHandDriver {}}",
            "hand.model is 'leap'",
        ),
        ("drivers: {arm: !KinovaArmDriver {period_s: 0}}", "the period must be positive"),
        ("drivers: {hand: !Robotiq {}}", "Robotiq"),
    ],
)
def test_bad_driver_configs_name_the_problem(yaml, message):
    with pytest.raises(ScenarioError, match=message.replace("[", r"\[").replace("(", r"\(")):
        load_scenario(data=yaml)


def test_the_hardware_station_needs_the_arm_and_hand_drivers():
    s = dc.replace(Scenario(), cameras={})
    with pytest.raises(ScenarioError, match=r"drivers\.hand: the hardware station needs"):
        make_station(s, hardware=True)
    s.drivers = {"hand": InspireHandDriver(emulate=True)}
    with pytest.raises(ScenarioError, match=r"drivers\.arm: .*!KinovaArmDriver"):
        make_station(s, hardware=True)
    s = _emulated(Scenario())
    s.cameras = Scenario().cameras  # a camera without a driver
    with pytest.raises(ScenarioError, match=r"drivers\.camera: .*!RealSenseDriver"):
        make_station(s, hardware=True)


def test_the_hardware_station_has_the_sim_stations_ports():
    sim = make_station(dc.replace(Scenario(), cameras={}))
    with make_station(_emulated(Scenario()), hardware=True) as station:
        assert isinstance(station, HardwareStation)
        for kind, n, get in (
            ("input", sim.num_input_ports(), sim.get_input_port),
            ("output", sim.num_output_ports(), sim.get_output_port),
        ):
            for i in range(n):
                port = get(i)
                name = port.get_name()
                if not name.startswith(("arm.", "hand.")):
                    continue  # the sim-only ground truth
                other = (
                    station.GetInputPort(name) if kind == "input" else station.GetOutputPort(name)
                )
                assert other.size() == port.size(), name
        for sim_only in ("contact_results", "body_poses", "object.pose"):
            assert not station.HasOutputPort(sim_only)
        assert station.HasOutputPort("hand.fault")
    assert station.devices.closed and station.devices.hand_emulator.serving == []


def test_camera_drivers_feed_the_stations_camera_ports(tmp_path):
    from omnidex_drake.hardware.realsense import record_frames_from_scenario

    scenario = Scenario()
    record_frames_from_scenario(scenario=scenario, camera="camera", path=tmp_path / "rec.npz")
    s = _emulated(Scenario())
    s.cameras = scenario.cameras
    s.drivers["camera"] = RecordedFramesDriver()
    s.drivers["camera"].frames.path = str(tmp_path / "rec.npz")
    with make_station(s, hardware=True) as station:
        context = station.CreateDefaultContext()
        station.ExecuteInitializationEvents(context)
        rgb = station.GetOutputPort("camera.rgb_image").Eval(context)
        depth = station.GetOutputPort("camera.depth_image").Eval(context)
        cam = scenario.cameras["camera"]
        assert (rgb.width(), rgb.height()) == (cam.width, cam.height)
        assert (depth.width(), depth.height()) == (cam.width, cam.height)
        d = np.asarray(depth.data)
        assert np.isfinite(d).any() and np.nanmax(d[np.isfinite(d)]) < 5.0


def test_a_device_that_cannot_be_opened_is_named_and_nothing_stays_open():
    threads = threading.active_count()
    s = _emulated(Scenario())
    s.drivers["arm"] = KinovaArmDriver()  # the real arm: the Kortex API is not installed here
    with pytest.raises(ImportError) as e:
        make_station(s, hardware=True)
    assert str(e.value) == KORTEX_INSTALL
    assert threading.active_count() == threads  # the hand emulator was stopped
    s.drivers["hand"] = InspireHandDriver(
        transport=SerialTransportConfig(port="/dev/omnidex-no-such-port", timeout_s=0.01)
    )
    with pytest.raises(HardwareError, match="omnidex-no-such-port"):
        make_station(s, hardware=True)


def test_a_bad_grasp_is_refused_before_any_device_opens(can_grasp):
    threads = threading.active_count()
    bad = dc.replace(can_grasp, actuators_squeeze=[np.nan] * len(can_grasp.actuators_squeeze))
    with pytest.raises(GraspInputError, match="NaN"):
        run_hardware_grasp(scenario=_emulated(demo_scenario("inspire", "can")), grasp=bad)
    leap = demo_scenario("leap", "can")
    with pytest.raises(GraspInputError, match="the grasp is for the 'inspire' hand"):
        run_hardware_grasp(scenario=dc.replace(leap, cameras={}), grasp=can_grasp)
    assert threading.active_count() == threads


@pytest.fixture(scope="module")
def device_simulation(can_grasp):
    """The grasp on the station's pure-simulation twin (the same device models in sim time)."""
    s = _emulated(demo_scenario("inspire", "can"))
    config = GraspRunConfig(**HARDWARE_RUN_CONFIG)
    return run_hardware_grasp(scenario=s, grasp=can_grasp, config=config, simulate_devices=True)


def test_the_device_simulation_is_deterministic_and_grasps(can_grasp, device_simulation):
    sim = device_simulation
    assert sim.success and sim.final_phase == "DONE", sim.failure
    assert sim.commands_beyond_limits is None and sim.emulated == ["arm", "hand"]
    assert sorted(sim.locked_fingers) == sorted(sim.target_force_N)
    again = run_hardware_grasp(
        scenario=_emulated(demo_scenario("inspire", "can")),
        grasp=can_grasp,
        config=GraspRunConfig(**HARDWARE_RUN_CONFIG),
        simulate_devices=True,
    )
    for field in ("phase_times_s", "final_finger_force_N", "max_finger_force_N"):
        assert getattr(again, field) == getattr(sim, field), field
    assert sim.real_time_factor > 1.0  # not in real time


@pytest.mark.parametrize("transport", list(TRANSPORTS))
def test_the_full_grasp_sequence_runs_against_the_emulators(
    transport, can_grasp, device_simulation, tmp_path
):
    s = _emulated(demo_scenario("inspire", "can"), transport=transport)
    config = GraspRunConfig(**HARDWARE_RUN_CONFIG)
    outcome = run_hardware_grasp(scenario=s, grasp=can_grasp, config=config, out_dir=tmp_path)
    assert outcome.success, outcome.failure
    assert outcome.final_phase == "DONE" and outcome.emulated == ["arm", "hand"]
    assert list(outcome.phase_times_s) == [
        "MOVE_TO_PREGRASP",
        "OPEN",
        "ADVANCE",
        "CLOSE",
        "LIFT",
        "HOLD",
        "DONE",
    ]
    assert outcome.commands_beyond_limits == 0 and not outcome.faults
    assert sorted(outcome.locked_fingers) == sorted(outcome.target_force_N)
    # every finger holds near its target: at most the force gained in one poll above it (the
    # emulated can's spring, 10 g per count, closing 2.4 s from q_pre to q_squeeze, 40 ms),
    # and at most one spring count below it (the held angle may settle back by one count:
    # on 2026-12-24 the thumb held 5.0995 N against a 5.1338 N target in some runs, at fe424d1
    # as at later commits, depending on when the polls fell)
    count_N = EmulatedHandConfig().stiffness_g_per_count * 9.81e-3
    for finger, target in outcome.target_force_N.items():
        assert target - count_N <= outcome.final_finger_force_N[finger] <= target + 3.0, finger
        assert outcome.max_finger_force_N[finger] <= 9.81 + 0.1  # the FORCE_SET ceiling
    assert 0.8 <= outcome.real_time_factor <= 1.05
    assert outcome.loop_rate_hz > 0.8 * outcome.theoretical_rate_hz
    record = json.loads((tmp_path / "outcome.json").read_text())
    assert record["success"] and (tmp_path / "forces.png").is_file()
    # the same phases at the same times, and the same forces within one poll of closing, as
    # the pure simulation of the devices
    match = compare_with_device_simulation(
        hardware=outcome, simulation=device_simulation, scenario=s
    )
    assert match.matches, match.mismatch
    assert match.max_phase_time_diff_s <= match.phase_time_tolerance_s


def test_a_hand_fault_stops_the_grasp_in_the_safe_state(can_grasp, monkeypatch):
    from omnidex_drake.hardware.inspire_emulator import Fault, InspireEmulator

    started = []
    original = InspireEmulator.start

    def start(self):
        started.append(self)
        return original(self)

    monkeypatch.setattr(InspireEmulator, "start", start)
    s = _emulated(demo_scenario("inspire", "can"))
    # the link dies for good 30 polls in: during the approach
    s.drivers["hand"].driver.stale_periods = 2
    timer = threading.Timer(
        1.2, lambda: started[0].inject(fault=Fault.NO_REPLY, transport="serial", count=10**6)
    )
    timer.start()
    try:
        outcome = run_hardware_grasp(
            scenario=s, grasp=can_grasp, config=GraspRunConfig(**HARDWARE_RUN_CONFIG)
        )
    finally:
        timer.cancel()
    assert not outcome.success and outcome.failure.startswith("hand fault: ")
    assert "timeout" in outcome.failure or "no reply" in outcome.failure
    assert outcome.safe_state_reached and outcome.arm_stopped
    assert outcome.commands_beyond_limits == 0


def test_cli_grasp_on_the_hil_scenario(can_grasp, tmp_path):
    path = tmp_path / "can.json"
    can_grasp.save(path)
    result = run(
        "grasp",
        "--hardware",
        "--scenario",
        str(SCENARIOS / "hil.yaml"),
        "--grasp",
        str(path),
        "--out",
        str(tmp_path / "out"),
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert "SUCCESS" in result.stdout and "on hardware" in result.stdout
    outcome = json.loads((tmp_path / "out" / "outcome.json").read_text())
    assert outcome["success"] and outcome["commands_beyond_limits"] == 0
    assert outcome["theoretical_rate_hz"] == pytest.approx(25.0)
    assert "vs. the devices' pure simulation: matches" in result.stdout
    assert (tmp_path / "out" / "device_simulation.json").is_file()
    result = run("grasp", "--hardware", "--grasp", str(path), "--out", str(tmp_path / "o2"))
    assert result.returncode == 2 and "--hardware needs --scenario" in result.stderr


def test_the_comparison_flags_a_run_that_differs(device_simulation):
    s = _emulated(demo_scenario("inspire", "can"))
    same = compare_with_device_simulation(
        hardware=device_simulation, simulation=device_simulation, scenario=s
    )
    assert same.matches and same.max_phase_time_diff_s == 0.0
    stronger = dc.replace(
        device_simulation,
        final_finger_force_N={
            f: v + 2 * same.force_tolerance_N[f]
            for f, v in device_simulation.final_finger_force_N.items()
        },
    )
    late = dc.replace(
        device_simulation,
        phase_times_s={k: v + 0.5 for k, v in device_simulation.phase_times_s.items()},
        locked_fingers=device_simulation.locked_fingers[1:],
    )
    for bad, words in ((stronger, "force off by"), (late, "a phase starts")):
        result = compare_with_device_simulation(
            hardware=bad, simulation=device_simulation, scenario=s
        )
        assert not result.matches and words in result.mismatch
    assert (
        "locked"
        in compare_with_device_simulation(
            hardware=late, simulation=device_simulation, scenario=s
        ).mismatch
    )


def test_the_emulated_station_has_the_hardware_stations_ports():
    from omnidex_drake.station.emulated_station import make_emulated_station

    s = _emulated(Scenario())
    twin = make_emulated_station(s)
    with make_station(s, hardware=True) as station:
        for i in range(twin.num_input_ports()):
            name = twin.get_input_port(i).get_name()
            assert station.GetInputPort(name).size() == twin.get_input_port(i).size()
        for i in range(twin.num_output_ports()):
            name = twin.get_output_port(i).get_name()
            assert station.GetOutputPort(name).size() == twin.get_output_port(i).size()
    assert twin.hand_limits[0].shape == station.hand_limits[0].shape
