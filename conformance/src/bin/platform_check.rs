//! The same FMUs on two platforms: this program runs natively (linux64 binaries) and,
//! cross-compiled for x86_64-pc-windows-gnu, under Wine (win64 binaries), each time
//! against the binaries of its own platform unpacked from the packaged `.fmu` archives.
//! tests/run.sh drives it (see `tests/win64.sh`):
//!
//! - `platform_check record <fmu-folder> <out>`: the state-machine and bad-argument
//!   checks of every `.fmu` in the folder, then the closed loop of the paper's Fig. 8
//!   (full load, calm and Hs = 7 m, 600 s), writing each trajectory and both FMUs'
//!   serialized states at t = 300 s into `<out>`;
//! - `platform_check resume <fmu-folder> <states> <out>`: restores the states another
//!   platform serialized at t = 300 s and runs the loop on to 600 s;
//! - `platform_check compare <a> <b> <b-resumed-from-a> <a-resumed-from-b>`: the
//!   largest difference between the trajectories, which must stay below 1e-9 rad.

use fmu_conformance::closed_loop::ClosedLoop;
use fmu_conformance::fmu_file::LoadedFmu;
use fmu_conformance::platform_checks;
use fmu_conformance::Slave;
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
    fn record(&mut self, lp: &ClosedLoop) {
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

fn load(folder: &Path, identifier: &str) -> Result<LoadedFmu, String> {
    LoadedFmu::open(&folder.join(format!("{identifier}.fmu")))
}

fn new_loop(folder: &Path, sea: &[(&str, f64)]) -> Result<ClosedLoop, String> {
    let ship = load(folder, SHIP)?;
    let autopilot = load(folder, AUTOPILOT)?;
    Ok(ClosedLoop::new(
        Slave::new(&ship.api, &ship.description, "ship"),
        Slave::new(&autopilot.api, &autopilot.description, "autopilot"),
        sea,
        &AUTOPILOT_PARAMETERS,
        SETPOINT,
    ))
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

fn state_file(folder: &Path, scenario: &str, identifier: &str) -> PathBuf {
    folder.join(format!("{scenario}-{identifier}.state"))
}

fn trajectory_file(folder: &Path, scenario: &str) -> PathBuf {
    folder.join(format!("{scenario}.json"))
}

fn save_trajectory(folder: &Path, scenario: &str, trajectory: &Trajectory) -> Result<(), String> {
    write(&trajectory_file(folder, scenario), serde_json::to_string(trajectory).unwrap().as_bytes())
}

fn load_trajectory(folder: &Path, scenario: &str) -> Result<Trajectory, String> {
    let path = trajectory_file(folder, scenario);
    serde_json::from_slice(&read(&path)?).map_err(|e| format!("{}: {e}", path.display()))
}

fn record(fmu_folder: &Path, out: &Path) -> Result<(), String> {
    let mut archives: Vec<PathBuf> = std::fs::read_dir(fmu_folder)
        .map_err(|e| format!("cannot list {}: {e}", fmu_folder.display()))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu") && p.is_file())
        .collect();
    archives.sort();
    if archives.is_empty() {
        return Err(format!("no .fmu in {}", fmu_folder.display()));
    }
    for archive in &archives {
        let fmu = LoadedFmu::open(archive)?;
        let passed = platform_checks::check_fmu(&fmu).map_err(|e| format!("{}: {e}", archive.display()))?;
        println!("platform_check {}: {} state-machine and bad-argument checks passed ({})", platform(), passed, archive.display());
    }
    for (scenario, sea) in SCENARIOS {
        let mut lp = new_loop(fmu_folder, &sea)?;
        let mut trajectory = Trajectory { platform: platform().into(), ..Default::default() };
        trajectory.record(&lp);
        for k in 1..=STEPS {
            lp.step(STEP, SETPOINT)?;
            trajectory.record(&lp);
            if k == STATE_AT_STEP {
                for slave in [&lp.ship, &lp.autopilot] {
                    let bytes = slave.serialize().map_err(|s| format!("{scenario}: serialize: {s:?}"))?;
                    write(&state_file(out, scenario, &slave.description.model_identifier), &bytes)?;
                }
            }
        }
        save_trajectory(out, scenario, &trajectory)?;
        println!("platform_check {}: {scenario} closed loop, {STEPS} steps, final heading {:.6} rad", platform(), trajectory.heading[STEPS]);
    }
    Ok(())
}

fn resume(fmu_folder: &Path, states: &Path, out: &Path) -> Result<(), String> {
    for (scenario, sea) in SCENARIOS {
        // The communication point at which the other platform saved the states, as its
        // master counted it (3000 sums of 0.1, not 300.0).
        let saved_at = load_trajectory(states, scenario)?.time[STATE_AT_STEP];
        let mut lp = new_loop(fmu_folder, &sea)?;
        for slave in [&mut lp.ship, &mut lp.autopilot] {
            let path = state_file(states, scenario, &slave.description.model_identifier);
            slave.restore(&read(&path)?).map_err(|s| format!("{}: fmi2DeSerializeFMUstate/SetFMUstate: {s:?}", path.display()))?;
            slave.time = saved_at;
        }
        let mut trajectory = Trajectory { platform: platform().into(), ..Default::default() };
        trajectory.record(&lp);
        for _ in STATE_AT_STEP + 1..=STEPS {
            lp.step(STEP, SETPOINT)?;
            trajectory.record(&lp);
        }
        save_trajectory(out, scenario, &trajectory)?;
        println!("platform_check {}: {scenario} resumed from the states in {}", platform(), states.display());
    }
    Ok(())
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
    for (scenario, _) in SCENARIOS {
        let run_a = load_trajectory(a, scenario)?;
        let run_b = load_trajectory(b, scenario)?;
        let resumed_b = load_trajectory(b_from_a, scenario)?;
        let resumed_a = load_trajectory(a_from_b, scenario)?;
        let comparisons = [
            (format!("{} and {}", run_a.platform, run_b.platform), &run_a, &run_b),
            (format!("{} resumed from a {} state, against {}", resumed_b.platform, run_a.platform, run_a.platform), &run_a, &resumed_b),
            (format!("{} resumed from a {} state, against {}", resumed_a.platform, run_b.platform, run_b.platform), &run_b, &resumed_a),
        ];
        for (what, x, y) in comparisons {
            let d = largest_difference(x, y).map_err(|e| format!("{scenario}, {what}: {e}"))?;
            println!("platform_check: {scenario}, {what}: largest angle difference {d:.3e} rad over {} samples", y.time.len());
            if d > TOLERANCE {
                failures.push(format!("{scenario}, {what}: {d:.3e} rad > {TOLERANCE:e} rad"));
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
