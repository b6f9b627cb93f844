//! Benchmarks of the coupled wheelset–track modal analysis (issue 15: a coupled solve
//! of the default case under 100 ms native): `cargo bench --bench track`. Numbers are
//! reported, not asserted.
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use wheel_polygon_app::track::{coupled_modes, table3, CoupledModesInput};
use wheel_polygon_core::rotor::wheelset::WheelsetParameters;
use wheel_polygon_core::track::TrackModel;

fn bench(c: &mut Criterion) {
    let model = WheelsetParameters::default().model();
    let track = TrackModel::default();
    let mut g = c.benchmark_group("track");
    g.sample_size(10);
    g.bench_function("coupled modes, default case (flexible, standstill, 20 modes)", |b| {
        b.iter(|| coupled_modes(black_box(&model), black_box(&track), &CoupledModesInput::default()).unwrap())
    });
    let spin = CoupledModesInput { speed_rad_s: Some(180.0), ..CoupledModesInput::default() };
    g.bench_function("coupled modes, flexible, 180 rad/s", |b| {
        b.iter(|| coupled_modes(black_box(&model), black_box(&track), &spin).unwrap())
    });
    g.bench_function("Table 3 (four cases)", |b| b.iter(|| table3(black_box(&model), black_box(&track)).unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
