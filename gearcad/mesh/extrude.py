"""A (twisted) prism of a chord-sampled outline as a manifold3d ``Manifold``, with its error bound.

The section at height z is the outline turned by theta(z) (linear between the given levels):
a helical gear's transverse section turns by dtheta/dz = 2 tan(beta) / d (lead
p_z = pi d / tan(beta), ISO 21771). Vertices lie exactly on the helicoid; between two levels
the side quads are split into two triangles.

Error bound (distance of any mesh point from the exact surface, taken in the transverse plane,
which bounds the normal distance). Unwinding a point Q of a side triangle by theta(z_Q) gives
q = sum w_j R(delta_j) p_j with delta_j = theta_j - theta(z_Q), sum w_j delta_j = 0. With
R(delta) = I + delta J + E, |E p| <= delta^2 |p| / 2:

* first order: delta-theta * g(s, t) * J (p_i+1 - p_i), g = min(s, t) (1 - max(s, t)) <= s(1-s)
  <= 1/4 (s along the chord, t up the slab); its sign flips with the diagonal, so each chord
  takes the diagonal that moves the triangle towards the curve (outwards where the curve
  bulges out of the chord). Against the chord's own sagitta 4 e s (1 - s) this leaves
  max(e, L |dtheta| / 4);
* second order: E p is radial, (1 - cos delta) |p|, plus a tangential (delta - sin delta) |p|;
  with sum w_j delta_j^2 = t (1 - t) dtheta^2 that is at most r dtheta^2 / 8 radially, of
  which only the part along the chord's normal moves the point off the curve (|cos| between
  normal and radius <= c_i, :func:`gearcad.mesh.sampling.radial_cosine`), plus
  r |dtheta|^3 / 48 tangentially.

So every chord of a slab is within
``max(e_i, L_i |dtheta| / 4) + c_i r_i dtheta^2 / 8 + r_i |dtheta|^3 / 48``
(:func:`twist_error`); a spur prism (dtheta = 0) within its chord tolerance. A chord on an arc
about the axis (tip and root circles) stays on its cylinder: its triangles' corners span at
most max(dphi, dtheta) of the circle (the diagonal taken spans |dphi - dtheta|), so they dip at
most r (1 - cos(max(dphi, dtheta) / 2)) = max(e_i, r (1 - cos(dtheta / 2))) inside it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import manifold3d as m3d
import numpy as np

from gearcad.mesh.sampling import ChordSample


def twist_error(sample: ChordSample, dtheta: float) -> float:
    """Largest transverse distance (mm) of the mesh from the exact helicoid for slabs that turn
    by ``dtheta`` radians (see the module docstring)."""
    a = abs(dtheta)
    general = (np.maximum(sample.deviation, sample.length * a / 4.0)
               + sample.radius * (sample.radial * a * a / 8.0 + a**3 / 48.0))
    circle = np.maximum(sample.deviation, sample.radius * (1.0 - math.cos(a / 2.0)))
    return float(np.where(sample.on_circle, circle, general).max())


def _rotate(points: np.ndarray, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return points @ np.array([[c, s], [-s, c]])


def twisted_prism(loop: np.ndarray, convex: np.ndarray, levels: Sequence[float],
                  angles: Sequence[float],
                  fixed: Sequence[np.ndarray] = ()) -> m3d.Manifold:
    """The prism of the closed ``loop`` (N, 2) between ``levels[0]`` and ``levels[-1]`` (mm),
    its section turned by ``angles[k]`` (rad) at ``levels[k]``; material on the loop's left
    (counter-clockwise for an outer boundary, clockwise for a hole).

    ``convex`` (N,) marks the chords i -> i+1 whose curve bulges out of the material; it picks
    each quad's diagonal (module docstring). ``fixed``: further closed contours (material on
    their left too) that do not turn, e.g. the rim circle of an internal gear.
    """
    loop = np.asarray(loop, dtype=float)
    n = len(loop)
    levels = np.asarray(levels, dtype=float)
    angles = np.asarray(angles, dtype=float)
    k_count = len(levels)
    blocks = [np.column_stack([_rotate(loop, angles[k]), np.full(n, levels[k])])
              for k in range(k_count)]
    i = np.arange(n)
    j = (i + 1) % n
    sides = []
    for k in range(k_count - 1):
        a, b = k * n + i, k * n + j
        c, d = (k + 1) * n + j, (k + 1) * n + i
        dtheta = angles[k + 1] - angles[k]
        # diagonal a-c moves the triangles by dtheta g J(chord): into the material for
        # dtheta > 0 (J turns a chord to its left, the material side)
        use_ac = ~convex if dtheta > 0 else convex
        t1 = np.where(use_ac[:, None], np.stack([a, b, c], 1), np.stack([a, b, d], 1))
        t2 = np.where(use_ac[:, None], np.stack([a, c, d], 1), np.stack([b, c, d], 1))
        sides.extend((t1, t2))
    base = k_count * n
    bottom_idx, top_idx = [np.arange(n)], [np.arange(n) + (k_count - 1) * n]
    for contour in fixed:
        c2 = np.asarray(contour, dtype=float)
        m = len(c2)
        blocks.append(np.column_stack([c2, np.full(m, levels[0])]))
        blocks.append(np.column_stack([c2, np.full(m, levels[-1])]))
        ii = np.arange(m)
        jj = (ii + 1) % m
        a, b, c, d = base + ii, base + jj, base + m + jj, base + m + ii
        sides.extend((np.stack([a, b, c], 1), np.stack([a, c, d], 1)))
        bottom_idx.append(base + ii)
        top_idx.append(base + m + ii)
        base += 2 * m
    sector = None if fixed else sector_cap(loop)
    if sector is not None:  # one pitch triangulated, laid down by the loop's symmetry
        bottom = sector[:, ::-1]
        top = sector + (k_count - 1) * n
        verts = np.vstack(blocks)
    else:
        verts = np.vstack(blocks)
        bottom_polys = [verts[idx, :2] for idx in bottom_idx]
        cap = np.asarray(m3d.triangulate(bottom_polys), dtype=np.int64)
        bottom = np.concatenate(bottom_idx)[cap][:, ::-1]
        if fixed and angles[-1] != angles[0]:
            cap = np.asarray(m3d.triangulate([verts[idx, :2] for idx in top_idx]),
                             dtype=np.int64)
        top = np.concatenate(top_idx)[cap]
    tris = np.vstack([*sides, bottom, top]).astype(np.uint64)
    mesh = m3d.Mesh64(np.ascontiguousarray(verts), np.ascontiguousarray(tris))
    return m3d.Manifold(mesh)


def _symmetry(loop: np.ndarray) -> int:
    """The largest z >= 2 such that ``loop`` (N, 2) is z copies of its first N / z points
    turned about the origin by 2 pi / z (to 1e-9 mm), else 1."""
    n = len(loop)
    scale = max(1.0, float(np.abs(loop).max()))
    for z in sorted((k for k in range(2, n // 3 + 1) if n % k == 0), reverse=True):
        m = n // z
        if abs(np.hypot(*loop[m]) - np.hypot(*loop[0])) > 1e-9 * scale:
            continue
        turned = _rotate(loop, 2.0 * math.pi / z)  # loop[i] turned lands on loop[i + m]
        if np.abs(turned - np.roll(loop, -m, axis=0)).max() <= 1e-9 * scale:
            return z
    return 1


def _segments_cross(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Whether segment a-b (2,) properly crosses or touches each segment c-d (M, 2)."""
    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - \
            (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    return (o1 * o2 <= 0) & (o3 * o4 <= 0)


def sector_cap(loop: np.ndarray) -> np.ndarray | None:
    """Triangles (T, 3), indices into a counter-clockwise ``loop`` that is z rotated copies
    of one pitch (:func:`_symmetry`), of the region inside it: each pitch from its point
    nearest the centre to the next pitch's one, closed by the chord between them, is
    triangulated once and turned; the z-gon of those chords is triangulated on its own. None
    when the loop has no such symmetry, does not wind once round the origin, or a closing
    chord meets the loop (then the pieces would overlap)."""
    n = len(loop)
    z = _symmetry(loop)
    if z < 3:
        return None
    m = n // z
    ang = np.arctan2(loop[:, 1], loop[:, 0])
    turn = np.diff(ang[: m + 1])
    turn = (turn + math.pi) % (2.0 * math.pi) - math.pi
    if abs(z * float(turn.sum()) - 2.0 * math.pi) > 1e-6:
        return None  # not once counter-clockwise round the origin
    i0 = int(np.argmin(np.hypot(*loop[:m].T)))
    a, b = loop[i0], loop[(i0 + m) % n]
    hits = _segments_cross(a, b, loop, np.roll(loop, -1, axis=0))
    hits[[(i0 - 1) % n, i0, (i0 + m - 1) % n, (i0 + m) % n]] = False  # chords at a and b
    if hits.any():
        return None
    idx = (i0 + np.arange(m + 1)) % n
    pitch = np.asarray(m3d.triangulate([loop[idx]]), dtype=np.int64)
    corners = (i0 + m * np.arange(z)) % n
    centre = np.asarray(m3d.triangulate([loop[corners]]), dtype=np.int64)
    if len(pitch) != m - 1 or len(centre) != z - 2:  # simple polygons: corners - 2 triangles
        return None
    for poly, tri in ((loop[idx], pitch), (loop[corners], centre)):
        q = poly[tri]
        area2 = ((q[:, 1, 0] - q[:, 0, 0]) * (q[:, 2, 1] - q[:, 0, 1])
                 - (q[:, 1, 1] - q[:, 0, 1]) * (q[:, 2, 0] - q[:, 0, 0]))
        if not np.all(area2 > 0):
            return None
    out = [(idx[pitch] + k * m) % n for k in range(z)]
    out.append(corners[centre])
    return np.vstack(out)


def prism(contours: Sequence[np.ndarray], z0: float, z1: float) -> m3d.Manifold:
    """A straight prism (mm) of the region bounded by ``contours`` (outer counter-clockwise,
    holes clockwise), from z0 to z1."""
    cs = m3d.CrossSection([np.asarray(c, dtype=float) for c in contours])
    return m3d.Manifold.extrude(cs, z1 - z0).translate((0.0, 0.0, z0))
