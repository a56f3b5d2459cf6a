"""What a controls engineer looks at first: per-finger force and joint tracking over time, and
the Meshcat replay."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_finger_forces(
    *,
    times: np.ndarray,
    forces: np.ndarray,
    finger_names: list[str],
    path: Path,
    limits: dict[str, float] | None = None,
    title: str = "Finger forces",
    phases: dict[str, float] | None = None,
    fragility_limit: float | None = None,
) -> Path:
    """Plots ``forces`` (n_fingers × n_samples, N) against ``times``; dashed lines at ``limits``
    (per finger), a red line at ``fragility_limit`` and the start of each of ``phases`` (name →
    time) as a labelled vertical line."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for i, name in enumerate(finger_names):
        (line,) = ax.plot(times, forces[i], label=name)
        if limits and name in limits and np.isfinite(limits[name]):
            ax.axhline(limits[name], color=line.get_color(), linestyle="--", linewidth=0.8)
    if fragility_limit is not None:
        ax.axhline(fragility_limit, color="red", linewidth=1.2, label="fragility limit")
    for phase, t in (phases or {}).items():
        ax.axvline(t, color="gray", linewidth=0.6, alpha=0.6)
        ax.text(
            t,
            1.0,
            f" {phase.lower()}",
            rotation=90,
            va="top",
            ha="left",
            fontsize=7,
            color="gray",
            transform=ax.get_xaxis_transform(),
        )
    ax.set_xlabel("time (s)")
    ax.set_ylabel("force (N)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_joint_tracking(
    *,
    times: np.ndarray,
    commanded: np.ndarray,
    measured: np.ndarray,
    joint_names: list[str],
    path: Path,
    title: str = "Hand actuators: commanded (dashed) and measured",
) -> Path:
    """Plots commanded and measured joint positions (n_joints × n_samples, rad)."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for i, name in enumerate(joint_names):
        (line,) = ax.plot(times, measured[i], label=name)
        ax.plot(times, commanded[i], color=line.get_color(), linestyle="--", linewidth=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("position (rad)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_recording(meshcat, out_dir: Path) -> Path:
    """Stops ``meshcat``'s recording and writes it as ``out_dir/recording.html``, a
    self-contained replay."""
    meshcat.StopRecording()
    meshcat.PublishRecording()
    path = Path(out_dir) / "recording.html"
    path.write_text(meshcat.StaticHtml())
    return path
