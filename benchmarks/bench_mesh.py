"""Mesh and pair-sweep speed (medians).

Run: .venv/bin/python benchmarks/bench_mesh.py

* mesh + proof of a helical gear z=30, m_n=2, b=20 (beta 15 and 30 degrees) at the default
  chord tolerance of 5 micrometres: the outline is generated once beforehand (the engine's
  cost, see bench_outline.py); timed: sampling, twisted prism, proof (goal < 0.05 s);
  the same from a fresh spec (outline generation included) for reference;
* the 60-step sweep of a z=20/z=40 spur pair (goal < 1 s) and a helical pair (< 5 s).

Columns: median and fastest wall clock, and the median CPU time of the process (it includes
manifold3d's worker threads, so it can exceed the wall clock on an idle machine; on a loaded
one the wall clock grows with the load, the CPU time much less).
"""

from __future__ import annotations

import os
import statistics
import time

import gearcad
from gearcad.mesh import proved_mesh
from gearcad.mesh.interference import check_pair


def _median(fn, repeat: int) -> float:
    """Median wall time (s); the fastest run is kept in _LAST (the machine is shared, and the
    minimum shows what the code costs when nothing else runs) and the median CPU time of this
    process in _CPU (manifold3d's threads included)."""
    times, cpus = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        cpus.append(time.process_time() - c0)
        times.append(time.perf_counter() - t0)
    _LAST.append(min(times))
    _CPU.append(statistics.median(cpus))
    return statistics.median(times)


_LAST: list[float] = []
_CPU: list[float] = []


def main() -> None:
    rows = []
    for beta in (15.0, 30.0):
        g = gearcad.Gear(30, 2, helix_angle=beta, face_width=20)
        g.outline  # noqa: B018  (generated once, outside the timing)
        pm = proved_mesh(g)
        t = _median(lambda g=g: proved_mesh(g), 21)
        rows.append((f"helical z=30 m_n=2 b=20 beta={beta:g}", "mesh + proof, 5 um", t,
                     f"{pm.proof.triangles} triangles, flank error "
                     f"{pm.design.flank_error * 1000:.2f} um, {pm.design.twist_divisions} slabs"))

        def fresh(beta=beta):
            proved_mesh(gearcad.Gear(30, 2, helix_angle=beta, face_width=20))
        rows.append((f"helical z=30 m_n=2 b=20 beta={beta:g}", "outline + mesh + proof",
                     _median(fresh, 11), ""))
    g = gearcad.Gear(30, 2, helix_angle=15, face_width=20, bore=12, keyway=True,
                     hub_diameter=24, hub_length=8, set_screw=4)
    g.outline  # noqa: B018
    rows.append(("helical z=30 + bore, keyway, hub, set screw", "mesh + proof, 5 um",
                 _median(lambda: proved_mesh(g), 7), ""))
    spur = (gearcad.Gear(20, 2, face_width=20, thickness_allowance=0.1),
            gearcad.Gear(40, 2, face_width=20, thickness_allowance=0.1))
    res = check_pair(*spur)
    rows.append(("spur pair z=20/z=40 m=2", "60-step sweep",
                 _median(lambda: check_pair(*spur), 5),
                 f"backlash {res.min_backlash:.5f}..{res.max_backlash:.5f} mm, designed "
                 f"{res.designed_backlash:.5f}"))
    hel = (gearcad.Gear(20, 2, helix_angle=15, face_width=20, thickness_allowance=0.1),
           gearcad.Gear(40, 2, helix_angle=15, hand="left", face_width=20,
                        thickness_allowance=0.1))
    res = check_pair(*hel)
    rows.append(("helical pair z=20/z=40 m_n=2 beta=15 b=20", "60-step sweep (meshes)",
                 _median(lambda: check_pair(*hel), 3),
                 f"backlash {res.min_backlash:.5f}..{res.max_backlash:.5f} mm, designed "
                 f"{res.designed_backlash:.5f}"))
    w = max(len(r[0]) for r in rows)
    v = max(len(r[1]) for r in rows)
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print(f"{'case':{w}}  {'what':{v}}  median ms  min ms  CPU ms  notes")
    for (name, what, t, note), fastest, cpu in zip(rows, _LAST, _CPU, strict=True):
        print(f"{name:{w}}  {what:{v}}  {t * 1000:9.1f}  {fastest * 1000:6.1f}  "
              f"{cpu * 1000:6.1f}  {note}")
    print(f"load average {os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    main()
