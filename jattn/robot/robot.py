"""Nico: one object for its body in the scene, its eyes and its learned arm (robot frame, m, rad).

Every stage that needs Nico builds a ``Robot`` from a scene (its ``world`` section: Nico's body,
hand marker and toys), the ``point`` section (its arm at rest, its eyes while reaching, how it
looks at the table, the controller) and, once it has learned one, the reach model; what Nico
does -- look, see its hand or a toy, reach or point with or without watching its hand, find and
track a face -- is a method here, written once. What else a method reads is its argument.
Nothing here reads the simulator's ground truth.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from jattn.config import BabbleConfig, GazeConfig, PointConfig, ToyConfig
from jattn.core.errors import InputError
from jattn.learning.forward_model import ForwardModel, model_from_arrays
from jattn.learning.reaching import ReachResult, reach
from jattn.perception.blobs import hue_of, may_show_as, to_hsv
from jattn.perception.camera import PinholeCamera
from jattn.perception.locate import Sighting, locate_ball
from jattn.robot.face import FaceTracker
from jattn.robot.gaze import look_at
from jattn.world.nico.model import Gaze
from jattn.world.scene import Scene

EYES = ("left", "right")
# A ball looked for where Nico expects it is searched in a window of each eye: the ball's
# expected image radius twice over, plus this margin, on each side of where it should be. A
# ball the window does not hold whole (not there, or cut by the window's edge) is searched
# for again in the whole images, so the window changes the cost, never what can be seen.
FOVEA_MARGIN_PX = 8


@dataclass(frozen=True)
class Arm:
    """The learned arm: its forward model and the joint range that model is valid in (rad)."""

    model: ForwardModel
    lower_rad: np.ndarray
    upper_rad: np.ndarray

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray]) -> Arm:
        """From a ``reach_model`` artifact's arrays."""
        return cls(model_from_arrays(arrays), arrays["joint_lower_rad"], arrays["joint_upper_rad"])


