"""PidAutopilot steering NomotoShip in the paper's seaway: a 0.1 s Gauss-Seidel loop
(shipcosim.closed_loop), `--settle` s to settle on course, `--keep` s of course keeping
(the window of the sea figures), then a 20 deg course change watched for `--turn` s.
Prints per run: LF heading error RMS (NomotoShip's lowFrequencyHeading against the
setpoint), rudder RMS, rudder travel per hour, the fraction of time the rudder moves at
the steering gear's rate limit (both in the keeping window), and the 20 deg turn's time to
98 % and overshoot (on the LF heading); the calm-water turn per loading condition; and the
stability limit of the design natural frequency, with the low-pass at its default and
raised in proportion.

    .venv/bin/python benchmarks/pid_autopilot.py                  # seeds 1-5, Hs 3/5/7, conditions 2/4/9
    .venv/bin/python benchmarks/pid_autopilot.py --seeds 3 --conditions 9 --frequency true

`--frequency default` leaves waveFrequency at the FMU's default (0.5 rad/s); `true` sets
it to the ship's wavePeakFrequency for the sea (the notch where the waves are).
Needs target/fmu/*.fmu (cargo run --release -p build-fmu).
"""

import argparse
import math
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))
FMU_DIR = ROOT / "target" / "fmu"

from shipcosim import Fmu, closed_loop  # noqa: E402

SHIP_OUTPUTS = ("heading", "rudderAngle", "lowFrequencyHeading")
AUTOPILOT_OUTPUTS = ("rudderCommand", "rudderLimitReached")
STEP = 0.1


def peak_frequency(hs):
    with Fmu(str(FMU_DIR / "NomotoShip.fmu"), instance_name="probe") as ship:
        ship.initialize(0.0, significantWaveHeight=float(hs))
        return ship.get("wavePeakFrequency"), ship.get("rudderRateLimit")


def run(condition, hs, seed, settle=300.0, keep=1800.0, turn=600.0, autopilot_parameters=None,
        autopilot="PidAutopilot", turn_deg=20.0):
    """One run; returns the figures (degrees, seconds) of the keeping window and the turn."""
    change_at = settle + keep
    setpoint = lambda t: 0.0 if t < change_at else math.radians(turn_deg)  # noqa: E731
    r = closed_loop(FMU_DIR / "NomotoShip.fmu", FMU_DIR / f"{autopilot}.fmu",
                    stop_time=change_at + turn, step=STEP, setpoint=setpoint,
                    ship_parameters={"loadingCondition": condition, "significantWaveHeight": float(hs),
                                     "waveSeed": seed},
                    autopilot_parameters=autopilot_parameters or {},
                    ship_outputs=SHIP_OUTPUTS, autopilot_outputs=AUTOPILOT_OUTPUTS)
    errors = [l for l in r["log"] if l.status != "OK"]
    if errors:
        raise RuntimeError(errors)
    t = r["time"]
    keeping = (t >= settle) & (t < change_at)
    lf = np.unwrap(r["lowFrequencyHeading"])
    lf_error = np.angle(np.exp(1j * (r["lowFrequencyHeading"] - r["headingSetpoint"])))
    rudder = r["rudderAngle"]
    rate = np.diff(rudder) / STEP
    in_window = keeping[1:] & keeping[:-1]
    _, rate_limit = peak_frequency(0.0)
    hours = keep / 3600.0
    # The turn, on the LF heading: from its value at the change to the new setpoint.
    after = t >= change_at
    start = lf[after][0]
    goal = math.radians(turn_deg) + round(start / (2 * math.pi)) * 2 * math.pi
    progress = (lf[after] - start) / (goal - start)
    reached = np.nonzero(progress >= 0.98)[0]
    return {
        "lf_error_rms": math.degrees(float(np.sqrt(np.mean(lf_error[keeping] ** 2)))),
        "rudder_rms": math.degrees(float(np.sqrt(np.mean(rudder[keeping] ** 2)))),
        "travel_per_hour": math.degrees(float(np.sum(np.abs(np.diff(rudder)[in_window])))) / hours,
        "command_travel_per_hour": math.degrees(float(np.sum(np.abs(np.diff(r["rudderCommand"])[in_window])))) / hours,
        "at_rate_limit": float(np.mean(np.abs(rate[in_window]) >= 0.98 * rate_limit)),
        "turn_98": float(t[after][reached[0]] - change_at) if len(reached) else float("nan"),
        "turn_overshoot": math.degrees(max(0.0, float(np.max(lf[after] - goal)))),
        "limit_reached": float(np.mean(r["rudderLimitReached"][keeping])),
    }


