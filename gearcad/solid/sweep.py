"""Closed shells of gear bodies built face by face: prisms and true screw (helical) sweeps.

A body is a stack of *stages* between *levels*. A level holds, for every loop of the section
(outline, rim, holes), the edges of the loop at one height and turned by that loop's angle. A
stage sweeps every loop of its bottom level up to a new level:

* rate 0 (spur, or a loop that is a circle about the axis): each curve is extruded along z:
  a plane/extrusion surface for B-splines, a cylinder for arcs;
* rate != 0 (helical): the screw motion turns the section by ``rate`` radians per mm. Each
  B-spline (arcs as rational B-splines) becomes the tensor-product surface whose v-direction
  is the polynomial form of the rotation (:mod:`gearcad.solid.rotation_fit`); arcs about the
  axis stay cylinders. The edges between neighbouring faces are the helices of the joints.

All faces of a stage share their edges with their neighbours and with the levels, so the
shell is closed by construction, with no sewing and no booleans. Edges carry their exact
pcurves (straight lines in the face's parameters). The pattern's geometry is built once and
the other teeth are rigid rotations of it (done in OCC); with ``ShellBuilder(located=True)``
(the stacks of :mod:`gearcad.solid.stack`) a turned pattern's edges and faces are built for
one pitch only and the other pitches are located copies sharing that geometry (the last
face, which closes the loop, is built in place; see :mod:`gearcad.solid.located`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
from OCP.Geom import (
    Geom_BSplineCurve,
    Geom_BSplineSurface,
    Geom_Curve,
    Geom_CylindricalSurface,
    Geom_Line,
    Geom_Plane,
    Geom_Surface,
    Geom_SurfaceOfLinearExtrusion,
)
from OCP.Geom2d import Geom2d_BSplineCurve, Geom2d_Curve, Geom2d_Line
from OCP.GeomAPI import GeomAPI
from OCP.gp import gp_Ax3, gp_Dir, gp_Dir2d, gp_Pln, gp_Pnt, gp_Pnt2d, gp_Trsf
from OCP.TColgp import TColgp_Array1OfPnt2d, TColgp_Array2OfPnt
from OCP.TColStd import TColStd_Array2OfReal
from OCP.TopAbs import TopAbs_FORWARD, TopAbs_REVERSED
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import (
    TopoDS,
    TopoDS_Edge,
    TopoDS_Face,
    TopoDS_Shell,
    TopoDS_Solid,
    TopoDS_Vertex,
    TopoDS_Wire,
)

from gearcad.errors import GearError
from gearcad.solid.edges import (
    geom_curve,
    int_array,
    make_vertex,
    point_array,
    real_array,
    step_transform,
)
from gearcad.solid.profile import EDGE_TOLERANCE, ProfileCurve, ProfileLoop
from gearcad.solid.rotation_fit import rotation_bezier

TOL = EDGE_TOLERANCE
_DZ = gp_Dir(0, 0, 1)


def _is_axis_circle(c: ProfileCurve) -> bool:
    return c.circle is not None and abs(c.circle[0]) < 1e-12 and abs(c.circle[1]) < 1e-12


def _ccw_circle(c: ProfileCurve) -> bool:
    return c.circle is not None and c.circle[4] > c.circle[3]


def invariant(loop: ProfileLoop) -> bool:
    """True if the loop is a circle about the z axis (unchanged by any rotation about it)."""
    return all(_is_axis_circle(c) for c in loop.curves)


@dataclass
class _Entry:
    """One curve of a loop: its template (pattern index) and the rigid copy it sits in."""

    key: tuple
    curve: ProfileCurve
    trsf: gp_Trsf | None  # None: the template itself


def _entries(loop: ProfileLoop) -> list[_Entry]:
    out = []
    off = np.asarray(loop.step_offset, dtype=float)
    for k in range(loop.repeats):
        trsf = None if k == 0 else step_transform(k * loop.step_angle, k * off)
        out.extend(_Entry(("p", j), c, trsf) for j, c in enumerate(loop.pattern))
    out.extend(_Entry(("c", j), c, None) for j, c in enumerate(loop.closing))
    return out


def _moved(geom, trsf: gp_Trsf | None):
    return geom if trsf is None else geom.Transformed(trsf)


def _rotated_curve(c: ProfileCurve, angle: float) -> ProfileCurve:
    if angle == 0.0:
        return c
    ca, sa = math.cos(angle), math.sin(angle)
    return c.transformed(np.array([[ca, -sa], [sa, ca]]))


@dataclass
class LevelLoop:
    """A loop at one level: its edges and start vertices in loop order, and its angle."""

    loop: ProfileLoop
    hole: bool
    angle: float
    z: float
    edges: list[TopoDS_Edge] = field(default_factory=list)
    vertices: list[TopoDS_Vertex] = field(default_factory=list)
    #: > 0: the edges of the pattern's copies are located copies of the first ``pitch``
    #: edges (the last edge, closing the loop, is built in place); 0: all built in place
    pitch: int = 0
    #: the copies' locations (identity, step, step^2, ...): one datum for the whole loop, as
    #: OCC compares locations by their datums
    locations: list = field(default_factory=list)


def _locatable(loop: ProfileLoop) -> bool:
    return loop.repeats > 1 and loop.step_angle != 0.0 and not loop.closing \
        and not any(loop.step_offset)


def _powers(step: TopLoc_Location, count: int) -> list[TopLoc_Location]:
    """[identity, step, step^2, ...] (count locations; equal powers compare equal)."""
    out = [TopLoc_Location()]
    for _ in range(1, count):
        out.append(out[-1].Multiplied(step))
    return out


def _copies(template: list, locations: list[TopLoc_Location], last) -> list:
    """Every copy of the template shapes in loop order; the very last one is ``last``."""
    out = [template]
    out += [[shape.Moved(loc) for shape in template] for loc in locations[1:]]
    flat = [x for part in out for x in part]
    flat[-1] = last
    return flat


class ShellBuilder:
    """Collects faces that share edges; ``solid()`` closes them into one solid.

    ``located``: loops that are a pattern turned about the axis are built for one pitch and
    laid down as located copies (shared geometry, see :mod:`gearcad.solid.located`)."""

    def __init__(self, located: bool = False) -> None:
        self.builder = BRep_Builder()
        self.faces: list[TopoDS_Face] = []
        self.located = located

    # --- levels and stages --------------------------------------------------------------
    def loop_level(self, loop: ProfileLoop, hole: bool, z: float, angle: float = 0.0
                   ) -> LevelLoop:
        """The edges of one loop at height ``z`` (mm), turned by ``angle`` (radians)."""
        return self._level_loop(loop, hole, angle, z)

    def sweep_loop(self, ll: LevelLoop, z1: float, rate: float = 0.0) -> LevelLoop:
        """Side faces of one loop from its level up to ``z1``; returns the top level."""
        if not z1 - ll.z > 0:
            raise GearError(f"stage height {z1 - ll.z:g} mm", "face_width", z1 - ll.z,
                            "must be > 0")
        return self._sweep_loop(ll, z1, rate)

    def _level_loop(self, loop: ProfileLoop, hole: bool, angle: float, z: float) -> LevelLoop:
        if self.located and _locatable(loop):
            return self._located_level(loop, hole, angle, z)
        entries = _entries(loop)
        templates: dict[tuple, Geom_Curve] = {}
        curves = []
        for e in entries:
            if e.key not in templates:
                templates[e.key] = geom_curve(_rotated_curve(e.curve, angle), z)
            curves.append(_moved(templates[e.key], e.trsf))
        verts = [make_vertex(c.Value(c.FirstParameter())) for c in curves]
        n = len(curves)
        edges = []
        for i, c in enumerate(curves):
            end = c.Value(c.LastParameter())
            gap = end.Distance(BRep_Tool.Pnt_s(verts[(i + 1) % n]))
            if gap > 1e-6:
                raise GearError(f"profile curves {i} and {(i + 1) % n} do not meet "
                                f"(gap {gap:.3g} mm)", "profile_gap", gap, "<= 1e-6 mm")
            edges.append(self._edge(c, verts[i], verts[(i + 1) % n]))
        return LevelLoop(loop, hole, angle, z, edges, verts)

    def _located_level(self, loop: ProfileLoop, hole: bool, angle: float, z: float
                       ) -> LevelLoop:
        """The level of a turned pattern: one pitch of edges, located copies, and the last
        edge built in place onto the first vertex."""
        curves = [geom_curve(_rotated_curve(c, angle), z) for c in loop.pattern]
        p, count = len(curves), loop.repeats
        step = TopLoc_Location(step_transform(loop.step_angle, (0.0, 0.0)))
        locs = _powers(step, count)
        verts = [make_vertex(c.Value(c.FirstParameter())) for c in curves]
        ends = verts[1:] + [TopoDS.Vertex_s(verts[0].Moved(step))]
        edges = []
        for j, c in enumerate(curves):
            gap = c.Value(c.LastParameter()).Distance(BRep_Tool.Pnt_s(ends[j]))
            if gap > 1e-6:
                raise GearError(f"profile curves {j} and {(j + 1) % p} do not meet "
                                f"(gap {gap:.3g} mm)", "profile_gap", gap, "<= 1e-6 mm")
            edges.append(self._edge(c, verts[j], ends[j]))
        last = self._edge(curves[-1].Transformed(locs[-1].Transformation()),
                          TopoDS.Vertex_s(verts[-1].Moved(locs[-1])), verts[0])
        all_edges = [TopoDS.Edge_s(e) for e in _copies(edges, locs, last)]
        all_verts = [TopoDS.Vertex_s(v) for v in _copies(verts, locs, None)[:-1]]
        all_verts.append(TopoDS.Vertex_s(verts[-1].Moved(locs[-1])))
        return LevelLoop(loop, hole, angle, z, all_edges, all_verts, p, locs)

    def _edge(self, curve: Geom_Curve, v0: TopoDS_Vertex, v1: TopoDS_Vertex,
              p0: float | None = None, p1: float | None = None) -> TopoDS_Edge:
        p0 = curve.FirstParameter() if p0 is None else p0
        p1 = curve.LastParameter() if p1 is None else p1
        mk = BRepBuilderAPI_MakeEdge(curve, v0, v1, p0, p1)
        if not mk.IsDone():
            raise GearError(f"edge could not be made ({mk.Error()})", "edge", None, "valid edge")
        return mk.Edge()

    def _sweep_loop(self, ll: LevelLoop, z1: float, rate: float) -> LevelLoop:
        z0, h = ll.z, z1 - ll.z
        angle1 = ll.angle + rate * h
        radius = max(float(np.max(np.hypot(*np.asarray(c.rational().poles).T)))
                     for c in ll.loop.pattern + ll.loop.closing)
        rot = rotation_bezier(ll.angle, rate, h, radius) if rate else None
        if ll.pitch:
            return self._located_sweep(ll, z1, rate, rot)
        entries = _entries(ll.loop)
        # templates per pattern curve: surface, top curve, start side curve, pcurves
        templates: dict[tuple, _Template] = {}
        for e in entries:
            if e.key not in templates:
                templates[e.key] = _template(e.curve, ll.angle, angle1, z0, h, rot)
        n = len(entries)
        top_curves = [_moved(templates[e.key].top, e.trsf) for e in entries]
        top_verts = [make_vertex(c.Value(c.FirstParameter())) for c in top_curves]
        sides = []
        for i, e in enumerate(entries):
            t = templates[e.key]
            sides.append(self._edge(_moved(t.side, e.trsf), ll.vertices[i], top_verts[i],
                                    0.0, h))
        top_edges = [self._edge(c, top_verts[i], top_verts[(i + 1) % n])
                     for i, c in enumerate(top_curves)]
        for i, e in enumerate(entries):
            face = self._lateral(templates[e.key], ll.edges[i], top_edges[i], sides[i],
                                 sides[(i + 1) % n], rate * h, h, e.trsf)
            self.faces.append(face.Reversed() if ll.hole else face)
        return LevelLoop(ll.loop, ll.hole, angle1, z1, top_edges, top_verts)

    def _located_sweep(self, ll: LevelLoop, z1: float, rate: float, rot) -> LevelLoop:
        """:meth:`_sweep_loop` of a located level: the faces of one pitch, located copies,
        and the face that closes the loop built in place."""
        z0, h = ll.z, z1 - ll.z
        angle1 = ll.angle + rate * h
        loop, p = ll.loop, ll.pitch
        locs = ll.locations
        step = locs[1]
        last_trsf = locs[-1].Transformation()
        temps = [_template(c, ll.angle, angle1, z0, h, rot) for c in loop.pattern]
        top_v = [make_vertex(t.top.Value(t.top.FirstParameter())) for t in temps]
        top_end = top_v[1:] + [TopoDS.Vertex_s(top_v[0].Moved(step))]
        sides = [self._edge(t.side, ll.vertices[j], top_v[j], 0.0, h)
                 for j, t in enumerate(temps)]
        side_end = sides[1:] + [TopoDS.Edge_s(sides[0].Moved(step))]
        tops = [self._edge(t.top, top_v[j], top_end[j]) for j, t in enumerate(temps)]
        faces = [self._lateral(temps[j], ll.edges[j], tops[j], sides[j], side_end[j], rate * h,
                               h, None) for j in range(p)]
        last_top = self._edge(temps[-1].top.Transformed(last_trsf),
                              TopoDS.Vertex_s(top_v[-1].Moved(locs[-1])), top_v[0])
        closure = self._lateral(temps[-1], ll.edges[-1], last_top,
                                TopoDS.Edge_s(sides[-1].Moved(locs[-1])), sides[0], rate * h,
                                h, last_trsf)
        for f in _copies(faces, locs, closure):
            self.faces.append(f.Reversed() if ll.hole else f)
        all_tops = [TopoDS.Edge_s(e) for e in _copies(tops, locs, last_top)]
        all_verts = [TopoDS.Vertex_s(v) for v in _copies(top_v, locs, None)[:-1]]
        all_verts.append(TopoDS.Vertex_s(top_v[-1].Moved(locs[-1])))
        return LevelLoop(loop, ll.hole, angle1, z1, all_tops, all_verts, p, locs)

    def _lateral(self, t: _Template, bottom_e: TopoDS_Edge, top_e: TopoDS_Edge,
                 s0: TopoDS_Edge, s1: TopoDS_Edge, twist: float, h: float,
                 trsf: gp_Trsf | None) -> TopoDS_Face:
        """One lateral face of a template (moved by ``trsf`` when built in place)."""
        b = self.builder
        face = TopoDS_Face()
        surface = (Geom_SurfaceOfLinearExtrusion(BRep_Tool.Curve_s(bottom_e, 0.0, 0.0), _DZ)
                   if t.surface is None else _moved(t.surface, trsf))
        b.MakeFace(face, surface, TOL)
        wire = TopoDS_Wire()
        b.MakeWire(wire)
        b.Add(wire, bottom_e.Oriented(TopAbs_FORWARD))
        b.Add(wire, s1.Oriented(TopAbs_FORWARD))
        b.Add(wire, top_e.Oriented(TopAbs_REVERSED))
        b.Add(wire, s0.Oriented(TopAbs_REVERSED))
        wire.Closed(True)
        b.Add(face, wire)
        if t.pc_bottom is None:  # cylinder: pcurves from the edges' own (periodic) ranges
            pcs = _cylinder_pcurves(bottom_e, top_e, twist, h)
        else:
            pcs = (t.pc_bottom, t.pc_top, t.pc_start, t.pc_end)
        for edge, pc in zip((bottom_e, top_e, s0, s1), pcs, strict=True):
            b.UpdateEdge(edge, pc, face, TOL)
        return face

    # --- caps --------------------------------------------------------------------------------
    def cap(self, outer: list[LevelLoop], holes: list[LevelLoop], up: bool) -> None:
        """A planar face at the loops' height: ``outer`` loops bound it, ``holes`` are cut out;
        normal +z if ``up`` else -z."""
        face = self.plane_face(outer, holes)
        self.faces.append(face if up else face.Reversed())

    def plane_face(self, outer: list[LevelLoop], holes: list[LevelLoop], pcurves: bool = True
                   ) -> TopoDS_Face:
        """The planar face (normal +z) bounded by the loops, with their pcurves (or without:
        OCC projects edges onto planes when it needs them)."""
        b = self.builder
        z = (outer or holes)[0].z
        plane = Geom_Plane(gp_Pnt(0, 0, z), _DZ)
        pln = gp_Pln(gp_Ax3(gp_Pnt(0, 0, z), _DZ))
        face = TopoDS_Face()
        b.MakeFace(face, plane, TOL)
        for ll, is_hole in [(x, False) for x in outer] + [(x, True) for x in holes]:
            wire = TopoDS_Wire()
            b.MakeWire(wire)
            edges = list(reversed(ll.edges)) if is_hole else ll.edges
            for e in edges:
                b.Add(wire, e.Oriented(TopAbs_REVERSED if is_hole else TopAbs_FORWARD))
                if pcurves and not ll.pitch:  # located edges: OCC projects them itself
                    b.UpdateEdge(e, GeomAPI.To2d_s(BRep_Tool.Curve_s(e, 0.0, 0.0), pln), face,
                                 TOL)
            wire.Closed(True)
            b.Add(face, wire)
        return face

    def solid(self) -> TopoDS_Solid:
        b = self.builder
        shell = TopoDS_Shell()
        b.MakeShell(shell)
        for f in self.faces:
            b.Add(shell, f)
        shell.Closed(True)
        solid = TopoDS_Solid()
        b.MakeSolid(solid)
        b.Add(solid, shell)
        return solid


@dataclass
class _Template:
    surface: Geom_Surface | None  # None: extrusion of each face's own bottom edge curve
    top: Geom_Curve
    side: Geom_Curve  # from the start point of the curve, v in [0, h]
    pc_bottom: Geom2d_Curve | None  # None: a cylinder, pcurves made per face
    pc_top: Geom2d_Curve | None
    pc_start: Geom2d_Curve | None
    pc_end: Geom2d_Curve | None


def _cylinder_pcurves(bottom: TopoDS_Edge, top: TopoDS_Edge, twist: float, h: float
                      ) -> tuple[Geom2d_Curve, ...]:
    """Pcurves (bottom, top, start side, end side) on a cylinder face (u = angle, v = height
    above the face's bottom) from the edges' parameter ranges, in one period."""
    fb, lb = BRep_Tool.Range_s(bottom)
    ft, lt = BRep_Tool.Range_s(top)
    shift = 2 * math.pi * round((ft - fb - twist) / (2 * math.pi))
    return (_line2d(0.0, 0.0, 1.0, 0.0), _line2d(-shift, h, 1.0, 0.0),
            _segment2d((fb, 0.0), (ft - shift, h), h), _segment2d((lb, 0.0), (lt - shift, h), h))


def _line2d(u: float, v: float, du: float, dv: float) -> Geom2d_Line:
    return Geom2d_Line(gp_Pnt2d(u, v), gp_Dir2d(du, dv))


def _segment2d(p0: tuple[float, float], p1: tuple[float, float], t1: float) -> Geom2d_Curve:
    poles = TColgp_Array1OfPnt2d(1, 2)
    poles.SetValue(1, gp_Pnt2d(*p0))
    poles.SetValue(2, gp_Pnt2d(*p1))
    return Geom2d_BSplineCurve(poles, real_array([0.0, t1]), int_array([2, 2]), 1)


def _template(curve: ProfileCurve, angle0: float, angle1: float, z0: float, h: float, rot
              ) -> _Template:
    """Geometry of one lateral face: ``curve`` turned by ``angle0`` at the bottom (z0) and by
    ``angle1`` at the top (z0 + h); ``rot`` the screw motion's rotation polynomial (from
    angle0), or None for a straight extrusion."""
    bottom, top = _rotated_curve(curve, angle0), _rotated_curve(curve, angle1)
    top_geom = geom_curve(top, z0 + h)
    if rot is None or _is_axis_circle(bottom):
        if _ccw_circle(bottom):
            cx, cy, r, a0, a1 = bottom.circle
            surf = Geom_CylindricalSurface(gp_Ax3(gp_Pnt(cx, cy, z0), _DZ, gp_Dir(1, 0, 0)), r)
            side = _side_curve(bottom.start if rot is None else curve.start, z0, h, rot)
            return _Template(surf, top_geom, side, None, None, None, None)
        if rot is None:  # extrusion of the bottom edge's own curve (surface made per face)
            base = geom_curve(bottom, z0)
            u0, u1 = base.FirstParameter(), base.LastParameter()
            p = bottom.start
            side = Geom_Line(gp_Pnt(float(p[0]), float(p[1]), z0), _DZ)
            return _Template(None, top_geom, side, _line2d(0.0, 0.0, 1.0, 0.0),
                             _line2d(0.0, h, 1.0, 0.0), _line2d(u0, 0.0, 0.0, 1.0),
                             _line2d(u1, 0.0, 0.0, 1.0))
    # screw sweep: tensor product of the (rational) curve and the rotation polynomial
    if bottom.circle is not None:
        raise GearError("a circle off the axis in a screw sweep must be given in its rational "
                        "form (ProfileLoop.for_sweep)", "circle", bottom.circle, "rational form")
    c = curve  # unturned: the rotation polynomial starts at angle0
    surf = _screw_surface(c, z0, rot)
    u0, u1 = float(c.knots[0]), float(c.knots[-1])
    return _Template(surf, top_geom, _side_curve(c.poles[0], z0, h, rot),
                     _line2d(0.0, 0.0, 1.0, 0.0), _line2d(0.0, h, 1.0, 0.0),
                     _line2d(u0, 0.0, 0.0, 1.0), _line2d(u1, 0.0, 0.0, 1.0))


def _screw(points: np.ndarray, z0: float, rot) -> np.ndarray:
    """(n, m, 3) poles: every 2D pole (n, 2) moved by the rotation coefficients (m,)."""
    x, y = points[:, 0:1], points[:, 1:2]
    c, s = rot.cos[None, :], rot.sin[None, :]
    out = np.empty((len(points), len(rot.cos), 3))
    out[..., 0] = c * x - s * y
    out[..., 1] = s * x + c * y
    out[..., 2] = z0 + rot.v[None, :]
    return out


def _side_curve(point: np.ndarray, z0: float, h: float, rot) -> Geom_Curve:
    """The path of ``point`` (the helix, or a vertical line), parameter v in [0, h]."""
    if rot is None:
        return Geom_Line(gp_Pnt(float(point[0]), float(point[1]), z0), _DZ)
    poles = _screw(np.asarray(point, dtype=float)[None, :], z0, rot)[0]
    return Geom_BSplineCurve(point_array(poles), real_array(rot.knots),
                             int_array(rot.multiplicities), rot.degree)


def _screw_surface(c: ProfileCurve, z0: float, rot) -> Geom_BSplineSurface:
    poles = _screw(np.asarray(c.poles, dtype=float), z0, rot)
    n, m = poles.shape[:2]
    arr = TColgp_Array2OfPnt(1, n, 1, m)
    for i in range(n):
        for j in range(m):
            arr.SetValue(i + 1, j + 1, gp_Pnt(*poles[i, j]))
    uk, um = real_array(c.knots), int_array(c.multiplicities)
    vk, vm = real_array(rot.knots), int_array(rot.multiplicities)
    if c.weights is not None:
        w = TColStd_Array2OfReal(1, n, 1, m)
        for i in range(n):
            for j in range(m):
                w.SetValue(i + 1, j + 1, float(c.weights[i]))
        return Geom_BSplineSurface(arr, w, uk, vk, um, vm, c.degree, rot.degree)
    return Geom_BSplineSurface(arr, uk, vk, um, vm, c.degree, rot.degree)
