"""The standard HIL grasp against its pure simulation (issue 7): ``EmulatedHandSystem`` reports
what the driver reads from the emulator, in the same units and order; the pure-simulation grasp
(``run_sim_grasp``) is deterministic and locks every finger at F_target; and the grasp in real
time over each of the four transports logs finger forces, positions and lock times that match
the pure simulation within the tolerances ``SIM_MATCH_*`` of ``hardware/hil.py``."""

import dataclasses as dc
import json

import numpy as np
import pytest

from omnidex_drake.hardware.emulated_hand_system import (
    EmulatedHandSystem,
    EmulatedHandSystemConfig,
)
from omnidex_drake.hardware.hil import (
    HilConfig,
    SimComparison,
    compare_hil_to_sim,
    final_force_band,
    run_hil_grasp,
    run_sim_grasp,
)
from omnidex_drake.hardware.inspire_emulator import (
    TRANSPORTS,
    EmulatedHandConfig,
    InspireEmulator,
    InspireEmulatorConfig,
)
from omnidex_drake.hardware.inspire_transports import InspireHand, make_transport
from tests.emulator_links import CLEAN_RETRIES, CLEAN_STALE_PERIODS, CLEAN_TIMEOUT_S

# Every DoF at its own angle and with its own sensor offset, so that a mixed-up device order or
# unit shows.
DISTINCT = EmulatedHandConfig(
    initial_angle=[100, 250, 400, 550, 700, 850],
    force_offset_g=[50, 120, 190, 260, 330, 400],
)


def test_emulated_hand_system_reads_what_the_driver_reads():
    system = EmulatedHandSystem(config=EmulatedHandSystemConfig(name="right", hand=DISTINCT))
    names = {system.get_input_port(i).get_name() for i in range(system.num_input_ports())}
    names |= {system.get_output_port(i).get_name() for i in range(system.num_output_ports())}
    assert names == {
        "right.position",
        "right.force_limit",
        "right.position_measured",
        "right.force_measured",
    }
    context = system.CreateDefaultContext()
    q_sim = system.GetOutputPort("right.position_measured").Eval(context)
    f_sim = system.GetOutputPort("right.force_measured").Eval(context)
    emu_config = InspireEmulatorConfig(hand=DISTINCT, modbus_rtu=False, modbus_tcp=False, can=False)
    with InspireEmulator(config=emu_config) as emu:
        transport = make_transport(config=emu.transport_config(name="serial", timeout_s=0.5))
        with InspireHand(transport=transport) as hand:
            polled = hand.read_state()
    np.testing.assert_array_equal(q_sim, polled.position)
    np.testing.assert_array_equal(f_sim, polled.force)
    assert len(set(np.round(q_sim, 6))) == len(q_sim)  # the DoFs are told apart


def test_pure_simulation_is_deterministic_and_locks_every_finger_at_the_target():
    config = HilConfig()
    first, second = run_sim_grasp(config=config), run_sim_grasp(config=config)
    for field in dc.fields(first):
        a, b = getattr(first, field.name), getattr(second, field.name)
        assert np.array_equal(a, b), field.name
    assert first.times[-1] == pytest.approx(config.duration_s)
    assert np.all(first.locked[:, -1] > 0.5)
    assert np.all(np.abs(first.force[:, -1] - config.target_force_n) <= config.force_tolerance_n)
    assert np.all(first.force <= config.force_ceiling_n + 0.05)
    lock = first.lock_times()
    assert np.all(np.isfinite(lock) & (lock < config.duration_s))
    same = compare_hil_to_sim(hil=first, sim=second, config=config)
    assert same.matches and max(same.max_force_diff_n) == 0.0
    assert max(same.max_position_diff_rad) == 0.0 and max(same.lock_time_diff_s) == 0.0


def test_the_comparison_flags_a_run_that_differs():
    config = HilConfig()
    sim = run_sim_grasp(config=config)
    pressed = dc.replace(sim, force=sim.force + 3.0)  # beyond two periods of spring force
    off = compare_hil_to_sim(hil=pressed, sim=sim, config=config)
    assert not off.matches and "force off by 3.00 N" in off.mismatch
    shifted = np.zeros_like(sim.locked)
    shifted[:, 3:] = sim.locked[:, :-3]
    late = dc.replace(sim, locked=shifted)  # locks 3 periods late
    off = compare_hil_to_sim(hil=late, sim=sim, config=config)
    assert not off.matches and "locked +0.120 s" in off.mismatch


def test_the_final_force_band_allows_one_late_reading_and_no_more():
    # A clean run's verdict: a finger read one period late locks one period's step of spring
    # force higher than the simulation (the case a loaded real-time loop produced, 2026-12-24);
    # two periods late, or short of the target, is a failure.
    config = HilConfig()
    sim = run_sim_grasp(config=config)
    band = final_force_band(config=config)
    step = np.max(np.diff(sim.force, axis=1), axis=1)  # one period of closing (N)
    final = sim.force[:, -1]
    assert np.all(step > 1.0)
    assert np.all((band[:, 0] <= final) & (final <= band[:, 1]))
    assert np.all(final + step <= band[:, 1])  # one period late: still locked at F_target
    assert np.all(final + 2 * step > band[:, 1])  # two periods late: an overshoot
    assert np.all(band[:, 0] == config.target_force_n - config.force_tolerance_n)
    assert np.all(band[:, 1] < config.target_force_n + config.force_tolerance_n + 1.6)


@pytest.mark.parametrize("transport", TRANSPORTS)
def test_hil_grasp_matches_the_pure_simulation(tmp_path, transport):
    # A clean run's link waits longer than the fault-detecting defaults (tests/emulator_links):
    # on a shared, loaded machine a scheduling hiccup must not end the run.
    config = HilConfig(
        transport=transport,
        timeout_s=CLEAN_TIMEOUT_S,
        retries=CLEAN_RETRIES,
        stale_periods=CLEAN_STALE_PERIODS,
    )
    outcome = run_hil_grasp(config=config, out_dir=tmp_path)
    cmp = SimComparison(**outcome.sim_comparison)
    print(
        f"{transport}: max |dF| {np.round(cmp.max_force_diff_n, 3).tolist()} N, "
        f"max |dq| {np.round(cmp.max_position_diff_rad, 4).tolist()} rad, "
        f"|dt_lock| {np.round(cmp.lock_time_diff_s, 3).tolist()} s"
    )
    assert outcome.success, outcome.failure
    assert outcome.matches_sim, cmp.mismatch
    assert cmp.samples == round(config.duration_s / config.period_s) + 1
    for k in range(len(cmp.finger_names)):
        assert cmp.max_force_diff_n[k] <= cmp.force_tolerance_locked_n[k]
        assert cmp.max_position_diff_rad[k] <= cmp.position_tolerance_locked_rad[k]
        assert cmp.lock_time_diff_s[k] <= cmp.lock_time_tolerance_s
    record = json.loads((tmp_path / "outcome.json").read_text())
    assert record["matches_sim"] is True
    assert record["sim_comparison"]["max_force_diff_n"] == cmp.max_force_diff_n
    assert (tmp_path / "forces.png").stat().st_size > 1000


def test_a_faulted_run_is_not_compared():
    outcome = run_hil_grasp(config=HilConfig(transport="can", inject="error-bits"))
    assert outcome.success, outcome.failure
    assert outcome.matches_sim is None and outcome.sim_comparison == {}
