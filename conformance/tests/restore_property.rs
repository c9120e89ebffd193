//! A state an FMU saved is a state it restores (FMI 2.0.4 section 2.1.8, FMI 3.0
//! section 2.2.6.4), for every FMU of the workspace through both C APIs, under random
//! masters: start times from 0 to 1e12 s, communication
//! points added up (t += h) or exact (t0 + k h), steps from far below to far above the
//! internal step or sample period, both wave spectra, calm water and a seaway, and
//! rollbacks. At random points the state is serialized, the run goes on, and then the
//! state is deserialized both into the same instance (a rollback) and into a new one:
//! each must accept it and continue bit for bit as the first run did. A state saved
//! through FMI 3.0 is also restored into a new instance through FMI 2.0 (the same
//! bytes serve both APIs).
//!
//! Also the two master loops that found the defects, as fixed cases: a master adding
//! up 0.1 s steps from 1.7e9 s, whose points drift an internal step away from the
//! hull's exact clock.

use fmi2_description::{BaseType, Causality, ModelDescription};
use fmu_conformance::fmu_file::{linked_ship, model_identifiers, LoadedFmu, LoadedFmu3, Packaged};
use fmu_conformance::host::{Host, Status};
use fmu_conformance::{Slave, Slave3};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use std::sync::Arc;

/// How a master computes its communication points.
#[derive(Clone, Copy, Debug)]
enum Master {
    /// t_{k+1} = t_k + h, rounded at every step (FMPy-based loops, most scripts).
    Adding,
    /// t_k = t0 + k h, rounded once.
    Exact,
}

/// One random master run.
#[derive(Clone, Debug)]
struct Run {
    start_time: f64,
    master: Master,
    /// The internal step (hulls) or sample period (autopilots), as a fraction of its default.
    period_scale: f64,
    /// The communication step, in internal steps or sample periods: down to 1e-4 of
    /// one, below the resolution of a communication point far from 0 (the point then
    /// stays where it is while the FMU's own clock goes on).
    step_ratio: f64,
    jonswap: bool,
    significant_wave_height: f64,
    steps: usize,
    /// Every `save_every` steps the state is saved and checked over the next `check_steps`.
    save_every: usize,
    check_steps: usize,
}

fn runs() -> impl Strategy<Value = Run> {
    let start_time = prop_oneof![
        Just(0.0),
        Just(1.7e9),
        (0.0..12.0f64).prop_map(|e| 10f64.powf(e)),
        (0.0..1e12f64),
        (-6.0..6.0f64).prop_map(|e| -(10f64.powf(e))),
    ];
    let master = prop_oneof![Just(Master::Adding), Just(Master::Exact)];
    (
        start_time,
        master,
        (-2.0..0.0f64).prop_map(|e| 10f64.powf(e)),
        prop_oneof![(-4.0..2.0f64).prop_map(|e| 10f64.powf(e)), (1u32..40).prop_map(f64::from)],
        any::<bool>(),
        prop_oneof![Just(0.0), 0.5..8.0f64],
        20usize..160,
        3usize..40,
        1usize..12,
    )
        .prop_map(|(start_time, master, period_scale, step_ratio, jonswap, significant_wave_height, steps, save_every, check_steps)| Run {
            start_time,
            master,
            period_scale,
            step_ratio,
            jonswap,
            significant_wave_height,
            steps,
            save_every,
            check_steps,
        })
}

/// Makes a named instance of the FMU through one of its APIs.
type Maker = Box<dyn Fn(&str) -> Box<dyn Host>>;

/// The FMU under test: its instances, description and the default of the period its
/// steps are measured in; `other`, if any, makes instances through the other API.
struct Subject {
    make: Maker,
    other: Option<Maker>,
    description: Arc<ModelDescription>,
    period_name: &'static str,
    default_period: f64,
}

fn fmi2(fmu: LoadedFmu) -> Maker {
    Box::new(move |name| Box::new(Slave::new(&fmu.api, &fmu.description, name)))
}

fn fmi3(fmu: LoadedFmu3) -> Maker {
    Box::new(move |name| Box::new(Slave3::new(&fmu.api, &fmu.description, name)))
}

