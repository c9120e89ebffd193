"""Time per closed-loop co-simulation step in FMPy with our two FMUs, beside FMPy's own
call overhead measured in the same run: the same number of ctypes calls (6 per step)
into our FMUs that do no work (fmi2GetReal of one variable). Figures only.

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
    ship.close()
    autopilot.close()

    # The convenience helper (names, 15 outputs recorded per step), for comparison.
    n = max(steps // 10, 100)
    start = time.perf_counter()
    closed_loop(FMU_DIR / "NomotoShip.fmu", FMU_DIR / "LadrcAutopilot.fmu", stop_time=n * STEP, step=STEP,
                setpoint=0.5, ship_parameters={"significantWaveHeight": 7.0})
    per_step = (time.perf_counter() - start) / n
    print(f"shipcosim.closed_loop (records 15 outputs by name per step): {per_step * 1e6:.1f} us per step, "
          f"real-time factor {STEP / per_step:.0f}x")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5000)
