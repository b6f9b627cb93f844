use wheel_polygon::modal::{ModalSolver, Solver};
use wheel_polygon::rotor::{assemble, wheelset::WheelsetParameters, V, ALPHA};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let p: WheelsetParameters = if args.len() > 1 { serde_json::from_str(&args[1]).unwrap() } else { Default::default() };
    let a = assemble(&p.model()).unwrap();
    println!("nodes z: {:?}", a.node_positions_m.iter().map(|z| format!("{z:.3}")).collect::<Vec<_>>());
    let s = ModalSolver::new(&a).unwrap();
    for m in s.modes(0.0, 14, Solver::Full).unwrap().into_iter().filter(|m| m.vertical_energy_fraction > 0.5) {
        let d = m.deflection(V);
        let r: Vec<f64> = { let n = m.shape.len()/4; (0..n).map(|i| m.shape[i*4+ALPHA].re).collect() };
        println!("{:8.1} {:<22} v: {}", m.frequency_hz, m.label, d.iter().map(|x| format!("{:+.2}", x)).collect::<Vec<_>>().join(" "));
        println!("{:31} a: {}", "", r.iter().map(|x| format!("{:+.2}", x)).collect::<Vec<_>>().join(" "));
    }
}
