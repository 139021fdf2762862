"""``jattn video``: episodes of a run filmed as MP4 (and GIF) -- Fig. 4 as it unfolds.

A robot-led episode of the run's ``headpose`` artifact is filmed by walking collect-headpose's
session again (``episodes/session.visit``: same config, seed and reach model, so the same
draws) up to it -- the episodes before it without rendering her head (``track=False``),
quickly -- and re-running it with a watcher. The replay is checked against the artifact:
every tracked head pose of the filmed episode must equal the recorded one, bit for bit,
or the video is refused (the world it would show is not the one the numbers came from).

Each frame (10 per simulated second, as the system runs): an observer's view of Nico and
the caregiver (the simulator's picture), Nico's two eye images with what its vision found
(the toys where its survey put them, the one it points at ringed; its hand where stereo
finds it in these images -- not used by the point, which runs without visual feedback;
the face tracker's window in each eye, the headset markers found in it and the fitted head
direction as an arrow), and her head speed as Fig. 4 draws it, with the arm's start and
stop, the moment the sample is taken and the estimated still point.

``closed_loop``: after it, one caregiver-led trial with the same caregiver (her seat,
her network from ``rbfn``): she looks at a toy of her choosing, Nico tracks her until
her head settles, reads the toy through her network, looks at it and points. The trial's
toy and her response are drawn from a generator of the video's own
(``video/closed-loop/<subject>``): a fresh trial in the same world, not one of
``evaluate``'s. Only rendered-perception runs of the paper's protocol can be filmed.

Here: choosing the episodes, the replay and its check, what the camera shoots, the closed-loop
trial. ``video_compose`` lays each shot out with the speed strip and caption (drawn by
``video_frames``); ``video_film`` writes the MP4, GIF and still.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import numpy as np

from jattn.artifacts.rbfn import MIXED
from jattn.artifacts.store import Artifact
from jattn.config import Config
from jattn.core.errors import InputError
from jattn.core.progress import Progress, no_progress
from jattn.core.streams import closed_loop_film
from jattn.core.timing import FRAME_S
from jattn.episodes.audience import engage
from jattn.episodes.robot_led import Episode, point_for
from jattn.episodes.session import visit
from jattn.evaluation.closed_loop import trial
from jattn.figures import video_frames as draw
from jattn.figures.social_delay import typical_episode
from jattn.figures.video_compose import Shot, compose, episode_frames
from jattn.figures.video_film import Film, check_out
from jattn.learning.attention import networks_from_arrays
from jattn.learning.rbfn import RBFNetworkRegressor
from jattn.perception.locate import Sighting
from jattn.robot.robot import EYES, Arm, Robot
from jattn.world import subjects as behaviour
from jattn.world.scene import Scene

OBSERVER_VFOV_DEG = 50.0
CLOSED_LOOP_HOLD_S = 2.0  # the point is held this long at the end of the trial


@dataclass
class Camera:
    """Films what Nico and an observer see, frame by frame (a ``robot_led.Watcher``)."""

    config: Config
    toys_m: np.ndarray  # where Nico's survey put the toys
    chosen: int  # the toy Nico points at (ringed)
    chosen_label: str
    shots: list[Shot] = field(default_factory=list)
    tracked: list[np.ndarray] = field(default_factory=list)  # her head as Nico tracked it, per frame
    toy_look: tuple[np.ndarray, np.ndarray] | None = None  # the eyes while Nico locates the toy

    @property
    def names(self) -> list[str]:
        return list(self.config.world.toys)

    def sighted(self, robot: Robot, toy: int, sighting: Sighting) -> None:
        images = robot.eye_images()
        for image, camera in zip(images, robot.cameras(), strict=True):
            if sighting.seen:  # where stereo vision located it now: the position Nico records
                draw.draw_toys(image, camera, self.toys_m, self.names, None, "")
                draw.draw_ball(image, camera, sighting.position, "located: recorded", draw.RED)
            else:
                draw.draw_toys(image, camera, self.toys_m, self.names, toy, "not seen: as surveyed")
        self.toy_look = (draw.label_panel(images[0], "Nico's left eye: locating the toy"),
                         draw.label_panel(images[1], "right eye"))

    def frame(self, robot: Robot, frame: int, watching: bool, tracked: np.ndarray) -> None:
        self.tracked.append(np.array(tracked))
        if watching or self.toy_look is None:
            self.shoot(robot, "watching her")
        else:
            self.shots.append(Shot(self.observer(robot), *self.toy_look))

    def shoot(self, robot: Robot, doing: str) -> None:
        """This frame: the observer's view and both eyes, Nico ``doing`` something."""
        self.shots.append(Shot(self.observer(robot), *self.eyes(robot, doing)))

    def observer(self, robot: Robot) -> np.ndarray:
        render = self.config.render
        image = robot.scene.observer_image(render.video_eye_m, render.video_target_m, render.width_px,
                                           render.height_px, OBSERVER_VFOV_DEG)
        return draw.label_panel(image, "observer (the simulator's picture)")

    def eyes(self, robot: Robot, doing: str) -> tuple[np.ndarray, np.ndarray]:
        """Both eyes now, with the toys, the hand where stereo finds it and the tracker's looks."""
        images = robot.eye_images()
        hand = robot.see_hand(images)  # in the very images shown
        for side, image, camera in zip(EYES, images, robot.cameras(), strict=True):
            draw.draw_look(image, camera, robot.face.looks.get(side))
            draw.draw_toys(image, camera, self.toys_m, self.names, self.chosen, self.chosen_label)
            draw.draw_ball(image, camera, hand.position, "hand", draw.BLUE)
        return (draw.label_panel(images[0], f"Nico's left eye: {doing}"),
                draw.label_panel(images[1], "right eye"))


