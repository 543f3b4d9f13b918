"""Sampling an outline for a mesh: few points, every chord within the chord tolerance.

Points are spread so that each chord has about the same sagitta (density sqrt(kappa / 8 e)
per unit length, kappa the curvature), optionally no chord longer than ``max_chord``; then
every chord is checked against the exact segment at its 1/4, 1/2 and 3/4 parameters and split
until it holds. Each chord's record (length, deviation, side of the curve, radius) feeds the
error bound of the twisted extrusion (:mod:`gearcad.mesh.extrude`). Lengths in mm.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gearcad.geometry.outline import Outline
from gearcad.geometry.segments import Segment

_DENSE = 200  # parameters per segment for the curvature estimate


@dataclass(frozen=True)
class ChordSample:
    """One pitch of an outline sampled to chords (the loop is ``repeats`` rotated copies).

    Attributes:
        points: (N, 2) chord start points of one pitch, mm (the next pitch starts the loop).
        deviation: (N,) largest distance of the exact curve from each chord, mm (estimated
            from the 1/4, 1/2, 3/4 parameters as a parabola through them).
        convex: (N,) True where the curve bulges out of the material (lies right of the chord
            of a counter-clockwise loop), False where it dips in.
        length: (N,) chord lengths, mm.
        radius: (N,) larger distance of the chord's two ends from the gear centre, mm.
        on_circle: (N,) True where the chord lies on an arc about the gear centre (tip and
            root circles): twisting keeps such a surface on its cylinder.
        radial: (N,) bound on |cos| of the angle between the chord's normal and the radius
            vector along it (how much of a radial displacement is normal to the chord).
        repeats: number of copies around the loop; step_angle: rotation between them, rad.
    """

    points: np.ndarray
    deviation: np.ndarray
    convex: np.ndarray
    length: np.ndarray
    radius: np.ndarray
    on_circle: np.ndarray
    radial: np.ndarray
    repeats: int
    step_angle: float

    def loop(self) -> np.ndarray:
        """All (repeats * N, 2) points of the closed loop, counter-clockwise, mm."""
        copies = []
        for k in range(self.repeats):
            c, s = math.cos(k * self.step_angle), math.sin(k * self.step_angle)
            copies.append(self.points @ np.array([[c, s], [-s, c]]))
        return np.vstack(copies)

    def tiled(self, values: np.ndarray) -> np.ndarray:
        """A per-chord array repeated for every copy of the pitch."""
        return np.tile(values, self.repeats)

    @property
    def max_deviation(self) -> float:
        """Largest chord deviation, mm."""
        return float(self.deviation.max())


def _deviation_from(p0: np.ndarray, p1: np.ndarray, *quarters: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """(deviation, signed middle offset) of chords p0-p1 from the curve points at 1/4, 1/2
    and 3/4 of their parameter spans."""
    d = p1 - p0
    length = np.hypot(d[:, 0], d[:, 1])
    safe = np.where(length > 0, length, 1.0)
    offs = []
    for q in quarters:
        cross = d[:, 0] * (q[:, 1] - p0[:, 1]) - d[:, 1] * (q[:, 0] - p0[:, 0])
        offs.append(np.where(length > 0, cross / safe, np.hypot(*(q - p0).T)))
    quarter = np.maximum(np.abs(offs[0]), np.abs(offs[2])) * (4.0 / 3.0)
    return np.maximum(np.abs(offs[1]), quarter), offs[1]


def sample_segment_chords(seg: Segment, tolerance: float,
                          max_chord: float = math.inf) -> np.ndarray:
    """Parameters s (ascending, 0 and 1 included) of chords of ``seg`` within ``tolerance`` mm
    of the curve and no longer than ``max_chord`` mm."""
    return _segment_chords(seg, tolerance, max_chord)[0]


def _segment_chords(seg: Segment, tolerance: float, max_chord: float = math.inf
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(parameters, points, chord deviations, signed middle offsets) of the accepted chords
    (see :func:`sample_segment_chords`)."""
    s = np.linspace(0.0, 1.0, _DENSE + 1)
    p = seg.points(s)
    dl = np.hypot(*np.diff(p, axis=0).T)
    t = seg.tangents(s)
    turn = np.abs(np.arctan2(t[:-1, 0] * t[1:, 1] - t[:-1, 1] * t[1:, 0],
                             np.sum(t[:-1] * t[1:], axis=1)))
    # chords needed per dense interval: sagitta e = L * turn / 8 for a chord of length L
    need = np.sqrt(turn * dl / (8.0 * tolerance))
    if math.isfinite(max_chord):
        need = np.maximum(need, dl / max_chord)
    cum = np.concatenate([[0.0], np.cumsum(need)])
    n = max(1, math.ceil(cum[-1] * 1.02))
    params = None
    for _ in range(6):  # spread the points evenly again, a little denser, until all hold
        params = np.interp(np.linspace(0.0, cum[-1], n + 1), cum, s)
        params[0], params[-1] = 0.0, 1.0
        bad, found = _bad_chords(seg, params, tolerance, max_chord)
        if not bad.any():
            return (params, *found)
        n = max(n + 1, math.ceil(n * 1.06))
    for _ in range(60):  # then split what still fails
        bad, found = _bad_chords(seg, params, tolerance, max_chord)
        if not bad.any():
            break
        mids = 0.5 * (params[:-1] + params[1:])[bad]
        params = np.sort(np.concatenate([params, mids]))
    else:
        found = _bad_chords(seg, params, tolerance, max_chord)[1]
    return (params, *found)


