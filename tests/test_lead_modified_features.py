"""Part features on gears with lead modifications: solids (OCC booleans on the lofted teeth)
and meshes (manifold3d booleans).

Expected volumes are computed here from closed forms: Simpson of the exact modified section
areas (``outline_at``) times heights for the teeth, circle / keyway / D-flat / hexagon areas
times heights for the bores, hubs and web pockets (layout rules of gearcad/solid/features.py's
docstring: lightening holes on the middle circle of the web, diameter min(0.6 x the web's
radial width, 0.7 x the centre spacing)), a set screw by 2D Gauss quadrature over its disc.
Point classification checks each feature is where it belongs. mm.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("OCP")
pytest.importorskip("manifold3d")

import gearcad  # noqa: E402
from gearcad.solid.build import checked_solid  # noqa: E402
from gearcad.solid.check import check_solid  # noqa: E402

B = 16.0
M = 2.0
C_BETA = 0.01
UM = 1e-3


def _gear(**kw):
    args = dict(teeth=20, module=M, face_width=B, helix_angle=12.0, crowning=C_BETA)
    args.update(kw)
    return gearcad.Gear(**args)


def _teeth_volume(g, b=B) -> float:
    """Simpson (200 intervals) of |outline_at(z).area()| over the face width (mm^3)."""
    z = np.linspace(-b / 2, b / 2, 201)
    a = np.array([abs(g.outline_at(zi).area()) for zi in z])
    w = np.ones(len(z))
    w[1:-1:2], w[2:-1:2] = 4, 2
    return float(w @ a) * (z[1] - z[0]) / 3


def _circle(d):
    return math.pi * d * d / 4


def _keyway_bore(d, w, t2):
    r, h = d / 2, w / 2
    # circle + the key slot's rectangle (0..r + t2 in x, |y| <= h) - their overlap
    overlap = h * math.sqrt(r * r - h * h) + r * r * math.asin(h / r)
    return math.pi * r * r + w * (r + t2) - overlap


def _d_flat_bore(d, f):
    r = d / 2
    return math.pi * r * r - (r * r * math.acos(f / r) - f * math.sqrt(r * r - f * f))


def _set_screw(ds, hub_d, bore_d):
    """Radial hole (diameter ds) from a round bore to the hub surface: the integral over the
    hole's disc (y across, s along the axis) of sqrt(R^2 - y^2) - sqrt(r^2 - y^2)."""
    x, w = np.polynomial.legendre.leggauss(200)
    rs, big, r = ds / 2, hub_d / 2, bore_d / 2
    y = rs * x
    length = np.sqrt(big**2 - y**2) - np.sqrt(r**2 - y**2)
    return float(np.sum(rs * w * 2 * np.sqrt(rs**2 - y**2) * length))


def _classify(solid, points):
    from OCP.BRepClass3d import BRepClass3d_SolidClassifier
    from OCP.gp import gp_Pnt
    from OCP.TopAbs import TopAbs_IN, TopAbs_OUT

    out = []
    for p in points:
        c = BRepClass3d_SolidClassifier(solid, gp_Pnt(*map(float, p)), 1e-6)
        state = c.State()
        out.append("in" if state == TopAbs_IN else "out" if state == TopAbs_OUT else "on")
    return out


HUB_SET = dict(bore=10.0, hub_diameter=22.0, hub_length=8.0, hub_side="both", set_screw=4.0)
WEB = dict(bore=10.0, hub_diameter=20.0, hub_length=5.0, hub_side="top", web_thickness=6.0,
           web_rim_diameter=30.0, lightening_holes=4)
#: the herringbone groove: 0.25 m_n inside the root circle d_f = z m_n / cos(beta) - 2.5 m_n
GROOVE_R = (20 * M / math.cos(math.radians(20.0)) - 2.5 * M) / 2 - 0.25 * M
HB = dict(helix_angle=20.0, herringbone=True, herringbone_gap=4.0, bore=10.0,
          hub_diameter=16.0, hub_length=5.0, hub_side="top")


def _web_holes():
    r_in, r_rim = 10.0, 15.0
    centre = 0.5 * (r_in + r_rim)
    d = min(0.6 * (r_rim - r_in), 0.7 * 2 * centre * math.sin(math.pi / 4))
    return centre, d


