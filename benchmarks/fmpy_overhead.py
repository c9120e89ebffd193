"""Time per closed-loop co-simulation step in FMPy with our two FMUs, beside FMPy's own
call overhead measured in the same run: the same number of ctypes calls (6 per step)
into our FMUs that do no work (fmi2GetReal of one variable); then the helper
shipcosim.closed_loop per step (default outputs, and the Dask sweep's three) as a
multiple of that call floor (issue 9: target <= 1.5x). Figures only.

    .venv/bin/python benchmarks/fmpy_overhead.py [steps]

Needs target/fmu/NomotoShip.fmu and target/fmu/LadrcAutopilot.fmu (cargo run --release -p build-fmu).
"""

import pathlib
import platform
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))

from shipcosim import Fmu, closed_loop  # noqa: E402

FMU_DIR = ROOT / "target" / "fmu"
STEP = 0.1


def best_of(repeats, function):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main(steps, repeats=20):
    ship = Fmu(str(FMU_DIR / "NomotoShip.fmu"), instance_name="ship")
    autopilot = Fmu(str(FMU_DIR / "LadrcAutopilot.fmu"), instance_name="autopilot")
    ship.initialize(0.0, significantWaveHeight=7.0)
    autopilot.initialize(0.0, headingSetpoint=0.0, heading=ship.get("heading"), rudderAngle=ship.get("rudderAngle"))
    s, a = ship.slave, autopilot.slave
    vr = lambda fmu, name: fmu.variables[name].valueReference
    ship_out = [vr(ship, "heading"), vr(ship, "rudderAngle")]
    ap_in = [vr(autopilot, "headingSetpoint"), vr(autopilot, "heading"), vr(autopilot, "rudderAngle")]
    ap_cmd, ship_cmd = [vr(autopilot, "rudderCommand")], [vr(ship, "rudderCommand")]
    clock = {"t": 0.0}

    def loop():
        t = clock["t"]
        for _ in range(steps):
            heading, rudder = s.getReal(ship_out)                # 1
            a.setReal(ap_in, [0.5, heading, rudder])            # 2
            a.doStep(t, STEP)                                   # 3
            s.setReal(ship_cmd, a.getReal(ap_cmd))              # 4, 5
            s.doStep(t, STEP)                                   # 6
            t += STEP
        clock["t"] = t

    one = [vr(ship, "heading")]

    def overhead():
        for _ in range(steps):
            for _call in range(6):
                s.getReal(one)

    # Alternate the two, best of many: other processes on the machine only add time.
    cosim, calls = float("inf"), float("inf")
    for _ in range(repeats):
        cosim = min(cosim, best_of(1, loop) / steps)
        calls = min(calls, best_of(1, overhead) / steps)
    native_work = cosim - calls
    print(f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"FMPy {__import__('fmpy').__version__}")
    print(f"closed-loop step in FMPy (6 ctypes calls): {cosim * 1e6:8.2f} us")
    print(f"FMPy call overhead (6 x fmi2GetReal of one variable): {calls * 1e6:8.2f} us")
    print(f"our FMUs add: {native_work * 1e6:.2f} us = {100 * native_work / calls:.1f} % of FMPy's own cost")

    # The helper shipcosim.closed_loop, per step: the difference between a long and a
    # short run (so that loading, instantiating and initializing the two FMUs, which
    # both runs do, drops out), best of `repeats`, beside the call floor measured again
    # in between on the first instances, still open (other jobs on the machine change both).
    ship_fmu, autopilot_fmu = FMU_DIR / "NomotoShip.fmu", FMU_DIR / "LadrcAutopilot.fmu"
    floor = calls
    short, long_ = 100, max(steps, 1000)
    for label, outputs in (
        ("records the 15 default outputs (2 Booleans)", {}),
        ("records 3 outputs, as the Dask sweep", dict(ship_outputs=("heading", "rudderAngle"),
                                                     autopilot_outputs=("rudderCommand",))),
    ):
        def run(n):
            return lambda: closed_loop(ship_fmu, autopilot_fmu, stop_time=n * STEP, step=STEP, setpoint=0.5,
                                       ship_parameters={"significantWaveHeight": 7.0}, **outputs)
        best_short, best_long = float("inf"), float("inf")
        for _ in range(max(repeats // 4, 3)):
            best_short = min(best_short, best_of(1, run(short)))
            best_long = min(best_long, best_of(1, run(long_)))
            floor = min(floor, best_of(1, overhead) / steps)
        per_step = (best_long - best_short) / (long_ - short)
        setup = best_short - short * per_step
        print(f"shipcosim.closed_loop ({label}): {per_step * 1e6:.2f} us per step = "
              f"{per_step / floor:.2f}x the call floor ({floor * 1e6:.2f} us), real-time factor "
              f"{STEP / per_step:.0f}x; plus {setup * 1e3:.1f} ms per run to load and initialize the two FMUs")
    ship.close()
    autopilot.close()


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5000)
