"""Turns at a set rate or radius, the design scheduled on the speed, and every heading
to the sea: both autopilots, per seed. Prints Markdown tables (per run, then a summary
that checks the targets) and writes them as CSV.

    .venv/bin/python benchmarks/turns_and_seas.py                  # everything, 10 seeds
    .venv/bin/python benchmarks/turns_and_seas.py --parts turns --seeds 2   # a quick look

Parts:
- ``turns``: NomotoShip at loading conditions 2, 4 and 9. The overshoot of 20 deg and
  1 rad course changes in every turnMode (heading; rateOfTurn at 10 deg/min; radius
  1 nm) in calm water and at Hs 7 m; the steady rate of turn of long turns at 5, 10, 30
  and 60 deg/min in calm water and at Hs 5 m (the setpoint is led 120 deg ahead of the
  turn for 600 s, then held); the peak rudder of the 20 deg change at 10 deg/min.
- ``radius``: Kvlcc2Ship at full scale, connected speed -> shipSpeed, the radius mode
  at 1 to 5 nm over a 300 deg turn: the radius of the circle fitted to the positions of
  the steady part.
- ``speed``: Kvlcc2Ship at full scale with its propeller at 50, 75 and 100 % of the
  self-propulsion point, each autopilot tuned once at the service speed, with and
  without speed -> shipSpeed: a 20 deg turn in calm water (overshoot, oscillation
  after it) and course keeping at Hs 5 m (LF heading error, rudder travel).
- ``seas``: NomotoShip's JONSWAP sea met at its loading condition's speed, the waves
  travelling towards 180, 135, 90, 45 and 0 deg relative to the heading, Hs 5 and 7 m,
  loading conditions 2 and 9: defaults against defaults; in head, beam and following
  seas PidAutopilot at 0.5, 1, 1.5 and 2 times its natural frequency against
  LadrcAutopilot's three steering modes; the time at the rudder rate limit; the
  estimated wave frequency against the hull's peakEncounterFrequency; the LF heading
  error and the rudder travel by frequency band. ``--components N`` realises the sea
  with N harmonics instead of the hull's 200.

Both autopilots run with their defaults (tuned for loading condition 9), on the hull
they steer; Kvlcc2Ship's tuning is identified from its zig-zag (shipcosim.identify).
"""

import argparse
import csv
import math
import os
import pathlib
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

from shipcosim import closed_loop  # noqa: E402
from shipcosim.fmu import Fmu  # noqa: E402
from shipcosim.identify import (autopilot_parameters, fit_nomoto, fit_steering_gear, pid_autopilot_parameters,  # noqa: E402
                                rudder_step, zigzag)
from shipcosim.turns import circle_radius, led_setpoint, steady_rate  # noqa: E402

DEG = math.pi / 180
NM = 1852.0
STEP = 0.1
FMU = ROOT / "target" / "fmu"
AUTOPILOTS = {"Ladrc": "LadrcAutopilot.fmu", "Pid": "PidAutopilot.fmu"}
MODES = {"heading": 1, "rateOfTurn": 2, "radius": 3}
# Speeds of Table 5 by loading condition (ballast 1-3, half 4-6, full 7-9).
LC_SPEED = {c: 7.2 if c <= 3 else 7.07 if c <= 6 else 6.945 for c in range(1, 10)}
COURSE = 0.5
SHIP_RATE_LIMIT = 4 * DEG  # NomotoShip's default rudderRateLimit
SERVO_RATE_LIMIT = 0.05  # LadrcAutopilot's default servoRateLimit k1
# The setpoint of the long turns leads the turn: it starts LEAD ahead and moves at the
# turn rate. The gap to the desired heading then grows by the ramp in (half the ramp
# time at the rate: less than 160 deg up to 60 deg/min) and always exceeds the braking
# distance, so the turn reaches its rate and keeps it, and stays below half a turn, so
# the setpoint is always ahead the short way.
LEAD, LONG_TURN = 20 * DEG, 600.0


def _nomoto(condition, hs, seed, **extra):
    ship = dict(loadingCondition=condition, significantWaveHeight=hs, waveSeed=seed, waveSpectrum=2,
                shipSpeed=LC_SPEED[condition], initialHeading=COURSE)
    ship.update(extra)
    return ship


def _wrap(x):
    return x % (2 * math.pi)


