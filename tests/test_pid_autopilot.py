"""PidAutopilot (Fossen's PID with reference feed-forward and notch + low-pass wave
filter) steering NomotoShip through FMPy, with shipcosim.closed_loop as for
LadrcAutopilot: the same connection contract, the calm-water turn, and the issue-9
seaway figures (benchmarks/pid_autopilot.py's scenario: 300 s to settle, 1800 s of
course keeping, then a 20 deg course change). The bounds are the spread measured over
seeds 1-5 (fmu-pid-autopilot/README.md), a little widened, and checked per seed."""

import math
import pathlib
import sys

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from shipcosim import closed_loop

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "benchmarks"))
import pid_autopilot  # noqa: E402

DEG = math.pi / 180
CONTRACT = {"headingSetpoint": "input", "heading": "input", "rudderAngle": "input", "rudderCommand": "output"}


def test_model_description_is_valid(pid_autopilot_fmu):
    assert validate_fmu(str(pid_autopilot_fmu)) == []


def test_the_connection_contract_is_ladrc_autopilots(pid_autopilot_fmu, autopilot_fmu):
    for fmu in (pid_autopilot_fmu, autopilot_fmu):
        variables = {v.name: v for v in read_model_description(str(fmu)).modelVariables}
        for name, causality in CONTRACT.items():
            assert variables[name].causality == causality and variables[name].type == "Real", (fmu.name, name)
            assert variables[name].unit == "rad", (fmu.name, name)


def test_closed_loop_takes_it_like_ladrc_autopilot(ship_fmu, pid_autopilot_fmu):
    run = closed_loop(ship_fmu, pid_autopilot_fmu, stop_time=60, step=0.1, setpoint=0.2,
                      autopilot_outputs=("rudderCommand", "filteredHeading", "rudderLimitReached"))
    assert [l for l in run["log"] if l.status != "OK"] == []
    assert run["rudderCommand"][0] > 0 and np.all(np.isfinite(run["filteredHeading"]))


@pytest.mark.parametrize("condition,t98,overshoot", [
    # condition, time to 98 % [s], overshoot [deg] (measured with the integral held in
    # the turn: 202.0 s and 0.003 deg at full load; at 9.5 m (4) and in ballast (2) the
    # feed-forward sized for the full-load ship turns the lighter ship ahead of the
    # reference: 173.7 s and 0.10 deg, 164.4 s and 0.16 deg).
    (9, (201.0, 203.0), 0.05),
    (4, (172.5, 175.0), 0.15),
    (2, (163.0, 166.0), 0.25),
])
def test_calm_water_20_deg_turn(condition, t98, overshoot):
    f = pid_autopilot.run(condition, 0.0, 1, settle=300.0, keep=1.0, turn=900.0)
    assert t98[0] <= f["turn_98"] <= t98[1], f
    assert f["turn_overshoot"] <= overshoot, f


# Per sea: the seeds run here and the bounds (LF error RMS [deg], travel [deg/h]); measured
# at full load over seeds 1-5: Hs 3 0.067-0.078 deg, 197-218 deg/h; Hs 5 0.164-0.192 deg,
# 296-331 deg/h; Hs 7 0.298-0.347 deg, 426-476 deg/h; never at the rate limit; turn
# overshoot at most 0.15, 0.36, 0.66 deg, 98 % of the turn after 167-236 s.
SEAS = {
    3.0: ([1], (0.060, 0.085), (185, 230), 0.3),
    5.0: ([1], (0.155, 0.200), (285, 340), 0.5),
    7.0: ([1, 2, 3], (0.290, 0.355), (415, 485), 0.8),
}


@pytest.mark.parametrize("hs,seed", [(hs, seed) for hs, (seeds, *_rest) in SEAS.items() for seed in seeds])
def test_seaway_figures_at_full_load(hs, seed):
    _, lf, travel, overshoot = SEAS[hs]
    f = pid_autopilot.run(9, hs, seed)
    assert lf[0] <= f["lf_error_rms"] <= lf[1], f
    assert travel[0] <= f["travel_per_hour"] <= travel[1], f
    assert f["at_rate_limit"] == 0.0, f
    assert f["limit_reached"] == 0.0, f
    assert f["turn_overshoot"] <= overshoot, f
    assert 160.0 <= f["turn_98"] <= 240.0, f


def test_without_the_wave_filter_the_rudder_runs_at_its_rate_limit():
    # waveFilter false: the derivative gain (66 s) passes the wave-frequency heading rate
    # into the rudder (measured at Hs 7 m: 94 % of the time at the rate limit, 14,000
    # deg/h, LF error 5.7-7.4 deg).
    f = pid_autopilot.run(9, 7.0, 1, keep=600.0, turn=300.0, autopilot_parameters={"waveFilter": False})
    assert f["at_rate_limit"] > 0.9 and f["travel_per_hour"] > 12000 and f["lf_error_rms"] > 4.0, f


def loop_margins(gains, filter_parameters, K, T, steering_time_constant=2.5):
    """Phase margin [deg] and gain margin of the continuous loop PID x wave filter x
    steering gear lag x Nomoto ship, L = (Kp + Kd s + Ki / s) h(s) K / (s (T s + 1) (T_E s + 1))."""
    w = np.logspace(-4, 1, 400001)
    s = 1j * w
    wn, zn, wf, zf = filter_parameters
    h = (s * s + 2 * zn * wn * s + wn**2) / (s * s + 2 * wn * s + wn**2) * wf**2 / (s * s + 2 * zf * wf * s + wf**2)
    kp, kd, ki = gains
    L = (kp + kd * s + ki / s) * h * K / (s * (T * s + 1) * (steering_time_constant * s + 1))
    crossings = np.nonzero(np.diff(np.sign(np.abs(L) - 1)))[0]
    phase_margin = min(180 + np.degrees(np.angle(L[i])) for i in crossings)
    phase = np.unwrap(np.angle(L))
    at_minus_180 = np.nonzero(np.diff(np.sign(phase + np.pi)))[0]
    gain_margin = min([1 / abs(L[i]) for i in at_minus_180] or [math.inf])
    return phase_margin, gain_margin


@pytest.mark.parametrize("K,T,phase_margin,gain_margin", [
    (0.0702, 141.6738, 35.5, 2.54),   # full load: the design ship
    (0.4359, 616.5128, 19.4, math.inf),  # 9.5 m (condition 4)
    (0.1663, 202.6424, 18.3, 1.48),   # ballast (condition 2)
])
def test_the_filter_costs_phase_margin(pid_autopilot_fmu, K, T, phase_margin, gain_margin):
    # The margins of fmu-pid-autopilot/README.md: the gains as the FMU computes them, the filter as set.
    from shipcosim import Fmu
    with Fmu(str(pid_autopilot_fmu), instance_name="gains") as fmu:
        fmu.initialize(0.0)
        gains = [fmu.get(n) for n in ("proportionalGain", "derivativeGain", "integralGain")]
        filter_parameters = [fmu.get(n) for n in ("waveFrequency", "notchDamping", "lowPassFrequency", "lowPassDamping")]
    pm, gm = loop_margins(gains, filter_parameters, K, T)
    assert abs(pm - phase_margin) < 0.1, pm
    assert (gm == gain_margin) if math.isinf(gain_margin) else abs(gm - gain_margin) < 0.01, gm
    # Without the filter: 67 deg at full load.
    if T == 141.6738:
        pm, _ = loop_margins(gains, (0.5, 1.0, 1e6, 1.0), K, T)
        assert abs(pm - 67.1) < 0.2, pm
