#!/usr/bin/env python3
"""Generates the project's own meshes in meshes/ (OBJ, metres, z up).

    python3 tools/generate_meshes.py [--out DIR]

Standard library only and deterministic: the same script writes the same bytes. Every
solid is checked to be closed and outward-wound before it is written. The geometry,
its frames, extents and the tower's attachment points are documented in docs/meshes.md;
tests/sim/mesh_loader_test.cc checks the written files against those numbers, so change
the three together.
"""

import argparse
import math
import os
import sys

DECIMALS = 4  # 0.1 mm: far below any clearance that matters, and stable output


# ----------------------------------------------------------------------------------
# Small vector helpers (tuples of three floats).

def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(dot(a, a))
    assert n > 0, "zero-length direction"
    return scale(a, 1.0 / n)


def lerp(a, b, t):
    return add(a, scale(sub(b, a), t))


# ----------------------------------------------------------------------------------
# Closed solids. A Solid is a list of vertices and outward-wound triangles; check()
# proves it closed (every edge used once in each direction) and of positive volume.

class Solid:
    def __init__(self, name):
        self.name = name
        self.vertices = []
        self.triangles = []

    def vertex(self, p):
        self.vertices.append(tuple(float(c) for c in p))
        return len(self.vertices) - 1

    def tri(self, a, b, c):
        self.triangles.append((a, b, c))

    def quad(self, a, b, c, d):  # a, b, c, d counter-clockwise seen from outside
        self.tri(a, b, c)
        self.tri(a, c, d)

    def check(self):
        edges = {}
        for t in self.triangles:
            for k in range(3):
                e = (t[k], t[(k + 1) % 3])
                edges[e] = edges.get(e, 0) + 1
        for (a, b), n in edges.items():
            assert n == 1 and edges.get((b, a)) == 1, f"{self.name}: edge {a}-{b} not closed"
        volume = 0.0
        for a, b, c in self.triangles:
            volume += dot(self.vertices[a], cross(self.vertices[b], self.vertices[c])) / 6.0
        assert volume > 0, f"{self.name}: inside out (volume {volume})"
        return self


def loft(name, sections):
    """A closed tube through equal-sized polygons (each counter-clockwise seen from +z,
    i.e. from the end of the tube), capped at both ends."""
    s = Solid(name)
    n = len(sections[0])
    rings = [[s.vertex(p) for p in ring] for ring in sections]
    for r0, r1 in zip(rings, rings[1:]):
        for k in range(n):
            s.quad(r0[k], r0[(k + 1) % n], r1[(k + 1) % n], r1[k])
    bottom_centre = s.vertex(scale(tuple(map(sum, zip(*sections[0]))), 1.0 / n))
    top_centre = s.vertex(scale(tuple(map(sum, zip(*sections[-1]))), 1.0 / n))
    for k in range(n):
        s.tri(bottom_centre, rings[0][(k + 1) % n], rings[0][k])
        s.tri(top_centre, rings[-1][k], rings[-1][(k + 1) % n])
    return s.check()


def cross_section_axes(d):
    """Two unit vectors u, v with (d, u, v) right-handed; u is horizontal unless d is
    vertical."""
    d = unit(d)
    ref = (0.0, 0.0, 1.0) if abs(d[2]) < 0.9 else (1.0, 0.0, 0.0)
    u = unit(cross(ref, d))
    v = cross(d, u)
    return d, u, v


def beam(p, q, width, name="beam"):
    """A square beam of the given width from p to q, its end faces square to its axis."""
    _, u, v = cross_section_axes(sub(q, p))
    h = width / 2.0
    offsets = [add(scale(u, su * h), scale(v, sv * h)) for su, sv in
               ((-1, -1), (1, -1), (1, 1), (-1, 1))]  # counter-clockwise seen from q
    return loft(name, [[add(p, o) for o in offsets], [add(q, o) for o in offsets]])


