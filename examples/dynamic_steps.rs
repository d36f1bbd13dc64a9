//! Measures the dynamic arm's tracking error against time per rollout for
//! controllers, physics substeps and solver iterations: the README's table.
//!
//! `cargo run --release --example dynamic_steps`
//!
//! Tracking error: the largest angle error against the desired movement,
//! up to the terminal step `t_N` (all the cost sees) and over the whole
//! executed 0.6 s; time: one rollout to `t_N`, as in learning.
//!
//! The movements are realistic: the final means of kinematic learning
//! sessions (human arm, 5 of the paper's targets), each also with 10
//! exploration samples around it (lambda 0.05, as at the start of learning).

use std::time::Instant;

use pdff::prelude::*;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

fn main() -> Result<(), pdff::error::Error> {
    let m = Morphology::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/human.urdf"))?;
    let config = SessionConfig::default();
    let policy = Policy::new(config.policy, m.dofs())?;
    let mut movements = Vec::new();
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(7);
    let noise = Normal::new(0.0, 0.05f64.sqrt()).expect("valid");
    for (i, target) in paper_targets().into_iter().step_by(4).enumerate() {
        let record = Session::new(&m, target, config.clone(), i as u64)?.run(&mut [])?;
        movements.push(record.final_mean.clone());
        for _ in 0..10 {
            movements.push(
                record
                    .final_mean
                    .iter()
                    .map(|x| x + noise.sample(&mut rng))
                    .collect(),
            );
        }
    }
    let task = Task::new([0.0, 0.85]);
    let last = policy.n_steps() - 1;
    println!(
        "| controller | substeps | solver iterations | max / mean tracking error to t_N (rad) | max / mean over 0.6 s (rad) | µs per rollout to t_N |"
    );
    println!("|---|---|---|---|---|---|");
    let controllers = [
        Controller::default(),
        Controller::Pd { kp: 200.0, kd: 5.0 },
        Controller::Pd { kp: 2000.0, kd: 50.0 },
        Controller::Pd {
            kp: 20000.0,
            kd: 200.0,
        },
    ];
    for controller in controllers {
        for substeps in [1, 2, 4] {
            for solver_iterations in [1, 4] {
                let mut dynamics = DynamicsConfig::default();
                dynamics.controller = controller;
                dynamics.substeps = substeps;
                dynamics.solver_iterations = solver_iterations;
                let mut rollout = DynamicRollout::new(DynamicArm::new(&m, &dynamics)?, &policy, &task)?;
                let terminal = rollout.terminal_step();
                let (mut max, mut sum, mut max_all, mut sum_all) = (0.0f64, 0.0, 0.0f64, 0.0);
                for theta in &movements {
                    let (movement, _) = rollout.run(theta)?;
                    let e = movement.tracking_error(terminal);
                    let all = movement.tracking_error(last);
                    max = max.max(e);
                    sum += e;
                    max_all = max_all.max(all);
                    sum_all += all;
                }
                let t0 = Instant::now();
                for theta in &movements {
                    std::hint::black_box(rollout.cost(theta)?);
                }
                let us = t0.elapsed().as_secs_f64() * 1e6 / movements.len() as f64;
                let k = movements.len() as f64;
                println!(
                    "| {} | {substeps} | {solver_iterations} | {max:.1e} / {:.1e} | {max_all:.1e} / {:.1e} | {us:.0} |",
                    controller.label(),
                    sum / k,
                    sum_all / k
                );
            }
        }
    }
    Ok(())
}
