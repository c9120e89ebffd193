//! Tests that span the crate: each parameter of NomotoShip.xml through the model
//! interface (`parameters`, `jonswap_parameters`), the ship in the JONSWAP sea (`sea`),
//! and its clock and state over long steps and round trips (`sea_clock`).

mod jonswap_parameters;
mod parameters;
mod sea;
mod sea_clock;