class Robot:
    """Nico in ``scene``. ``arm`` is needed to reach and point, not to babble or look."""

    def __init__(self, scene: Scene, point: PointConfig, arm: Arm | None = None):
        self.scene, self.point, self.arm = scene, point, arm
        self.world = scene.config  # its body, hand marker and toys
        self.rest_rad = np.radians(point.start_deg)  # the arm resting, bent, in front
        # Reaching and watching: eyes pitched down, the neck does the rest (``look_at``).
        self.base_gaze = Gaze().turned(eye_pitch=point.eye_pitch_deg)
        self.face = FaceTracker(scene, self.cameras)
        self._cameras: tuple[tuple, tuple[PinholeCamera, ...]] | None = None  # (eye views, their cameras)

    # --- looking and seeing ----------------------------------------------------------------

    def look(self, gaze: Gaze) -> None:
        """Turn the head and eyes; the face tracker's windows no longer apply."""
        self.scene.set_gaze(gaze)
        self.face.lose()

    def look_at(self, target_m: np.ndarray) -> Gaze:
        """Foveate a robot-frame point (neck yaw and pitch); returns the gaze."""
        self.face.lose()
        return look_at(self.scene, target_m, self.base_gaze)

    def babbling_looks(self, babble: BabbleConfig) -> list[tuple[PinholeCamera, PinholeCamera]]:
        """Look through babbling's looks in turn (``babble.gaze``, then ``search_gazes``); each
        look's cameras. The head stays at the last look -- which matters to anyone drawing arm
        poses next: whether a pose collides depends on where the head is."""
        looks = []
        for gaze in (babble.gaze, *babble.search_gazes):
            self.look(Gaze.of(gaze))
            looks.append(self.cameras())
        return looks

    def cameras(self) -> tuple[PinholeCamera, PinholeCamera]:
        """Both eyes' camera models as the head is turned now (left, right); made again only
        when the scene's eye views are (after the head turned)."""
        views = tuple(self.scene.eye_view(side) for side in EYES)
        if self._cameras is None or any(map(lambda was, now: was is not now, self._cameras[0], views)):
            self._cameras = (views, tuple(PinholeCamera.of_view(view) for view in views))
        left, right = self._cameras[1]
        return left, right

    def eyes_centre_m(self) -> np.ndarray:
        """Midway between the two eyes' focal points."""
        return np.mean([camera.centre_robot for camera in self.cameras()], axis=0)

    def eye_images(self) -> list[np.ndarray]:
        """What both eyes see now (left, right): RGB (H, W, 3) uint8."""
        return [self.scene.render_view(self.scene.eye_view(side)) for side in EYES]

    def see_balls(self, balls: dict[str, tuple[tuple[float, ...], float]],
                  images: list[np.ndarray] | None = None) -> dict[str, Sighting]:
        """Stereo vision looking, in one frame of both eyes, for balls (name: colour, radius m): in
        ``images`` (whole), else in what the eyes see now -- rendered only where something of
        the balls' colours can be (``Scene.sought_view``), which changes the cost, not the answer."""
        if images is not None:
            hsv = [to_hsv(image) for image in images]
            cameras = self.cameras()
        else:
            hues = [hue_of(rgb) for rgb, _ in balls.values()]
            views = [self.scene.sought_view(side, lambda rgb: any(may_show_as(rgb, hue) for hue in hues))
                     for side in EYES]
            if any(view is None for view in views):  # an eye in which no such colour can show
                return {name: Sighting(None, "out_of_view") for name in balls}
            hsv = [to_hsv(self.scene.render_view(view)) for view in views]
            cameras = tuple(PinholeCamera.of_view(view) for view in views)
        return {name: locate_ball((hsv[0], hsv[1]), cameras, hue_of(rgb), radius_m)
                for name, (rgb, radius_m) in balls.items()}

    def see_ball(self, rgb: tuple[float, ...], radius_m: float, near_m: np.ndarray | None = None) -> Sighting:
        """Stereo vision looking for a ball of this colour and size in both eyes' images; with
        ``near_m`` (where Nico expects it, robot frame) first in a window around it per eye."""
        if near_m is not None:
            sighting = self._see_ball_in_windows(rgb, radius_m, np.asarray(near_m, dtype=float))
            if sighting is not None:
                return sighting
        return self.see_balls({"ball": (rgb, radius_m)})["ball"]

    def _see_ball_in_windows(self, rgb: tuple[float, ...], radius_m: float,
                             near_m: np.ndarray) -> Sighting | None:
        """The ball located in each eye's window around ``near_m``, rendered through the same
        pinhole camera with its frustum cut to the window (``Scene.window_view``); None if a
        window does not show the whole ball (then the whole images are searched)."""
        hsv, cameras = [], []
        for side, camera in zip(EYES, self.cameras(), strict=True):
            uv, depth = camera.project(near_m)
            distance = float(np.linalg.norm(near_m - camera.centre_robot))
            if not (depth[0] > 0 and distance > radius_m and np.all(np.isfinite(uv))):
                return None
            focal = float(np.sqrt(camera.K[0, 0] * camera.K[1, 1]))
            half = int(np.ceil(2 * focal * radius_m / distance)) + FOVEA_MARGIN_PX
            size = (min(2 * half, camera.width_px), min(2 * half, camera.height_px))
            corner = tuple(int(np.clip(round(centre) - half, 0, full - side_px))
                           for centre, full, side_px in zip(uv[0], (camera.width_px, camera.height_px), size,
                                                            strict=True))
            view = self.scene.window_view(side, corner, size)
            hsv.append(to_hsv(self.scene.render_view(view)))
            cameras.append(PinholeCamera.of_view(view))
        sighting = locate_ball((hsv[0], hsv[1]), (cameras[0], cameras[1]), hue_of(rgb), radius_m)
        return sighting if sighting.seen else None

    def see_hand(self, images: list[np.ndarray] | None = None, near_m: np.ndarray | None = None) -> Sighting:
        """Where the eyes see Nico's own (configured) hand, as it is posed now (in ``images``,
        else rendered now; with ``near_m``, where Nico's forward model expects it, first in a
        window around that)."""
        marker, arm = self.world.hand_marker, self.world.arm
        rgb = marker.right_rgb if arm == "right" else marker.left_rgb
        if images is None and near_m is not None:
            return self.see_ball(rgb, marker.radius_m, near_m)
        return self.see_balls({"hand": (rgb, marker.radius_m)}, images)["hand"]

    def perceive_toys(self) -> list[np.ndarray]:
        """Each toy's position by stereo vision: found from a look at the table, refined foveated.

        Raises:
            InputError: a toy that Nico cannot see (a config problem: toys off the table or hidden).
        """
        positions = []
        for name, toy in self.world.toys.items():
            self.look(Gaze.of(self.point.table_gaze))
            first = self._see_toy(toy)
            if not first.seen:
                raise InputError(f"world.toys.{name}: Nico cannot see this toy ({first.reason}) when "
                                 "looking at the table (point.table_gaze); move it")
            self.look_at(first.position)
            second = self._see_toy(toy, first.position)
            positions.append((second if second.seen else first).position)
        return positions

    def locate_toy(self, index: int, near_m: np.ndarray) -> Sighting:
        """Look at toy ``index`` where it was last seen (``near_m``) and locate it by stereo."""
        self.look_at(near_m)
        return self._see_toy(list(self.world.toys.values())[index], near_m)

    def _see_toy(self, toy: ToyConfig, near_m: np.ndarray | None = None) -> Sighting:
        return self.see_ball(toy.rgb, toy.radius_m, near_m)

    # --- the arm ---------------------------------------------------------------------------

    def pose_arm(self, joint_angles_rad: np.ndarray) -> np.ndarray:
        """Put the arm there (clipped to the joint limits); returns the angles set."""
        return self.scene.set_arm(joint_angles_rad)

    def reach(self, target_m: np.ndarray, seeing: bool, start_rad: np.ndarray | None = None,
              paced: bool = True) -> ReachResult:
        """Reach for (beyond reach: point at) ``target_m`` with the learned arm, from rest unless
        ``start_rad``; ``seeing``: the hand estimate is the eyes' whenever they see it.
        ``paced``: each controller step is a frame of the scene's time (``Scene.frame``); not
        when the caller replays the trajectory frame by frame itself."""
        if self.arm is None:
            raise ValueError("this Robot has no learned arm to reach with")
        start = self.rest_rad if start_rad is None else start_rad
        return reach(self.arm.model, target_m, start, self.arm.lower_rad, self.arm.upper_rad,
                     self._mover(seeing, paced), self.point.controller)

    def _mover(self, seeing: bool, paced: bool) -> Callable[[np.ndarray], np.ndarray | None]:
        """The controller's ``move``: pose the arm, and return the hand if watched and seen."""
        def move(theta: np.ndarray) -> np.ndarray | None:
            self.scene.set_arm(theta)
            if paced:
                self.scene.frame()  # a controller step is one 10 Hz frame
            if not seeing:
                return None
            return self.see_hand(near_m=self.arm.model.predict(theta)[0]).position
        return move

    # --- a face ------------------------------------------------------------------------------

    def find_face(self, search_gaze: GazeConfig) -> np.ndarray | None:
        """Look where a person sits across the table (``search_gaze``: ``collect.face_search_gaze``),
        find the headset in the whole images and look at it; where it is (robot frame, m), or None."""
        self.look(Gaze.of(search_gaze))
        found = self.face.find()
        if found is not None:
            self.look_at(found)
        return found

    def track_head(self) -> np.ndarray:
        """This frame's face direction as Nico's tracker sees it (NaN: lost)."""
        return self.face.track()
