//! The export layer through its C functions, with a small test model: the state
//! machine, argument checks that change nothing, logging, FMU state, panics.

mod common;

use common::*;
use fmi2_export::abi;
use fmi2_export::ffi::*;
use std::ffi::CString;

type C = Counter;

#[test]
fn a_full_life_cycle_steps_and_reads_values() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    assert_eq!(get_real(c, 1), 0.5, "y starts at offset");
    ok(set_real(c, 0, 3.0));
    unsafe {
        ok(abi::do_step::<C>(c, 0.0, 0.5, 1));
        ok(abi::do_step::<C>(c, 0.5, 0.25, 1));
    }
    assert!((get_real(c, 1) - (0.5 + 2.0 * 3.0 * 0.75)).abs() < 1e-12);
    let mut steps = 0;
    unsafe {
        ok(abi::get_integer::<C>(c, &1, 1, &mut steps));
        assert_eq!(steps, 2);
        let mut time = 0.0;
        ok(abi::get_real_status::<C>(c, fmi2LastSuccessfulTime, &mut time));
        assert_eq!(time, 0.75);
        ok(abi::terminate::<C>(c));
        abi::free_instance::<C>(c);
    }
    assert!(log.errors().is_empty(), "{:?}", log.errors());
}

#[test]
fn instantiate_checks_guid_and_type_and_logs_why() {
    let log = Log::default();
    let f = callbacks(&log);
    let name = CString::new("x").unwrap();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let c = unsafe { abi::instantiate::<C>(name.as_ptr(), fmi2CoSimulation, wrong.as_ptr(), std::ptr::null(), &f, 0, 0) };
    assert!(c.is_null());
    assert!(log.errors()[0].contains("does not match"), "{:?}", log.errors());
    log.clear();
    let c = unsafe { abi::instantiate::<C>(name.as_ptr(), fmi2ModelExchange, guid().as_ptr(), std::ptr::null(), &f, 0, 0) };
    assert!(c.is_null());
    assert!(log.errors()[0].contains("Model Exchange"));
    let resources = CString::new("file:///tmp/some%20where/resources").unwrap();
    let c = unsafe { abi::instantiate::<C>(name.as_ptr(), fmi2CoSimulation, guid().as_ptr(), resources.as_ptr(), &f, 0, 0) };
    assert!(!c.is_null());
    unsafe { abi::free_instance::<C>(c) };
    assert!(unsafe { abi::instantiate::<C>(name.as_ptr(), fmi2CoSimulation, guid().as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) }.is_null());
}

#[test]
fn illegal_calls_in_a_state_are_refused_and_logged() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = instantiate(&f);
    unsafe {
        assert_eq!(abi::do_step::<C>(c, 0.0, 0.1, 1), fmi2Status::fmi2Error);
        assert_eq!(abi::exit_initialization_mode::<C>(c), fmi2Status::fmi2Error);
        assert_eq!(abi::terminate::<C>(c), fmi2Status::fmi2Error);
        let mut y = 0.0;
        assert_eq!(abi::get_real::<C>(c, &1, 1, &mut y), fmi2Status::fmi2Error);
        let errors = log.errors();
        assert_eq!(errors.len(), 4);
        assert!(errors[0].contains("fmi2DoStep is not allowed in the instantiated state"), "{errors:?}");
        // The instance still works.
        ok(abi::enter_initialization_mode::<C>(c));
        assert_eq!(abi::setup_experiment::<C>(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2Error);
        ok(abi::exit_initialization_mode::<C>(c));
        ok(abi::do_step::<C>(c, 0.0, 0.1, 1));
        ok(abi::terminate::<C>(c));
        assert_eq!(abi::do_step::<C>(c, 0.1, 0.1, 1), fmi2Status::fmi2Error);
        assert_eq!(set_real(c, 0, 1.0), fmi2Status::fmi2Error);
        ok(abi::reset::<C>(c));
        assert_eq!(abi::cancel_step::<C>(c), fmi2Status::fmi2Error);
        abi::free_instance::<C>(c);
    }
}

