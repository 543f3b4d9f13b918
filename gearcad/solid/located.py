"""Straight prisms of rotationally repeated loops: one pitch built, the others located copies.

A gear section is one pitch of curves laid down z times by a rotation about the axis. The
lateral faces of one pitch (and their bottom, top and side edges) are built once; the other
pitches are the same faces with a location ``L^k`` (``L`` the rotation by one pitch), so they
share the pitch's surfaces, curves and pcurves instead of z transformed copies. Neighbouring
pitches share their side edge: the side edge that ends pitch 0 is the side edge that starts it,
located by ``L``, so in pitch k it is the start edge located by ``L^(k+1)`` (the same shape,
location for location, as pitch k + 1's start edge). The last face of the last pitch closes
the loop onto pitch 0's first vertices and is built on its own (``L^z`` is the identity as a
rotation, not as a location). The planar caps are bounded by the located edges (no pcurves:
OCC projects edges onto planes itself).

All faces share their edges, so the shell is closed by construction (mm, radians).
"""

from __future__ import annotations

from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_CylindricalSurface, Geom_Line, Geom_Plane, Geom_SurfaceOfLinearExtrusion
from OCP.gp import gp_Ax3, gp_Dir, gp_Pnt
from OCP.TopAbs import TopAbs_FORWARD, TopAbs_REVERSED
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Edge, TopoDS_Face, TopoDS_Shape, TopoDS_Wire

from gearcad.errors import GearError
from gearcad.solid.edges import geom_curve, make_vertex, step_transform
from gearcad.solid.profile import ProfileLoop
from gearcad.solid.sweep import (
    TOL,
    ShellBuilder,
    _ccw_circle,
    _cylinder_pcurves,
    _line2d,
    _powers,
    _rotated_curve,
)

_DZ = gp_Dir(0, 0, 1)


def can_locate(loop: ProfileLoop) -> bool:
    """True if the loop is a pattern turned about the axis (no translation, no closing)."""
    return not loop.closing and not any(loop.step_offset) and (
        loop.repeats == 1 or loop.step_angle != 0.0)


