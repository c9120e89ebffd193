"""Nomoto identification of a hull FMU we never saw: run a rudder step or a zig-zag on
it through FMPy, then fit the first-order Nomoto model T r' + r = K delta by least
squares, and turn the fit into LadrcAutopilot parameters.

    from shipcosim.identify import DEG, autopilot_parameters, fit_nomoto, fit_steering_gear, rudder_step, zigzag
    run = zigzag("MyHull.fmu", rudder=10 * DEG, heading_change=10 * DEG)
    fit = fit_nomoto(run["time"], run["heading"], run["rudderAngle"])      # K, T
    step = rudder_step("MyHull.fmu", rudder=10 * DEG)
    gear = fit_steering_gear(step["time"], step["rudderCommand"], step["rudderAngle"])
    parameters = autopilot_parameters(fit, gear=gear)   # for LadrcAutopilot

The hull contract is the autopilot's (docs/own-hull.md): an input ``rudderCommand``
[rad] and outputs ``heading`` [rad, any range, e.g. wrapped to [0, 2 pi)] and
``rudderAngle`` [rad, the actual rudder]. Other names can be given. The fit uses the
measured rudder angle, so the hull's own steering gear does not enter it.

The fit is the integral (equation-error) form of the Nomoto model: with
y = psi - psi(0), integrating T r' + r = K delta twice over [0, t] gives

    integral(y) = K * integral(integral(delta)) - T * y + (T r(0)) * t,

linear in (K, T, T r(0)): no differentiation of the heading, so it is insensitive to
heading noise of zero mean. For a nonlinear (e.g. Norrbin) hull it gives the Nomoto
model that fits best at the amplitude of the manoeuvre; use a small one (10 deg) for
the linearization a course-keeping autopilot needs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .fmu import Fmu

DEG = math.pi / 180


def _run(hull_fmu, stop_time, step, command_at, parameters, names, start_heading=None):
    """Steps the hull alone; ``command_at(t, heading_change, rudder)`` gives the
    rudder command. Returns time, unwrapped heading, rudder angle, command and log."""
    command_name, heading_name, rudder_name = names
    hull = Fmu(str(hull_fmu), instance_name="hull")
    try:
        hull.initialize(0.0, **(parameters or {}))
        steps = int(round(stop_time / step))
        time = np.arange(steps + 1) * step
        heading, rudder, command = (np.empty(steps + 1) for _ in range(3))
        heading[0], rudder[0] = hull.get(heading_name), hull.get(rudder_name)
        previous, unwrapped = heading[0], heading[0]
        for k in range(steps):
            change = unwrapped - heading[0]
            command[k] = command_at(time[k], change, rudder[k])
            hull.set(**{command_name: command[k]})
            hull.step(step)
            measured = hull.get(heading_name)
            # Unwrap on the fly: the smallest signed change since the last sample.
            unwrapped += (measured - previous + math.pi) % (2 * math.pi) - math.pi
            previous = measured
            heading[k + 1], rudder[k + 1] = unwrapped, hull.get(rudder_name)
        command[steps] = command[steps - 1] if steps else 0.0
        return {"time": time, "heading": heading, "rudderAngle": rudder, "rudderCommand": command, "log": hull.log}
    finally:
        hull.close()


def rudder_step(hull_fmu, rudder=10 * DEG, stop_time=120.0, step=0.1, onset=5.0, parameters=None,
                names=("rudderCommand", "heading", "rudderAngle")):
    """Rudder step of ``rudder`` [rad] at ``onset`` [s]: the turning test. Returns a
    dict of arrays: time, heading (unwrapped), rudderAngle, rudderCommand, and log."""
    return _run(hull_fmu, stop_time, step, lambda t, _c, _r: rudder if t >= onset else 0.0, parameters, names)


def zigzag(hull_fmu, rudder=10 * DEG, heading_change=10 * DEG, stop_time=300.0, step=0.1, parameters=None,
           names=("rudderCommand", "heading", "rudderAngle"), sign=1.0):
    """The ``rudder``/``heading_change`` zig-zag (IMO 10/10 by default): rudder to
    +rudder (``sign`` -1 starts the other way), and whenever the heading has changed
    by heading_change past the initial course in the direction the rudder turns the
    ship, to the other side. Which way the rudder turns the ship is found from the
    first heading change, so a hull with the opposite sign convention zig-zags too."""
    state = {"side": sign, "turns": None}

    def command_at(_t, change, _rudder):
        if state["turns"] is None and abs(change) > 0.5 * DEG:
            state["turns"] = math.copysign(1.0, change) * state["side"]  # heading change per + rudder
        if state["turns"] is not None and state["turns"] * state["side"] * change >= heading_change:
            state["side"] = -state["side"]
        return state["side"] * rudder

    return _run(hull_fmu, stop_time, step, command_at, parameters, names)


@dataclass
class NomotoFit:
    gain: float  # K [1/s], in the hull's sign convention
    time_constant: float  # T [s]
    initial_yaw_rate: float  # r(0) [rad/s]
    heading_rms_error: float  # of the fitted model simulated on the same rudder [rad]

    @property
    def control_gain(self):
        """b0 = |K| / T [1/s2], the LADRC control gain."""
        return abs(self.gain) / self.time_constant

    @property
    def rudder_direction(self):
        """+1 when positive rudder turns the hull to increasing heading, else -1."""
        return 1 if self.gain > 0 else -1


def _cumulative(x, t):
    """Trapezoidal running integral of x over t, starting at 0."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (x[1:] + x[:-1]) * np.diff(t))])