#[test]
fn bad_values_are_refused_naming_the_variable_and_nothing_changes() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = instantiate(&f);
    unsafe {
        // The second value is out of range: the first must not be applied either.
        let refs = [0u32, 2];
        let values = [7.0, 11.0];
        assert_eq!(abi::set_real::<C>(c, refs.as_ptr(), 2, values.as_ptr()), fmi2Status::fmi2Error);
        assert!(log.errors()[0].contains("'gain' must be <= 10"), "{:?}", log.errors());
        assert_eq!(set_real(c, 2, f64::NAN), fmi2Status::fmi2Error);
        assert!(log.errors()[1].contains("'gain' must be a finite number"));
        assert_eq!(set_real(c, 2, 0.0), fmi2Status::fmi2Error);
        assert!(log.errors()[2].contains("'gain' must be > 0"), "{:?}", log.errors());
        assert_eq!(set_real(c, 99, 1.0), fmi2Status::fmi2Error);
        assert!(log.errors()[3].contains("value reference 99 is not a Real variable"));
        assert_eq!(set_real(c, 1, 1.0), fmi2Status::fmi2Error);
        assert!(log.errors()[4].contains("'y' is an output"));
        let bad_mode = 1;
        assert_eq!(abi::set_integer::<C>(c, &0, 1, &bad_mode), fmi2Status::fmi2Error);
        assert!(log.errors()[5].contains("'mode' 1 is not one of the enumeration items"));
        assert_eq!(abi::set_real::<C>(c, std::ptr::null(), 1, values.as_ptr()), fmi2Status::fmi2Error);
        assert!(log.errors()[6].contains("vr is NULL"));
        let two = 2;
        assert_eq!(abi::set_boolean::<C>(c, &0, 1, &two), fmi2Status::fmi2Error);
        ok(abi::enter_initialization_mode::<C>(c));
        assert_eq!(get_real(c, 0), 1.0, "u kept its start value");
        assert_eq!(get_real(c, 2), 2.0, "gain kept its start value");
        // In initialization mode outputs follow the parameters set.
        ok(set_real(c, 3, 4.0));
        assert_eq!(get_real(c, 1), 4.0);
        assert_eq!(get_real(c, 4), 4.0, "calculated parameter 2 * gain");
        ok(abi::exit_initialization_mode::<C>(c));
        // Fixed parameter after initialization; tunable is fine.
        assert_eq!(set_real(c, 3, 1.0), fmi2Status::fmi2Error);
        assert!(log.errors().last().unwrap().contains("'offset' is a fixed parameter"));
        ok(set_real(c, 2, 5.0));
        abi::free_instance::<C>(c);
    }
}

#[test]
fn do_step_checks_its_arguments_and_the_stop_time() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        for (t, h) in [(0.0, 0.0), (0.0, -1.0), (0.0, f64::NAN), (0.3, 0.1), (f64::INFINITY, 0.1), (0.0, 10.5)] {
            assert_eq!(abi::do_step::<C>(c, t, h, 1), fmi2Status::fmi2Error, "t={t} h={h}");
        }
        assert_eq!(log.errors().len(), 6);
        assert!(log.errors()[3].contains("not the current time"));
        assert!(log.errors()[5].contains("stopTime"));
        // Rounding drift of a master is tolerated; the instance still works.
        let mut t = 0.0;
        for _ in 0..100 {
            ok(abi::do_step::<C>(c, t, 0.1, 1));
            t += 0.1;
        }
        assert_eq!(abi::do_step::<C>(c, t, 0.1, 1), fmi2Status::fmi2Error, "past the stop time 10");
        abi::free_instance::<C>(c);
    }
}

/// A step may end on the stop time or within the communication-point tolerance past
/// it (four ulp, a master's rounding), not beyond, and the FMU state there round-trips
/// through its serialization; a stop time equal to the start time is an experiment of
/// no length.
#[test]
fn a_step_may_end_on_the_stop_time_and_within_its_tolerance() {
    let log = Log::default();
    let f = callbacks(&log);
    // The ulp of 10 from its bit pattern, independent of the layer.
    let ulp = f64::from_bits(10f64.to_bits() + 1) - 10.0;
    unsafe {
        for (step, accepted) in [(10.0, true), (10.0 + 4.0 * ulp, true), (10.0 + 5.0 * ulp, false)] {
            let c = ready(&f);
            let status = abi::do_step::<C>(c, 0.0, step, 1);
            assert_eq!(status == fmi2Status::fmi2OK, accepted, "a step of 10 + {} ulp", (step - 10.0) / ulp);
            if accepted {
                saved_and_restored(c);
            }
            abi::free_instance::<C>(c);
        }
        let c = instantiate(&f);
        ok(abi::setup_experiment::<C>(c, 0, 0.0, 2.0, 1, 2.0));
        abi::free_instance::<C>(c);
    }
    assert_eq!(log.errors().len(), 1, "{:?}", log.errors());
    assert!(log.errors()[0].contains("stopTime"));
}

