"""Inside freecadcmd: profile and lead modifications on the gear features, and the cycloidal
gear and pair features -- created, changed, a bad value, saved and reopened, recompute times.

Job: {"cases": [{"name", "maker", "kwargs"}], "path": where to save the .FCStd,
"changes": [[property, value], ...] applied one after the other to a helical gear,
"bad": [[property, value], ...], "cycloidal_pair": {make_cycloidal_pair keywords},
"reopen": [case names recomputed after reopening]}.
"""

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import common  # noqa: E402


def facts(obj) -> dict:
    out = common.shape_facts(obj.Shape)
    out["state"] = list(obj.State)
    return out


def recompute_time(obj, repeat: int = 3) -> tuple[float, float]:
    """Best of ``repeat`` full rebuilds (the feature's cache dropped): (wall clock, CPU time
    of this process) in seconds; the CPU time is what a loaded test machine does not
    inflate."""
    wall = cpu = float("inf")
    for _ in range(repeat):
        obj.Proxy._last = None
        obj.touch()
        t, c = time.perf_counter(), time.process_time()
        obj.Document.recompute()
        wall = min(wall, time.perf_counter() - t)
        cpu = min(cpu, time.process_time() - c)
    return wall, cpu


def main(job: dict) -> dict:
    import FreeCAD as App
    import GearCAD
    from GearCAD import props
    from GearCAD.cycloidal_feature import CYCLOIDAL_PROPS
    from GearCAD.gear_feature import EXTERNAL_PROPS, INTERNAL_PROPS, TOOL_KEYWORDS

    mods = {p.name for p in props.PROFILE_MODIFICATIONS + props.LEAD_MODIFICATIONS}
    start = time.perf_counter()
    out: dict = {"start": start, "cases": {}, "keys": {
        "modifications": [p.key for p in EXTERNAL_PROPS if p.name in mods],
        "internal_modifications": [p.key for p in INTERNAL_PROPS if p.name in mods],
        "cycloidal": [p.key for p in CYCLOIDAL_PROPS if p.key],
        "external": [p.key for p in EXTERNAL_PROPS if p.key] + sorted(TOOL_KEYWORDS)}}
    doc = App.newDocument("Mods")
    for case in job["cases"]:
        obj = getattr(GearCAD, case["maker"])(doc=doc, name=case["name"], **case["kwargs"])
        entry = facts(obj)
        entry["time"], entry["cpu_time"] = recompute_time(obj, case.get("repeat", 1))
        entry["properties"] = {p: common._plain(getattr(obj, p))
                               for p in case.get("read", []) if p in obj.PropertiesList}
        out["cases"][case["name"]] = entry
    out["clock"] = {"cases": time.perf_counter()}

    # a helical gear changed property by property: each step recomputes through the engine
    gear = GearCAD.make_gear(teeth=20, module=2, helix_angle=15, doc=doc, name="Changed")
    steps = []
    for name, value in job["changes"]:
        setattr(gear, name, value)
        doc.recompute()
        sent = gear.Proxy.engine_kwargs(gear)  # what the feature hands gearcad.Gear
        steps.append({"property": name, "value": value, **facts(gear),
                      "kwargs": {k: v for k, v in sent.items()
                                 if "relief" in k or "crown" in k or "helix" in k}})
    out["changes"] = steps
    out["clock"]["changes"] = time.perf_counter()
    out["top_section"] = top_section(gear)
    out["clock"]["top_section"] = time.perf_counter()

    # bad values: in error, the last shape kept, and back to normal after undoing the value
    good = float(gear.Shape.Volume)
    bad = {}
    for name, value in job["bad"]:
        old = getattr(gear, name)
        setattr(gear, name, value)
        doc.recompute()
        bad[name] = {**facts(gear)}
        setattr(gear, name, old)
        doc.recompute()
        bad[name]["recovered"] = list(gear.State)
    out["bad"] = bad
    out["good"] = good

    pair = GearCAD.make_cycloidal_pair(doc=doc, **job["cycloidal_pair"])
    out["clock"]["bad"] = time.perf_counter()
    out["pair"] = pair_facts(pair)
    out["clock"]["pair"] = time.perf_counter()
    pair.PinionTeeth = 10
    pair.Rotation1 = 3.0  # degrees: the wheel turns, the pinion follows in mesh
    doc.recompute()
    out["pair_changed"] = pair_facts(pair)

    # save, close, reopen: the new properties and the features come back, still parametric
    keep = ["Changed", *job["reopen"], pair.Name, pair.Gear1, pair.Gear2]
    before = {n: {"volume": float(doc.getObject(n).Shape.Volume),
                  "properties": saved_properties(doc.getObject(n))} for n in keep}
    doc.saveAs(job["path"])
    App.closeDocument(doc.Name)
    doc = App.openDocument(job["path"])
    after = {}
    for n in keep:
        obj = doc.getObject(n)
        obj.touch()
    doc.recompute()
    for n in keep:
        obj = doc.getObject(n)
        after[n] = {"volume": float(obj.Shape.Volume), "state": list(obj.State),
                    "type": getattr(obj.Proxy, "Type", ""),
                    "properties": saved_properties(obj)}
    out["before_save"], out["reopened"] = before, after
    out["clock"]["reopened"] = time.perf_counter()
    return out


