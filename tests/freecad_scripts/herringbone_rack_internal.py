"""Inside freecadcmd: herringbone racks (GearCAD::Rack features, with and without a gap) and
internal herringbone gears with a gap (GearCAD::InternalGear features), their shape facts and
sections against the exact outline moved as the teeth go.

Job: {"racks": [{"name", "kwargs"}], "rings": [{"name", "kwargs"}]}. Section heights: the
middles of both halves and the top face; the expected moves are computed here from the
spec (slide z tan(beta), towards -x for a right hand; turn 2 pi z / p_z), not by the shapes.
"""

import math
import os
import sys
import time
import traceback

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import common  # noqa: E402


def _halves(part):
    b = part.spec.face_width
    half = (b - part.features.herringbone_gap) / 2
    return [0.5 * half, b - 0.5 * half, b], [0.5 * half, 0.5 * half, 0.0]


def _rack_case(doc, case):
    import GearCAD
    from GearCAD import shapes
    from GearCAD.gear_feature import engine_kwargs

    import gearcad

    if case.get("direct"):  # the shape function alone (its errors name the parameter)
        return common.shape_facts(shapes.rack_solid(gearcad.Rack(**case["kwargs"])))
    obj = GearCAD.make_rack(doc=doc, **case["kwargs"])
    part = obj.Proxy.engine_part(engine_kwargs(obj, obj.Proxy.PROPS))
    facts = common.shape_facts(obj.Shape)
    facts["state"] = list(obj.State)
    facts["herringbone_props"] = [bool(obj.Herringbone), float(obj.HerringboneGap)]
    heights, along = _halves(part)
    sign = -1 if part.spec.hand == "right" else 1
    moves = [sign * z * math.tan(part.spec.beta) for z in along]
    secs = [common.section_at(obj.Shape, z) for z in heights]
    facts["section_deviation"] = [
        common.section_deviation(e, part.outline, z, 0.0, shift=mv)
        for e, z, mv in zip(secs, heights, moves, strict=True)]
    facts["wrong_deviation"] = common.section_deviation(secs[1], part.outline, heights[1],
                                                        0.0, shift=-moves[1])
    return facts


def _ring_case(doc, case):
    import GearCAD
    from GearCAD import shapes

    import gearcad

    g = gearcad.Gear(internal=True, **case["kwargs"])
    if case.get("direct"):  # the shape function alone (its errors name the parameter)
        solid = shapes.internal_gear_solid(g)
        state = ["Up-to-date"]
    else:  # the GearCAD::InternalGear feature with its HerringboneGap property
        obj = GearCAD.make_internal_gear(doc=doc, **case["kwargs"])
        solid, state = obj.Shape, list(obj.State)
    facts = common.shape_facts(solid)
    facts["state"] = state
    heights, along = _halves(g)
    secs = [common.section_at(solid, z) for z in heights]
    facts["section_deviation"] = [
        common.section_deviation(e, g.outline, z, common.twist(g.spec, a))
        for e, z, a in zip(secs, heights, along, strict=True)]
    facts["wrong_deviation"] = common.section_deviation(
        secs[1], g.outline, heights[1], -common.twist(g.spec, along[1]))
    mid = common.section_at(solid, g.spec.face_width / 2)
    facts["groove_radii"] = sorted({round(math.hypot(v.x, v.y), 6) for e in mid
                                    for v in e.discretize(5)})
    return facts


def main(job: dict) -> dict:
    import FreeCAD as App

    doc = App.newDocument("Herringbone")
    results = {}
    for kind, cases in (("rack", job.get("racks", [])), ("ring", job.get("rings", []))):
        for case in cases:
            t0 = time.perf_counter()
            try:
                facts = _rack_case(doc, case) if kind == "rack" else _ring_case(doc, case)
            except Exception:
                results[case["name"]] = {"error": traceback.format_exc()}
                continue
            facts["seconds"] = time.perf_counter() - t0
            results[case["name"]] = facts
    return {"cases": results}


common.run(main)
