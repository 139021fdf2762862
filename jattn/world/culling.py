"""Where each visual shape of a scene can appear in an eye's image: what the renderer may skip.

TinyRenderer's cost grows with the pixels it fills and with every visual shape in its client,
in view or not. A search of Nico's images for a colour needs only the pixels where a body of
that colour can project; a window holding those (``Scene.sought_view``), or no render at all
when none is in view, gives the detector the same answer as the whole image. This is culling
by the renderer, the way a graphics pipeline skips what cannot be on screen: the simulator's
poses decide what is drawn, never what Nico is told (``docs/world.md``, *Culling*).

Each shape is bounded by a box in its own visual frame (a sphere by its cube, a cylinder by its
prism, a box by itself); the image of a convex body in front of the camera lies within the
bounding rectangle of its box's eight projected corners.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# PyBullet's geometry types (``getVisualShapeData``'s third field).
_SPHERE, _BOX, _CYLINDER, _CAPSULE = 2, 3, 4, 7
_UNIT_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
# The box's twelve edges: corners that differ in one coordinate (one bit of their index).
_EDGES = np.array([(a, a | bit) for a in range(8) for bit in (1, 2, 4) if not a & bit])


@dataclass(frozen=True)
class Shape:
    """One visual shape: its body and link (-1: the base), a box bounding it in its visual frame
    (half extents, m), that frame's place in the link's inertial frame, and its colour."""

    body: int
    link: int
    half_m: np.ndarray  # (3,)
    offset_m: np.ndarray  # (3,) the visual frame's origin in the link's inertial frame
    rotation: np.ndarray  # (3, 3) the visual frame's axes in the link's inertial frame
    rgb: tuple[float, float, float]

    @property
    def local_corners_m(self) -> np.ndarray:
        """The bounding box's corners (8, 3) in the link's inertial frame."""
        return self.offset_m + (_UNIT_CORNERS * self.half_m) @ self.rotation.T


def shapes_of(p, client: int, bodies: list[int]) -> list[Shape]:
    """Every visual shape of ``bodies``; raises on a geometry it cannot bound (a mesh)."""
    found = []
    for body in bodies:
        for data in p.getVisualShapeData(body, physicsClientId=client):
            _, link, geometry, dimensions, _, offset, orientation, rgba = data[:8]
            if geometry == _SPHERE:
                half = np.full(3, dimensions[0])
            elif geometry == _BOX:
                half = np.asarray(dimensions, dtype=float) / 2
            elif geometry in (_CYLINDER, _CAPSULE):  # dimensions: length, radius; along local z
                length, radius = dimensions[0], dimensions[1]
                half = np.array([radius, radius, length / 2 + (radius if geometry == _CAPSULE else 0.0)])
            else:
                raise ValueError(f"body {body} link {link}: cannot bound visual geometry type {geometry}")
            rotation = np.array(p.getMatrixFromQuaternion(orientation), dtype=float).reshape(3, 3)
            found.append(Shape(body, link, half, np.asarray(offset, dtype=float), rotation,
                               tuple(float(c) for c in rgba[:3])))
    return found


class Shapes:
    """Some of a client's visual shapes, bounded together: ``corners_world`` poses all their boxes
    at once (one query per multi-link body), ``pixel_boxes`` projects them at once."""

    def __init__(self, p, client: int, shapes: list[Shape]):
        self._p, self._client, self.shapes = p, client, shapes
        self.rgbs = [shape.rgb for shape in shapes]
        self._local = np.stack([shape.local_corners_m for shape in shapes]) if shapes else np.zeros((0, 8, 3))
        self._links: dict[int, list[int]] = {}  # body -> its links with shapes (not the base)
        for shape in shapes:
            if shape.link >= 0 and shape.link not in self._links.setdefault(shape.body, []):
                self._links[shape.body].append(shape.link)

    def corners_world(self) -> np.ndarray:
        """The boxes' corners (S, 8, 3) as the shapes are posed now (world frame)."""
        p, client = self._p, self._client
        frames = {}
        for body, links in self._links.items():
            states = p.getLinkStates(body, links, computeForwardKinematics=True, physicsClientId=client)
            frames.update({(body, link): state[:2] for link, state in zip(links, states, strict=True)})
        for shape in self.shapes:
            if (shape.body, shape.link) not in frames:  # a base: its inertial frame is its base frame
                frames[shape.body, shape.link] = p.getBasePositionAndOrientation(shape.body,
                                                                                 physicsClientId=client)
        poses = [frames[shape.body, shape.link] for shape in self.shapes]
        positions = np.array([position for position, _ in poses], dtype=float)
        rotation = _rotations(np.array([orientation for _, orientation in poses], dtype=float))
        return positions[:, None] + np.einsum("skj,sij->ski", self._local, rotation)

    def pixel_boxes(self, view_gl: np.ndarray, projection_gl: np.ndarray, width_px: int,
                    height_px: int, corners: np.ndarray | None = None) -> np.ndarray:
        """Per shape, the pixels (u0, v0, u1, v1), half-open and inside the image, that its box can
        cover in a view (S, 4), int; a row with u0 >= u1 covers none. The part of a box nearer
        than the near plane is cut off first, as the renderer clips it."""
        corners = self.corners_world() if corners is None else corners
        eye = corners @ view_gl[:3, :3].T + view_gl[:3, 3]
        near_m = projection_gl[2, 3] / (projection_gl[2, 2] - 1.0)  # GL: z_ndc = -1 at z_eye = -near
        depth = -eye[..., 2]
        front = depth > near_m
        a, b = _EDGES[:, 0], _EDGES[:, 1]
        crossing = front[:, a] != front[:, b]
        with np.errstate(divide="ignore", invalid="ignore"):  # edges that do not cross are dropped below
            t = (near_m - depth[:, a]) / (depth[:, b] - depth[:, a])
            cut = eye[:, a] + t[..., None] * (eye[:, b] - eye[:, a])  # where edges cross the near plane
        keep = np.concatenate([front, crossing], axis=1)
        # Zeros for the dropped points: an edge that does not cross the plane has no point there.
        points = np.where(keep[..., None], np.concatenate([eye, cut], axis=1), 0.0)
        clip_w = -points[..., 2]
        safe_w = np.where(keep, clip_w, 1.0)
        u = ((points @ projection_gl[0, :3] + projection_gl[0, 3]) / safe_w + 1.0) / 2.0 * width_px
        v = (1.0 - (points @ projection_gl[1, :3] + projection_gl[1, 3]) / safe_w) / 2.0 * height_px
        lowest = [np.where(keep, coordinate, np.inf).min(axis=1) for coordinate in (u, v)]
        highest = [np.where(keep, coordinate, -np.inf).max(axis=1) for coordinate in (u, v)]
        boxes = np.stack([*lowest, *highest], axis=1)
        boxes[:, :2] = np.clip(np.floor(np.where(np.isfinite(boxes[:, :2]), boxes[:, :2], 0)), 0, None)
        boxes[:, 2] = np.clip(np.ceil(np.where(np.isfinite(boxes[:, 2]), boxes[:, 2], 0)), None, width_px)
        boxes[:, 3] = np.clip(np.ceil(np.where(np.isfinite(boxes[:, 3]), boxes[:, 3], 0)), None, height_px)
        return boxes.astype(int)