def top_section(obj) -> dict:
    """Distance (mm) of the top cap's edges from the exact modified outline at the top face
    (``outline_at(+b/2)`` turned by the helix, ISO 21771 lead), and from the bottom face's
    outline turned the same way (the modification's change along the face width)."""
    import gearcad

    g = gearcad.Gear(**obj.Proxy.engine_kwargs(obj))
    b = g.spec.face_width
    edges = common.section_at(obj.Shape, b)
    turn = common.twist(g.spec, b)
    return {"top": common.section_deviation(edges, g.outline_at(b / 2), b, turn),
            "bottom_outline": common.section_deviation(edges, g.outline_at(-b / 2), b, turn)}


SAVED = ("TipRelief", "TipReliefStart", "TipReliefShape", "TipReliefFlank", "RootRelief",
         "RootReliefStart", "RootReliefShape", "RootReliefFlank", "Crowning", "CrowningShape",
         "EndRelief", "EndReliefLength", "HelixCorrection", "Teeth", "MateTeeth", "Role",
         "TipForm", "WheelTeeth", "PinionTeeth", "CenterDistance")


def saved_properties(obj) -> dict:
    return {p: common._plain(getattr(obj, p)) for p in SAVED if p in obj.PropertiesList}


def pair_facts(pair) -> dict:
    doc = pair.Document
    wheel, pinion = doc.getObject(pair.Gear1), doc.getObject(pair.Gear2)
    return {"state": list(pair.State), "center_distance": float(pair.CenterDistance.Value),
            "ratio": float(pair.Ratio),
            "wheel": {**facts(wheel), "placement": placement(wheel),
                      "teeth": wheel.Teeth, "role": wheel.Role,
                      "pitch_diameter": float(wheel.PitchDiameter.Value)},
            "pinion": {**facts(pinion), "placement": placement(pinion),
                       "teeth": pinion.Teeth, "role": pinion.Role,
                       "pitch_diameter": float(pinion.PitchDiameter.Value),
                       "read_only": [p for p in pinion.PairControlled
                                     if "ReadOnly" in pinion.getEditorMode(p)],
                       "controlled": list(pinion.PairControlled)},
            "overlap": float(wheel.Shape.common(pinion.Shape).Volume),
            "gap": float(wheel.Shape.distToShape(pinion.Shape)[0])}


def placement(obj) -> list:
    p = obj.Placement
    return [p.Base.x, p.Base.y, p.Base.z, p.Rotation.Angle * (1 if p.Rotation.Axis.z >= 0
                                                              else -1)]


common.run(main)