# The overshoot is the classical one, the first swing past the setpoint: the largest
# excursion beyond it from the first time the LF heading reaches it until it is back
# (or, if it stays beyond, until this long after the desired heading has landed within
# 0.2 deg of the setpoint, the end of the commanded turn). Later the LF heading wanders
# with the sea as in any course keeping; that is the course-keeping error's, not the
# turn's.
SETTLING = 600.0


def _overshoot(lf, time, start, change, reference=None):
    target = COURSE + change
    beyond = np.sign(change) * (lf - target)
    window = time >= start
    if reference is not None:
        off = np.nonzero(window & (np.abs(COURSE + np.unwrap(reference - COURSE) - target) > 0.2 * DEG))[0]
        landed = time[off[-1]] if len(off) else start
        window &= time <= landed + SETTLING
    reached = np.nonzero(window & (beyond >= 0))[0]
    if not len(reached):
        return 0.0
    back = np.nonzero(window[reached[0]:] & (beyond[reached[0]:] < 0))[0]
    end = reached[0] + back[0] if len(back) else np.nonzero(window)[0][-1] + 1
    return float(np.max(beyond[reached[0]:end])) / DEG


# ---------------------------------------------------------------- turns (NomotoShip)

def turn_case(case):
    autopilot, condition, mode, change, hs, seed = case
    parameters = dict(turnMode=MODES[mode], turnRate=10 * DEG / 60, turnRadius=NM)
    settle = 300.0 if hs > 0 else 0.0
    run = closed_loop(FMU / "NomotoShip.fmu", FMU / AUTOPILOTS[autopilot], stop_time=settle + 1500.0, step=STEP,
                      setpoint=lambda t: _wrap(COURSE + (change if t >= settle else 0.0)),
                      ship_parameters=_nomoto(condition, hs, seed), autopilot_parameters=parameters,
                      ship_outputs=("lowFrequencyHeading", "rudderAngle"), autopilot_outputs=("rudderCommand", "headingReference"))
    lf = COURSE + np.unwrap(run["lowFrequencyHeading"] - COURSE)
    after = run["time"] >= settle
    return dict(part="turn", autopilot=autopilot, condition=condition, mode=mode, change_deg=round(change / DEG, 1),
                hs=hs, seed=seed, overshoot_deg=_overshoot(lf, run["time"], settle, change, run["headingReference"]),
                peak_rudder_deg=float(np.max(np.abs(run["rudderAngle"][after]))) / DEG)


def rate_case(case):
    autopilot, condition, rate_dpm, hs, seed = case
    rate = rate_dpm * DEG / 60
    settle = 300.0 if hs > 0 else 0.0
    total = LEAD + rate * LONG_TURN
    setpoint = led_setpoint(COURSE, settle, total, rate, LEAD)
    run = closed_loop(FMU / "NomotoShip.fmu", FMU / AUTOPILOTS[autopilot], stop_time=settle + LONG_TURN + 1200.0,
                      step=STEP, setpoint=setpoint, ship_parameters=_nomoto(condition, hs, seed),
                      autopilot_parameters=dict(turnMode=MODES["rateOfTurn"], turnRate=rate),
                      ship_outputs=("lowFrequencyHeading", "rudderAngle"),
                      autopilot_outputs=("rudderCommand", "headingReferenceRate", "headingReference"))
    t = run["time"]
    lf = COURSE + np.unwrap(run["lowFrequencyHeading"] - COURSE)
    measured, window = steady_rate(t, lf, run["headingReferenceRate"], rate)
    return dict(part="rate", autopilot=autopilot, condition=condition, rate_dpm=rate_dpm, hs=hs, seed=seed,
                steady_s=window, rate_error_pct=100 * (measured / rate - 1),
                overshoot_deg=_overshoot(lf, t, settle, total, run["headingReference"]))


# ---------------------------------------------------------------- Kvlcc2Ship

FULL_SCALE = {"scale": 2}