def _bad_chords(seg: Segment, params: np.ndarray, tolerance: float, max_chord: float
                ) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(chords that fail, (points, deviations, middle offsets)); the chord ends and their
    quarter points are evaluated in one call."""
    s0, s1 = params[:-1], params[1:]
    n, k = len(params), len(s0)
    q = seg.points(np.concatenate([params] + [s0 + f * (s1 - s0) for f in (0.25, 0.5, 0.75)]))
    pts = q[:n]
    dev, mid = _deviation_from(pts[:-1], pts[1:], q[n:n + k], q[n + k:n + 2 * k],
                               q[n + 2 * k:])
    length = np.hypot(*np.diff(pts, axis=0).T)
    return (dev > tolerance) | (length > max_chord), (pts, dev, mid)


def _centred_arc(seg: Segment) -> bool:
    """True for an arc about the origin (a curve of constant distance from the gear centre)."""
    if seg.kind != "arc":
        return False
    r = np.hypot(*seg.points(np.linspace(0.0, 1.0, 7)).T)
    return bool(np.ptp(r) <= 1e-12 * max(1.0, float(r.max())))


def sample_pattern(outline: Outline, tolerance: float,
                   max_chord: float = math.inf) -> ChordSample:
    """Chords of one pitch of a rotationally repeated ``outline`` (see :class:`ChordSample`)."""
    pts_all, dev_all, mid_all, circ_all = [], [], [], []
    for seg in outline.pattern:
        centred = _centred_arc(seg)
        s, pts, dev, mid = _segment_chords(seg, tolerance, math.inf if centred else max_chord)
        pts_all.append(pts[:-1])
        dev_all.append(dev)
        mid_all.append(mid)
        circ_all.append(np.full(len(s) - 1, centred))
    points = np.vstack(pts_all)
    step = outline.step_angle
    c, sn = math.cos(step), math.sin(step)
    nxt = np.vstack([points[1:], points[:1] @ np.array([[c, sn], [-sn, c]])])
    d = nxt - points
    length = np.hypot(d[:, 0], d[:, 1])
    r0, r1 = np.hypot(*points.T), np.hypot(*nxt.T)
    radius = np.maximum(r0, r1)
    mid = np.concatenate(mid_all)
    return ChordSample(points=points, deviation=np.concatenate(dev_all), convex=mid < 0.0,
                       length=length, radius=radius, on_circle=np.concatenate(circ_all),
                       radial=radial_cosine(points, nxt), repeats=outline.repeats,
                       step_angle=step)


def radial_cosine(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Largest |cos| between the normal of each chord a -> b and the radius vector at any of
    its points (end values plus the chord's angular span, capped at 1)."""
    d = b - a
    length = np.hypot(d[:, 0], d[:, 1])
    safe = np.where(length > 0, length, 1.0)
    n = np.column_stack([-d[:, 1], d[:, 0]]) / safe[:, None]
    ra, rb = np.hypot(*a.T), np.hypot(*b.T)
    ca = np.abs(np.einsum("ij,ij->i", n, a)) / np.where(ra > 0, ra, 1.0)
    cb = np.abs(np.einsum("ij,ij->i", n, b)) / np.where(rb > 0, rb, 1.0)
    span = length / np.maximum(np.minimum(ra, rb), 1e-12)
    return np.minimum(1.0, np.maximum(ca, cb) + span)


class PatternDensity:
    """How many chords one pitch of an outline needs for a chord tolerance and a longest chord
    (an estimate of :func:`sample_pattern`'s count, cheap enough to compare many choices)."""

    def __init__(self, outline: Outline, samples: int = 65) -> None:
        self._turn: list[np.ndarray] = []
        self._dl: list[np.ndarray] = []
        self._circle: list[bool] = []
        #: largest distance from the centre to a tangent line off the centred arcs, mm
        #: (r |cos(normal, radius)|, what a radial displacement moves a point off the curve)
        self.radial_reach = 0.0
        for seg in outline.pattern:
            self._circle.append(_centred_arc(seg))
            s = np.linspace(0.0, 1.0, samples)
            p = seg.points(s)
            t = seg.tangents(s)
            if not self._circle[-1]:
                reach = np.abs(p[:, 0] * t[:, 1] - p[:, 1] * t[:, 0])
                self.radial_reach = max(self.radial_reach, float(reach.max()))
            self._dl.append(np.hypot(*np.diff(p, axis=0).T))
            self._turn.append(np.abs(np.arctan2(t[:-1, 0] * t[1:, 1] - t[:-1, 1] * t[1:, 0],
                                                np.sum(t[:-1] * t[1:], axis=1))))

    def points(self, tolerance: float, max_chord: float = math.inf) -> float:
        """Estimated chords per pitch."""
        total = 0.0
        for turn, dl, circle in zip(self._turn, self._dl, self._circle, strict=True):
            need = np.sqrt(turn * dl / (8.0 * tolerance))
            if math.isfinite(max_chord) and not circle:
                need = np.maximum(need, dl / max_chord)
            total += max(1.0, math.ceil(float(need.sum()) * 1.02))
        return total
