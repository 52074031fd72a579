#!/usr/bin/env python3
"""make_blade.py OUT.stl [options]: an ASCII STL blade for fix mca/mesh (examples/tillage).

The blade's cutting edge lies on the y axis from y = -overhang to width + overhang, at x = z = 0;
the blade rises from it in the x-z plane, its face towards +x (the direction of travel of
in.tillage).  Its profile starts at the rake angle (from the horizontal, measured in front of
the blade: 90 = vertical, 45 = an inclined chisel leaning back) and may curve forward with a
radius (a mouldboard-like face that lifts and turns the soil): the direction of the profile at
arc length s is (-cos(theta), sin(theta)) with theta = rake + s / radius.

  make_blade.py blade.stl --height 0.035 --width 0.02 --rake 60 --radius 0.04 --segments 12

Only the standard library is used (any python3)."""
import argparse
import math


def profile(height, rake_deg, radius, segments):
    """points (x, z) of the blade's profile from the edge, up to the given height"""
    theta0 = math.radians(rake_deg)
    points = [(0.0, 0.0)]
    if radius <= 0.0:
        length = height / math.sin(theta0)
        for k in range(1, segments + 1):
            s = length * k / segments
            points.append((-s * math.cos(theta0), s * math.sin(theta0)))
        return points
    # the arc x = -radius (sin(theta) - sin(theta0)), z = radius (cos(theta0) - cos(theta)),
    # up to the angle where z reaches the height
    top = math.cos(theta0) - height / radius
    if top < -1.0:
        raise SystemExit("make_blade.py: the profile turns down before reaching the height; "
                         "use a larger --radius")
    theta1 = math.acos(top)
    for k in range(1, segments + 1):
        theta = theta0 + (theta1 - theta0) * k / segments
        points.append((-radius * (math.sin(theta) - math.sin(theta0)),
                       radius * (math.cos(theta0) - math.cos(theta))))
    return points


def write_stl(path, points, y0, y1):
    with open(path, "w") as out:
        out.write("solid blade\n")
        for (xa, za), (xb, zb) in zip(points, points[1:]):
            quad = [(xa, y0, za), (xa, y1, za), (xb, y1, zb), (xb, y0, zb)]
            # face normal towards +x (the soil in front of the blade)
            nx, nz = zb - za, -(xb - xa)
            norm = math.hypot(nx, nz) or 1.0
            for tri in ((quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])):
                out.write(f" facet normal {nx / norm:.6g} 0 {nz / norm:.6g}\n  outer loop\n")
                for v in tri:
                    out.write(f"   vertex {v[0]:.17g} {v[1]:.17g} {v[2]:.17g}\n")
                out.write("  endloop\n endfacet\n")
        out.write("endsolid blade\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out")
    p.add_argument("--height", type=float, default=0.035, help="height above the edge [m]")
    p.add_argument("--width", type=float, default=0.02, help="width across y [m]")
    p.add_argument("--overhang", type=float, default=0.005,
                   help="extra width on both sides (a periodic bed needs it) [m]")
    p.add_argument("--rake", type=float, default=90.0, help="rake angle at the edge [deg]")
    p.add_argument("--radius", type=float, default=0.0, help="curvature radius (0: flat) [m]")
    p.add_argument("--segments", type=int, default=8, help="facets along the profile")
    a = p.parse_args()
    if not 0.0 < a.rake < 180.0:
        raise SystemExit(f"make_blade.py: --rake must be between 0 and 180 degrees, got {a.rake}")
    if a.height <= 0.0 or a.width <= 0.0 or a.segments < 1:
        raise SystemExit("make_blade.py: --height and --width must be > 0, --segments >= 1")
    points = profile(a.height, a.rake, a.radius, a.segments)
    write_stl(a.out, points, -a.overhang, a.width + a.overhang)
    print(f"make_blade.py: {2 * (len(points) - 1)} triangles in {a.out}")


if __name__ == "__main__":
    main()
