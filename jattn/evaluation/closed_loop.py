"""Closed-loop joint attention (end of paper III-B): Nico looks where the caregiver looks.

Per trial: the caregiver, seated as when Nico collected her samples, turns to a toy
of her own choosing -- the same head model as her responses to Nico's points
(``world/subjects.plan_response``), started ``closed_loop_onset_s`` into the trial.
Nico tracks her head at 10 Hz from the rendered images until it settles
(``social_delay.settled_pose``) or ``closed_loop_watch_s`` runs out, puts the settled
pose through her network, takes the nearest perceived toy, foveates it and points at
it (model only, as when collecting). Success: that toy is the one she looked at.
How well Nico's head centres the toy and whether an observer would read the point
as that toy are scored with the simulator, beside it. Each caregiver's trials run in a
scene of her own, so caregivers run in parallel processes with the same trials.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from joblib import Parallel, delayed

from jattn.artifacts.headpose import input_suffix, ray_point, toy_plane_y
from jattn.artifacts.rbfn import MIXED
from jattn.config import Config
from jattn.core.cores import Leased
from jattn.core.geometry import angle_deg
from jattn.core.progress import Progress, no_progress
from jattn.core.streams import closed_loop_trials
from jattn.episodes.audience import Audience, engage
from jattn.episodes.caregiver_led import watch_her
from jattn.episodes.robot_led import Watcher
from jattn.learning.attention import nearest_toy
from jattn.learning.rbfn import RBFNetworkRegressor
from jattn.learning.reaching import ReachResult
from jattn.robot.robot import Arm, Robot
from jattn.world import subjects as behaviour
from jattn.world.nico.model import INTERPUPILLARY_M
from jattn.world.scene import Scene


@dataclass(frozen=True)
class Trial:
    subject: int
    looked_at: int  # the caregiver's toy
    selected: int  # -1: her head never settled
    selected_mixed: int  # what the mixed network would have selected from the same pose
    pointed: int  # the toy an observer reads from Nico's arm (-1: no point)
    settle_s: float  # from her decision to Nico's reading (NaN: never)
    pose: np.ndarray  # the settled pose Nico used (NaN if none)
    true_pose: np.ndarray  # her true head direction then
    foveation_deg: float  # how far from straight ahead the selected toy ended up
    # With her eyes read: what her own network of each other input selected (-1: Nico could not
    # read that input when her head settled). Nico points at the head network's choice.
    selected_by_input: dict[str, int] = field(default_factory=dict)


def run(config: Config, arrays: dict[str, np.ndarray], networks: dict[str, RBFNetworkRegressor],
        reach_model_arrays: dict[str, np.ndarray], trials_per_subject: int, jobs: int = 1,
        progress: Progress = no_progress,
        input_networks: dict[str, dict[str, RBFNetworkRegressor]] | None = None) -> list[Trial]:
    """``trials_per_subject`` trials with each subject of a headpose artifact's ``arrays``,
    subject k answered by ``networks[name_k]`` (and, beside it, by ``networks[MIXED]``; with her
    eyes read, by ``input_networks[input][name_k]`` too). Each subject sits in a scene of her own
    with generators of her own (``core/streams.closed_loop_trials``), so subjects run in ``jobs``
    processes with the same trials as in one."""
    names = [str(name) for name in arrays["subject_names"]]
    trials: list[Trial] = []
    runs = Parallel(n_jobs=jobs, return_as="generator")(
        delayed(Leased(_subject_trials))(config, arrays, (networks[name], networks[MIXED]), reach_model_arrays,
                                         k, trials_per_subject,
                                         {kind: nets[name] for kind, nets in (input_networks or {}).items()})
        for k, name in enumerate(names))
    for done in runs:
        trials += done
        progress(len(trials), trials_per_subject * len(names))
    return trials


def _subject_trials(config: Config, arrays: dict[str, np.ndarray],
                    networks: tuple[RBFNetworkRegressor, RBFNetworkRegressor],
                    reach_model_arrays: dict[str, np.ndarray], k: int, count: int,
                    input_networks: dict[str, RBFNetworkRegressor] | None = None) -> list[Trial]:
    """Subject ``k``'s trials, in a scene of her own."""
    rng, camera_seed = closed_loop_trials(config.run.seed, k)
    with Scene(config.world, camera_seed=camera_seed) as scene:
        robot = Robot(scene, config.point, Arm.from_arrays(reach_model_arrays))
        shoulder = scene.true_link_position(f"{config.world.arm}_shoulder_link")
        person = scene.add_caregiver(np.asarray(config.caregiver.head_centre_m),
                                     fovea=config.eyes.fovea if input_networks else None)
        subject = behaviour.subject_from_arrays(arrays, k)
        audience = engage(robot, person, arrays["subject_seat_m"][k], config.collect, subject, k)
        return [trial(robot, audience, networks, arrays["toy_perceived_m"], arrays["toy_true_m"], shoulder,
                      config, rng, input_networks=input_networks)[0] for _ in range(count)]


