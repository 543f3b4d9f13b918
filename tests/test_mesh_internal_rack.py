"""Meshes of internal gears (rings) and racks: proved, exact volumes, helix/shear direction.

Sources: ring volume = (pi R_rim^2 - area inside the tooth boundary) x b; rack volume =
section area x b; a twist/shear keeps every section's area (Cavalieri); a right-hand helix turns
counter-clockwise going +z (ISO 21771), lead pi |d| / tan(beta).
"""

from __future__ import annotations

import math

import manifold3d as m3d
import pytest

import gearcad
from gearcad.errors import GearError
from gearcad.mesh import proved_mesh


@pytest.mark.parametrize("beta,herringbone", [(0.0, False), (20.0, False), (20.0, True)])
def test_internal_gear_mesh(beta, herringbone):
    g = gearcad.Gear(48, 1.5, internal=True, helix_angle=beta, face_width=12,
                     herringbone=herringbone)
    pm = proved_mesh(g)
    rim = g.spec.rim_outer_diameter() / 2
    exact = (math.pi * rim**2 - g.outline.area()) * 12
    assert pm.proof.passed, pm.proof.defects
    assert pm.proof.genus == 1
    assert abs(pm.proof.volume - exact) <= pm.proof.volume_bound
    if beta and not herringbone:
        lead = math.pi * 48 * 1.5 / math.cos(math.radians(beta)) / math.tan(math.radians(beta))
        top = pm.manifold.slice(12 - 1e-6)
        turned = m3d.CrossSection([g.outline.sample(0.001)]).rotate(
            math.degrees(2 * math.pi * 12 / lead))
        hole = m3d.CrossSection.circle(rim - 0.5, 720) - top
        assert (hole - turned).area() + (turned - hole).area() < 0.02 * 48


@pytest.mark.parametrize("beta,hand", [(0.0, "right"), (20.0, "right"), (15.0, "left")])
def test_rack_mesh(beta, hand):
    r = gearcad.Rack(12, 1.5, helix_angle=beta, hand=hand, face_width=8)
    pm = proved_mesh(r)
    assert pm.proof.passed, pm.proof.defects
    assert pm.proof.genus == 0
    assert abs(pm.proof.volume - r.outline.area() * 8) <= pm.proof.volume_bound
    shift = -math.tan(math.radians(beta)) * 8 * (1 if hand == "right" else -1)
    top = pm.manifold.slice(8 - 1e-9)
    expected = m3d.CrossSection([r.outline.sample(0.001)]).translate((shift, 0))
    assert (top - expected).area() + (expected - top).area() < 0.01 * 12


def test_features_on_rings_are_refused():
    with pytest.raises(GearError, match="internal gear"):
        proved_mesh(gearcad.Gear(48, 1.5, internal=True, bore=10))  # tip edges: allowed