class _LoopPrism:
    """The lateral faces of one loop between z0 and z1 and its bottom/top edges in order."""

    def __init__(self, shell: ShellBuilder, loop: ProfileLoop, hole: bool, angle: float,
                 z0: float, z1: float) -> None:
        self.shell, self.hole = shell, hole
        self.z0, self.h = z0, z1 - z0
        curves = [_rotated_curve(c, angle) for c in loop.pattern]
        self.count = loop.repeats
        self.trsf = step_transform(loop.step_angle, (0.0, 0.0))
        step = TopLoc_Location(self.trsf)
        self.locations = _powers(step, self.count)
        self.step = step
        p = len(curves)
        self.bottom_geom = [geom_curve(c, z0) for c in curves]
        self.top_geom = [geom_curve(c, z1) for c in curves]
        self.curves = curves
        vb = [make_vertex(g.Value(g.FirstParameter())) for g in self.bottom_geom]
        vt = [make_vertex(g.Value(g.FirstParameter())) for g in self.top_geom]
        self.vb, self.vt = vb, vt
        closing = self.count > 1
        self.sides = [shell._edge(Geom_Line(gp_Pnt(float(c.start[0]), float(c.start[1]), z0),
                                           _DZ), vb[j], vt[j], 0.0, self.h)
                      for j, c in enumerate(curves)]
        self.bottom, self.top = [], []
        for j in range(p):
            last = j == p - 1
            nb = TopoDS.Vertex_s(vb[0].Moved(step)) if (last and closing) else vb[(j + 1) % p]
            nt = TopoDS.Vertex_s(vt[0].Moved(step)) if (last and closing) else vt[(j + 1) % p]
            self._check_gap(self.bottom_geom[j], nb, j)
            self.bottom.append(shell._edge(self.bottom_geom[j], vb[j], nb))
            self.top.append(shell._edge(self.top_geom[j], vt[j], nt))
        self.faces: list[TopoDS_Face] = []
        for j in range(p):
            last = j == p - 1
            end = self.sides[0].Moved(step) if (last and closing) else self.sides[(j + 1) % p]
            self.faces.append(self._face(j, self.bottom[j], self.top[j], self.sides[j],
                                         TopoDS.Edge_s(end)))
        # the face that closes the loop: the last curve of the last pitch, onto vertex 0
        self.closure: TopoDS_Face | None = None
        self.closure_edges: tuple[TopoDS_Edge, TopoDS_Edge] | None = None
        if closing:
            loc = self.locations[-1]
            trsf = loc.Transformation()
            j = p - 1
            cb = self.bottom_geom[j].Transformed(trsf)
            ct = self.top_geom[j].Transformed(trsf)
            eb = shell._edge(cb, TopoDS.Vertex_s(vb[j].Moved(loc)), vb[0])
            et = shell._edge(ct, TopoDS.Vertex_s(vt[j].Moved(loc)), vt[0])
            start = TopoDS.Edge_s(self.sides[j].Moved(loc))
            self.closure = self._face(j, eb, et, start, self.sides[0], trsf)
            self.closure_edges = (eb, et)

    @staticmethod
    def _check_gap(curve, vertex, j: int) -> None:
        gap = curve.Value(curve.LastParameter()).Distance(BRep_Tool.Pnt_s(vertex))
        if gap > 1e-6:
            raise GearError(f"profile curves {j} and {j + 1} do not meet (gap {gap:.3g} mm)",
                            "profile_gap", gap, "<= 1e-6 mm")

    def _face(self, j: int, bottom: TopoDS_Edge, top: TopoDS_Edge, start: TopoDS_Edge,
              end: TopoDS_Edge, trsf=None) -> TopoDS_Face:
        b = self.shell.builder
        c = self.curves[j]
        face = TopoDS_Face()
        if _ccw_circle(c):
            cx, cy, r, _, _ = c.circle
            surf = Geom_CylindricalSurface(gp_Ax3(gp_Pnt(cx, cy, self.z0), _DZ, gp_Dir(1, 0, 0)), r)
            if trsf is not None:
                surf = surf.Transformed(trsf)
            b.MakeFace(face, surf, TOL)
            pcs = _cylinder_pcurves(bottom, top, 0.0, self.h)
        else:
            surf = Geom_SurfaceOfLinearExtrusion(BRep_Tool.Curve_s(bottom, 0.0, 0.0), _DZ)
            b.MakeFace(face, surf, TOL)
            g = self.bottom_geom[j]
            u0, u1 = g.FirstParameter(), g.LastParameter()
            pcs = (_line2d(0.0, 0.0, 1.0, 0.0), _line2d(0.0, self.h, 1.0, 0.0),
                   _line2d(u0, 0.0, 0.0, 1.0), _line2d(u1, 0.0, 0.0, 1.0))
        wire = TopoDS_Wire()
        b.MakeWire(wire)
        b.Add(wire, bottom.Oriented(TopAbs_FORWARD))
        b.Add(wire, end.Oriented(TopAbs_FORWARD))
        b.Add(wire, top.Oriented(TopAbs_REVERSED))
        b.Add(wire, start.Oriented(TopAbs_REVERSED))
        wire.Closed(True)
        b.Add(face, wire)
        for edge, pc in zip((bottom, top, start, end), pcs, strict=True):
            b.UpdateEdge(edge, pc, face, TOL)
        return face

    def lateral(self) -> list[TopoDS_Shape]:
        """Every lateral face of the loop (material on the left of the loop)."""
        out: list[TopoDS_Shape] = []
        last = len(self.faces) - 1
        for k, loc in enumerate(self.locations):
            for j, f in enumerate(self.faces):
                if self.closure is not None and k == self.count - 1 and j == last:
                    out.append(self.closure)  # built in place
                else:
                    out.append(f.Moved(loc) if k else f)
        return [f.Reversed() if self.hole else f for f in out]

    def edges(self, top: bool) -> list[TopoDS_Shape]:
        """The bottom (or top) edges of the loop in order."""
        template = self.top if top else self.bottom
        out: list[TopoDS_Shape] = []
        last = len(template) - 1
        for k, loc in enumerate(self.locations):
            for j, e in enumerate(template):
                if self.closure_edges is not None and k == self.count - 1 and j == last:
                    out.append(self.closure_edges[1 if top else 0])
                else:
                    out.append(e.Moved(loc) if k else e)
        return out


def located_prism(outer: tuple[ProfileLoop, float], holes: list[tuple[ProfileLoop, float]],
                  z0: float, z1: float) -> TopoDS_Shape:
    """The straight prism (z0..z1, mm) of the region inside ``outer`` and outside ``holes``
    (each a counter-clockwise loop and the angle it is turned by, radians)."""
    if not z1 - z0 > 0:
        raise GearError(f"prism height {z1 - z0:g} mm", "face_width", z1 - z0, "must be > 0")
    shell = ShellBuilder()
    loops = [_LoopPrism(shell, outer[0], False, outer[1], z0, z1)]
    loops += [_LoopPrism(shell, lp, True, a, z0, z1) for lp, a in holes]
    for lp in loops:
        shell.faces.extend(lp.lateral())
    b = shell.builder
    for top in (False, True):
        z = z1 if top else z0
        face = TopoDS_Face()
        b.MakeFace(face, Geom_Plane(gp_Pnt(0, 0, z), _DZ), TOL)
        for lp in loops:
            wire = TopoDS_Wire()
            b.MakeWire(wire)
            edges = lp.edges(top)
            if lp.hole:
                for e in reversed(edges):
                    b.Add(wire, e.Oriented(TopAbs_REVERSED))
            else:
                for e in edges:
                    b.Add(wire, e.Oriented(TopAbs_FORWARD))
            wire.Closed(True)
            b.Add(face, wire)
        shell.faces.append(face if top else face.Reversed())
    return shell.solid()


__all__ = ["can_locate", "located_prism"]
