"""The simulated world in PyBullet: Nico, the table and toys, the eye cameras."""
