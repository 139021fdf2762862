"""The table and the toys on it, built in a PyBullet client (robot frame in, world frame to PyBullet)."""

from __future__ import annotations

import numpy as np

from jattn.config import TableConfig, ToyConfig
from jattn.world.frames import robot_to_world
from jattn.world.nico import model as nico

TABLE_THICKNESS_M = 0.03


def add_table(p, client: int, table: TableConfig) -> int:
    """The table top, centred on Nico's midline; its body id."""
    centre = np.array([nico.INTERPUPILLARY_M / 2, table.top_y_m + TABLE_THICKNESS_M / 2,
                       table.near_edge_z_m + table.depth_m / 2])
    half = [table.depth_m / 2, table.width_m / 2, TABLE_THICKNESS_M / 2]  # world x, y, z
    shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    visual = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=(*table.rgb, 1.0),
                                 physicsClientId=client)
    return p.createMultiBody(0, shape, visual, robot_to_world(centre).tolist(), physicsClientId=client)


def add_toy(p, client: int, table: TableConfig, toy: ToyConfig) -> int:
    """A toy ball resting on the table top; its body id."""
    centre = np.array([toy.x_m, table.top_y_m - toy.radius_m, toy.z_m])
    visual = p.createVisualShape(p.GEOM_SPHERE, radius=toy.radius_m, rgbaColor=(*toy.rgb, 1.0),
                                 physicsClientId=client)
    shape = p.createCollisionShape(p.GEOM_SPHERE, radius=toy.radius_m, physicsClientId=client)
    return p.createMultiBody(0, shape, visual, robot_to_world(centre).tolist(), physicsClientId=client)
