"""OCP measuring helpers shared by the solid tests (independent of gearcad's own checks)."""

from __future__ import annotations


def bbox(shape) -> tuple[float, float, float, float, float, float]:
    """(xmin, ymin, zmin, xmax, ymax, zmax) of ``shape`` in mm: OCC's optimal box of the
    exact geometry, no gap."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib

    box = Bnd_Box()
    box.SetGap(0.0)
    BRepBndLib.AddOptimal_s(shape, box, False, False)
    return box.Get()
