//! Native speed through the C ABI, figures only (no assertions): the cost of one
//! fmi2DoStep of each packaged FMU (loaded from target/fmu/*.fmu with libloading), of
//! one fmi2GetReal for comparison, and the real-time factor of the closed loop at a
//! 0.1 s communication step.
//!
//! cargo run --release -p build-fmu && cargo run --release -p fmu-conformance --example native_benchmarks [seconds per figure]

use fmi2_export::ffi::fmi2Status;
use fmu_conformance::closed_loop::ClosedLoop;
use fmu_conformance::fmu_file::{LoadedFmu, Packaged};
use fmu_conformance::Slave;
use std::time::{Duration, Instant};

const STEP: f64 = 0.1;

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| c.lines().find(|l| l.starts_with("model name")).map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string()))
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    format!("{cpu}, {cores} cores, {} {}", std::env::consts::OS, std::env::consts::ARCH)
}

/// Runs `f` in batches until `budget` is spent; the best batch's ns per call.
fn ns_per_call(budget: Duration, batch: usize, mut f: impl FnMut()) -> (f64, usize) {
    let started = Instant::now();
    let (mut best, mut calls) = (f64::INFINITY, 0);
    while started.elapsed() < budget {
        let t = Instant::now();
        for _ in 0..batch {
            f();
        }
        best = best.min(t.elapsed().as_nanos() as f64 / batch as f64);
        calls += batch;
    }
    (best, calls)
}

fn parameters(model: &str) -> Vec<(&'static str, f64)> {
    if model == "NomotoShip" || model == "Kvlcc2Ship" { vec![("significantWaveHeight", 7.0)] } else { vec![] }
}

fn main() {
    let seconds: f64 = std::env::args().nth(1).map_or(3.0, |s| s.parse().expect("seconds"));
    let budget = Duration::from_secs_f64(seconds);
    println!("machine: {}", machine());
    let mut loaded = Vec::new();
    for model in ["NomotoShip", "Kvlcc2Ship", "LadrcAutopilot"] {
        match LoadedFmu::packaged(model) {
            Some(Ok(fmu)) => loaded.push((model, fmu)),
            Some(Err(e)) => println!("{model}: cannot load: {e}"),
            None => println!("{model}: target/fmu/{model}.fmu not built; skipped"),
        }
    }
    for (model, fmu) in &loaded {
        let mut s = Slave::new(&fmu.api, &fmu.description, model);
        s.initialize(None, &parameters(model));
        let (ns, calls) = ns_per_call(budget, 10_000, || assert_eq!(s.step(STEP), fmi2Status::fmi2OK));
        let (vr, _) = s.vr(if model.ends_with("Ship") { "heading" } else { "rudderCommand" });
        let mut x = 0.0;
        let (get_ns, _) = ns_per_call(budget / 3, 100_000, || unsafe {
            (s.api.fmi2GetReal)(s.c, &vr, 1, &mut x);
        });
        println!(
            "{model:15} fmi2DoStep(h = {STEP} s): {ns:8.0} ns  ({calls} steps; fmi2GetReal of one variable: {get_ns:.0} ns)"
        );
    }
    let find = |name: &str| loaded.iter().find(|(model, _)| *model == name).map(|(_, fmu)| fmu);
    if let (Some(ship), Some(autopilot)) = (find("NomotoShip"), find("LadrcAutopilot")) {
        let mut cl = ClosedLoop::new(
            Slave::new(&ship.api, &ship.description, "ship"),
            Slave::new(&autopilot.api, &autopilot.description, "autopilot"),
            &parameters("NomotoShip"),
            &[],
            0.0,
        );
        let mut k = 0usize;
        let (ns, calls) = ns_per_call(budget, 10_000, || {
            let setpoint = if (k / 36_000) % 2 == 0 { 0.0 } else { 0.5 };
            cl.step(STEP, setpoint).expect("closed-loop step");
            k += 1;
        });
        println!(
            "closed loop (ship + autopilot, 6 FMI calls per step): {ns:.0} ns per {STEP} s step, real-time factor {:.0}x ({calls} steps, {:.1} simulated hours)",
            STEP * 1e9 / ns,
            cl.time() / 3600.0
        );
    }
}
