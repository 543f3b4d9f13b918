"""View providers: icons, and the task panel of the gear pair (GUI only)."""

from __future__ import annotations

from typing import Any

from GearCAD import icon_path


class ViewProviderBase:
    """Icon and saving for GearCAD view providers (FreeCAD 0.20 and 1.0 both call these)."""

    ICON = "GearCAD"

    def __init__(self, vobj: Any) -> None:
        vobj.Proxy = self

    def attach(self, vobj: Any) -> None:
        self.Object = vobj.Object

    def getIcon(self) -> str:
        return icon_path(self.ICON)

    def dumps(self) -> None:
        return None

    def loads(self, state: Any) -> None:
        return None

    def __getstate__(self) -> None:
        return None

    def __setstate__(self, state: Any) -> None:
        return None


class ViewProviderGear(ViewProviderBase):
    ICON = "Gear"


class ViewProviderInternalGear(ViewProviderBase):
    ICON = "InternalGear"


class ViewProviderRack(ViewProviderBase):
    ICON = "Rack"


class ViewProviderGearPair(ViewProviderBase):
    """The pair shows its two gears as children and edits in a task panel."""

    ICON = "GearPair"

    def claimChildren(self) -> list:
        obj = getattr(self, "Object", None)
        if obj is None or "Gear1" not in obj.PropertiesList:
            return []
        found = (obj.Document.getObject(obj.Gear1), obj.Document.getObject(obj.Gear2))
        return [g for g in found if g is not None]

    def onDelete(self, vobj, subelements) -> bool:
        from GearCAD.pair_feature import release

        for member in self.claimChildren():
            release(member)
        return True

    def setEdit(self, vobj: Any, mode: int = 0) -> bool:
        if mode != 0:
            return False
        import FreeCADGui as Gui

        from GearCAD.pair_panel import PairTaskPanel

        Gui.Control.showDialog(PairTaskPanel(vobj.Object))
        return True

    def unsetEdit(self, vobj: Any, mode: int = 0) -> bool:
        import FreeCADGui as Gui

        Gui.Control.closeDialog()
        return True

    def doubleClicked(self, vobj: Any) -> bool:
        import FreeCADGui as Gui

        Gui.ActiveDocument.setEdit(vobj.Object.Name, 0)
        return True


class ViewProviderCycloidalGear(ViewProviderBase):
    ICON = "CycloidalGear"


class ViewProviderCycloidalPair(ViewProviderGearPair):
    """The cycloidal pair shows its wheel and pinion as children; edited in the property
    view (no task panel: its few values are all properties)."""

    ICON = "CycloidalPair"

    def setEdit(self, vobj: Any, mode: int = 0) -> bool:
        return False

    def unsetEdit(self, vobj: Any, mode: int = 0) -> bool:
        return False

    def doubleClicked(self, vobj: Any) -> bool:
        return False
