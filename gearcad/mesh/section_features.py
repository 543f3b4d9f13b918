"""Hubs, bore (round, keyway, D-flat, hex), recessed web with lightening holes and set screws
on a toothed gear mesh (manifold3d), with the volume each adds or removes (mm, mm^3).

One implementation for the unmodified meshes (:mod:`gearcad.mesh.build`) and the lofted
lead-modified ones (:mod:`gearcad.mesh.lofted`); the layout rules are those of
:mod:`gearcad.mesh.parts` (and of the B-rep's :mod:`gearcad.solid.features`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import manifold3d as m3d

from gearcad.errors import GearError, require
from gearcad.mesh import parts
from gearcad.mesh.extrude import prism


@dataclass
class SectionFeatures:
    """The body with its hubs fused, the cutters still to subtract, the volume change
    (mm^3, hubs added and holes removed), the through holes they make and their names."""

    body: m3d.Manifold
    cutters: list[m3d.Manifold] = field(default_factory=list)
    volume: float = 0.0
    genus: int = 0
    built: list[str] = field(default_factory=list)


def section_features(gear, body: m3d.Manifold, tol: float) -> SectionFeatures:
    """Fuse the hubs to the toothed ``body`` (z = 0 .. b) and collect the cutters of the bore,
    web pockets, lightening holes and set screws of ``gear.features``; ``tol`` the chord
    tolerance (mm)."""
    spec, feats = gear.spec, gear.features
    b = float(spec.face_width)
    out = SectionFeatures(body)
    hole = parts.hole_region(feats, tol)
    z_lo, z_hi = 0.0, b
    if feats.hub_diameter and feats.hub_length > 0:
        hub_r = feats.hub_diameter / 2.0
        hubs = []
        if feats.hub_side in ("top", "both"):
            hubs.append(prism([parts.circle(hub_r, tol)], b, b + feats.hub_length))
            z_hi = b + feats.hub_length
        if feats.hub_side in ("bottom", "both"):
            hubs.append(prism([parts.circle(hub_r, tol)], -feats.hub_length, 0.0))
            z_lo = -feats.hub_length
        out.body = m3d.Manifold.batch_boolean([body, *hubs], m3d.OpType.Add)
        out.volume += math.pi * hub_r**2 * feats.hub_length * len(hubs)
        out.built.append(f"hub {feats.hub_side}")
    if hole is not None:
        out.cutters.append(hole.section.extrude(z_hi - z_lo + 2.0)
                           .translate((0, 0, z_lo - 1.0)))
        out.volume -= hole.area * (z_hi - z_lo)
        out.genus += 1
        out.built.append(f"bore {hole.kind}")
    if feats.web_thickness is not None:
        _web(out, feats, hole, spec, b, tol)
    if feats.set_screw:
        _set_screws(out, feats, hole, b, tol)
    return out


def _web(out: SectionFeatures, feats, hole, spec, b: float, tol: float) -> None:
    boss, rim = parts.web_geometry(feats, hole, spec.reference_root_diameter,
                                   spec.normal_module)
    ring = [parts.circle(rim, tol), parts.circle(boss, tol)[::-1]]
    depth = (b - feats.web_thickness) / 2.0
    out.cutters.append(prism(ring, -1.0, depth))
    out.cutters.append(prism(ring, b - depth, b + 1.0))
    out.volume -= math.pi * (rim**2 - boss**2) * 2.0 * depth
    out.built.append(f"web {feats.web_thickness:g}")
    if feats.lightening_holes:
        n = int(feats.lightening_holes)
        rc, rl = parts.lightening_layout(n, boss, rim)
        for k in range(n):
            a = (k + 0.5) * 2.0 * math.pi / n
            c = (rc * math.cos(a), rc * math.sin(a))
            out.cutters.append(prism([parts.circle(rl, tol, c)], -1.0, b + 1.0))
        out.volume -= n * math.pi * rl**2 * feats.web_thickness
        out.genus += n
        out.built.append(f"lightening holes {n}")


def _set_screws(out: SectionFeatures, feats, hole, b: float, tol: float) -> None:
    if not (feats.hub_diameter and feats.hub_length > 0):
        raise GearError("set_screw needs a hub (hub_diameter and hub_length)", "set_screw",
                        feats.set_screw, "a hub")
    if hole is None:
        raise GearError("set_screw needs a bore", "set_screw", feats.set_screw, "a bore")
    rs = feats.set_screw / 2.0
    require(feats.set_screw < feats.hub_length, "set_screw", feats.set_screw,
            f"must be < hub_length {feats.hub_length:g} mm")
    hub_r = feats.hub_diameter / 2.0
    sides = ("top", "bottom") if feats.hub_side == "both" else (feats.hub_side,)
    for side in sides:  # one radial hole along +x at mid-length of each hub
        zc = b + feats.hub_length / 2.0 if side == "top" else -feats.hub_length / 2.0
        out.cutters.append(m3d.CrossSection([parts.circle(rs, tol)]).extrude(hub_r + 1.0)
                           .rotate((0.0, 90.0, 0.0)).translate((0.0, 0.0, zc)))
        out.volume -= parts.set_screw_volume(hole, hub_r, rs)
        out.genus += 1
    out.built.append(f"set screw {feats.set_screw:g} x{len(sides)}")