CASES = {
    "keyway": (dict(bore=12.0, keyway=(4.0, 1.8)),
               lambda g: _teeth_volume(g) - _keyway_bore(12.0, 4.0, 1.8) * B,
               [((0.0, 0.0, 8.0), "out"), ((7.5, 0.0, 8.0), "out"), ((-7.5, 0.0, 8.0), "in")],
               1),
    "d_flat": (dict(bore=10.0, d_flat=4.0, end_relief=0.008, end_relief_length=3.0,
                    crowning=0.0),
               lambda g: _teeth_volume(g) - _d_flat_bore(10.0, 4.0) * B,
               [((4.5, 0.0, 2.0), "in"), ((-4.5, 0.0, 2.0), "out")], 1),
    "hex": (dict(hex_bore=8.0, helix_correction=0.006),
            lambda g: _teeth_volume(g) - math.sqrt(3) / 2 * 8.0**2 * B,
            [((4.3, 0.0, 8.0), "in"), ((3.9, 0.0, 8.0), "out")], 1),
    "hub_set_screw": (HUB_SET,
                      lambda g: _teeth_volume(g) + 2 * 8.0 * _circle(22.0)
                      - _circle(10.0) * (B + 16.0) - 2 * _set_screw(4.0, 22.0, 10.0),
                      [((8.0, 0.0, -4.0), "out"), ((-8.0, 0.0, -4.0), "in"),
                       ((8.0, 0.0, B + 4.0), "out"), ((0.0, 8.0, B + 4.0), "in")], 3),
    "web_holes": (WEB,
                  lambda g: _teeth_volume(g) + 5.0 * _circle(20.0) - _circle(10.0) * (B + 5.0)
                  - math.pi * (15.0**2 - 10.0**2) * (B - 6.0)
                  - 4 * _circle(_web_holes()[1]) * 6.0,
                  [((12.5, 0.0, 1.0), "out"), ((12.5, 0.0, B / 2), "in"),
                   ((_web_holes()[0] * math.cos(math.pi / 4),
                     _web_holes()[0] * math.sin(math.pi / 4), B / 2), "out")], 5),
    "herringbone_gap": (HB, None, [((GROOVE_R - 0.3, 0.0, B / 2), "in"),
                                   ((GROOVE_R + 0.3, 0.0, B / 2), "out"),
                                   ((0.0, 0.0, B / 2), "out")], 1),
}


@pytest.fixture(scope="module")
def built():
    cache = {}

    def get(name):
        if name not in cache:
            g = _gear(**CASES[name][0])
            cache[name] = (g, checked_solid(g))
        return cache[name]
    return get


def _herringbone_expected(g):
    import dataclasses

    h = (B - 4.0) / 2
    half = dataclasses.replace(g.spec, face_width=h)
    teeth = 2 * _teeth_volume(half, h)
    groove = _circle(2 * GROOVE_R) * 4.0
    return teeth + groove + 5.0 * _circle(16.0) - _circle(10.0) * (B + 5.0)


@pytest.mark.parametrize("name", list(CASES))
def test_feature_solid_volume_and_placement(built, name):
    g, solid = built(name)
    _, expected_fn, probes, _ = CASES[name]
    expected = _herringbone_expected(g) if expected_fn is None else expected_fn(g)
    volume = check_solid(solid, None)
    assert abs(volume / expected - 1) < 1e-6, (volume, expected)
    for point, state in probes:
        assert _classify(solid, [point]) == [state], point


@pytest.mark.parametrize("name", ["keyway", "hub_set_screw", "web_holes", "herringbone_gap"])
def test_feature_mesh_proof_and_brep_volume(built, name):
    from gearcad.mesh import proved_mesh

    g, solid = built(name)
    pm = proved_mesh(g, 0.005)
    assert pm.proof.passed, pm.proof.defects
    assert pm.proof.genus == CASES[name][3]
    assert abs(pm.proof.volume - check_solid(solid, None)) <= pm.proof.volume_bound


