"""Planar geometry of support polygons: hull, inside test, distance, exit direction.

Everything is in a ground frame with x forward, y to the left (z up). Angles follow the
patent: measured from x, **clockwise positive**, in degrees in (-180, 180], so that
0 is forward, +90 right, -90 left and 180 backward.
"""
from __future__ import annotations

import numpy as np


def convex_hull(points: np.ndarray) -> np.ndarray:
    """2-D convex hull (Andrew's monotone chain), counter-clockwise, no repeated point.

    Collinear points are dropped; 0, 1 or 2 distinct points come back as they are.
    """
    pts = sorted(set(map(tuple, np.asarray(points, float).reshape(-1, 2))))
    if len(pts) <= 2:
        return np.array(pts, float).reshape(-1, 2)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    upper: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1], float)


def _next(poly: np.ndarray) -> np.ndarray:
    """Each vertex's successor (cheaper than ``np.roll`` on small arrays)."""
    return np.concatenate([poly[1:], poly[:1]])


def closest_point(point: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """The point of the polygon's boundary nearest to ``point`` (a vertex or on an edge)."""
    p = np.asarray(point, float)
    poly = np.asarray(polygon, float).reshape(-1, 2)
    if len(poly) == 0:
        raise ValueError("empty polygon")
    if len(poly) == 1:
        return poly[0].copy()
    a = poly
    b = _next(poly)
    ab = b - a
    L = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.where(L > 0, L, 1.0), 0.0, 1.0)
    c = a + t[:, None] * ab
    return c[np.argmin(np.einsum("ij,ij->i", c - p, c - p))]


def contains(polygon: np.ndarray, point: np.ndarray, eps: float = 1e-9) -> bool:
    """True when ``point`` is inside or on a counter-clockwise convex polygon (>= 3 vertices)."""
    poly = np.asarray(polygon, float).reshape(-1, 2)
    if len(poly) < 3:
        return False
    p = np.asarray(point, float)
    e = _next(poly) - poly
    r = p - poly
    return bool(np.all(e[:, 0] * r[:, 1] - e[:, 1] * r[:, 0] >= -eps))


def signed_distance(polygon: np.ndarray, point: np.ndarray) -> float:
    r"""Distance from ``point`` to the polygon's boundary: negative inside, positive outside.

    A polygon of fewer than three vertices has no inside: the distance is always >= 0.
    """
    d = float(np.linalg.norm(np.asarray(point, float) - closest_point(point, polygon)))
    return -d if contains(polygon, point) else d


def clockwise_angle(v: np.ndarray) -> float:
    """Angle of a ground vector from x, clockwise positive [deg] in (-180, 180]."""
    a = float(np.degrees(np.arctan2(-v[1], v[0])))
    return 180.0 if a == -180.0 else a


def exit_direction(polygon: np.ndarray, point: np.ndarray) -> float:
    """Where ``point`` leaves the polygon, as a clockwise angle [deg].

    Outside: the direction from the nearest boundary point to ``point`` (the edge it crossed).
    Inside: the direction from the polygon's centroid (where it is heading out).
    """
    p = np.asarray(point, float)
    poly = np.asarray(polygon, float).reshape(-1, 2)
    v = p - closest_point(p, poly)
    if contains(poly, p) or np.linalg.norm(v) < 1e-12:
        v = p - poly.mean(axis=0)
    return clockwise_angle(v)


def locate(polygon: np.ndarray, point: np.ndarray) -> tuple[float, float]:
    """``(signed_distance, exit_direction)`` in one pass (what a detector needs each cycle)."""
    p = np.asarray(point, float)
    poly = np.asarray(polygon, float).reshape(-1, 2)
    v = p - closest_point(p, poly)
    dist = float(np.hypot(v[0], v[1]))
    inside = contains(poly, p)
    if inside or dist < 1e-12:
        v = p - poly.mean(axis=0)
    return (-dist if inside else dist), clockwise_angle(v)


def trunk_tilt(angle_x: float, angle_y: float) -> float:
    """The trunk's tilt from vertical [rad] from the inertial unit's roll and pitch:
    ``acos(cos(AngleX) cos(AngleY))``, the angle between the trunk's axis and the world's."""
    return float(np.arccos(np.clip(np.cos(angle_x) * np.cos(angle_y), -1.0, 1.0)))
