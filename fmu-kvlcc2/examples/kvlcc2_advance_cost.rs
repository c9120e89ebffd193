//! Prints the cost of `Kvlcc2Ship::advance(0.1)` at full scale (two internal steps at
//! the default 0.05 s; and ten at 0.01 s, NomotoShip's default, for comparison) in calm
//! water and at Hs = 7 m with the linear wave model and the JONSWAP sea (200
//! harmonics), the ship weaving: `cargo run --release -p fmu-kvlcc2 --example kvlcc2_advance_cost [steps]`.
//! `cargo run --release -p fmu-ship --example advance_cost` prints NomotoShip's figures.

use fmu_kvlcc2::parameters::{JONSWAP, LINEAR_MODEL};
use fmu_kvlcc2::{Parameters, Kvlcc2Ship};
use std::time::Instant;

fn cost(significant_wave_height: f64, wave_spectrum: i32, internal_step_size: f64) -> f64 {
    let mut ship = Kvlcc2Ship::with_parameters(Parameters {
        significant_wave_height,
        wave_spectrum,
        internal_step_size,
        ..Default::default()
    })
    .expect("valid parameters");
    ship.initialize(0.0).expect("initialize");
    let steps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(200_000);
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let start = Instant::now();
        for k in 0..steps {
            ship.set_rudder_command(if (k / 3000) % 2 == 0 { 0.1 } else { -0.1 });
            ship.step(0.1).expect("step");
        }
        best = best.min(start.elapsed().as_secs_f64() / steps as f64);
    }
    std::hint::black_box(ship.heading());
    best * 1e9
}

fn main() {
    for dt in [0.05, 0.01] {
        println!("internalStepSize {dt} s:");
        println!(
            "  Kvlcc2Ship::advance(0.1), calm water:        {:.0} ns",
            cost(0.0, LINEAR_MODEL, dt)
        );
        println!(
            "  Kvlcc2Ship::advance(0.1), Hs = 7 m, linear:  {:.0} ns",
            cost(7.0, LINEAR_MODEL, dt)
        );
        println!(
            "  Kvlcc2Ship::advance(0.1), Hs = 7 m, JONSWAP: {:.0} ns",
            cost(7.0, JONSWAP, dt)
        );
    }
}
