"""The one clock of the system: the paper's 10 frames / samples per second (III-B)."""

FRAME_S = 0.1
