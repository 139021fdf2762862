"""The film writer of ``jattn video``: an MP4 written to a hidden partial file and renamed when
done, with its half-size GIF and a still PNG; ``check_out`` vets ``--out`` before any replay."""

from __future__ import annotations

import os
from pathlib import Path

import cv2
import numpy as np

from jattn.core.errors import InputError
from jattn.core.timing import FRAME_S
from jattn.figures.images import write_png

GIF_SCALE = 0.5  # GIFs are for slides and READMEs: half size keeps them small


class Film:
    """One MP4 being written (to a hidden partial file, renamed when closed), its GIF, and a still
    PNG of the frame at ``still_s`` into the episode."""

    def __init__(self, path: Path, gif: bool, still_s: float | None = None):
        self.path, self.gif = path, gif
        self.still = None if still_s is None else int(round(still_s / FRAME_S))
        self.still_image: np.ndarray | None = None
        self.partial = path.with_name(f".{path.stem}.partial{path.suffix}")
        self.gif_frames: list[np.ndarray] = []
        self.frames = 0
        self._writer: cv2.VideoWriter | None = None

    def add(self, frame_rgb: np.ndarray) -> None:
        if self._writer is None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            height, width = frame_rgb.shape[:2]
            self._writer = cv2.VideoWriter(str(self.partial), cv2.CAP_FFMPEG, cv2.VideoWriter_fourcc(*"mp4v"),
                                           1 / FRAME_S, (width, height))
            if not self._writer.isOpened():
                raise InputError(f"{self.path}: OpenCV cannot write MP4 here (its FFmpeg back end is "
                                 "missing); install opencv-python-headless from PyPI")
        self._writer.write(cv2.cvtColor(frame_rgb, cv2.COLOR_RGB2BGR))
        if self.frames == self.still:
            self.still_image = frame_rgb
        self.frames += 1
        if self.gif:
            small = cv2.resize(frame_rgb, None, fx=GIF_SCALE, fy=GIF_SCALE, interpolation=cv2.INTER_AREA)
            self.gif_frames.append(cv2.cvtColor(small, cv2.COLOR_RGB2BGR))

    def close(self) -> list[Path]:
        """Finish the files; the paths written."""
        if self.still is not None and self.still_image is None:
            raise InputError(f"--still: the film of {self.path.name} is only {self.frames * FRAME_S:.1f} s "
                             "long")
        self._writer.release()
        os.replace(self.partial, self.path)
        written = [self.path]
        if self.still_image is not None:
            written.append(write_png(self.path.with_suffix(".png"), self.still_image))
        if self.gif:
            gif = self.path.with_suffix(".gif")
            partial = gif.with_name(f".{gif.stem}.partial.gif")
            animation = cv2.Animation()
            animation.frames = self.gif_frames
            animation.durations = [int(round(1000 * FRAME_S))] * len(self.gif_frames)
            animation.loop_count = 0
            if not cv2.imwriteanimation(str(partial), animation):  # pragma: no cover
                raise InputError(f"{gif}: OpenCV could not write the GIF")
            os.replace(partial, gif)
            written.append(gif)
        return written

    def discard(self) -> None:
        if self._writer is not None:
            self._writer.release()
        self.partial.unlink(missing_ok=True)


def check_out(out: Path) -> None:
    """``--out``: a file name ending .mp4 (what the writer makes: OpenCV's FFmpeg picks the
    container by it) whose folders exist or can be made -- refused before any replay."""
    if out.is_dir():
        raise InputError(f"--out {out} is a folder; pass a file name ending .mp4")
    if out.suffix.lower() != ".mp4":
        raise InputError(f"--out {out}: the film is an MP4; pass a file name ending .mp4")
    for folder in out.parents:
        if folder.exists():
            if not folder.is_dir():
                raise InputError(f"--out {out}: {folder} is a file, not a folder; pass a path in a folder")
            break
