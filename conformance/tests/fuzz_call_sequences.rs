//! A seeded fuzz test: random sequences of FMI calls with random, often hostile,
//! arguments through the exported C functions of NomotoShip, FMI 2.0 (`fmi2*`) and FMI
//! 3.0 (`fmi3*`) alike: one sequence generator and one oracle over the [`Target`]
//! below, which says how each call is made through each API. Checked after every call
//! against an oracle written from the standard: the status is OK, Discard or Error
//! (never Fatal, never a crash); an illegal call is refused; every non-OK status logs
//! exactly one line and an OK none; a refused call changes nothing (serialized FMU
//! state compares equal); the state after a successful call is the standard's; a step
//! with valid arguments succeeds with finite outputs; reset gives a fresh instance.
//!
//! Bounded in time: FUZZ_SECONDS per API (default 8 s; CI), FUZZ_SEED (default 1);
//! longer (up to 4 FUZZ_SECONDS) until every state is reached and a step has failed as
//! expected.
//! The end check (issue 14): every FMI state reached, at least one step that must fail
//! (Expect::Failure: wave states set to f64::MAX in calm water) failed into the error
//! state, and each main call both accepted and refused.
//! A longer run: FUZZ_SECONDS=600 cargo test --release -p fmu-conformance --test fuzz_call_sequences -- --nocapture

use fmi2_export::ffi::*;
use fmi2_export::State;
use fmi3_export::ffi::*;
use fmu_conformance::fmu_file::{linked_ship, linked_ship3};
use fmu_conformance::fmu_state;
use fmu_conformance::host::{Host, Status};
use fmu_conformance::rng::Rng;
use fmu_conformance::watchdog::Watchdog;
use fmu_conformance::{Slave, Slave3};
use std::collections::BTreeMap;
use std::ffi::{c_void, CString};
use std::os::raw::c_char;
use std::time::{Duration, Instant};

/// An FMU state pointer of either API (both are `void *`).
type StatePointer = *mut c_void;