def kvlcc2_tuning():
    """Both autopilots' parameters for the full-scale KVLCC2 from its zig-zag at the
    service speed (docs/own-hull.md), with nominalSpeed the service speed."""
    hull = FMU / "Kvlcc2Ship.fmu"
    zz = zigzag(hull, rudder=10 * DEG, heading_change=10 * DEG, stop_time=300, parameters=FULL_SCALE)
    fit = fit_nomoto(zz["time"], zz["heading"], zz["rudderAngle"])
    step = rudder_step(hull, rudder=20 * DEG, stop_time=120, parameters=FULL_SCALE)
    gear = fit_steering_gear(step["time"], step["rudderCommand"], step["rudderAngle"])
    fmu = Fmu(str(hull), instance_name="probe")
    try:
        fmu.initialize(0.0, **FULL_SCALE)
        service, n_sp = fmu.get("serviceSpeed"), fmu.get("effectivePropellerSpeed")
    finally:
        fmu.close()
    ladrc = dict(autopilot_parameters(fit, gear=gear), rudderLimit=30 * DEG, nominalSpeed=service)
    pid = dict(pid_autopilot_parameters(fit, ladrc["referenceNaturalFrequency"]), rudderLimit=30 * DEG, nominalSpeed=service)
    return dict(Ladrc=ladrc, Pid=pid, service_speed=service, self_propulsion=n_sp)


def radius_case(case):
    autopilot, radius_nm, tuning = case
    total, start = 300 * DEG, 60.0
    parameters = dict(tuning[autopilot], turnMode=MODES["radius"], turnRadius=radius_nm * NM)

    setpoint = led_setpoint(COURSE, start, total, tuning["service_speed"] / (radius_nm * NM), LEAD)

    stop = start + total / (0.5 * tuning["service_speed"] / (radius_nm * NM)) + 600
    run = closed_loop(FMU / "Kvlcc2Ship.fmu", FMU / AUTOPILOTS[autopilot], stop_time=stop, step=STEP,
                      setpoint=setpoint, ship_parameters=dict(FULL_SCALE, initialHeading=COURSE),
                      autopilot_parameters=parameters, connections={"speed": "shipSpeed"},
                      ship_outputs=("heading", "rudderAngle", "northPosition", "eastPosition", "speed"),
                      autopilot_outputs=("rudderCommand", "headingReferenceRate"))
    rate = run["headingReferenceRate"]
    moving = np.nonzero(np.abs(rate) > 0)[0]
    # The steady part: the reference turning at the speed's rate, after its ramp in
    # and the ship's lag, until it ramps out.
    wanted = run["speed"] / (radius_nm * NM)
    steady = np.nonzero(np.abs(rate - wanted) <= 0.02 * wanted)[0]
    first = steady[0] + (steady[-1] - steady[0]) // 3
    window = slice(first, steady[-1])
    measured = circle_radius(run["northPosition"][window], run["eastPosition"][window])
    return dict(part="radius", autopilot=autopilot, radius_nm=radius_nm, radius_error_pct=100 * (measured / (radius_nm * NM) - 1),
                steady_s=float(run["time"][steady[-1]] - run["time"][first]),
                speed_drop_pct=100 * (1 - float(np.min(run["speed"][moving])) / tuning["service_speed"]),
                peak_rudder_deg=float(np.max(np.abs(run["rudderAngle"]))) / DEG)


def speed_case(case):
    autopilot, fraction, connected, hs, seed, tuning = case
    # The ship settles at its speed (from the service speed it starts at), keeps its
    # course (the statistics), then turns by 20 deg and is watched for a limit cycle.
    settle, hold, after = 2400.0, 1200.0, 1800.0
    change = 20 * DEG
    hull = dict(FULL_SCALE, propellerSpeed=fraction * tuning["self_propulsion"], initialHeading=COURSE,
                significantWaveHeight=hs, waveSeed=seed, waveSpectrum=2)
    run = closed_loop(FMU / "Kvlcc2Ship.fmu", FMU / AUTOPILOTS[autopilot], stop_time=settle + after, step=STEP,
                      setpoint=lambda t: _wrap(COURSE + (change if t >= settle else 0.0)), ship_parameters=hull,
                      autopilot_parameters=dict(tuning[autopilot]), connections={"speed": "shipSpeed"} if connected else None,
                      ship_outputs=("lowFrequencyHeading", "rudderAngle", "speed"), autopilot_outputs=("rudderCommand", "headingReference"))
    t = run["time"]
    lf = COURSE + np.unwrap(run["lowFrequencyHeading"] - COURSE)
    keep = (t >= settle - hold) & (t < settle)
    last = t >= settle + after - 600
    rudder = run["rudderAngle"]
    return dict(part="speed", autopilot=autopilot, propeller_pct=round(100 * fraction), speed_input=connected, hs=hs,
                seed=seed, speed=float(np.mean(run["speed"][keep])),
                lf_error_deg=float(np.sqrt(np.mean((lf[keep] - COURSE) ** 2))) / DEG,
                travel_deg_h=float(np.sum(np.abs(np.diff(rudder[keep])))) / DEG / (hold / 3600),
                overshoot_deg=_overshoot(lf, t, settle, change, run["headingReference"]),
                # In calm water: half the peak-to-peak LF heading over the last 600 s,
                # and how often it crosses the setpoint in the last 1200 s (a limit
                # cycle crosses it again and again; a slow tail not at all).
                oscillation_deg=float(np.ptp(lf[last])) / 2 / DEG if hs == 0 else math.nan,
                crossings=int(np.count_nonzero(np.diff(np.sign(lf[t >= settle + after - 1200] - (COURSE + change))) != 0))
                if hs == 0 else -1)


