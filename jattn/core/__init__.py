"""The bottom layer: errors, the clock, seeding, progress, geometry -- nothing of the world."""