def simulate_nomoto(time, rudder, gain, time_constant, heading0=0.0, yaw_rate0=0.0):
    """The first-order Nomoto heading for a rudder history (held between samples)."""
    psi, r = np.empty(len(time)), yaw_rate0
    psi[0] = heading0
    for k in range(len(time) - 1):
        h = time[k + 1] - time[k]
        e = math.exp(-h / time_constant)
        r_ss = gain * rudder[k]
        # Exact over the sample with the rudder held: r -> r_ss with time constant T.
        psi[k + 1] = psi[k] + r_ss * h + (r - r_ss) * time_constant * (1 - e)
        r = r_ss + (r - r_ss) * e
    return psi


def fit_nomoto(time, heading, rudder, start=0.0):
    """Least-squares Nomoto K and T from a manoeuvre (``heading`` continuous, e.g.
    unwrapped, [rad]; ``rudder`` the actual rudder angle [rad]) from ``start`` on."""
    keep = time >= start
    t = np.asarray(time)[keep] - time[keep][0]
    y = np.asarray(heading)[keep] - heading[keep][0]
    d = np.asarray(rudder)[keep]
    d2 = _cumulative(_cumulative(d, t), t)
    regressors = np.column_stack([d2, -y, t])
    target = _cumulative(y, t)
    (gain, time_constant, tr0), *_ = np.linalg.lstsq(regressors, target, rcond=None)
    if not time_constant > 0:
        raise ValueError(f"no first-order Nomoto fit: T = {time_constant:.4g} s; use a larger manoeuvre")
    r0 = tr0 / time_constant
    model = simulate_nomoto(t, d, gain, time_constant, 0.0, r0)
    return NomotoFit(float(gain), float(time_constant), float(r0), float(np.sqrt(np.mean((model - y) ** 2))))


@dataclass
class SteeringGearFit:
    rate_limit: float  # largest rudder rate seen [rad/s]
    time_constant: float  # T_E of the first-order lag where not rate limited [s]


