"""Inside the FreeCAD GUI (xvfb-run): the GearCAD workbench activates, its commands, menu and
toolbar exist, each command creates its feature, the pair's task panel shows its checks, and
a screenshot of the window is saved (GEARCAD_FC_SHOT).

Started as ``freecad gui.py``: everything runs in a QTimer callback that always writes the
result file and leaves with os._exit (an exception at top level would leave the GUI open).
"""

import json
import os
import sys
import traceback

import FreeCAD as App
import FreeCADGui as Gui
from PySide import QtCore, QtGui

COMMANDS = ["GearCAD_Gear", "GearCAD_InternalGear", "GearCAD_Rack", "GearCAD_GearPair",
            "GearCAD_CycloidalGear", "GearCAD_CycloidalPair"]
TYPES = {"GearCAD_Gear": "GearCAD::Gear", "GearCAD_InternalGear": "GearCAD::InternalGear",
         "GearCAD_Rack": "GearCAD::Rack", "GearCAD_GearPair": "GearCAD::GearPair",
         "GearCAD_CycloidalGear": "GearCAD::CycloidalGear",
         "GearCAD_CycloidalPair": "GearCAD::CycloidalPair"}


def settle(n: int = 30) -> None:
    for _ in range(n):
        QtGui.QApplication.processEvents()


