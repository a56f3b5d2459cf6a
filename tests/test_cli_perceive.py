"""``omnidex perceive``: files in (colour, 16-bit depth, intrinsics JSON, optional mask), the
object's pose X_CO and scale out as JSON; bad input exits 2 with the reason."""

import json
import subprocess
import sys

import cv2
import numpy as np
import pytest
from pydrake.math import RigidTransform

from omnidex_drake.perception import pose_error
from tests.perception_fixtures import ObjectViewRenderer


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "omnidex_drake.cli", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="module")
def can_files(tmp_path_factory):
    """A rendered, noisy D455 view of the can written as the files a user would have."""
    view = ObjectViewRenderer(objects=["can"]).render("can")
    folder = tmp_path_factory.mktemp("perceive")
    K = view.intrinsics
    scale = 0.001  # 1 mm per unit, the D400 default (reference/models_and_hardware.md §6)
    raw = np.round(np.nan_to_num(view.depth, posinf=0.0) / scale).astype(np.uint16)
    cv2.imwrite(str(folder / "depth.png"), raw)
    cv2.imwrite(str(folder / "rgb.png"), np.full((K.height, K.width, 3), 128, np.uint8))
    cv2.imwrite(str(folder / "mask.png"), view.mask.astype(np.uint8) * 255)
    fields = dict(fx=K.fx, fy=K.fy, ppx=K.ppx, ppy=K.ppy, width=K.width, height=K.height)
    (folder / "camera.json").write_text(json.dumps({**fields, "depth_scale": scale}))
    return folder, view


def test_perceive_writes_the_pose_of_the_can(can_files):
    folder, view = can_files
    out = folder / "pose.json"
    r = run(
        "perceive", "--rgb", folder / "rgb.png", "--depth", folder / "depth.png",
        "--intrinsics", folder / "camera.json", "--object", "can", "--mask", folder / "mask.png",
        "--out", out,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    result = json.loads(out.read_text())
    X_CO = RigidTransform(np.array(result["X_CO"]))
    dt, dr = pose_error(X_CO, view.X_CO, symmetry="continuous")
    assert dt <= 0.005 and dr <= 5.0, (dt, dr)
    assert result["scale"] == pytest.approx(1.0) and result["object"] == "can"


def test_perceive_refuses_intrinsics_that_do_not_match_the_image(can_files, tmp_path):
    folder, _ = can_files
    bad = json.loads((folder / "camera.json").read_text()) | {"width": 1280, "height": 720}
    (tmp_path / "camera.json").write_text(json.dumps(bad))
    r = run(
        "perceive", "--rgb", folder / "rgb.png", "--depth", folder / "depth.png",
        "--intrinsics", tmp_path / "camera.json", "--object", "can", "--out", tmp_path / "p.json",
    )  # fmt: skip
    assert r.returncode == 2 and "intrinsics" in r.stderr
    assert not (tmp_path / "p.json").exists()


def test_perceive_needs_exactly_one_of_object_and_mesh(can_files, tmp_path):
    folder, _ = can_files
    r = run(
        "perceive", "--rgb", folder / "rgb.png", "--depth", folder / "depth.png",
        "--intrinsics", folder / "camera.json", "--out", tmp_path / "p.json",
    )  # fmt: skip
    assert r.returncode == 2 and "--object or --mesh" in r.stderr
