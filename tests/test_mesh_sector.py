"""End caps of gear meshes triangulated once per pitch (gearcad.mesh.extrude.sector_cap).

Sources of the expected numbers: the triangles of a cap tile the loop exactly, so their
areas sum to the loop's shoelace area, every loop chord is a triangle edge once and a simple
polygon of n corners takes n - 2 triangles (Euler, no vertex added); a loop
with no rotational symmetry, or one the origin lies outside of, gets no sector caps.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("manifold3d")

import gearcad  # noqa: E402
from gearcad.mesh.extrude import sector_cap  # noqa: E402
from gearcad.mesh.sampling import sample_pattern  # noqa: E402


def _shoelace(loop: np.ndarray) -> float:
    x, y = loop[:, 0], loop[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _areas(points: np.ndarray, tris: np.ndarray) -> np.ndarray:
    p = points[tris]
    return 0.5 * ((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
                  - (p[:, 1, 1] - p[:, 0, 1]) * (p[:, 2, 0] - p[:, 0, 0]))


@pytest.mark.parametrize("teeth", [6, 20, 57])
def test_sector_cap_tiles_the_gear_section(teeth):
    loop = sample_pattern(gearcad.Gear(teeth, 2).outline, 0.005).loop()
    tris = sector_cap(loop)
    assert tris is not None
    areas = _areas(loop, tris)
    assert np.all(areas > 0)
    assert areas.sum() == pytest.approx(_shoelace(loop), rel=1e-12)
    # every chord of the loop is an edge of exactly one cap triangle, in the loop's direction
    n = len(loop)
    edges = [(int(a), int(b)) for t in tris for a, b in ((t[0], t[1]), (t[1], t[2]),
                                                         (t[2], t[0]))]
    assert all((i, (i + 1) % n) in set(edges) for i in range(n))
    # inside, every edge is used once each way (the pieces share their closing chords)
    assert len(edges) == len(set(edges))
    assert len(tris) == n - 2  # a simple polygon of n corners, no vertex added


def test_no_sector_cap_without_symmetry_or_centre():
    a = np.linspace(0, 2 * math.pi, 41)[:-1]
    r = 10 + np.where(np.arange(40) == 3, 0.5, 0.0)  # one bump: no rotational symmetry
    assert sector_cap(np.column_stack([r * np.cos(a), r * np.sin(a)])) is None
    square = np.array([[5.0, 5.0], [6.0, 5.0], [6.0, 6.0], [5.0, 6.0]])  # centre outside
    assert sector_cap(square) is None
