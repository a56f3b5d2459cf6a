"""Timing joint paths within per-joint velocity and acceleration limits.

* ``trapezoid_trajectory``: the time-optimal rest-to-rest motion along the straight joint-space
  line q(s) = q_start + s (q_end - q_start): a synchronised trapezoidal (or triangular) profile
  of s whose peak speed and acceleration are set by the most constrained joint. Its pieces are
  quadratic in t, which a cubic Hermite interpolant with the right end values and slopes
  reproduces exactly, so the PiecewisePolynomial meets the limits exactly.
* ``spline_trajectory``: a C² cubic spline through joint waypoints (at rest at both ends), knot
  times first laid out by a trapezoidal profile of the waypoint index, then the whole spline
  uniformly time-scaled so that its largest velocity and acceleration, computed exactly (q̈ is
  piecewise linear, so its extremes are at the knots; q̇ is piecewise quadratic, so its extremes
  are at the knots or where q̈ = 0), just meet the limits.

Both return trajectories that start at t = 0. A path that does not move gets a constant
trajectory ``MIN_DURATION`` long.
"""

import numpy as np
from pydrake.trajectories import PiecewisePolynomial

MIN_DURATION = 1e-3
"""Duration (s) of the constant trajectory of a path that does not move."""

# Share of the nominal (pre-scaling) duration spent accelerating, and decelerating, when laying
# out the knot times of a spline: a triangular-ish profile that the uniform time-scaling keeps.
_ACCELERATION_SHARE = 1.0 / 3.0


def _check_limits(velocity_limits, acceleration_limits, n: int) -> tuple[np.ndarray, np.ndarray]:
    v = np.asarray(velocity_limits, float).reshape(-1)
    a = np.asarray(acceleration_limits, float).reshape(-1)
    if v.size != n or a.size != n:
        raise ValueError(f"limits: expected {n} velocity and acceleration limits")
    if not (np.all(v > 0) and np.all(a > 0) and np.all(np.isfinite(v)) and np.all(np.isfinite(a))):
        raise ValueError("limits: velocity and acceleration limits must be positive and finite")
    return v, a


def _constant(q: np.ndarray) -> PiecewisePolynomial:
    return PiecewisePolynomial.FirstOrderHold([0.0, MIN_DURATION], np.column_stack([q, q]))


def trapezoid_trajectory(
    *, q_start: np.ndarray, q_end: np.ndarray, velocity_limits, acceleration_limits
) -> PiecewisePolynomial:
    """The time-optimal straight-line joint motion q_start → q_end, at rest at both ends, with
    |q̇_i| ≤ velocity_limits[i] and |q̈_i| ≤ acceleration_limits[i] (rad/s, rad/s²)."""
    q0, q1 = np.asarray(q_start, float), np.asarray(q_end, float)
    v, a = _check_limits(velocity_limits, acceleration_limits, q0.size)
    delta = q1 - q0
    moving = np.abs(delta) > 1e-12
    if not np.any(moving):
        return _constant(q0)
    s_dot = np.min(v[moving] / np.abs(delta[moving]))  # peak ds/dt (1/s)
    s_ddot = np.min(a[moving] / np.abs(delta[moving]))  # ds²/dt² (1/s²)
    if s_dot**2 / s_ddot >= 1.0:  # the peak speed is never reached: triangular profile
        t_a = np.sqrt(1.0 / s_ddot)
        times = [0.0, t_a, 2 * t_a]
        s, s_d = [0.0, 0.5, 1.0], [0.0, s_ddot * t_a, 0.0]
    else:
        t_a = s_dot / s_ddot
        s_a = 0.5 * s_dot * t_a
        t_c = (1.0 - 2 * s_a) / s_dot
        times = [0.0, t_a, t_a + t_c, 2 * t_a + t_c]
        s, s_d = [0.0, s_a, 1.0 - s_a, 1.0], [0.0, s_dot, s_dot, 0.0]
    samples = np.column_stack([q0 + si * delta for si in s])
    slopes = np.column_stack([sdi * delta for sdi in s_d])
    return PiecewisePolynomial.CubicHermite(times, samples, slopes)


def _nominal_knot_times(n: int) -> np.ndarray:
    """Times at which a unit-duration trapezoidal profile of s ∈ [0, 1] passes s = k/(n-1)."""
    t_a = _ACCELERATION_SHARE
    peak = 1.0 / (1.0 - t_a)  # ds/dt at cruise: s(1) = peak (1 - t_a) = 1
    s_a = 0.5 * peak * t_a
    times = []
    for s in np.linspace(0.0, 1.0, n):
        if s <= s_a:
            times.append(np.sqrt(2 * s * t_a / peak))
        elif s <= 1.0 - s_a:
            times.append(t_a + (s - s_a) / peak)
        else:
            times.append(1.0 - np.sqrt(2 * (1.0 - s) * t_a / peak))
    return np.array(times)


def max_abs_rates(trajectory: PiecewisePolynomial) -> tuple[np.ndarray, np.ndarray]:
    """Exact max |q̇_i| and max |q̈_i| of a C² piecewise cubic trajectory, per row."""
    qd, qdd = trajectory.derivative(1), trajectory.derivative(2)
    breaks = np.asarray(trajectory.get_segment_times())
    acc = np.column_stack([qdd.value(t).ravel() for t in breaks])  # rows × knots
    vel = np.max(np.abs(np.column_stack([qd.value(t).ravel() for t in breaks])), axis=1)
    for k in range(len(breaks) - 1):
        a0, a1 = acc[:, k], acc[:, k + 1]
        for i in np.flatnonzero(a0 * a1 < 0):  # q̇_i has an extremum inside the piece
            t = breaks[k] + (breaks[k + 1] - breaks[k]) * a0[i] / (a0[i] - a1[i])
            vel[i] = max(vel[i], abs(qd.value(t)[i, 0]))
    return vel, np.max(np.abs(acc), axis=1)


def spline_trajectory(
    *, waypoints: np.ndarray, velocity_limits, acceleration_limits
) -> PiecewisePolynomial:
    """A C² cubic spline through ``waypoints`` (n × joints, rad), at rest at both ends, scaled
    in time so that |q̇_i| ≤ velocity_limits[i] and |q̈_i| ≤ acceleration_limits[i]."""
    Q = np.asarray(waypoints, float)
    if Q.ndim != 2 or Q.shape[0] < 2:
        raise ValueError("waypoints: expected an (n >= 2) × joints array")
    v, a = _check_limits(velocity_limits, acceleration_limits, Q.shape[1])
    if np.max(np.abs(Q - Q[0])) <= 1e-12:
        return _constant(Q[0])
    times = _nominal_knot_times(Q.shape[0])
    zero = np.zeros(Q.shape[1])
    nominal = PiecewisePolynomial.CubicWithContinuousSecondDerivatives(times, Q.T, zero, zero)
    vel, acc = max_abs_rates(nominal)
    scale = max(np.max(vel / v), np.sqrt(np.max(acc / a)))
    return PiecewisePolynomial.CubicWithContinuousSecondDerivatives(times * scale, Q.T, zero, zero)
