//! The loop that tests/leaks.sh runs under valgrind: `cycles` times, through
//! NomotoShip's exported FMI 2.0 functions and then its FMI 3.0 ones: instantiate,
//! initialize, step, get/serialize/deserialize/set/free FMU states (one over an
//! existing state), a few refused calls (they log), terminate or reset, free.
//!
//! cargo run --release -p fmu-conformance --example leak_cycles -- [cycles] [--rss]
//! With --rss it prints the resident set size every tenth of the run (no valgrind:
//! memory must stay flat).

use fmi2_export::ffi::*;
use fmi3_export::ffi::*;
use fmu_conformance::fmu_file::{linked_ship, linked_ship3};
use fmu_conformance::host::{Host, Status};
use fmu_conformance::{Slave, Slave3};

fn resident_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: u64 = statm.split_whitespace().nth(1).and_then(|p| p.parse().ok()).unwrap_or(0);
    pages * 4
}

/// One cycle on a new instance `s`; `over_existing` gets an FMU state into a pointer
/// that holds one already, and frees it. Returns the lines logged.
fn cycle<H: Host>(mut s: H, k: usize, over_existing: impl FnOnce(&mut H)) -> usize {
    s.initialize(None, &[("significantWaveHeight", 7.0), ("waveSeed", k as f64)]);
    for _ in 0..10 {
        assert_eq!(s.step(0.1), Status::Ok);
    }
    let bytes = s.serialize().expect("serialize");
    s.restore(&bytes).expect("restore");
    over_existing(&mut s);
    // Refused calls: their log lines are allocated and freed too.
    assert_eq!(s.set("nomotoGain", -1.0), Status::Error);
    assert_eq!(s.do_step(99.0, 0.1), Status::Error);
    assert_eq!(s.deserialize(&bytes[..bytes.len() / 2]), (Status::Error, false));
    if k % 2 == 0 {
        assert_eq!(s.terminate(), Status::Ok);
    } else {
        assert_eq!(s.reset(), Status::Ok);
    }
    s.take_log().len()
    // Dropped: fmi2FreeInstance / fmi3FreeInstance.
}

fn main() {
    let mut args = std::env::args().skip(1);
    let cycles: usize = args.next().map_or(10_000, |a| a.parse().expect("cycles"));
    let rss = args.next().as_deref() == Some("--rss");
    let (api, description) = linked_ship();
    let (api3, description3) = linked_ship3();
    let started = std::time::Instant::now();
    let mut lines = 0;
    for k in 0..cycles {
        lines += cycle(Slave::new(&api, &description, "leak"), k, |s| unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!((s.api.fmi2GetFMUstate)(s.c, &mut state), fmi2Status::fmi2OK);
            assert_eq!((s.api.fmi2GetFMUstate)(s.c, &mut state), fmi2Status::fmi2OK, "over an existing state");
            assert_eq!((s.api.fmi2FreeFMUstate)(s.c, &mut state), fmi2Status::fmi2OK);
        });
        lines += cycle(Slave3::new(&api3, &description3, "leak"), k, |s| unsafe {
            let mut state: fmi3FMUState = std::ptr::null_mut();
            assert_eq!((s.api.fmi3GetFMUState)(s.c, &mut state), fmi3Status::fmi3OK);
            assert_eq!((s.api.fmi3GetFMUState)(s.c, &mut state), fmi3Status::fmi3OK, "over an existing state");
            assert_eq!((s.api.fmi3FreeFMUState)(s.c, &mut state), fmi3Status::fmi3OK);
        });
        if rss && (k + 1) % (cycles / 10).max(1) == 0 {
            println!("cycle {:>9}: resident {:>7} KiB, {:.1} s", k + 1, resident_kib(), started.elapsed().as_secs_f64());
        }
    }
    println!("{cycles} cycles of each API in {:.2} s ({lines} log lines)", started.elapsed().as_secs_f64());
}
