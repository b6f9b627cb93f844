use wheel_polygon::modal::{ModalSolver, Solver};
use wheel_polygon::rotor::{assemble, wheelset::WheelsetParameters};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let p: WheelsetParameters = if args.len() > 1 { serde_json::from_str(&args[1]).unwrap() } else { Default::default() };
    let a = assemble(&p.model()).unwrap();
    let s = ModalSolver::new(&a).unwrap();
    let v: Vec<String> = s.modes(0.0, 14, Solver::Full).unwrap().into_iter().filter(|m| m.vertical_energy_fraction > 0.5)
        .map(|m| format!("{:.1}({})", m.frequency_hz, m.bending_order)).collect();
    println!("{}", v.join(" "));
}
