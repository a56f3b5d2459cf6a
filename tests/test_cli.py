"""End-to-end tests of the ``omnidex`` command: the main job's files, diagram, list, bad input."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

OMNIDEX = [sys.executable, "-m", "omnidex_drake.cli"]


def run(*args, cwd=None):
    return subprocess.run([*OMNIDEX, *args], capture_output=True, text=True, timeout=600, cwd=cwd)


def test_sim_writes_the_recording_summary_plots_and_diagrams(tmp_path):
    out = tmp_path / "demo"
    result = run("sim", "--duration", "0.4", "--out", str(out))
    assert result.returncode == 0, result.stderr
    for name in ("recording.html", "summary.json", "forces.png", "joints.png", "station.dot"):
        assert (out / name).is_file(), name
    html = (out / "recording.html").read_text()
    assert "<html" in html.lower() and len(html) > 100_000  # meshcat.js is inlined
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sim_time_s"] == pytest.approx(0.4)
    assert summary["hand"] == "inspire" and summary["arm"] == "gen3_7dof"
    assert set(summary["max_finger_force_N"]) == {"thumb", "index", "middle", "ring", "pinky"}
    assert summary["real_time_factor"] > 0
    assert "real-time factor" in result.stdout


def test_sim_with_another_hand_and_arm_and_no_recording(tmp_path):
    result = run(
        "sim",
        "--hand",
        "leap",
        "--arm",
        "gen3_6dof",
        "--duration",
        "0.1",
        "--no-recording",
        "--out",
        str(tmp_path),
    )
    assert result.returncode == 0, result.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["hand"] == "leap" and summary["arm"] == "gen3_6dof"
    assert not (tmp_path / "recording.html").exists()


def test_diagram_from_a_scenario_file(tmp_path):
    scenario = Path(__file__).parents[1] / "diagrams" / "scenarios" / "clutter.yaml"
    result = run("diagram", "--scenario", str(scenario), "--out", str(tmp_path))
    assert result.returncode == 0, result.stderr
    dot = (tmp_path / "station.dot").read_text()
    assert "hand.force_limit" in dot and "mug.pose" in dot
    execution = (tmp_path / "grasp_execution.dot").read_text()
    assert "sequencer" in execution and "hand_controller" in execution


def test_list_names_the_catalogue():
    result = run("list")
    assert result.returncode == 0
    for name in ("gen3_7dof", "inspire", "shadow", "mug", "egg"):
        assert name in result.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["--hand", "allegro"], "--hand: unknown hand 'allegro'"),
        (["--arm", "ur5"], "--arm: unknown arm 'ur5'"),
        (["--scenario", "missing.yaml"], "does not exist"),
    ],
)
def test_bad_input_fails_with_a_named_error_and_writes_nothing(tmp_path, args, message):
    out = tmp_path / "out"
    result = run("sim", *args, "--out", str(out))
    assert result.returncode == 2
    assert message in result.stderr
    assert not out.exists()


def test_a_malformed_scenario_names_the_field(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("hand: {model: inspire, initial_position: [0, 0]}\n")
    result = run("diagram", "--scenario", str(bad), "--out", str(tmp_path / "out"))
    assert result.returncode == 2
    assert "hand.initial_position: expected 6 values" in result.stderr
