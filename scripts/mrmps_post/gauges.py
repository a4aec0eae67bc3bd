"""The water level of a gauge computed from a field file, with the solver's definition
(src/gauges.cpp; docs/case-reference.md, "Gauges"): the post-processing level of runs without
gauges in series.h5, and the check that series.h5 and the field files agree."""
import numpy as np

from .fields import FLUID


def gauge_level(pos, kind, size, point, floor, dim=3):
    """Water level on the vertical line through `point` (its horizontal components): fluid
    particles within their own size L of the line, in order of reach z - L; a particle with
    reach <= the current level lifts it to z + L/2; the first one with a larger reach ends the
    column. Starts at `floor`; returns the level (a vertical coordinate)."""
    v = dim - 1
    fluid = kind == FLUID
    d2 = np.zeros(len(kind))
    for d in range(v):
        d2 += (pos[:, d] - point[d]) ** 2
    col = fluid & (d2 < size ** 2)
    reach, top = pos[col, v] - size[col], pos[col, v] + 0.5 * size[col]
    h = floor
    for i in np.argsort(reach, kind="stable"):
        if reach[i] > h:
            break
        h = max(h, top[i])
    return h
