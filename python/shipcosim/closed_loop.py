"""The paper's closed loop (Li, Cao, Li 2018, section 6.3): the LadrcAutopilot FMU
steering the NomotoShip FMU, stepped in Gauss-Seidel order (autopilot, then ship) at a
fixed communication step, with heading -> heading, rudderAngle -> rudderAngle and
rudderCommand -> rudderCommand."""

from __future__ import annotations

import numpy as np

from .fmu import Fmu

SHIP_OUTPUTS = ("heading", "yawRate", "rudderAngle", "lowFrequencyHeading", "waveHeading")
AUTOPILOT_OUTPUTS = (
    "rudderCommand",
    "rudderDemand",
    "headingReference",
    "headingReferenceRate",
    "estimatedHeading",
    "estimatedYawRate",
    "estimatedDisturbance",
    "headingError",
    "rudderLimitReached",
    "offHeadingAlarm",
)


def closed_loop(
    ship_fmu,
    autopilot_fmu,
    stop_time=600.0,
    step=0.1,
    setpoint=1.0,
    ship_parameters=None,
    autopilot_parameters=None,
    rudder_override=None,
    ship_outputs=SHIP_OUTPUTS,
    autopilot_outputs=AUTOPILOT_OUTPUTS,
):
    """Run the closed loop; returns a dict of numpy arrays, one per output plus
    ``time`` and ``headingSetpoint``, sampled at every communication point (t = 0
    included), and ``log``: the lines both FMUs logged.

    ``setpoint`` is a number [rad] or a function of time. ``rudder_override(t)``, when
    given and not None at t, replaces the autopilot's command to the ship (a jammed or
    hand-steered rudder); the autopilot still sees the actual rudder angle.
    """
    setpoint_at = setpoint if callable(setpoint) else (lambda _t, s=setpoint: s)
    ship = Fmu(str(ship_fmu), instance_name="ship")
    autopilot = Fmu(str(autopilot_fmu), instance_name="autopilot")
    try:
        ship.initialize(0.0, **(ship_parameters or {}))
        # The autopilot starts from the ship's initial outputs (bumpless start).
        autopilot.initialize(
            0.0,
            **(autopilot_parameters or {}),
            headingSetpoint=setpoint_at(0.0),
            heading=ship.get("heading"),
            rudderAngle=ship.get("rudderAngle"),
        )
        steps = int(round(stop_time / step))
        names = list(ship_outputs) + list(autopilot_outputs)
        record = {n: np.empty(steps + 1) for n in names}
        record["time"] = np.arange(steps + 1) * step
        record["headingSetpoint"] = np.empty(steps + 1)

        def exchange(t):
            # Ship outputs at t -> autopilot inputs.
            autopilot.set(
                headingSetpoint=setpoint_at(t),
                heading=ship.get("heading"),
                rudderAngle=ship.get("rudderAngle"),
            )

        def sample(k, t):
            for n in ship_outputs:
                record[n][k] = ship.get(n)
            for n in autopilot_outputs:
                record[n][k] = autopilot.get(n)
            record["headingSetpoint"][k] = setpoint_at(t)

        # Outputs at t = 0 as initialization computed them.
        sample(0, 0.0)
        for k in range(steps):
            t = k * step
            exchange(t)
            autopilot.step(step)
            command = autopilot.get("rudderCommand")
            override = rudder_override(t) if rudder_override is not None else None
            ship.set(rudderCommand=command if override is None else override)
            ship.step(step)
            sample(k + 1, t + step)
        record["log"] = ship.log + autopilot.log
        return record
    finally:
        ship.close()
        autopilot.close()