# ---------------------------------------------------------------- seas (NomotoShip)

def sea_case(case):
    """One course-keeping run; `speed` None is the loading condition's, `components` the
    sea's waveComponents (None: the hull's default)."""
    autopilot, setting, condition, direction, hs, seed, speed, components = case
    settle, hold = 600.0, 1800.0
    parameters = {}
    if autopilot == "Pid":
        parameters["designNaturalFrequency"] = 0.025 * setting
    else:
        parameters["steeringMode"] = int(setting)
    ship = _nomoto(condition, hs, seed, waveDirection=_wrap(COURSE + direction * DEG))
    if speed is not None:
        ship["shipSpeed"] = speed
    if components is not None:
        ship["waveComponents"] = components
    outputs = ("rudderCommand", "estimatedWaveFrequency") if autopilot == "Ladrc" else ("rudderCommand",)
    run = closed_loop(FMU / "NomotoShip.fmu", FMU / AUTOPILOTS[autopilot], stop_time=settle + hold, step=STEP,
                      setpoint=COURSE, ship_parameters=ship, autopilot_parameters=parameters,
                      ship_outputs=("lowFrequencyHeading", "rudderAngle", "peakEncounterFrequency"),
                      autopilot_outputs=outputs)
    t = run["time"]
    keep = t >= settle
    lf = COURSE + np.unwrap(run["lowFrequencyHeading"] - COURSE)
    rudder = run["rudderAngle"]
    rates = np.abs(np.diff(rudder)) / STEP
    limit = min(SERVO_RATE_LIMIT, SHIP_RATE_LIMIT) if autopilot == "Ladrc" else SHIP_RATE_LIMIT
    row = dict(part="slow sea" if speed is not None else "sea", ship_speed=ship["shipSpeed"], autopilot=autopilot, setting=setting, condition=condition, direction=direction, hs=hs, seed=seed,
               lf_error_deg=float(np.sqrt(np.mean((lf[keep] - COURSE) ** 2))) / DEG,
               travel_deg_h=float(np.sum(np.abs(np.diff(rudder[keep])))) / DEG / (hold / 3600),
               rate_limited_pct=100 * float(np.mean(rates[keep[1:]] >= 0.95 * limit)),
               encounter=float(np.mean(run["peakEncounterFrequency"][keep])))
    if autopilot == "Ladrc":
        row["estimated"] = float(np.mean(run["estimatedWaveFrequency"][keep]))
    row.update(_bands(lf[keep] - COURSE, rudder[keep]))
    return row


# Frequency bands [rad/s] of the LF heading error and of the rudder travel. The waves
# are met at 0.3 rad/s and above in every direction of the seas part; in following and
# quartering seas, harmonics near w = g / (U cos beta) are met at almost zero frequency
# and move the LF heading in the control loop's own band.
LF_BANDS = ((0.0, 0.02), (0.02, 0.05), (0.05, 0.1), (0.1, math.inf))
WAVE_BAND_EDGE = 0.1


def _band_pass(x, low, high):
    """x with only its Fourier components in [low, high) rad/s, by the FFT of the whole
    record: the bins are 2 pi / record length apart (0.0035 rad/s for 1800 s), so the
    lowest band holds a few of them. The bands' RMS values add in quadrature to the
    whole; travel is a sum of |steps| and does not add up over bands."""
    spectrum = np.fft.rfft(x - np.mean(x))
    w = 2 * np.pi * np.fft.rfftfreq(len(x), STEP)
    return np.fft.irfft(spectrum * ((w >= low) & (w < high)), len(x))


