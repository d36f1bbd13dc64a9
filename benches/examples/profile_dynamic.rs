//! A fixed workload for a profiler: `N` dynamic rollouts of the human arm to
//! `t_N` (computed torque, no obstacle), the rollout of `benches/dynamic.rs`.
//!
//! ```text
//! cargo build --release -p pdff-benches --example profile_dynamic
//! valgrind --tool=callgrind target/release/examples/profile_dynamic 200
//! ```
//! The README's profile table ("Speed and memory") comes from this.

use std::hint::black_box;

use pdff::prelude::*;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("the number of rollouts"))
        .unwrap_or(200);
    let m = Morphology::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../urdf/human.urdf"))
        .expect("human.urdf loads");
    let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
    let task = Task::new([0.0, 0.85]);
    let theta: Vec<f64> = (0..policy.n_params())
        .map(|i| (((i * 7919) % 13) as f64 - 6.0) * 0.5)
        .collect();
    let arm = DynamicArm::new(&m, &DynamicsConfig::default()).unwrap();
    let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
    let mut total = 0.0;
    for _ in 0..n {
        total += rollout.cost(black_box(&theta)).unwrap().total();
    }
    println!("{n} rollouts, mean cost {}", total / n as f64);
}
