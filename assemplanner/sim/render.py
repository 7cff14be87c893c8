"""Pictures of a replay: pybullet's TinyRenderer (software, no GPU or display) into Pillow images."""

from __future__ import annotations

from assemplanner.sim.cell import Cell


def snapshot(cell: Cell, station: int, width: int = 480, height: int = 360):
    """The workstation `station` seen from the front-left, above its table, as a PIL RGB image."""
    from PIL import Image

    pb = cell.pb
    try:
        table = cell.station_box(station, "table")
        x, y, z = cell.pose(table.id)[0]
        target = (x, y + 0.1, 0.85)
    except Exception:  # no such station: look at the middle of the line
        target = (0.0, 0.0, 0.8)
    view = pb.computeViewMatrixFromYawPitchRoll(cameraTargetPosition=target, distance=1.3, yaw=-140, pitch=-40,
                                                roll=0, upAxisIndex=2)
    proj = pb.computeProjectionMatrixFOV(fov=55, aspect=width / height, nearVal=0.05, farVal=20.0)
    _, _, rgba, _, _ = pb.getCameraImage(width, height, view, proj, renderer=pb.ER_TINY_RENDERER,
                                         lightDirection=(1.0, -1.5, 3.0), shadow=0)
    import numpy as np

    pixels = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)
    return Image.fromarray(pixels[:, :, :3], "RGB")
