"""The PyBullet scene: Nico at a table with six toys, posed kinematically, seen by its eyes.

One ``Scene`` owns one PyBullet client (DIRECT mode: no display, no GPU; or, with
``gui``, PyBullet's window, paced to real time by ``frame``) for the length of a
``with`` block. Positions it returns are in the robot frame
(m); images are what Nico's peripheral cameras see, through its camera sensor
(``world/sensor.py``). Ground-truth accessors are named ``true_*``: they exist for
scoring, never for learning.

The scene keeps the simulated time in 10 Hz frames (``frame``, ``advance``). The
sensor's noise is drawn from a generator of the frame (the scene's ``camera_seed`` and
the frame's number), in the order the frame's exposures are taken: so the noise of an
exposure depends on when it is taken, not on how many pixels were drawn before it --
``jattn video`` replays an episode without rendering those before it, and sees the
images the run saw.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from jattn.config import FoveaConfig, WorldConfig
from jattn.core.streams import camera_exposure
from jattn.core.timing import FRAME_S
from jattn.world import culling, furniture, sensor
from jattn.world.bullet import connect, disconnect
from jattn.world.caregiver import CaregiverBody
from jattn.world.frames import robot_to_world, world_to_robot
from jattn.world.nico import model as nico
from jattn.world.nico.model import Gaze
from jattn.world.views import EyeView, gl_matrix, padded, window_of

# Light from above, in front and to Nico's left (world frame); no specular term, so a toy's
# hue is the same over its whole surface and colour segmentation stays simple.
LIGHT_DIRECTION_WORLD = (0.4, 0.3, 1.0)
LIGHT = {"lightAmbientCoeff": 0.55, "lightDiffuseCoeff": 0.45, "lightSpecularCoeff": 0.0}
# The GUI's camera: from Nico's right, a little above, following the hand (and the caregiver).
GUI_CAMERA = {"cameraYaw": 0.0, "cameraPitch": -25.0}  # yaw 0: looking across Nico from its right
GUI_DISTANCE_M = {"arm": 0.9, "with caregiver": 1.5}
# Pixels a culled window keeps beyond the shapes' projected boxes (beyond the sensor's blur),
# so that a blob touches a window's edge only where that edge is the image's.
CULL_MARGIN_PX = 2


class Scene:
    """Nico, the table and the toys in one PyBullet client.

    Args:
        world: the ``world`` config section.
        gui: show the scene in PyBullet's window (``--gui``), each ``frame`` in real time.
        camera_seed: (run seed, purpose) of the camera sensor's noise; needed to render Nico's
            eyes when ``world.camera.noise`` is on.
    """

    def __init__(self, world: WorldConfig, gui: bool = False, camera_seed: tuple[int, str] | None = None):
        self.config, self.gui, self.camera_seed = world, gui, camera_seed
        self._p = None
        self._client: int | None = None
        self.caregiver: CaregiverBody | None = None
        self._next_frame_s = 0.0
        self.frames = 0  # simulated time, in 10 Hz frames
        self._exposures: tuple[int, np.random.Generator] | None = None  # (frame, its noise)
        self._eye_views: dict[str, EyeView] = {}  # as the head is turned now (``set_gaze`` clears)
        self._culler: culling.Culler | None = None  # the visual shapes (``sought_view``, ``render_her``)
        self._alone: int | None = None  # a client where she sits alone (``render_her``)
        self._arms_set: dict[str, np.ndarray] = {}  # each arm's angles as last set (rad)
        self._fovea: tuple[np.ndarray, int, int] | None = None  # foveal cameras: projection, size

    def __enter__(self) -> Scene:
        self._p, self._client = connect(self.gui)
        p = self._p
        marker_rgba = {"right": (*self.config.hand_marker.right_rgb, 1.0),
                       "left": (*self.config.hand_marker.left_rgb, 1.0)}
        urdf = nico.urdf_text(self.config.hand_marker.radius_m, marker_rgba)
        with tempfile.TemporaryDirectory(prefix="jattn-nico-") as folder:
            path = Path(folder) / "nico.urdf"
            path.write_text(urdf, encoding="utf-8")
            self.robot = p.loadURDF(str(path), useFixedBase=True, physicsClientId=self._client)
        self._joints: dict[str, int] = {}
        self._links: dict[str, int] = {}
        for index in range(p.getNumJoints(self.robot, physicsClientId=self._client)):
            info = p.getJointInfo(self.robot, index, physicsClientId=self._client)
            self._joints[info[1].decode()] = index
            self._links[info[12].decode()] = index
        self.table = furniture.add_table(p, self._client, self.config.table)
        self.toys = {name: furniture.add_toy(p, self._client, self.config.table, toy)
                     for name, toy in self.config.toys.items()}
        self.arm_specs = nico.arm_joints(self.config.arm)
        aspect = self.config.camera.width_px / self.config.camera.height_px
        cam = self.config.camera
        flat = p.computeProjectionMatrixFOV(cam.vfov_deg, aspect, cam.near_m, cam.far_m,
                                            physicsClientId=self._client)
        self._projection_gl = gl_matrix(flat)
        arm_links = {index for name, index in self._links.items() if name.split("_", 1)[0] in ("left", "right")
                     and not name.endswith("_eye")}
        nico_shapes = culling.shapes_of(p, self._client, [self.robot])
        self._culler = culling.Culler(p, self._client, self._projection_gl, cam.width_px, cam.height_px,
                                      sensor.margin_px(cam) + CULL_MARGIN_PX)
        self._culler.add("arms", [shape for shape in nico_shapes if shape.link in arm_links])
        self._culler.add("still", [*(shape for shape in nico_shapes if shape.link not in arm_links),
                                   *culling.shapes_of(p, self._client, [self.table, *self.toys.values()])])
        self.set_gaze(Gaze())
        return self

    def __exit__(self, *exc: object) -> None:
        for client in (self._alone, self._client):
            if client is not None:
                disconnect(self._p, client)
        self._client = self._alone = None

    # --- posing ---------------------------------------------------------------------------

    def set_arm(self, joint_angles: np.ndarray, side: str | None = None) -> np.ndarray:
        """Pose one arm (default: the configured one); returns the angles actually set (rad).

        ``resetJointState`` ignores joint limits, so every command is clipped here.
        """
        specs = nico.arm_joints(side or self.config.arm)
        angles = np.asarray(joint_angles, dtype=float)
        clipped = np.clip(angles, [s.lower_rad for s in specs], [s.upper_rad for s in specs])
        arm = side or self.config.arm
        if arm in self._arms_set and np.array_equal(self._arms_set[arm], clipped):
            return clipped  # held where it is (every frame of a point's hold): nothing moves
        self._arms_set[arm] = clipped.copy()
        self._culler.moved("arms")
        for spec, angle in zip(specs, clipped, strict=True):
            self._p.resetJointState(self.robot, self._joints[spec.name], float(angle),
                                    physicsClientId=self._client)
        return clipped

    def set_gaze(self, gaze: Gaze) -> None:
        """Pose the 7 head/eye joints (clipped to the limits)."""
        self._eye_views = {}  # the eyes move only with these joints (the arms hang off the torso)
        if self._culler is not None:
            self._culler.moved("still")
        for spec, degrees in zip(nico.HEAD_JOINTS, gaze.degrees, strict=True):
            angle = np.radians(degrees)
            angle = float(np.clip(angle, spec.lower_rad, spec.upper_rad))
            self._p.resetJointState(self.robot, self._joints[spec.name], angle,
                                    physicsClientId=self._client)

    def add_caregiver(self, head_centre_m: np.ndarray, fovea: FoveaConfig | None = None) -> CaregiverBody:
        """Seat the caregiver across the table (only the joint-attention phase has one); she sits
        in a client of her own too, posed with this one's (``render_her``). With ``fovea`` (the
        ``eyes.fovea`` section) her eyes are drawn and Nico's foveal cameras exist
        (``fovea_view``)."""
        _, self._alone = connect(False)
        self.caregiver = CaregiverBody(self._p, (self._client, self._alone), head_centre_m,
                                       eyes=fovea is not None)
        if fovea is not None:
            cam = self.config.camera
            flat = self._p.computeProjectionMatrixFOV(fovea.vfov_deg, fovea.width_px / fovea.height_px,
                                                      cam.near_m, cam.far_m, physicsClientId=self._client)
            self._fovea = (gl_matrix(flat), fovea.width_px, fovea.height_px)
        self._culler.add("hers", culling.shapes_of(self._p, self._client, self.caregiver.bodies(self._client)))
        return self.caregiver

    def move_toy(self, name: str, position_m: np.ndarray) -> None:
        """Put a toy's centre at a robot-frame position (m)."""
        self._culler.moved("still")
        self._p.resetBasePositionAndOrientation(self.toys[name], robot_to_world(position_m).tolist(),
                                                (0, 0, 0, 1), physicsClientId=self._client)

    @contextmanager
    def aside(self):
        """Time off the scene's clock: exposures within draw their noise from a clock of their
        own (named after now), and the clock stands where it was afterwards -- for what one
        mode of a stage does and the other does not (the statistical mode's calibration), so
        that the noise of everything else is the same in both."""
        saved = self.frames, self._exposures, self.camera_seed
        if self.camera_seed is not None:
            self.camera_seed = (self.camera_seed[0], f"{self.camera_seed[1]}/aside-{self.frames}")
        self.frames, self._exposures = 0, None
        try:
            yield
        finally:
            self.frames, self._exposures, self.camera_seed = saved

    def advance(self, frames: int) -> None:
        """``frames`` 10 Hz frames of simulated time have passed, none of them shown."""
        self.frames += frames

    def frame(self) -> None:
        """One 10 Hz frame of simulated time has passed. In the GUI: wait for the wall clock to
        catch up, and turn the window's camera to the hand (and the caregiver, when seated);
        headless, the simulation runs as fast as it can."""
        self.frames += 1
        if not self.gui:
            return
        hand = self.true_hand_position()
        if self.caregiver is None:
            target, distance = hand, GUI_DISTANCE_M["arm"]
        else:
            target, distance = (hand + self.caregiver.head_centre_m) / 2, GUI_DISTANCE_M["with caregiver"]
        self._p.resetDebugVisualizerCamera(cameraDistance=distance,
                                           cameraTargetPosition=robot_to_world(target).tolist(),
                                           physicsClientId=self._client, **GUI_CAMERA)
        now = time.monotonic()
        if self._next_frame_s > now:
            time.sleep(self._next_frame_s - now)
        self._next_frame_s = max(now, self._next_frame_s) + FRAME_S

    # --- seeing ----------------------------------------------------------------------------

    def eye_view(self, side: str) -> EyeView:
        """The current view of the ``"left"`` or ``"right"`` eye camera.

        The camera sits at the eye's centre and looks along the eye link's +X;
        its pose follows the head and eye joints (computed once per gaze: tracking asks for it
        several times a frame).
        """
        if side in self._eye_views:
            return self._eye_views[side]
        state = self._p.getLinkState(self.robot, self._links[f"{side}_eye"],
                                     computeForwardKinematics=True, physicsClientId=self._client)
        position = np.array(state[4])
        axes = np.array(self._p.getMatrixFromQuaternion(state[5])).reshape(3, 3)
        # Camera axes (OpenCV): x = link -Y (right), y = link -Z (down), z = link +X (forward).
        rows = np.stack([-axes[:, 1], -axes[:, 2], axes[:, 0]])
        cv_from_world = np.eye(4)
        cv_from_world[:3, :3] = rows
        cv_from_world[:3, 3] = -rows @ position
        view_gl = np.diag([1.0, -1.0, -1.0, 1.0]) @ cv_from_world
        self._eye_views[side] = EyeView(view_gl, self._projection_gl, self.config.camera.width_px,
                                        self.config.camera.height_px)
        return self._eye_views[side]

    def render(self, view_gl: np.ndarray, projection_gl: np.ndarray, width_px: int,
               height_px: int, client: int | None = None) -> np.ndarray:
        """RGB image (H, W, 3) uint8 with TinyRenderer (of the scene's client, or ``client``); rows
        from the top."""
        p = self._p
        _, _, rgba, _, _ = p.getCameraImage(
            width_px, height_px,
            viewMatrix=view_gl.T.reshape(-1).tolist(),
            projectionMatrix=projection_gl.T.reshape(-1).tolist(),
            renderer=p.ER_TINY_RENDERER, shadow=0, lightDirection=LIGHT_DIRECTION_WORLD,
            flags=p.ER_NO_SEGMENTATION_MASK, physicsClientId=self._client if client is None else client,
            **LIGHT,
        )
        return np.asarray(rgba, dtype=np.uint8).reshape(height_px, width_px, 4)[:, :, :3].copy()

    def window_view(self, side: str, corner_uv: tuple[int, int], size_px: tuple[int, int]) -> EyeView:
        """The part of an eye's image with top-left pixel ``corner_uv`` and ``size_px`` (w, h).

        An off-axis projection renders just that window, pixel for pixel what cropping the
        full image would give, at a fraction of the cost (for tracking a face at 10 Hz).
        """
        return window_of(self.eye_view(side), corner_uv, size_px)

    def fovea_view(self, side: str, corner_uv: tuple[int, int], size_px: tuple[int, int]) -> EyeView:
        """A window of the foveal camera beside eye ``side``: the same pinhole model at the
        peripheral camera's place and orientation (a foveal camera mounted beside it, parallel,
        a few millimetres away: its parallax at her ~1 m is left out), with the ``eyes.fovea``
        field of view and resolution."""
        if self._fovea is None:
            raise ValueError("this scene has no foveal cameras: add_caregiver(..., fovea=...)")
        projection, width, height = self._fovea
        full = self.eye_view(side)
        return window_of(EyeView(full.view_gl, projection, width, height), corner_uv, size_px)

    @property
    def fovea_size_px(self) -> tuple[int, int]:
        """The foveal cameras' whole image (w, h)."""
        if self._fovea is None:
            raise ValueError("this scene has no foveal cameras: add_caregiver(..., fovea=...)")
        return self._fovea[1], self._fovea[2]

    def render_fovea(self, view: EyeView) -> np.ndarray:
        """``render_view`` of a foveal window, in her client alone when nothing else can reach it
        (the window's rays checked against the others' boxes in the peripheral image, which holds
        the same rays), else in the scene's."""
        projection, full_w, full_h = self._fovea
        cam = self.config.camera
        # Pixels from the centre, foveal -> peripheral: the ratio of the two focal lengths.
        scale = (self._projection_gl[1, 1] * cam.height_px) / (projection[1, 1] * full_h)
        (u0, v0), (w, h) = view.corner_uv, (view.width_px, view.height_px)
        left, top = cam.width_px / 2 + (u0 - full_w / 2) * scale, cam.height_px / 2 + (v0 - full_h / 2) * scale
        window = (int(np.floor(left)) - 1, int(np.floor(top)) - 1, int(np.ceil(left + w * scale)) + 1,
                  int(np.ceil(top + h * scale)) + 1)
        reached = self._alone is None or self._culler.reached_by_others(view.view_gl, window)
        return self.render_view(view, self._client if reached else self._alone)

    def render_view(self, view: EyeView, client: int | None = None) -> np.ndarray:
        """What one eye (or a window of it) sees now, through the camera sensor: RGB (H, W, 3)
        uint8."""
        margin = sensor.margin_px(self.config.camera)
        wide = padded(view, margin)
        rendered = self.render(wide.view_gl, wide.projection_gl, wide.width_px, wide.height_px, client)
        return sensor.expose(rendered, self.config.camera, self._noise())

    def sought_view(self, side: str, accepts: Callable[[tuple[float, float, float]], bool]) -> EyeView | None:
        """The window of an eye's image holding every pixel that a visual shape of a colour
        ``accepts`` can reach, the sensor's blur included (``world/culling``); None when no such
        shape is in view. A search of it finds what a search of the whole image finds."""
        full = self.eye_view(side)
        box = self._culler.sought_box(full.view_gl, accepts)
        if box is None:
            return None
        return self.window_view(side, box[:2], (box[2] - box[0], box[3] - box[1]))

    def render_her(self, view: EyeView) -> np.ndarray:
        """``render_view`` of a window of an eye's image in her client alone when nothing but her
        can reach it (fewer shapes: a cheaper render, the same pixels), else in the scene's."""
        if self._alone is None:
            return self.render_view(view)
        (u0, v0), (w, h) = view.corner_uv, (view.width_px, view.height_px)
        reached = self._culler.reached_by_others(view.view_gl, (u0, v0, u0 + w, v0 + h))
        return self.render_view(view, self._client if reached else self._alone)

    def _noise(self) -> np.random.Generator | None:
        """The generator of this frame's exposures (None when the sensor is off)."""
        if not sensor.sensor_on(self.config.camera):
            return None
        if self.camera_seed is None:
            raise ValueError("world.camera.noise is on: this Scene needs a camera_seed to expose Nico's eyes")
        if self._exposures is None or self._exposures[0] != self.frames:
            self._exposures = (self.frames, camera_exposure(self.camera_seed, self.frames))
        return self._exposures[1]

    def observer_image(self, eye_robot: tuple[float, ...], target_robot: tuple[float, ...],
                       width_px: int, height_px: int, vfov_deg: float = 50.0) -> np.ndarray:
        """A render from an observer's viewpoint (robot-frame eye and target points)."""
        p = self._p
        eye, target = robot_to_world(np.array(eye_robot)), robot_to_world(np.array(target_robot))
        view = p.computeViewMatrix(eye.tolist(), target.tolist(), [0, 0, 1],
                                   physicsClientId=self._client)
        proj = p.computeProjectionMatrixFOV(vfov_deg, width_px / height_px, 0.02, 5.0,
                                            physicsClientId=self._client)
        return self.render(gl_matrix(view), gl_matrix(proj), width_px, height_px)

    # --- ground truth, for scoring only ----------------------------------------------------

    def true_hand_position(self, side: str | None = None) -> np.ndarray:
        """Centre of the hand marker in the robot frame (m). Scoring only."""
        link = self._links[f"{side or self.config.arm}_hand_marker"]
        state = self._p.getLinkState(self.robot, link, computeForwardKinematics=True,
                                     physicsClientId=self._client)
        return world_to_robot(np.array(state[4]))

    def true_toy_positions(self) -> dict[str, np.ndarray]:
        """Toy centres in the robot frame (m). Scoring only."""
        return {name: world_to_robot(np.array(
            self._p.getBasePositionAndOrientation(body, physicsClientId=self._client)[0]))
            for name, body in self.toys.items()}

    def true_link_position(self, link_name: str) -> np.ndarray:
        """Origin of any Nico link in the robot frame (m). Scoring and tests only."""
        state = self._p.getLinkState(self.robot, self._links[link_name],
                                     computeForwardKinematics=True, physicsClientId=self._client)
        return world_to_robot(np.array(state[4]))

    def ik_peer(self, target_m: np.ndarray, iterations: int) -> np.ndarray:
        """PyBullet's own IK on the true kinematics for the hand centre; the arm's 6 angles (rad).

        A peer to compare the learned controller with, never used by it. The result is
        clipped to the joint limits (PyBullet's damped least squares may overshoot them).
        """
        p, link = self._p, self._links[f"{self.config.arm}_hand_marker"]
        movable = [index for index in range(p.getNumJoints(self.robot, physicsClientId=self._client))
                   if p.getJointInfo(self.robot, index, physicsClientId=self._client)[2] != p.JOINT_FIXED]
        solution = p.calculateInverseKinematics(
            self.robot, link, robot_to_world(np.asarray(target_m)).tolist(),
            maxNumIterations=iterations, residualThreshold=1e-6, physicsClientId=self._client)
        by_joint = dict(zip(movable, solution, strict=True))
        return np.array([by_joint[self._joints[spec.name]] for spec in self.arm_specs])

    def arm_collides(self, side: str | None = None) -> bool:
        """Whether the posed arm's forearm or hand penetrates the table, torso or head."""
        p, arm = self._p, side or self.config.arm
        movers = [self._links[f"{arm}_{name}"] for name in ("forearm", "hand")]
        body = [-1, self._links["head"]]  # -1: the torso (base link)
        for link in movers:
            if p.getClosestPoints(self.robot, self.table, 0.0, linkIndexA=link,
                                  physicsClientId=self._client):
                return True
            for other in body:
                if p.getClosestPoints(self.robot, self.robot, 0.0, linkIndexA=link,
                                      linkIndexB=other, physicsClientId=self._client):
                    return True
        return False
