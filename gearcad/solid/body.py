"""The gear as a stack of zones: spur prism, helical screw sweep, herringbone (with its groove),
internal ring, plus the features that are sections along z (bore, keyway, D-flat, hex bore,
hubs, recessed web with lightening holes). mm and radians.

The expected volume is computed from exact areas (``outline.area()``, circles, the bore
shapes' lines and arcs) times the zone heights, independently of the B-rep.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from OCP.TopoDS import TopoDS_Solid

from gearcad.errors import GearError, require
from gearcad.rack_groove import GROOVE_DEPTH, GROOVE_WALL
from gearcad.solid.features import FeaturePlan, plan_features
from gearcad.solid.profile import circle_loop, outline_loop
from gearcad.solid.stack import LoopDef, Zone, build_stack, stack_volume

# the herringbone groove (the gap between the halves) lies GROOVE_DEPTH m_n past the root
# (inside the root circle of an external gear, outside an internal gear's, below a rack's
# root line), so the hob can run out; it leaves GROOVE_WALL m_n of rim or back


@dataclass(frozen=True)
class Body:
    """The solid, its expected volume (mm^3), face width (mm), the zones and twist rate."""

    solid: TopoDS_Solid
    expected_volume: float
    face_width: float
    zones: tuple[Zone, ...]
    twist_rate: float
    plan: FeaturePlan

    def section_angle(self, z: float) -> float:
        """Angle (radians) the teeth are turned by at height ``z`` (mm)."""
        for zone in self.zones:
            if zone.z0 - 1e-12 <= z <= zone.z1 + 1e-12 and "teeth" in zone.keys():
                return zone.angle0 + zone.rate * (z - zone.z0)
        raise GearError(f"no teeth at z={z:g} mm", "z", z, "within a toothed zone")


def face_width(spec) -> float:
    """b in mm (the spec's, or 10 m_n when unset)."""
    return float(spec.face_width if spec.face_width is not None else 10.0 * spec.normal_module)


def lead(spec) -> float | None:
    """Lead of the tooth helix, p_z = pi d / tan(beta) (mm per turn), None for spur gears."""
    if not spec.helix_angle:
        return None
    return math.pi * spec.pitch_diameter / math.tan(spec.beta)


def twist_rate(spec) -> float:
    """Rotation of the transverse section per mm of height (radians/mm): +2 pi / p_z for a
    right-hand helix (counter-clockwise going +z), negative for left hand, 0 for spur."""
    p_z = lead(spec)
    if p_z is None:
        return 0.0
    return (2 * math.pi / p_z) * (1.0 if spec.hand == "right" else -1.0)


def rim_diameter(gear) -> float | None:
    """Outside diameter of an internal gear's ring (mm), or None for external gears."""
    spec = gear.spec
    if not getattr(spec, "internal", False):
        return None
    value = getattr(spec, "rim_outer_diameter", None)
    value = value() if callable(value) else value
    if value is None:
        value = getattr(gear.features, "rim_diameter", None)
    if value is None:
        raise GearError("an internal gear needs a rim_diameter", "rim_diameter", None,
                        "a diameter > the root diameter")
    # the ring's root: the largest radius of one pitch's segments (65 points each; the
    # outline's sampling at 0.01 mm cost 1.3-2.3 ms per build)
    s = np.linspace(0.0, 1.0, 65)
    r_max = max(float(np.max(np.hypot(*seg.points(s).T))) for seg in gear.outline.pattern)
    if not value / 2 > r_max:
        raise GearError(f"rim_diameter={value:g} mm must exceed the internal gear's root "
                        f"diameter {2 * r_max:.6g} mm", "rim_diameter", value,
                        f"> {2 * r_max:.6g} mm")
    return float(value)


def tooth_zones(b: float, rate: float, herringbone: bool, gap: float
                ) -> list[tuple[float, float, float, float]]:
    """(z0, z1, rate, angle0) of the toothed zones; a herringbone turns back at b/2 so both
    halves meet the gap (or each other) at the same angle and the top face matches the
    bottom."""
    if not herringbone:
        return [(0.0, b, rate, 0.0)]
    if not rate:
        raise GearError("herringbone needs a helix angle > 0", "herringbone", True,
                        "helix_angle > 0")
    half = (b - gap) / 2
    return [(0.0, half, rate, 0.0), (b - half, b, -rate, rate * half)]


def is_rack(part) -> bool:
    """True for a :class:`gearcad.Rack` (its outline is a translated pattern)."""
    return hasattr(part.spec, "rack_length")


def rack_shear(spec) -> float:
    """x shift of a helical rack's section per mm of height: tan(beta), towards -x for a right
    hand (the limit of a right-hand gear seen from its mate; as the mesh backend), 0 for a
    straight rack."""
    return math.tan(spec.beta) * (-1.0 if spec.hand == "right" else 1.0)


def ring_groove_radius(gear, rim_radius: float) -> float:
    """Radius (mm) of an internal herringbone gear's groove: GROOVE_DEPTH m_n outside the
    reference root circle (an internal gear's root is its largest radius); GearError if it
    leaves less than GROOVE_WALL m_n of the rim."""
    spec = gear.spec
    m = spec.normal_module
    groove_r = spec.reference_root_diameter / 2 + GROOVE_DEPTH * m
    wall = GROOVE_WALL * m
    if rim_radius - groove_r < wall - 1e-9:
        gap = gear.features.herringbone_gap
        need = 2 * (groove_r + wall)
        raise GearError(f"herringbone_gap={gap:g} mm: the groove (diameter {2 * groove_r:.6g} "
                        f"mm, {GROOVE_DEPTH:g} m_n outside the root) leaves "
                        f"{rim_radius - groove_r:.4g} mm of rim, less than {GROOVE_WALL:g} m_n "
                        f"= {wall:g} mm; use rim_diameter >= {need:.6g} mm",
                        "herringbone_gap", gap, f"a groove leaving >= {wall:g} mm of rim "
                        f"(rim_diameter >= {need:.6g} mm)")
    return groove_r


def rack_body(rack) -> Body:
    """A rack: its closed section (teeth, back, ends) swept straight up, or along
    (shear, 0, 1) for a helical rack (every face stays a plane or an extrusion); a
    herringbone rack slides back in its upper half (mirror image in the mid plane), with a
    groove GROOVE_DEPTH m_n below the root line in its gap
    (:mod:`gearcad.solid.herringbone_rack`)."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakePrism
    from OCP.gp import gp_Vec
    from OCP.TopAbs import TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    from gearcad.solid.sweep import ShellBuilder

    spec, f = rack.spec, rack.features
    used = [k for k in ("bore", "hex_bore", "hub_diameter", "web_thickness", "set_screw")
            if getattr(f, k) is not None]
    if used or f.keyway or f.lightening_holes:  # tip edges: gearcad.solid.tip_cutters
        raise GearError("racks take no part features (bore, hub, web)",
                        (used or ["features"])[0], True, "none on a rack")
    b = face_width(spec)
    signed = rack.outline.area()
    loop = outline_loop(rack.outline, exact_area=signed).counter_clockwise()
    shear = rack_shear(spec)
    if f.herringbone:
        from gearcad.rack_groove import rack_groove
        from gearcad.solid.herringbone_rack import herringbone_rack_solid

        if not shear:
            raise GearError("herringbone needs a helix angle > 0", "herringbone", True,
                            "helix_angle > 0")
        gap = float(f.herringbone_gap or 0.0)
        require(math.isfinite(gap) and 0.0 <= gap < b, "herringbone_gap", gap,
                f"must be >= 0 and < face_width {b:g} mm")
        half = (b - gap) / 2
        zones = [Zone(0.0, half, (("teeth", ()),))]
        volume = abs(signed) * (b - gap)
        groove = None
        if gap:
            groove = rack_groove(rack.outline, spec.normal_module, gap)
            zones.append(Zone(half, b - half, (("groove", ()),)))
            volume += groove.area * gap
        zones.append(Zone(b - half, b, (("teeth", ()),)))
        solid = herringbone_rack_solid(loop, b, shear, gap, groove)
        return Body(solid, volume, b, tuple(zones), 0.0, FeaturePlan(b))
    shell = ShellBuilder()
    face = shell.plane_face([shell.loop_level(loop, False, 0.0)], [])
    prism = BRepPrimAPI_MakePrism(face, gp_Vec(shear * b, 0.0, b), False)
    if not prism.IsDone():
        raise GearError("the rack prism failed", "rack", None, "a solid")
    solid = TopoDS.Solid_s(TopExp_Explorer(prism.Shape(), TopAbs_SOLID).Current())
    zone = Zone(0.0, b, (("teeth", ()),))
    return Body(solid, abs(signed) * b, b, (zone,), 0.0, FeaturePlan(b))


def gear_body(gear) -> Body:
    """Build the body of ``gear`` (a :class:`gearcad.Gear` or :class:`gearcad.Rack`) with its
    section features."""
    if is_rack(gear):
        return rack_body(gear)
    spec, features = gear.spec, gear.features
    b = face_width(spec)
    rate = twist_rate(spec)
    signed_area = gear.outline.area()
    teeth = outline_loop(gear.outline, exact_area=signed_area).counter_clockwise()
    exact_teeth_area = abs(signed_area)
    rim = rim_diameter(gear)
    gap = float(features.herringbone_gap or 0.0) if features.herringbone else 0.0
    spans = tooth_zones(b, rate, features.herringbone, gap)
    sweep_form = (lambda lp: lp.for_sweep()) if rate else (lambda lp: lp)
    loops: dict[str, LoopDef] = {"teeth": LoopDef(sweep_form(teeth), twists=True)}
    areas: dict[str, float] = {"teeth": exact_teeth_area}
    zones: list[Zone] = []
    if rim is not None:
        plan = plan_features(gear, b, internal=True)
        loops["rim"] = LoopDef(circle_loop(rim / 2))
        areas["rim"] = math.pi * (rim / 2) ** 2
        for z0, z1, r, a0 in spans:
            zones.append(Zone(z0, z1, (("rim", ("teeth",)),), r, a0))
        if gap:  # the groove: cut outwards into the rim, past the root (the largest radius)
            groove_r = ring_groove_radius(gear, rim / 2)
            loops["groove"] = LoopDef(circle_loop(groove_r))
            areas["groove"] = math.pi * groove_r**2
            zones.insert(1, Zone(spans[0][1], spans[1][0], (("rim", ("groove",)),)))
    else:
        # the reference root radius d_f / 2 (the hob's tip line), as the other backends use
        r_min = spec.reference_root_diameter / 2
        plan = plan_features(gear, b, internal=False, root_radius=r_min)
        loops.update({k: LoopDef(v) for k, v in plan.loops.items()})
        areas.update(plan.areas)
        toothed = []
        for z0, z1, r, a0 in spans:
            toothed.append(Zone(z0, z1, (), r, a0))
        if gap:
            groove_r = r_min - GROOVE_DEPTH * spec.normal_module
            if plan.hub_radius is not None and groove_r <= plan.hub_radius + 1e-3:
                raise GearError("the herringbone groove reaches the web/hub", "herringbone_gap",
                                gap, "a groove outside the hub")
            loops["groove"] = LoopDef(circle_loop(groove_r))
            areas["groove"] = math.pi * groove_r**2
        zones = plan.zones(toothed, gap_zone=(spans[0][1], spans[-1][0]) if gap else None)
    solid = build_stack(loops, zones)
    return Body(solid, stack_volume(zones, areas), b, tuple(zones), rate, plan)