def test_feature_gear_flanks_match_the_modified_section(built):
    from tests.test_lead_modified_internal_herringbone import _exact_curves
    from tests.test_lead_modified_solids import (
        _flank_angles,
        _normal_factor,
        _solid_section_curves,
    )

    g, solid = built("web_holes")
    spec = g.spec
    rate = 2 * math.tan(spec.beta) / spec.pitch_diameter
    rp = spec.pitch_diameter / 2
    k = _normal_factor(spec)
    got = {}
    for z in (0.0, B / 2):
        turn = rate * z
        got[z] = np.array(_flank_angles(_solid_section_curves(solid, z, turn), rp, turn))
        exact = np.array(_flank_angles(_exact_curves(g.outline_at(z - B / 2), turn), rp, turn))
        assert np.abs(got[z] - exact).max() * rp < 1 * UM
    assert (got[B / 2][0] - got[0.0][0]) * k == pytest.approx(C_BETA, abs=1 * UM)


RING = dict(internal=True, rim_diameter=78.0, tip_diameter=59.5, helix_angle=15.0)


@pytest.mark.parametrize("teeth,edge,extra", [(11, "tooth_chamfer", {}),
                                              (11, "tooth_round", {}),
                                              (30, "tooth_chamfer", RING)])
def test_tip_edge_against_the_unmodified_solid(teeth, edge, extra):
    size = 0.5
    kw = dict(teeth=teeth, module=M, face_width=B, helix_angle=12.0, **{edge: size})
    kw.update(extra)
    g = gearcad.Gear(crowning=C_BETA, **kw)
    plain = gearcad.Gear(**kw)
    volume = check_solid(checked_solid(g), None)
    reference = check_solid(checked_solid(plain), None)  # the stack + boolean path
    hole_or_teeth = _teeth_volume(g) - abs(g.outline.area()) * B
    teeth_change = -hole_or_teeth if extra else hole_or_teeth  # a ring loses the hole's gain
    # the cut strips of the crowned flanks (2 z flanks x 2 faces, within size x size in the
    # (r, z) plane) are at most C_beta deeper at the face ends
    bound = 2 * 2 * teeth * C_BETA * size * size
    assert abs((volume - reference) - teeth_change) <= bound
    assert abs(teeth_change) > 10 * bound  # the comparison is sharper than the crowning
    from gearcad.mesh import proved_mesh

    pm = proved_mesh(g, 0.005)
    assert pm.proof.passed, pm.proof.defects
    assert abs(pm.proof.volume - volume) <= pm.proof.volume_bound
    printed = proved_mesh(g, 0.005, bottom_chamfer=0.8)  # replaces the bottom face's edge
    assert printed.proof.passed, printed.proof.defects
    assert "chamfer 0.8 bottom" in printed.design.features
    assert printed.proof.volume < pm.proof.volume


def test_printing_bottom_chamfer_on_a_crowned_gear():
    from gearcad.mesh import proved_mesh

    g = _gear(teeth=11)
    plain = proved_mesh(g, 0.005)
    pm = proved_mesh(g, 0.005, bottom_chamfer=0.4)
    assert pm.proof.passed, pm.proof.defects
    # the chamfer removes material, at most the ring between r_a - 0.4 and r_a over 0.4 mm
    removed = plain.proof.volume - pm.proof.volume
    r_a = g.spec.reference_tip_diameter / 2
    assert 0 < removed < math.pi * (r_a**2 - (r_a - 0.4) ** 2) * 0.4


def test_chamfered_end_relief_volume_regression():
    # regression (random sweep): the default integration rule on the flanks trimmed by the
    # chamfer cone was off by 0.04 mm^3 (6e-6 of the part); the plane sections of the solid
    # at heights inside the chamfer match the exact area minus the area beyond the cone
    g = gearcad.Gear(teeth=17, module=1.0, helix_angle=25.0, face_width=25.0,
                     end_relief=0.006, end_relief_length=2.0, tooth_chamfer=0.3)
    solid = checked_solid(g)  # raises on a volume mismatch (1e-6 relative)
    z = np.linspace(-12.5, 12.5, 201)
    a = np.array([abs(g.outline_at(zi).area()) for zi in z])
    w = np.ones(len(z))
    w[1:-1:2], w[2:-1:2] = 4, 2
    teeth = float(w @ a) * (z[1] - z[0]) / 3
    # the chamfer ring: at most the annulus r_a - 0.3 .. r_a over 0.3 mm at each end
    r_a = g.spec.reference_tip_diameter / 2
    removed = teeth - check_solid(solid, None)
    assert 0 < removed < 2 * math.pi * (r_a**2 - (r_a - 0.3) ** 2) * 0.3
