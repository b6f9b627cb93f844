//! Benchmarks of the calculator core: `cargo bench`. Numbers are reported, not asserted.
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use wheel_polygon_app::calculator::{self, CalculatorInput};
use wheel_polygon_core::critical;
use wheel_polygon_app::plot::danger_map::danger_map_svg;

fn bench(c: &mut Criterion) {
    let input = CalculatorInput::default();
    c.bench_function("analyse_order", |b| {
        b.iter(|| critical::analyse_order(black_box(0.915), black_box(83.33), black_box(580.0)))
    });
    c.bench_function("calculate (default page input)", |b| {
        b.iter(|| calculator::calculate(black_box(&input)).unwrap())
    });
    let form = input.to_form();
    c.bench_function("from_form + calculate", |b| {
        b.iter(|| {
            calculator::calculate(&CalculatorInput::from_form(black_box(&form)).unwrap()).unwrap()
        })
    });
    c.bench_function("danger map SVG 800x480", |b| {
        b.iter(|| danger_map_svg(black_box(&input), 800, 480).unwrap())
    });
    let csv: String = std::iter::once("diameter_mm,speed_kmh,order\n".to_string())
        .chain((0..1000).map(|i| format!("{},{},{}\n", 830 + i % 90, 250 + i % 100, 18 + i % 5)))
        .collect();
    c.bench_function("estimate 1000 records from CSV", |b| {
        b.iter(|| calculator::estimate_csv(black_box(&csv)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
