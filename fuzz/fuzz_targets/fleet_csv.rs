#![no_main]
//! See wheel_polygon_app::fuzzing::fleet_csv and docs/hardening.md.

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    wheel_polygon_app::fuzzing::fleet_csv(data);
});
