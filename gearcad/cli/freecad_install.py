"""``gearcad freecad-install``: put the GearCAD workbench into the user's FreeCAD ``Mod`` folder.

It creates ``<Mod>/GearCAD/`` with the workbench (``Init.py``, ``InitGui.py``, ``package.xml``,
the ``GearCAD`` package) and ``engine/gearcad`` (the numpy-only engine, found by the
workbench's ``GearCAD/_engine.py``): symbolic links to this checkout or installed package by
default, so an update updates FreeCAD, or copies with ``--copy`` (and where links are not
allowed). The workbench comes from the installed package (a wheel ships it as
``gearcad/freecad_workbench``, see setup.py) or, in a checkout, from ``./freecad_workbench``.
The ``Mod`` folder is the one FreeCAD itself reports (``FreeCAD.getUserAppDataDir()``: since
0.20 ``~/.local/share/FreeCAD/Mod`` on Linux, before it ``~/.FreeCAD/Mod``), asked from
``freecadcmd``; without FreeCAD the platform's usual folder. ``--uninstall`` removes what an
install made (a folder with the install record, never anything else).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

WORKBENCH_NAME = "GearCAD"
RECORD = ".gearcad-install.json"
#: what the workbench folder holds (copied or linked one by one)
WORKBENCH_ITEMS = ("Init.py", "InitGui.py", "package.xml", "GearCAD")
FREECAD_NAMES = ("freecadcmd", "FreeCADCmd", "freecad-cmd", "FreeCADCmd.exe")
MAC_CMD = "/Applications/FreeCAD.app/Contents/Resources/bin/FreeCADCmd"

_PROBE = ("import json, FreeCAD; "
          "print('GEARCAD-PROBE ' + json.dumps({'version': '.'.join(FreeCAD.Version()[:3]), "
          "'user_dir': FreeCAD.getUserAppDataDir(), "
          "'mod_dir': getattr(FreeCAD, 'getUserModDir', lambda: '')()}))")


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "freecad-install", help="install the GearCAD workbench into FreeCAD",
        description="Link (or copy) the GearCAD workbench and the gearcad engine into the "
                    "user's FreeCAD Mod folder, so that FreeCAD shows the GearCAD workbench "
                    "and can `import GearCAD` in macros.",
        epilog="examples:\n  gearcad freecad-install\n  gearcad freecad-install --copy\n"
               "  gearcad freecad-install --uninstall\n"
               "  gearcad freecad-install --mod-dir ~/.local/share/FreeCAD/Mod",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--uninstall", action="store_true", help="remove an installed workbench")
    p.add_argument("--copy", action="store_true",
                   help="copy the files instead of linking them to this checkout")
    p.add_argument("--mod-dir", metavar="DIR",
                   help="FreeCAD's user Mod folder (default: ask FreeCAD)")
    p.add_argument("--freecad", metavar="EXE",
                   help="the freecadcmd to ask for its version and folders (default: PATH)")
    p.add_argument("--force", action="store_true",
                   help="replace a GearCAD folder that this command did not make")
    p.add_argument("--no-check", action="store_true",
                   help="do not start freecadcmd afterwards to check the import")
    p.set_defaults(func=run)


# --- FreeCAD discovery ------------------------------------------------------------------------
def _clean_env() -> dict[str, str]:
    """The environment for FreeCAD's own interpreter: no venv, no PYTHONPATH."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    venv = os.environ.get("VIRTUAL_ENV")
    if venv:
        env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep)
                                      if not p.startswith(venv))
    return env


def find_freecadcmd(given: str | None = None) -> str | None:
    """Path of FreeCAD's console executable, or None."""
    if given:
        return shutil.which(given) or (given if Path(given).exists() else None)
    for name in FREECAD_NAMES:
        path = shutil.which(name, path=_clean_env().get("PATH"))
        if path:
            return path
    return MAC_CMD if Path(MAC_CMD).exists() else None