def vertical_member(centres, width, name="leg"):
    """A leg through several points, its sections horizontal squares of the given width,
    so that its foot is flat on z = 0 and its bends need no joints."""
    h = width / 2.0
    offsets = [(-h, -h, 0.0), (h, -h, 0.0), (h, h, 0.0), (-h, h, 0.0)]
    return loft(name, [[add(c, o) for o in offsets] for c in centres])


def prism(p, q, radius, sides, name="prism"):
    """A regular prism (a faceted cylinder) from p to q; its caps are fans around p and
    q, so both end centres are vertices of the mesh."""
    _, u, v = cross_section_axes(sub(q, p))
    ring = [add(scale(u, radius * math.cos(2 * math.pi * k / sides)),
                scale(v, radius * math.sin(2 * math.pi * k / sides))) for k in range(sides)]
    return loft(name, [[add(p, o) for o in ring], [add(q, o) for o in ring]])


def ellipsoid(centre, radii, slices, stacks, name="ellipsoid"):
    """A UV ellipsoid; with slices a multiple of 4 and stacks even its extent is exactly
    the radii."""
    assert slices % 4 == 0 and stacks % 2 == 0
    s = Solid(name)
    south = s.vertex(add(centre, (0, 0, -radii[2])))
    rings = []
    for i in range(1, stacks):
        phi = -math.pi / 2 + math.pi * i / stacks
        ring = []
        for k in range(slices):
            theta = 2 * math.pi * k / slices
            ring.append(s.vertex(add(centre, (radii[0] * math.cos(phi) * math.cos(theta),
                                              radii[1] * math.cos(phi) * math.sin(theta),
                                              radii[2] * math.sin(phi)))))
        rings.append(ring)
    north = s.vertex(add(centre, (0, 0, radii[2])))
    for k in range(slices):
        k1 = (k + 1) % slices
        s.tri(south, rings[0][k1], rings[0][k])
        s.tri(north, rings[-1][k], rings[-1][k1])
        for r0, r1 in zip(rings, rings[1:]):
            s.quad(r0[k], r0[k1], r1[k1], r1[k])
    return s.check()


# ----------------------------------------------------------------------------------
# The lattice tower: see docs/meshes.md for the drawing in numbers.

BODY_TOP_Z = 18.0             # the waist, where the window begins
BODY_HALF_WIDTH_BASE = 3.0    # leg centres at (+-3, +-3, 0)
BODY_HALF_WIDTH_TOP = 1.0     # and at (+-1, +-1, 18)
BODY_LEVELS = [0.0, 3.0, 6.0, 9.0, 12.0, 15.0, 18.0]
FIRST_BRACE_Z = 0.3           # the lowest diagonals start above the footings
WINDOW_TOP_Z = 27.0           # window legs reach the cross-arm's bottom chords here
WINDOW_LEVELS = [18.0, 21.0, 24.0, 27.0]
WINDOW_HALF_SPAN_TOP = 4.5    # window legs at y = +-1 at 18 m, +-4.5 at 27 m
ARM_BOTTOM_Z = 27.0
ARM_TOP_Z = 28.5
ARM_HALF_LENGTH = 7.5
ARM_HALF_DEPTH = 1.0          # chords at x = +-1
ARM_PANEL = 1.5
TOP_PHASES_Y = [-6.0, 0.0, 6.0]
LOWER_ARM_Z = 15.0
LOWER_ARM_TIP_Y = 4.5
INSULATOR_LENGTH = 1.5
PEAK_Y = 4.5
PEAK_APEX_Z = 30.5
PEAK_TOP_Z = 31.0

LEG_WIDTH = 0.25
CHORD_WIDTH = 0.15
STRUT_WIDTH = 0.12
BRACE_WIDTH = 0.10
INSULATOR_RADIUS = 0.12


def body_half_width(z):
    t = z / BODY_TOP_Z
    return BODY_HALF_WIDTH_BASE + (BODY_HALF_WIDTH_TOP - BODY_HALF_WIDTH_BASE) * t