def _bands(error, rudder):
    """The RMS of the LF heading error [deg] in each of LF_BANDS (its mean goes with the
    lowest), and the rudder travel [deg/h] below and above WAVE_BAND_EDGE."""
    hours = len(rudder) * STEP / 3600
    row = {}
    for low, high in LF_BANDS:
        part = _band_pass(error, low, high) + (np.mean(error) if low == 0.0 else 0.0)
        row[f"lf_{low:g}_{high:g}_deg"] = float(np.sqrt(np.mean(part**2))) / DEG
    for name, (low, high) in (("travel_below_deg_h", (0.0, WAVE_BAND_EDGE)), ("travel_above_deg_h", (WAVE_BAND_EDGE, math.inf))):
        row[name] = float(np.sum(np.abs(np.diff(_band_pass(rudder, low, high))))) / DEG / hours
    return row


def _run_all(function, cases, workers):
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(function, cases, chunksize=4))


def _table(rows, columns):
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for r in rows:
        lines.append("| " + " | ".join(f"{r[c]:.3g}" if isinstance(r.get(c), float) else str(r.get(c, "")) for c in columns) + " |")
    return "\n".join(lines)


def summary(rows):
    """The targets, checked over the rows: one line each."""
    out = []
    by = lambda **kw: [r for r in rows if all(r.get(k) == v for k, v in kw.items())]  # noqa: E731
    rate = by(part="rate")
    if rate:
        for hs, limit in ((0.0, 3.0), (5.0, 10.0)):
            for a in AUTOPILOTS:
                worst = max((abs(r["rate_error_pct"]) for r in rate if r["hs"] == hs and r["autopilot"] == a), default=math.nan)
                out.append(f"- rate of turn, {a}, Hs {hs:g}: worst steady rate error {worst:.2f} % (target {limit:g} %)")
    turn = by(part="turn")
    if turn:
        for hs, limit in ((0.0, 0.5), (7.0, 1.0)):
            for a in AUTOPILOTS:
                for mode in MODES:
                    sel = [r for r in turn if r["hs"] == hs and r["autopilot"] == a and r["mode"] == mode]
                    if sel:
                        w = max(sel, key=lambda r: r["overshoot_deg"])
                        out.append(f"- overshoot, {a}, {mode}, Hs {hs:g}: worst {w['overshoot_deg']:.2f} deg "
                                   f"(LC {w['condition']}, {w['change_deg']} deg, seed {w['seed']}; target {limit} deg)")
        for a in AUTOPILOTS:
            sel = [r for r in turn if r["autopilot"] == a and r["mode"] == "rateOfTurn" and r["change_deg"] == 20.0 and r["hs"] == 0.0]
            if sel:
                out.append(f"- 20 deg at 10 deg/min, {a}: peak rudder {max(r['peak_rudder_deg'] for r in sel):.1f} deg (target 15)")
    radius = by(part="radius")
    for a in AUTOPILOTS:
        sel = [r for r in radius if r["autopilot"] == a]
        if sel:
            out.append(f"- radius, {a}: worst radius error {max(abs(r['radius_error_pct']) for r in sel):.2f} % (target 5 %)")
    speed = by(part="speed")
    for a in AUTOPILOTS:
        calm = [r for r in speed if r["autopilot"] == a and r["hs"] == 0.0]
        if calm:
            w = max(calm, key=lambda r: r["overshoot_deg"])
            connected = [r for r in calm if r["speed_input"]]
            w = max(connected, key=lambda r: r["overshoot_deg"])
            out.append(f"- speed, {a}, calm 20 deg turns with the input: worst overshoot {w['overshoot_deg']:.2f} deg "
                       f"({w['propeller_pct']} %), largest oscillation over the last 600 s "
                       f"{max(r['oscillation_deg'] for r in connected):.4f} deg, crossings of the setpoint in the last "
                       f"1200 s at most {max(r['crossings'] for r in connected)} (target 1 deg, no limit cycle); without "
                       f"the input worst overshoot {max(r['overshoot_deg'] for r in calm if not r['speed_input']):.2f} deg")
        sea_turns = [r for r in speed if r["autopilot"] == a and r["hs"] > 0 and r["speed_input"]]
        if sea_turns:
            out.append(f"- speed, {a}, Hs 5 20 deg turns with the input: worst overshoot {max(r['overshoot_deg'] for r in sea_turns):.2f} deg")
        sea = [r for r in speed if r["autopilot"] == a and r["hs"] > 0]
        for pct in sorted({r["propeller_pct"] for r in sea}):
            pairs = [(w, o) for w in sea for o in sea if w["propeller_pct"] == o["propeller_pct"] == pct and w["seed"] == o["seed"]
                     and w["speed_input"] and not o["speed_input"]]
            if pairs:
                # "No worse": within 0.001 deg, 1 deg/h (the figures' last digit).
                lf = sum(w["lf_error_deg"] <= o["lf_error_deg"] + 1e-3 for w, o in pairs)
                tr = sum(w["travel_deg_h"] <= o["travel_deg_h"] + 1.0 for w, o in pairs)
                out.append(f"- speed, {a}, {pct} %, Hs 5: with the input LF error no worse (0.001 deg) at {lf} of {len(pairs)} seeds, "
                           f"travel no worse at {tr} of {len(pairs)} (mean LF {np.mean([w['lf_error_deg'] for w, _ in pairs]):.3f} / "
                           f"{np.mean([o['lf_error_deg'] for _, o in pairs]):.3f} deg, travel {np.mean([w['travel_deg_h'] for w, _ in pairs]):.0f} / "
                           f"{np.mean([o['travel_deg_h'] for _, o in pairs]):.0f} deg/h)")
    sea = by(part="sea")
    if sea:
        key = lambda r: (r["condition"], r["direction"], r["hs"], r["seed"])  # noqa: E731
        ladrc = {key(r): r for r in sea if r["autopilot"] == "Ladrc" and r["setting"] == 2}
        pid = {key(r): r for r in sea if r["autopilot"] == "Pid" and r["setting"] == 1.0}
        for d in sorted({k[1] for k in ladrc}, reverse=True):
            for hs in sorted({k[2] for k in ladrc}):
                ks = [k for k in ladrc if k[1] == d and k[2] == hs and k in pid]
                ok = sum(ladrc[k]["lf_error_deg"] <= max(1.1 * pid[k]["lf_error_deg"], pid[k]["lf_error_deg"] + 0.02)
                         and ladrc[k]["travel_deg_h"] <= pid[k]["travel_deg_h"] for k in ks)
                out.append(f"- seas {d} deg, Hs {hs:g}: defaults, LADRC within 10 % (or 0.02 deg) of PID's LF error with no more "
                           f"travel at {ok} of {len(ks)} runs (LF mean {np.mean([ladrc[k]['lf_error_deg'] for k in ks]):.3f} / "
                           f"{np.mean([pid[k]['lf_error_deg'] for k in ks]):.3f} deg, travel "
                           f"{np.mean([ladrc[k]['travel_deg_h'] for k in ks]):.0f} / {np.mean([pid[k]['travel_deg_h'] for k in ks]):.0f} deg/h)")
        for d in sorted({k[1] for k in ladrc}, reverse=True):
            ks = [k for k in ladrc if k[1] == d and k in pid]
            ratio = lambda name: np.exp(np.mean([np.log(ladrc[k][name] / pid[k][name]) for k in ks]))  # noqa: E731
            lf = ", ".join(f"{low:g}-{high:g} rad/s {ratio(f'lf_{low:g}_{high:g}_deg'):.2f}" for low, high in LF_BANDS)
            share = np.mean([1 - (pid[k][f"lf_{WAVE_BAND_EDGE:g}_inf_deg"] / pid[k]["lf_error_deg"]) ** 2 for k in ks])
            out.append(f"- seas {d} deg, by band (LADRC / PID, geometric mean over {len(ks)} runs): LF error {lf}; "
                       f"travel below {WAVE_BAND_EDGE:g} rad/s {ratio('travel_below_deg_h'):.2f}, above "
                       f"{ratio('travel_above_deg_h'):.2f}; PID's LF error energy below {WAVE_BAND_EDGE:g} rad/s "
                       f"{100 * share:.0f} % (mean over the runs)")
        settings = sorted({r["setting"] for r in sea if r["autopilot"] == "Pid"})
        if len(settings) > 1:
            for d in sorted({r["direction"] for r in sea if r["autopilot"] == "Pid" and r["setting"] != 1.0}, reverse=True):
                total, beaten = {s: 0 for s in settings}, {s: 0 for s in settings}
                for k in [k for k in ladrc if k[1] == d]:
                    mine = [r for r in sea if r["autopilot"] == "Ladrc" and key(r) == k]
                    for s in settings:
                        theirs = [r for r in sea if r["autopilot"] == "Pid" and r["setting"] == s and key(r) == k]
                        if theirs:
                            total[s] += 1
                            beaten[s] += any(m["lf_error_deg"] <= theirs[0]["lf_error_deg"] and m["travel_deg_h"] <= theirs[0]["travel_deg_h"]
                                             for m in mine)
                per_setting = ", ".join(f"setting {s:g}: {beaten[s]} of {total[s]}" for s in settings)
                out.append(f"- trade-off {d} deg: a LADRC mode matches or beats the PID setting on both counts at "
                           f"{sum(beaten.values())} of {sum(total.values())} ({per_setting})")
        for a, default in (("Ladrc", 2), ("Pid", 1.0)):
            mine = [r for r in sea if r["autopilot"] == a]
            worst = max(mine, key=lambda r: r["rate_limited_pct"])
            worst_default = max((r for r in mine if r["setting"] == default), key=lambda r: r["rate_limited_pct"])
            out.append(f"- at the rudder rate limit, {a}: at most {worst_default['rate_limited_pct']:.2f} % of the time with its "
                       f"defaults, {worst['rate_limited_pct']:.2f} % over all its settings (setting {worst['setting']}, "
                       f"LC {worst['condition']}, {worst['direction']} deg, Hs {worst['hs']:g}; target 1 %)")
        for d in sorted({r["direction"] for r in sea}, reverse=True):
            sel = [r for r in sea if r["autopilot"] == "Ladrc" and r["direction"] == d and "estimated" in r]
            if sel:
                errors = [100 * (r["estimated"] / r["encounter"] - 1) for r in sel]
                out.append(f"- wave frequency {d} deg: encounter {min(r['encounter'] for r in sel):.3f}-{max(r['encounter'] for r in sel):.3f} "
                           f"rad/s, estimate {min(r['estimated'] for r in sel):.3f}-{max(r['estimated'] for r in sel):.3f}, "
                           f"error {min(errors):+.0f} to {max(errors):+.0f} %")
    slow = by(part="slow sea")
    for hs in sorted({r["hs"] for r in slow}):
        sel = [r for r in slow if r["hs"] == hs]
        ladrc = [r for r in sel if r["autopilot"] == "Ladrc"]
        pid = [r for r in sel if r["autopilot"] == "Pid"]
        out.append(f"- following seas met at {min(r['encounter'] for r in sel):.3f}-{max(r['encounter'] for r in sel):.3f} rad/s "
                   f"(U {sel[0]['ship_speed']:.1f} m/s, Hs {hs:g}): LADRC's estimate {min(r['estimated'] for r in ladrc):.3f}-"
                   f"{max(r['estimated'] for r in ladrc):.3f} rad/s; LF error {np.mean([r['lf_error_deg'] for r in ladrc]):.3f} / "
                   f"{np.mean([r['lf_error_deg'] for r in pid]):.3f} deg, travel {np.mean([r['travel_deg_h'] for r in ladrc]):.0f} / "
                   f"{np.mean([r['travel_deg_h'] for r in pid]):.0f} deg/h (LADRC / PID), at the rate limit at most "
                   f"{max(r['rate_limited_pct'] for r in ladrc):.2f} / {max(r['rate_limited_pct'] for r in pid):.2f} %")
    return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--parts", nargs="*", default=["turns", "radius", "speed", "seas", "slow"])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--workers", type=int, default=os.cpu_count())
    parser.add_argument("--csv", default=str(ROOT / "target" / "turns_and_seas.csv"))
    parser.add_argument("--components", type=int, default=None,
                        help="waveComponents of the sea in the seas and slow parts (default: the hull's, 200)")
    args = parser.parse_args()
    seeds = range(1, args.seeds + 1)
    rows = []
    if "turns" in args.parts:
        cases = [(a, c, m, ch, hs, s) for a in AUTOPILOTS for c in (2, 4, 9) for m in MODES for ch in (20 * DEG, 1.0)
                 for hs, ss in ((0.0, [1]), (7.0, seeds)) for s in ss]
        part = _run_all(turn_case, cases, args.workers)
        print(_table(part, ["autopilot", "condition", "mode", "change_deg", "hs", "seed", "overshoot_deg", "peak_rudder_deg"]), "\n")
        rows += part
        cases = [(a, c, r, hs, s) for a in AUTOPILOTS for c in (2, 4, 9) for r in (5, 10, 30, 60)
                 for hs, ss in ((0.0, [1]), (5.0, seeds)) for s in ss]
        part = _run_all(rate_case, cases, args.workers)
        print(_table(part, ["autopilot", "condition", "rate_dpm", "hs", "seed", "steady_s", "rate_error_pct", "overshoot_deg"]), "\n")
        rows += part
    if "radius" in args.parts or "speed" in args.parts:
        tuning = kvlcc2_tuning()
    if "radius" in args.parts:
        part = _run_all(radius_case, [(a, r, tuning) for a in AUTOPILOTS for r in (1, 2, 3, 4, 5)], args.workers)
        print(_table(part, ["autopilot", "radius_nm", "radius_error_pct", "steady_s", "speed_drop_pct", "peak_rudder_deg"]), "\n")
        rows += part
    if "speed" in args.parts:
        cases = [(a, f, c, hs, s, tuning) for a in AUTOPILOTS for f in (0.5, 0.75, 1.0) for c in (True, False)
                 for hs, ss in ((0.0, [1]), (5.0, seeds)) for s in ss]
        part = _run_all(speed_case, cases, args.workers)
        print(_table(part, ["autopilot", "propeller_pct", "speed_input", "hs", "seed", "speed", "lf_error_deg", "travel_deg_h",
                            "overshoot_deg", "oscillation_deg", "crossings"]), "\n")
        rows += part
    if "seas" in args.parts:
        n = args.components
        cases = [(a, d_set, c, d, hs, s, None, n) for c in (2, 9) for d in (180, 135, 90, 45, 0) for hs in (5.0, 7.0)
                 for s in seeds for a, d_set in (("Ladrc", 2), ("Pid", 1.0))]
        cases += [(a, st, c, d, hs, s, None, n) for c in (2, 9) for d in (180, 90, 0) for hs in (5.0, 7.0) for s in seeds
                  for a, st in (("Ladrc", 1), ("Ladrc", 3), ("Pid", 0.5), ("Pid", 1.5), ("Pid", 2.0))]
        part = _run_all(sea_case, cases, args.workers)
        print(_table(sorted(part, key=lambda r: (r["condition"], -r["direction"], r["hs"], r["seed"], r["autopilot"], r["setting"])),
                     ["autopilot", "setting", "condition", "direction", "hs", "seed", "lf_error_deg", "travel_deg_h",
                      "rate_limited_pct", "encounter", "estimated"]), "\n")
        rows += part
    if "slow" in args.parts:
        # Following seas met at about 0.1 rad/s: the ship as fast as the waves' group
        # (U = g (wp - 0.1) / wp^2 at the Pierson-Moskowitz peak wp = 0.4 sqrt(g / Hs)).
        def speed_for(hs):
            wp = 0.4 * math.sqrt(9.81 / hs)
            return 9.81 * (wp - 0.1) / wp**2
        cases = [(a, d_set, 9, 0, hs, s, speed_for(hs), args.components) for hs in (5.0, 7.0) for s in seeds
                 for a, d_set in (("Ladrc", 2), ("Pid", 1.0))]
        part = _run_all(sea_case, cases, args.workers)
        print(_table(sorted(part, key=lambda r: (r["hs"], r["seed"], r["autopilot"])),
                     ["autopilot", "ship_speed", "hs", "seed", "lf_error_deg", "travel_deg_h", "rate_limited_pct",
                      "encounter", "estimated"]), "\n")
        rows += part
    print("## Summary\n")
    print(summary(rows))
    pathlib.Path(args.csv).parent.mkdir(parents=True, exist_ok=True)
    columns = list(dict.fromkeys(k for r in rows for k in r))
    with open(args.csv, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()