/// A step whose output overflows fails: fmi2Error, a log line naming the output,
/// and the error state (here y' = gain u with u = 1e300 and gain 10 over 1e9 s).
#[test]
fn a_step_that_gives_a_non_finite_output_fails_naming_it() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = initialized_at(&f, 0.0, &[(2, 10.0), (0, 1e300)]);
    unsafe {
        ok(abi::do_step::<C>(c, 0.0, 1e7, 1));
        assert!(get_real(c, 1).is_finite());
        assert_eq!(abi::do_step::<C>(c, 1e7, 1e9, 1), fmi2Status::fmi2Error);
        let errors = log.errors();
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert!(errors[0].contains("gave a non-finite value of 'y'"), "{}", errors[0]);
        assert_eq!(abi::component::<C>(c).unwrap().instance.state(), fmi2_export::State::Error);
        abi::free_instance::<C>(c);
    }
}

#[test]
fn a_panic_in_the_model_becomes_an_error_not_an_abort() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        ok(abi::set_boolean::<C>(c, &0, 1, &fmi2True));
        assert_eq!(abi::do_step::<C>(c, 0.0, 0.1, 1), fmi2Status::fmi2Error);
        assert!(log.errors()[0].contains("internal error"), "{:?}", log.errors());
        assert!(log.errors()[0].contains("explode was set"));
        assert_eq!(abi::do_step::<C>(c, 0.0, 0.1, 1), fmi2Status::fmi2Error, "error state");
        get_real(c, 1);
        ok(abi::reset::<C>(c));
        ok(abi::enter_initialization_mode::<C>(c));
        ok(abi::exit_initialization_mode::<C>(c));
        ok(abi::do_step::<C>(c, 0.0, 0.1, 1));
        abi::free_instance::<C>(c);
    }
}

#[test]
fn debug_logging_follows_the_declared_categories() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        ok(abi::do_step::<C>(c, 0.0, 0.1, 1));
        assert!(log.lines().is_empty(), "no call tracing without loggingOn");
        let calls = CString::new("logCalls").unwrap();
        ok(abi::set_debug_logging::<C>(c, 1, 1, &calls.as_ptr()));
        ok(abi::do_step::<C>(c, 0.1, 0.1, 1));
        let lines = log.lines();
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].0, "counter");
        assert_eq!(lines[0].2, "logCalls");
        let unknown = CString::new("logEverything").unwrap();
        assert_eq!(abi::set_debug_logging::<C>(c, 1, 1, &unknown.as_ptr()), fmi2Status::fmi2Error);
        assert!(log.errors()[0].contains("unknown log category 'logEverything'"));
        ok(abi::set_debug_logging::<C>(c, 0, 0, std::ptr::null()));
        log.clear();
        assert_eq!(abi::do_step::<C>(c, 0.0, 0.1, 1), fmi2Status::fmi2Error);
        assert!(log.lines().is_empty(), "all categories off");
        abi::free_instance::<C>(c);
    }
}

