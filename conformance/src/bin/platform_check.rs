//! The same FMUs on two platforms and through both C APIs: this program runs natively
//! (linux64 / x86_64-linux binaries) and, cross-compiled for x86_64-pc-windows-gnu,
//! under Wine (win64 / x86_64-windows binaries), each time against the binaries of its
//! own platform unpacked from the packaged FMI 2.0 archives `<fmu-folder>/*.fmu` and
//! FMI 3.0 archives `<fmu-folder>/fmi3/*.fmu`. tests/run.sh drives it (see
//! `tests/win64.sh`):
//!
//! - `platform_check record <fmu-folder> <out>`: the state-machine and bad-argument
//!   checks of every `.fmu` in the folder, through FMI 2.0 and FMI 3.0, then the closed
//!   loop of the paper's Fig. 8 (full load, calm and Hs = 7 m, 600 s) through each API,
//!   writing each trajectory and both FMUs' serialized states at t = 300 s into `<out>`
//!   (FMI 3.0's with the prefix `fmi3-`); the FMI 3.0 loop must give the FMI 2.0
//!   trajectory bit for bit (the same binary);
//! - `platform_check resume <fmu-folder> <states> <out>`: restores the states another
//!   platform serialized at t = 300 s, each through the API that saved it, and runs the
//!   loops on to 600 s;
//! - `platform_check compare <a> <b> <b-resumed-from-a> <a-resumed-from-b>`: the
//!   largest difference between the trajectories of each API, which must stay below
//!   1e-9 rad.

use fmu_conformance::closed_loop::ClosedLoop;
use fmu_conformance::fmu_file::{LoadedFmu, LoadedFmu3};
use fmu_conformance::host::Host;
use fmu_conformance::platform_checks;
use fmu_conformance::{Slave, Slave3};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const STEP: f64 = 0.1;
const STEPS: usize = 6000;
const STATE_AT_STEP: usize = 3000;
const SETPOINT: f64 = 1.0;
const TOLERANCE: f64 = 1e-9;
/// tools/fig8.py: the paper's gains of section 6.3.
const AUTOPILOT_PARAMETERS: [(&str, f64); 5] = [
    ("observerBandwidth", 0.3),
    ("controlBandwidth", 0.04),
    ("controlGain", 0.00065),
    ("servoRateLimit", 0.05),
    ("servoGain", 20.0),
];
/// Full load (12.8 m draft, loading condition 9), calm and the default sea at Hs = 7 m.
const SCENARIOS: [(&str, [(&str, f64); 3]); 2] = [
    ("calm", [("loadingCondition", 9.0), ("significantWaveHeight", 0.0), ("waveSeed", 1.0)]),
    ("hs7", [("loadingCondition", 9.0), ("significantWaveHeight", 7.0), ("waveSeed", 1.0)]),
];
const SHIP: &str = "NomotoShip";
const AUTOPILOT: &str = "LadrcAutopilot";

/// One run of the loop: after each communication step, the time and the angles.
#[derive(Serialize, Deserialize, Default)]
struct Trajectory {
    platform: String,
    time: Vec<f64>,
    heading: Vec<f64>,
    low_frequency_heading: Vec<f64>,
    rudder_angle: Vec<f64>,
    rudder_command: Vec<f64>,
}

impl Trajectory {
    fn record<H: Host>(&mut self, lp: &ClosedLoop<H>) {
        self.time.push(lp.time());
        self.heading.push(lp.ship.get("heading"));
        self.low_frequency_heading.push(lp.ship.get("lowFrequencyHeading"));
        self.rudder_angle.push(lp.ship.get("rudderAngle"));
        self.rudder_command.push(lp.autopilot.get("rudderCommand"));
    }
}

fn platform() -> &'static str {
    if cfg!(windows) {
        "win64"
    } else {
        "linux64"
    }
}

/// The two C APIs, each run the same way; their files in `<out>` differ by a prefix.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Api {
    Fmi2,
    Fmi3,
}

impl Api {
    fn prefix(self) -> &'static str {
        match self {
            Api::Fmi2 => "",
            Api::Fmi3 => "fmi3-",
        }
    }
}

