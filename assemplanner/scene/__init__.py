"""Scene graphs: the physical cell (rooms, shelves, workstations, robots, stock) a plan runs in.

`model` holds the dataclasses, `rdf` the Turtle reader and writer, `layout` the deterministic
layout behind `scene generate` and the shipped valve cell, `importer` the paper's JSON layout.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Optional

from assemplanner.errors import InputError
from assemplanner.scene.model import Location, Scene, item_key  # noqa: F401  (the layer's API)

DEFAULT_SCENE = "valve_cell.ttl"


def packaged_scenes_dir() -> Path:
    """The shipped scenes: package data when installed, scenes/ in a source checkout."""
    package = Path(__file__).resolve().parents[1]
    for candidate in (package / "default_scenes", package.parent / "scenes"):
        if (candidate / DEFAULT_SCENE).is_file():
            return candidate
    raise InputError("the packaged scenes are missing; reinstall assemplanner", str(package / "default_scenes"))


def scene_path(scene: Optional[Path] = None, kb_dir: Optional[Path] = None) -> Path:
    """Which scene file the options name.

    `--scene FILE` (or $ASSEMPLANNER_SCENE) first; else, for a knowledge-base folder, the one
    Turtle file in `DIR/scenes/`; else the packaged valve cell (the default KB's line).
    """
    if scene is None and os.environ.get("ASSEMPLANNER_SCENE"):
        scene = Path(os.environ["ASSEMPLANNER_SCENE"])
    if scene is not None:
        return Path(scene)
    if kb_dir is None and os.environ.get("ASSEMPLANNER_KB"):
        kb_dir = Path(os.environ["ASSEMPLANNER_KB"])
    if kb_dir is not None:
        folder = Path(kb_dir) / "scenes"
        found = sorted(folder.glob("*.ttl")) if folder.is_dir() else []
        if len(found) == 1:
            return found[0]
        if not found:
            raise InputError(f"the knowledge base has no scene (put one Turtle file in {folder}, or pass --scene FILE; "
                             "`assemplanner scene generate` writes one)", "--scene")
        raise InputError(f"the knowledge base has {len(found)} scenes in {folder}; choose one with --scene", "--scene")
    return packaged_scenes_dir() / DEFAULT_SCENE


def load_scene(scene: Optional[Path] = None, kb_dir: Optional[Path] = None) -> Scene:
    from assemplanner.scene.rdf import read

    return read(scene_path(scene, kb_dir))