/// The calls whose form differs between the two APIs, on top of [`Host`]; each returns
/// the status of the C function it calls.
trait Target: Host {
    fn new(name: &str) -> Self;
    /// The state the linked instance is in (the export layer's own).
    fn actual_state(&self) -> State;
    /// FMI 2.0: fmi2SetupExperiment (Instantiated stays). FMI 3.0:
    /// fmi3EnterInitializationMode with these times (Instantiated -> InitializationMode).
    fn experiment(&mut self, start: f64, stop: Option<f64>) -> Status;
    /// Whether [`Target::experiment`] enters initialization mode.
    const EXPERIMENT_ENTERS: bool;
    /// fmi2EnterInitializationMode; fmi3EnterInitializationMode at `start` to `stop`.
    fn enter(&mut self, start: f64, stop: Option<f64>) -> Status;
    fn get_integers(&self, vrs: &[u32], values: &mut [i32]) -> Status;
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Status;
    fn set_reals_from_null(&mut self, vrs: &[u32]) -> Status;
    /// Calls that must be refused: a Boolean that is neither true nor false, Strings.
    fn refused_call(&mut self, rng: &mut Rng) -> (&'static str, Status);
    /// Calls these FMUs do not support or whose answer depends: (name, status, whether
    /// it must be refused).
    fn other_call(&mut self, rng: &mut Rng) -> (&'static str, Status, bool);
    fn get_state(&mut self, state: &mut StatePointer) -> Status;
    fn set_state(&mut self, state: StatePointer) -> Status;
    fn free_state(&mut self, state: &mut StatePointer) -> Status;
    fn serialize_state(&mut self, state: StatePointer) -> (Status, Vec<u8>);
    fn deserialize_state(&mut self, bytes: &[u8], state: &mut StatePointer) -> Status;
    fn set_debug_logging(&mut self, categories: &[*const c_char]) -> Status;
    /// The category whose lines a refused call writes, which [`Target::set_debug_logging`]
    /// keeps on (FMI 2.0 writes errors whatever is on).
    const ERROR_CATEGORY: Option<&'static str>;
}

impl Target for Slave {
    const EXPERIMENT_ENTERS: bool = false;
    const ERROR_CATEGORY: Option<&'static str> = None;
    fn new(name: &str) -> Self {
        let (api, description) = linked_ship();
        Slave::new(&api, &description, name)
    }
    fn actual_state(&self) -> State {
        unsafe { fmi2_export::abi::component::<fmu_ship::Ship>(self.c).expect("live").instance.state() }
    }
    fn experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        unsafe { (self.api.fmi2SetupExperiment)(self.c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) }.into()
    }
    fn enter(&mut self, _start: f64, _stop: Option<f64>) -> Status {
        unsafe { (self.api.fmi2EnterInitializationMode)(self.c) }.into()
    }
    fn get_integers(&self, vrs: &[u32], values: &mut [i32]) -> Status {
        unsafe { (self.api.fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) }.into()
    }
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        unsafe { (self.api.fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }.into()
    }
    fn set_reals_from_null(&mut self, vrs: &[u32]) -> Status {
        unsafe { (self.api.fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), std::ptr::null()) }.into()
    }
    fn refused_call(&mut self, rng: &mut Rng) -> (&'static str, Status) {
        let (api, c) = (&self.api, self.c);
        let vr = rng.below(3) as u32;
        let b = rng.nasty_integer();
        let mut text: fmi2String = std::ptr::null();
        unsafe {
            match rng.below(3) {
                0 => ("SetBoolean", (api.fmi2SetBoolean)(c, &vr, 1, &b).into()),
                1 => ("GetString", (api.fmi2GetString)(c, &vr, 1, &mut text).into()),
                _ => ("SetString", (api.fmi2SetString)(c, &vr, 1, &text).into()),
            }
        }
    }
    fn other_call(&mut self, rng: &mut Rng) -> (&'static str, Status, bool) {
        let (api, c) = (&self.api, self.c);
        let mut x = 0.0;
        let mut status = fmi2Status::fmi2OK;
        let kind = rng.below(5) as i32 - 1;
        unsafe {
            match rng.below(4) {
                0 => ("GetRealStatus", (api.fmi2GetRealStatus)(c, kind, &mut x).into(), false),
                1 => ("GetStatus", (api.fmi2GetStatus)(c, kind, &mut status).into(), false),
                2 => ("CancelStep", (api.fmi2CancelStep)(c).into(), true),
                _ => ("GetDirectionalDerivative", (api.fmi2GetDirectionalDerivative)(c, &1, 1, &0, 1, &1.0, &mut x).into(), true),
            }
        }
    }
    fn get_state(&mut self, state: &mut StatePointer) -> Status {
        unsafe { (self.api.fmi2GetFMUstate)(self.c, state) }.into()
    }
    fn set_state(&mut self, state: StatePointer) -> Status {
        unsafe { (self.api.fmi2SetFMUstate)(self.c, state) }.into()
    }
    fn free_state(&mut self, state: &mut StatePointer) -> Status {
        unsafe { (self.api.fmi2FreeFMUstate)(self.c, state) }.into()
    }
    fn serialize_state(&mut self, state: StatePointer) -> (Status, Vec<u8>) {
        let mut size = 0;
        let r = unsafe { (self.api.fmi2SerializedFMUstateSize)(self.c, state, &mut size) };
        assert_eq!(r, fmi2Status::fmi2OK);
        let mut bytes = vec![0u8; size];
        let r = unsafe { (self.api.fmi2SerializeFMUstate)(self.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size) };
        (r.into(), bytes)
    }
    fn deserialize_state(&mut self, bytes: &[u8], state: &mut StatePointer) -> Status {
        unsafe { (self.api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), state) }.into()
    }
    fn set_debug_logging(&mut self, categories: &[*const c_char]) -> Status {
        unsafe { (self.api.fmi2SetDebugLogging)(self.c, 1, categories.len(), categories.as_ptr()) }.into()
    }
}

