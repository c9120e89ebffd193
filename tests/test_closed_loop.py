"""LadrcAutopilot steering NomotoShip, both FMUs stepped together with FMPy: the
paper's scenario (section 6.3, Fig. 8) turned into measured assertions, and the
behaviour a ship's officer expects beyond the paper."""

import math

import numpy as np
import pytest
from fmpy.validation import validate_fmu

from shipcosim import closed_loop
from shipcosim.metrics import turn_metrics

DEG = math.pi / 180
# The paper's controller: LadrcAutopilot with the wave filter off.
PAPER_GAINS = dict(waveFilter=False, observerBandwidth=0.3, controlBandwidth=0.04, controlGain=0.00065,
                   servoRateLimit=0.05, servoGain=20.0)
DRAFTS = {12.8: 9, 9.5: 4, 6.8: 2}  # draft [m] -> loadingCondition (Table 5 order)


# The seas of Fig. 8. "waves": the default NomotoShip sea, where y_w both moves the
# ship (eq. 3) and adds about 1 deg of wave-frequency heading to the measurement;
# "eq3 waves": the paper's reading of eq. 3 alone (no wave heading in the measurement).
SEAS = {
    "calm": dict(significantWaveHeight=0.0),
    "waves": dict(significantWaveHeight=7.0, waveSeed=1),
    "eq3 waves": dict(significantWaveHeight=7.0, waveSeed=1, waveHeadingGain=0.0),
}


@pytest.fixture(scope="module")
def paper_runs(ship_fmu, autopilot_fmu):
    """The runs of Fig. 8: three drafts in each sea, one parameter set."""
    runs = {}
    for sea, sea_parameters in SEAS.items():
        for draft, condition in DRAFTS.items():
            runs[sea, draft] = closed_loop(
                ship_fmu, autopilot_fmu, stop_time=600, step=0.1, setpoint=1.0,
                ship_parameters=dict(loadingCondition=condition, **sea_parameters),
                autopilot_parameters=PAPER_GAINS)
    return runs


def test_autopilot_model_description_is_valid(autopilot_fmu):
    assert validate_fmu(str(autopilot_fmu)) == []


def test_no_fmu_logs_an_error_or_warning(paper_runs):
    for key, run in paper_runs.items():
        assert [l for l in run["log"] if l.status != "OK"] == [], key


def spread(runs, after=0.0):
    headings = [np.unwrap(r["heading"])[r["time"] >= after] for r in runs]
    return max(np.max(np.abs(a - b)) for a in headings for b in headings)


def test_the_three_drafts_turn_alike_in_calm_water(paper_runs):
    runs = [paper_runs["calm", d] for d in DRAFTS]
    # While the rudder is saturated early in the turn, the ships' K/T (65 % apart)
    # shows: measured 5.5 deg at most, around t = 50 s. Once the rudder leaves the
    # limit the controller makes them alike again.
    assert spread(runs) < 7 * DEG, f"spread {spread(runs) / DEG:.2f} deg"
    assert spread(runs, after=150) < 1 * DEG, f"spread after 150 s {spread(runs, 150) / DEG:.2f} deg"


CALM_TURN_SECONDS = (191.0, 198.0)
WAVE_TURN_SECONDS = (203.0, 209.0)


@pytest.mark.parametrize("sea,limit", [("calm", 1.0), ("eq3 waves", 2.0)])
def test_no_significant_overshoot_and_the_turn_completes(paper_runs, sea, limit):
    for draft in DRAFTS:
        run = paper_runs[sea, draft]
        m = turn_metrics(run["time"], np.unwrap(run["lowFrequencyHeading"]), run["rudderAngle"], 1.0)
        assert m["overshoot"] < limit * DEG, (draft, m)
        # README: calm water 192-197 s (docs/fig8-metrics.md: 196.5, 195.8, 192.2 s);
        # eq. 3 waves at Hs 7 m, seed 1: 207.5, 205.3, 204.1 s. Bounds near the claims,
        # not 250 s (issue 14).
        low, high = CALM_TURN_SECONDS if sea == "calm" else WAVE_TURN_SECONDS
        assert low <= m["time_to_98_percent"] <= high, (draft, m)