def episodes_to_film(arrays: dict[str, np.ndarray], toy_names: list[str], episode: int | None,
                     subject: str | None, toy: str | None) -> list[int]:
    """Which episodes: ``episode``; else the first of ``subject`` at ``toy`` (either alone: the
    first of hers, or the first at that toy); else one per caregiver style -- the first
    caregiver of each style, her episode that Fig. 4 shows (true delay nearest her median)."""
    names = [str(name) for name in arrays["subject_names"]]
    count = len(arrays["subject"])
    if episode is not None:
        if not 0 <= episode < count:
            raise InputError(f"--episode {episode}: the run has episodes 0-{count - 1}")
        return [episode]
    if subject is None and toy is None:
        firsts: dict[str, int] = {}
        for k, style in enumerate(arrays["subject_style"]):
            firsts.setdefault(str(style), k)
        return sorted(typical_episode(arrays, k) for k in firsts.values())
    chosen = np.ones(count, dtype=bool)
    if subject is not None:
        if subject not in names:
            raise InputError(f"--subject {subject!r}: the run has {', '.join(names)}")
        chosen &= arrays["subject"] == names.index(subject)
    if toy is not None:
        if toy not in toy_names:
            raise InputError(f"--toy {toy!r}: the toys are {', '.join(toy_names)}")
        chosen &= arrays["intended_toy"] == toy_names.index(toy)
    if not chosen.any():
        raise InputError(f"no episode of {subject!r} at toy {toy!r} in this run")
    return [int(np.flatnonzero(chosen)[0])]


def film(config: Config, run_dir: Path, headpose: Artifact, reach_model: Artifact, rbfn: Artifact | None,
         episodes: list[int], out: Path | None, gif: bool, gui: bool = False, still_s: float | None = None,
         progress: Progress = no_progress, say: Callable[[str], None] = lambda _: None) -> list[Path]:
    """Film ``episodes`` of the run (``rbfn``: and a closed-loop trial after each); the files."""
    arrays = headpose.arrays
    settings = config.collect
    if headpose.metrics.get("source") == "file":
        raise InputError(f"{run_dir / 'headpose.npz'} was imported from a file: there is no simulated "
                         "episode to film")
    if settings.perception != "rendered":
        raise InputError(f"{run_dir / 'headpose.npz'} was collected with collect.perception="
                         f"{settings.perception}: its head poses were drawn from a model, not seen in "
                         "images; film a run collected with rendered perception")
    if settings.toy_choice != "uniform" or settings.stop != "fixed":
        raise InputError("collect.toy_choice/collect.stop: a run whose toys Nico chose from its own samples "
                         "can only be replayed by tracking every episode before; film a run of the paper's "
                         "protocol (uniform, fixed)")
    if out is not None:
        check_out(out)
        if len(episodes) != 1:
            raise InputError("--out names one file: choose one episode (--episode, or --subject/--toy)")
    names = [str(name) for name in arrays["subject_names"]]
    toy_names = list(config.world.toys)
    folder = run_dir / "videos"
    films = {k: Film(out or folder / f"{names[arrays['subject'][k]]}_episode{k}.mp4", gif, still_s)
             for k in episodes}
    subjects: dict[int, int] = {}

    def filmed(k: int, camera: Camera, episode: Episode) -> None:
        """Checked, and into its film at once: only one episode's pictures are held at a time."""
        _check_replay(run_dir, arrays, k, episode)
        name = names[episode.subject]
        style = str(arrays["subject_style"][episode.subject])
        caption = (f"{name} (style {style}), episode {k}: Nico points at {toy_names[episode.toy]}; "
                   f"she looks at {toy_names[episode.attended]}")
        for frame in episode_frames(camera.shots, episode, float(arrays["extraction_s"][k]), caption, config):
            films[k].add(frame)
        subjects[k] = episode.subject
        say(f"filmed episode {k} ({name}, {films[k].frames} frames)")

    try:
        _replay(config, reach_model, arrays, episodes, filmed, gui, progress)
        if rbfn is not None:
            networks = networks_from_arrays(rbfn.arrays)
            for k, index in subjects.items():
                _closed_loop(config, arrays, reach_model, networks, index, films[k], gui)
        written = [path for k in episodes for path in films[k].close()]
    except BaseException:
        for item in films.values():
            item.discard()
        raise
    return written


