"""Turns at a set rate or radius and the design scheduled on the speed, through FMI:
both autopilots on NomotoShip and on the full-scale Kvlcc2Ship (speed -> shipSpeed),
in closed loop with FMPy. The full tables per seed are benchmarks/turns_and_seas.py's."""

import math

import numpy as np
import pytest
from fmpy import read_model_description

from shipcosim import closed_loop
from shipcosim.fmu import Fmu
from shipcosim.identify import autopilot_parameters, fit_nomoto, pid_autopilot_parameters, zigzag
from shipcosim.turns import circle_radius, led_setpoint, steady_rate

DEG = math.pi / 180
NM = 1852.0
COURSE = 0.5
MODES = {"heading": 1, "rateOfTurn": 2, "radius": 3}


@pytest.fixture(params=["autopilot_fmu", "pid_autopilot_fmu"])
def any_autopilot(request):
    return request.getfixturevalue(request.param)


def test_the_new_variables_are_declared_alike_in_both_autopilots(autopilot_fmu, pid_autopilot_fmu):
    described = []
    for fmu in (autopilot_fmu, pid_autopilot_fmu):
        md = read_model_description(str(fmu))
        variables = {v.name: v for v in md.modelVariables}
        types = {t.name: {i.name: int(i.value) for i in t.items} for t in md.typeDefinitions}
        assert types["TurnMode"] == MODES
        assert variables["turnMode"].declaredType.name == "TurnMode" and variables["turnMode"].start == "1"
        # Unconnected, there is no speed log (0): the design is the nominal one,
        # whatever nominalSpeed is set to.
        assert variables["shipSpeed"].causality == "input" and float(variables["shipSpeed"].start) == 0.0
        described.append({n: (variables[n].causality, variables[n].variability, variables[n].start, variables[n].unit)
                          for n in ("shipSpeed", "nominalSpeed", "turnRate", "turnRadius", "turnMode")})
    assert described[0] == described[1]


@pytest.mark.parametrize("condition", [2, 9])
@pytest.mark.parametrize("rate_dpm", [5, 60])
def test_a_turn_at_a_set_rate_holds_it_and_lands_on_the_setpoint(ship_fmu, any_autopilot, condition, rate_dpm):
    rate = rate_dpm * DEG / 60
    total = 20 * DEG + rate * 1200
    run = closed_loop(ship_fmu, any_autopilot, stop_time=1800 + total / rate, step=0.1,
                      setpoint=led_setpoint(COURSE, 0.0, total, rate),
                      ship_parameters=dict(loadingCondition=condition, initialHeading=COURSE),
                      autopilot_parameters=dict(turnMode=MODES["rateOfTurn"], turnRate=rate),
                      ship_outputs=("lowFrequencyHeading", "rudderAngle"),
                      autopilot_outputs=("rudderCommand", "headingReferenceRate", "offHeadingAlarm"))
    t = run["time"]
    lf = COURSE + np.unwrap(run["lowFrequencyHeading"] - COURSE)
    measured, _ = steady_rate(t, lf, run["headingReferenceRate"], rate)
    assert measured == pytest.approx(rate, rel=0.03)
    target = COURSE + total
    assert np.max(lf - target) < 0.5 * DEG
    assert abs(lf[-1] - target) < 0.3 * DEG
    # The rate ramps in and out: the reference's rate never steps.
    assert np.max(np.abs(np.diff(run["headingReferenceRate"]))) < rate / 100
    assert not run["offHeadingAlarm"].any()


@pytest.fixture(scope="module")
def kvlcc2_tuned(kvlcc2_fmu):
    """The Nomoto fit of the full-scale tanker's 10/10 zig-zag at its service speed, the
    service speed and the propeller speed of its self-propulsion point."""
    zz = zigzag(kvlcc2_fmu, rudder=10 * DEG, heading_change=10 * DEG, stop_time=300, parameters={"scale": 2})
    fit = fit_nomoto(zz["time"], zz["heading"], zz["rudderAngle"])
    hull = Fmu(str(kvlcc2_fmu), instance_name="probe")
    try:
        hull.initialize(0.0, scale=2)
        return fit, hull.get("serviceSpeed"), hull.get("effectivePropellerSpeed")
    finally:
        hull.close()


