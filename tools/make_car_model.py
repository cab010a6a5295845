#!/usr/bin/env python3
"""Writes assets/models/compact_car.obj (+ .mtl): the car the renderer draws,
in metres, x forward, y left, z up, origin on the ground under the CG.

Dimensions follow assets/vehicles/compact_car.json (a = 0.884 m, b = 1.509 m,
tracks 1.39 / 1.42 m) and the tyre (R0 = 0.3135 m, width 0.205 m). The shape
is a small hatchback, 3.95 m long and 1.56 m wide:
- the body is lofted through cross-sections along x (rounded sides, a
  beltline, wheel arches cut into its lower edge over each hub);
- the greenhouse (windscreen, side windows, rear window) is glass under a
  painted roof;
- head lamps and tail lamps are emissive (Ke), a number plate and mirrors;
- the wheels are separate objects (wheel_fl, wheel_fr, wheel_rl, wheel_rr)
  centred on their hubs: a tyre with rounded shoulders, a silver rim with
  five spokes (so that spin shows), a dark inner face.
Smooth surfaces carry their own vertex normals; flat parts get one normal
per face. The loader (render/vehicle_model.cpp) uses them as they are."""
import math
import os

from mesh_vectors import sub, cross, unit

A, B, TF, TR, R0, W = 0.884, 1.509, 1.39, 1.42, 0.3135, 0.205
ARCH_R = R0 + 0.055  # wheel-arch radius: the tyre's top clears it by 5.5 cm
out_dir = os.path.join(os.path.dirname(__file__), "..", "assets", "models")

verts, normals, lines = [], [], []


def vertex(p, n):
    verts.append(p)
    normals.append(unit(n))
    return len(verts)


def face(idx, mat):
    lines.append(f"usemtl {mat}")
    lines.append("f " + " ".join(f"{i}//{i}" for i in idx))


def flat(points, mat):
    """A flat polygon (convex, listed in order) with its own face normal."""
    n = cross(sub(points[1], points[0]), sub(points[2], points[0]))
    if math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2) < 1e-12:
        n = cross(sub(points[2], points[0]), sub(points[3], points[0]))
    face([vertex(p, n) for p in points], mat)


def grid_surface(grid, material, closed=False):
    """Quads over a grid of points (rows along x, columns around a section),
    shaded smooth: each vertex's normal averages the faces around it.
    material(i, j) names the material of the quad at row i, column j."""
    rows, cols = len(grid), len(grid[0])
    ncols = cols if closed else cols - 1
    acc = [[(0.0, 0.0, 0.0) for _ in range(cols)] for _ in range(rows)]
    quads = []
    for i in range(rows - 1):
        for j in range(ncols):
            k = (j + 1) % cols
            q = [(i, j), (i + 1, j), (i + 1, k), (i, k)]
            p = [grid[a][b] for a, b in q]
            n = cross(sub(p[2], p[0]), sub(p[3], p[1]))
            for a, b in q:
                acc[a][b] = tuple(acc[a][b][c] + n[c] for c in range(3))
            quads.append((q, material(i, j)))
    index = {}
    for q, mat in quads:
        ids = []
        for a, b in q:
            key = (a, b, mat)  # a material edge is a crease: its own vertices
            if key not in index:
                index[key] = vertex(grid[a][b], acc[a][b])
            ids.append(index[key])
        face(ids, mat)


def box(x0, x1, y0, y1, z0, z1, mat):
    c = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    for f in [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]:
        flat([c[i] for i in f], mat)


# --- body -------------------------------------------------------------------
# Side profile: x station, sill height, beltline height, half-width at the
# waist. The nose and tail are rounded by lower, narrower stations.
PROFILE = [(-2.26, 0.36, 0.80, 0.60), (-2.24, 0.28, 0.88, 0.70), (-2.18, 0.24, 0.93, 0.76),
           (-2.00, 0.22, 0.96, 0.78), (0.20, 0.22, 0.96, 0.78), (0.60, 0.22, 0.93, 0.78),
           (1.10, 0.22, 0.86, 0.77), (1.45, 0.24, 0.80, 0.75), (1.62, 0.27, 0.73, 0.71),
           (1.69, 0.32, 0.64, 0.62)]


def profile_at(x):
    for (x0, *a), (x1, *b) in zip(PROFILE, PROFILE[1:]):
        if x0 <= x <= x1:
            t = (x - x0) / (x1 - x0)
            t = t * t * (3 - 2 * t)  # smooth between stations
            return [a[k] + (b[k] - a[k]) * t for k in range(3)]
    raise ValueError(x)


def sill_with_arches(x, sill):
    """The body's lower edge: the sill, raised over each wheel into an arch."""
    z = sill
    for hub in (A, -B):
        d = x - hub
        if abs(d) < ARCH_R:
            z = max(z, R0 + math.sqrt(ARCH_R ** 2 - d * d))
    return z


