"""Helpers shared by the grasp-quality tests: a ``RobotGrasp`` made of fingertip contacts only."""

import numpy as np

from omnidex_drake.retarget import PoseDiagnostics, RobotGrasp


def fingertip_grasp(
    *,
    normals: dict[str, list[float]],
    points: dict[str, list[float]] | None = None,
    gaps_mm: dict[str, float] | None = None,
    object_name: str = "can",
) -> RobotGrasp:
    """An Inspire grasp of ``object_name`` with these fingertip contacts (outward normals in O,
    points default (0, 0, 0.05)) and fingertip–surface gaps at the grasp pose (default 5 mm)."""
    gaps_mm = gaps_mm or {f: 5.0 for f in normals}
    points = points or {f: [0.0, 0.0, 0.05] for f in normals}
    diagnostics = PoseDiagnostics(
        solver="SQP",
        status="converged",
        success=True,
        solve_time_ms=1.0,
        fingertip_error_mm={f: 0.0 for f in normals},
        min_distance_mm=0.0,
        fingertip_surface_distance_mm=gaps_mm,
    )
    return RobotGrasp(
        hand="inspire",
        object=object_name,
        joint_names=[],
        actuator_names=[],
        X_OH=np.eye(4).tolist(),
        q_pre=[],
        q_grasp=[],
        q_squeeze=[],
        actuators_pre=[],
        actuators_grasp=[],
        actuators_squeeze=[],
        contact_points=points,
        contact_normals=normals,
        diagnostics={"grasp": diagnostics},
    )