impl Target for Slave3 {
    const EXPERIMENT_ENTERS: bool = true;
    const ERROR_CATEGORY: Option<&'static str> = Some("logStatusError");
    fn new(name: &str) -> Self {
        let (api, description) = linked_ship3();
        Slave3::new(&api, &description, name)
    }
    fn actual_state(&self) -> State {
        unsafe { fmi3_export::abi::component::<fmu_ship::Ship>(self.c).expect("live").instance.state() }
    }
    fn experiment(&mut self, start: f64, stop: Option<f64>) -> Status {
        self.enter(start, stop)
    }
    fn enter(&mut self, start: f64, stop: Option<f64>) -> Status {
        unsafe { (self.api.fmi3EnterInitializationMode)(self.c, 0, 0.0, start, stop.is_some() as u8, stop.unwrap_or(0.0)) }.into()
    }
    fn get_integers(&self, vrs: &[u32], values: &mut [i32]) -> Status {
        unsafe { (self.api.fmi3GetInt32)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), values.len()) }.into()
    }
    fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        unsafe { (self.api.fmi3SetInt32)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }.into()
    }
    fn set_reals_from_null(&mut self, vrs: &[u32]) -> Status {
        unsafe { (self.api.fmi3SetFloat64)(self.c, vrs.as_ptr(), vrs.len(), std::ptr::null(), vrs.len()) }.into()
    }
    fn refused_call(&mut self, rng: &mut Rng) -> (&'static str, Status) {
        use fmu_ship::fmi3_functions as f;
        let vr = rng.below(3) as u32;
        let b = 2 + rng.below(254) as u8;
        let mut text: fmi3String = std::ptr::null();
        let c = self.c;
        unsafe {
            match rng.below(3) {
                0 => ("SetBoolean", (self.api.fmi3SetBoolean)(c, &vr, 1, &b, 1).into()),
                1 => ("GetString", f::fmi3GetString(c, &vr, 1, &mut text, 1).into()),
                _ => ("SetString", f::fmi3SetString(c, &vr, 1, &text, 1).into()),
            }
        }
    }
    fn other_call(&mut self, rng: &mut Rng) -> (&'static str, Status, bool) {
        use fmu_ship::fmi3_functions as f;
        let c = self.c;
        let mut x = 0.0;
        unsafe {
            match rng.below(4) {
                0 => ("EnterEventMode", f::fmi3EnterEventMode(c).into(), true),
                1 => ("EnterStepMode", f::fmi3EnterStepMode(c).into(), true),
                2 => ("GetOutputDerivatives", f::fmi3GetOutputDerivatives(c, &0, 1, &1, &mut x, 1).into(), true),
                _ => ("GetDirectionalDerivative", f::fmi3GetDirectionalDerivative(c, &1, 1, &0, 1, &1.0, 1, &mut x, 1).into(), true),
            }
        }
    }
    fn get_state(&mut self, state: &mut StatePointer) -> Status {
        unsafe { (self.api.fmi3GetFMUState)(self.c, state) }.into()
    }
    fn set_state(&mut self, state: StatePointer) -> Status {
        unsafe { (self.api.fmi3SetFMUState)(self.c, state) }.into()
    }
    fn free_state(&mut self, state: &mut StatePointer) -> Status {
        unsafe { (self.api.fmi3FreeFMUState)(self.c, state) }.into()
    }
    fn serialize_state(&mut self, state: StatePointer) -> (Status, Vec<u8>) {
        let mut size = 0;
        let r = unsafe { (self.api.fmi3SerializedFMUStateSize)(self.c, state, &mut size) };
        assert_eq!(r, fmi3Status::fmi3OK);
        let mut bytes = vec![0u8; size];
        let r = unsafe { (self.api.fmi3SerializeFMUState)(self.c, state, bytes.as_mut_ptr(), size) };
        (r.into(), bytes)
    }
    fn deserialize_state(&mut self, bytes: &[u8], state: &mut StatePointer) -> Status {
        unsafe { (self.api.fmi3DeserializeFMUState)(self.c, bytes.as_ptr(), bytes.len(), state) }.into()
    }
    fn set_debug_logging(&mut self, categories: &[*const c_char]) -> Status {
        unsafe { (self.api.fmi3SetDebugLogging)(self.c, 1, categories.len(), categories.as_ptr()) }.into()
    }
}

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
    states: Vec<(StatePointer, Oracle)>,
    /// (bytes, state, start, stop, time, tainted, explodes) of each serialized state.
    buffers: Vec<(Vec<u8>, State, f64, Option<f64>, f64, bool, bool)>,
}

fn reseal(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 8;
    let sum = bytes[..n].iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3));
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
    bytes
}

