config: configs/default.yaml
steps: 100000
rendered_steps: 300
points: 50
created_utc: '2026-12-18T04:42:29Z'
versions:
  python: 3.11.7
  numpy: 2.4.6
  scipy: 1.17.1
  scikit-learn: 1.9.1
  pybullet: 3.2.7
  opencv-python-headless: 5.1.0.95
steps_per_s:
  GazeFollowing-v0 statistical, gymnasium.make: 53614.6
  GazeFollowing-v0 statistical, unwrapped: 55092.0
  GazeFollowing-v0 statistical, 2 envs async: 5489.3
  GazeFollowing-v0 statistical, 2 envs sync: 17024.0
  GazeFollowing-v0 rendered, gymnasium.make: 243.2
  GazeFollowing-v0 rendered, 2 envs async: 260.3
  PointAndRead-v0 statistical (a step is a point): 64.2
  PointAndRead-v0 rendered (a step is a point): 2.3
