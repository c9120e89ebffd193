//! A seeded fuzz test: random sequences of FMI calls with random, often hostile,
//! arguments through the exported C functions of NomotoShip, checked after every call
//! against an oracle written from the standard: the status is OK, Discard or Error
//! (never Fatal, never a crash); an illegal call is refused; every non-OK status logs
//! exactly one line and an OK none; a refused call changes nothing (serialized FMU
//! state compares equal); the state after a successful call is the standard's; a step
//! with valid arguments succeeds with finite outputs; reset gives a fresh instance.
//!
//! Bounded in time: FUZZ_SECONDS (default 8 s; CI), FUZZ_SEED (default 1); longer (up
//! to 4 FUZZ_SECONDS) until every state is reached and a step has failed as expected.
//! The end check (issue 14): every FMI state reached, at least one step that must fail
//! (Expect::Failure: wave states set to f64::MAX in calm water) failed into the error
//! state, and each main call both accepted and refused.
//! A longer run: FUZZ_SECONDS=600 cargo test --release -p fmu-conformance --test fuzz_call_sequences -- --nocapture

use fmi2_export::ffi::*;
use fmi2_export::State;
use fmu_conformance::fmu_file::linked_ship;
use fmu_conformance::fmu_state;
use fmu_conformance::watchdog::Watchdog;
use fmu_conformance::rng::Rng;
use fmu_conformance::Slave;
use std::collections::BTreeMap;
use std::ffi::CString;
use std::time::{Duration, Instant};

use fmi2Status::*;

#[derive(PartialEq)]
enum Expect {
    Ok,
    Error,
    Any,
    /// fmi2Error and the error state: a computation the FMU gives up on.
    Failure,
}

struct Oracle {
    state: State,
    start: f64,
    stop: Option<f64>,
    time: f64,
    /// Restored from a sealed but altered buffer: its physics may be anything.
    tainted: bool,
    /// Restored from a buffer whose wave states x_w1, x_w2 were set to f64::MAX in calm
    /// water (a finite state every rule of a restored state admits): the first RK4 step
    /// overflows (x_w1' = x_w2), so every valid step must fail (Expect::Failure).
    explodes: bool,
}

struct Pool {
    states: Vec<(fmi2FMUstate, Oracle)>,
    /// (bytes, state, start, stop, time, tainted, explodes) of each serialized state.
    buffers: Vec<(Vec<u8>, State, f64, Option<f64>, f64, bool, bool)>,
}

fn actual_state(c: fmi2Component) -> State {
    unsafe { fmi2_export::abi::component::<fmu_ship::Ship>(c).expect("live").instance.state() }
}

fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 8;
    let sum = bytes[..n].iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3));
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
    bytes
}

fn pick_vr(rng: &mut Rng, s: &Slave, kind: fmi2_description::BaseType) -> u32 {
    let known: Vec<u32> = s.description.variables.iter().filter(|v| v.access_type() == kind).map(|v| v.value_reference).collect();
    if rng.chance(0.85) && !known.is_empty() {
        *rng.pick(&known)
    } else {
        *rng.pick(&[999, u32::MAX, 50, 32, 43])
    }
}

