"""The standard HIL grasp (``hardware/hil.py``) in real time against the emulated Inspire hand:
a clean closing on serial and CAN locks every finger at F_target with no command beyond the
limits; an injected fault (no reply on serial, error bits on CAN) ends in the safe state within
two control periods; the command refuses an unknown transport or fault with exit code 2."""

import json
import math

import pytest

from omnidex_drake.hardware.hil import FAULTS, HilConfig, hil_command, run_hil_grasp
from omnidex_drake.hardware.inspire_emulator import TRANSPORTS
from tests.emulator_links import CLEAN_RETRIES, CLEAN_STALE_PERIODS, CLEAN_TIMEOUT_S


@pytest.mark.parametrize("transport", ["serial", "can"])
def test_clean_grasp_locks_every_finger(tmp_path, transport):
    config = HilConfig(
        transport=transport,
        timeout_s=CLEAN_TIMEOUT_S,
        retries=CLEAN_RETRIES,
        stale_periods=CLEAN_STALE_PERIODS,
    )
    outcome = run_hil_grasp(config=config, out_dir=tmp_path)
    print(f"{transport}: {outcome.loop_rate_hz:.1f} Hz, forces {outcome.final_force_n}")
    assert outcome.success, outcome.failure
    assert all(outcome.locked)
    for f, (lo, hi) in zip(outcome.final_force_n, outcome.final_force_band_n, strict=True):
        assert config.target_force_n - config.force_tolerance_n == pytest.approx(lo)
        # above F_target + tolerance: one period's step of the closing (~1.3 N) + rounding
        assert 1.0 < hi - (config.target_force_n + config.force_tolerance_n) < 1.6
        assert lo <= f <= hi
        assert f <= config.force_ceiling_n + 0.05
    assert outcome.commands_beyond_limits == 0 and outcome.frames_received > 0
    assert not outcome.faults and not outcome.safe_state_reached
    assert outcome.theoretical_rate_hz == pytest.approx(1 / config.period_s)
    assert outcome.loop_rate_hz == pytest.approx(outcome.theoretical_rate_hz, rel=0.15)
    record = json.loads((tmp_path / "outcome.json").read_text())
    for key in (
        "success",
        "loop_rate_hz",
        "theoretical_rate_hz",
        "faults",
        "safe_state_reached",
        "safe_state_latency_ms",
        "commands_beyond_limits",
    ):
        assert key in record, key
    assert record["success"] is True and record["safe_state_latency_ms"] is None
    assert (tmp_path / "forces.png").stat().st_size > 1000


def test_a_clean_run_whose_fingers_cannot_reach_f_target_fails_naming_them(tmp_path):
    # F_target above the force ceiling: no finger can lock, and the verdict says so
    config = HilConfig(
        transport="serial",
        timeout_s=CLEAN_TIMEOUT_S,
        retries=CLEAN_RETRIES,
        stale_periods=CLEAN_STALE_PERIODS,
        target_force_n=9.0,
        compare_with_sim=False,
    )
    outcome = run_hil_grasp(config=config, out_dir=tmp_path)
    assert not outcome.success and not any(outcome.locked)
    assert outcome.failure.startswith("not locked in the final-force band: thumb ")
    assert "(band 7.50.." in outcome.failure and "locked False" in outcome.failure
    assert all(f <= config.force_ceiling_n + 0.05 for f in outcome.final_force_n)
    assert outcome.commands_beyond_limits == 0


@pytest.mark.parametrize(
    ("transport", "fault", "reason"),
    [("serial", "no-reply", "timeout"), ("can", "error-bits", "device")],
)
def test_injected_fault_reaches_the_safe_state_within_two_periods(
    tmp_path, transport, fault, reason
):
    config = HilConfig(transport=transport, inject=fault)
    outcome = run_hil_grasp(config=config, out_dir=tmp_path)
    print(f"{transport} {fault}: safe state {outcome.safe_state_latency_ms:.1f} ms after")
    assert outcome.success, outcome.failure
    assert outcome.safe_state_reached and outcome.safe_acknowledged
    assert 0 <= outcome.safe_state_latency_ms < 2e3 * config.period_s
    assert outcome.faults and reason in outcome.faults[0], outcome.faults
    assert outcome.commands_beyond_limits == 0
    record = json.loads((tmp_path / "outcome.json").read_text())
    assert record["inject"] == fault and math.isfinite(record["safe_state_latency_ms"])


def test_bad_input_exits_2_naming_the_allowed_values(tmp_path, capsys):
    assert hil_command(transport="rs232", inject="", out=tmp_path) == 2
    said = capsys.readouterr().out
    assert all(t in said for t in TRANSPORTS), said
    assert hil_command(transport="serial", inject="gremlins", out=tmp_path) == 2
    said = capsys.readouterr().out
    assert all(f in said for f in FAULTS), said
    assert not (tmp_path / "outcome.json").exists()
    with pytest.raises(ValueError, match="no-reply"):
        run_hil_grasp(config=HilConfig(inject="gremlins"))
    for bad in ({"retries": -1}, {"stale_periods": -2}, {"timeout_s": -0.1}):
        with pytest.raises(ValueError, match="must be >= 0"):
            run_hil_grasp(config=HilConfig(**bad), out_dir=tmp_path)
    assert not (tmp_path / "outcome.json").exists()


def test_omnidex_hil_command_line_names_a_bad_transport(tmp_path):
    from typer.testing import CliRunner

    from omnidex_drake.cli import app

    result = CliRunner().invoke(app, ["hil", "--transport", "usb", "--out", str(tmp_path)])
    assert result.exit_code == 2 and "modbus-tcp" in result.output
