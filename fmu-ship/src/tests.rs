//! Tests that span the crate: each parameter of NomotoShip.xml through the model
//! interface (`parameters`), and the ship in the JONSWAP sea and over long steps (`sea`).

mod parameters;
mod sea;
