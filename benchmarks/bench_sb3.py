"""An off-the-shelf RL agent (stable-baselines3) on jattn/GazeFollowing-v0, beside the project's own
reinforcement learner (not a test; optional: needs the ``rl`` extra, which pulls torch).

    .venv/bin/pip install -e '.[rl]'
    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_sb3.py [--config configs/ci.yaml] [--seed 0]
        [--steps N] [--algorithm dqn|ppo]

Needs runs/<run.name>/reach_model.npz (``jattn train-reach``). One seed's course of the learner
race, mixed setting (the caregivers in turn, one session of ``learners.reinforcement_session_steps`` frames
each): SB3's DQN (``MultiInputPolicy`` on the Dict observation) or PPO trains for ``--steps`` env
steps (default: the race's last mixed reinforcement checkpoint). At each of the race's checkpoints
``learners.reinforcement_checkpoints`` up to ``--steps`` (and at ``--steps``) it is scored on the
race's test as the race's engine (``jattn.race.engine``) scores the project's learner: for each
test pose, the toy action of highest value (DQN: Q; PPO: the policy's logit) in the observation
"looking at her with this head pose"; a lost pose counts wrong. Prints, per checkpoint: env steps,
her gaze events begun (the race's unit of experience), SB3's accuracy, the project's reinforcement
learner's accuracy on the same course and steps (``race.engine.race``), and chance (1/K); writes
them with the library versions to
benchmarks/results/sb3[_ppo]_<config stem>_seed<seed>[_steps<N>].yaml (_steps<N> when --steps is
not the default).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import gymnasium
import numpy as np
import stable_baselines3
import torch
import yaml
from stable_baselines3 import DQN, PPO
from stable_baselines3.common.callbacks import BaseCallback

import jattn.envs  # noqa: F401  (registers the environments)
from jattn.race import registry
from jattn.race.course import Course
from jattn.race.engine import race as run_race

RESULTS = Path(__file__).parent / "results"


def dqn_settings(steps: int, discount: float) -> dict:
    """DQN's settings; every one not named here is SB3's default (lr 1e-4, buffer 10^6, batch 32,
    train_freq 4, one gradient step, [64, 64] MLP, Huber loss)."""
    return {
        # SB3 default (100): a tenth of the ci budget, and small beside the full one; the buffer
        # holds enough varied frames by then for 32-frame batches.
        "learning_starts": 100,
        # SB3 defaults: epsilon-greedy, 1.0 -> 0.05 linearly over the first 10% of --steps (so the
        # curve depends on --steps, unlike the race's). The project's learner explores by softmax
        # throughout; a 5% floor keeps DQN trying the toys in the pose states to the end.
        "exploration_fraction": 0.1,
        "exploration_initial_eps": 1.0,
        "exploration_final_eps": 0.05,
        # Not the default (10^4, never reached in the ci budget of 10^3 steps): at most a tenth of
        # the budget, so that the target network is refreshed at least ten times.
        "target_update_interval": max(1, min(10_000, steps // 10)),
        # Not the default (0.99): the project's learner's discount, so that both value the same
        # returns (a 0.99 horizon of 100 frames spans ~5 gaze events of 20 frames).
        "gamma": discount,
    }


def ppo_settings(steps: int, discount: float) -> dict:
    """PPO's settings; every one not named here is SB3's default (lr 3e-4, 10 epochs, clip 0.2)."""
    return {
        # Not the default (2048): a rollout of at most a tenth of the budget, so that the policy is
        # updated between the race's checkpoints; batch 64 (default) divides it.
        "n_steps": max(64, min(2048, steps // 10 // 64 * 64)),
        "gamma": discount,  # as for DQN
        # SB3 default (0): exploration is the policy's own entropy, as the project's softmax.
        "ent_coef": 0.0,
    }


def test_observations(course: Course, toys: int) -> tuple[dict, np.ndarray]:
    """The batch "Nico looks at her with this head pose" for each test pose, and which are lost."""
    poses = course.test_poses
    lost = ~np.all(np.isfinite(poses), axis=1)
    return {"fovea": np.zeros(len(poses), dtype=np.int64),
            "head_pose": np.where(lost[:, None], 0.0, np.clip(np.nan_to_num(poses), -1.0, 1.0)),
            "head_tracked": (~lost).astype(np.int64)}, lost


def name_toys(model, observations: dict, lost: np.ndarray) -> np.ndarray:
    """The toy (0..K-1) of highest value among the toy actions 1..K; -1 for a lost pose."""
    obs, _ = model.policy.obs_to_tensor(observations)
    with torch.no_grad():
        if isinstance(model, DQN):
            values = model.q_net(obs)
        else:
            values = model.policy.get_distribution(obs).distribution.logits
    toys = values[:, 1:].argmax(dim=1).cpu().numpy()
    return np.where(lost, -1, toys)


class Checkpoints(BaseCallback):
    """Scores the agent at each checkpoint and counts her gaze events (the sessions' ``events`` at
    their ends, plus the current session's), as the race counts them."""

    def __init__(self, steps: list[int], course: Course, toys: int, seed: int):
        super().__init__()
        self.steps, self.course, self.seed = steps, course, seed
        self.observations, self.lost = test_observations(course, toys)
        self.finished_events, self.rows = 0, []

    def _on_step(self) -> bool:
        info, done = self.locals["infos"][0], bool(self.locals["dones"][0])
        if self.num_timesteps == 1 and (info["seed"] != self.seed or info["session"] != 0):
            raise RuntimeError(f"training started at seed {info['seed']} session {info['session']}, "
                               f"not seed {self.seed} session 0")
        events = self.finished_events + info["events"]
        if done:  # the session ended (truncated); the vec env has started the next one
            self.finished_events = events
        if self.num_timesteps in self.steps:
            named = name_toys(self.model, self.observations, self.lost)
            accuracy = float(np.mean(named == self.course.test_toys))
            self.rows.append({"steps": self.num_timesteps, "events": int(events), "sb3_accuracy": accuracy})
        return True


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("configs/ci.yaml"))
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--steps", type=int, default=None,
                        help="total env steps (default: the race's last mixed reinforcement checkpoint)")
    parser.add_argument("--algorithm", choices=("dqn", "ppo"), default="dqn")
    args = parser.parse_args()
    torch.set_num_threads(1)
    began = time.perf_counter()

    env = gymnasium.make("jattn/GazeFollowing-v0", config=args.config)  # setting="mixed"
    env.reset(seed=args.seed)
    raw = env.unwrapped
    config, course, toys = raw.config, raw.course, raw.toys
    race = list(config.learners.reinforcement_checkpoints)
    steps = args.steps or race[-1]
    checkpoints = sorted({step for step in race if step <= steps} | {steps})

    # The project's learner on the same course, sessions and checkpoints.
    item = registry.entry("reinforcement")
    parameters = registry.chosen(config)[item.name]
    curve = run_race(item, config, course, parameters, "mixed", steps=tuple(checkpoints))
    project, project_events = curve.accuracy, curve.events

    # seed=: SB3 seeds the vec env, whose first reset is reset(seed=args.seed): the same course,
    # from its first session (checked in the callback).
    if args.algorithm == "dqn":
        settings = dqn_settings(steps, parameters.discount)
        model = DQN("MultiInputPolicy", env, seed=args.seed, device="cpu", verbose=0, **settings)
    else:
        settings = ppo_settings(steps, parameters.discount)
        model = PPO("MultiInputPolicy", env, seed=args.seed, device="cpu", verbose=0, **settings)
    callback = Checkpoints(checkpoints, course, toys, args.seed)
    trained = time.perf_counter()
    model.learn(total_timesteps=steps, callback=callback)
    train_s = time.perf_counter() - trained

    chance = 1.0 / toys
    rows = callback.rows
    for row, ours, events in zip(rows, project, project_events, strict=True):
        if row["events"] != events:
            raise RuntimeError(f"{row['steps']} steps: {row['events']} gaze events here, {events} in the race")
        row["project_accuracy"] = float(ours)
    wall_s = time.perf_counter() - began
    name = args.algorithm.upper()
    print(f"{args.config} seed {args.seed}: {name}, {steps} steps, {len(course.test_toys)} test trials, "
          f"{toys} toys (chance {chance:.3f}); train {train_s:.1f} s, wall {wall_s:.1f} s")
    print(f"settings (the rest SB3's defaults): {settings}")
    print(f"{'steps':>8} {'events':>7} {name + ' acc':>9} {'project':>8} {'chance':>7}")
    for row in rows:
        print(f"{row['steps']:>8} {row['events']:>7} {row['sb3_accuracy']:>9.3f} "
              f"{row['project_accuracy']:>8.3f} {chance:>7.3f}")

    RESULTS.mkdir(parents=True, exist_ok=True)
    prefix = "sb3" if args.algorithm == "dqn" else f"sb3_{args.algorithm}"
    budget = "" if steps == race[-1] else f"_steps{steps}"
    out = RESULTS / f"{prefix}_{args.config.stem}_seed{args.seed}{budget}.yaml"
    record = {
        "config": str(args.config), "seed": args.seed, "algorithm": args.algorithm, "steps": steps,
        "settings": settings, "toys": toys, "chance": chance, "test_trials": len(course.test_toys),
        "session_steps": raw.session_steps, "rows": rows, "train_s": round(train_s, 2),
        "wall_s": round(wall_s, 2),
        "versions": {"stable-baselines3": stable_baselines3.__version__, "torch": str(torch.__version__),
                     "gymnasium": gymnasium.__version__},
    }
    out.write_text(yaml.safe_dump(record, sort_keys=False))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