def body_stations():
    xs = [PROFILE[0][0] + k * 0.04 for k in range(int((PROFILE[-1][0] - PROFILE[0][0]) / 0.04) + 1)]
    if xs[-1] < PROFILE[-1][0] - 1e-9:
        xs.append(PROFILE[-1][0])
    for hub in (A, -B):  # the arch's ends exactly on a station
        xs += [hub - ARCH_R, hub + ARCH_R]
    return sorted(set(round(x, 6) for x in xs))


# A cross-section from the left sill round the top to the right sill: the
# side bulges out below the beltline and tucks in at the shoulder.
SECTION = [(0.00, 0.94), (0.30, 1.00), (0.62, 0.99), (0.90, 0.96), (1.00, 0.93)]  # (height share, width share)


def section(x):
    sill, belt, w = profile_at(x)
    bottom = sill_with_arches(x, sill)
    left = [(x, w * ws, bottom + (belt - bottom) * hs) for hs, ws in SECTION]
    right = [(px, -py, pz) for px, py, pz in reversed(left)]
    return left + right, bottom


stations = body_stations()
sections = [section(x) for x in stations]
lines.append("o body")
# The quad across the top (between the beltlines) is the bonnet, the boot lid
# and, under the greenhouse, the car's inside: a crease at the beltline.
grid_surface([s for s, _ in sections], lambda i, j: "lid" if j == len(SECTION) - 1 else "paint")
# The underside (flat, dark) and the two end caps.
for (s0, _), (s1, _) in zip(sections, sections[1:]):
    flat([s0[0], s1[0], s1[-1], s0[-1]], "underbody")
for s, _ in (sections[0], sections[-1]):
    c = tuple(sum(p[k] for p in s) / len(s) for k in range(3))
    for p, q in zip(s, s[1:] + s[:1]):
        flat([c, p, q], "paint")
WS_BASE, RW_BASE = 0.55, -1.98  # x of the windscreen's and the rear window's foot

# --- greenhouse -------------------------------------------------------------
# x, roof height, half-width at the roof; from the rear window's foot to the
# windscreen's foot (height 0 at both: the glass meets the beltline).
ROOF = [(RW_BASE, 0.0, 0.0), (-1.78, 0.34, 0.57), (-1.55, 0.46, 0.60), (-1.10, 0.50, 0.62),
        (-0.30, 0.50, 0.62), (-0.05, 0.45, 0.62), (0.30, 0.20, 0.67), (WS_BASE, 0.0, 0.0)]
lines.append("o cabin")
rows = []
for x, h, wr in ROOF:
    _, belt, w = profile_at(x)
    wb = w * SECTION[-1][1]
    wt = wr if h > 0 else wb
    rows.append([(x, wb, belt), (x, wt, belt + h), (x, -wt, belt + h), (x, -wb, belt)])
roof_rows = range(2, 5)  # between these stations the top is roof, not glass
grid_surface(rows, lambda i, j: "paint" if j == 1 and i in roof_rows else "glass")
# The C pillars: the side glass's rearmost piece is painted (a hatchback's
# rear quarter), slightly proud of the glass.
for i in (1,):
    for sgn in (1, -1):
        p0, p1 = rows[i][0 if sgn > 0 else 3], rows[i][1 if sgn > 0 else 2]
        q0, q1 = rows[i + 1][0 if sgn > 0 else 3], rows[i + 1][1 if sgn > 0 else 2]
        out = 0.004 * sgn
        flat([(p0[0], p0[1] + out, p0[2]), (q0[0], q0[1] + out, q0[2]), (q1[0], q1[1] + out, q1[2]),
              (p1[0], p1[1] + out, p1[2])], "paint")

# --- lamps, plate, mirrors --------------------------------------------------
lines.append("o lamps")
for sgn in (1, -1):
    ya, yb = sorted((0.36 * sgn, 0.58 * sgn))
    box(1.64, 1.705, ya, yb, 0.52, 0.61, "headlamp")
    box(-2.28, -2.20, ya, yb, 0.66, 0.78, "taillamp")
lines.append("o details")
box(-2.275, -2.24, -0.26, 0.26, 0.46, 0.58, "plate")
box(1.675, 1.70, -0.30, 0.30, 0.36, 0.44, "underbody")  # front grille
# The door mirrors: a housing on an arm, both rooted inside the door's top
# (the body's half-width there is about 0.72 m, the beltline 0.94 m).
for sgn in (1, -1):
    ya, yb = sorted((0.68 * sgn, 0.80 * sgn))
    box(0.42, 0.50, ya, yb, 0.92, 0.97, "paint")  # the arm
    ya, yb = sorted((0.78 * sgn, 0.90 * sgn))
    box(0.40, 0.50, ya, yb, 0.93, 1.04, "paint")  # the housing
    ya, yb = sorted((0.785 * sgn, 0.895 * sgn))
    box(0.395, 0.40, ya, yb, 0.94, 1.03, "glass")  # its glass, facing back


