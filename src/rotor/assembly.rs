//! Assembly of the global matrices from the elements that own them.

use nalgebra::{DMatrix, SMatrix};

use super::{RotorModel, DOF_PER_NODE};
use crate::error::Errors;

/// Global matrices of M q'' + (C + Ω G) q' + K q = F, on 4 DOF per node.
#[derive(Debug, Clone)]
pub struct Assembled {
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    /// Per unit spin speed (rad/s); skew-symmetric.
    pub gyroscopic: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// Axial position of each node, m.
    pub node_positions_m: Vec<f64>,
    /// Nodes carrying a disk, and the diametral inertia of the disks at each node.
    pub disk_nodes: Vec<usize>,
    pub disk_tilt_inertia: Vec<f64>,
}

impl Assembled {
    pub fn dof(&self) -> usize {
        self.mass.nrows()
    }
}

fn add<const N: usize>(global: &mut DMatrix<f64>, first_dof: usize, local: &SMatrix<f64, N, N>) {
    for i in 0..N {
        for j in 0..N {
            global[(first_dof + i, first_dof + j)] += local[(i, j)];
        }
    }
}

/// Validates the model and assembles M, C, G, K.
pub fn assemble(model: &RotorModel) -> Result<Assembled, Errors> {
    model.validate()?;
    let n = model.node_count() * DOF_PER_NODE;
    let fx = model.effects();
    let mat = &model.material;
    let mut m = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    let mut g = DMatrix::zeros(n, n);
    let mut k = DMatrix::zeros(n, n);
    let prop = model.proportional_damping.unwrap_or_default();
    for (i, e) in model.shaft.iter().enumerate() {
        let at = i * DOF_PER_NODE;
        let me = e.mass(mat, fx);
        let ke = e.stiffness(mat, fx);
        add(&mut m, at, &me);
        add(&mut k, at, &ke);
        add(&mut g, at, &e.gyroscopic(mat, fx));
        if prop != Default::default() {
            add(&mut c, at, &(me * prop.mass_coefficient_per_s + ke * prop.stiffness_coefficient_s));
        }
    }
    let mut tilt = vec![0.0; model.node_count()];
    for d in &model.disks {
        tilt[d.node] += d.diametral_inertia_kg_m2;
        let at = d.node * DOF_PER_NODE;
        add(&mut m, at, &d.mass());
        if fx.gyroscopic {
            add(&mut g, at, &d.gyroscopic());
        }
    }
    for s in &model.supports {
        let at = s.node * DOF_PER_NODE;
        add(&mut k, at, &s.stiffness());
        add(&mut c, at, &s.damping());
    }
    let mut disk_nodes: Vec<usize> = model.disks.iter().map(|d| d.node).collect();
    disk_nodes.sort_unstable();
    disk_nodes.dedup();
    Ok(Assembled {
        mass: m,
        damping: c,
        gyroscopic: g,
        stiffness: k,
        node_positions_m: model.node_positions_m(),
        disk_nodes,
        disk_tilt_inertia: tilt,
    })
}