fn pick_vr<T: Target>(rng: &mut Rng, s: &T, kind: fmi2_description::BaseType) -> u32 {
    let known: Vec<u32> = s.description().variables.iter().filter(|v| v.access_type() == kind).map(|v| s.vr_of(v)).collect();
    if rng.chance(0.85) && !known.is_empty() {
        *rng.pick(&known)
    } else {
        *rng.pick(&[999, u32::MAX, 50, 32, 43, 10_050, 20_000, 90_000])
    }
}

/// One random call; returns its name, status and what the oracle expects.
fn random_call<T: Target>(rng: &mut Rng, s: &mut T, o: &mut Oracle, pool: &mut Pool, fresh: &[u8]) -> (&'static str, Status, Expect) {
    use fmi2_description::BaseType::*;
    let st = o.state;
    let in_step = matches!(st, State::StepComplete);
    let settable = matches!(st, State::Instantiated | State::InitializationMode | State::StepComplete);
    let n = if rng.chance(0.1) { 0 } else { 1 + rng.below(3) };
    let null = rng.chance(0.05);
    match rng.below(20) {
        0 => {
            let start = if rng.chance(0.8) { rng.uniform(-100.0, 100.0) } else { rng.nasty_real() };
            let stop = rng.chance(0.5).then(|| if rng.chance(0.8) { start + rng.uniform(-1.0, 50.0) } else { rng.nasty_real() });
            let r = s.experiment(start, stop);
            let valid = start.is_finite() && stop.is_none_or(|t| t.is_finite() && t >= start);
            if r == Status::Ok {
                (o.start, o.stop, o.time) = (start, stop, start);
            }
            ("experiment", r, if st != State::Instantiated || !valid { Expect::Error } else { Expect::Ok })
        }
        1 => ("EnterInitializationMode", s.enter(o.start, o.stop), legal(st == State::Instantiated)),
        2 => {
            let r = s.exit_initialization_mode();
            if r == Status::Ok {
                o.time = o.start;
            }
            ("ExitInitializationMode", r, if st == State::InitializationMode { Expect::Any } else { Expect::Error })
        }
        3 => ("Terminate", s.terminate(), legal(in_step)),
        4 => {
            let r = s.reset();
            if r == Status::Ok {
                *o = Oracle { state: State::Instantiated, start: 0.0, stop: None, time: 0.0, tainted: false, explodes: false };
                assert_eq!(s.serialize().unwrap(), fresh, "reset is not a fresh instance");
            }
            ("Reset", r, Expect::Ok)
        }
        5..=8 => {
            let valid_time = rng.chance(0.9);
            let t = if valid_time { o.time } else { o.time + rng.nasty_real() };
            let h = if rng.chance(0.85) { *rng.pick(&[0.01, 0.1, 0.5, 1.0, 0.03]) * (1 + rng.below(5)) as f64 } else { rng.nasty_real() };
            // Long legal steps cost their internal steps: keep them rare and short.
            let h = if h > 100.0 && h < 1e12 && rng.chance(0.99) { h % 100.0 } else { h };
            let r = s.do_step(t, h);
            let fits = o.stop.is_none_or(|stop| t + h <= stop + fmi2_export::time_tolerance(stop, o.start));
            // (A start near -f64::MAX and a time near f64::MAX make the tolerance
            // infinite: a non-finite point is refused all the same.)
            let valid = h.is_finite() && h > 0.0 && t.is_finite() && (t - o.time).abs() <= fmi2_export::time_tolerance(o.time, o.start) && fits;
            if r == Status::Ok {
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
            ("DoStep", r, expect)
        }
        9 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Real)).collect();
            let mut out = vec![0.0; n];
            let r = s.get_reals(Some(&vrs), if null { None } else { Some(&mut out) });
            ("GetReal", r, if st == State::Instantiated && n > 0 { Expect::Error } else { Expect::Any })
        }
        10 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Integer)).collect();
            let mut out = vec![0; n];
            ("GetInteger", s.get_integers(&vrs, &mut out), if st == State::Instantiated { Expect::Error } else { Expect::Any })
        }
        11 | 12 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Real)).collect();
            let values: Vec<f64> = (0..n).map(|_| if rng.chance(0.5) { rng.uniform(0.0, 1.0) } else { rng.nasty_real() }).collect();
            let r = if null { s.set_reals_from_null(&vrs) } else { s.set_reals(&vrs, &values) };
            ("SetReal", r, if settable { Expect::Any } else { Expect::Error })
        }
        13 => {
            let vrs: Vec<u32> = (0..n).map(|_| pick_vr(rng, s, Integer)).collect();
            let values: Vec<i32> = (0..n).map(|_| rng.nasty_integer()).collect();
            ("SetInteger", s.set_integers(&vrs, &values), if settable { Expect::Any } else { Expect::Error })
        }
        14 => {
            let (name, r) = s.refused_call(rng);
            (name, r, Expect::Error)
        }
        15 => {
            let mut state: StatePointer = std::ptr::null_mut();
            let r = s.get_state(&mut state);
            if r == Status::Ok {
                pool.states.push((state, Oracle { ..*o }));
            }
            ("GetFMUState", r, Expect::Ok)
        }
        16 if !pool.states.is_empty() => {
            let i = rng.below(pool.states.len());
            match rng.below(3) {
                0 => {
                    let r = s.set_state(pool.states[i].0);
                    if r == Status::Ok {
                        *o = Oracle { ..pool.states[i].1 };
                    }
                    ("SetFMUState", r, Expect::Ok)
                }
                1 => {
                    let (mut state, _) = pool.states.swap_remove(i);
                    let r = s.free_state(&mut state);
                    assert!(state.is_null());
                    ("FreeFMUState", r, Expect::Ok)
                }
                _ => {
                    let (r, bytes) = s.serialize_state(pool.states[i].0);
                    let o2 = &pool.states[i].1;
                    pool.buffers.push((bytes, o2.state, o2.start, o2.stop, o2.time, o2.tainted, o2.explodes));
                    ("SerializeFMUState", r, Expect::Ok)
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
            let mut state: StatePointer = std::ptr::null_mut();
            let r = s.deserialize_state(&bytes, &mut state);
            if r == Status::Ok {
                pool.states.push((state, Oracle { state: bstate, start, stop, time, tainted: tainted || o.tainted, explodes: explodes && !o.tainted }));
            } else {
                assert!(state.is_null());
            }
            ("DeserializeFMUState", r, expect)
        }
        18 => {
            let (name, r, refused) = s.other_call(rng);
            (name, r, if refused { Expect::Error } else { Expect::Any })
        }
        _ => {
            let names = ["logStatusError", "logStatusWarning", "logNothing"];
            let mut chosen: Vec<CString> = (0..rng.below(3)).map(|_| CString::new(*rng.pick(&names)).unwrap()).collect();
            // Errors stay on, so every refused call keeps its line.
            chosen.extend(T::ERROR_CATEGORY.map(|c| CString::new(c).unwrap()));
            let pointers: Vec<*const c_char> = chosen.iter().map(|c| c.as_ptr()).collect();
            let valid = chosen.iter().all(|c| c.to_str().unwrap() != "logNothing");
            let r = s.set_debug_logging(&pointers);
            ("SetDebugLogging", r, if valid { Expect::Ok } else { Expect::Error })
        }
    }
}

