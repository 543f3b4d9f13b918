"""The rack feature ``GearCAD::Rack``: a straight, helical or herringbone gear rack
(``gearcad.Rack``)."""

from __future__ import annotations

from typing import Any

from GearCAD import props
from GearCAD.gear_feature import PartProxy

#: the gear's herringbone settings, for racks too (the upper half mirrored, a groove in a gap)
RACK_HERRINGBONE = tuple(p for p in props.GEAR if p.name in ("Herringbone", "HerringboneGap"))
RACK_PROPS = props.RACK + RACK_HERRINGBONE + props.RACK_TOOL + props.RACK_MODIFICATIONS


class RackFeature(PartProxy):
    """Gear rack with the basic rack's profile, along +x, teeth towards +y, z in [0, b];
    straight, helical (the section slides along x) or herringbone."""

    TYPE = "GearCAD::Rack"
    PROPS = RACK_PROPS
    DATA = props.RACK_DATA

    def engine_part(self, kwargs: dict) -> Any:
        import gearcad

        if not kwargs.get("teeth") and kwargs.get("length"):
            kwargs = {**kwargs, "teeth": None}  # Teeth 0: as many as fit in Length
        return gearcad.Rack(**kwargs)

    def solid(self, part: Any) -> Any:
        from GearCAD import shapes

        return shapes.rack_solid(part)