fn fmi2_archive(folder: &Path, identifier: &str) -> PathBuf {
    folder.join(format!("{identifier}.fmu"))
}

/// One instance of the FMU `identifier` through FMI 2.0.
fn fmi2_slave(folder: &Path, identifier: &str, name: &str) -> Result<Slave, String> {
    let fmu = LoadedFmu::open(&fmi2_archive(folder, identifier))?;
    Slave::try_new(&fmu.api, &fmu.description, name, false)
}

/// One instance of the FMU `identifier` through FMI 3.0.
fn fmi3_slave(folder: &Path, identifier: &str, name: &str) -> Result<Slave3, String> {
    let fmi2 = fmi2_archive(folder, identifier);
    let fmu = LoadedFmu3::open(&fmu_conformance::fmi3_host::fmi3_archive_of(&fmi2), &fmi2)?;
    Slave3::try_new(&fmu.api, &fmu.description, name)
}

fn new_loop<H: Host>(slave: &impl Fn(&str, &str) -> Result<H, String>, sea: &[(&str, f64)]) -> Result<ClosedLoop<H>, String> {
    Ok(ClosedLoop::new(slave(SHIP, "ship")?, slave(AUTOPILOT, "autopilot")?, sea, &AUTOPILOT_PARAMETERS, SETPOINT))
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

fn state_file(folder: &Path, api: Api, scenario: &str, identifier: &str) -> PathBuf {
    folder.join(format!("{}{scenario}-{identifier}.state", api.prefix()))
}

fn trajectory_file(folder: &Path, api: Api, scenario: &str) -> PathBuf {
    folder.join(format!("{}{scenario}.json", api.prefix()))
}

fn save_trajectory(folder: &Path, api: Api, scenario: &str, trajectory: &Trajectory) -> Result<(), String> {
    write(&trajectory_file(folder, api, scenario), serde_json::to_string(trajectory).unwrap().as_bytes())
}

fn load_trajectory(folder: &Path, api: Api, scenario: &str) -> Result<Trajectory, String> {
    let path = trajectory_file(folder, api, scenario);
    serde_json::from_slice(&read(&path)?).map_err(|e| format!("{}: {e}", path.display()))
}

/// The `.fmu` files of a folder, sorted.
fn archives_in(folder: &Path) -> Result<Vec<PathBuf>, String> {
    let mut archives: Vec<PathBuf> = std::fs::read_dir(folder)
        .map_err(|e| format!("cannot list {}: {e}", folder.display()))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu") && p.is_file())
        .collect();
    archives.sort();
    if archives.is_empty() {
        return Err(format!("no .fmu in {}", folder.display()));
    }
    Ok(archives)
}

/// The Fig. 8 loops through one API, with the states at STATE_AT_STEP written to `out`.
fn record_loops<H: Host>(api: Api, slave: impl Fn(&str, &str) -> Result<H, String>, out: &Path) -> Result<(), String> {
    for (scenario, sea) in SCENARIOS {
        let mut lp = new_loop(&slave, &sea)?;
        let mut trajectory = Trajectory { platform: platform().into(), ..Default::default() };
        trajectory.record(&lp);
        for k in 1..=STEPS {
            lp.step(STEP, SETPOINT)?;
            trajectory.record(&lp);
            if k == STATE_AT_STEP {
                for slave in [&lp.ship, &lp.autopilot] {
                    let bytes = slave.serialize().map_err(|s| format!("{api:?} {scenario}: serialize: {s:?}"))?;
                    write(&state_file(out, api, scenario, &slave.description().model_identifier), &bytes)?;
                }
            }
        }
        save_trajectory(out, api, scenario, &trajectory)?;
        println!("platform_check {} {api:?}: {scenario} closed loop, {STEPS} steps, final heading {:.6} rad", platform(), trajectory.heading[STEPS]);
    }
    Ok(())
}

fn record(fmu_folder: &Path, out: &Path) -> Result<(), String> {
    for archive in archives_in(fmu_folder)? {
        let fmu = LoadedFmu::open(&archive)?;
        let passed = platform_checks::check_fmu(&fmu).map_err(|e| format!("{}: {e}", archive.display()))?;
        println!("platform_check {}: {} state-machine and bad-argument checks passed ({})", platform(), passed, archive.display());
        let fmi3 = fmu_conformance::fmi3_host::fmi3_archive_of(&archive);
        let fmu3 = LoadedFmu3::open(&fmi3, &archive)?;
        let passed = platform_checks::check_fmu3(&fmu3).map_err(|e| format!("{}: {e}", fmi3.display()))?;
        println!("platform_check {}: {} state-machine and bad-argument checks passed ({})", platform(), passed, fmi3.display());
    }
    record_loops(Api::Fmi2, |id: &str, name: &str| fmi2_slave(fmu_folder, id, name), out)?;
    record_loops(Api::Fmi3, |id: &str, name: &str| fmi3_slave(fmu_folder, id, name), out)?;
    // One binary behind both APIs: the same numbers.
    for (scenario, _) in SCENARIOS {
        let (a, b) = (load_trajectory(out, Api::Fmi2, scenario)?, load_trajectory(out, Api::Fmi3, scenario)?);
        let bits = |t: &Trajectory| [&t.time, &t.heading, &t.low_frequency_heading, &t.rudder_angle, &t.rudder_command].map(|v| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
        if bits(&a) != bits(&b) {
            return Err(format!("{scenario}: the FMI 3.0 loop is not the FMI 2.0 loop bit for bit"));
        }
        println!("platform_check {}: {scenario}, FMI 3.0 and FMI 2.0 bit for bit", platform());
    }
    Ok(())
}

/// The loops through one API from the states another platform saved through it.
fn resume_loops<H: Host>(api: Api, slave: impl Fn(&str, &str) -> Result<H, String>, states: &Path, out: &Path) -> Result<(), String> {
    for (scenario, sea) in SCENARIOS {
        // The communication point at which the other platform saved the states, as its
        // master counted it (3000 sums of 0.1, not 300.0).
        let saved_at = load_trajectory(states, api, scenario)?.time[STATE_AT_STEP];
        let mut lp = new_loop(&slave, &sea)?;
        for slave in [&mut lp.ship, &mut lp.autopilot] {
            let path = state_file(states, api, scenario, &slave.description().model_identifier);
            slave.restore(&read(&path)?).map_err(|s| format!("{}: deserialize and set the FMU state: {s:?}", path.display()))?;
            slave.set_time(saved_at);
        }
        let mut trajectory = Trajectory { platform: platform().into(), ..Default::default() };
        trajectory.record(&lp);
        for _ in STATE_AT_STEP + 1..=STEPS {
            lp.step(STEP, SETPOINT)?;
            trajectory.record(&lp);
        }
        save_trajectory(out, api, scenario, &trajectory)?;
        println!("platform_check {} {api:?}: {scenario} resumed from the states in {}", platform(), states.display());
    }
    Ok(())
}

fn resume(fmu_folder: &Path, states: &Path, out: &Path) -> Result<(), String> {
    resume_loops(Api::Fmi2, |id: &str, name: &str| fmi2_slave(fmu_folder, id, name), states, out)?;
    resume_loops(Api::Fmi3, |id: &str, name: &str| fmi3_slave(fmu_folder, id, name), states, out)
}

/// The difference of two angles, wrapped to [-pi, pi].
fn angle_difference(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// The largest difference of every angle of `b` from `a`, matched by time; `a` may start
/// earlier than `b` (a resumed run).
fn largest_difference(a: &Trajectory, b: &Trajectory) -> Result<f64, String> {
    let offset = a.time.len().checked_sub(b.time.len()).ok_or("the second trajectory is longer")?;
    let mut largest = 0.0f64;
    for k in 0..b.time.len() {
        if a.time[offset + k] != b.time[k] {
            return Err(format!("times differ at sample {k}: {} and {}", a.time[offset + k], b.time[k]));
        }
        let pairs = [
            (a.heading[offset + k], b.heading[k]),
            (a.low_frequency_heading[offset + k], b.low_frequency_heading[k]),
            (a.rudder_angle[offset + k], b.rudder_angle[k]),
            (a.rudder_command[offset + k], b.rudder_command[k]),
        ];
        for (x, y) in pairs {
            if !x.is_finite() || !y.is_finite() {
                return Err(format!("a non-finite angle at t = {}", b.time[k]));
            }
            largest = largest.max(angle_difference(x, y));
        }
    }
    Ok(largest)
}

fn compare(a: &Path, b: &Path, b_from_a: &Path, a_from_b: &Path) -> Result<(), String> {
    let mut failures = Vec::new();
    for (api, (scenario, _)) in [Api::Fmi2, Api::Fmi3].into_iter().flat_map(|api| SCENARIOS.map(|s| (api, s))) {
        let run_a = load_trajectory(a, api, scenario)?;
        let run_b = load_trajectory(b, api, scenario)?;
        let resumed_b = load_trajectory(b_from_a, api, scenario)?;
        let resumed_a = load_trajectory(a_from_b, api, scenario)?;
        let comparisons = [
            (format!("{} and {}", run_a.platform, run_b.platform), &run_a, &run_b),
            (format!("{} resumed from a {} state, against {}", resumed_b.platform, run_a.platform, run_a.platform), &run_a, &resumed_b),
            (format!("{} resumed from a {} state, against {}", resumed_a.platform, run_b.platform, run_b.platform), &run_b, &resumed_a),
        ];
        for (what, x, y) in comparisons {
            let d = largest_difference(x, y).map_err(|e| format!("{api:?} {scenario}, {what}: {e}"))?;
            println!("platform_check {api:?}: {scenario}, {what}: largest angle difference {d:.3e} rad over {} samples", y.time.len());
            if d > TOLERANCE {
                failures.push(format!("{api:?} {scenario}, {what}: {d:.3e} rad > {TOLERANCE:e} rad"));
            }
        }
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures.join("; "))
    }
}

fn run(arguments: &[String]) -> Result<(), String> {
    let p = |k: usize| PathBuf::from(&arguments[k]);
    match arguments.first().map(String::as_str) {
        Some("record") if arguments.len() == 3 => {
            std::fs::create_dir_all(p(2)).map_err(|e| e.to_string())?;
            record(&p(1), &p(2))
        }
        Some("resume") if arguments.len() == 4 => {
            std::fs::create_dir_all(p(3)).map_err(|e| e.to_string())?;
            resume(&p(1), &p(2), &p(3))
        }
        Some("compare") if arguments.len() == 5 => compare(&p(1), &p(2), &p(3), &p(4)),
        _ => Err("usage: platform_check record <fmu-folder> <out> | resume <fmu-folder> <states> <out> | compare <a> <b> <b-resumed-from-a> <a-resumed-from-b>".into()),
    }
}

fn main() -> ExitCode {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    match run(&arguments) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("platform_check {}: error: {message}", platform());
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn trajectory(start: usize, heading: impl Fn(usize) -> f64) -> Trajectory {
        let samples = start..10;
        Trajectory {
            platform: "test".into(),
            time: samples.clone().map(|k| k as f64 * STEP).collect(),
            heading: samples.clone().map(&heading).collect(),
            low_frequency_heading: samples.clone().map(|_| 1.0).collect(),
            rudder_angle: samples.clone().map(|_| 0.0).collect(),
            rudder_command: samples.map(|_| 0.0).collect(),
        }
    }

    #[test]
    fn headings_either_side_of_north_are_close_and_a_perturbation_is_found() {
        let a = trajectory(0, |k| if k % 2 == 0 { 1e-12 } else { 0.5 });
        let b = trajectory(0, |k| if k % 2 == 0 { std::f64::consts::TAU - 1e-12 } else { 0.5 });
        assert!(largest_difference(&a, &b).unwrap() < 3e-12);
        let resumed = trajectory(4, |k| if k == 7 { 0.5 + 1e-6 } else if k % 2 == 0 { 1e-12 } else { 0.5 });
        assert!((largest_difference(&a, &resumed).unwrap() - 1e-6).abs() < 1e-12);
        let shifted = Trajectory { time: resumed.time.iter().map(|t| t + STEP).collect(), ..trajectory(4, |_| 0.0) };
        assert!(largest_difference(&a, &shifted).unwrap_err().contains("times differ"));
    }
}