fn legal(yes: bool) -> Expect {
    if yes { Expect::Ok } else { Expect::Error }
}

#[test]
fn random_call_sequences_keep_every_promise_of_the_fmi_2_c_api() {
    fuzz::<Slave>();
}

#[test]
fn random_call_sequences_keep_every_promise_of_the_fmi_3_c_api() {
    fuzz::<Slave3>();
}

fn fuzz<T: Target>() {
    let seconds: f64 = std::env::var("FUZZ_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(8.0);
    let seed: u64 = std::env::var("FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let deadline = Instant::now() + Duration::from_secs_f64(seconds);
    let mut rng = Rng::new(seed);
    let (mut calls, mut sequences) = (0u64, 0u64);
    let mut tally: BTreeMap<(&str, Status), u64> = BTreeMap::new();
    let mut visited: BTreeMap<String, u64> = BTreeMap::new();
    let mut failures = 0u64;
    let fresh = T::new("fresh").serialize().unwrap();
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
        let mut s = T::new("fuzz");
        let mut o = Oracle { state: State::Instantiated, start: 0.0, stop: None, time: 0.0, tainted: false, explodes: false };
        let mut pool = Pool { states: Vec::new(), buffers: Vec::new() };
        for _ in 0..1 + rng.below(300) {
            let before = s.serialize().unwrap();
            let state_before = o.state;
            watchdog.calling(format!("seed {seed}, sequence {sequences}, a call in {state_before:?}"));
            let (name, status, expect) = random_call(&mut rng, &mut s, &mut o, &mut pool, &fresh);
            watchdog.returned();
            // logCalls may be on (an empty category list switches every category); take_log skips it.
            let lines = s.take_log();
            let context = format!("{} fuzz, seed {seed}, sequence {sequences}: {name} in {state_before:?} gave {status:?}; log {lines:?}", s.abi());
            calls += 1;
            *tally.entry((name, status)).or_default() += 1;
            assert!(matches!(status, Status::Ok | Status::Discard | Status::Error), "{context}");
            assert_eq!(lines.len(), usize::from(status != Status::Ok), "{context}");
            match expect {
                Expect::Ok => assert_eq!(status, Status::Ok, "{context}"),
                Expect::Error => assert_eq!(status, Status::Error, "{context}"),
                Expect::Failure => {
                    assert_eq!((status, s.actual_state()), (Status::Error, State::Error), "{context}");
                    failures += 1;
                }
                Expect::Any => {}
            }
            if status == Status::Ok {
                o.state = match name {
                    "experiment" if T::EXPERIMENT_ENTERS => State::InitializationMode,
                    "EnterInitializationMode" => State::InitializationMode,
                    "ExitInitializationMode" | "DoStep" => State::StepComplete,
                    "Terminate" => State::Terminated,
                    _ => o.state,
                };
            } else if s.actual_state() == State::Error && state_before != State::Error {
                let may_fail = expect == Expect::Failure || o.tainted;
                assert!(name == "DoStep" && may_fail, "{context}: only a step of altered physics may fail");
                o.state = State::Error;
            } else {
                assert_eq!(s.serialize().unwrap(), before, "{context}: a refused call changed the instance");
            }
            assert_eq!(s.actual_state(), o.state, "{context}");
            if name == "DoStep" && status == Status::Ok {
                for v in s.description().variables.iter().filter(|v| v.access_type() == fmi2_description::BaseType::Real) {
                    assert!(s.get(&v.name).is_finite(), "{context}: {} is not finite", v.name);
                }
            }
            *visited.entry(format!("{:?}", o.state)).or_default() += 1;
        }
        for (mut state, _) in pool.states.drain(..) {
            assert_eq!(s.free_state(&mut state), Status::Ok);
        }
    }
    let abi = T::new("name").abi();
    println!("{abi} fuzz: seed {seed}, {seconds} s: {calls} calls in {sequences} sequences ({:.0} calls/s)", calls as f64 / seconds);
    println!("{abi} fuzz: states after a call: {visited:?}");
    for ((name, status), count) in &tally {
        println!("{abi} fuzz: {name:32} {status:?}: {count}");
    }
    // The run tested something: every state of the standard reached, a step that
    // fails as it must, and each main call both accepted and refused.
    for state in every_state {
        assert!(visited.contains_key(&format!("{state:?}")), "the fuzz never reached {state:?}: {visited:?}");
    }
    assert!(failures > 0, "no step was expected to fail (Expect::Failure) and did");
    for name in [
        "experiment", "EnterInitializationMode", "ExitInitializationMode", "Terminate", "Reset", "DoStep", "GetReal",
        "GetInteger", "SetReal", "SetInteger", "SetFMUState", "DeserializeFMUState", "SetDebugLogging",
    ] {
        let ok = tally.get(&(name, Status::Ok)).copied().unwrap_or(0);
        let refused = tally.get(&(name, Status::Error)).copied().unwrap_or(0);
        let must_refuse = !matches!(name, "Reset" | "SetFMUState");
        assert!(ok > 0 && (refused > 0 || !must_refuse), "{abi} {name}: {ok} accepted, {refused} refused");
    }
    println!("{abi} fuzz: {failures} steps failed as expected");
}