def test_with_wave_heading_in_the_measurement_the_ship_still_comes_round(paper_runs):
    # Not the paper's claim: with wo = 0.3 the observer passes the wave-frequency
    # heading into the rudder, which runs at its rate limit and shakes the ship by
    # several degrees (see docs/fig8.md, "The honest result"). It must still turn
    # and hold roughly, never run away.
    for draft in DRAFTS:
        run = paper_runs["waves", draft]
        after_turn = np.unwrap(run["lowFrequencyHeading"])[run["time"] >= 200]
        assert np.max(np.abs(after_turn - 1.0)) < 20 * DEG, draft


@pytest.mark.parametrize("sea", list(SEAS))
def test_rudder_within_its_limit_and_rate(paper_runs, sea):
    for draft in DRAFTS:
        rudder = paper_runs[sea, draft]["rudderAngle"]
        assert np.max(np.abs(rudder)) <= 35 * DEG + 1e-12
        rate = np.abs(np.diff(rudder)) / 0.1
        # The servo law makes delta' = -k1 tanh(k2 (delta - delta_d)) at each sample;
        # between samples the held command lets the rate drift by a few per cent.
        assert np.max(rate) <= PAPER_GAINS["servoRateLimit"] * 1.05, (draft, np.max(rate))


@pytest.mark.parametrize("sea", ["calm", "eq3 waves"])
def test_the_deeper_the_draft_the_larger_the_early_rudder(paper_runs, sea):
    # Mean |rudder| over the first minute: every ship saturates at first, the ship
    # with the smallest K/T (the deepest) stays there longest.
    early = [np.mean(np.abs(paper_runs[sea, d]["rudderAngle"][:601])) for d in (6.8, 9.5, 12.8)]
    assert early[0] < early[1] < early[2], [e / DEG for e in early]


def continuous_reference(K, T, stop, dt=0.005, te=2.5, ship_rate=4 * DEG, limit=35 * DEG,
                         wo=0.3, wc=0.04, b0=0.00065, k1=0.05, k2=20.0, xi=1.0, wn=0.03, setpoint=1.0):
    """The same closed loop in continuous time, integrated here by RK4: Nomoto ship and
    steering machine (eqs. 3, 5), LESO (eqs. 14-15), PD law (eq. 16), servo law
    (eqs. 30-33) and reference model (eq. 45)."""
    l1, l2, l3 = 3 * wo, 3 * wo**2, wo**3
    kp, kd = wc**2, 2 * wc

    def f(x):
        psi, r, delta, z1, z2, z3, pd, pdr = x
        pdd = wn**2 * (setpoint - pd) - 2 * xi * wn * pdr
        demand = min(max((-kp * (z1 - pd) - kd * (z2 - pdr) + pdd - z3) / b0, -limit), limit)
        command = te * (-k1 * math.tanh(k2 * (delta - demand))) + delta
        ddelta = min(max((min(max(command, -limit), limit) - delta) / te, -ship_rate), ship_rate)
        e = z1 - psi
        return np.array([r, (K * delta - r) / T, ddelta,
                         z2 - l1 * e, z3 - l2 * e + b0 * delta, -l3 * e, pdr, pdd])

    x = np.zeros(8)
    n = int(round(stop / dt))
    every = int(round(0.1 / dt))
    out = [x.copy()]
    for k in range(n):
        k1_ = f(x); k2_ = f(x + dt / 2 * k1_); k3_ = f(x + dt / 2 * k2_); k4_ = f(x + dt * k3_)
        x = x + dt / 6 * (k1_ + 2 * k2_ + 2 * k3_ + k4_)
        if (k + 1) % every == 0:
            out.append(x.copy())
    return np.array(out)