impl Subject {
    fn new(make: Maker, other: Option<Maker>, description: Arc<ModelDescription>) -> Subject {
        let period_name = ["internalStepSize", "samplePeriod"]
            .into_iter()
            .find(|name| description.by_name(name).is_some())
            .unwrap_or_else(|| panic!("{}: neither internalStepSize nor samplePeriod", description.model_identifier));
        let default_period = match description.by_name(period_name).and_then(|v| v.start.clone()) {
            Some(fmi2_description::StartValue::Real(x)) => x,
            other => panic!("{period_name} has no Real start value: {other:?}"),
        };
        Subject { make, other, description, period_name, default_period }
    }

    fn has(&self, name: &str) -> bool {
        self.description.by_name(name).is_some()
    }

    /// Setup at the run's start time, the run's parameters, initialized.
    fn initialized(&self, run: &Run) -> Result<(Box<dyn Host>, f64), TestCaseError> {
        let mut slave = (self.make)("restored");
        let period = (self.default_period * run.period_scale).max(self.minimum_period());
        let mut parameters = vec![(self.period_name, period)];
        if self.has("waveSpectrum") {
            parameters.push(("waveSpectrum", if run.jonswap { 2.0 } else { 1.0 }));
            parameters.push(("significantWaveHeight", run.significant_wave_height));
            parameters.push(("waveComponents", 100.0));
        }
        ok(slave.enter_initialization_mode(run.start_time, None), "enter initialization mode", &*slave)?;
        for (name, value) in parameters {
            ok(slave.set(name, value), name, &*slave)?;
        }
        ok(slave.exit_initialization_mode(), "exit initialization mode", &*slave)?;
        Ok((slave, period * run.step_ratio))
    }

    fn minimum_period(&self) -> f64 {
        self.description.by_name(self.period_name).and_then(|v| v.min).unwrap_or(0.0)
    }

    /// Every variable's value after a step, as bits: what "bit for bit" compares.
    fn values(&self, slave: &dyn Host) -> Vec<u64> {
        self.description
            .variables
            .iter()
            .map(|v| match v.access_type() {
                BaseType::Real => slave.get_real(slave.vr_of(v)).map(f64::to_bits).unwrap_or(u64::MAX),
                BaseType::Integer => slave.get_integer(v).map(|i| i as u64).unwrap_or(u64::MAX),
                BaseType::Boolean => slave.get_boolean(v).map(|b| b as u64).unwrap_or(u64::MAX),
                _ => 0,
            })
            .collect()
    }

    /// Sets every Real input to a value of step `k` (the same in every replay).
    fn set_inputs(&self, slave: &mut dyn Host, k: usize) -> Result<(), TestCaseError> {
        let inputs = self.description.variables.iter().filter(|v| v.causality == Causality::Input && v.access_type() == BaseType::Real);
        for (i, v) in inputs.enumerate() {
            let value = 0.1 * (0.013 * (i + 1) as f64 * k as f64 + i as f64).sin();
            let vr = slave.vr_of(v);
            ok(slave.set_real(vr, value), &v.name, slave)?;
        }
        Ok(())
    }
}

fn ok(status: Status, what: &str, slave: &dyn Host) -> Result<(), TestCaseError> {
    if status == Status::Ok {
        Ok(())
    } else {
        Err(TestCaseError::fail(format!("{} {what} returned {status:?}: {:?}", slave.abi(), slave.take_log())))
    }
}

/// The run's communication points and step sizes: (t_k, h_k) for k = 0..steps.
fn communication_points(run: &Run, step: f64) -> Vec<(f64, f64)> {
    let mut t = run.start_time;
    (0..run.steps + 1)
        .map(|k| match run.master {
            Master::Adding => {
                let point = t;
                t += step;
                (point, step)
            }
            Master::Exact => (run.start_time + k as f64 * step, step),
        })
        .collect()
}

/// Steps `slave` through `points[from..to]`, recording every variable after each step.
fn replay(subject: &Subject, slave: &mut dyn Host, points: &[(f64, f64)], from: usize, to: usize) -> Result<Vec<Vec<u64>>, TestCaseError> {
    (from..to)
        .map(|k| {
            subject.set_inputs(slave, k)?;
            let (t, h) = points[k];
            let status = slave.do_step(t, h);
            ok(status, &format!("doStep({t}, {h}) at step {k}"), slave)?;
            Ok(subject.values(slave))
        })
        .collect()
}