def fit_steering_gear(time, command, rudder):
    """The hull's steering gear from a rudder step (``rudder_step`` gives command and
    rudder): its rate limit, the largest rudder rate seen, and the time constant T_E
    of delta' = (delta_c - delta) / T_E fitted by least squares where the rudder moves
    at less than 80 % of that rate (the lag, not the rate limit, governs there)."""
    time, command, rudder = map(np.asarray, (time, command, rudder))
    rate = np.diff(rudder) / np.diff(time)
    rate_limit = float(np.max(np.abs(rate)))
    # The command held over each sample against the rudder at the sample's middle.
    error = command[:-1] - 0.5 * (rudder[1:] + rudder[:-1])
    lagging = (np.abs(rate) < 0.8 * rate_limit) & (np.abs(error) > 1e-4)
    if np.count_nonzero(lagging) < 3:
        raise ValueError("the rudder never moved off its rate limit: no lag to fit")
    return SteeringGearFit(rate_limit, float(np.sum(error[lagging] ** 2) / np.sum(error[lagging] * rate[lagging])))


def autopilot_parameters(fit, convergence_time=None, turn_rudder_limit=20 * DEG, design_heading_change=1.0,
                         rudder_rate=None, gear=None, auto_tune=True):
    """LadrcAutopilot parameters for an identified hull (``fit`` from fit_nomoto,
    ``gear`` from fit_steering_gear or None):

    - rudderDirection from the sign of K; steeringTimeConstant = the gear's T_E;
    - with ``auto_tune`` the autoTune inputs: shipGain = K, shipTimeConstant = T,
      convergenceTime, turnRudderLimit, designHeadingChange, wantedRudderRate;
      without it the gains by the paper's rules (section 5) directly: b0 = |K|/T,
      wc = min(8 / convergenceTime, eq. 29), wo = 5 wc, k1 = rudder_rate, k2 = 1/k1;
    - referenceNaturalFrequency = 0.6 wc, so that the shaped setpoint of a large turn
      asks for no more than the rudder limit allows (at 0.75 wc a 90 deg turn of a
      frigate overshoots by 2 deg).

    ``convergence_time`` (to 98 % of a turn) defaults to 3 T, at least 60 s;
    ``rudder_rate`` to half the gear's rate limit (3 deg/s without a gear fit)."""
    convergence_time = convergence_time or max(60.0, 3 * fit.time_constant)
    rudder_rate = rudder_rate or (0.5 * gear.rate_limit if gear is not None else 3 * DEG)
    change = max(abs(design_heading_change), 0.09 if abs(design_heading_change) <= 5 * DEG else 0.0)
    wc = min(8.0 / convergence_time, 2 * abs(fit.gain) * turn_rudder_limit / change)
    parameters = {"rudderDirection": fit.rudder_direction, "referenceNaturalFrequency": 0.6 * wc}
    if gear is not None:
        parameters["steeringTimeConstant"] = gear.time_constant
    if auto_tune:
        parameters.update(autoTune=True, shipGain=fit.gain, shipTimeConstant=fit.time_constant,
                          convergenceTime=convergence_time, turnRudderLimit=turn_rudder_limit,
                          designHeadingChange=design_heading_change, wantedRudderRate=rudder_rate)
    else:
        parameters.update(controlGain=fit.control_gain, controlBandwidth=wc, observerBandwidth=5 * wc,
                          servoRateLimit=rudder_rate, servoGain=1.0 / rudder_rate)
    return parameters


def pid_autopilot_parameters(fit, reference_natural_frequency=None):
    """PidAutopilot parameters for an identified hull: its design ship (shipGain = |K|,
    shipTimeConstant = T, rudderDirection from the sign of K), the pole placement at
    PidAutopilot's default natural frequency, and optionally the reference model's
    natural frequency (LadrcAutopilot's from ``autopilot_parameters``, so both turn
    alike)."""
    parameters = {"shipGain": abs(fit.gain), "shipTimeConstant": fit.time_constant,
                  "rudderDirection": fit.rudder_direction}
    if reference_natural_frequency is not None:
        parameters["referenceNaturalFrequency"] = reference_natural_frequency
    return parameters
