//! Tests of the whole autopilot (more than one module): closed loops around a test
//! ship, and every parameter shown to matter through the FMI model interface. Each
//! module's own tests sit with it.

mod closed_loop;
mod parameters;
mod turns_and_speed;
pub(crate) mod test_ship;
