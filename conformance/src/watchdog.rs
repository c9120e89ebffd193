//! A watchdog for tests that drive an FMU with hostile input.

use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Aborts the test process when one FMI call has not returned within `limit`: a hang
/// (issue 12 found re-sealed states that hung fmi2DoStep) must fail the test, not
/// stall it.
pub struct Watchdog {
    call: Arc<Mutex<Option<(Instant, String)>>>,
}

impl Watchdog {
    pub fn new(limit: Duration) -> Watchdog {
        let call = Arc::new(Mutex::new(None::<(Instant, String)>));
        let watched = Arc::downgrade(&call);
        std::thread::spawn(move || {
            while let Some(call) = watched.upgrade() {
                if let Some((started, what)) = call.lock().unwrap().as_ref() {
                    if started.elapsed() > limit {
                        eprintln!(
                            "watchdog: {what} has not returned after {limit:?}: the FMU hangs"
                        );
                        std::process::abort();
                    }
                }
                drop(call);
                std::thread::sleep(Duration::from_millis(200));
            }
        });
        Watchdog { call }
    }

    pub fn calling(&self, what: String) {
        *self.call.lock().unwrap() = Some((Instant::now(), what));
    }

    pub fn returned(&self) {
        *self.call.lock().unwrap() = None;
    }
}
