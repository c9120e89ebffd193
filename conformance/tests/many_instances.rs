//! 100 NomotoShip instances in one process, stepped interleaved and from several
//! threads at once, give bit for bit the trajectories that each gives alone, through
//! FMI 2.0 and FMI 3.0 alike.

use fmu_conformance::fmu_file::{linked_ship, linked_ship3};
use fmu_conformance::host::{Host, Status};
use fmu_conformance::{Slave, Slave3};

/// A linked NomotoShip instance through one API.
trait Ship: Host + Send + Sized + 'static {
    fn named(name: &str) -> Self;
}

impl Ship for Slave {
    fn named(name: &str) -> Self {
        let (api, description) = linked_ship();
        Slave::new(&api, &description, name)
    }
}

impl Ship for Slave3 {
    fn named(name: &str) -> Self {
        let (api, description) = linked_ship3();
        Slave3::new(&api, &description, name)
    }
}

const INSTANCES: usize = 100;
const STEPS: usize = 1000;
const STEP: f64 = 0.1;

/// Instance k: its own sea, loading condition and a rudder command that varies.
fn setup<S: Ship>(k: usize) -> S {
    let mut s = S::named(&format!("ship{k}"));
    s.initialize(None, &[
        ("significantWaveHeight", (k % 8) as f64),
        ("waveSeed", k as f64),
        ("loadingCondition", (1 + k % 9) as f64),
    ]);
    s
}

fn advance<S: Ship>(s: &mut S, k: usize, n: usize, trace: &mut Vec<u64>) {
    let rudder = ((k as f64 * 0.37 + n as f64 * 0.01).sin() * 0.3).to_radians() * 30.0;
    assert_eq!(s.set("rudderCommand", rudder), Status::Ok);
    assert_eq!(s.step(STEP), Status::Ok, "{:?}", s.take_log());
    for name in ["heading", "yawRate", "rudderAngle", "waveHeading"] {
        trace.push(s.get(name).to_bits());
    }
}

fn alone<S: Ship>(k: usize) -> Vec<u64> {
    let mut s = setup::<S>(k);
    let mut trace = Vec::with_capacity(4 * STEPS);
    for n in 0..STEPS {
        advance(&mut s, k, n, &mut trace);
    }
    trace
}

#[test]
fn one_hundred_interleaved_instances_match_each_alone() {
    interleaved::<Slave>();
    interleaved::<Slave3>();
}

fn interleaved<S: Ship>() {
    let reference: Vec<Vec<u64>> = (0..INSTANCES).map(alone::<S>).collect();
    let mut ships: Vec<S> = (0..INSTANCES).map(setup::<S>).collect();
    let mut traces = vec![Vec::with_capacity(4 * STEPS); INSTANCES];
    for n in 0..STEPS {
        for (k, s) in ships.iter_mut().enumerate() {
            advance(s, k, n, &mut traces[k]);
        }
    }
    for k in 0..INSTANCES {
        assert!(traces[k] == reference[k], "instance {k} differs from its run alone");
    }
    let distinct: std::collections::HashSet<_> = reference.iter().map(|t| t[4 * STEPS - 4]).collect();
    assert!(distinct.len() > INSTANCES / 2, "the instances are really different runs");
}

#[test]
fn instances_stepped_concurrently_from_four_threads_match_each_alone() {
    concurrent::<Slave>();
    concurrent::<Slave3>();
}

fn concurrent<S: Ship>() {
    let reference: Vec<Vec<u64>> = (0..INSTANCES).map(alone::<S>).collect();
    let threads = 4;
    let traces: Vec<(usize, Vec<u64>)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    let ks: Vec<usize> = (t..INSTANCES).step_by(threads).collect();
                    let mut ships: Vec<S> = ks.iter().map(|&k| setup::<S>(k)).collect();
                    let mut traces = vec![Vec::new(); ks.len()];
                    for n in 0..STEPS {
                        for (i, s) in ships.iter_mut().enumerate() {
                            advance(s, ks[i], n, &mut traces[i]);
                        }
                    }
                    ks.into_iter().zip(traces).collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(traces.len(), INSTANCES);
    for (k, trace) in traces {
        assert!(trace == reference[k], "instance {k} differs from its run alone");
    }
}

#[test]
fn an_instance_moved_between_threads_continues_the_same_trajectory() {
    moved_between_threads::<Slave>();
    moved_between_threads::<Slave3>();
}

fn moved_between_threads<S: Ship>() {
    let reference = alone::<S>(7);
    let mut s = setup::<S>(7);
    let mut trace = Vec::new();
    for chunk in 0..4 {
        let (moved, part) = std::thread::spawn(move || {
            let mut part = Vec::new();
            for n in chunk * STEPS / 4..(chunk + 1) * STEPS / 4 {
                advance(&mut s, 7, n, &mut part);
            }
            (s, part)
        })
        .join()
        .unwrap();
        s = moved;
        trace.extend(part);
    }
    assert!(trace == reference);
}
