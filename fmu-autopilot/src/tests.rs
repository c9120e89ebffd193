//! Tests of the whole autopilot (more than one module): closed loops around a test
//! ship, bumpless changes, robustness, sampling, autoTune, and every parameter shown to
//! matter through the FMI model interface. Each module's own tests sit with it.

mod auto_tune;
mod bumpless;
mod closed_loop;
mod parameters;
mod robustness;
mod sampling;
mod turns_and_speed;
pub(crate) mod test_ship;
