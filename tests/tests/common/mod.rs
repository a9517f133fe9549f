//! Helpers shared by the integration tests: the packaged FMUs and systems, and a `log` backend
//! that captures what FMUs report through the `fmi` crate's logger callback.

#![allow(dead_code)]

use std::path::PathBuf;
use std::sync::{Mutex, Once};

/// `<name>.fmu`, packaged (built first when missing or stale; fmu_packaging::testing says
/// where), or a panic saying why not.
pub fn fmu_path(name: &str) -> PathBuf {
    fmu_packaging::testing::fmu(name)
}

/// `<name>.ssp`: fmus/systems/<name>.ssd packaged with its FMUs, like [`fmu_path`].
pub fn system_path(name: &str) -> PathBuf {
    fmu_packaging::testing::system(name)
}

/// One message an FMU logged: (instance name, level, text).
pub type LogLine = (String, log::Level, String);

static LINES: Mutex<Vec<LogLine>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        // fmi-sys's logger callback uses module_path "logger" and the instance name as target.
        if r.module_path() == Some("logger") {
            let mut l = LINES.lock().unwrap_or_else(|e| e.into_inner());
            l.push((r.target().to_owned(), r.level(), r.args().to_string()));
        }
    }
    fn flush(&self) {}
}

static CAPTURE: Capture = Capture;

/// Install the capturing backend (once per test binary).
pub fn capture_logs() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = log::set_logger(&CAPTURE);
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far by instance `name`.
pub fn logs(name: &str) -> Vec<LogLine> {
    let l = LINES.lock().unwrap_or_else(|e| e.into_inner());
    l.iter().filter(|(t, _, _)| t == name).cloned().collect()
}
