"""Figures of merit of a heading trajectory: the turn (time to 98 %, overshoot, peak
rudder) and, in waves, the rudder activity a ship's officer cares about."""

import numpy as np


def turn_metrics(time, heading, rudder, setpoint, start=0.0):
    """``heading`` continuous (unwrapped) [rad]; a turn from ``heading[0]`` to
    ``setpoint``. Returns a dict: time_to_98_percent [s] (first time 98 % of the change
    is reached, NaN if never), overshoot [rad] (beyond the setpoint, >= 0),
    peak_rudder [rad]."""
    change = setpoint - heading[0]
    progress = (heading - heading[0]) / change
    reached = np.nonzero(progress >= 0.98)[0]
    return {
        "time_to_98_percent": float(time[reached[0]] - start) if len(reached) else float("nan"),
        "overshoot": float(max(0.0, np.max(progress) - 1.0) * abs(change)),
        "peak_rudder": float(np.max(np.abs(rudder))),
    }


def activity_metrics(time, heading_error, rudder):
    """Over the given window: heading error RMS, rudder RMS [rad], total rudder travel
    [rad per hour] and rudder reversals (sign changes of the rudder rate) per hour."""
    duration_hours = (time[-1] - time[0]) / 3600.0
    rate = np.diff(rudder)
    moving = rate[np.abs(rate) > 1e-9]
    reversals = int(np.count_nonzero(np.diff(np.sign(moving)) != 0))
    return {
        "heading_error_rms": float(np.sqrt(np.mean(heading_error**2))),
        "rudder_rms": float(np.sqrt(np.mean(rudder**2))),
        "rudder_travel_per_hour": float(np.sum(np.abs(rate)) / duration_hours),
        "reversals_per_hour": float(reversals / duration_hours),
    }
