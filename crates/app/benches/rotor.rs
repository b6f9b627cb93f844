//! Benchmarks of the rotor model: `cargo bench --bench rotor`. Reported, not asserted.
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use wheel_polygon_core::rotor::modal::{campbell, ModalSolver, Solver};
use wheel_polygon_core::rotor::{assemble, wheelset::WheelsetParameters};

fn bench(c: &mut Criterion) {
    let model = WheelsetParameters::default().model();
    c.bench_function("assemble default wheelset", |b| b.iter(|| assemble(black_box(&model)).unwrap()));
    let asm = assemble(&model).unwrap();
    c.bench_function("modal solve, standstill, 12 modes (assemble + basis + modes)", |b| {
        b.iter(|| {
            let a = assemble(black_box(&model)).unwrap();
            ModalSolver::new(&a).unwrap().modes(0.0, 12, Solver::Reduced(usize::MAX)).unwrap()
        })
    });
    c.bench_function("modal solve, 300 km/h on 920 mm, 12 modes (assemble + basis + modes)", |b| {
        b.iter(|| {
            let a = assemble(black_box(&model)).unwrap();
            ModalSolver::new(&a).unwrap().modes(181.16, 12, Solver::Reduced(usize::MAX)).unwrap()
        })
    });
    let solver = ModalSolver::new(&asm).unwrap();
    c.bench_function("modal solve, full state space, 12 modes", |b| b.iter(|| solver.modes(181.16, 12, Solver::Full).unwrap()));
    let speeds: Vec<f64> = (0..100).map(|i| i as f64 * 4.0).collect();
    // 1-400 km/h on 920 mm wheels (0.6-241.5 rad/s): the page's and the browser benchmark's case.
    let train: Vec<f64> = (0..100).map(|i| 2.0 * (1.0 + 399.0 * i as f64 / 99.0) / 3.6 / 0.92).collect();
    let mut g = c.benchmark_group("campbell");
    g.sample_size(10);
    g.bench_function("100 speeds 1-400 km/h at 920 mm, 12 modes, reduced", |b| {
        b.iter(|| campbell(&solver, black_box(&train), 12, Solver::Reduced(usize::MAX)).unwrap())
    });
    g.bench_function("100 speeds 0-396 rad/s, 12 modes, reduced", |b| {
        b.iter(|| campbell(&solver, black_box(&speeds), 12, Solver::Reduced(usize::MAX)).unwrap())
    });
    // Project issue 10's case: the `campbell` command's whole job for the default
    // wheelset (check, assemble, basis, 100 speeds 0-7300 rpm, 12 modes, JSON text),
    // as `wheel-polygon campbell MODEL --speeds-rpm 0:7300:100 --count 12` runs it.
    let rpm = wheel_polygon_app::wheelset::sweep("speeds_rpm", 0.0, 7300.0, 100, 1000).unwrap();
    g.bench_function("campbell report, default wheelset, 100 speeds 0-7300 rpm, 12 modes (app + JSON)", |b| {
        b.iter(|| {
            let r = wheel_polygon_app::wheelset::campbell(black_box(&model), black_box(&rpm), 12).unwrap();
            serde_json::to_string_pretty(&r).unwrap()
        })
    });
    g.finish();
    let model_ref = &model;
    let mut t = c.benchmark_group("transient");
    t.sample_size(10);
    t.bench_function("wheel-track run, 0.1 s simulated at 2e-5 s, rail roughness", |b| {
        let input = Default::default().with(|r| { r.duration_s = 0.1; r.eccentricity_m = 1e-4; r.rail_roughness_db = Some(0.0); })
        .to_core();
        b.iter(|| wheel_polygon_core::wheel_rail::simulate(model_ref, black_box(&input)).unwrap())
    });
    t.bench_function("wheel-track run, 1 s simulated at 2e-5 s, unbalance only (modal coordinates)", |b| {
        let input = Default::default().with(|r| { r.duration_s = 1.0; r.eccentricity_m = 1e-4; }).to_core();
        b.iter(|| wheel_polygon_core::wheel_rail::simulate(model_ref, black_box(&input)).unwrap())
    });
    t.bench_function("wheel-track run, 1 s simulated at 2e-5 s, rail roughness (modal coordinates)", |b| {
        let input = Default::default().with(|r| { r.duration_s = 1.0; r.eccentricity_m = 1e-4; r.rail_roughness_db = Some(0.0); }).to_core();
        b.iter(|| wheel_polygon_core::wheel_rail::simulate(model_ref, black_box(&input)).unwrap())
    });
    t.bench_function("wheel-track run, 0.1 s simulated at 2e-5 s, rail roughness, full coordinates", |b| {
        let input = Default::default().with(|r| { r.duration_s = 0.1; r.eccentricity_m = 1e-4; r.rail_roughness_db = Some(0.0); r.coordinates = wheel_polygon_core::wheel_rail::Coordinates::Full; })
        .to_core();
        b.iter(|| wheel_polygon_core::wheel_rail::simulate(model_ref, black_box(&input)).unwrap())
    });
    t.finish();
    use wheel_polygon_app::wear::{parse_speed_range, predict, sweep, SweepInput, WearInput};
    use wheel_polygon_core::wear::Engine;
    let mut w = c.benchmark_group("wear");
    w.sample_size(10);
    let mut paper = WearInput::paper();
    paper.simulation.speed_kmh = 263.0;
    w.bench_function("paper mode at 263 km/h (21 revolutions)", |b| b.iter(|| predict(model_ref, black_box(&paper)).unwrap()));
    let mut feedback = WearInput::feedback();
    feedback.simulation.speed_kmh = 263.0;
    w.bench_function("feedback, time domain, 263 km/h, 50,000 km in 10 steps", |b| b.iter(|| predict(model_ref, black_box(&feedback)).unwrap()));
    let fast = SweepInput { speeds_kmh: parse_speed_range("240:350:111").unwrap(), wear: WearInput::feedback().with(|r| r.engine = Engine::Frequency) };
    w.bench_function("feedback sweep 240-350 km/h at 1 km/h, frequency engine", |b| b.iter(|| sweep(model_ref, black_box(&fast)).unwrap()));
    w.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
