//! Manual steering and engagement: the law follows the ship while it is steered by
//! hand (`track`), and takes over at the rudder as it is (`engage`).

use super::{sample, ControllerState, Design};
use crate::alarm::OffHeadingAlarm;
use crate::angles::unwrap_towards;
use crate::reference::ReferenceState;
use crate::signals::{Inputs, Outputs};

/// While the ship is steered by hand (the heading control system's `LawRun::Track`):
/// the state `sample` left, its observers run on with the rudder as measured, with the
/// reference moved to the ship as the law estimates it (heading and rate, one sample
/// on), the setpoint taken the short way from there, and the transfer offset set so
/// that the demand at the next sample is the rudder as measured. Engaged again, the law goes on from there: its
/// estimates and wave filter converged, its demand where the rudder is.
pub fn track(design: &Design, mut state: ControllerState, inputs: &Inputs) -> ControllerState {
    let p = &design.parameters;
    let z_law = match &state.wave {
        Some(wave) if wave.seaway => [wave.estimates[0], wave.estimates[1], wave.estimates[2]],
        _ => state.z,
    };
    state.reference = ReferenceState { heading: z_law[0] + z_law[1] * p.sample_period, rate: z_law[1] };
    // The setpoint as the law will take it once engaged: the short way from the ship.
    state.setpoint = unwrap_towards(state.reference.heading, inputs.heading_setpoint);
    state.setpoint_input = inputs.heading_setpoint;
    let desired = design.reference.desired(&state.reference, state.setpoint, design.speed(inputs));
    let rudder = p.direction() * inputs.rudder_angle;
    state.demand_offset = (rudder - design.law.demand(&z_law, &desired)) / design.offset_decay;
    state.alarm = OffHeadingAlarm::default();
    state
}

/// The sample at which the law is engaged after `track`: `sample` from the tracked
/// state with its transfer offset moved so that the demand is the rudder as measured
/// at this very sample (the servo law then commands that rudder: no step).
pub fn engage(
    design: &Design,
    previous_design: Option<&Design>,
    tracked: &ControllerState,
    inputs: &Inputs,
    index: u64,
) -> (ControllerState, Outputs) {
    let (_, first) = sample(design, previous_design, Some(tracked), inputs, index);
    let p = &design.parameters;
    let mut moved = tracked.clone();
    moved.demand_offset += p.direction() * (inputs.rudder_angle - first.rudder_demand) / design.offset_decay;
    sample(design, previous_design, Some(&moved), inputs, index)
}
