"""grasp_wrench: the least fingertip force that carries the object, and the re-centring shift."""

import math

import numpy as np
import pytest

from omnidex_drake.retarget.grasp_wrench import HoldingForce, holding_force, recentring_shift
from tests.grasp_fixtures import fingertip_grasp

# A 6 cm thick box face-on to the thumb (+y face) and the fingers (-y face), its centre of mass
# 10 cm up.
COM = np.array([0.0, 0.0, 0.10])
MASS, MU, G = 0.4, 0.5, 9.81


def _grasp(contacts: dict[str, tuple[list[float], list[float]]], gap_mm: float = 3.0):
    """A grasp with these (point, outward normal) fingertip contacts, all touching."""
    return fingertip_grasp(
        normals={f: n for f, (_, n) in contacts.items()},
        points={f: p for f, (p, _) in contacts.items()},
        gaps_mm={f: gap_mm for f in contacts},
        object_name="cracker_box",
    )


def _pinch(x_thumb: float, xs_fingers: list[float], z: float = 0.10):
    contacts = {"thumb": ([x_thumb, 0.03, z], [0.0, 1.0, 0.0])}
    for i, x in enumerate(xs_fingers):
        contacts[f"f{i}"] = ([x, -0.03, z], [0.0, -1.0, 0.0])
    return _grasp(contacts)


def _need(grasp, **kw) -> HoldingForce:
    return holding_force(grasp=grasp, mass_kg=MASS, p_OScm=COM, friction=MU, **kw)


def test_a_pinch_through_the_centre_of_mass_needs_half_the_weight_over_mu():
    need = _need(_pinch(0.0, [0.0]))
    assert need.holds
    # two contacts each carry half the weight by friction: N = m g / (2 mu)
    assert need.force_N == pytest.approx(MASS * G / (2 * MU), rel=1e-6)
    assert need.normal_forces_N == pytest.approx({"thumb": 3.924, "f0": 3.924}, rel=1e-4)
    assert need.touching == ["thumb", "f0"]


def test_a_two_point_pinch_beside_the_centre_of_mass_cannot_hold_it():
    need = _need(_pinch(-0.035, [-0.035]))
    assert not need.holds
    assert need.force_N == math.inf
    assert need.normal_forces_N == {}


def test_fingers_spread_along_the_face_hold_an_off_centre_pinch_with_more_force():
    centred = _need(_pinch(0.0, [-0.02, 0.02]))
    off = _need(_pinch(-0.01, [-0.03, 0.01]))
    assert centred.holds and off.holds
    assert off.force_N > centred.force_N
    # spread wider, the same off-centre grip needs less
    wider = _need(_pinch(-0.01, [-0.05, 0.03]))
    assert wider.force_N < off.force_N


def test_more_friction_or_less_mass_needs_less_force():
    g = _pinch(0.0, [0.0])
    base = _need(g).force_N
    assert holding_force(grasp=g, mass_kg=MASS, p_OScm=COM, friction=1.0).force_N < base
    assert holding_force(grasp=g, mass_kg=MASS / 2, p_OScm=COM, friction=MU).force_N < base


def test_gravity_along_the_pinch_axis_is_carried_by_the_normals():
    # the box on its side: gravity along -y pushes it onto the fingers, which carry it alone
    need = _need(_pinch(0.0, [0.0]), gravity_O=np.array([0.0, -G, 0.0]))
    assert need.holds
    assert need.normal_forces_N["f0"] == pytest.approx(MASS * G, rel=1e-6)


def test_fingertips_off_the_surface_do_not_count():
    far = _grasp(
        {"thumb": ([0.0, 0.03, 0.1], [0.0, 1.0, 0.0]), "f0": ([0.0, -0.03, 0.1], [0.0, -1.0, 0.0])},
        gap_mm=40.0,
    )
    need = _need(far)
    assert need.touching == [] and not need.holds


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(mass_kg=0.0), "mass_kg"),
        (dict(mass_kg=float("nan")), "mass_kg"),
        (dict(friction=-0.1), "friction"),
        (dict(p_OScm=np.array([0.0, np.nan, 0.1])), "p_OScm"),
        (dict(gravity_O=np.array([0.0, 0.0])), "gravity_O"),
        (dict(cone_edges=2), "cone_edges"),
    ],
)
def test_bad_arguments_are_named(kw, match):
    args = dict(grasp=_pinch(0.0, [0.0]), mass_kg=MASS, p_OScm=COM, friction=MU) | kw
    with pytest.raises(ValueError, match=match):
        holding_force(**args)


def test_a_nan_contact_point_is_named():
    g = _pinch(0.0, [0.0])
    g.contact_points["f0"] = [0.0, float("nan"), 0.1]
    with pytest.raises(ValueError, match="contact point of f0"):
        _need(g)


def test_the_recentring_shift_puts_the_axis_over_the_centre_of_mass():
    g = _pinch(-0.035, [-0.045, -0.025])
    e = recentring_shift(
        grasp=g,
        touching=["thumb", "f0", "f1"],
        p_OScm=COM,
        gravity_O=np.array([0.0, 0.0, -G]),
        max_shift_m=0.1,
    )
    assert e == pytest.approx([0.035, 0.0, 0.0], abs=1e-9)
    shifted = _grasp(
        {f: (list(np.array(p) + e), g.contact_normals[f]) for f, p in g.contact_points.items()}
    )
    assert _need(shifted).force_N < _need(g).force_N
    assert _need(shifted).force_N == pytest.approx(_need(_pinch(0.0, [-0.01, 0.01])).force_N)


def test_the_recentring_shift_is_capped_and_absent_without_an_axis():
    g = _pinch(-0.035, [-0.035])
    kw = dict(p_OScm=COM, gravity_O=np.array([0.0, 0.0, -G]))
    e = recentring_shift(grasp=g, touching=["thumb", "f0"], max_shift_m=0.01, **kw)
    assert np.linalg.norm(e) == pytest.approx(0.01)
    assert e[0] > 0
    assert recentring_shift(grasp=g, touching=["f0"], max_shift_m=0.1, **kw) is None
    centred = _pinch(0.0, [0.0])
    assert recentring_shift(grasp=centred, touching=["thumb", "f0"], max_shift_m=0.1, **kw) is None
