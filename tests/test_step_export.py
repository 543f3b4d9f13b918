"""STEP export (real OCP): the file re-read by OCC's STEP reader is one valid solid with the
volume and bounding box of the solid that was written (1e-6 relative), and the exact
volume area x b; the product is named, the units are millimetres, the gear data are in the
product description; a failed export leaves no file behind.
"""

from __future__ import annotations

import os
import re

import pytest

pytest.importorskip("OCP")

from OCP.BRepCheck import BRepCheck_Analyzer  # noqa: E402
from OCP.IFSelect import IFSelect_RetDone  # noqa: E402
from OCP.STEPControl import STEPControl_Reader  # noqa: E402
from OCP.TopAbs import TopAbs_SOLID  # noqa: E402
from OCP.TopExp import TopExp_Explorer  # noqa: E402
from OCP.TopoDS import TopoDS_Shape  # noqa: E402

import gearcad  # noqa: E402
from gearcad.errors import GearError  # noqa: E402
from gearcad.solid.build import checked_solid  # noqa: E402
from gearcad.solid.check import solid_volume  # noqa: E402
from gearcad.solid.step import write_step  # noqa: E402
from tests.support.occ import bbox  # noqa: E402

REL = 1e-6


def read_step(path):
    reader = STEPControl_Reader()
    assert reader.ReadFile(str(path)) == IFSelect_RetDone
    reader.TransferRoots()
    return reader.OneShape()


def solids(shape):
    ex = TopExp_Explorer(shape, TopAbs_SOLID)
    out = []
    while ex.More():
        out.append(ex.Current())
        ex.Next()
    return out


CASES = {
    "spur": dict(teeth=20, module=2, face_width=10),
    "helical-left": dict(teeth=30, module=2, helix_angle=20, hand="left", face_width=20),
    "herringbone-gap": dict(teeth=24, module=2, helix_angle=30, face_width=24,
                            herringbone=True, herringbone_gap=4),
    "internal": dict(teeth=60, module=1, internal=True, face_width=10),
    "part": dict(teeth=40, module=2, bore=12, keyway=True, hub_diameter=30, hub_length=10,
                 web_thickness=8, lightening_holes=5),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_step_round_trip(name, tmp_path):
    g = gearcad.Gear(**CASES[name])
    written = checked_solid(g)
    path = tmp_path / f"{name}.step"
    g.export_step(str(path))
    back = read_step(path)
    found = solids(back)
    assert len(found) == 1
    assert BRepCheck_Analyzer(back).IsValid()
    v_written, v_back = solid_volume(written), solid_volume(back)
    assert v_back == pytest.approx(v_written, rel=REL)
    if name in ("spur", "helical-left"):  # Cavalieri: area x face width
        assert v_back == pytest.approx(g.outline.area() * g.spec.face_width, rel=REL)
    size = max(b - a for a, b in zip(bbox(written)[:3], bbox(written)[3:], strict=True))
    for a, b in zip(bbox(written), bbox(back), strict=True):
        assert b == pytest.approx(a, abs=REL * size)


def test_step_names_units_and_gear_data(tmp_path):
    g = gearcad.Gear(teeth=20, module=2, helix_angle=15, profile_shift=0.3, face_width=12)
    path = tmp_path / "named.step"
    g.export_step(str(path))
    text = path.read_text()
    assert "FILE_SCHEMA(('AUTOMOTIVE_DESIGN" in text  # AP214
    assert re.search(r"SI_UNIT\(\.MILLI\.,\.METRE\.\)", text)
    product = re.search(r"PRODUCT\('([^']*)','([^']*)',\s*'([^']*)'", text, re.S)
    assert product is not None
    assert product.group(1) == "helical_gear_z20_m2"
    desc = product.group(3).replace("\n", "")
    for item in ("teeth=20", "normal_module=2 mm", "normal_pressure_angle=20 deg",
                 "helix_angle=15 deg", "hand=right", "profile_shift=0.3",
                 "tooth_system=iso53-a"):
        assert item in desc


def test_failed_export_leaves_no_file(tmp_path):
    path = tmp_path / "broken.step"
    with pytest.raises(GearError):
        write_step(TopoDS_Shape(), path, "broken", "nothing")
    assert not path.exists()
    assert os.listdir(tmp_path) == []
    with pytest.raises(GearError):
        gearcad.Gear(teeth=20, module=2, bore=40).export_step(str(path))
    assert os.listdir(tmp_path) == []


def test_export_replaces_an_existing_file_atomically(tmp_path):
    path = tmp_path / "gear.step"
    path.write_text("old")
    gearcad.Gear(teeth=12, module=1).export_step(str(path))
    assert path.read_text().startswith("ISO-10303-21;")
    assert [p.name for p in tmp_path.iterdir()] == ["gear.step"]


def test_spur_step_is_compact(tmp_path):
    # goal of the issue: smaller than the smallest peer's file for z=20 m=2 b=10 (408 kB)
    path = tmp_path / "spur.step"
    gearcad.Gear(teeth=20, module=2, face_width=10).export_step(str(path))
    assert path.stat().st_size < 408_000


def test_step_description_lists_features_and_modifications(tmp_path):
    """Part features and modifications in the product description: a 20 mm bore takes the
    DIN 6885-1 key 6 x 6 with hub depth t2 = 2.8 mm (bores over 17 up to 22 mm)."""
    g = gearcad.Gear(teeth=30, module=2, face_width=12, bore=20, keyway=True,
                     hub_diameter=36, hub_length=8, tooth_chamfer=0.4, tip_relief=0.02,
                     tip_relief_start=62.0)
    path = tmp_path / "featured.step"
    g.export_step(str(path))
    text = path.read_text()
    desc = re.search(r"PRODUCT\('([^']*)','([^']*)',\s*'([^']*)'", text, re.S).group(3)
    desc = desc.replace("\n", "")
    for item in ("bore=20 mm", "keyway=6x2.8 mm (DIN 6885-1)", "hub_diameter=36 mm",
                 "hub_length=8 mm", "hub_side=top", "tooth_chamfer=0.4 mm",
                 "tip_relief=0.02 mm linear from d=62 mm"):
        assert item in desc, (item, desc)
    assert "set_screw" not in desc and "lightening_holes" not in desc
