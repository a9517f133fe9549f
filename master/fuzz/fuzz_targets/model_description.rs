//! modelDescription.xml reader on arbitrary bytes: errors are fine, panics and hangs are not.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let xml = String::from_utf8_lossy(data);
    let _ = mrsim::fmu::ModelDescription::parse(&xml, std::path::Path::new("modelDescription.xml"));
});