#[test]
fn fmu_state_round_trips_and_refuses_bad_buffers() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        ok(abi::do_step::<C>(c, 0.0, 1.0, 1));
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<C>(c, &mut state));
        let y1 = get_real(c, 1);
        ok(abi::do_step::<C>(c, 1.0, 1.0, 1));
        let y2 = get_real(c, 1);
        ok(abi::set_fmu_state::<C>(c, state));
        assert_eq!(get_real(c, 1), y1);
        ok(abi::do_step::<C>(c, 1.0, 1.0, 1));
        assert_eq!(get_real(c, 1), y2);

        let mut size = 0;
        ok(abi::serialized_fmu_state_size::<C>(c, state, &mut size));
        let mut bytes = vec![0 as fmi2Byte; size];
        ok(abi::serialize_fmu_state::<C>(c, state, bytes.as_mut_ptr(), size));
        let mut restored: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::de_serialize_fmu_state::<C>(c, bytes.as_ptr(), size, &mut restored));
        ok(abi::set_fmu_state::<C>(c, restored));
        assert_eq!(get_real(c, 1), y1);

        let mut scratch: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(abi::de_serialize_fmu_state::<C>(c, bytes.as_ptr(), size - 3, &mut scratch), fmi2Status::fmi2Error);
        let mut corrupt = bytes.clone();
        corrupt[size / 2] ^= 0x10;
        assert_eq!(abi::de_serialize_fmu_state::<C>(c, corrupt.as_ptr(), size, &mut scratch), fmi2Status::fmi2Error);
        let mut older = bytes.clone();
        older[8] = 0;
        assert_eq!(abi::de_serialize_fmu_state::<C>(c, older.as_ptr(), size, &mut scratch), fmi2Status::fmi2Error);
        assert!(scratch.is_null());
        let errors = log.errors();
        assert!(errors[0].contains("truncated"), "{errors:?}");
        assert!(errors[1].contains("checksum"), "{errors:?}");
        assert!(errors[2].contains("format version 0"), "{errors:?}");
        let garbage = [7u64; 4];
        assert_eq!(abi::set_fmu_state::<C>(c, garbage.as_ptr() as fmi2FMUstate), fmi2Status::fmi2Error);

        ok(abi::free_fmu_state::<C>(c, &mut state));
        assert!(state.is_null());
        ok(abi::free_fmu_state::<C>(c, &mut restored));
        abi::free_instance::<C>(c);
    }
}

#[test]
fn reset_returns_to_the_start_values() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        ok(set_real(c, 2, 9.0));
        ok(abi::do_step::<C>(c, 0.0, 1.0, 1));
        ok(abi::reset::<C>(c));
        ok(abi::enter_initialization_mode::<C>(c));
        assert_eq!(get_real(c, 2), 2.0);
        assert_eq!(get_real(c, 1), 0.5);
        abi::free_instance::<C>(c);
    }
}

#[test]
fn instances_in_threads_are_independent() {
    let results: Vec<f64> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..8)
            .map(|k| {
                scope.spawn(move || {
                    let log = Log::default();
                    let f = callbacks(&log);
                    let c = ready(&f);
                    ok(set_real(c, 0, k as f64));
                    let mut t = 0.0;
                    for _ in 0..1000 {
                        ok(unsafe { abi::do_step::<C>(c, t, 0.01, 1) });
                        t += 0.01;
                    }
                    let y = get_real(c, 1);
                    unsafe { abi::free_instance::<C>(c) };
                    y
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, y) in results.iter().enumerate() {
        assert!((y - (0.5 + 2.0 * k as f64 * 10.0)).abs() < 1e-9, "instance {k}: {y}");
    }
}

#[test]
fn null_and_foreign_components_are_refused() {
    unsafe {
        assert_eq!(abi::do_step::<C>(std::ptr::null_mut(), 0.0, 0.1, 1), fmi2Status::fmi2Error);
        let mut junk = [0u64; 16];
        assert_eq!(abi::terminate::<C>(junk.as_mut_ptr() as fmi2Component), fmi2Status::fmi2Error);
        abi::free_instance::<C>(std::ptr::null_mut());
    }
}

#[test]
fn fmu_states_belong_to_their_instance_and_go_with_it() {
    let log = Log::default();
    let f = callbacks(&log);
    let a = ready(&f);
    let b = ready(&f);
    unsafe {
        let outstanding = |c| abi::component::<C>(c).unwrap().instance.outstanding_fmu_states();
        assert_eq!(outstanding(a), 0);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<C>(a, &mut state));
        let mut second: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<C>(a, &mut second));
        assert_eq!((outstanding(a), outstanding(b)), (2, 0));
        assert_eq!(abi::set_fmu_state::<C>(b, state), fmi2Status::fmi2Error);
        assert!(log.errors()[0].contains("not a live FMU state of this instance"), "{:?}", log.errors());
        let mut freed = second;
        ok(abi::free_fmu_state::<C>(a, &mut freed));
        assert_eq!(abi::set_fmu_state::<C>(a, second), fmi2Status::fmi2Error, "freed");
        ok(abi::set_fmu_state::<C>(a, state));
        assert_eq!(outstanding(a), 1);
        // The importer never frees `state`: fmi2FreeInstance does (valgrind sees no leak).
        abi::free_instance::<C>(a);
        abi::free_instance::<C>(b);
    }
}