class Culler:
    """A scene's visual shapes in groups -- ``"arms"`` (Nico's), ``"still"`` (the rest of Nico, the
    table, the toys), ``"hers"`` -- and the pixels of an eye's whole image (``width_px`` x
    ``height_px``, the eye's ``projection_gl``) they can reach, grown by ``grow_px``.

    ``moved(group)`` says a group's poses changed (a head turn moves "still": the eye views are
    new). The boxes of "still" and "arms" are kept per eye view until then: tracking renders many
    windows between two moves."""

    def __init__(self, p, client: int, projection_gl: np.ndarray, width_px: int, height_px: int,
                 grow_px: int):
        self._p, self._client, self._projection_gl = p, client, projection_gl
        self._size, self.grow_px = (width_px, height_px), grow_px
        self.groups: dict[str, Shapes] = {}
        self._moves = {"arms": 0, "still": 0}
        self._kept: dict[tuple[str, int], tuple[int, np.ndarray, np.ndarray]] = {}
        self._corners: dict[str, tuple[int, np.ndarray]] = {}  # group: (moves, its boxes' corners)

    def add(self, group: str, shapes: list[Shape]) -> None:
        self.groups[group] = Shapes(self._p, self._client, shapes)

    def moved(self, group: str) -> None:
        self._moves[group] += 1

    def sought_box(self, view_gl: np.ndarray, accepts) -> tuple[int, int, int, int] | None:
        """The window holding every pixel a shape of a colour ``accepts`` can reach; None if none."""
        boxes = [np.zeros((0, 4), int)]
        for shapes in self.groups.values():
            chosen = np.array([accepts(rgb) for rgb in shapes.rgbs], dtype=bool)
            if chosen.any():
                boxes.append(shapes.pixel_boxes(view_gl, self._projection_gl, *self._size)[chosen])
        return union(np.concatenate(boxes), self.grow_px, *self._size)

    def reached_by_others(self, view_gl: np.ndarray, window: tuple[int, int, int, int]) -> bool:
        """Whether a shape not hers can reach ``window`` (u0, v0, u1, v1 in the whole image)."""
        grown = (window[0] - self.grow_px, window[1] - self.grow_px, window[2] + self.grow_px,
                 window[3] + self.grow_px)
        return any(any_overlap(self._kept_boxes(group, view_gl), grown) for group in ("still", "arms")
                   if group in self.groups)

    def _kept_boxes(self, group: str, view_gl: np.ndarray) -> np.ndarray:
        moves = self._moves[group] + (self._moves["still"] if group == "arms" else 0)
        kept = self._kept.get((group, id(view_gl)))
        if kept is None or kept[0] != moves or kept[1] is not view_gl:
            if len(self._kept) > 64:  # eye views of gazes gone by
                self._kept = {}
            if self._corners.get(group, (None,))[0] != moves:  # both eyes bound the same corners
                self._corners[group] = (moves, self.groups[group].corners_world())
            boxes = self.groups[group].pixel_boxes(view_gl, self._projection_gl, *self._size,
                                                   self._corners[group][1])
            kept = self._kept[group, id(view_gl)] = (moves, view_gl, boxes)
        return kept[2]


