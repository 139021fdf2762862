"""Nico, an upper-torso humanoid with the kinematics of a one-year-old (see README.md here)."""