def kvlcc2_parameters(autopilot_fmu, fit, service):
    """Either autopilot tuned once at the tanker's service speed (PidAutopilot with
    LadrcAutopilot's reference model for the identified hull, so both turn alike)."""
    parameters = autopilot_parameters(fit)
    if "Pid" in str(autopilot_fmu):
        parameters = pid_autopilot_parameters(fit, parameters["referenceNaturalFrequency"])
    return dict(parameters, rudderLimit=30 * DEG, nominalSpeed=service)


@pytest.mark.parametrize("radius_nm", [1, 3])
def test_the_radius_mode_keeps_the_radius_as_the_tanker_slows_down(kvlcc2_fmu, any_autopilot, kvlcc2_tuned, radius_nm):
    fit, service, _ = kvlcc2_tuned
    parameters = dict(kvlcc2_parameters(any_autopilot, fit, service), turnMode=MODES["radius"], turnRadius=radius_nm * NM)
    rate = service / (radius_nm * NM)
    total = 300 * DEG
    run = closed_loop(kvlcc2_fmu, any_autopilot, stop_time=60 + 2.5 * total / rate, step=0.1,
                      setpoint=led_setpoint(COURSE, 60.0, total, rate), ship_parameters=dict(scale=2, initialHeading=COURSE),
                      autopilot_parameters=parameters, connections={"speed": "shipSpeed"},
                      ship_outputs=("northPosition", "eastPosition", "speed", "rudderAngle"),
                      autopilot_outputs=("rudderCommand", "headingReferenceRate"))
    wanted = run["speed"] / (radius_nm * NM)
    steady = np.nonzero(np.abs(run["headingReferenceRate"] - wanted) <= 0.02 * wanted)[0]
    window = slice(steady[0] + (steady[-1] - steady[0]) // 3, steady[-1])
    # The tanker loses speed in the turn; the rate follows it, the radius stays.
    assert run["speed"][window].min() < 0.97 * service
    radius = circle_radius(run["northPosition"][window], run["eastPosition"][window])
    assert radius == pytest.approx(radius_nm * NM, rel=0.05)


def test_at_half_power_the_speed_input_steers_better_with_less_rudder(kvlcc2_fmu, any_autopilot, kvlcc2_tuned):
    """The tanker at half its self-propulsion propeller speed (about 4.2 m/s), each
    autopilot tuned once at the service speed: course keeping at Hs 5 m, then a 20 deg
    turn, with the speed input connected and without it."""
    fit, service, n_sp = kvlcc2_tuned
    settle, turn_at, stop = 1200.0, 2400.0, 4200.0
    figures = {}
    for connected in (True, False):
        run = closed_loop(kvlcc2_fmu, any_autopilot, stop_time=stop, step=0.1,
                          setpoint=lambda t: (COURSE + (20 * DEG if t >= turn_at else 0.0)),
                          ship_parameters=dict(scale=2, propellerSpeed=0.5 * n_sp, initialHeading=COURSE,
                                               significantWaveHeight=5.0, waveSeed=3, waveSpectrum=2),
                          autopilot_parameters=kvlcc2_parameters(any_autopilot, fit, service),
                          connections={"speed": "shipSpeed"} if connected else None,
                          ship_outputs=("lowFrequencyHeading", "rudderAngle", "speed"), autopilot_outputs=("rudderCommand",))
        t = run["time"]
        lf = COURSE + np.unwrap(run["lowFrequencyHeading"] - COURSE)
        keep = (t >= settle) & (t < turn_at)
        assert run["speed"][keep].mean() < 0.6 * service
        figures[connected] = dict(lf_error=np.sqrt(np.mean((lf[keep] - COURSE) ** 2)),
                                  travel=np.sum(np.abs(np.diff(run["rudderAngle"][keep]))),
                                  overshoot=np.max(lf[t >= turn_at]) - (COURSE + 20 * DEG),
                                  settled=abs(lf[-1] - (COURSE + 20 * DEG)))
    with_input, without = figures[True], figures[False]
    assert with_input["lf_error"] <= without["lf_error"] + 1e-3 * DEG, figures
    assert with_input["travel"] <= without["travel"], figures
    assert with_input["overshoot"] < 1.0 * DEG and with_input["settled"] < 0.5 * DEG, figures
