"""Features cut by booleans after the body is built: set-screw holes and the tip edge
chamfer or round (mm).

Their removed volumes come from :mod:`gearcad.solid.features` (quadrature of the exact shapes),
so the checked volume stays independent of the boolean result.
"""

from __future__ import annotations

from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
from OCP.TopoDS import TopoDS_Shape

from gearcad.errors import GearError
from gearcad.solid.features import set_screw_volume
from gearcad.solid.tip_cutters import cut_tip_edges


def _cut(shape: TopoDS_Shape, tool: TopoDS_Shape, what: str) -> TopoDS_Shape:
    op = BRepAlgoAPI_Cut(shape, tool)
    if not op.IsDone():
        raise GearError(f"cutting the {what} failed", what, None, "a successful boolean")
    return op.Shape()


def apply_cuts(shape: TopoDS_Shape, body, gear) -> tuple[TopoDS_Shape, float]:
    """Cut the set screws and the tip edge chamfer or round (:mod:`gearcad.solid.tip_cutters`);
    returns (shape, removed volume in mm^3)."""
    plan = body.plan
    # chamfer or round on the tip edges at both ends (gears, internal gears, racks), first:
    # on the plain body one tooth is cut and laid down on the others
    shape, removed = cut_tip_edges(shape, gear, body.face_width, body=body)
    if plan.set_screw is not None:
        r = plan.set_screw / 2
        for side in plan.hub_sides:
            z_mid = (body.face_width + plan.hub_length / 2 if side == "top"
                     else -plan.hub_length / 2)
            tool = BRepPrimAPI_MakeCylinder(
                gp_Ax2(gp_Pnt(0.0, 0.0, z_mid), gp_Dir(1, 0, 0)), r,
                plan.hub_radius + 1.0).Shape()
            shape = _cut(shape, tool, "set_screw")
            removed += set_screw_volume(plan.set_screw, plan.hub_radius, plan.loops["bore"])
    return shape, removed
