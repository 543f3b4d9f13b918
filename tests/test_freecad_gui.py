"""The GearCAD workbench in the FreeCAD GUI (xvfb-run), installed with ``gearcad
freecad-install`` into a temporary HOME (no PYTHONPATH: FreeCAD finds the workbench and the
engine through its Mod folder): it activates, its commands, menu and toolbar exist, each
command creates its feature, the pair's task panel shows the checks, and a screenshot of the
window is saved (GEARCAD_SCREENSHOT_DIR keeps a copy)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

from tests.freecad_scripts import REPO_ROOT, require_program, run_freecad_gui

pytestmark = pytest.mark.timeout(600)


@pytest.fixture(scope="module")
def gui(tmp_path_factory) -> dict:
    require_program("freecadcmd")
    tmp = tmp_path_factory.mktemp("freecad_gui")
    home = tmp / "home"
    home.mkdir()
    env = {**os.environ, "HOME": str(home)}
    env.pop("XDG_DATA_HOME", None)
    proc = subprocess.run([sys.executable, "-m", "gearcad", "freecad-install"], env=env,
                          capture_output=True, text=True, timeout=300, cwd=REPO_ROOT)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    shot = tmp / "gearcad-workbench.png"
    data = run_freecad_gui("gui.py", tmp, {}, home=home, pythonpath=False,
                           extra={"GEARCAD_FC_SHOT": str(shot)})
    data["install_output"] = proc.stdout
    data["shot_path"] = shot
    keep = os.environ.get("GEARCAD_SCREENSHOT_DIR")
    if keep:
        os.makedirs(keep, exist_ok=True)
        for p in (shot, shot.with_name(shot.stem + "-view.png"),
                  shot.with_name(shot.stem + "-cycloidal.png")):
            if p.exists():
                shutil.copy(p, keep)
    return data


def test_install_reports_where_and_version(gui):
    out = gui["install_output"]
    assert "FreeCAD 0.20" in out or "FreeCAD 1." in out
    assert ".local/share/FreeCAD/Mod/GearCAD" in out
    assert "checked: FreeCAD imports GearCAD" in out


def test_workbench_activates_from_the_mod_folder(gui):
    assert "GearCADWorkbench" in gui["workbenches"]
    assert gui["active"] == ["GearCADWorkbench", "GearCAD"]
    assert gui["icon"].endswith("GearCAD.svg") and os.path.isfile(gui["icon"])
    assert "/Mod/GearCAD/" in gui["gearcad_from"]
    assert "/Mod/GearCAD/engine/" in gui["engine_from"]


def test_commands_menu_and_toolbar(gui):
    assert all(gui["commands"].values()), gui["commands"]
    assert gui["toolbar"] is not None and len(gui["toolbar"]) == 6
    assert gui["toolbar_visible"]
    assert "&GearCAD" in gui["menu"]


@pytest.mark.parametrize("command", ["GearCAD_Gear", "GearCAD_InternalGear", "GearCAD_Rack",
                                     "GearCAD_GearPair", "GearCAD_CycloidalGear",
                                     "GearCAD_CycloidalPair"])
def test_each_command_creates_its_feature(gui, command):
    entry = gui["created"][command]
    assert entry.get("state") == ["Up-to-date"], entry
    assert entry["valid"] and entry["icon_exists"]
    if command == "GearCAD_GearPair":
        assert len(entry["new"]) == 3  # the pair and its two gears
        assert entry["task_panel"]
        assert "transverse contact ratio 1.635" in entry["checks_text"]  # z 20/40, m 2
        assert "all checks passed" in entry["checks_text"]
    if command == "GearCAD_CycloidalPair":
        assert len(entry["new"]) == 3  # the pair, its wheel and its pinion
    assert all(s == ["Up-to-date"] for s in gui["states"].values()), gui["states"]


def test_screenshot_saved(gui):
    shot = gui["shot_path"]
    assert gui["shot"] and shot.exists()
    assert shot.stat().st_size > 50_000  # a real window picture, not an empty grab
    assert gui["dialog_closed"]
    assert gui["cycloidal_shot"]


def test_reopened_in_the_gui(gui):
    """A saved document reopens with its view providers (icons) and the pair still drives."""
    ro = gui["reopened"]
    expected = {"Gear": "ViewProviderGear", "InternalGear": "ViewProviderInternalGear",
                "Rack": "ViewProviderRack", "GearPair": "ViewProviderGearPair",
                "GearPairGear1": "ViewProviderGear", "GearPairGear2": "ViewProviderGear",
                "CycloidalGear": "ViewProviderCycloidalGear",
                "CycloidalPair": "ViewProviderCycloidalPair",
                "CycloidalPairWheel": "ViewProviderCycloidalGear",
                "CycloidalPairPinion": "ViewProviderCycloidalGear"}
    for name, vp in expected.items():
        assert ro[name]["view_provider"] == vp, (name, ro[name])
        assert os.path.isfile(ro[name]["icon"])
    assert all(s == ["Up-to-date"] for s in ro["_states"].values()), ro["_states"]
    assert ro["_children"] == ["GearPairGear1", "GearPairGear2"]
