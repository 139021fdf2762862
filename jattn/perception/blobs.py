"""Colour segmentation of Nico's images into one blob per known colour, with sub-pixel centroids.

Toys and hand markers are saturated colours; Nico, the table and the background
are not. Under the renderer's ambient + diffuse light a surface's hue does not
change with shading, so a narrow hue window finds each object.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

HUE_TOLERANCE = 5  # OpenCV hue units (0-180); our colours are >= 15 units apart
MIN_SATURATION = 128  # 0-255: the table (~45) and Nico's body (~5) stay below
MIN_VALUE = 40  # 0-255: very dark pixels have unreliable hue
MIN_AREA_PX = 3  # smaller components are noise, not objects
# How far a surface's own hue and saturation may lie outside a mask and its pixels still fall
# in it (``may_show_as``). 8-bit shading of the scene's toy, marker and hand colours, at every
# value the mask admits (>= MIN_VALUE), moves hue by at most 1 unit and lowers saturation by at
# most 4 (measured over 400 shades each); the slack is four and eight times that.
HUE_SLACK = 4
SATURATION_SLACK = 32


@dataclass(frozen=True)
class Blob:
    """One connected region of a colour: centroid (u, v) px, area px, whether it touches the border.

    ``mask`` is the region's own bounding box (uint8 0/255) and ``origin_uv`` that box's
    top-left pixel, so its outline can be traced without the rest of the image.
    """

    centroid_uv: np.ndarray
    area_px: float
    touches_border: bool
    mask: np.ndarray
    origin_uv: tuple[int, int]


def hue_of(rgb: tuple[float, ...]) -> float:
    """OpenCV hue (0-180) of an RGB colour with components in [0, 1]."""
    pixel = np.array([[np.clip(np.asarray(rgb) * 255.0, 0, 255)]], dtype=np.uint8)
    return float(cv2.cvtColor(pixel, cv2.COLOR_RGB2HSV)[0, 0, 0])


@functools.lru_cache(maxsize=4096)  # asked of every shape's colour at every culled render
def may_show_as(rgb: tuple[float, ...], hue: float) -> bool:
    """Whether a surface of colour ``rgb`` (components in [0, 1]) can have pixels in ``hue``'s
    mask (``colour_mask``). Ambient and diffuse light scale a colour's three channels alike,
    which keeps its hue and saturation; the slack covers 8-bit rounding (``HUE_SLACK``)."""
    pixel = np.array([[np.clip(np.asarray(rgb) * 255.0, 0, 255)]], dtype=np.uint8)
    own_hue, saturation, _ = (float(c) for c in cv2.cvtColor(pixel, cv2.COLOR_RGB2HSV)[0, 0])
    gap = abs(own_hue - hue) % 180
    return min(gap, 180 - gap) <= HUE_TOLERANCE + HUE_SLACK and saturation >= MIN_SATURATION - SATURATION_SLACK


def to_hsv(image_rgb: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(image_rgb, cv2.COLOR_RGB2HSV)


def colour_mask(hsv: np.ndarray, hue: float, out: np.ndarray | None = None) -> np.ndarray:
    """Binary mask (uint8 0/255) of pixels within the hue window, wrapping around red; written
    into ``out`` (zeros, the image's height and width) if given."""
    low, high = hue - HUE_TOLERANCE, hue + HUE_TOLERANCE
    ranges = [(max(low, 0), min(high, 179))]
    if low < 0:
        ranges.append((180 + low, 179))
    if high > 179:
        ranges.append((0, high - 180))
    mask = np.zeros(hsv.shape[:2], dtype=np.uint8) if out is None else out
    for lo, hi in ranges:
        mask |= cv2.inRange(hsv, (int(np.ceil(lo)), MIN_SATURATION, MIN_VALUE),
                            (int(np.floor(hi)), 255, 255))
    return mask


def find_blobs(hsv: np.ndarray, hue: float) -> list[Blob]:
    """All connected regions of one colour, largest first."""
    mask = colour_mask(hsv, hue)
    count, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    height, width = mask.shape
    blobs = []
    for label in range(1, count):
        x, y, w, h, area = stats[label]
        if area < MIN_AREA_PX:
            continue
        local = (labels[y:y + h, x:x + w] == label).astype(np.uint8) * 255
        moments = cv2.moments(local, binaryImage=True)
        centroid = np.array([x + moments["m10"] / moments["m00"], y + moments["m01"] / moments["m00"]])
        border = x == 0 or y == 0 or x + w == width or y + h == height
        blobs.append(Blob(centroid_uv=centroid, area_px=float(area), touches_border=bool(border),
                          mask=local, origin_uv=(int(x), int(y))))
    return sorted(blobs, key=lambda blob: -blob.area_px)


@dataclass(frozen=True)
class Spot:
    """A blob without its mask: centroid (u, v) px, area px, whether it touches the border."""

    centroid_uv: np.ndarray
    area_px: float
    touches_border: bool


def find_spots(hsv: np.ndarray, hues: Sequence[float]) -> list[list[Spot]]:
    """Per colour of ``hues``, ``find_blobs``' blobs without their masks (the same centroids and
    areas, largest first), from one labelling: the colours' masks stacked one above the other,
    a row of zeros after each, which no 8-connected region crosses. The labels alone, then each
    region's sums over its few pixels: OpenCV's own statistics pass visits every pixel (on the
    five stacked 48x48 head-window masks, 6 us for the labels, ~85 us with the statistics)."""
    height, width = hsv.shape[:2]
    rows_per_colour = height + 1
    stacked = np.zeros((len(hues), rows_per_colour, width), dtype=np.uint8)
    for index, hue in enumerate(hues):
        colour_mask(hsv, hue, out=stacked[index, :height])
    masks = stacked.reshape(-1, width)
    _, labels = cv2.connectedComponents(masks, connectivity=8)
    spots: list[list[Spot]] = [[] for _ in hues]
    lit = cv2.findNonZero(masks)  # the pixels' (u, v), in raster order; None if none
    if lit is None:
        return spots
    col, row = lit.reshape(-1, 2).astype(np.int64).T
    order = np.argsort(labels[row, col], kind="stable")  # by region, each in raster order
    col, row = col[order], row[order]
    region = labels[row, col]
    starts = np.flatnonzero(np.concatenate(([True], region[1:] != region[:-1])))
    ends = np.append(starts[1:], len(region))
    area = ends - starts
    left, right = np.minimum.reduceat(col, starts), np.maximum.reduceat(col, starts)
    colour, top = np.divmod(row[starts], rows_per_colour)
    bottom = row[ends - 1] - colour * rows_per_colour
    # find_blobs' centroid is the box corner plus the mean offset in the box (x + m10/m00):
    # the offsets' sums are exact integers either way, so the same division and addition give
    # the same bits.
    u = left + (np.add.reduceat(col, starts) - left * area) / area
    v = top + (np.add.reduceat(row, starts) - row[starts] * area) / area
    border = (left == 0) | (top == 0) | (right == width - 1) | (bottom == height - 1)
    for i in np.flatnonzero(area >= MIN_AREA_PX):
        spots[colour[i]].append(Spot(np.array([u[i], v[i]]), float(area[i]), bool(border[i])))
    for per_colour in spots:
        per_colour.sort(key=lambda spot: -spot.area_px)
    return spots
