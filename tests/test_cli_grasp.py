"""End-to-end tests of ``omnidex grasp``: a grasp executed on a catalogue object and on a user's
own mesh, and bad grasp files refused before anything moves."""

import dataclasses as dc
import json

import numpy as np
import pytest
import trimesh

from omnidex_drake.evaluation.station_grasp import demo_scenario, station_grasp
from omnidex_drake.objects.user_mesh import make_user_object
from omnidex_drake.station.scenario import ObjectConfig
from tests.test_cli import run


@pytest.fixture(scope="module")
def bottle_grasp(tmp_path_factory):
    path = tmp_path_factory.mktemp("grasp") / "bottle.json"
    station_grasp(demo_scenario("inspire", "bottle")).save(path)
    return path


def test_a_grasp_file_with_nan_is_refused_before_motion(bottle_grasp, tmp_path):
    data = json.loads(bottle_grasp.read_text())
    data["actuators_squeeze"][0] = float("nan")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(data))
    result = run("grasp", "--grasp", str(bad), "--no-recording", "--out", str(tmp_path / "o"))
    assert result.returncode == 2
    assert "actuators_squeeze contains NaN" in result.stderr
    assert not (tmp_path / "o" / "outcome.json").exists()


def test_a_grasp_for_another_hand_is_refused(bottle_grasp, tmp_path):
    result = run(
        "grasp",
        "--grasp",
        str(bottle_grasp),
        "--hand",
        "leap",
        "--no-recording",
        "--out",
        str(tmp_path),
    )
    assert result.returncode == 2
    assert "grasp is for the 'inspire' hand but the scenario's hand is 'leap'" in result.stderr


@pytest.mark.slow
def test_grasp_lifts_the_bottle_and_writes_its_files(bottle_grasp, tmp_path):
    result = run("grasp", "--grasp", str(bottle_grasp), "--out", str(tmp_path))
    assert result.returncode == 0, result.stdout + result.stderr
    outcome = json.loads((tmp_path / "outcome.json").read_text())
    assert outcome["success"] and outcome["lift_height_m"] > 0.08
    for name in ("recording.html", "forces.png", "joints.png", "grasp_execution.dot"):
        assert (tmp_path / name).is_file(), name
    assert "SUCCESS" in result.stdout


@pytest.mark.slow
def test_grasp_a_users_mesh(tmp_path):
    mesh = tmp_path / "block.obj"
    trimesh.creation.box(extents=[0.05, 0.05, 0.16]).export(mesh)
    spec = make_user_object(mesh=mesh, mass_kg=0.3, out_dir=tmp_path / "made").spec_path
    s = demo_scenario("inspire", "can")
    s.objects = [ObjectConfig(model=str(spec), place_at_grasp_center=True)]
    grasp = station_grasp(s)
    assert grasp.object == "block"
    path = tmp_path / "block_grasp.json"
    grasp.save(path)
    out = tmp_path / "out"
    result = run(
        "grasp",
        "--grasp",
        str(path),
        "--mesh",
        str(mesh),
        "--mass",
        "0.3",
        "--no-recording",
        "--out",
        str(out),
    )
    assert result.returncode in (0, 1), result.stderr  # executed; 1 = the grasp failed
    outcome = json.loads((out / "outcome.json").read_text())
    assert outcome["object"] == "block"
    assert "convex" in result.stdout and "re-centred" in result.stdout
    # planned and executed (the hand touched the block), or refused by the planner with a reason
    touched = max(outcome["max_finger_force_N"].values()) > 0.5
    assert touched or outcome["failure"].startswith("ik_infeasible: "), outcome["failure"]
    missing = run("grasp", "--grasp", str(path), "--mesh", str(mesh), "--out", str(out))
    assert missing.returncode == 2 and "--mesh needs --mass" in missing.stderr
    assert np.isfinite(outcome["sim_time_s"])
    assert dc.is_dataclass(grasp)