/// One random call; returns its name, status and what the oracle expects.
unsafe fn random_call(rng: &mut Rng, s: &mut Slave, o: &mut Oracle, pool: &mut Pool, fresh: &[u8]) -> (&'static str, fmi2Status, Expect) {
    use fmi2_description::BaseType::*;
    let (api, c) = (s.api.clone(), s.c);
    let st = o.state;
    let in_step = matches!(st, State::StepComplete);
    let settable = matches!(st, State::Instantiated | State::InitializationMode | State::StepComplete);
    let n = if rng.chance(0.1) { 0 } else { 1 + rng.below(3) };
    let null = rng.chance(0.05);
    match rng.below(20) {
        0 => {
            let start = if rng.chance(0.8) { rng.uniform(-100.0, 100.0) } else { rng.nasty_real() };
            let stop = rng.chance(0.5).then(|| if rng.chance(0.8) { start + rng.uniform(-1.0, 50.0) } else { rng.nasty_real() });
            let r = (api.fmi2SetupExperiment)(c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0));
            let valid = start.is_finite() && stop.is_none_or(|t| t.is_finite() && t >= start);
            if r == fmi2OK {
                (o.start, o.stop, o.time) = (start, stop, start);
            }
            ("fmi2SetupExperiment", r, if st != State::Instantiated || !valid { Expect::Error } else { Expect::Ok })
        }
        1 => ("fmi2EnterInitializationMode", (api.fmi2EnterInitializationMode)(c), legal(st == State::Instantiated)),
        2 => {
            let r = (api.fmi2ExitInitializationMode)(c);
            if r == fmi2OK {
                o.time = o.start;
            }
            ("fmi2ExitInitializationMode", r, if st == State::InitializationMode { Expect::Any } else { Expect::Error })
        }
        3 => ("fmi2Terminate", (api.fmi2Terminate)(c), legal(in_step)),
        4 => {
            let r = (api.fmi2Reset)(c);
            if r == fmi2OK {
                *o = Oracle { state: State::Instantiated, start: 0.0, stop: None, time: 0.0, tainted: false, explodes: false };
                assert_eq!(s.serialize().unwrap(), fresh, "reset is not a fresh instance");
            }
            ("fmi2Reset", r, Expect::Ok)
        }
        5..=8 => {
            let valid_time = rng.chance(0.9);
            let t = if valid_time { o.time } else { o.time + rng.nasty_real() };
            let h = if rng.chance(0.85) { *rng.pick(&[0.01, 0.1, 0.5, 1.0, 0.03]) * (1 + rng.below(5)) as f64 } else { rng.nasty_real() };
            // Long legal steps cost their internal steps: keep them rare and short.
            let h = if h > 100.0 && h < 1e12 && rng.chance(0.99) { h % 100.0 } else { h };
            let r = (api.fmi2DoStep)(c, t, h, 1);
            let fits = o.stop.is_none_or(|stop| t + h <= stop + fmi2_export::time_tolerance(stop, o.start));
            let valid = h.is_finite() && h > 0.0 && (t - o.time).abs() <= fmi2_export::time_tolerance(o.time, o.start) && fits;
            if r == fmi2OK {
                o.time = t + h;
            }
            let too_long = in_step && h / s.get("internalStepSize") > fmu_ship::ship::MAX_INTERNAL_STEPS_PER_CALL;
            let expect = if !in_step || !valid || too_long {
                Expect::Error
            } else if o.tainted {
                Expect::Any
            } else if o.explodes {
                Expect::Failure
            } else {
                Expect::Ok
            };
            ("fmi2DoStep", r, expect)
        }
        9 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Real)).collect();
            let mut out = vec![0.0; n];
            let p = if null { std::ptr::null_mut() } else { out.as_mut_ptr() };
            ("fmi2GetReal", (api.fmi2GetReal)(c, vrs.as_ptr(), n, p), if st == State::Instantiated && n > 0 { Expect::Error } else { Expect::Any })
        }
        10 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Integer)).collect();
            let mut out = vec![0; n];
            ("fmi2GetInteger", (api.fmi2GetInteger)(c, vrs.as_ptr(), n, out.as_mut_ptr()), if st == State::Instantiated { Expect::Error } else { Expect::Any })
        }
        11 | 12 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Real)).collect();
            let values: Vec<f64> = (0..n).map(|_| if rng.chance(0.5) { rng.uniform(0.0, 1.0) } else { rng.nasty_real() }).collect();
            let p = if null { std::ptr::null() } else { values.as_ptr() };
            ("fmi2SetReal", (api.fmi2SetReal)(c, vrs.as_ptr(), n, p), if settable { Expect::Any } else { Expect::Error })
        }
        13 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Integer)).collect();
            let values: Vec<i32> = (0..n).map(|_| rng.nasty_integer()).collect();
            ("fmi2SetInteger", (api.fmi2SetInteger)(c, vrs.as_ptr(), n, values.as_ptr()), if settable { Expect::Any } else { Expect::Error })
        }
        14 => {
            let vr = rng.below(3) as u32;
            let b = rng.nasty_integer();
            let mut text: fmi2String = std::ptr::null();
            match rng.below(3) {
                0 => ("fmi2SetBoolean", (api.fmi2SetBoolean)(c, &vr, 1, &b), Expect::Error),
                1 => ("fmi2GetString", (api.fmi2GetString)(c, &vr, 1, &mut text), Expect::Error),
                _ => ("fmi2SetString", (api.fmi2SetString)(c, &vr, 1, &text), Expect::Error),
            }
        }
        15 => {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            let r = (api.fmi2GetFMUstate)(c, &mut state);
            if r == fmi2OK {
                pool.states.push((state, Oracle { ..*o }));
            }
            ("fmi2GetFMUstate", r, Expect::Ok)
        }
        16 if !pool.states.is_empty() => {
            let i = rng.below(pool.states.len());
            match rng.below(3) {
                0 => {
                    let r = (api.fmi2SetFMUstate)(c, pool.states[i].0);
                    if r == fmi2OK {
                        *o = Oracle { ..pool.states[i].1 };
                    }
                    ("fmi2SetFMUstate", r, Expect::Ok)
                }
                1 => {
                    let (mut state, _) = pool.states.swap_remove(i);
                    let r = (api.fmi2FreeFMUstate)(c, &mut state);
                    assert!(state.is_null());
                    ("fmi2FreeFMUstate", r, Expect::Ok)
                }
                _ => {
                    let mut size = 0;
                    let r = (api.fmi2SerializedFMUstateSize)(c, pool.states[i].0, &mut size);
                    assert_eq!(r, fmi2OK);
                    let mut bytes = vec![0u8; size];
                    let r = (api.fmi2SerializeFMUstate)(c, pool.states[i].0, bytes.as_mut_ptr() as *mut fmi2Byte, size);
                    let o2 = &pool.states[i].1;
                    pool.buffers.push((bytes, o2.state, o2.start, o2.stop, o2.time, o2.tainted, o2.explodes));
                    ("fmi2SerializeFMUstate", r, Expect::Ok)
                }
            }
        }
        17 if !pool.buffers.is_empty() => {
            let (bytes, bstate, start, stop, time, btainted, bexplodes) = pool.buffers[rng.below(pool.buffers.len())].clone();
            let (bytes, expect, tainted, explodes) = match rng.below(5) {
                0 => (bytes, Expect::Ok, btainted, bexplodes),
                1 => {
                    let cut = rng.below(bytes.len());
                    (bytes[..cut].to_vec(), Expect::Error, false, false)
                }
                2 => {
                    let mut b = bytes;
                    let at = rng.below(b.len());
                    b[at] ^= 1 << rng.below(8);
                    (b, Expect::Error, false, false)
                }
                3 => {
                    // The largest finite wave states: in calm water every output stays
                    // finite, so the state is accepted, and the first RK4 step overflows
                    // (x_w1' = x_w2): the next valid step must fail.
                    let mut json = fmu_state::payload(&bytes);
                    let calm = json.pointer("/model/sea").is_some_and(|v| v.is_null())
                        && json.pointer("/model/calculated/waves/peak_frequency").and_then(|v| v.as_f64()) == Some(0.0);
                    for field in ["wave_elevation_integral", "wave_elevation_response"] {
                        *json.pointer_mut(&format!("/model/state/{field}")).expect("the ship's wave states") = serde_json::json!(f64::MAX);
                    }
                    let explodes = bstate == State::StepComplete && calm && !btainted;
                    // Elsewhere (the harmonic sea, calm water, not stepping) it may be refused,
                    // and if accepted its physics is anything: tainted.
                    (fmu_state::with_payload(&bytes, &json), if explodes { Expect::Ok } else { Expect::Any }, !explodes || btainted, explodes)
                }
                _ => {
                    // Sealed alteration of the payload, as a hostile host would make it:
                    // maybe readable, maybe not; if accepted, it keeps every rule.
                    let altered = if rng.chance(0.25) {
                        let mut b = bytes;
                        let digits: Vec<usize> = (60..b.len() - 8).filter(|&k| b[k].is_ascii_digit()).collect();
                        let at = *rng.pick(&digits);
                        b[at] = b'0' + rng.below(10) as u8;
                        reseal(b)
                    } else {
                        let mut json = fmu_state::payload(&bytes);
                        fmu_state::alter_a_field(rng, &mut json);
                        fmu_state::with_payload(&bytes, &json)
                    };
                    (altered, Expect::Any, true, false)
                }
            };
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            let r = (api.fmi2DeSerializeFMUstate)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut state);
            if r == fmi2OK {
                pool.states.push((state, Oracle { state: bstate, start, stop, time, tainted: tainted || o.tainted, explodes: explodes && !o.tainted }));
            } else {
                assert!(state.is_null());
            }
            ("fmi2DeSerializeFMUstate", r, expect)
        }
        18 => {
            let mut x = 0.0;
            let mut status = fmi2OK;
            let kind = rng.below(5) as i32 - 1;
            match rng.below(4) {
                0 => ("fmi2GetRealStatus", (api.fmi2GetRealStatus)(c, kind, &mut x), Expect::Any),
                1 => ("fmi2GetStatus", (api.fmi2GetStatus)(c, kind, &mut status), Expect::Any),
                2 => ("fmi2CancelStep", (api.fmi2CancelStep)(c), Expect::Error),
                _ => ("fmi2GetDirectionalDerivative", (api.fmi2GetDirectionalDerivative)(c, &1, 1, &0, 1, &1.0, &mut x), Expect::Error),
            }
        }
        _ => {
            let names = ["logStatusError", "logStatusWarning", "logNothing"];
            let chosen: Vec<CString> = (0..rng.below(3)).map(|_| CString::new(*rng.pick(&names)).unwrap()).collect();
            let pointers: Vec<fmi2String> = chosen.iter().map(|c| c.as_ptr()).collect();
            let valid = chosen.iter().all(|c| c.to_str().unwrap() != "logNothing");
            // Errors and warnings stay on, so every refused call keeps its line.
            let r = (api.fmi2SetDebugLogging)(c, 1, pointers.len(), pointers.as_ptr());
            ("fmi2SetDebugLogging", r, if valid { Expect::Ok } else { Expect::Error })
        }
    }
}

