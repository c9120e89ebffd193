"""A Dask sweep of the closed loop (python/shipcosim/closed_loop.closed_loop): autopilots
(LadrcAutopilot with its defaults, PidAutopilot) x wave spectra (the linear model,
JONSWAP) x loading conditions x sea states x seeds, each a run of --duration seconds
with a heading setpoint step at t = 0, on a local cluster (one single-threaded worker per core) or on
the cluster whose scheduler address is given. Prints a progress bar, a summary table
(low-frequency heading error RMS after the step, rudder travel per hour; mean over
seeds) and the wall time.

    .venv/bin/python -m pip install -r benchmarks/requirements.txt
    .venv/bin/python benchmarks/sweep_dask.py                          # 2 autopilots x 2 spectra x 9 x 5 x 10 runs of 600 s
    .venv/bin/python benchmarks/sweep_dask.py --tiny                   # 2 x 2 x 2 runs of 60 s
    .venv/bin/python benchmarks/sweep_dask.py --scheduler tcp://host:8786

The FMUs and the shipcosim package are shipped to the workers (scattered bytes and
client.upload_file), so remote workers need only fmpy and numpy installed.
"""

import argparse
import hashlib
import os
import pathlib
import sys
import tempfile
import time
import zipfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "target" / "fmu"


def _local_copy(data):
    """The FMU bytes as a file on this worker (written once per content)."""
    digest = hashlib.sha256(data).hexdigest()[:16]
    path = pathlib.Path(tempfile.gettempdir()) / f"sweep-{digest}.fmu"
    if not path.exists():
        partial = path.with_suffix(f".{os.getpid()}.part")
        partial.write_bytes(data)
        partial.replace(path)
    return path


AUTOPILOTS = ("LadrcAutopilot", "PidAutopilot")
SPECTRA = {"linear": 1, "jonswap": 2}  # NomotoShip's waveSpectrum items


def one_run(ship_bytes, autopilot_bytes, autopilot, spectrum, condition, hs, seed, duration, step, setpoint_deg):
    from shipcosim import closed_loop

    setpoint = np.radians(setpoint_deg)
    started = time.perf_counter()
    r = closed_loop(
        _local_copy(ship_bytes), _local_copy(autopilot_bytes), stop_time=duration, step=step, setpoint=setpoint,
        ship_parameters={"loadingCondition": condition, "significantWaveHeight": hs, "waveSeed": seed,
                         "waveSpectrum": SPECTRA[spectrum]},
        ship_outputs=("lowFrequencyHeading", "rudderAngle"), autopilot_outputs=("rudderCommand",),
    )
    error = np.angle(np.exp(1j * (r["lowFrequencyHeading"] - setpoint)))
    settled = r["time"] >= min(300.0, duration / 2)   # after the setpoint step
    return {
        "autopilot": autopilot, "spectrum": spectrum, "condition": condition, "hs": hs, "seed": seed,
        "error_rms_deg": float(np.degrees(np.sqrt(np.mean(error[settled] ** 2)))),
        "rudder_travel_deg_per_h": float(np.degrees(np.abs(np.diff(r["rudderAngle"])).sum()) * 3600.0 / duration),
        "finite": bool(np.isfinite(r["lowFrequencyHeading"]).all() and np.isfinite(r["rudderAngle"]).all()),
        "seconds": time.perf_counter() - started,
    }


def package_zip():
    path = pathlib.Path(tempfile.mkdtemp(prefix="sweep-")) / "shipcosim.zip"
    with zipfile.ZipFile(path, "w") as z:
        for file in (ROOT / "python" / "shipcosim").glob("*.py"):
            z.write(file, f"shipcosim/{file.name}")
    return path


def summary(results):
    lines = [f"{'autopilot':>14} {'spectrum':>8} {'cond':>4} {'Hs [m]':>6} {'runs':>4} "
             f"{'LF heading error RMS [deg]':>27} {'rudder travel [deg/h]':>22}"]
    key = lambda r: (r["autopilot"], r["spectrum"], r["condition"], r["hs"])  # noqa: E731
    for k in sorted({key(r) for r in results}):
        group = [r for r in results if key(r) == k]
        e = np.array([r["error_rms_deg"] for r in group])
        t = np.array([r["rudder_travel_deg_per_h"] for r in group])
        autopilot, spectrum, condition, hs = k
        lines.append(f"{autopilot:>14} {spectrum:>8} {condition:>4} {hs:>6g} {len(group):>4} "
                     f"{e.mean():>19.3f} ± {e.std():<6.3f} {t.mean():>14.0f} ± {t.std():<6.0f}")
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scheduler", help="address of a Dask scheduler (default: a local cluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count(), help="local cluster size")
    p.add_argument("--conditions", type=int, nargs="+", default=list(range(1, 10)))
    p.add_argument("--sea-states", type=float, nargs="+", default=[1.0, 3.0, 5.0, 7.0, 9.0], help="Hs [m]")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--duration", type=float, default=600.0)
    p.add_argument("--step", type=float, default=0.1)
    p.add_argument("--setpoint", type=float, default=10.0, help="heading setpoint step at t = 0 [deg]")
    p.add_argument("--autopilots", nargs="+", default=list(AUTOPILOTS), choices=AUTOPILOTS)
    p.add_argument("--spectra", nargs="+", default=list(SPECTRA), choices=list(SPECTRA))
    p.add_argument("--tiny", action="store_true", help="2 conditions x 2 sea states x 2 seeds x 60 s")
    a = p.parse_args()
    if a.tiny:
        a.conditions, a.sea_states, a.seeds, a.duration = [1, 9], [3.0, 7.0], 2, 60.0

    from dask.distributed import Client, LocalCluster, as_completed
    from tqdm import tqdm

    if a.scheduler:
        client = Client(a.scheduler)
    else:
        client = Client(LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None))
    client.upload_file(str(package_zip()))
    fmus = {m: client.scatter((FMU_DIR / f"{m}.fmu").read_bytes(), broadcast=True)
            for m in ("NomotoShip", *a.autopilots)}
    runs = [(ap, sp, c, hs, seed) for ap in a.autopilots for sp in a.spectra for c in a.conditions
            for hs in a.sea_states for seed in range(1, a.seeds + 1)]
    workers = len(client.scheduler_info()["workers"])
    print(f"{len(runs)} runs of {a.duration:g} s at {a.step:g} s on {workers} workers")
    started = time.perf_counter()
    futures = [client.submit(one_run, fmus["NomotoShip"], fmus[ap], ap, sp, c, hs, seed, a.duration, a.step,
                             a.setpoint, pure=False)
               for ap, sp, c, hs, seed in runs]
    results = [f.result() for f in tqdm(as_completed(futures), total=len(futures), unit="run")]
    wall = time.perf_counter() - started
    client.close()
    print(summary(results))
    bad = [r for r in results if not r["finite"]]
    per_run = np.mean([r["seconds"] for r in results])
    print(f"wall time {wall:.1f} s for {len(results)} runs: {len(results) / wall:.2f} runs/s "
          f"({per_run:.2f} s per run in a worker, {a.duration / per_run:.0f}x real time per worker); "
          f"{len(bad)} runs with a non-finite value")


if __name__ == "__main__":
    main()
