"""Nico as one thing: its body in the scene, its senses, its learned arm."""