def ask_freecad(exe: str, timeout: float = 120.0) -> dict[str, str] | None:
    """{"version", "user_dir", "mod_dir"} from FreeCAD itself, or None if it cannot say."""
    try:
        proc = subprocess.run([exe, "-c", _PROBE], capture_output=True, text=True,
                              timeout=timeout, env=_clean_env(), stdin=subprocess.DEVNULL)
    except (OSError, subprocess.TimeoutExpired):
        return None
    for line in proc.stdout.splitlines():
        if line.startswith("GEARCAD-PROBE "):
            return json.loads(line.split(" ", 1)[1])
    return None


def default_mod_dir(version: str | None = None) -> Path:
    """The user Mod folder FreeCAD uses on this platform (when FreeCAD cannot be asked).

    Linux: FreeCAD >= 0.20 uses $XDG_DATA_HOME/FreeCAD (~/.local/share/FreeCAD), older
    versions ~/.FreeCAD (kept by 0.20+ only when it already exists and holds a Mod folder).
    """
    home = Path.home()
    if sys.platform.startswith("win"):
        return Path(os.environ.get("APPDATA", home / "AppData" / "Roaming")) / "FreeCAD" / "Mod"
    if sys.platform == "darwin":
        return home / "Library" / "Application Support" / "FreeCAD" / "Mod"
    legacy = home / ".FreeCAD" / "Mod"
    old = version is not None and tuple(int(p) for p in version.split(".")[:2]) < (0, 20)
    if old or (version is None and legacy.is_dir()):
        return legacy
    xdg = os.environ.get("XDG_DATA_HOME") or str(home / ".local" / "share")
    return Path(xdg) / "FreeCAD" / "Mod"


def mod_dir_from(info: dict[str, str] | None) -> Path:
    if info:
        if info.get("mod_dir"):
            return Path(info["mod_dir"])
        return Path(info["user_dir"]) / "Mod"
    return default_mod_dir()


# --- sources ------------------------------------------------------------------------------------
#: where the workbench is: inside the installed package (a wheel ships ``freecad_workbench/``
#: as ``gearcad/freecad_workbench``, see setup.py), or next to ``gearcad/`` in a checkout
#: (also an editable install)
WORKBENCH_PLACES = ("{engine}/freecad_workbench", "{engine}/../freecad_workbench")


def sources() -> tuple[Path, Path]:
    """(workbench folder, gearcad package folder) of this installation."""
    import gearcad

    engine = Path(gearcad.__file__).resolve().parent
    places = [Path(p.format(engine=engine)).resolve() for p in WORKBENCH_PLACES]
    for workbench in places:
        if (workbench / "InitGui.py").is_file() and (workbench / "GearCAD").is_dir():
            return workbench, engine
    raise OSError("the FreeCAD workbench is missing from this gearcad installation (looked in "
                  + ", ".join(str(p) for p in places) + "); reinstall gearcad (pip install "
                  "gearcad, or pip install -e . in a checkout) and run this command again")


def _ignore(directory: str, names: list[str]) -> list[str]:
    """Skip byte code, and the workbench an installed gearcad package carries (the engine
    copy does not need a second one)."""
    skip = [n for n in names if n == "__pycache__" or n.endswith((".pyc", ".pyo"))]
    if (Path(directory) / "freecad_workbench" / "InitGui.py").is_file():
        skip.append("freecad_workbench")
    return skip


def _place(src: Path, dst: Path, copy: bool) -> str:
    """Link or copy ``src`` to ``dst``; returns how ("linked" / "copied")."""
    if not copy:
        try:
            dst.symlink_to(src, target_is_directory=src.is_dir())
            return "linked"
        except (OSError, NotImplementedError):
            pass  # e.g. Windows without the right: copy
    if src.is_dir():
        shutil.copytree(src, dst, ignore=_ignore)
    else:
        shutil.copy2(src, dst)
    return "copied"


def _ours(target: Path) -> bool:
    return (target / RECORD).is_file() or (target.is_symlink() and
                                           (target / "InitGui.py").is_file() and
                                           (target / "GearCAD" / "_engine.py").is_file())