def window_half_span(z):
    t = (z - BODY_TOP_Z) / (WINDOW_TOP_Z - BODY_TOP_Z)
    return BODY_HALF_WIDTH_TOP + (WINDOW_HALF_SPAN_TOP - BODY_HALF_WIDTH_TOP) * t


def lattice_tower():
    parts = []
    # Four legs, each one bent member: tapered body, then flaring outwards in y to
    # make the window that the middle phase passes through.
    for sx in (-1, 1):
        for sy in (-1, 1):
            centres = [(sx * body_half_width(0.0), sy * body_half_width(0.0), 0.0),
                       (sx * BODY_HALF_WIDTH_TOP, sy * BODY_HALF_WIDTH_TOP, BODY_TOP_Z),
                       (sx * BODY_HALF_WIDTH_TOP, sy * WINDOW_HALF_SPAN_TOP, WINDOW_TOP_Z)]
            parts.append(vertical_member(centres, LEG_WIDTH, "leg"))

    def body_corner(sx, sy, z):
        h = body_half_width(z)
        return (sx * h, sy * h, z)

    # Body faces: horizontals at every level above the footings, X bracing in every
    # panel. Faces go round the body: (+x), (+y), (-x), (-y).
    corners = [(1, -1), (1, 1), (-1, 1), (-1, -1)]
    for f in range(4):
        a, b = corners[f], corners[(f + 1) % 4]
        for z in BODY_LEVELS[1:]:
            parts.append(beam(body_corner(*a, z), body_corner(*b, z), STRUT_WIDTH, "strut"))
        for z0, z1 in zip(BODY_LEVELS, BODY_LEVELS[1:]):
            z0 = max(z0, FIRST_BRACE_Z)
            parts.append(beam(body_corner(*a, z0), body_corner(*b, z1), BRACE_WIDTH, "brace"))
            parts.append(beam(body_corner(*b, z0), body_corner(*a, z1), BRACE_WIDTH, "brace"))

    # Window sides: the two legs of each side form a ladder in a tilted plane.
    for sy in (-1, 1):
        def side(sx, z):
            return (sx * BODY_HALF_WIDTH_TOP, sy * window_half_span(z), z)
        for z in WINDOW_LEVELS[1:-1]:
            parts.append(beam(side(-1, z), side(1, z), STRUT_WIDTH, "strut"))
        for z0, z1 in zip(WINDOW_LEVELS, WINDOW_LEVELS[1:]):
            parts.append(beam(side(-1, z0), side(1, z1), BRACE_WIDTH, "brace"))
            parts.append(beam(side(1, z0), side(-1, z1), BRACE_WIDTH, "brace"))

    # The cross-arm: a box truss across the top, four chords with a panel every 1.5 m.
    d, L = ARM_HALF_DEPTH, ARM_HALF_LENGTH
    for sx in (-1, 1):
        for z in (ARM_BOTTOM_Z, ARM_TOP_Z):
            parts.append(beam((sx * d, -L, z), (sx * d, L, z), CHORD_WIDTH, "chord"))
    panels = round(2 * L / ARM_PANEL)
    ys = [-L + ARM_PANEL * k for k in range(panels + 1)]
    for y in ys:
        for z in (ARM_BOTTOM_Z, ARM_TOP_Z):
            parts.append(beam((-d, y, z), (d, y, z), BRACE_WIDTH, "strut"))
        for sx in (-1, 1):
            parts.append(beam((sx * d, y, ARM_BOTTOM_Z), (sx * d, y, ARM_TOP_Z), BRACE_WIDTH,
                              "strut"))
    for k, (y0, y1) in enumerate(zip(ys, ys[1:])):
        flip = k % 2 == 1
        for sx in (-1, 1):  # side faces
            za, zb = (ARM_TOP_Z, ARM_BOTTOM_Z) if flip else (ARM_BOTTOM_Z, ARM_TOP_Z)
            parts.append(beam((sx * d, y0, za), (sx * d, y1, zb), BRACE_WIDTH, "brace"))
        for z in (ARM_BOTTOM_Z, ARM_TOP_Z):  # bottom and top faces
            xa, xb = (d, -d) if flip else (-d, d)
            parts.append(beam((xa, y0, z), (xb, y1, z), BRACE_WIDTH, "brace"))

    # Insulators of the three top phases hang from the middle of the bottom struts.
    for y in TOP_PHASES_Y:
        parts.append(prism((0.0, y, ARM_BOTTOM_Z), (0.0, y, ARM_BOTTOM_Z - INSULATOR_LENGTH),
                           INSULATOR_RADIUS, 8, "insulator"))

    # Two lower cross-arms (a second circuit): triangular trusses from the body at
    # 15 m to a tip at y = +-4.5, tied back to the body top.
    for sy in (-1, 1):
        h = body_half_width(LOWER_ARM_Z)
        tip = (0.0, sy * LOWER_ARM_TIP_Y, LOWER_ARM_Z)
        root_tie = (0.0, sy * BODY_HALF_WIDTH_TOP, BODY_TOP_Z)
        roots = [(sx * h / 2, sy * h, LOWER_ARM_Z) for sx in (-1, 1)]
        for root in roots:
            parts.append(beam(root, tip, CHORD_WIDTH, "chord"))
        parts.append(beam(root_tie, tip, CHORD_WIDTH, "chord"))
        ts = [0.0, 1.0 / 3.0, 2.0 / 3.0]
        for i, t in enumerate(ts[1:], start=1):
            c = [lerp(root, tip, t) for root in roots]
            k = lerp(root_tie, tip, t)
            parts.append(beam(c[0], c[1], BRACE_WIDTH, "strut"))
            for ci in c:
                parts.append(beam(k, ci, BRACE_WIDTH, "strut"))
            k_prev = lerp(root_tie, tip, ts[i - 1])
            for ci in c:
                parts.append(beam(k_prev, ci, BRACE_WIDTH, "brace"))
        parts.append(prism(tip, (0.0, sy * LOWER_ARM_TIP_Y, LOWER_ARM_Z - INSULATOR_LENGTH),
                           INSULATOR_RADIUS, 8, "insulator"))

    # Earth-wire peaks above the window legs, each ending in a short vertical finial
    # whose top is the shield wire's attachment point.
    for sy in (-1, 1):
        apex = (0.0, sy * PEAK_Y, PEAK_APEX_Z)
        for sx in (-1, 1):
            for y in (PEAK_Y - ARM_PANEL, PEAK_Y + ARM_PANEL):
                parts.append(beam((sx * d, sy * y, ARM_TOP_Z), apex, STRUT_WIDTH, "peak"))
        parts.append(prism((0.0, sy * PEAK_Y, PEAK_APEX_Z - 0.2),
                           (0.0, sy * PEAK_Y, PEAK_TOP_Z), 0.1, 8, "finial"))
    return parts