/// The property: every state saved along the run restores, in the same instance and a
/// new one, and continues bit for bit.
fn saved_states_restore(subject: &Subject, run: &Run) -> Result<(), TestCaseError> {
    let (mut slave, step) = subject.initialized(run)?;
    let points = communication_points(run, step);
    let mut k = 0;
    while k < run.steps {
        let next = (k + run.save_every).min(run.steps);
        replay(subject, &mut *slave, &points, k, next)?;
        k = next;
        let saved = slave.serialize().map_err(|s| TestCaseError::fail(format!("serialize at step {k}: {s:?}")))?;
        let end = (k + run.check_steps).min(run.steps);
        let first = replay(subject, &mut *slave, &points, k, end)?;
        let rolled_back = slave.restore(&saved);
        prop_assert!(rolled_back.is_ok(), "rollback to step {k}: {:?}", slave.take_log());
        prop_assert_eq!(&replay(subject, &mut *slave, &points, k, end)?, &first, "the rollback to step {} continues otherwise", k);
        for make in std::iter::once(&subject.make).chain(&subject.other) {
            let mut other = make("other");
            let restored = other.restore(&saved);
            prop_assert!(restored.is_ok(), "restore of step {k} in a new {} instance: {:?}", other.abi(), other.take_log());
            prop_assert_eq!(&replay(subject, &mut *other, &points, k, end)?, &first, "the new {} instance continues otherwise from step {}", other.abi(), k);
        }
        k = end;
    }
    Ok(())
}

fn check_every_run(subject: &Subject, cases: u32) {
    let config = Config { cases, failure_persistence: None, ..Config::default() };
    let mut runner = TestRunner::new_with_rng(config, proptest::test_runner::TestRng::deterministic_rng(proptest::test_runner::RngAlgorithm::ChaCha));
    if let Err(failure) = runner.run(&runs(), |run| saved_states_restore(subject, &run)) {
        panic!("{}: {failure}", subject.description.model_identifier);
    }
}

/// Every packaged FMU of the workspace (each a skip when not built, a failure under CI
/// when missing or stale), under random masters, through FMI 2.0.
#[test]
fn every_fmu_restores_every_state_it_saved_under_random_masters() {
    for identifier in model_identifiers() {
        if let Some(fmu) = LoadedFmu::fresh(&identifier) {
            let description = fmu.description.clone();
            check_every_run(&Subject::new(fmi2(fmu), None, description), cases());
        }
    }
}

/// The same through FMI 3.0; each state is restored into a new instance through FMI
/// 3.0 and through FMI 2.0.
#[test]
fn every_fmu_restores_every_state_it_saved_through_fmi_3_under_random_masters() {
    for identifier in model_identifiers() {
        let (Some(fmu3), Some(fmu2)) = (LoadedFmu3::fresh(&identifier), LoadedFmu::fresh(&identifier)) else { continue };
        let description = fmu3.description.clone();
        check_every_run(&Subject::new(fmi3(fmu3), Some(fmi2(fmu2)), description), cases());
    }
}

/// The cases per FMU: 64, or `RESTORE_PROPERTY_CASES`.
fn cases() -> u32 {
    std::env::var("RESTORE_PROPERTY_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(64)
}

/// The linked NomotoShip (no packaging needed), the same property.
#[test]
fn the_linked_ship_restores_every_state_it_saved_under_random_masters() {
    let (api, description) = linked_ship();
    let make: Maker = { let description = description.clone(); Box::new(move |name| Box::new(Slave::new(&api, &description, name))) };
    check_every_run(&Subject::new(make, None, description), cases());
}

/// The master of the defect report: 0.1 s steps added up from 1.7e9 s, 1,100 of them
/// with internal steps of 1e-4 s (its points drift more than an internal step off the
/// hull's exact clock); the state restores and continues bit for bit, at sea.
#[test]
fn an_adding_master_at_epoch_times_restores_the_ship() {
    let (api, description) = linked_ship();
    let make: Maker = { let description = description.clone(); Box::new(move |name| Box::new(Slave::new(&api, &description, name))) };
    let subject = Subject::new(make, None, description);
    let run = Run {
        start_time: 1.7e9,
        master: Master::Adding,
        period_scale: 1e-4 / subject.default_period,
        step_ratio: 0.1 / 1e-4,
        jonswap: true,
        significant_wave_height: 5.0,
        steps: 1_110,
        save_every: 1_100,
        check_steps: 10,
    };
    let points = communication_points(&run, 0.1);
    let drift = points[1_100].0 - (1.7e9 + 1_100.0 * 0.1);
    assert!(drift.abs() > 1e-4, "the master's points must drift more than an internal step: {drift}");
    saved_states_restore(&subject, &run).unwrap();
}
