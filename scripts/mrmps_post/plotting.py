"""Figures of particles drawn to scale (matplotlib, without a display)."""
import numpy as np

from .fields import BODY, BODY_DUMMY, DUMMY, FLUID, WALL


def pyplot():
    """matplotlib.pyplot with the Agg backend (files only, no display)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def squares(cx, cy, s):
    """Vertices (N,4,2) of axis-aligned squares of side s centred at (cx, cy)."""
    h = 0.5 * np.asarray(s)[:, None]
    dx = np.array([-1, 1, 1, -1])[None, :] * h
    dy = np.array([-1, -1, 1, 1])[None, :] * h
    return np.stack([cx[:, None] + dx, cy[:, None] + dy], axis=-1)


def is_3d(pos):
    """True when any particle has z != 0 (2D runs write z = 0)."""
    pos = np.asarray(pos, dtype=float).reshape(-1, 3)
    return pos.size > 0 and bool(np.any(np.abs(pos[:, 2]) > 0))


def draw_particles(ax, pos, kind, size, val, clim=None, cmap="viridis", limits=True):
    """Draw particles as squares of side `size` (to scale) on ax; fluid coloured by val.

    2D (all z == 0): walls/dummies grey, bodies dark, in x-y. 3D: x-z side view, fluid and
    bodies, far (large y) first so that near particles end on top. clim: (lo, hi), default
    the 0.5-99.5 percentiles. limits: set the axis limits to the drawn particles.
    Returns the fluid PolyCollection (for a colorbar), or None.
    """
    from matplotlib.collections import PolyCollection
    pos = np.asarray(pos, dtype=float).reshape(-1, 3)
    kind = np.asarray(kind).astype(int)
    size = np.asarray(size, dtype=float)
    val = np.asarray(val, dtype=float)
    three = is_3d(pos)
    v = 2 if three else 1
    fluid = kind == FLUID
    body = (kind == BODY) | (kind == BODY_DUMMY)
    layers = [(body, "0.15")] if three else [((kind == WALL) | (kind == DUMMY), "0.65"), (body, "0.15")]
    for mask, colour in layers:
        if np.any(mask):
            ax.add_collection(PolyCollection(squares(pos[mask, 0], pos[mask, v], size[mask]),
                                             facecolors=colour, edgecolors="none"))
    mappable = None
    idx = np.nonzero(fluid)[0]
    if three:
        idx = idx[np.argsort(-pos[idx, 1], kind="stable")]
    if idx.size:
        pc = PolyCollection(squares(pos[idx, 0], pos[idx, v], size[idx]), array=val[idx],
                            cmap=cmap, edgecolors="none")
        finite = val[idx][np.isfinite(val[idx])]
        if clim is None and finite.size:
            clim = np.percentile(finite, [0.5, 99.5]) if finite.size > 100 else (finite.min(), finite.max())
        if clim is not None:
            pc.set_clim(clim[0], max(clim[1], clim[0] + 1e-12))
        ax.add_collection(pc)
        mappable = pc
    drawn = np.ones(len(kind), bool) if not three else (fluid | body)
    if limits and drawn.any():
        m = float(size[drawn].max())
        ax.set_xlim(pos[drawn, 0].min() - m, pos[drawn, 0].max() + m)
        ax.set_ylim(pos[drawn, v].min() - m, pos[drawn, v].max() + m)
    ax.set_aspect("equal")
    return mappable


def draw_frame(ax, frame, field="pressure", **kw):
    """draw_particles of a frame dict (mrmps_post.fields.read_frame), coloured by `field`
    (a vector field by its magnitude)."""
    val = np.asarray(frame[field], dtype=float)
    if val.ndim == 2:
        val = np.linalg.norm(val, axis=1)
    return draw_particles(ax, frame["position"], frame["kind"], frame["size"], val, **kw)
