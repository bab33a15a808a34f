#!/usr/bin/python3
"""Writes town.geojson: an invented town of 36 buildings for scenarios/town.yaml.

Footprints are laid out in local east-north metres around ORIGIN and written
as lon/lat (7 decimals, about 1 cm) the way an OpenStreetMap export carries
them: `height`, `building:levels` or neither (default_height), `min_height`
for a raised part. Mixed shapes: L-shapes, rotated blocks, courtyards (U),
hexagons, a round tower (a 20-gon), small houses, and a street canyon of two
long blocks 8 m apart (narrower than 2 d0 = 10 m). Everything lies between
115 m and 330 m from the origin, clear of the launch area. Run once; the
output is committed:  /usr/bin/python3 scenarios/data/make_town.py
"""
import json
import math
import pathlib
import random

ORIGIN = (8.5417, 47.3769)  # lon, lat, degrees (the frame's origin; the town is invented)
A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)


def to_lonlat(east, north):
    phi = math.radians(ORIGIN[1])
    s2 = math.sin(phi) ** 2
    m = A * (1 - E2) / (1 - E2 * s2) ** 1.5
    n = A / math.sqrt(1 - E2 * s2)
    return (round(ORIGIN[0] + math.degrees(east / (n * math.cos(phi))), 7),
            round(ORIGIN[1] + math.degrees(north / m), 7))


def place(points, angle, cx, cy):
    c, s = math.cos(angle), math.sin(angle)
    return [(cx + c * x - s * y, cy + s * x + c * y) for x, y in points]


def rect(w, d):
    return [(-w / 2, -d / 2), (w / 2, -d / 2), (w / 2, d / 2), (-w / 2, d / 2)]


def ell(a, b, t):
    return [(0, 0), (a, 0), (a, t), (t, t), (t, b), (0, b)]


def courtyard(w, d, t):
    return [(0, 0), (w, 0), (w, d), (w - t, d), (w - t, t), (t, t), (t, d), (0, d)]


def ngon(r, k, phase=0.0):
    return [(r * math.cos(phase + 2 * math.pi * i / k), r * math.sin(phase + 2 * math.pi * i / k)) for i in range(k)]


def main():
    rng = random.Random(18)
    buildings = []  # (footprint in metres, properties)
    # The street canyon: two 80 m blocks 8 m apart, along 15 degrees.
    canyon = math.radians(15)
    for side, height in ((1, 45), (-1, 50)):
        block = [(120, side * 4), (200, side * 4), (200, side * 20), (120, side * 20)]
        buildings.append((place(block, canyon, 0, 0), {"building": "yes", "height": height}))
    kinds = (["ell"] * 9 + ["rect"] * 10 + ["court"] * 2 + ["hex"] * 2 + ["house"] * 5 + ["levels"] * 4
             + ["raised"] + ["tower"])
    centres = [(160 * math.cos(canyon) + 0, 160 * math.sin(canyon))]
    for kind in kinds:
        for _ in range(1000):
            r = rng.uniform(125, 320)
            theta = rng.uniform(0, 2 * math.pi)
            cx, cy = r * math.cos(theta), r * math.sin(theta)
            if all(math.hypot(cx - x, cy - y) > 48 for x, y in centres) and abs(math.degrees(theta) % 360 - 15) > 12:
                break
        centres.append((cx, cy))
        angle = rng.uniform(0, math.pi)
        if kind == "ell":
            shape = ell(rng.uniform(22, 34), rng.uniform(18, 30), rng.uniform(8, 12))
            shape = [(x - 12, y - 12) for x, y in shape]
            props = {"building": "apartments", "height": round(rng.uniform(18, 58), 1)}
        elif kind == "rect":
            shape = rect(rng.uniform(14, 32), rng.uniform(10, 20))
            props = {"building": "commercial", "height": round(rng.uniform(12, 55), 1)}
        elif kind == "court":
            shape = [(x - 15, y - 15) for x, y in courtyard(30, 28, 9)]
            props = {"building": "school", "building:levels": 4}
        elif kind == "hex":
            shape = ngon(rng.uniform(8, 13), 6, angle)
            props = {"building": "yes", "height": round(rng.uniform(20, 45), 1)}
        elif kind == "house":
            shape = rect(rng.uniform(8, 12), rng.uniform(7, 10))
            props = {"building": "house"}  # no height: default_height
        elif kind == "levels":
            shape = rect(rng.uniform(12, 22), rng.uniform(10, 16))
            props = {"building": "residential", "building:levels": str(rng.randint(3, 12))}
        elif kind == "raised":
            shape = rect(24, 14)
            props = {"building:part": "yes", "min_height": 20, "height": 35}
        else:  # a round tower, as OSM draws one: a polygon of 20 corners
            shape = ngon(9, 20)
            props = {"building": "tower", "height": 58}
        buildings.append((place(shape, angle, cx, cy), props))
    features = []
    for k, (footprint, props) in enumerate(buildings):
        ring = [to_lonlat(x, y) for x, y in footprint]
        ring.append(ring[0])
        features.append({"type": "Feature", "id": f"way/{1000 + k}", "properties": props,
                         "geometry": {"type": "Polygon", "coordinates": [ring]}})
    out = pathlib.Path(__file__).with_name("town.geojson")
    text = json.dumps({"type": "FeatureCollection", "features": features}, indent=None, separators=(",", ":"))
    out.write_text(text.replace('{"type":"Feature"', '\n{"type":"Feature"') + "\n")
    print(f"wrote {len(features)} buildings to {out}")


if __name__ == "__main__":
    main()