def _rotations(quaternions: np.ndarray) -> np.ndarray:
    """Rotation matrices (S, 3, 3) of unit quaternions (S, 4) in PyBullet's (x, y, z, w) order."""
    x, y, z, w = quaternions.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], axis=-1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], axis=-1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], axis=-1),
    ], axis=1)


def union(boxes: np.ndarray, grow_px: int, width_px: int, height_px: int) -> tuple[int, int, int, int] | None:
    """The smallest rectangle holding the non-empty rows of ``boxes`` (N, 4), grown by ``grow_px`` on
    every side, inside the image; None when every row is empty."""
    array = boxes[(boxes[:, 0] < boxes[:, 2]) & (boxes[:, 1] < boxes[:, 3])]
    if not len(array):
        return None
    return (max(int(array[:, 0].min()) - grow_px, 0), max(int(array[:, 1].min()) - grow_px, 0),
            min(int(array[:, 2].max()) + grow_px, width_px), min(int(array[:, 3].max()) + grow_px, height_px))


def any_overlap(boxes: np.ndarray, window: tuple[int, int, int, int]) -> bool:
    """Whether a row of ``boxes`` (N, 4; half-open pixel rectangles) shares a pixel with ``window``."""
    return bool(np.any((boxes[:, 0] < window[2]) & (window[0] < boxes[:, 2])
                       & (boxes[:, 1] < window[3]) & (window[1] < boxes[:, 3])))
