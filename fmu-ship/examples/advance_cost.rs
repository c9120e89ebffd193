//! Prints the cost of `Ship::step(0.1)` (ten internal steps at the default 0.01 s)
//! in calm water and at Hs = 7 m, with the linear wave model and with the JONSWAP sea
//! (200 harmonics, head seas at 6.945 m/s, the ship weaving so the encounter
//! frequencies change every cell): `cargo run --release -p fmu-ship --example advance_cost [steps]`.

use fmu_ship::{Ship, Parameters};
use std::time::Instant;

fn cost(significant_wave_height: f64, wave_spectrum: i32) -> f64 {
    let mut ship = Ship::with_parameters(Parameters {
        significant_wave_height,
        wave_spectrum,
        ..Default::default()
    })
    .expect("valid parameters");
    ship.initialize(0.0).expect("initialize");
    let steps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(500_000);
    let mut best = f64::INFINITY;
    let repeats = if steps < 100_000 { 1 } else { 5 };
    for _ in 0..repeats {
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
    use fmu_ship::parameters::{JONSWAP, LINEAR_MODEL};
    println!(
        "Ship::step(0.1), calm water:         {:.0} ns",
        cost(0.0, LINEAR_MODEL)
    );
    println!(
        "Ship::step(0.1), Hs = 7 m, linear:   {:.0} ns",
        cost(7.0, LINEAR_MODEL)
    );
    println!(
        "Ship::step(0.1), Hs = 7 m, JONSWAP:  {:.0} ns",
        cost(7.0, JONSWAP)
    );
}
