"""Peaks and running means of time series (probe pressures, gauge heights)."""
import numpy as np


def peak(t, p, t0=-np.inf, t1=np.inf):
    """(peak value, its time) of p over t0 <= t <= t1; (nan, nan) when the window is empty.
    Of equal peaks, the first."""
    w = (t >= t0) & (t <= t1)
    if not w.any():
        return float("nan"), float("nan")
    i = np.nonzero(w)[0][int(np.argmax(p[w]))]
    return float(p[i]), float(t[i])


def running_mean(t, p, width):
    """Mean of p over the centred window of `width` seconds at every sample (uneven times)."""
    c = np.concatenate([[0.0], np.cumsum(p)])
    lo = np.searchsorted(t, t - width / 2, side="left")
    hi = np.searchsorted(t, t + width / 2, side="right")
    return (c[hi] - c[lo]) / np.maximum(hi - lo, 1)