# ----------------------------------------------------------------------------------
# The tree, the building and the hill.

def tree():
    trunk = prism((0.0, 0.0, 0.0), (0.0, 0.0, 3.0), 0.3, 12, "trunk")
    crown = ellipsoid((0.0, 0.0, 5.5), (2.5, 2.5, 3.0), 16, 12, "crown")
    return [trunk, crown]


def building():
    """A 12 m x 8 m house, walls 6 m high, a gable roof with its ridge along x at 9 m."""
    s = Solid("building")
    hx, hy, wall, ridge = 6.0, 4.0, 6.0, 9.0
    b = [s.vertex((x, y, 0.0)) for x, y in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
    e = [s.vertex((x, y, wall)) for x, y in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
    r = [s.vertex((-hx, 0.0, ridge)), s.vertex((hx, 0.0, ridge))]
    s.quad(b[0], b[3], b[2], b[1])          # floor, facing down
    s.quad(b[0], b[1], e[1], e[0])          # wall y = -4
    s.quad(b[2], b[3], e[3], e[2])          # wall y = +4
    s.quad(b[1], b[2], e[2], e[1])          # gable wall x = +6 ...
    s.tri(e[1], e[2], r[1])                 # ... and its gable
    s.quad(b[3], b[0], e[0], e[3])          # gable wall x = -6 ...
    s.tri(e[3], e[0], r[0])                 # ... and its gable
    s.quad(e[0], e[1], r[1], r[0])          # roof, south slope
    s.quad(e[2], e[3], r[0], r[1])          # roof, north slope
    return [s.check()]


HILL_HALF_SIZE = 20.0
HILL_CELLS = 80  # 0.5 m
HILL_EDGE_BLEND = 4.0
# (height m, x m, y m, sigma m)
HILL_BUMPS = [(8.0, -4.0, -3.0, 5.0), (4.0, 9.0, 8.0, 4.0), (3.0, -11.0, 10.0, 3.5)]


def smoothstep(t):
    t = min(max(t, 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


def hill_height(x, y):
    """Sum of Gaussians, blended to exactly 0 at the patch edge over the outer 4 m."""
    h = sum(a * math.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2.0 * s * s))
            for a, cx, cy, s in HILL_BUMPS)
    edge = HILL_HALF_SIZE - max(abs(x), abs(y))
    return h * smoothstep(edge / HILL_EDGE_BLEND)


def hill():
    """The height field as a closed solid: the surface, closed underneath by a fan at
    z = 0 (the surface meets z = 0 along the whole edge)."""
    s = Solid("hill")
    n, a = HILL_CELLS, HILL_HALF_SIZE
    step = 2 * a / n
    idx = {}
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = -a + i * step, -a + j * step
            edge = i in (0, n) or j in (0, n)
            idx[i, j] = s.vertex((x, y, 0.0 if edge else hill_height(x, y)))
    for j in range(n):
        for i in range(n):
            s.quad(idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1])
    # The rim counter-clockwise seen from above, fanned from the centre downwards.
    rim = ([idx[i, 0] for i in range(n)] + [idx[n, j] for j in range(n)] +
           [idx[i, n] for i in range(n, 0, -1)] + [idx[0, j] for j in range(n, 0, -1)])
    centre = s.vertex((0.0, 0.0, 0.0))
    for k in range(len(rim)):
        s.tri(centre, rim[(k + 1) % len(rim)], rim[k])
    return [s.check()]


# ----------------------------------------------------------------------------------
# Output.

def fmt(c):
    text = f"{round(c, DECIMALS):.{DECIMALS}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def write_obj(path, name, description, parts):
    lines = [f"# {name}: {description}",
             "# Generated by tools/generate_meshes.py; do not edit. Metres, z up.",
             f"o {name}"]
    index = {}
    vertex_lines = []
    face_lines = []
    for part in parts:
        local = []
        for p in part.vertices:
            key = tuple(fmt(c) for c in p)
            if key not in index:
                index[key] = len(index) + 1
                vertex_lines.append("v " + " ".join(key))
            local.append(index[key])
        for a, b, c in part.triangles:
            face_lines.append(f"f {local[a]} {local[b]} {local[c]}")
    assert len(face_lines) < 20000, f"{name}: {len(face_lines)} triangles is too many"
    with open(path, "w", encoding="ascii", newline="\n") as out:
        out.write("\n".join(lines + vertex_lines + face_lines) + "\n")
    return len(vertex_lines), len(face_lines)


MESHES = [
    ("lattice_tower", "a 31 m lattice transmission tower with a cross-arm over a window "
     "(three phases), two lower cross-arms and two earth-wire peaks", lattice_tower),
    ("tree", "a 8.5 m broadleaf tree, trunk and crown", tree),
    ("building", "a 12 m x 8 m house with a gable roof, 9 m to the ridge", building),
    ("hill", "a 40 m x 40 m terrain patch, a sum of Gaussians up to 8 m", hill),
]


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(root, "meshes"),
                        help="folder to write into (default: meshes/ of the repository)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for name, description, build in MESHES:
        v, f = write_obj(os.path.join(args.out, name + ".obj"), name, description, build())
        print(f"{name}.obj: {v} vertices, {f} triangles", file=sys.stderr)


if __name__ == "__main__":
    main()
