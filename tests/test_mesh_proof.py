"""Watertight proofs over the parameter space (hypothesis), and the proof catching defects.

Sources: a closed oriented 2-manifold has every directed edge matched by its opposite
(Euler/halfedge definition); genus = number of through holes of the part (handlebody);
volume = outline area x face width minus the features (Cavalieri: every section of a
twisted prism is the outline turned, of the same area).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import gearcad
from gearcad.errors import GearError
from gearcad.mesh import proved_mesh
from gearcad.mesh.proof import prove_triangles


@st.composite
def gears(draw):
    teeth = draw(st.integers(8, 90))
    module = draw(st.sampled_from([0.5, 0.8, 1.0, 1.5, 2.0, 3.0, 5.0]))
    helix = draw(st.sampled_from([0.0, 0.0, 8.0, 15.0, 22.5, 35.0]))
    shift = draw(st.floats(-0.3, 0.6))
    face = draw(st.floats(3.0, 15.0)) * module
    options = {}
    kind = draw(st.sampled_from(["plain", "bore", "keyway", "hub", "web", "herringbone",
                                 "gap", "chamfer", "round"]))
    pitch = teeth * module / math.cos(math.radians(helix))
    root = pitch - 2.5 * module + 2 * shift * module
    hole = round(0.3 * (root - 4 * module), 1)
    if kind in ("bore", "keyway", "hub", "web") and hole >= 2:
        options["bore"] = hole
        if kind == "keyway" and 6 < hole <= 230:
            options["keyway"] = True
        if kind == "hub":
            options["hub_diameter"] = round(hole + 0.4 * (root - hole), 1)
            options["hub_length"] = 0.5 * face
        if kind == "web":
            options["web_thickness"] = 0.4 * face
            options["lightening_holes"] = draw(st.integers(0, 6))
    if kind in ("herringbone", "gap") and helix:
        options["herringbone"] = True
        if kind == "gap":
            options["herringbone_gap"] = 0.2 * face
    if kind == "chamfer":
        options["tooth_chamfer"] = 0.2 * module
    if kind == "round":
        options["tooth_round"] = 0.3 * module
    try:
        return gearcad.Gear(teeth, module, helix_angle=helix, profile_shift=shift,
                            face_width=face, **options)
    except GearError:
        assume(False)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(gears())
def test_every_gear_mesh_is_proved_watertight(gear):
    try:
        pm = proved_mesh(gear)
    except GearError as exc:  # a feature that does not fit this gear is refused clearly
        assert exc.parameter is not None
        assume(False)
    p = pm.proof
    assert p.passed, p.defects
    assert p.status == "NoError" and p.open_edges == 0 and p.duplicate_edges == 0
    assert p.degenerate_triangles == 0 and p.signed_volume > 0
    assert pm.design.flank_error <= pm.design.tolerance
    f = gear.features
    holes = (1 if (f.bore or f.hex_bore) else 0) + (f.lightening_holes if f.web_thickness else 0)
    assert p.genus == holes


def _cube():
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1],
                  [0, 1, 1]], dtype=np.float32) * 10
    t = np.array([[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
                  [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]])
    return v, t


def test_cube_is_proved_with_its_volume():
    v, t = _cube()
    p = prove_triangles(v, t)
    assert p.passed, p.defects
    assert p.volume == pytest.approx(1000.0) and p.genus == 0


def test_removed_triangle_is_open():
    v, t = _cube()
    p = prove_triangles(v, t[1:])
    assert not p.passed and p.open_edges == 3 and p.status == "NotManifold"


def test_flipped_triangle_is_caught():
    v, t = _cube()
    t = t.copy()
    t[0] = t[0][::-1]
    p = prove_triangles(v, t)
    assert not p.passed and p.duplicate_edges == 3


def test_inside_out_is_caught():
    v, t = _cube()
    p = prove_triangles(v, t[:, ::-1])
    assert not p.passed
    assert any("inside out" in d for d in p.defects)


def test_degenerate_triangle_is_caught():
    v, t = _cube()
    v = np.vstack([v, [[5, 0, 0]]]).astype(np.float32)  # on the edge 0-1 of the bottom
    # split bottom triangle (0, 2, 1) at the new vertex 8 and add a zero-area sliver
    t = np.vstack([t[1:], [[0, 2, 8], [8, 2, 1]], [[0, 8, 1]], [[0, 1, 8]]])
    p = prove_triangles(v, t)
    assert p.degenerate_triangles >= 2 and not p.passed


def test_design_mismatch_is_reported():
    v, t = _cube()
    design = {"name": "cube", "tolerance": 0.005, "flank_error": 0.001,
              "chord_tolerance": 0.005, "twist_divisions": 1, "volume": 900.0,
              "volume_slack": 0.0, "genus": 1}
    p = prove_triangles(v, t, design=design)
    assert any("genus 0" in d for d in p.defects)
    assert any("volume" in d for d in p.defects)
