"""Figures of turns at a set rate or radius (the autopilots' turnMode): a setpoint that
leads a long turn, the steady rate of turn, and the radius from the positions."""

import math

import numpy as np

DEG = math.pi / 180


def led_setpoint(course, start, total, rate, lead=20 * DEG):
    """A setpoint [rad, in [0, 2 pi)] for a long turn from ``course`` by ``total`` at
    ``rate``, from ``start`` on: ``lead`` ahead, moving at the rate. The gap to the
    desired heading then grows by the ramp in (less than 160 deg up to 60 deg/min) and
    stays within half a turn, so the setpoint is always ahead the short way and the
    turn reaches its rate and keeps it."""
    return lambda t: (course + (min(total, lead + rate * (t - start)) if t >= start else 0.0)) % (2 * math.pi)


def steady_rate(time, heading, reference_rate, rate):
    """The mean rate of ``heading`` (continuous) over the steady part of a turn: the
    samples where ``reference_rate`` (the autopilot's headingReferenceRate) is at
    ``rate``, less their first half (the ship's own lag of a few T). Returns (rate,
    duration of the window [s])."""
    steady = np.nonzero(np.abs(reference_rate - rate) <= 1e-9 * abs(rate))[0]
    if len(steady) < 2:
        raise ValueError("the turn never reached its rate")
    first, last = steady[0] + (steady[-1] - steady[0]) // 2, steady[-1]
    return (heading[last] - heading[first]) / (time[last] - time[first]), float(time[last] - time[first])


def circle_radius(north, east):
    """The radius of the least-squares (Kasa) circle through the positions."""
    a = np.column_stack([north, east, np.ones_like(north)])
    (cx2, cy2, c), *_ = np.linalg.lstsq(a, north**2 + east**2, rcond=None)
    return math.sqrt(c + (cx2 / 2) ** 2 + (cy2 / 2) ** 2)