# --- wheels -----------------------------------------------------------------
# A lathe profile (radius, offset along the axle towards the outer face),
# swept round the axle; the outer face gets a rim with five spokes.
def wheel(name, cx, cy, outward):
    n = 28
    half = W / 2
    lathe = [(0.215, -0.090, "tyre"), (0.290, -half, "tyre"), (R0 - 0.012, -0.094, "tyre"), (R0, -0.070, "tyre"),
             (R0, 0.070, "tyre"), (R0 - 0.012, 0.094, "tyre"), (0.290, half, "tyre"), (0.215, 0.090, "tyre"),
             (0.200, 0.080, "rim"), (0.185, 0.055, "rim")]
    lines.append(f"o {name}")

    def at(r, off, ang):
        return (cx + r * math.cos(ang), cy + off * outward, R0 + r * math.sin(ang))

    grid = [[at(r, off, 2 * math.pi * s / n) for s in range(n)] for r, off, _ in lathe]
    grid_surface(grid, lambda i, j: lathe[i][2], closed=True)
    # The dish inside the rim (dark) and the inner face (closed, dark).
    for s in range(n):
        a0, a1 = 2 * math.pi * s / n, 2 * math.pi * (s + 1) / n
        flat([at(0.185, 0.055, a0), at(0.185, 0.055, a1), at(0.0, 0.040, a1)], "rim_dark")
        flat([at(0.215, -0.090, a1), at(0.215, -0.090, a0), at(0.0, -0.090, a0)], "rim_dark")
    # Five spokes and a hub cap, standing proud of the dish.
    for k in range(5):
        a = 2 * math.pi * k / 5
        c, s_ = math.cos(a), math.sin(a)
        pts = []
        for r, w_ in ((0.05, 0.030), (0.19, 0.020)):
            for sgn in (1, -1):
                pts.append((r * c - sgn * w_ * s_, r * s_ + sgn * w_ * c))
        quad = [pts[0], pts[2], pts[3], pts[1]]
        top = [(cx + u, cy + 0.072 * outward, R0 + v_) for u, v_ in quad]
        bot = [(cx + u, cy + 0.050 * outward, R0 + v_) for u, v_ in quad]
        flat(top, "rim")
        for p, q, pb, qb in zip(top, top[1:] + top[:1], bot, bot[1:] + bot[:1]):
            flat([p, q, qb, pb], "rim")
    for s in range(12):
        a0, a1 = 2 * math.pi * s / 12, 2 * math.pi * (s + 1) / 12
        flat([at(0.055, 0.074, a0), at(0.055, 0.074, a1), at(0.0, 0.076, a1)], "rim")


wheel("wheel_fl", A, TF / 2, 1)
wheel("wheel_fr", A, -TF / 2, -1)
wheel("wheel_rl", -B, TR / 2, 1)
wheel("wheel_rr", -B, -TR / 2, -1)

# name, diffuse, emission (lamps), specular strength, shininess
MATERIALS = [("paint", (0.80, 0.12, 0.10), None, 0.40, 40), ("lid", (0.80, 0.12, 0.10), None, 0.40, 40),
             ("glass", (0.10, 0.14, 0.20), None, 0.70, 90), ("underbody", (0.06, 0.06, 0.07), None, 0.05, 8),
             ("tyre", (0.07, 0.07, 0.07), None, 0.08, 6), ("rim", (0.78, 0.79, 0.82), None, 0.60, 60),
             ("rim_dark", (0.16, 0.16, 0.17), None, 0.10, 8), ("plate", (0.92, 0.92, 0.88), None, 0.10, 8),
             ("headlamp", (1.0, 0.97, 0.86), (1.0, 0.97, 0.86), 0.50, 60),
             ("taillamp", (0.85, 0.06, 0.05), (0.85, 0.06, 0.05), 0.50, 60)]

os.makedirs(out_dir, exist_ok=True)
with open(os.path.join(out_dir, "compact_car.mtl"), "w") as f:
    f.write("# lksim compact car materials, generated by tools/make_car_model.py\n")
    for name, kd, ke, ks, ns in MATERIALS:
        f.write(f"newmtl {name}\nKd {kd[0]:.3f} {kd[1]:.3f} {kd[2]:.3f}\nKs {ks:.2f} {ks:.2f} {ks:.2f}\nNs {ns}\n")
        if ke:
            f.write(f"Ke {ke[0]:.3f} {ke[1]:.3f} {ke[2]:.3f}\n")
        f.write("\n")
with open(os.path.join(out_dir, "compact_car.obj"), "w") as f:
    f.write("# lksim compact car, generated by tools/make_car_model.py\nmtllib compact_car.mtl\n")
    for x, y, z in verts:
        f.write(f"v {x:.4f} {y:.4f} {z:.4f}\n")
    for x, y, z in normals:
        f.write(f"vn {x:.4f} {y:.4f} {z:.4f}\n")
    f.write("\n".join(lines) + "\n")
print(f"compact_car.obj: {len(verts)} vertices, {sum(1 for l in lines if l.startswith('f '))} faces")
