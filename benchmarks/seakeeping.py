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

AUTOPILOTS = {
    "LADRC wave filter": ("LadrcAutopilot.fmu", {}),
    "LADRC economy": ("LadrcAutopilot.fmu", {"steeringMode": 1}),
    "LADRC paper (filter off)": ("LadrcAutopilot.fmu", {"waveFilter": False}),
    "PID + wave filter": ("PidAutopilot.fmu", {}),
}


def setpoint(t):
    return COURSE + (CHANGE if t >= SETTLE + HOLD else 0.0)


def run_one(case):
    name, condition, hs, spectrum, seed = case
    fmu_name, parameters = AUTOPILOTS[name]
    ship = dict(loadingCondition=condition, significantWaveHeight=hs, waveSeed=seed)
    if spectrum != "linear":
        ship["waveSpectrum"] = 2
    outputs = ("rudderCommand",)
    run = closed_loop(FMU / "NomotoShip.fmu", FMU / fmu_name, stop_time=SETTLE + HOLD + TURN, step=STEP,
                      setpoint=setpoint, ship_parameters=ship, autopilot_parameters=dict(parameters),
                      ship_outputs=("heading", "rudderAngle", "lowFrequencyHeading"), autopilot_outputs=outputs)
    return case, metrics(run, "LADRC" in name)


def metrics(run, servo_law):
    t = run["time"]
    lf = np.unwrap(run["lowFrequencyHeading"])
    rudder = run["rudderAngle"]
    hold = (t >= SETTLE) & (t < SETTLE + HOLD)
    error = lf[hold] - COURSE
    rates = np.abs(np.diff(rudder)) / STEP
    limit = min(SERVO_RATE_LIMIT, SHIP_RATE_LIMIT) if servo_law else SHIP_RATE_LIMIT
    after = t >= SETTLE + HOLD
    overshoot = max(0.0, np.max(lf[after] - (COURSE + CHANGE)))
    return dict(
        lf_error_rms=np.sqrt(np.mean(error**2)) / DEG,
        rudder_rms=np.sqrt(np.mean(rudder[hold] ** 2)) / DEG,
        travel=np.sum(np.abs(np.diff(rudder[hold]))) / DEG / (HOLD / 3600),
        rate_limited=np.mean(rates[hold[1:]] >= 0.95 * limit),
        overshoot=overshoot / DEG,
    )


def calm_turn(name, condition):
    """Time to 98 % and overshoot of a 20 deg turn in calm water."""
    fmu_name, parameters = AUTOPILOTS[name]
    run = closed_loop(FMU / "NomotoShip.fmu", FMU / fmu_name, stop_time=400.0, step=STEP, setpoint=CHANGE,
                      ship_parameters=dict(loadingCondition=condition, initialHeading=0.0),
                      autopilot_parameters=dict(parameters), ship_outputs=("lowFrequencyHeading",),
                      autopilot_outputs=("rudderCommand",))
    heading = np.unwrap(run["lowFrequencyHeading"])
    reached = np.nonzero(heading >= 0.98 * CHANGE)[0]
    return (run["time"][reached[0]] if len(reached) else math.inf), max(0.0, heading.max() - CHANGE) / DEG


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--seas", type=float, nargs="*", default=[3.0, 5.0, 7.0])
    parser.add_argument("--conditions", type=int, nargs="*", default=[2, 4, 9])
    parser.add_argument("--spectra", nargs="*", default=["linear", "jonswap"])
    parser.add_argument("--autopilots", nargs="*", default=list(AUTOPILOTS))
    parser.add_argument("--csv", default=str(ROOT / "target" / "seakeeping.csv"))
    args = parser.parse_args()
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
