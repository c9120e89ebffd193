//! Tests that span the crate: the validation manoeuvres of the MMG paper
//! (`manoeuvres`).

mod manoeuvres;