/// Every FMU state of an instance is its own: 100 taken at 100 communication points
/// have 100 handles, and each brings back its own time and output.
#[test]
fn each_fmu_state_has_its_own_handle_and_content() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        let mut states = Vec::new();
        for _ in 0..100 {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            ok(abi::get_fmu_state::<C>(c, &mut state));
            let time = abi::component::<C>(c).unwrap().instance.time();
            states.push((state, time, get_real(c, 1)));
            ok(abi::do_step::<C>(c, time, 0.05, 1));
        }
        let handles: std::collections::HashSet<usize> = states.iter().map(|s| s.0 as usize).collect();
        assert_eq!(handles.len(), 100);
        assert_eq!(abi::component::<C>(c).unwrap().instance.outstanding_fmu_states(), 100);
        for &(state, time, y) in states.iter().rev() {
            ok(abi::set_fmu_state::<C>(c, state));
            assert_eq!(abi::component::<C>(c).unwrap().instance.time(), time);
            assert_eq!(get_real(c, 1), y);
        }
        abi::free_instance::<C>(c);
    }
}

#[test]
fn a_freed_fmu_state_stays_refused_even_when_its_memory_is_reused() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        let mut first: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<C>(c, &mut first));
        let stale = first;
        ok(abi::free_fmu_state::<C>(c, &mut first));
        // The allocator may well give the next state the same memory: the handle differs.
        let mut second: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<C>(c, &mut second));
        assert_ne!(second, stale);
        assert_eq!(abi::set_fmu_state::<C>(c, stale), fmi2Status::fmi2Error);
        ok(abi::set_fmu_state::<C>(c, second));
        ok(abi::free_fmu_state::<C>(c, &mut second));
        abi::free_instance::<C>(c);
    }
}

/// In initialization mode with parameters that break a rule across them (offset >
/// 10 gain), the host reads back everything it set and every value that does not need
/// initialization; only what initialization computes is refused, saying why, and the
/// instance stays as it was. Once the host fixes the rule, everything reads.
#[test]
fn inconsistent_parameters_in_initialization_mode_still_read_back() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = instantiate(&f);
    unsafe {
        ok(abi::enter_initialization_mode::<C>(c));
        ok(set_real(c, 3, 50.0));
        ok(set_real(c, 0, 4.0));
        ok(abi::set_integer::<C>(c, &0, 1, &0));
        assert_eq!(get_real(c, 3), 50.0, "offset, as set");
        assert_eq!(get_real(c, 2), 2.0, "gain, its start value");
        assert_eq!(get_real(c, 0), 4.0, "u, as set");
        assert_eq!(get_real(c, 4), 4.0, "doubleGain does not need initialization");
        let mut mode = -1;
        ok(abi::get_integer::<C>(c, &0, 1, &mut mode));
        assert_eq!(mode, 0);
        let mut explode = 7;
        ok(abi::get_boolean::<C>(c, &0, 1, &mut explode));
        assert_eq!(explode, fmi2False);
        assert!(log.lines().is_empty(), "{:?}", log.lines());

        let mut y = f64::NAN;
        assert_eq!(abi::get_real::<C>(c, &1, 1, &mut y), fmi2Status::fmi2Error);
        let errors = log.errors();
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert!(errors[0].contains("'y' cannot be computed"), "{errors:?}");
        assert!(errors[0].contains("offset 50 must not exceed 10 gain = 20"), "{errors:?}");
        let mut steps = -1;
        assert_eq!(abi::get_integer::<C>(c, &1, 1, &mut steps), fmi2Status::fmi2Error, "steps is computed");
        assert_eq!(abi::component::<C>(c).unwrap().instance.state(), fmi2_export::State::InitializationMode);

        ok(set_real(c, 2, 5.0));
        assert_eq!(get_real(c, 1), 50.0, "y once the rule holds");
        ok(abi::exit_initialization_mode::<C>(c));
        abi::free_instance::<C>(c);
    }
}

