"""Straight gear prisms built from one pitch and located copies (gearcad.solid.located).

Sources of the expected numbers:
* volume: Cavalieri -- every section of a straight prism is the outline (or the rim circle
  minus it for a ring), so V = outline.area() * b; outline.area() is Green's theorem on the
  exact segments, independent of the B-rep;
* face count: z pitches of the outline's pattern, one lateral face per pattern segment, plus
  the two rim half-cylinders of a ring and the two end faces;
* a located face turned about the axis encloses the same (1/3) integral p . n dA as its
  template (p and n turn together), so the volume integrated once per template equals the
  sum over every face, and both equal the exact area x b.
"""

from __future__ import annotations

import math

import pytest

pytest.importorskip("OCP")

from OCP.BRepCheck import BRepCheck_Analyzer  # noqa: E402
from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE  # noqa: E402
from OCP.TopExp import TopExp  # noqa: E402
from OCP.TopLoc import TopLoc_Location  # noqa: E402
from OCP.TopTools import (  # noqa: E402
    TopTools_IndexedDataMapOfShapeListOfShape,
    TopTools_IndexedMapOfShape,
)

import gearcad  # noqa: E402
from gearcad.solid.body import gear_body  # noqa: E402
from gearcad.solid.check import check_solid, located_volume, solid_volume  # noqa: E402

CASES = [
    dict(teeth=20, module=2, face_width=10),
    dict(teeth=60, module=1, internal=True, face_width=10),
    dict(teeth=7, module=3, face_width=5, profile_shift=0.4),
]


def _faces(shape) -> int:
    m = TopTools_IndexedMapOfShape()
    TopExp.MapShapes_s(shape, TopAbs_FACE, m)
    return m.Extent()


@pytest.mark.parametrize("kw", CASES, ids=lambda kw: f"z{kw['teeth']}")
def test_located_prism_is_a_valid_closed_solid(kw):
    g = gearcad.Gear(**kw)
    body = gear_body(g)
    solid = body.solid
    assert BRepCheck_Analyzer(solid).IsValid()
    b = kw["face_width"]
    area = g.outline.area()
    expected = (math.pi * (g.spec.rim_outer_diameter() / 2) ** 2 - area) * b if \
        kw.get("internal") else area * b
    assert check_solid(solid, expected) == pytest.approx(expected, rel=1e-7)
    pattern = len(g.outline.pattern)
    rim = 2 if kw.get("internal") else 0
    assert _faces(solid) == kw["teeth"] * pattern + rim + 2
    # every edge bounds exactly two faces (closed by construction, shared located edges)
    edge_faces = TopTools_IndexedDataMapOfShapeListOfShape()
    TopExp.MapShapesAndAncestors_s(solid, TopAbs_EDGE, TopAbs_FACE, edge_faces)
    counts = {edge_faces.FindFromIndex(i).Size() for i in range(1, edge_faces.Extent() + 1)}
    assert counts == {2}


@pytest.mark.parametrize("kw", CASES[:2], ids=lambda kw: f"z{kw['teeth']}")
def test_located_volume_equals_face_by_face_sums(kw):
    body = gear_body(gearcad.Gear(**kw))
    once = located_volume(body.solid)
    assert once == pytest.approx(solid_volume(body.solid), rel=1e-12)
    assert once == pytest.approx(body.expected_volume, rel=1e-7)
    # the pitches are located copies: few distinct faces once the locations are dropped
    bases = TopTools_IndexedMapOfShape()
    m = TopTools_IndexedMapOfShape()
    TopExp.MapShapes_s(body.solid, TopAbs_FACE, m)
    for i in range(1, m.Extent() + 1):
        bases.Add(m.FindKey(i).Located(TopLoc_Location()))
    assert bases.Extent() <= len(gearcad.Gear(**kw).outline.pattern) + 1 + 2 + 2


@pytest.mark.parametrize("kw", [
    dict(teeth=30, module=2, helix_angle=20, face_width=20),
    dict(teeth=24, module=2, helix_angle=15, hand="left", face_width=16, herringbone=True,
         herringbone_gap=4),
    dict(teeth=20, module=2, face_width=10, bore=10, keyway=True, hub_diameter=20,
         hub_length=5),
], ids=["helical", "herringbone-gap", "spur-bore-hub"])
def test_located_stacks(kw):
    """Screw sweeps and feature stacks: the pitches are located copies too; volume by
    Cavalieri from the exact areas (Body.expected_volume), edges shared by two faces."""
    g = gearcad.Gear(**kw)
    body = gear_body(g)
    assert BRepCheck_Analyzer(body.solid).IsValid()
    assert check_solid(body.solid, body.expected_volume) == pytest.approx(
        body.expected_volume, rel=1e-7)
    assert located_volume(body.solid) == pytest.approx(solid_volume(body.solid), rel=1e-12)
    edge_faces = TopTools_IndexedDataMapOfShapeListOfShape()
    TopExp.MapShapesAndAncestors_s(body.solid, TopAbs_EDGE, TopAbs_FACE, edge_faces)
    assert {edge_faces.FindFromIndex(i).Size() for i in range(1, edge_faces.Extent() + 1)} \
        == {2}
    bases = TopTools_IndexedMapOfShape()
    m = TopTools_IndexedMapOfShape()
    TopExp.MapShapes_s(body.solid, TopAbs_FACE, m)
    for i in range(1, m.Extent() + 1):
        bases.Add(m.FindKey(i).Located(TopLoc_Location()))
    assert bases.Extent() < m.Extent() / 3  # most faces are located copies
