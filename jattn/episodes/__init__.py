"""Interactions between Nico and a caregiver, each acted out in the scene at the 10 Hz clock."""
