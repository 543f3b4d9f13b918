"""Packaging beyond pyproject.toml: the FreeCAD workbench ships inside the gearcad package.

``freecad_workbench/`` (Init.py, InitGui.py, package.xml, the GearCAD package and its icons)
is installed as ``gearcad/freecad_workbench/``, where ``gearcad freecad-install`` finds it
in a wheel or a non-editable install (in a checkout it uses ``./freecad_workbench``).
Everything else (metadata, dependencies) is in pyproject.toml.
"""

from setuptools import find_packages, setup

WORKBENCH = "gearcad.freecad_workbench"

setup(
    packages=find_packages(include=["gearcad", "gearcad.*"]) + [WORKBENCH, WORKBENCH + ".GearCAD"],
    package_dir={WORKBENCH: "freecad_workbench"},
    package_data={WORKBENCH: ["package.xml", "README.md"],
                  WORKBENCH + ".GearCAD": ["Resources/icons/*.svg"]},
)
