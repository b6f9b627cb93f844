//! Benchmarks of the rotor model: `cargo bench --bench rotor`. Reported, not asserted.
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use wheel_polygon::modal::{campbell, ModalSolver, Solver};
use wheel_polygon::rotor::{assemble, wheelset::WheelsetParameters};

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
    let mut g = c.benchmark_group("campbell");
    g.sample_size(10);
    g.bench_function("100 speeds 0-396 rad/s, 12 modes, reduced", |b| {
        b.iter(|| campbell(&solver, black_box(&speeds), 12, Solver::Reduced(usize::MAX)).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
