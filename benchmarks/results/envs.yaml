config: configs/default.yaml
steps: 100000
rendered_steps: 300
points: 50
created_utc: '2026-12-18T05:14:47Z'
versions:
  python: 3.11.7
  numpy: 2.4.6
  scipy: 1.17.1
  scikit-learn: 1.9.1
  pybullet: 3.2.7
  opencv-python-headless: 5.1.0.95
steps_per_s:
  GazeFollowing-v0 statistical, gymnasium.make: 50393.4
  GazeFollowing-v0 statistical, unwrapped: 50658.9
  GazeFollowing-v0 statistical, 2 envs async: 4435.9
  GazeFollowing-v0 statistical, 2 envs sync: 17173.1
  GazeFollowing-v0 rendered, gymnasium.make: 253.8
  GazeFollowing-v0 rendered, 2 envs async: 207.9
  PointAndRead-v0 statistical (a step is a point): 62.5
  PointAndRead-v0 rendered (a step is a point): 2.2