def run() -> dict:
    out: dict = {}
    mw = Gui.getMainWindow()
    mw.resize(1400, 1000)
    out["workbenches"] = sorted(Gui.listWorkbenches())
    Gui.activateWorkbench("GearCADWorkbench")
    settle()
    wb = Gui.activeWorkbench()
    out["active"] = [wb.name(), wb.MenuText]
    out["icon"] = wb.Icon
    out["commands"] = {c: c in Gui.listCommands() for c in COMMANDS}
    bars = [t for t in mw.findChildren(QtGui.QToolBar) if t.windowTitle() == "GearCAD"]
    out["toolbar"] = [a.toolTip() for a in bars[0].actions()] if bars else None
    out["toolbar_visible"] = bool(bars and bars[0].isVisible())
    out["menu"] = [a.text() for a in mw.menuBar().actions()]
    import GearCAD

    out["gearcad_from"] = os.path.dirname(GearCAD.__file__)
    import gearcad

    out["engine_from"] = os.path.dirname(gearcad.__file__)

    doc = App.newDocument("GearCADShot")
    settle()
    created = {}
    for cmd in COMMANDS:
        before = set(o.Name for o in doc.Objects)
        Gui.runCommand(cmd, 0)
        settle()
        new = [doc.getObject(n) for n in sorted(set(o.Name for o in doc.Objects) - before)]
        types = {getattr(o.Proxy, "Type", "") for o in new}
        main = [o for o in new if getattr(o.Proxy, "Type", "") == TYPES[cmd]]
        entry = {"new": [o.Name for o in new], "types": sorted(types)}
        if main:
            o = main[0]
            entry.update(state=list(o.State), valid=bool(o.Shape.isValid()),
                         icon=o.ViewObject.Proxy.getIcon(),
                         icon_exists=os.path.isfile(o.ViewObject.Proxy.getIcon()))
        created[cmd] = entry
        if cmd == "GearCAD_GearPair":
            dialog = Gui.Control.activeDialog()
            entry["task_panel"] = bool(dialog)
            panel = next((w for w in mw.findChildren(QtGui.QLabel)
                          if w.objectName() == "Checks"), None)
            entry["checks_text"] = panel.text() if panel is not None else None
    out["created"] = created

    # lay the parts out side by side for the picture
    gear = doc.getObject("Gear")
    ring = doc.getObject("InternalGear")
    rack = doc.getObject("Rack")
    pair = doc.getObject("GearPair")
    gear.Placement.Base = App.Vector(-130, 70, 0)
    ring.Placement.Base = App.Vector(-20, -95, 0)
    rack.Placement.Base = App.Vector(-175, -45, 0)
    pair.Placement.Base = App.Vector(-20, 70, 0)
    doc.getObject("CycloidalGear").Placement.Base = App.Vector(110, -20, 0)
    doc.getObject("CycloidalPair").Placement.Base = App.Vector(85, -95, 0)
    doc.recompute()
    for o in doc.Objects:
        vo = o.ViewObject
        if getattr(o.Proxy, "Type", "") in ("GearCAD::GearPair", "GearCAD::CycloidalPair"):
            vo.LineColor = (0.8, 0.1, 0.1)
            vo.LineWidth = 3.0
    colours = {"Gear": (0.45, 0.62, 0.85), "InternalGear": (0.85, 0.62, 0.3),
               "Rack": (0.75, 0.75, 0.75), "GearPairGear1": (0.45, 0.62, 0.85),
               "GearPairGear2": (0.55, 0.75, 0.45), "CycloidalGear": (0.85, 0.7, 0.3),
               "CycloidalPairWheel": (0.85, 0.7, 0.3), "CycloidalPairPinion": (0.5, 0.6, 0.8)}
    for name, colour in colours.items():
        o = doc.getObject(name)
        if o is not None:
            o.ViewObject.ShapeColor = colour
    Gui.Selection.clearSelection()
    combo = [d for d in mw.findChildren(QtGui.QDockWidget) if d.objectName() == "Combo View"]
    if combo:  # room for the task panel
        mw.resizeDocks(combo, [400], QtCore.Qt.Horizontal)
    view = Gui.ActiveDocument.ActiveView
    view.viewIsometric()
    Gui.SendMsgToActiveView("ViewFit")
    settle(60)
    out["states"] = {o.Name: list(o.State) for o in doc.Objects}
    shot = os.environ["GEARCAD_FC_SHOT"]
    ok = QtGui.QGuiApplication.primaryScreen().grabWindow(mw.winId()).save(shot)
    view.saveImage(shot.replace(".png", "-view.png"), 1200, 900, "White")
    out["shot"] = bool(ok)
    # the cycloidal pair alone, from above (wheel and pinion in mesh)
    shown = {"CycloidalPair", "CycloidalPairWheel", "CycloidalPairPinion"}
    for o in doc.Objects:
        o.ViewObject.Visibility = o.Name in shown
    view.viewTop()
    Gui.SendMsgToActiveView("ViewFit")
    settle()
    view.saveImage(shot.replace(".png", "-cycloidal.png"), 1200, 900, "White")
    for o in doc.Objects:
        o.ViewObject.Visibility = True
    out["cycloidal_shot"] = os.path.isfile(shot.replace(".png", "-cycloidal.png"))
    if Gui.Control.activeDialog():
        Gui.Control.activeDialog()  # the pair panel: accept it (writes, recomputes)
        Gui.ActiveDocument.resetEdit()
    settle()
    out["dialog_closed"] = not Gui.Control.activeDialog()

    # save, close, reopen in the GUI: features and view providers come back
    path = os.path.join(os.path.dirname(shot), "gui-doc.FCStd")
    doc.saveAs(path)
    App.closeDocument(doc.Name)
    settle()
    doc = App.openDocument(path)
    settle()
    reopened = {}
    for o in doc.Objects:
        vp = getattr(o.ViewObject, "Proxy", None)
        reopened[o.Name] = {"type": getattr(o.Proxy, "Type", ""),
                            "view_provider": type(vp).__name__ if vp else None,
                            "icon": vp.getIcon() if vp else None}
    pair = doc.getObject("GearPair")
    pair.Teeth1 = 22
    doc.recompute()
    reopened["_states"] = {o.Name: list(o.State) for o in doc.Objects}
    reopened["_children"] = [c.Name for c in pair.ViewObject.Proxy.claimChildren()]
    out["reopened"] = reopened
    return out


def main() -> None:
    res = {"ok": False}
    try:
        res.update(run())
        res["ok"] = True
    except Exception:
        res["error"] = traceback.format_exc()
    with open(os.environ["GEARCAD_FC_RESULT"], "w") as fh:
        json.dump(res, fh)
    sys.stdout.flush()
    os._exit(0 if res["ok"] else 1)


QtCore.QTimer.singleShot(2000, main)
