"""Figures, made from artifacts only (and, for scene renders, the world config)."""