def trial(robot: Robot, audience: Audience, networks: tuple[RBFNetworkRegressor, RBFNetworkRegressor],
          toys_perceived: np.ndarray, toys_true: np.ndarray, shoulder_m: np.ndarray, config: Config,
          rng: np.random.Generator, watcher: Watcher | None = None,
          input_networks: dict[str, RBFNetworkRegressor] | None = None) -> tuple[Trial, ReachResult | None]:
    """One trial with the subject of ``audience`` (``networks``: hers, then the mixed one); the
    trial and Nico's point (None if her head never settled). ``watcher`` is shown Nico watching her."""
    k = audience.index
    robot.pose_arm(robot.rest_rad)
    toy = int(rng.integers(len(toys_true)))
    seen = watch_her(robot, audience, toys_true[toy], config.evaluate, config.caregiver, rng, watcher)
    if seen.pose is None:
        robot.look_at(audience.face_m)
        return Trial(k, toy, -1, -1, -1, np.nan, np.full(3, np.nan), seen.true_pose, np.nan,
                     dict.fromkeys(input_networks or {}, -1)), None
    selected, selected_mixed = (int(nearest_toy(network.predict(seen.pose[None]), toys_perceived)[0])
                                for network in networks)
    by_input = {kind: _select(network, _input_of(kind, seen, toys_perceived), toys_perceived)
                for kind, network in (input_networks or {}).items()}
    foveation = _foveate(robot, toys_perceived[selected], toys_true[selected])
    point = robot.reach(toys_perceived[selected], seeing=False)
    pointed = behaviour.observed_toy(shoulder_m, robot.scene.true_hand_position(), toys_true)
    robot.look_at(audience.face_m)  # back to her face (found in its images again)
    return Trial(k, toy, selected, selected_mixed, pointed, seen.settle_s, seen.pose, seen.true_pose,
                 foveation, by_input), point


def _input_of(kind: str, seen, toys_perceived: np.ndarray) -> np.ndarray | None:
    """What the network of input ``kind`` reads of a settled watch (None: Nico could not read it)."""
    if seen.gaze is None:
        return None
    if kind == "head+eyes":
        return seen.gaze
    point = ray_point(seen.gaze_origin_m, seen.gaze, toy_plane_y(toys_perceived))[0]
    return point if np.all(np.isfinite(point)) else None


def _select(network: RBFNetworkRegressor, reading: np.ndarray | None, toys_perceived: np.ndarray) -> int:
    return -1 if reading is None else int(nearest_toy(network.predict(reading[None]), toys_perceived)[0])


def _foveate(robot: Robot, target_m: np.ndarray, true_m: np.ndarray) -> float:
    """Look at ``target_m``; how far (deg) the true toy is from straight ahead afterwards."""
    robot.look_at(target_m)
    seen = robot.cameras()[0].to_camera(np.asarray(true_m, dtype=float))[0]
    seen[0] -= INTERPUPILLARY_M / 2  # from the cyclopean point between the eyes
    return float(angle_deg(seen / np.linalg.norm(seen), np.array([0.0, 0.0, 1.0]))[0])


def summarise(trials: list[Trial]) -> dict[str, np.ndarray]:
    """The trials as artifact arrays (``loop_*``)."""
    return {
        "loop_subject": np.array([t.subject for t in trials], dtype=np.int64),
        "loop_looked_at": np.array([t.looked_at for t in trials], dtype=np.int64),
        "loop_selected": np.array([t.selected for t in trials], dtype=np.int64),
        "loop_selected_mixed": np.array([t.selected_mixed for t in trials], dtype=np.int64),
        "loop_pointed": np.array([t.pointed for t in trials], dtype=np.int64),
        "loop_settle_s": np.array([t.settle_s for t in trials]),
        "loop_pose": np.array([t.pose for t in trials]).reshape(-1, 3),
        "loop_true_pose": np.array([t.true_pose for t in trials]).reshape(-1, 3),
        "loop_foveation_deg": np.array([t.foveation_deg for t in trials]),
        **{f"loop_selected{input_suffix(kind)}": np.array([t.selected_by_input[kind] for t in trials],
                                                           dtype=np.int64)
           for kind in (trials[0].selected_by_input if trials else {})},
    }
