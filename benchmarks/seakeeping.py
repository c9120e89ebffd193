"""Course keeping in a seaway: LadrcAutopilot (wave filter, adaptive frequency, normal
mode) beside the paper's controller (waveFilter off) and PidAutopilot, on NomotoShip,
per seed. Prints the table of issue 9 (Markdown) and writes it as CSV.

    .venv/bin/python benchmarks/seakeeping.py                     # the full table
    .venv/bin/python benchmarks/seakeeping.py --seeds 3 --seas 7  # a quick look

Scenario (per run): 0.1 s Gauss-Seidel loop; `SETTLE` s to settle (the frequency
estimate starts at its default), `HOLD` s of course keeping (the statistics), then a
20 deg course change, `TURN` s more. The LF heading error is NomotoShip's
`lowFrequencyHeading` against the setpoint; rudder travel is the sum of |d delta| of
the actual rudder per hour; "at rate limit" is the fraction of the hold the actual
rudder moves at >= 95 % of the lowest rate limit of the steering chain (LadrcAutopilot's
servoRateLimit k1, else the steering gear's rudderRateLimit).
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

DEG = math.pi / 180
STEP = 0.1
SETTLE, HOLD, TURN = 600.0, 1800.0, 600.0
COURSE, CHANGE = 0.5, 20 * DEG
FMU = ROOT / "target" / "fmu"
SHIP_RATE_LIMIT = 4 * DEG  # NomotoShip's default rudderRateLimit
SERVO_RATE_LIMIT = 0.05  # LadrcAutopilot's default servoRateLimit k1

# NomotoShip's waveSpectrum items.
SPECTRA = {"linear": 1, "jonswap": 2}

AUTOPILOTS = {
    "LADRC wave filter": ("LadrcAutopilot.fmu", {}),
    "LADRC economy": ("LadrcAutopilot.fmu", {"steeringMode": 1}),
    "LADRC paper (filter off)": ("LadrcAutopilot.fmu", {"waveFilter": False}),
    "PID + wave filter": ("PidAutopilot.fmu", {}),
}


def course_keeping(ship_fmu, autopilot_fmu, condition, hs, seed, spectrum="linear", autopilot_parameters=None,
                   settle=SETTLE, hold=HOLD, turn=TURN, autopilot_outputs=("rudderCommand",)):
    """One run of the scenario: the closed-loop record and its figures (`metrics`)."""
    ship = dict(loadingCondition=condition, significantWaveHeight=hs, waveSeed=seed)
    ship["waveSpectrum"] = SPECTRA[spectrum]
    run = closed_loop(ship_fmu, autopilot_fmu, stop_time=settle + hold + turn, step=STEP,
                      setpoint=lambda t: COURSE + (CHANGE if t >= settle + hold else 0.0), ship_parameters=ship,
                      autopilot_parameters=dict(autopilot_parameters or {}),
                      ship_outputs=("heading", "rudderAngle", "lowFrequencyHeading"), autopilot_outputs=autopilot_outputs)
    servo_law = "LadrcAutopilot" in str(autopilot_fmu)
    return run, metrics(run, servo_law, settle, hold)


def run_one(case):
    name, condition, hs, spectrum, seed = case
    fmu_name, parameters = AUTOPILOTS[name]
    _, figures = course_keeping(FMU / "NomotoShip.fmu", FMU / fmu_name, condition, hs, seed, spectrum, parameters)
    return case, figures


def metrics(run, servo_law, settle=SETTLE, hold_time=HOLD):
    t = run["time"]
    lf = np.unwrap(run["lowFrequencyHeading"])
    rudder = run["rudderAngle"]
    hold = (t >= settle) & (t < settle + hold_time)
    error = lf[hold] - COURSE
    rates = np.abs(np.diff(rudder)) / STEP
    limit = min(SERVO_RATE_LIMIT, SHIP_RATE_LIMIT) if servo_law else SHIP_RATE_LIMIT
    after = t >= settle + hold_time
    overshoot = max(0.0, np.max(lf[after] - (COURSE + CHANGE)))
    return dict(
        lf_error_rms=np.sqrt(np.mean(error**2)) / DEG,
        rudder_rms=np.sqrt(np.mean(rudder[hold] ** 2)) / DEG,
        travel=np.sum(np.abs(np.diff(rudder[hold]))) / DEG / (hold_time / 3600),
        rate_limited=np.mean(rates[hold[1:]] >= 0.95 * limit),
        overshoot=overshoot / DEG,
    )


def calm_turn(name, condition, fmu_dir=FMU):
    """Time to 98 % and overshoot of a 20 deg turn in calm water."""
    fmu_name, parameters = AUTOPILOTS[name]
    run = closed_loop(fmu_dir / "NomotoShip.fmu", fmu_dir / fmu_name, stop_time=400.0, step=STEP, setpoint=CHANGE,
                      ship_parameters=dict(loadingCondition=condition, initialHeading=0.0),
                      autopilot_parameters=dict(parameters), ship_outputs=("lowFrequencyHeading",),
                      autopilot_outputs=("rudderCommand",))
    heading = np.unwrap(run["lowFrequencyHeading"])
    reached = np.nonzero(heading >= 0.98 * CHANGE)[0]
    return (run["time"][reached[0]] if len(reached) else math.inf), max(0.0, heading.max() - CHANGE) / DEG


def figure(path, seed=1, condition=9):
    """Heading error and rudder at Hs 7 m, full load: filter off, filter on, PID."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cases = [("LADRC paper (filter off)", "tab:red"), ("LADRC wave filter", "tab:blue"), ("PID + wave filter", "tab:green")]
    fig, axes = plt.subplots(2, 1, figsize=(12, 7), sharex=True)
    for name, colour in cases:
        fmu_name, parameters = AUTOPILOTS[name]
        run, m = course_keeping(FMU / "NomotoShip.fmu", FMU / fmu_name, condition, 7.0, seed, "linear", parameters)
        t = run["time"]
        error = np.unwrap(run["lowFrequencyHeading"]) - (COURSE + np.where(t >= SETTLE + HOLD, CHANGE, 0.0))
        label = f"{name}: LF error {m['lf_error_rms']:.2f} deg RMS, travel {m['travel']:.0f} deg/h"
        axes[0].plot(t, error / DEG, color=colour, lw=0.7, label=label)
        axes[1].plot(t, run["rudderAngle"] / DEG, color=colour, lw=0.5, label=name)
    axes[0].set_ylim(-6, 6)
    axes[0].set_ylabel("LF heading error [deg]")
    axes[1].set_ylabel("rudder angle [deg]")
    axes[1].set_xlabel(f"time [s] (course keeping {SETTLE:.0f}-{SETTLE + HOLD:.0f} s, then a 20 deg course change)")
    for a in axes:
        a.grid(True, lw=0.3)
    axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle(f"NomotoShip, loading condition {condition}, Hs 7 m (linear wave model, seed {seed}), 0.1 s loop")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def summary(rows):
    """Markdown: the range over seeds of each figure per autopilot, spectrum, loading
    condition and sea, and per seed at Hs 7 m whether LadrcAutopilot (normal mode) is no
    worse than PidAutopilot on both the LF error and the travel."""
    import collections
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["autopilot"], r["spectrum"], int(r["condition"]), float(r["hs"]))].append(r)
    lines = ["| spectrum | Hs m | LC | autopilot | seeds | LF error RMS deg | rudder RMS deg | travel deg/h | "
             "at rate limit % (max) | turn overshoot deg |", "|---|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(groups, key=lambda k: (k[1], k[3], k[2], k[0])):
        group = groups[key]
        values = lambda name: [float(r[name]) for r in group]  # noqa: E731
        span = lambda name, digits: f"{min(values(name)):.{digits}f}-{max(values(name)):.{digits}f}"  # noqa: E731
        a, sp, c, hs = key
        lines.append(f"| {sp} | {hs:g} | {c} | {a} | {len(group)} | {span('lf_error_rms', 2)} | {span('rudder_rms', 2)} | "
                     f"{span('travel', 0)} | {100 * max(values('rate_limited')):.1f} | {span('overshoot', 2)} |")
    lines += ["", "| spectrum | LC | Hs 7 m seeds with LADRC <= PID on LF error and travel at once | pairs (LF deg, travel deg/h): LADRC / PID |",
              "|---|---|---|---|"]
    for sp in sorted({k[1] for k in groups}):
        for c in sorted({k[2] for k in groups}):
            ladrc = sorted(groups.get(("LADRC wave filter", sp, c, 7.0), []), key=lambda r: int(r["seed"]))
            pid = sorted(groups.get(("PID + wave filter", sp, c, 7.0), []), key=lambda r: int(r["seed"]))
            if not (ladrc and pid):
                continue
            pairs = list(zip(ladrc, pid))
            both = sum(float(a["lf_error_rms"]) <= float(b["lf_error_rms"]) and float(a["travel"]) <= float(b["travel"])
                       for a, b in pairs)
            text = "; ".join(f"{float(a['lf_error_rms']):.2f}, {float(a['travel']):.0f} / "
                             f"{float(b['lf_error_rms']):.2f}, {float(b['travel']):.0f}" for a, b in pairs)
            lines.append(f"| {sp} | {c} | {both} of {len(pairs)} | {text} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--seas", type=float, nargs="*", default=[3.0, 5.0, 7.0])
    parser.add_argument("--conditions", type=int, nargs="*", default=[2, 4, 9])
    parser.add_argument("--spectra", nargs="*", default=["linear", "jonswap"])
    parser.add_argument("--autopilots", nargs="*", default=list(AUTOPILOTS))
    parser.add_argument("--csv", default=str(ROOT / "target" / "seakeeping.csv"))
    parser.add_argument("--figure", help="write the Hs 7 m figure (filter off / on / PID) to this path and stop")
    parser.add_argument("--summary", help="print the summary tables of a CSV this script wrote, and stop")
    args = parser.parse_args()
    if args.summary:
        with open(args.summary, newline="") as f:
            print(summary(list(csv.DictReader(f))), end="")
        return
    if args.figure:
        figure(args.figure)
        return
    autopilots = [a for a in args.autopilots if (FMU / AUTOPILOTS[a][0]).exists()]
    cases = [(a, c, hs, sp, seed) for a in autopilots for c in args.conditions for hs in args.seas
             for sp in args.spectra for seed in range(1, args.seeds + 1)]
    with ProcessPoolExecutor(max_workers=os.cpu_count()) as pool:
        results = list(pool.map(run_one, cases))
    print("| autopilot | LC | Hs m | spectrum | seed | LF error RMS deg | rudder RMS deg | travel deg/h | at rate limit % | turn overshoot deg |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for (a, c, hs, sp, seed), m in results:
        rows.append(dict(autopilot=a, condition=c, hs=hs, spectrum=sp, seed=seed, **m))
        print(f"| {a} | {c} | {hs:g} | {sp} | {seed} | {m['lf_error_rms']:.3f} | {m['rudder_rms']:.2f} | "
              f"{m['travel']:.0f} | {100 * m['rate_limited']:.1f} | {m['overshoot']:.2f} |")
    print()
    print("| autopilot | LC | calm 20 deg turn: time to 98 % s | overshoot deg |")
    print("|---|---|---|---|")
    for a in autopilots:
        for c in args.conditions:
            time98, overshoot = calm_turn(a, c)
            print(f"| {a} | {c} | {time98:.1f} | {overshoot:.2f} |")
    pathlib.Path(args.csv).parent.mkdir(parents=True, exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()