def test_trajectory_matches_an_independent_continuous_time_integration(paper_runs):
    run = paper_runs["calm", 12.8]
    reference = continuous_reference(0.0702, 141.6738, 600)
    heading = np.unwrap(run["heading"])
    # A 0.1 s sampled controller against the continuous one of the paper. The servo
    # command is held between samples, so the sampled rudder moves about 2 % slower
    # than k1 while it ramps (0.049 instead of 0.05 rad/s): about 0.5 deg behind at
    # the end of a long ramp, and the heading a little behind with it.
    assert np.max(np.abs(heading - reference[:, 0])) < 0.2 * DEG
    assert np.max(np.abs(run["rudderAngle"] - reference[:, 2])) < 1.0 * DEG


def test_heading_wrap_across_north_takes_the_short_way(ship_fmu, autopilot_fmu):
    run = closed_loop(ship_fmu, autopilot_fmu, stop_time=400, step=0.1, setpoint=10 * DEG,
                      ship_parameters=dict(initialHeading=350 * DEG), autopilot_parameters=PAPER_GAINS)
    heading = np.unwrap(run["heading"])
    assert heading[0] == pytest.approx(350 * DEG)
    assert heading[-1] == pytest.approx(370 * DEG, abs=0.5 * DEG), "20 deg to starboard across north"
    assert np.max(heading) < 371 * DEG and np.min(heading) > 349.5 * DEG
    assert np.all((run["heading"] >= 0) & (run["heading"] < 2 * math.pi))
    assert abs(run["headingError"][-1]) < 0.5 * DEG


@pytest.mark.parametrize("factor", [0.5, 2.0])
def test_a_wrong_control_gain_still_turns(ship_fmu, autopilot_fmu, factor):
    gains = dict(PAPER_GAINS, controlGain=PAPER_GAINS["controlGain"] * factor)
    run = closed_loop(ship_fmu, autopilot_fmu, stop_time=600, step=0.1, setpoint=1.0, autopilot_parameters=gains)
    m = turn_metrics(run["time"], np.unwrap(run["heading"]), run["rudderAngle"], 1.0)
    assert m["overshoot"] < 3 * DEG, m
    assert abs(np.unwrap(run["heading"])[-1] - 1.0) < 0.5 * DEG, m


def test_communication_step_barely_matters(ship_fmu, autopilot_fmu):
    fine = closed_loop(ship_fmu, autopilot_fmu, stop_time=600, step=0.05, setpoint=1.0, autopilot_parameters=PAPER_GAINS)
    coarse = closed_loop(ship_fmu, autopilot_fmu, stop_time=600, step=0.5, setpoint=1.0, autopilot_parameters=PAPER_GAINS)
    difference = np.unwrap(fine["heading"])[::10] - np.unwrap(coarse["heading"])
    assert np.max(np.abs(difference)) < 0.5 * DEG


def test_off_heading_alarm_fires_when_the_rudder_jams(ship_fmu, autopilot_fmu):
    jammed = closed_loop(ship_fmu, autopilot_fmu, stop_time=200, step=0.1, setpoint=1.0,
                         autopilot_parameters=dict(PAPER_GAINS, referenceNaturalFrequency=0.3),
                         rudder_override=lambda t: 0.0)
    alarm = jammed["offHeadingAlarm"] > 0.5
    error = np.abs(np.angle(np.exp(1j * (jammed["heading"] - jammed["headingReference"]))))
    above = error > 10 * DEG
    assert alarm.any(), "a jammed rudder must raise the alarm"
    # Suppressed while the commanded turn lasts (headingReference more than 0.2 deg
    # from the setpoint, or moving by more than 0.01 deg/s), then raised offHeadingDelay
    # (20 s) after it, the heading being off by then.
    turning = (np.abs(jammed["headingReference"] - 1.0) > 0.2 * DEG) | (np.abs(jammed["headingReferenceRate"]) > 0.01 * DEG)
    turn_end = np.argmax(~turning)
    assert turn_end > 0 and not turning[turn_end:].any() and above[turn_end:].all()
    first_alarm = np.argmax(alarm)
    assert jammed["time"][first_alarm] - jammed["time"][turn_end] == pytest.approx(20.0, abs=0.25)
    normal = closed_loop(ship_fmu, autopilot_fmu, stop_time=200, step=0.1, setpoint=1.0, autopilot_parameters=PAPER_GAINS)
    assert not (normal["offHeadingAlarm"] > 0.5).any()
