//! The restored-state rules of a PidAutopilot (heading-control's
//! `AutopilotShell::check_restored`, with the PID law's own: its design is the one its
//! parameters give), each refusing the edit that breaks it.

use crate::{Parameters, PidAutopilot};
use fmi2_export::Restored;

#[test]
fn a_restored_autopilot_must_match_the_fmi_state_it_claims() {
    let fresh = PidAutopilot::new();
    assert_eq!(fresh.check_restored(Restored::BeforeInitialization), Ok(()));
    let error = fresh.check_restored(Restored::Initialized { start_time: 0.0, time: 0.0, drift: 0.0 }).unwrap_err();
    assert!(error.contains("not initialized"), "{error}");

    let mut run = PidAutopilot::new();
    run.initialize(0.0).unwrap();
    // Initialized, no sample taken yet: no controller state, and that is right.
    assert_eq!(run.check_restored(Restored::Initialized { start_time: 0.0, time: 0.0, drift: 0.0 }), Ok(()));
    let mut time = 0.0;
    for _ in 0..5 {
        run.step(time, 0.1).unwrap();
        time += 0.1;
    }
    let at = |start_time: f64, time: f64| run.check_restored(Restored::Initialized { start_time, time, drift: 0.0 });
    assert_eq!(at(0.0, time), Ok(()));
    assert!(at(0.0, 0.7).unwrap_err().contains("not at the communication point"));
    assert!(at(0.0, 0.3).unwrap_err().contains("not at the communication point"));
    assert!(at(1.0, time).unwrap_err().contains("started at 0 s"));
    assert!(run.check_restored(Restored::BeforeInitialization).unwrap_err().contains("is initialized"));

    let mut broken = run.clone();
    broken.set_parameters(Parameters { rudder_limit: 0.3, ..run.parameters().clone() }).unwrap();
    broken.run.as_mut().unwrap().state = None;
    let error = broken.check_restored(Restored::Initialized { start_time: 0.0, time, drift: 0.0 }).unwrap_err();
    assert!(error.contains("does not match the samples taken"), "{error}");

    // A design whose gains are not those of its (valid) parameters.
    let mut edited = run.clone();
    edited.run.as_mut().unwrap().design.gains.proportional *= 2.0;
    let error = edited.check_restored(Restored::Initialized { start_time: 0.0, time, drift: 0.0 }).unwrap_err();
    assert!(error.contains("is not the one its parameters give"), "{error}");
}