class _Filmed(Exception):
    """Raised through the session once the last wanted episode is filmed: nothing more to do."""


def _replay(config: Config, reach_model: Artifact, arrays: dict[str, np.ndarray], wanted: list[int],
            filmed: Callable[[int, Camera, Episode], None], gui: bool, progress: Progress) -> None:
    """Walk the session to each wanted episode and film it, handing each to ``filmed`` as it ends."""
    names = [str(name) for name in arrays["subject_names"]]
    only = [name for name in names if name in config.caregiver.subjects]
    perceived = arrays["toy_perceived_m"]
    done = [0]
    last = max(wanted)

    def point(*args, **kwargs) -> Episode:
        k = done[0]
        done[0] += 1
        progress(done[0], last + 1)
        if k not in wanted:
            return point_for(*args, track=False, **kwargs)
        toy = int(arrays["intended_toy"][k])
        camera = Camera(config, perceived, toy, "Nico points here")
        episode = point_for(*args, watcher=camera, **kwargs)
        filmed(k, camera, episode)
        if k == last:
            raise _Filmed
        return episode

    with contextlib.suppress(_Filmed):  # the session ends at the last filmed episode
        visit(config, reach_model.arrays, only or None, point=point, gui=gui)


def _check_replay(run_dir: Path, arrays: dict[str, np.ndarray], k: int, episode: Episode) -> None:
    frames = slice(arrays["frame_start"][k], arrays["frame_start"][k + 1])
    if not (episode.toy == arrays["intended_toy"][k]
            and np.array_equal(episode.tracked, arrays["tracked_head_pose"][frames], equal_nan=True)):
        raise InputError(f"{run_dir / 'headpose.npz'}: episode {k} does not replay as it was recorded (the "
                         "code or the renderer changed since collect-headpose ran); run jattn collect-headpose "
                         "again, then film")


def _loop_phase(now_s: float, watched: int, verdict: str, config: Config) -> str:
    onset = config.evaluate.closed_loop_onset_s
    if now_s < onset:
        return "she looks at Nico; Nico tracks her head"
    if now_s < watched * FRAME_S:
        return "she turns to a toy of her choosing; Nico waits for her head to settle"
    return f"her settled head pose -> her network -> {verdict}; Nico looks at it and points"


def _closed_loop(config: Config, arrays: dict[str, np.ndarray], reach_model: Artifact,
                 networks: dict[str, RBFNetworkRegressor], index: int, film: Film, gui: bool) -> None:
    """One closed-loop trial with caregiver ``index``, into ``film``. In a scene of its own: where
    Nico last looked would otherwise change how it finds her face, and so the trial, with
    which other caregivers were filmed before her."""
    name = str(arrays["subject_names"][index])
    perceived, true = arrays["toy_perceived_m"], arrays["toy_true_m"]
    toy_names = list(config.world.toys)
    camera = Camera(config, perceived, -1, "")
    rng, camera_seed = closed_loop_film(config.run.seed, name)
    with Scene(config.world, gui=gui, camera_seed=camera_seed) as scene:
        robot = Robot(scene, config.point, Arm.from_arrays(reach_model.arrays))
        shoulder = scene.true_link_position(f"{config.world.arm}_shoulder_link")
        person = scene.add_caregiver(np.asarray(config.caregiver.head_centre_m))
        audience = engage(robot, person, arrays["subject_seat_m"][index], config.collect,
                          behaviour.subject_from_arrays(arrays, index), index)
        outcome, point = trial(robot, audience, (networks[name], networks[MIXED]), perceived, true, shoulder,
                               config, rng, camera)
        if point is not None:  # Nico looks at the toy it read and points at it
            robot.look_at(perceived[outcome.selected])
            camera.chosen, camera.chosen_label = outcome.selected, "Nico reads: this toy"
            for pose in [*point.joint_angles, *[point.joint_angles[-1]] * int(CLOSED_LOOP_HOLD_S / FRAME_S)]:
                robot.pose_arm(pose)
                camera.shoot(robot, "looking where she looks")
                scene.frame()
    watched = len(camera.tracked)  # the frames Nico watched her
    verdict = ("" if point is None else f"{toy_names[outcome.selected]} "
               f"({'right' if outcome.selected == outcome.looked_at else 'wrong'})")
    caption = (f"{name}, closed loop: she looks at {toy_names[outcome.looked_at]} of her own accord"
               + ("; her head never settled: Nico gives up" if point is None else ""))
    times = np.arange(len(camera.shots)) * FRAME_S
    tracked = np.full((len(times), 3), np.nan)  # Nico stops tracking once it has read her
    tracked[:watched] = camera.tracked
    onset = config.evaluate.closed_loop_onset_s
    markers = [draw.Marker(onset, "she decides", draw.GREEN)]
    if np.isfinite(outcome.settle_s):
        markers.append(draw.Marker(onset + outcome.settle_s, "Nico reads her", draw.RED))
    for frame in compose(camera.shots, times, tracked, markers, caption,
                          partial(_loop_phase, watched=watched, verdict=verdict, config=config), config):
        film.add(frame)
