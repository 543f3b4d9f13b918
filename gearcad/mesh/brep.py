"""The second mesh path: the exact B-rep solid tessellated (OCP BRepMesh), held to the same
proof, so a user can print either.

The tessellation's linear deflection is the tolerance in mm, absolute (build123d's own
``tessellate`` asks BRepMesh for a deflection relative to each edge's size, which let the
default helical gear's mesh stray beyond the tolerance, and it lost the shared edge nodes of
faces laid down as located copies of one pitch: open edges). Faces are read one by one with
their locations; neighbouring faces share the nodes of their common edges, so corners are
merged by exact coordinates. The design it is proved against: the solid's own exact volume
(OCP) and the part's through holes (a ring counts as one).
"""

from __future__ import annotations

import numpy as np

from gearcad.mesh.build import DEFAULT_TOLERANCE, MeshDesign, check_tolerance, part_name
from gearcad.mesh.proof import MeshProof, merge_vertices, prove_triangles

#: BRepMesh angular deflection (radians) next to the linear one
ANGULAR_DEFLECTION = 0.2


def through_holes(gear) -> int:
    """Number of through holes of the part: an internal gear's ring is one; bore, lightening
    holes, set screws into a bore (one per hub)."""
    if getattr(gear.spec, "internal", False):
        return 1
    f = gear.features
    hole = 1 if (f.bore or f.hex_bore) else 0
    light = f.lightening_holes if f.web_thickness is not None else 0
    screw = (2 if f.hub_side == "both" else 1) if (f.set_screw and hole) else 0
    return hole + light + screw


def tessellate(part, tolerance: float, angular_tolerance: float = ANGULAR_DEFLECTION,
               ) -> tuple[np.ndarray, np.ndarray]:
    """(vertices float32 (V, 3), triangles (T, 3)) of a build123d shape or an OCP
    ``TopoDS_Shape``, meshed with an absolute linear deflection ``tolerance`` (mm), outward
    triangles, corners merged."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepMesh import BRepMesh_IncrementalMesh
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopLoc import TopLoc_Location
    from OCP.TopoDS import TopoDS

    shape = getattr(part, "wrapped", part)
    BRepTools.Clean_s(shape)  # a coarser triangulation left on the shape would be reused
    BRepMesh_IncrementalMesh(shape, float(tolerance), False, float(angular_tolerance), True)
    corners = []
    explorer = TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        face = TopoDS.Face_s(explorer.Current())
        location = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(face, location)
        if tri is None:
            raise ValueError("BRepMesh left a face without triangulation")
        trsf = location.Transformation()
        nodes = np.array([tri.Node(i).Coord() for i in range(1, tri.NbNodes() + 1)])
        if not location.IsIdentity():
            rot = np.array([[trsf.Value(r, c) for c in (1, 2, 3)] for r in (1, 2, 3)])
            shift = np.array([trsf.Value(r, 4) for r in (1, 2, 3)])
            nodes = nodes @ rot.T + shift
        idx = np.array([tri.Triangle(i).Get() for i in range(1, tri.NbTriangles() + 1)],
                       dtype=np.int64).reshape(-1, 3) - 1
        if face.Orientation() == TopAbs_REVERSED:
            idx = idx[:, ::-1]
        corners.append(nodes[idx])
        explorer.Next()
    return merge_vertices(np.concatenate(corners).astype(np.float32))


def brep_mesh_proof(gear, tolerance: float = DEFAULT_TOLERANCE, part=None,
                    ) -> tuple[MeshProof, np.ndarray, np.ndarray]:
    """Tessellate the gear's B-rep solid to ``tolerance`` (mm) and prove the mesh.
    Returns (proof, vertices, triangles)."""
    tol = check_tolerance(tolerance, gear.spec.normal_module)
    if part is None:
        part = gear.solid()
    verts, tris = tessellate(part, tol)
    design = MeshDesign(name=part_name(gear) + "-brep", tolerance=tol, flank_error=tol,
                        chord_tolerance=tol, twist_divisions=0, volume=float(part.volume),
                        volume_slack=0.0, genus=through_holes(gear),
                        features=("b-rep tessellation",))
    proof = prove_triangles(verts, tris, design=design, source=design.name)
    return proof, verts, tris
