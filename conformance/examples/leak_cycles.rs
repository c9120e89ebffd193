//! The loop that tests/leaks.sh runs under valgrind: `cycles` times instantiate,
//! initialize, step, get/serialize/deserialize/set/free FMU states, a few refused
//! calls (they log), terminate, free; all through NomotoShip's exported C functions.
//!
//! cargo run --release -p fmu-conformance --example leak_cycles -- [cycles] [--rss]
//! With --rss it prints the resident set size every tenth of the run (no valgrind:
//! memory must stay flat).

use fmi2_export::ffi::*;
use fmu_conformance::fmu_file::linked_ship;
use fmu_conformance::Slave;

fn resident_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: u64 = statm.split_whitespace().nth(1).and_then(|p| p.parse().ok()).unwrap_or(0);
    pages * 4
}

fn main() {
    let mut args = std::env::args().skip(1);
    let cycles: usize = args.next().map_or(10_000, |a| a.parse().expect("cycles"));
    let rss = args.next().as_deref() == Some("--rss");
    let (api, description) = linked_ship();
    let started = std::time::Instant::now();
    let mut checksum = 0.0;
    for k in 0..cycles {
        let mut s = Slave::new(&api, &description, "leak");
        s.initialize(None, &[("significantWaveHeight", 7.0), ("waveSeed", k as f64)]);
        for _ in 0..10 {
            assert_eq!(s.step(0.1), fmi2Status::fmi2OK);
        }
        let bytes = s.serialize().expect("serialize");
        s.restore(&bytes).expect("restore");
        unsafe {
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!((api.fmi2GetFMUstate)(s.c, &mut state), fmi2Status::fmi2OK);
            assert_eq!((api.fmi2GetFMUstate)(s.c, &mut state), fmi2Status::fmi2OK, "over an existing state");
            // Refused calls: their log lines are allocated and freed too.
            assert_eq!(s.set("nomotoGain", -1.0), fmi2Status::fmi2Error);
            assert_eq!((api.fmi2DoStep)(s.c, 99.0, 0.1, 1), fmi2Status::fmi2Error);
            let truncated = &bytes[..bytes.len() / 2];
            let mut scratch: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!((api.fmi2DeSerializeFMUstate)(s.c, truncated.as_ptr() as _, truncated.len(), &mut scratch), fmi2Status::fmi2Error);
            // Every other cycle leaves the FMU state to the importer's free below.
            assert_eq!((api.fmi2FreeFMUstate)(s.c, &mut state), fmi2Status::fmi2OK);
            if k % 2 == 0 {
                assert_eq!((api.fmi2Terminate)(s.c), fmi2Status::fmi2OK);
            } else {
                assert_eq!((api.fmi2Reset)(s.c), fmi2Status::fmi2OK);
            }
        }
        checksum += s.log.len() as f64;
        drop(s); // fmi2FreeInstance
        if rss && (k + 1) % (cycles / 10).max(1) == 0 {
            println!("cycle {:>9}: resident {:>7} KiB, {:.1} s", k + 1, resident_kib(), started.elapsed().as_secs_f64());
        }
    }
    println!("{cycles} cycles in {:.2} s ({} log lines)", started.elapsed().as_secs_f64(), checksum);
}
