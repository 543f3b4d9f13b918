"""The second mesh path: the B-rep solid tessellated, held to the same proof (hypothesis).

Source of the designed figures: the solid's exact volume (OCP) and the part's through holes;
the two paths must agree on the volume within the two tolerances' bound.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gearcad

pytest.importorskip("build123d")

from gearcad.mesh import proved_mesh  # noqa: E402
from gearcad.mesh.brep import brep_mesh_proof  # noqa: E402


@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(teeth=st.integers(9, 40), helix=st.sampled_from([0.0, 12.0, 25.0]),
       herringbone=st.booleans(), shift=st.sampled_from([0.0, 0.3]))
def test_tessellated_solid_is_proved(teeth, helix, herringbone, shift):
    g = gearcad.Gear(teeth, 1.5, helix_angle=helix, face_width=9, profile_shift=shift,
                     herringbone=herringbone and helix > 0)
    proof, _, _ = brep_mesh_proof(g, 0.005)
    assert proof.passed, proof.defects
    assert proof.status == "NoError" and proof.open_edges == 0 and proof.degenerate_triangles == 0
    ours = proved_mesh(g, 0.005).proof
    assert abs(ours.volume - proof.volume) <= ours.volume_bound + proof.volume_bound


def test_tessellated_solid_file_rechecks(tmp_path):
    from gearcad.cli.check import check_file
    from gearcad.mesh import export_brep_mesh

    g = gearcad.Gear(16, 2, helix_angle=18, face_width=8)
    path = tmp_path / "brep.3mf"
    assert export_brep_mesh(g, path).passed
    proof, error = check_file(str(path))
    assert error is None and proof.passed and proof.expected_genus == 0


@pytest.mark.parametrize("features,holes", [
    (dict(bore=8, keyway=True), 1),
    (dict(bore=6, hub_diameter=16, hub_length=5, set_screw=3), 2),
    (dict(bore=6, web_thickness=4, lightening_holes=4), 5),
    (dict(herringbone=True, herringbone_gap=2, bore=6), 1),
])
def test_tessellated_solid_with_features(features, holes):
    g = gearcad.Gear(24, 2, helix_angle=15, face_width=10, **features)
    proof, _, _ = brep_mesh_proof(g, 0.005)
    assert proof.passed, proof.defects
    assert proof.genus == holes  # counted by hand from the part
    ours = proved_mesh(g, 0.005).proof
    assert abs(ours.volume - proof.volume) <= ours.volume_bound + proof.volume_bound


@pytest.mark.parametrize("kwargs", [
    dict(teeth=60, module=1, internal=True),
    dict(teeth=40, module=2, internal=True, helix_angle=20, herringbone=True,
         herringbone_gap=4),
    dict(teeth=20, module=2, helix_angle=15, face_width=20),
])
def test_tessellated_rings_and_wide_helicals(kwargs):
    """A ring is one through hole (genus 1, counted by hand); a 20 mm wide helical gear's
    mesh stays within the absolute 5 um deflection (build123d's relative deflection let its
    volume stray beyond the bound)."""
    g = gearcad.Gear(**kwargs)
    proof, _, _ = brep_mesh_proof(g, 0.005)
    assert proof.passed, proof.defects
    assert proof.genus == (1 if kwargs.get("internal") else 0)
    ours = proved_mesh(g, 0.005).proof
    assert abs(ours.volume - proof.volume) <= ours.volume_bound + proof.volume_bound


def test_tessellated_rack():
    r = gearcad.Rack(teeth=12, module=2, helix_angle=10, face_width=15)
    proof, _, _ = brep_mesh_proof(r, 0.005)
    assert proof.passed, proof.defects
    assert proof.genus == 0
