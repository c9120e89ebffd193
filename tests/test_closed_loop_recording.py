"""shipcosim.closed_loop records by value reference (one fmi2GetReal, and one
fmi2GetBoolean / fmi2GetInteger when such variables are recorded, per FMU per step,
straight into preallocated arrays). Here it is checked bit for bit against the plain
loop it replaced, written out below with shipcosim.Fmu by variable name, one call per
value; and it runs an autopilot that has nothing but the connection contract (inputs
headingSetpoint, heading, rudderAngle; output rudderCommand), built here with pythonfmu."""

import math
import subprocess
import sys

import numpy as np
import pytest

from shipcosim import Fmu, closed_loop
from shipcosim.closed_loop import AUTOPILOT_OUTPUTS, SHIP_OUTPUTS

DEG = math.pi / 180


def reference_loop(ship_fmu, autopilot_fmu, stop_time, step, setpoint, ship_parameters=None,
                   autopilot_parameters=None, rudder_override=None, ship_outputs=SHIP_OUTPUTS,
                   autopilot_outputs=AUTOPILOT_OUTPUTS):
    """The Gauss-Seidel loop (autopilot, then ship) by name, every value read and
    written on its own: what closed_loop did before it recorded by value reference."""
    setpoint_at = setpoint if callable(setpoint) else (lambda _t: setpoint)
    with Fmu(str(ship_fmu), instance_name="ship") as ship, \
            Fmu(str(autopilot_fmu), instance_name="autopilot") as autopilot:
        ship.initialize(0.0, **(ship_parameters or {}))
        autopilot.initialize(0.0, **(autopilot_parameters or {}), headingSetpoint=setpoint_at(0.0),
                             heading=ship.get("heading"), rudderAngle=ship.get("rudderAngle"))
        rows = []

        def sample(t):
            rows.append([float(ship.get(n)) for n in ship_outputs]
                        + [float(autopilot.get(n)) for n in autopilot_outputs] + [setpoint_at(t)])

        sample(0.0)
        for k in range(int(round(stop_time / step))):
            t = k * step
            autopilot.set(headingSetpoint=setpoint_at(t), heading=ship.get("heading"),
                          rudderAngle=ship.get("rudderAngle"))
            autopilot.step(step)
            command = autopilot.get("rudderCommand")
            override = rudder_override(t) if rudder_override is not None else None
            ship.set(rudderCommand=command if override is None else override)
            ship.step(step)
            sample(t + step)
    columns = np.array(rows).T
    names = list(ship_outputs) + list(autopilot_outputs) + ["headingSetpoint"]
    return dict(zip(names, columns))


def assert_bit_for_bit(run, reference):
    for name, values in reference.items():
        assert run[name].dtype == np.float64 and run[name].flags.c_contiguous, name
        # array_equal: exactly the same floats, not approximately.
        assert np.array_equal(run[name], values), (name, np.max(np.abs(run[name] - values)))


def test_default_outputs_in_waves_are_those_of_the_plain_loop(ship_fmu, autopilot_fmu):
    arguments = dict(stop_time=120.0, step=0.1, setpoint=20 * DEG,
                     ship_parameters=dict(significantWaveHeight=7.0, waveSeed=3),
                     # the paper's controller, whose rudder hits its limit in this turn
                     autopilot_parameters=dict(waveFilter=False))
    run = closed_loop(ship_fmu, autopilot_fmu, **arguments)
    reference = reference_loop(ship_fmu, autopilot_fmu, **arguments)
    assert set(run) == set(SHIP_OUTPUTS) | set(AUTOPILOT_OUTPUTS) | {"time", "headingSetpoint", "log"}
    assert_bit_for_bit(run, reference)
    assert np.array_equal(run["time"], np.arange(1201) * 0.1)
    # The Booleans are there and move (0.0 / 1.0): the rudder hits its limit in the turn.
    assert set(np.unique(run["rudderLimitReached"])) == {0.0, 1.0}
    assert [l for l in run["log"] if l.status != "OK"] == []