fn legal(yes: bool) -> Expect {
    if yes { Expect::Ok } else { Expect::Error }
}

#[test]
fn random_call_sequences_keep_every_promise_of_the_c_api() {
    let seconds: f64 = std::env::var("FUZZ_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(8.0);
    let seed: u64 = std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let deadline = Instant::now() + Duration::from_secs_f64(seconds);
    let (api, description) = linked_ship();
    let mut rng = Rng::new(seed);
    let (mut calls, mut sequences) = (0u64, 0u64);
    let mut tally: BTreeMap<(&str, i32), u64> = BTreeMap::new();
    let mut visited: BTreeMap<String, u64> = BTreeMap::new();
    let mut failures = 0u64;
    let fresh = Slave::new(&api, &description, "fresh").serialize().unwrap();
    let watchdog = Watchdog::new(Duration::from_secs(30));
    // Past the deadline the run goes on (up to four times as long) until it has reached
    // every state and seen a step fail, so a slow machine tests as much as a fast one.
    let hard_deadline = Instant::now() + Duration::from_secs_f64(4.0 * seconds);
    let every_state = [State::Instantiated, State::InitializationMode, State::StepComplete, State::Terminated, State::Error];
    let covered = |visited: &BTreeMap<String, u64>, failures: u64| {
        failures > 0 && every_state.iter().all(|state| visited.contains_key(&format!("{state:?}")))
    };
    while Instant::now() < deadline || (!covered(&visited, failures) && Instant::now() < hard_deadline) {
        sequences += 1;
        let mut s = Slave::new(&api, &description, "fuzz");
        let mut o = Oracle { state: State::Instantiated, start: 0.0, stop: None, time: 0.0, tainted: false, explodes: false };
        let mut pool = Pool { states: Vec::new(), buffers: Vec::new() };
        for _ in 0..1 + rng.below(300) {
            let before = s.serialize().unwrap();
            let state_before = o.state;
            watchdog.calling(format!("seed {seed}, sequence {sequences}, a call in {state_before:?}"));
            let (name, status, expect) = unsafe { random_call(&mut rng, &mut s, &mut o, &mut pool, &fresh) };
            watchdog.returned();
            // logCalls may be on (an empty category list switches every category).
            let lines: Vec<_> = s.log.take().into_iter().filter(|l| l.category != "logCalls").collect();
            let context = format!("seed {seed}, sequence {sequences}: {name} in {state_before:?} gave {status:?}; log {lines:?}");
            calls += 1;
            *tally.entry((name, status as i32)).or_default() += 1;
            assert!(matches!(status, fmi2OK | fmi2Discard | fmi2Error), "{context}");
            assert_eq!(lines.len(), usize::from(status != fmi2OK), "{context}");
            match expect {
                Expect::Ok => assert_eq!(status, fmi2OK, "{context}"),
                Expect::Error => assert_eq!(status, fmi2Error, "{context}"),
                Expect::Failure => {
                    assert_eq!((status, actual_state(s.c)), (fmi2Error, State::Error), "{context}");
                    failures += 1;
                }
                Expect::Any => {}
            }
            if status == fmi2OK {
                o.state = match name {
                    "fmi2EnterInitializationMode" => State::InitializationMode,
                    "fmi2ExitInitializationMode" | "fmi2DoStep" => State::StepComplete,
                    "fmi2Terminate" => State::Terminated,
                    _ => o.state,
                };
            } else if actual_state(s.c) == State::Error && state_before != State::Error {
                let may_fail = expect == Expect::Failure || o.tainted;
                assert!(name == "fmi2DoStep" && may_fail, "{context}: only a step of altered physics may fail");
                o.state = State::Error;
            } else {
                assert_eq!(s.serialize().unwrap(), before, "{context}: a refused call changed the instance");
            }
            assert_eq!(actual_state(s.c), o.state, "{context}");
            if name == "fmi2DoStep" && status == fmi2OK {
                for v in s.description.variables.iter().filter(|v| v.access_type() == fmi2_description::BaseType::Real) {
                    assert!(s.get(&v.name).is_finite(), "{context}: {} is not finite", v.name);
                }
            }
            *visited.entry(format!("{:?}", o.state)).or_default() += 1;
        }
        for (mut state, _) in pool.states.drain(..) {
            assert_eq!(unsafe { (s.api.fmi2FreeFMUstate)(s.c, &mut state) }, fmi2OK);
        }
    }
    println!("fuzz: seed {seed}, {seconds} s: {calls} calls in {sequences} sequences ({:.0} calls/s)", calls as f64 / seconds);
    println!("fuzz: states after a call: {visited:?}");
    for ((name, status), count) in &tally {
        println!("fuzz: {name:32} status {status}: {count}");
    }
    // The run tested something: every state of the standard reached, a step that
    // fails as it must, and each main call both accepted and refused.
    for state in every_state {
        assert!(visited.contains_key(&format!("{state:?}")), "the fuzz never reached {state:?}: {visited:?}");
    }
    assert!(failures > 0, "no step was expected to fail (Expect::Failure) and did");
    for name in [
        "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset",
        "fmi2DoStep", "fmi2GetReal", "fmi2GetInteger", "fmi2SetReal", "fmi2SetInteger", "fmi2SetFMUstate",
        "fmi2DeSerializeFMUstate", "fmi2SetDebugLogging",
    ] {
        let ok = tally.get(&(name, fmi2OK as i32)).copied().unwrap_or(0);
        let refused = tally.get(&(name, fmi2Error as i32)).copied().unwrap_or(0);
        let must_refuse = !matches!(name, "fmi2Reset" | "fmi2SetFMUstate");
        assert!(ok > 0 && (refused > 0 || !must_refuse), "{name}: {ok} accepted, {refused} refused");
    }
    println!("fuzz: {failures} steps failed as expected");
}
