#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the 3D view's models as Wavefront OBJ (python3, no extra packages):

  rocket.obj  the ofs-1 of docs/design.md, 7.2: 12 m long, 1.2 m across, engine bell, slender body,
              nose cone and four fins; origin at the nozzle's exit, +Y the thrust axis.
  pad.obj     the launch pad (a raised slab with a flame pit under the rocket, its top 0.6 m
              above the ground) and the service tower; origin where the rocket stands, +Y up.

Vertex colours ride on the vertices ("v x y z r g b", which assimp reads), so each file is
self-contained. The generated files are committed: the build never needs python.
Run: python3 resources/models/make_models.py
"""
import math
import os


class Obj:
    def __init__(self, comment):
        self.lines = [f"# {comment}", "# written by resources/models/make_models.py"]
        self.nv = 0
        self.nn = 0

    def vertex(self, p, colour):
        self.lines.append("v %.4f %.4f %.4f %.3f %.3f %.3f" % (*p, *colour))
        self.nv += 1
        return self.nv

    def normal(self, n):
        length = math.sqrt(sum(c * c for c in n)) or 1.0
        self.lines.append("vn %.4f %.4f %.4f" % tuple(c / length for c in n))
        self.nn += 1
        return self.nn

    def face(self, vertices):
        """vertices: (vertex index, normal index) pairs, counter-clockwise seen from outside."""
        self.lines.append("f " + " ".join(f"{v}//{n}" for v, n in vertices))

    def quad(self, corners, colour):
        """A flat quad (four corners, counter-clockwise from outside)."""
        a, b, c = corners[0], corners[1], corners[2]
        u = [b[i] - a[i] for i in range(3)]
        w = [c[i] - a[i] for i in range(3)]
        n = self.normal([u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]])
        self.face([(self.vertex(p, colour), n) for p in corners])

    def box(self, lo, hi, colour):
        x0, y0, z0 = lo
        x1, y1, z1 = hi
        self.quad([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], colour)  # +z
        self.quad([(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)], colour)  # -z
        self.quad([(x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1)], colour)  # +x
        self.quad([(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)], colour)  # -x
        self.quad([(x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)], colour)  # +y
        self.quad([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)], colour)  # -y

    def beam(self, a, b, width, colour):
        """A square beam from point a to point b (for the tower's braces)."""
        d = [b[i] - a[i] for i in range(3)]
        length = math.sqrt(sum(c * c for c in d))
        d = [c / length for c in d]
        ref = [0, 1, 0] if abs(d[1]) < 0.9 else [1, 0, 0]
        u = cross(d, ref)
        u = [c / math.sqrt(sum(x * x for x in u)) for c in u]
        v = cross(d, u)
        h = width / 2
        ring = lambda p: [[p[i] + (su * u[i] + sv * v[i]) * h for i in range(3)]
                          for su, sv in ((1, 1), (-1, 1), (-1, -1), (1, -1))]
        ra, rb = ring(a), ring(b)
        for k in range(4):
            j = (k + 1) % 4
            self.quad([ra[k], ra[j], rb[j], rb[k]], colour)

    def surface_of_revolution(self, profile, segments, colour_at):
        """profile: (radius, y) pairs bottom to top; smooth normals around, a ring per pair."""
        rings = []
        for k, (r, y) in enumerate(profile):
            # The slope of the profile here gives the normal's tilt.
            r0, y0 = profile[max(k - 1, 0)]
            r1, y1 = profile[min(k + 1, len(profile) - 1)]
            dr, dy = r1 - r0, y1 - y0
            ring = []
            for s in range(segments + 1):
                a = 2 * math.pi * s / segments
                c, sn = math.cos(a), math.sin(a)
                v = self.vertex((r * c, y, r * sn), colour_at(a, y))
                n = self.normal((dy * c, -dr, dy * sn))
                ring.append((v, n))
            rings.append(ring)
        for lower, upper in zip(rings, rings[1:]):
            for s in range(segments):
                self.face([lower[s], upper[s], upper[s + 1], lower[s + 1]])

    def write(self, path):
        with open(path, "w") as f:
            f.write("\n".join(self.lines) + "\n")


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


WHITE = (0.92, 0.92, 0.90)
BLACK = (0.10, 0.10, 0.11)
RED = (0.75, 0.12, 0.10)
METAL = (0.35, 0.33, 0.32)
CONCRETE = (0.58, 0.57, 0.54)
TOWER = (0.78, 0.30, 0.10)


def rocket():
    obj = Obj("ofs-1 rocket: 12 m long, 1.2 m diameter, +Y thrust axis, origin at the nozzle exit")
    radius = 0.6
    # The engine bell: 0.5 m at the exit narrowing to the throat under the body.
    bell = [(0.50, 0.00), (0.42, 0.25), (0.32, 0.55), (0.26, 0.80)]
    obj.surface_of_revolution(bell, 24, lambda a, y: METAL)
    obj.surface_of_revolution([(0.26, 0.80), (radius, 0.80)], 24, lambda a, y: METAL)
    # The body: black and white quarters (the roll pattern of early rockets) so that a turn
    # about the long axis can be seen.
    def roll_pattern(a, y):
        quarter = int((a % (2 * math.pi)) / (math.pi / 2)) % 4
        band = 1 if 4.6 < y < 5.4 else 0
        return BLACK if (quarter % 2) ^ band else WHITE
    body = [(radius, 0.80 + 8.7 * k / 12) for k in range(13)]
    obj.surface_of_revolution(body, 32, roll_pattern)
    # The nose cone: an ogive from the body to the tip at 12 m.
    nose = []
    for k in range(13):
        t = k / 12
        nose.append((max(radius * math.sqrt(1 - t * t) * (1 - 0.15 * t), 0.0), 9.5 + 2.5 * t))
    obj.surface_of_revolution(nose, 32, lambda a, y: RED if y > 10.2 else WHITE)
    # Four fins: trapezoids from the body's foot, 0.08 m thick.
    for k in range(4):
        a = math.pi / 4 + k * math.pi / 2
        c, s = math.cos(a), math.sin(a)
        t = 0.04
        px, pz = -s * t, c * t  # across the fin
        profile = [(radius, 0.8), (1.55, 0.2), (1.55, 1.4), (radius, 3.2)]
        pts = [(r * c, y, r * s) for r, y in profile]
        front = [(p[0] + px, p[1], p[2] + pz) for p in pts]
        back = [(p[0] - px, p[1], p[2] - pz) for p in pts]
        obj.quad(front, RED)
        obj.quad(list(reversed(back)), RED)
        for i in range(4):
            j = (i + 1) % 4
            obj.quad([back[i], back[j], front[j], front[i]], RED)
    return obj


def pad():
    obj = Obj("launch pad and service tower; origin where the rocket stands, +Y up")
    top, bottom, half, pit = 0.6, -1.5, 12.0, 1.6
    # The slab, framed around the flame pit under the rocket.
    obj.box((-half, bottom, -half), (half, top, -pit), CONCRETE)
    obj.box((-half, bottom, pit), (half, top, half), CONCRETE)
    obj.box((-half, bottom, -pit), (-pit, top, pit), CONCRETE)
    obj.box((pit, bottom, -pit), (half, top, pit), CONCRETE)
    # The pit's floor, dark with soot, below the ground.
    obj.box((-pit, bottom - 0.5, -pit), (pit, bottom, pit), BLACK)
    # Four hold-down posts the rocket's base rests between.
    for x, z in ((1.75, 0.0), (-1.75, 0.0), (0.0, 1.75), (0.0, -1.75)):
        obj.box((x - 0.15, top, z - 0.15), (x + 0.15, top + 0.5, z + 0.15), METAL)
    # The tower: four posts, a brace at every storey, an arm reaching to the rocket.
    cx, w, height = 5.0, 0.9, 16.0
    posts = [(cx - w, -w), (cx + w, -w), (cx + w, w), (cx - w, w)]
    for x, z in posts:
        obj.box((x - 0.12, top, z - 0.12), (x + 0.12, top + height, z + 0.12), TOWER)
    storeys = 8
    for k in range(storeys):
        y0 = top + height * k / storeys
        y1 = top + height * (k + 1) / storeys
        for i in range(4):
            a, b = posts[i], posts[(i + 1) % 4]
            obj.beam((a[0], y0, a[1]), (b[0], y1, b[1]), 0.1, TOWER)
            obj.beam((a[0], y1, a[1]), (b[0], y1, b[1]), 0.1, TOWER)
    obj.box((cx - w - 0.1, top + height, -w - 0.1), (cx + w + 0.1, top + height + 0.3, w + 0.1),
            TOWER)
    obj.box((0.75, 10.0, -0.25), (cx - w, 10.4, 0.25), TOWER)
    return obj


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    rocket().write(os.path.join(here, "rocket.obj"))
    pad().write(os.path.join(here, "pad.obj"))
