"""Draws a world's obstacles (shapes.json, written by `swarmtrack scenario` and
`swarmtrack run`) in matplotlib: boxes, prism footprints and cylinders, as a
top view (footprints) and a side view (x against height)."""
import json
import os

from matplotlib.patches import Circle, Polygon, Rectangle


def load_shapes(directory):
    """The shapes of DIRECTORY/shapes.json, or None when there is none."""
    path = os.path.join(directory, "shapes.json")
    if not os.path.exists(path):
        return None
    with open(path) as handle:
        return json.load(handle)


def boxes_as_shapes(boxes):
    """[(lower, upper), ...] as box shapes."""
    return [{"kind": "box", "lower": lo, "upper": hi} for lo, hi in boxes]


def footprint_xy(shape):
    """The footprint's corners [(x, y), ...] (a box's four, a cylinder's none)."""
    if shape["kind"] == "prism":
        return [tuple(p) for p in shape["footprint"]]
    if shape["kind"] == "box":
        (x0, y0), (x1, y1) = shape["lower"][:2], shape["upper"][:2]
        return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    return []


def heights(shape):
    if shape["kind"] == "box":
        return shape["lower"][2], shape["upper"][2]
    return shape["base"], shape["top"]


def x_range(shape):
    if shape["kind"] == "cylinder":
        return shape["centre"][0] - shape["radius"], shape["centre"][0] + shape["radius"]
    xs = [p[0] for p in footprint_xy(shape)]
    return min(xs), max(xs)


def draw_top(ax, shapes, colour="0.6", zorder=1):
    """Footprints, shaded by height."""
    for shape in shapes:
        if shape["kind"] == "cylinder":
            ax.add_patch(Circle(tuple(shape["centre"]), shape["radius"], color=colour, zorder=zorder))
        else:
            ax.add_patch(Polygon(footprint_xy(shape), closed=True, color=colour, zorder=zorder))


def draw_side(ax, shapes, colour="0.85", zorder=1):
    """Each obstacle's x extent against its base..top."""
    for shape in shapes:
        (x0, x1), (b, t) = x_range(shape), heights(shape)
        ax.add_patch(Rectangle((x0, b), x1 - x0, t - b, color=colour, zorder=zorder))
