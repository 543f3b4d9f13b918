"""Read-only properties of the profile and lead modifications a gear was built with (the
values used, defaults filled in): from the ``tip_relief`` / ``root_relief`` /
``lead_modification`` entries of ``gearcad.Gear(...).data`` (mm)."""

from __future__ import annotations

from typing import Any

#: (flat key, property, kind, tool tip), in the style of props.GEAR_DATA
MODIFICATION_DATA = (
    ("tip_relief_start_diameter", "TipReliefStartDiameter", "Length",
     "Diameter where the tip relief starts (the value used; 0 without tip relief)."),
    ("tip_relief_depth", "TipReliefDepth", "Length",
     "Tip relief depth C_a at the tip, normal to the flank (0 without tip relief)."),
    ("root_relief_start_diameter", "RootReliefStartDiameter", "Length",
     "Diameter where the root relief starts (the value used; 0 without root relief)."),
    ("root_relief_depth", "RootReliefDepth", "Length",
     "Root relief depth C_f at the root form circle, normal to the flank (0 without)."),
    ("lead_modified", "LeadModified", "Bool",
     "True if the teeth carry a lead modification (crowning, end relief, helix correction): "
     "lofted through modified sections."),
)


def flat_modification_data(data: dict[str, Any]) -> dict[str, Any]:
    """``data`` with the flat keys of MODIFICATION_DATA added (0 / False when absent)."""
    out = dict(data)
    for kind in ("tip_relief", "root_relief"):
        entry = data.get(kind) or {}
        out[f"{kind}_start_diameter"] = entry.get("start_diameter") or 0.0
        out[f"{kind}_depth"] = entry.get("depth") or 0.0
    lead = data.get("lead_modification") or {}
    out["lead_modified"] = any(lead.get(k) for k in ("crowning", "end_relief",
                                                     "helix_correction"))
    return out
