import numpy as np

from jattn.world.frames import ROBOT_ORIGIN_WORLD, robot_to_world, world_from_robot_matrix, world_to_robot


def test_robot_axes_are_right_down_forward():
    # Nico faces world +X with its left toward world +Y; world Z is up.
    origin = ROBOT_ORIGIN_WORLD
    np.testing.assert_allclose(world_to_robot(origin + [0, -1, 0]), [1, 0, 0], atol=1e-12)  # right
    np.testing.assert_allclose(world_to_robot(origin + [0, 0, -1]), [0, 1, 0], atol=1e-12)  # down
    np.testing.assert_allclose(world_to_robot(origin + [1, 0, 0]), [0, 0, 1], atol=1e-12)  # forward


def test_frame_is_right_handed_and_round_trips():
    transform = world_from_robot_matrix()
    assert np.isclose(np.linalg.det(transform[:3, :3]), 1.0)
    points = np.random.default_rng(0).normal(size=(10, 3))
    np.testing.assert_allclose(world_to_robot(robot_to_world(points)), points, atol=1e-12)
    homogeneous = np.hstack([points, np.ones((10, 1))]) @ transform.T
    np.testing.assert_allclose(homogeneous[:, :3], robot_to_world(points), atol=1e-12)