def test_setpoint_function_override_and_integer_outputs_are_those_of_the_plain_loop(ship_fmu, autopilot_fmu):
    arguments = dict(
        stop_time=200.0, step=0.5,
        setpoint=lambda t: 0.3 if t >= 30.25 else 0.1 * math.sin(0.05 * t),
        ship_parameters=dict(significantWaveHeight=3.0, loadingCondition=4, waveSeed=5),
        rudder_override=lambda t: 5 * DEG if 60.0 <= t < 90.0 else None,
        # An Enumeration and an Integer, a Real the ship only takes in, an autopilot
        # input, a Boolean named before a Real; the autopilot's rudderCommand, which the
        # loop passes on, not recorded.
        ship_outputs=("loadingCondition", "heading", "waveSeed", "rudderCommand"),
        autopilot_outputs=("offHeadingAlarm", "heading", "estimatedDisturbance"),
    )
    run = closed_loop(ship_fmu, autopilot_fmu, **arguments)
    reference = reference_loop(ship_fmu, autopilot_fmu, **arguments)
    assert_bit_for_bit(run, reference)
    assert list(run) == ["loadingCondition", "heading", "waveSeed", "rudderCommand", "offHeadingAlarm",
                         "estimatedDisturbance", "time", "headingSetpoint", "log"]
    assert np.all(run["loadingCondition"] == 4.0) and np.all(run["waveSeed"] == 5.0)
    # The override reached the ship (its rudderCommand after the step from t holds
    # the command of t), and only while it was given.
    held = (run["time"] > 60.0) & (run["time"] <= 90.0)
    assert np.all(run["rudderCommand"][held] == 5 * DEG)
    assert not np.any(run["rudderCommand"][~held] == 5 * DEG)


def test_an_output_the_fmu_lacks_is_refused_by_name(ship_fmu, autopilot_fmu):
    with pytest.raises(KeyError, match="LadrcAutopilot has no variable 'noSuchOutput'"):
        closed_loop(ship_fmu, autopilot_fmu, stop_time=1.0, autopilot_outputs=("rudderCommand", "noSuchOutput"))


CONTRACT_AUTOPILOT_SOURCE = r'''import math

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class ContractAutopilot(Fmi2Slave):
    """A PD heading autopilot with nothing but the connection contract, a gain
    parameter and one Boolean output of its own."""

    author = "test suite"
    description = "PD autopilot, connection contract only"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.proportionalGain = 2.0
        self.derivativeGain = 60.0
        self.rudderLimit = 0.6
        self.headingSetpoint = self.heading = self.rudderAngle = 0.0
        self.rudderCommand = 0.0
        self.saturated = False
        self._last = None
        for name in ("proportionalGain", "derivativeGain", "rudderLimit"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        for name in ("headingSetpoint", "heading", "rudderAngle"):
            self.register_variable(Real(name, causality=Fmi2Causality.input))
        self.register_variable(Real("rudderCommand", causality=Fmi2Causality.output))
        self.register_variable(Boolean("saturated", causality=Fmi2Causality.output,
                                       variability=Fmi2Variability.discrete))

    def do_step(self, current_time, step_size):
        error = (self.headingSetpoint - self.heading + math.pi) % (2 * math.pi) - math.pi
        rate = 0.0 if self._last is None else ((self.heading - self._last + math.pi) % (2 * math.pi) - math.pi) / step_size
        self._last = self.heading
        demand = self.proportionalGain * error - self.derivativeGain * rate
        self.rudderCommand = min(max(demand, -self.rudderLimit), self.rudderLimit)
        self.saturated = abs(demand) > self.rudderLimit
        return True
'''


@pytest.fixture(scope="module")
def contract_autopilot_fmu(tmp_path_factory):
    folder = tmp_path_factory.mktemp("contract-autopilot")
    (folder / "ContractAutopilot.py").write_text(CONTRACT_AUTOPILOT_SOURCE)
    done = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", "ContractAutopilot.py",
                           "--no-external-tool", "-d", str(folder)],
                          cwd=folder, capture_output=True, text=True, timeout=120)
    fmu = folder / "ContractAutopilot.fmu"
    assert done.returncode == 0 and fmu.is_file(), done.stdout + done.stderr
    return fmu


def test_an_autopilot_with_only_the_connection_contract_steers_the_ship(ship_fmu, contract_autopilot_fmu):
    arguments = dict(stop_time=400.0, step=0.1, setpoint=20 * DEG)
    run = closed_loop(ship_fmu, contract_autopilot_fmu, **arguments)
    # Of the default autopilot outputs, only the one it has.
    assert set(run) == set(SHIP_OUTPUTS) | {"rudderCommand", "time", "headingSetpoint", "log"}
    heading = np.unwrap(run["heading"])
    assert abs(heading[-1] - 20 * DEG) < 0.5 * DEG, heading[-1] / DEG
    assert [l for l in run["log"] if l.status != "OK"] == []
    reference = reference_loop(ship_fmu, contract_autopilot_fmu, **arguments, autopilot_outputs=("rudderCommand",))
    assert_bit_for_bit(run, reference)
    # Its own Boolean output, asked for by name.
    named = closed_loop(ship_fmu, contract_autopilot_fmu, **arguments, autopilot_outputs=("saturated", "rudderCommand"))
    assert set(np.unique(named["saturated"])) == {0.0, 1.0}
    assert np.array_equal(named["rudderCommand"], run["rudderCommand"])