/// A serialized state edited and re-sealed (the checksum is no secret) is accepted
/// only when its content passes every rule the normal path keeps; otherwise
/// fmi2DeSerializeFMUstate refuses it with one log line saying which rule, and the
/// instance is left exactly as it was.
#[test]
fn a_resealed_state_with_edited_content_must_keep_every_rule() {
    use serde_json::json;
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        ok(abi::do_step::<C>(c, 0.0, 1.0, 1));
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<C>(c, &mut state));
        let bytes = serialize(c, state);
        let untouched = resealed(&bytes, |_| {});
        let mut copy: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::de_serialize_fmu_state::<C>(c, untouched.as_ptr() as *const fmi2Byte, untouched.len(), &mut copy));
        ok(abi::free_fmu_state::<C>(c, &mut copy));

        type Edit = fn(&mut serde_json::Value);
        let forged: [(Edit, &str); 14] = [
            (|j| j["model"]["offset"] = json!(1234.5), "the model cannot be rebuilt from it (a model whose own computation panics"),
            (|j| j["state"] = json!("Fatal"), "the FMI state 'fatal'"),
            (|j| j["state"] = json!("StepFailed"), "the FMI state 'step failed'"),
            (|j| j["time"] = json!(-1.0), "time -1 is not a communication point"),
            (|j| j["time"] = json!(10.5), "time 10.5 is not a communication point"),
            (|j| j["state"] = json!("InitializationMode"), "time 1 is not a communication point"),
            (|j| j["experiment"]["stop_time"] = json!(-5.0), "stopTime must be finite and >= startTime"),
            (|j| j["experiment"]["start_time"] = json!(2.0), "time 1 is not a communication point"),
            (|j| j["model"]["gain"] = json!(11.0), "'gain' must be <= 10"),
            (|j| j["model"]["gain"] = json!(-2.0), "'gain' must be >= 0"),
            (|j| j["model"]["gain"] = json!(0.0), "gain must be > 0"),
            (|j| j["model"]["mode"] = json!(1), "'mode' 1 is not one of the enumeration items"),
            (|j| j["model"]["steps"] = json!(-3), "steps -3 cannot be reached"),
            (
                |j| {
                    j["state"] = json!("Instantiated");
                    j["time"] = json!(0.0);
                    j["drift"] = json!(0.5);
                },
                "the drift 0.5 s of the communication points must be 0 before initialization",
            ),
        ];
        let instance_before = serialize(c, state);
        for (edit, rule) in forged {
            log.clear();
            let edited = resealed(&bytes, edit);
            let mut restored: fmi2FMUstate = std::ptr::null_mut();
            let status = abi::de_serialize_fmu_state::<C>(c, edited.as_ptr() as *const fmi2Byte, edited.len(), &mut restored);
            let errors = log.errors();
            assert_eq!(status, fmi2Status::fmi2Error, "{rule}: {errors:?}");
            assert!(restored.is_null());
            assert_eq!(errors.len(), 1, "{errors:?}");
            assert!(errors[0].contains("its content breaks a rule") && errors[0].contains(rule), "{rule}: {errors:?}");
        }
        let mut now: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::get_fmu_state::<C>(c, &mut now));
        assert_eq!(serialize(c, now), instance_before, "a refused state changed the instance");
        ok(abi::do_step::<C>(c, 1.0, 1.0, 1));

        // An edit that keeps every rule is a state the FMU could be in: accepted.
        let edited = resealed(&bytes, |j| j["model"]["y"] = json!(-4.25));
        let mut restored: fmi2FMUstate = std::ptr::null_mut();
        ok(abi::de_serialize_fmu_state::<C>(c, edited.as_ptr() as *const fmi2Byte, edited.len(), &mut restored));
        ok(abi::set_fmu_state::<C>(c, restored));
        assert_eq!(get_real(c, 1), -4.25);
        for mut s in [state, copy, now, restored] {
            let _ = abi::free_fmu_state::<C>(c, &mut s);
        }
        abi::free_instance::<C>(c);
    }
}

/// A master that adds up 0.1 s steps from 1.7e9 s: its points drift 0.01 s from the
/// sum of the step sizes in 104,859 steps (each accepted), and the state it then saves
/// carries that drift, so a model with a clock of its own restores it; an edited drift
/// is refused by that model's rule.
#[test]
fn a_state_saved_by_an_adding_master_far_from_zero_restores() {
    use serde_json::json;
    let log = Log::default();
    let f = callbacks(&log);
    let c = initialized_at(&f, 1.7e9, &[(2, 1.0)]);
    unsafe {
        let mut t = 1.7e9;
        for _ in 0..104_859 {
            ok(abi::do_step::<C>(c, t, 0.1, 1));
            t += 0.1;
        }
        assert!((t - (1.7e9 + 104_859.0 * 0.1)).abs() > 1e-3, "the premise: the points drift");
        let bytes = saved_and_restored(c);
        ok(abi::do_step::<C>(c, t, 0.1, 1));
        let edited = resealed(&bytes, |j| j["drift"] = json!(0.0));
        let mut refused: fmi2FMUstate = std::ptr::null_mut();
        let status = abi::de_serialize_fmu_state::<C>(c, edited.as_ptr() as *const fmi2Byte, edited.len(), &mut refused);
        assert_eq!(status, fmi2Status::fmi2Error);
        assert!(log.errors()[0].contains("is not 10485."), "{:?}", log.errors());
        abi::free_instance::<C>(c);
    }
}

