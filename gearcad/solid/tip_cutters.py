"""B-rep cutters for the chamfer or round on the tip edges at both tooth ends (mm).

The cutter's section is :meth:`gearcad.tip_edges.TipEdge.profile` (a cone or a torus section
when revolved about z for a gear, a wedge or quarter-cylinder prism along x for a rack); the
volume it removes comes from :func:`gearcad.tip_edges.removed_volume` (quadrature of the exact
outline), so the checked volume stays independent of the boolean.

Speed: the cone crosses the end face transversally (it continues ``margin`` below it) instead
of ending on it with an edge in the face's plane; both cutters go into one boolean, run in
parallel. On a z=20 m=2 spur gear this took the cut from 1.7 s to 0.7-1.2 s, on the z=30
helical case from 5.0 s to 2.9 s (benchmarks/bench_solid.py has the rows).

Callable on their own (e.g. for lofted solids): :func:`tip_edge_cutter` (kind, size, tip
radius, end face, internal) and :func:`cut_tip_edges`.
"""

from __future__ import annotations

import math

from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
from OCP.BRepBuilderAPI import (
    BRepBuilderAPI_MakeEdge,
    BRepBuilderAPI_MakeFace,
    BRepBuilderAPI_MakeWire,
)
from OCP.BRepPrimAPI import BRepPrimAPI_MakePrism, BRepPrimAPI_MakeRevol
from OCP.GC import GC_MakeArcOfCircle
from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Vec
from OCP.TopoDS import TopoDS_Shape
from OCP.TopTools import TopTools_ListOfShape

from gearcad.errors import GearError
from gearcad.tip_edges import TipEdge, check_size, removed_volume, tip_edge, tip_extreme


def _profile_face(edge: TipEdge, margin: float, to3d) -> TopoDS_Shape:
    """The planar face of the cutter's section; ``to3d(q, w)`` -> gp_Pnt."""
    items = edge.profile(margin)
    wire = BRepBuilderAPI_MakeWire()
    start = items[0][1]
    prev = start
    closing = [] if items[-1][1] == start else [("line", start)]
    for item in [*items[1:], *closing]:
        kind, end = item[0], item[1]
        if kind == "line":
            e = BRepBuilderAPI_MakeEdge(to3d(*prev), to3d(*end)).Edge()
        else:
            arc = GC_MakeArcOfCircle(to3d(*prev), to3d(*item[2]), to3d(*end)).Value()
            e = BRepBuilderAPI_MakeEdge(arc).Edge()
        wire.Add(e)
        prev = end
    if not wire.IsDone():
        raise GearError("the tip edge cutter's section did not close", edge.parameter,
                        edge.size, "a closed section")
    return BRepBuilderAPI_MakeFace(wire.Wire(), True).Face()


def tip_edge_cutter(edge: TipEdge, tip: float, z_face: float, upward: bool,
                    internal: bool = False, margin: float = 1.0, seam: float = 0.0
                    ) -> TopoDS_Shape:
    """The ring (solid of revolution about z) that chamfers or rounds the tip edge of the end
    face at ``z_face`` (mm); ``upward``: the material lies above that face; ``tip``: the tip
    radius r_a (the smallest radius of an internal gear, whose cutter opens inwards);
    ``seam``: the angle (rad) of the revolved faces' seam (best in a tooth space)."""
    s = 1.0 if upward else -1.0
    sigma = -1.0 if internal else 1.0
    c, sn = math.cos(seam), math.sin(seam)
    face = _profile_face(edge, margin, lambda q, w: gp_Pnt(
        (tip + sigma * q) * c, (tip + sigma * q) * sn, z_face + s * w))
    return BRepPrimAPI_MakeRevol(face, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)),
                                 2 * math.pi).Shape()


def rack_tip_edge_cutter(edge: TipEdge, tip_height: float, z_face: float, upward: bool,
                         x0: float, x1: float, margin: float = 1.0) -> TopoDS_Shape:
    """The prism along x (from ``x0`` to ``x1``, mm) that chamfers or rounds a rack's tip
    edges (tip plane y = ``tip_height``) on the end face at ``z_face``. A helical rack's
    sections slide along x; the prism along x cuts every one of them alike."""
    s = 1.0 if upward else -1.0
    face = _profile_face(edge, margin,
                         lambda q, w: gp_Pnt(x0, tip_height + q, z_face + s * w))
    return BRepPrimAPI_MakePrism(face, gp_Vec(x1 - x0, 0.0, 0.0)).Shape()


def _cut_all(shape: TopoDS_Shape, tools: list[TopoDS_Shape], what: str) -> TopoDS_Shape:
    op = BRepAlgoAPI_Cut()
    args, tls = TopTools_ListOfShape(), TopTools_ListOfShape()
    args.Append(shape)
    for t in tools:
        tls.Append(t)
    op.SetArguments(args)
    op.SetTools(tls)
    op.SetRunParallel(True)
    op.Build()
    if not op.IsDone():
        raise GearError(f"cutting the {what} failed", what, None, "a successful boolean")
    return op.Shape()


def cut_tip_edges(shape: TopoDS_Shape, gear, face_width: float,
                  faces: tuple[tuple[float, bool], ...] | None = None
                  ) -> tuple[TopoDS_Shape, float]:
    """Chamfer or round the tip edges of ``gear`` (its ``features.tooth_chamfer`` or
    ``tooth_round``) on the end faces ``faces`` ((z, material above), default z = 0 and
    z = face width); returns (shape, removed volume in mm^3). Gear, internal gear or rack."""
    edge = tip_edge(gear.features)
    if edge is None:
        return shape, 0.0
    spec = gear.spec
    outline = gear.outline
    rack = hasattr(spec, "rack_length")
    internal = bool(getattr(spec, "internal", False))
    tip = tip_extreme(outline, internal, rack)
    if rack:
        depth = float(gear.data["tip_height"] - gear.data["root_height"])
    else:
        depth = abs(spec.reference_tip_diameter - spec.reference_root_diameter) / 2
    check_size(edge, depth, face_width)
    margin = min(1.0, 0.5 * (depth - edge.size))  # stays clear of hubs inside the root
    if faces is None:
        faces = ((0.0, True), (face_width, False))
    if rack:
        import numpy as np

        x = outline.sample(0.01)[:, 0]
        slide = abs(math.tan(spec.beta)) * face_width
        x0, x1 = float(np.min(x)) - slide - 1.0, float(np.max(x)) + slide + 1.0
        tools = [rack_tip_edge_cutter(edge, tip, z, up, x0, x1, margin) for z, up in faces]
    else:  # seams at angle 0 (moved into a tooth space, the cut came out right but the
        # volume check's closed-form cylinder rule mis-integrated a tip land whose pcurves
        # then straddle the cylinder's u seam; FreeCAD 0.20 needs them moved, see shapes.py)
        tools = [tip_edge_cutter(edge, tip, z, up, internal, margin) for z, up in faces]
    shape = _cut_all(shape, tools, edge.parameter)
    return shape, len(faces) * removed_volume(edge, outline, tip, internal, rack)
