"""A solid as a stack of zones along z, each a set of planar regions swept straight or by a
screw motion (mm, radians).

A *zone* spans z0..z1 and lists its regions as (outer loop key, hole loop keys). Loops are
named; a loop present in two consecutive zones continues through the level between them
(its side faces share the level's edges). At every level the loops that start or end there
bound the planar cap faces: they are nested by containment, each loop at an even depth is the
outer boundary of a face whose holes are the loops directly inside it, and the face points up
if the material is below it (its outer loop bounds material of the lower zone), else down.
Twisting loops (the teeth) turn by ``zone.rate`` radians per mm from ``zone.angle0``; the others
(rims, bores, hubs, holes) are extruded straight.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from OCP.BRepPrimAPI import BRepPrimAPI_MakePrism
from OCP.gp import gp_Vec
from OCP.TopAbs import TopAbs_SOLID
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS, TopoDS_Solid

from gearcad.errors import GearError
from gearcad.solid.located import can_locate, located_prism
from gearcad.solid.profile import ProfileLoop, polygon
from gearcad.solid.sweep import LevelLoop, ShellBuilder


@dataclass(frozen=True)
class LoopDef:
    """A named loop: counter-clockwise, in the form it is swept in; ``twists`` with the teeth."""

    loop: ProfileLoop
    twists: bool = False


@dataclass(frozen=True)
class Zone:
    """z0..z1 (mm) with regions ((outer key, (hole keys...)), ...); twisting loops turn from
    ``angle0`` (radians, at z0) by ``rate`` (radians per mm)."""

    z0: float
    z1: float
    regions: tuple[tuple[str, tuple[str, ...]], ...]
    rate: float = 0.0
    angle0: float = 0.0

    def keys(self) -> dict[str, bool]:
        """Loop key -> True if it is a hole in this zone."""
        out: dict[str, bool] = {}
        for outer, holes in self.regions:
            out[outer] = False
            for h in holes:
                out[h] = True
        return out


def stack_volume(zones: list[Zone], areas: dict[str, float]) -> float:
    """Volume (mm^3) of the stack from the loops' areas (mm^2, positive)."""
    total = 0.0
    for zone in zones:
        area = sum(areas[o] - sum(areas[h] for h in holes) for o, holes in zone.regions)
        total += area * (zone.z1 - zone.z0)
    return total


def _inside(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even-odd ray test of points (N, 2) against a closed polygon (M, 2)."""
    x, y = points[:, 0:1], points[:, 1:2]
    x0, y0 = poly[:, 0][None, :], poly[:, 1][None, :]
    x1, y1 = np.roll(poly[:, 0], -1)[None, :], np.roll(poly[:, 1], -1)[None, :]
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return (np.sum(crosses & (x < xs), axis=1) % 2) == 1


class StackBuilder:
    """Builds the solid of a list of contiguous zones over named loops."""

    def __init__(self, loops: dict[str, LoopDef], zones: list[Zone]) -> None:
        for a, b in zip(zones, zones[1:], strict=False):
            if abs(a.z1 - b.z0) > 1e-12:
                raise GearError(f"zones must be contiguous ({a.z1:g} != {b.z0:g} mm)", "zones",
                                (a.z1, b.z0), "z1 of a zone = z0 of the next")
        self.loops = loops
        self.zones = zones
        self.shell = ShellBuilder(located=True)

    def build(self) -> TopoDS_Solid:
        if len(self.zones) == 1 and len(self.zones[0].regions) == 1 and (
                self.zones[0].rate == 0.0
                or not any(self.loops[k].twists for k in self.zones[0].keys())):
            return self._prism(self.zones[0])
        current: dict[str, LevelLoop] = {}
        below: Zone | None = None
        for zone in self.zones:
            roles = zone.keys()
            prev_roles = below.keys() if below is not None else {}
            starting = {}
            for key, hole in roles.items():
                if key in prev_roles:
                    if prev_roles[key] != hole:
                        raise GearError(f"loop {key} changes from hole to boundary", "zones",
                                        key, "the same role in both zones")
                    continue
                d = self.loops[key]
                starting[key] = self.shell.loop_level(d.loop, hole, zone.z0,
                                                      zone.angle0 if d.twists else 0.0)
            ending = {k: current.pop(k) for k in list(current) if k not in roles}
            self._caps(ending, starting, below, zone)
            current.update(starting)
            for key in roles:
                rate = zone.rate if self.loops[key].twists else 0.0
                current[key] = self.shell.sweep_loop(current[key], zone.z1, rate)
            below = zone
        self._caps(current, {}, below, None)
        return self.shell.solid()

    def _prism(self, zone: Zone) -> TopoDS_Solid:
        """One straight zone with one region: its planar face swept by OCC's prism (the same
        faces as the general path: planes, cylinders, extrusions, built in C++)."""
        (outer, holes), = zone.regions
        keys = [outer, *holes]
        if all(can_locate(self.loops[k].loop) for k in keys):
            def turned(k):
                return (self.loops[k].loop, zone.angle0 if self.loops[k].twists else 0.0)
            return located_prism(turned(outer), [turned(h) for h in holes], zone.z0, zone.z1)
        levels = []
        for key, hole in [(outer, False)] + [(h, True) for h in holes]:
            levels.append(self.shell.loop_level(self.loops[key].loop, hole, zone.z0,
                                                zone.angle0 if self.loops[key].twists else 0.0))
        face = self.shell.plane_face(levels[:1], levels[1:], pcurves=False)
        prism = BRepPrimAPI_MakePrism(face, gp_Vec(0.0, 0.0, zone.z1 - zone.z0), False)
        if not prism.IsDone():
            raise GearError("the prism of the section failed", "prism", zone.z0, "a solid")
        shape = prism.Shape()
        ex = TopExp_Explorer(shape, TopAbs_SOLID)
        return TopoDS.Solid_s(ex.Current())

    def _caps(self, ending: dict[str, LevelLoop], starting: dict[str, LevelLoop],
              below: Zone | None, above: Zone | None) -> None:
        """Planar faces bounded by the loops that end (from ``below``) or start (in
        ``above``) at one level."""
        changing = {**ending, **starting}
        if not changing:
            return
        keys = list(changing)
        depth: dict[str, int] = {k: 0 for k in keys}
        parent: dict[str, str | None] = {k: None for k in keys}
        polys = {k: polygon(changing[k].loop, changing[k].angle) for k in keys} if len(keys) > 1 \
            else {}
        for k in keys if len(keys) > 1 else ():
            containers = [o for o in keys if o != k and _inside(polys[k][:1], polys[o])[0]]
            depth[k] = len(containers)
            parent[k] = max(containers, key=lambda o: len(
                [c for c in keys if c != o and _inside(polys[o][:1], polys[c])[0]]),
                default=None)
        below_roles = below.keys() if below is not None else {}
        above_roles = above.keys() if above is not None else {}
        for k in keys:
            if depth[k] % 2:
                continue
            holes = [changing[h] for h in keys if parent[h] == k and depth[h] == depth[k] + 1]
            if k in ending:
                up = not below_roles[k]  # outer of material below -> face up
            else:
                up = bool(above_roles[k])  # a hole of the zone above -> material below
            self.shell.cap([changing[k]], holes, up=up)


def build_stack(loops: dict[str, LoopDef], zones: list[Zone]) -> TopoDS_Solid:
    """The solid of ``zones`` (see the module notes)."""
    return StackBuilder(loops, zones).build()