/// FMI 2.0 message syntax: '#' starts a variable reference, so every '#' of the
/// importer's text (here a GUID and log categories) reaches the logger as '##', also
/// where it looks like a reference: `#r0#` from outside is no `rudderCommand`.
#[test]
fn a_literal_hash_in_a_log_message_is_written_twice() {
    let log = Log::default();
    let f = callbacks(&log);
    let name = CString::new("x").unwrap();
    for (guid, logged) in [("#r0#", "fmuGUID ##r0## does not match"), ("{guid#r1#with#hashes}", "fmuGUID {guid##r1##with##hashes} does not match")] {
        let wrong = CString::new(guid).unwrap();
        let c = unsafe { abi::instantiate::<C>(name.as_ptr(), fmi2CoSimulation, wrong.as_ptr(), std::ptr::null(), &f, 0, 0) };
        assert!(c.is_null());
        let errors = log.errors();
        assert!(errors[0].contains(logged), "{errors:?}");
        log.clear();
    }
    let c = ready(&f);
    for (category, logged) in [("log#Calls", "unknown log category 'log##Calls'"), ("#r0#", "unknown log category '##r0##'")] {
        let category = CString::new(category).unwrap();
        unsafe {
            assert_eq!(abi::set_debug_logging::<C>(c, 1, 1, &category.as_ptr()), fmi2Status::fmi2Error);
        }
        let errors = log.errors();
        assert!(errors[0].contains(logged), "{errors:?}");
        log.clear();
    }
    unsafe { abi::free_instance::<C>(c) };
}

/// A model's initialization warnings are logged, one line each, by a successful
/// fmi2ExitInitializationMode.
#[test]
fn initialization_warnings_are_logged_and_initialization_succeeds() {
    let log = Log::default();
    let f = callbacks(&log);
    let c = instantiate(&f);
    unsafe {
        ok(abi::enter_initialization_mode::<C>(c));
        ok(set_real(c, 0, 200.0));
        ok(abi::exit_initialization_mode::<C>(c));
        abi::free_instance::<C>(c);
    }
    let lines = log.lines();
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!((lines[0].1, lines[0].2.as_str()), (fmi2Status::fmi2Warning as i32, "logStatusWarning"));
    assert_eq!(lines[0].3, "fmi2ExitInitializationMode: u = 200 is more than 100");
}

/// The C logger is printf-like: a '%' from the importer's text (here a GUID and a log
/// category) must reach it as "%%", or a printf-formatting importer reads a conversion
/// specification and variadic arguments that were never passed (issue 14).
#[test]
fn a_literal_percent_in_a_log_message_is_written_twice() {
    let log = Log::default();
    let f = callbacks(&log);
    let name = CString::new("x").unwrap();
    let wrong = CString::new("{guid%s%d%%}").unwrap();
    let c = unsafe { abi::instantiate::<C>(name.as_ptr(), fmi2CoSimulation, wrong.as_ptr(), std::ptr::null(), &f, 0, 0) };
    assert!(c.is_null());
    let errors = log.errors();
    assert!(errors[0].contains("fmuGUID {guid%%s%%d%%%%} does not match"), "{errors:?}");
    log.clear();
    let c = ready(&f);
    let category = CString::new("log%nCalls").unwrap();
    unsafe {
        assert_eq!(abi::set_debug_logging::<C>(c, 1, 1, &category.as_ptr()), fmi2Status::fmi2Error);
        abi::free_instance::<C>(c);
    }
    let errors = log.errors();
    assert!(errors[0].contains("unknown log category 'log%%nCalls'"), "{errors:?}");
    // No single '%' anywhere: every one is part of a "%%" pair.
    for line in log.lines() {
        assert_eq!(line.3.replace("%%", "").find('%'), None, "{line:?}");
    }
}

