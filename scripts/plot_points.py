"""Shared by plot_eval.py and plot_fit.py: reading an evaluation's points.csv
quickly, and a decimated view of large paths so that figures take seconds.

points.csv keeps every station. A path of up to VECTOR_LIMIT stations is
drawn whole, as vectors in the SVG. A larger one is drawn as MAX_SEGMENTS
segments, one per bucket of consecutive stations, coloured by the bucket's
largest value (so peaks stay visible), with at most MAX_MARKERS markers per
feature kind (the legend gives the full count), its heavy artists rasterised
inside the SVG, which stays small.
"""
import math
import os

import numpy as np
from matplotlib import ticker

MAX_SEGMENTS = 10000
MAX_MARKERS = 4000
# A value along arc length is drawn as at most this many bucket maxima: a
# figure is a few thousand pixels wide, and a long jagged line is what makes
# matplotlib slow.
MAX_PROFILE_POINTS = 3000
VECTOR_LIMIT = 10000  # about 2 MB of SVG


def read_points(path, columns):
    """The named columns of a points.csv as float arrays ('nan' allowed)."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    index = [header.index(c) for c in columns]
    data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=index, ndmin=2)
    return {c: data[:, i] for i, c in enumerate(columns)}


def kept_stations(run):
    """Station indices drawn: every step-th one plus each run's first and last."""
    n = len(run)
    step = 1 if n <= VECTOR_LIMIT else math.ceil(n / MAX_SEGMENTS)
    if step == 1:
        return np.arange(n)
    starts = np.flatnonzero(np.diff(run)) + 1
    idx = np.concatenate([np.arange(0, n, step), starts, starts - 1, [n - 1]])
    return np.unique(idx)


def bucket_max(values, idx):
    """Largest finite value over the stations idx[j] .. idx[j+1]-1, per segment j."""
    v = np.where(np.isfinite(values), values, -np.inf)
    m = np.maximum.reduceat(v, idx)[:-1] if len(idx) > 1 else v[idx][:0]
    return m


def segments(rows, key, floor):
    """Line segments (x, y) between drawn stations of the same run, and their values."""
    idx = kept_stations(rows["run"])
    values = np.maximum(bucket_max(rows[key], idx), floor)
    a, b = idx[:-1], idx[1:]
    same = rows["run"][a] == rows["run"][b]
    segs = np.stack([np.column_stack([rows["x"][a], rows["y"][a]]),
                     np.column_stack([rows["x"][b], rows["y"][b]])], axis=1)
    return segs[same], values[same], idx


def markers(rows, key):
    """x, y of at most MAX_MARKERS flagged stations, and the full count."""
    where = np.flatnonzero(rows[key] == 1)
    count = len(where)
    if count > MAX_MARKERS:
        where = where[np.linspace(0, count - 1, MAX_MARKERS).astype(int)]
    return rows["x"][where], rows["y"][where], count


def profile(rows, key, s_key="path_s_mm"):
    """(s, value) with value the bucket maximum, at most MAX_PROFILE_POINTS, finite and > 0."""
    n = len(rows[key])
    if n == 0:
        return rows[s_key][:0], rows[key][:0]
    idx = np.arange(0, n, max(1, math.ceil(n / MAX_PROFILE_POINTS)))
    v = np.maximum.reduceat(np.where(np.isfinite(rows[key]), rows[key], -np.inf), idx)
    s = rows[s_key][idx]
    keep = np.isfinite(v) & (v > 0)
    return s[keep], v[keep]


def plain_log(axis):
    """Log-axis labels as plain numbers, no minor labels: the default
    scientific labels go through mathtext, whose parser costs half a second."""
    axis.set_major_formatter(ticker.LogFormatter(labelOnlyBase=True))
    axis.set_minor_formatter(ticker.NullFormatter())


def is_large(rows):
    return len(rows["x"]) > VECTOR_LIMIT


def layout(fig, large):
    """tight_layout for small figures; fixed margins for large ones, where
    tight_layout's text measuring costs a second."""
    if large:
        fig.subplots_adjust(left=0.08, right=0.96, bottom=0.06, top=0.95, wspace=0.3, hspace=0.3)
    else:
        fig.tight_layout()


def save(fig, prefix, dpi=150, large=False):
    """prefix.png and prefix.svg, each written to a temp file and renamed.
    Large paths are drawn at 100 dpi (the PNG encoding is a second at 150)."""
    dpi = min(dpi, 100) if large else dpi
    for ext in ("png", "svg"):
        tmp = f"{prefix}.{ext}.tmp.{os.getpid()}"
        fig.savefig(tmp, dpi=dpi, format=ext)
        os.replace(tmp, f"{prefix}.{ext}")
