"""Lead modifications on internal gears (rings) and on herringbone gears: solids and meshes.

Measured on the solid's own sections (OCC plane cuts) at the pitch radius, as in
tests/test_lead_modified_solids.py: a flank-normal offset d of an involute helicoid turns its
transverse section by d / (r_b cos beta_b) (ISO 21771 base pitch relation), for the concave
flanks of a ring as for an external gear. The expected sections come from the engine's
``outline_at`` at the same height (a different computation from the lofted B-spline
surfaces); the crowning law is the closed form C_beta (2 z / b)^2 of the half (herringbone)
or the gear; volumes are Simpson integrals of the exact section areas computed here.

Herringbone rule (documented in gearcad/lofted_sections.py): each half of width
h = (b - gap) / 2 is crowned over its own width (its own ends), the upper half the mirror
image of the lower about z = b / 2. mm, radians.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

pytest.importorskip("OCP")
pytest.importorskip("manifold3d")

import gearcad  # noqa: E402
from gearcad.solid.build import checked_solid  # noqa: E402
from gearcad.solid.check import check_solid  # noqa: E402
from tests.test_lead_modified_solids import (  # noqa: E402
    _flank_angles,
    _normal_factor,
    _solid_section_curves,
)

UM = 1e-3  # mm
B = 16.0
RIM = 78.0  # ring outside diameter, mm


def _rate(spec) -> float:
    """Section turn per mm, +2 tan(beta)/d for a right hand (counter-clockwise going +z)."""
    r = 2 * math.tan(spec.beta) / spec.pitch_diameter
    return r if spec.hand == "right" else -r


def _simpson(fn, z0: float, z1: float, n: int = 200) -> float:
    z = np.linspace(z0, z1, n + 1)
    f = np.array([fn(zi) for zi in z])
    w = np.ones(n + 1)
    w[1:-1:2], w[2:-1:2] = 4, 2
    return float(w @ f) * (z1 - z0) / (3 * n)


def _exact_curves(outline, turn):
    c, s = math.cos(turn), math.sin(turn)
    m = np.array([[c, -s], [s, c]])
    return [lambda t, seg=seg: m @ seg.points(np.array([t]))[0] for seg in outline.segments]


def _measure(spec, solid, z_solid, outline, turn):
    """(measured, exact) flank angles at the pitch radius of the tooth centred at ``turn``."""
    rp = spec.pitch_diameter / 2
    measured = _flank_angles(_solid_section_curves(solid, z_solid, turn), rp, turn)
    exact = _flank_angles(_exact_curves(outline, turn), rp, turn)
    return np.array(measured), np.array(exact)


# --- internal gears -----------------------------------------------------------------------
def _ring(**kw):
    args = dict(teeth=30, module=2, internal=True, face_width=B, rim_diameter=RIM,
                tip_diameter=59.5)
    args.update(kw)
    return gearcad.Gear(**args)


@pytest.fixture(scope="module")
def crowned_ring():
    g = _ring(helix_angle=15.0, crowning=0.012)
    return g, checked_solid(g)


def test_crowned_ring_sections_and_crowning(crowned_ring):
    g, solid = crowned_ring
    spec = g.spec
    k = _normal_factor(spec)
    rp = spec.pitch_diameter / 2
    got = {}
    for z in (0.0, B / 2, B):
        turn = _rate(spec) * z
        got[z], exact = _measure(spec, solid, z, g.outline_at(z - B / 2), turn)
        assert np.abs(got[z] - exact).max() * rp < 1 * UM
    mid = got[B / 2]
    for z in (0.0, B):
        # the ring's tooth (centred on +x) gets thinner: each flank moves towards its centre
        assert (mid[0] - got[z][0]) * k == pytest.approx(0.012, abs=1 * UM)
        assert (got[z][1] - mid[1]) * k == pytest.approx(0.012, abs=1 * UM)


def test_crowned_ring_solid_volume(crowned_ring):
    g, solid = crowned_ring
    volume = check_solid(solid, None)
    # ring = rim cylinder - the integral of the tooth boundary's enclosed area
    hole = _simpson(lambda z: abs(g.outline_at(z).area()), -B / 2, B / 2)
    expected = math.pi * (RIM / 2) ** 2 * B - hole
    assert abs(volume / expected - 1) < 1e-6
    # crowning removes material from the ring's teeth
    assert volume < math.pi * (RIM / 2) ** 2 * B - abs(g.outline.area()) * B


def test_ring_flank_deviation_within_1um():
    from gearcad.solid.lofted import LOFT_TOLERANCE, lofted_surfaces

    g = _ring(end_relief=0.01, end_relief_length=4.0, helix_correction=0.006,
              helix_angle=10.0, hand="left")
    ls = lofted_surfaces(g)
    assert ls.deviation <= LOFT_TOLERANCE == 1e-3
    solid = checked_solid(g)
    volume = check_solid(solid, None)
    hole = _simpson(lambda z: abs(g.outline_at(z).area()), -B / 2, -B / 2 + 4.0, 40) \
        + _simpson(lambda z: abs(g.outline_at(z).area()), -B / 2 + 4.0, B / 2 - 4.0, 40) \
        + _simpson(lambda z: abs(g.outline_at(z).area()), B / 2 - 4.0, B / 2, 40)
    assert abs(volume / (math.pi * (RIM / 2) ** 2 * B - hole) - 1) < 1e-6


def test_crowned_ring_mesh_proof_and_brep_volume(crowned_ring):
    from gearcad.mesh import proved_mesh

    g, solid = crowned_ring
    pm = proved_mesh(g, 0.005)
    assert pm.proof.passed, pm.proof.defects
    assert pm.proof.genus == 1
    assert abs(pm.proof.volume - check_solid(solid, None)) <= pm.proof.volume_bound


@pytest.mark.parametrize("beta", [15.0])
def test_crowned_internal_pair_sweep(beta):
    from gearcad.mesh.interference import check_pair

    def pair(crowning):
        pin = gearcad.Gear(20, 2, helix_angle=beta, face_width=10, thickness_allowance=0.1,
                           crowning=crowning)
        ring = gearcad.Gear(50, 2, helix_angle=beta, internal=True, face_width=10,
                            thickness_allowance=0.05, tip_diameter=102, crowning=crowning)
        return check_pair(pin, ring, steps=8)

    res = pair(0.01)
    assert res.passed, res.failures
    assert res.method == "meshes" and res.kind == "internal"
    # designed backlash: the two thickness allowances over cos(beta) (transverse), minus
    # nothing for crowning (it only opens clearance towards the face ends)
    designed = 0.15 / math.cos(math.radians(beta))
    assert res.designed_backlash == pytest.approx(designed, abs=1e-3)
    assert res.min_backlash >= res.designed_backlash - 2 * UM
    assert res.max_interference_volume <= pair(0.0).max_interference_volume + 1e-9


# --- herringbone ---------------------------------------------------------------------------
HB = 24.0


def _herringbone(**kw):
    args = dict(teeth=11, module=2, face_width=HB, helix_angle=20.0, herringbone=True)
    args.update(kw)
    return gearcad.Gear(**args)


def _half_sections(g, gap):
    """The half spec (face width h) and, per solid height, (section, twist angle) by the
    documented rule: lower half at z - h/2, upper half mirrored."""
    h = (HB - gap) / 2
    half = dataclasses.replace(g.spec, face_width=h)
    rate = _rate(g.spec)

    def at(z):
        if z <= h:
            return half.outline_at(z - h / 2), rate * z
        return half.outline_at((HB - z) - h / 2), rate * (HB - z)
    return h, at


@pytest.fixture(scope="module")
def crowned_herringbones():
    out = {}
    for gap in (0.0, 4.0):
        g = _herringbone(crowning=0.012, herringbone_gap=gap)
        out[gap] = (g, checked_solid(g))
    return out


@pytest.mark.parametrize("gap", [0.0, 4.0])
def test_herringbone_crowned_per_half(crowned_herringbones, gap):
    g, solid = crowned_herringbones[gap]
    spec = g.spec
    k = _normal_factor(spec)
    rp = spec.pitch_diameter / 2
    h, at = _half_sections(g, gap)
    heights = {"lower end": 0.0, "lower quarter": h / 4, "lower mid": h / 2, "lower inner": h,
               "upper inner": HB - h, "upper mid": HB - h / 2, "upper end": HB}
    got = {}
    for name, z in heights.items():
        ol, turn = at(z)
        got[name], exact = _measure(spec, solid, z, ol, turn)
        assert np.abs(got[name] - exact).max() * rp < 1 * UM, name
    for half in ("lower", "upper"):
        mid = got[f"{half} mid"]
        for end in ("end", "inner"):
            ends = got[f"{half} {end}"]
            # C_beta at both ends of each half (outer face and the gap / apex)
            assert (mid[0] - ends[0]) * k == pytest.approx(0.012, abs=1 * UM)
            assert (ends[1] - mid[1]) * k == pytest.approx(0.012, abs=1 * UM)
    # parabolic law over the half's width: C (2 (h/4) / h)^2 = C / 4 halfway to the end
    quarter = got["lower quarter"]
    mid = got["lower mid"]
    assert (mid[0] - quarter[0]) * k == pytest.approx(0.012 / 4, abs=1 * UM)


@pytest.mark.parametrize("gap", [0.0, 4.0])
def test_herringbone_volume_and_mesh(crowned_herringbones, gap):
    from gearcad.mesh import proved_mesh

    g, solid = crowned_herringbones[gap]
    h = (HB - gap) / 2
    half = dataclasses.replace(g.spec, face_width=h)
    teeth = 2 * _simpson(lambda z: abs(half.outline_at(z).area()), -h / 2, h / 2)
    # the groove in the gap: GROOVE_DEPTH = 0.25 m_n inside the reference root circle
    groove_r = g.spec.reference_root_diameter / 2 - 0.25 * 2
    expected = teeth + math.pi * groove_r**2 * gap
    volume = check_solid(solid, None)
    assert abs(volume / expected - 1) < 1e-6
    pm = proved_mesh(g, 0.005)
    assert pm.proof.passed, pm.proof.defects
    assert abs(pm.proof.volume - volume) <= pm.proof.volume_bound


def test_herringbone_helix_correction_mirrored():
    f_h = 0.008
    g = _herringbone(helix_correction=f_h)
    solid = checked_solid(g)
    spec = g.spec
    k = _normal_factor(spec)
    h, at = _half_sections(g, 0.0)
    got = {}
    for z in (0.0, h / 2, h, HB - h / 2, HB):
        ol, turn = at(z)
        got[z], exact = _measure(spec, solid, z, ol, turn)
        assert np.abs(got[z] - exact).max() * spec.pitch_diameter / 2 < 1 * UM
    lower = (got[0.0] - got[h / 2]) * k
    upper = (got[HB] - got[HB - h / 2]) * k
    # f_H over each half's own width: f_H / 2 at its outer end, both flanks the same way
    assert abs(lower[0]) == pytest.approx(f_h / 2, abs=1 * UM)
    assert lower[0] == pytest.approx(lower[1], abs=1 * UM)
    # the upper half is the mirror image of the lower: the same turn at the mirrored height
    assert upper == pytest.approx(lower, abs=1 * UM)


@pytest.mark.parametrize("gap", [0.0, 4.0])
def test_internal_herringbone_crowned(gap):
    from gearcad.mesh import proved_mesh

    g = _ring(helix_angle=15.0, crowning=0.01, herringbone=True, herringbone_gap=gap)
    solid = checked_solid(g)
    h = (B - gap) / 2
    half = dataclasses.replace(g.spec, face_width=h)
    hole = 2 * _simpson(lambda z: abs(half.outline_at(z).area()), -h / 2, h / 2)
    # the groove in the gap: 0.25 m_n outside the root circle d_f = d + 2 x 1.25 m_n
    d = 30 * 2 / math.cos(math.radians(15.0))
    groove_r = (d + 2.5 * 2) / 2 + 0.25 * 2
    expected = math.pi * (RIM / 2) ** 2 * B - hole - math.pi * groove_r**2 * gap
    volume = check_solid(solid, None)
    assert abs(volume / expected - 1) < 1e-6
    pm = proved_mesh(g, 0.005)
    assert pm.proof.passed, pm.proof.defects
    assert abs(pm.proof.volume - volume) <= pm.proof.volume_bound


def test_internal_herringbone_gap_end_relief_mesh():
    # regression (random sweep): the ring with a gap was a union of two rings and a groove
    # ring touching along the rim, which left degenerate triangles
    from gearcad.mesh import proved_mesh

    g = gearcad.Gear(teeth=36, module=2.5, helix_angle=15.0, hand="left", face_width=18.0,
                     internal=True, end_relief=0.006, end_relief_length=2.0, herringbone=True,
                     herringbone_gap=3.0, rim_thickness=6.0)
    pm = proved_mesh(g, 0.005)
    assert pm.proof.passed, pm.proof.defects
    assert pm.proof.genus == 1


def test_crowned_herringbone_pair_sweep():
    from gearcad.mesh.interference import check_pair

    def pair(crowning):
        kw = dict(face_width=16.0, herringbone=True, herringbone_gap=2.0,
                  thickness_allowance=0.05, crowning=crowning)
        return check_pair(gearcad.Gear(17, 2, helix_angle=20.0, **kw),
                          gearcad.Gear(31, 2, helix_angle=20.0, hand="left", **kw), steps=6)

    res = pair(0.01)
    assert res.passed, res.failures
    assert res.method == "meshes"
    # two normal allowances of 0.05 mm: 0.1 / cos(beta) transverse on the working circle
    # (to within the working pressure angle's share, a few um here)
    assert res.designed_backlash == pytest.approx(0.1 / math.cos(math.radians(20.0)),
                                                  abs=5 * UM)
    assert res.min_backlash >= res.designed_backlash - 2 * UM
    assert res.max_interference_volume <= pair(0.0).max_interference_volume + 1e-9
