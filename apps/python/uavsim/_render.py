"""The gymnasium environments' rgb_array frames: a top view of the episode's world, north up.

The world is drawn once per episode from the C++ core's downward ray casts (every object,
mesh and voxel shape as it is, shaded by height; pads; conductors as lines), then each frame
adds the planned path, the goal, the vehicle's track and the vehicle (a disc of its collision
radius with a heading tick). Plain numpy: no window, no extra package.
"""
from __future__ import annotations

import numpy as np

_CLASS_RGB = {"tower": (120, 120, 135), "tree": (60, 135, 60), "building": (150, 110, 90),
              "hill": (165, 150, 110), "line": (40, 40, 40), "pad": (235, 150, 40),
              "generic": (120, 120, 165)}
_NOTHING = (255, 255, 255)
_GROUND = (214, 222, 204)
_PAD = (235, 150, 40)
_LINE = (30, 30, 30)
_PATH = (70, 110, 220)
_TRACK = (20, 40, 120)
_GOAL = (220, 30, 30)
_VEHICLE = (200, 20, 160)


def frame_shape(bounds, width: int) -> tuple[int, int]:
    """(height, width) in pixels of a top view `width` wide over bounds ((min), (max))."""
    (x0, y0, _), (x1, y1, _) = bounds
    return max(1, round(width * (y1 - y0) / (x1 - x0))), width


class TopView:
    """A top view of one episode; frame() draws it with the vehicle where it is."""

    def __init__(self, view: dict, geometry: dict):
        self._bounds = view["bounds"]
        height, tag = view["height"], view["tag"]
        self._shape = tag.shape
        image = np.empty(tag.shape + (3,), np.float32)
        image[:] = _NOTHING
        image[tag == -2] = _GROUND
        image[tag == -4] = _PAD
        image[tag == -3] = _LINE
        for index, cls in enumerate(view["classes"]):
            image[tag == index] = _CLASS_RGB.get(cls, _CLASS_RGB["generic"])
        # Higher is darker: 1 at the floor of the bounds to 0.55 at their top.
        (_, _, z0), (_, _, z1) = self._bounds
        objects = tag >= 0
        shade = 1.0 - 0.45 * np.clip((np.nan_to_num(height) - z0) / max(z1 - z0, 1e-9), 0, 1)
        image[objects] *= shade[objects, None]
        self._background = image.astype(np.uint8)
        for x, y, size_x, size_y in view["pads"]:
            (r0, c0), (r1, c1) = (self.pixel(x - size_x / 2, y + size_y / 2),
                                  self.pixel(x + size_x / 2, y - size_y / 2))
            self._background[max(0, round(r0)):max(0, round(r1)),
                             max(0, round(c0)):max(0, round(c1))] = _PAD
        for conductor in view["lines"]:
            self._polyline(self._background, [p[:2] for p in conductor], _LINE)
        path = [p[:2] for p in geometry["path"]]
        self._polyline(self._background, path, _PATH)
        self._goal = geometry["goal"][:2]
        self._radius_m = geometry["radius_m"]
        self._track: list[tuple[float, float]] = []

    def pixel(self, x: float, y: float) -> tuple[float, float]:
        """(row, column) of a point of the world, fractional."""
        (x0, y0, _), (x1, y1, _) = self._bounds
        rows, cols = self._shape
        return (y1 - y) / (y1 - y0) * rows, (x - x0) / (x1 - x0) * cols

    def record(self, state: dict) -> None:
        """Adds the vehicle's position to the track drawn."""
        self._track.append(state["p"][:2])

    def frame(self, state: dict) -> np.ndarray:
        """The top view with the track, the goal and the vehicle in `state` (p, yaw)."""
        image = self._background.copy()
        self._polyline(image, self._track + [state["p"][:2]], _TRACK)
        self._cross(image, self._goal, _GOAL)
        self._disc(image, state["p"][:2], state["yaw"])
        return image

    def _polyline(self, image, points, rgb) -> None:
        rows, cols = self._shape
        for a, b in zip(points, points[1:]):
            ra, ca = self.pixel(*a)
            rb, cb = self.pixel(*b)
            n = int(max(abs(rb - ra), abs(cb - ca)) * 2) + 2
            r = np.linspace(ra, rb, n).astype(int)
            c = np.linspace(ca, cb, n).astype(int)
            inside = (r >= 0) & (r < rows) & (c >= 0) & (c < cols)
            image[r[inside], c[inside]] = rgb

    def _cross(self, image, p, rgb) -> None:
        rows, cols = self._shape
        r, c = (int(v) for v in self.pixel(*p))
        for d in range(-3, 4):
            for rr, cc in ((r + d, c + d), (r + d, c - d)):
                if 0 <= rr < rows and 0 <= cc < cols:
                    image[rr, cc] = rgb

    def _disc(self, image, p, yaw) -> None:
        rows, cols = self._shape
        (x0, _, _), (x1, _, _) = self._bounds
        radius_px = max(2.0, self._radius_m / (x1 - x0) * cols)
        r, c = self.pixel(*p)
        rr, cc = np.ogrid[:rows, :cols]
        image[(rr + 0.5 - r) ** 2 + (cc + 0.5 - c) ** 2 <= radius_px ** 2] = _VEHICLE
        tip = (p[0] + 2.5 * radius_px / cols * (x1 - x0) * np.cos(yaw),
               p[1] + 2.5 * radius_px / cols * (x1 - x0) * np.sin(yaw))
        self._polyline(image, [p, tip], _VEHICLE)