def _remove(target: Path) -> None:
    if target.is_symlink() or target.is_file():
        target.unlink()
    else:
        shutil.rmtree(target)


def install(mod_dir: Path, copy: bool = False, force: bool = False,
            freecad_version: str | None = None) -> dict[str, str]:
    """Make ``<mod_dir>/GearCAD``; returns the install record."""
    import gearcad

    workbench, engine = sources()
    target = mod_dir / WORKBENCH_NAME
    if target.exists() or target.is_symlink():
        if not (_ours(target) or force):
            raise OSError(f"{target} exists and was not made by gearcad freecad-install; "
                          "remove it or use --force")
        _remove(target)
    mod_dir.mkdir(parents=True, exist_ok=True)
    target.mkdir()
    how = set()
    for item in WORKBENCH_ITEMS:
        how.add(_place(workbench / item, target / item, copy))
    (target / "engine").mkdir()
    how.add(_place(engine, target / "engine" / "gearcad", copy))
    record = {"mode": "copied" if "copied" in how else "linked", "workbench": str(workbench),
              "engine": str(engine), "gearcad_version": gearcad.__version__,
              "freecad_version": freecad_version or "unknown", "target": str(target)}
    (target / RECORD).write_text(json.dumps(record, indent=2) + "\n")
    return record


def uninstall(mod_dir: Path) -> Path | None:
    """Remove ``<mod_dir>/GearCAD`` if an install made it; returns it (None: nothing there)."""
    target = mod_dir / WORKBENCH_NAME
    if not (target.exists() or target.is_symlink()):
        return None
    if not _ours(target):
        raise OSError(f"{target} was not made by gearcad freecad-install; not removing it")
    _remove(target)
    return target


def check(exe: str, timeout: float = 180.0) -> str:
    """Start FreeCAD (console) without PYTHONPATH and import the workbench; its answer."""
    code = ("import GearCAD, gearcad, os; "
            "print('GEARCAD-CHECK|' + '|'.join([gearcad.__version__, "
            "os.path.dirname(GearCAD.__file__), os.path.dirname(gearcad.__file__)]))")
    try:
        proc = subprocess.run([exe, "-c", code], capture_output=True, text=True,
                              timeout=timeout, env=_clean_env(), stdin=subprocess.DEVNULL)
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise OSError(f"could not start {exe}: {exc}") from None
    for line in proc.stdout.splitlines():
        if line.startswith("GEARCAD-CHECK|"):
            return line.split("|", 1)[1]
    raise OSError(f"FreeCAD could not import the workbench:\n{proc.stderr[-2000:]}")


def run(args: argparse.Namespace) -> int:
    exe = find_freecadcmd(args.freecad)
    info = ask_freecad(exe) if exe else None
    if info:
        print(f"FreeCAD {info['version']} found ({exe})")
    elif exe:
        print(f"FreeCAD at {exe} did not answer; using the usual folder for this platform")
    else:
        print("FreeCAD not found on PATH (freecadcmd); using the usual folder for this "
              "platform")
    mod_dir = Path(args.mod_dir).expanduser() if args.mod_dir else mod_dir_from(info)
    if args.uninstall:
        removed = uninstall(mod_dir)
        print(f"removed {removed}" if removed else f"nothing to remove in {mod_dir}")
        return 0
    record = install(mod_dir, copy=args.copy, force=args.force,
                     freecad_version=info["version"] if info else None)
    print(f"installed the GearCAD workbench ({record['mode']}) in {record['target']}")
    print(f"  workbench: {record['workbench']}")
    print(f"  engine:    {record['engine']} (gearcad {record['gearcad_version']})")
    if exe and info and not args.no_check and not args.mod_dir:
        version, wb, engine = check(exe).split("|", 2)
        print(f"checked: FreeCAD imports GearCAD from {wb} and gearcad {version} from {engine}")
    print('Restart FreeCAD and choose the "GearCAD" workbench (View > Workbench).')
    return 0