def late_excursions(condition, parameters, change_deg=5.0, windows=((2000.0, 2500.0), (2500.0, 3000.0))):
    """A calm-water course change of `change_deg` at 10 s: the largest |LF heading error|
    and |rudder angle| [deg] in each of `windows`. A settled loop has all at zero; a
    decaying swing is smaller in the later window; a loop past its stability limit
    holds a limit cycle, bounded by the rudder limit."""
    r = closed_loop(FMU_DIR / "NomotoShip.fmu", FMU_DIR / "PidAutopilot.fmu", stop_time=windows[-1][1], step=STEP,
                    setpoint=lambda t: math.radians(change_deg) if t >= 10.0 else 0.0,
                    ship_parameters={"loadingCondition": condition, "significantWaveHeight": 0.0},
                    autopilot_parameters=parameters, ship_outputs=SHIP_OUTPUTS, autopilot_outputs=AUTOPILOT_OUTPUTS)
    error = np.angle(np.exp(1j * (r["lowFrequencyHeading"] - math.radians(change_deg))))
    largest = lambda x, w: math.degrees(float(np.max(np.abs(x[(r["time"] >= w[0]) & (r["time"] < w[1])]))))  # noqa: E731
    return [(largest(error, w), largest(r["rudderAngle"], w)) for w in windows]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--seas", type=float, nargs="+", default=[3.0, 5.0, 7.0])
    parser.add_argument("--conditions", type=int, nargs="+", default=[2, 4, 9])
    parser.add_argument("--frequency", choices=["default", "true"], default="default")
    parser.add_argument("--set", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="another PidAutopilot parameter, e.g. --set notchDamping 0.2")
    args = parser.parse_args()
    extra = {name: (value.lower() == "true" if value.lower() in ("true", "false") else float(value))
             for name, value in args.set}

    print("calm water, 20 deg turn (after 300 s on course)")
    print("| condition | time to 98 % [s] | overshoot [deg] |")
    print("|---|---|---|")
    for condition in args.conditions:
        f = run(condition, 0.0, 1, settle=300.0, keep=1.0, turn=900.0, autopilot_parameters=extra)
        print(f"| {condition} | {f['turn_98']:.1f} | {f['turn_overshoot']:.3f} |")
    print()
    # The table sets designNaturalFrequency and lowPassFrequency itself (over any --set
    # of them): multiples of the defaults, the low-pass at its default and raised in
    # proportion. In calm water, so it shows the loop, not what a higher corner lets
    # through from the waves.
    print("stability limit: calm 5 deg course change, largest |LF error| and |rudder| in 2000-2500 s / 2500-3000 s")
    print("| condition | designNaturalFrequency | lowPassFrequency | LF error [deg] | rudder [deg] |")
    print("|---|---|---|---|---|")
    for condition in args.conditions:
        for multiple in (1.0, 1.2, 1.3, 1.5, 2.0):
            for low_pass in (0.12, 0.12 * multiple) if multiple != 1.0 else (0.12,):
                parameters = dict(extra, designNaturalFrequency=0.025 * multiple, lowPassFrequency=low_pass)
                (error, rudder), (later_error, later_rudder) = late_excursions(condition, parameters)
                print(f"| {condition} | {0.025 * multiple:.4f} | {low_pass:.3f} | {error:.3f} / {later_error:.3f} | "
                      f"{rudder:.2f} / {later_rudder:.2f} |", flush=True)
    print()
    print(f"seaway, notch at the {'default 0.5 rad/s' if args.frequency == 'default' else 'true peak frequency'}")
    print("| condition | Hs [m] | seed | LF error RMS [deg] | rudder RMS [deg] | travel [deg/h] | at rate limit | 20 deg turn: 98 % [s] | overshoot [deg] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for condition in args.conditions:
        for hs in args.seas:
            parameters = dict(extra)
            if args.frequency == "true":
                parameters["waveFrequency"] = peak_frequency(hs)[0]
            for seed in range(1, args.seeds + 1):
                f = run(condition, hs, seed, autopilot_parameters=parameters)
                print(f"| {condition} | {hs:g} | {seed} | {f['lf_error_rms']:.3f} | {f['rudder_rms']:.2f} | "
                      f"{f['travel_per_hour']:.0f} | {100 * f['at_rate_limit']:.2f} % | {f['turn_98']:.1f} | "
                      f"{f['turn_overshoot']:.2f} |", flush=True)


if __name__ == "__main__":
    main()