/// The communication point must be the FMU's time up to four ulp of it (the rounding
/// of a master that sums its steps another way), and nothing looser: one part in 1e9 or
/// 1e6 off is refused at every magnitude (issue 14: a tolerance loosened to 1e-6
/// relative was caught only by the time-bounded fuzz).
#[test]
fn the_communication_point_tolerance_is_four_ulp() {
    for start in [0.0, 1.0, 1000.0, 1.0e6, 1.7e9] {
        let log = Log::default();
        let f = callbacks(&log);
        let c = instantiate(&f);
        unsafe {
            ok(abi::setup_experiment::<C>(c, 0, 0.0, start, 0, 0.0));
            ok(abi::enter_initialization_mode::<C>(c));
            ok(abi::exit_initialization_mode::<C>(c));
            let h = 0.5;
            ok(abi::do_step::<C>(c, start, h, 1));
            let t = start + h;
            // Independent of the layer: the ulp of t from its bit pattern.
            let ulp = f64::from_bits(t.to_bits() + 1) - t;
            for off in [5.0 * ulp, -5.0 * ulp, t * 1e-9 + 5.0 * ulp, t * 1e-6 + 5.0 * ulp, -(t * 1e-7) - 5.0 * ulp] {
                assert_eq!(
                    abi::do_step::<C>(c, t + off, h, 1),
                    fmi2Status::fmi2Error,
                    "start {start}: t {t} + {off} accepted"
                );
            }
            assert!(log.errors().iter().all(|e| e.contains("not the current time")), "{:?}", log.errors());
            for ulps in [4.0, -4.0, 0.0] {
                let mut now = 0.0;
                ok(abi::get_real_status::<C>(c, fmi2LastSuccessfulTime, &mut now));
                let ulp = f64::from_bits(now.to_bits() + 1) - now;
                ok(abi::do_step::<C>(c, now + ulps * ulp, h, 1));
            }
            abi::free_instance::<C>(c);
        }
    }
}

/// A model whose description lacks the logCalls category the layer writes to.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct WithoutLogCalls;

impl fmi2_export::Model for WithoutLogCalls {
    const MODEL_DESCRIPTION: &'static str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Quiet" guid="@GUID@">
  <CoSimulation modelIdentifier="Quiet"/>
  <LogCategories><Category name="logStatusError"/><Category name="logStatusWarning"/></LogCategories>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="0" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;
    fn new() -> Self {
        WithoutLogCalls
    }
    fn get_real(&self, vr: u32) -> Option<f64> {
        (vr == 0).then_some(0.0)
    }
    fn set_real(&mut self, _vr: u32, _value: f64) -> Result<(), String> {
        Err("nothing to set".into())
    }
    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        Ok(())
    }
    fn check_restored(&self, _restored: fmi2_export::Restored) -> Result<(), String> {
        Ok(())
    }
    fn step(&mut self, _time: f64, _step_size: f64) -> Result<(), String> {
        Ok(())
    }
}

/// Issue 14 (cargo-mutants survivors in lib.rs): a model description without a
/// category the layer logs to is refused, naming it; the model tags that guard
/// component pointers tell two models apart and are the FNV-1a of their templates.
#[test]
fn descriptions_must_declare_the_layers_categories_and_models_have_distinct_tags() {
    let error = fmi2_export::description_of::<WithoutLogCalls>().unwrap_err();
    assert!(error.contains("does not declare the log category 'logCalls'"), "{error}");
    assert!(fmi2_export::description_of::<C>().is_ok());
    let (a, b) = (fmi2_export::model_tag::<C>(), fmi2_export::model_tag::<WithoutLogCalls>());
    assert_ne!(a, b);
    assert_eq!(a, fmi2_description::fnv1a(common::XML.as_bytes(), fmi2_description::FNV_OFFSET_BASIS));
    // A component of one model is refused by the functions of the other.
    let log = Log::default();
    let f = callbacks(&log);
    let c = ready(&f);
    unsafe {
        assert_eq!(abi::do_step::<WithoutLogCalls>(c, 0.0, 0.1, 1), fmi2Status::fmi2Error);
        ok(abi::do_step::<C>(c, 0.0, 0.1, 1));
        abi::free_instance::<C>(c);
    }
}
