"""Test helpers: what Nico's eyes see in a scene, without a whole Robot."""

from jattn.perception.camera import PinholeCamera
from jattn.world.scene import Scene
from jattn.world.views import EyeView


def camera_of(view: EyeView) -> PinholeCamera:
    return PinholeCamera.of_view(view)


def render_eyes(scene: Scene):
    """Both eyes' images and camera models as the head is turned now: ((left, right), (left, right))."""
    views = [scene.eye_view(side) for side in ("left", "right")]
    images = tuple(scene.render_view(view) for view in views)
    return images, tuple(camera_of(view) for view in views)
