//! Tutorial: the human arm learns to reach (0, 0.85), and we watch its
//! joints being freed one after the other.
//!
//! Run it with `cargo run --release --example human_urdf`.
//!
//! (Live streaming of this session to the rerun viewer is planned; for now
//! the example prints what the viewer will show: the exploration magnitude
//! `lambda_m` of every joint as learning goes on.)

use pdff::optimizer::{Observer, UpdateState};
use pdff::prelude::*;

/// An observer sees the optimizer's state at every update. This one keeps
/// the relative exploration `lambda_m / Σ lambda` of every joint.
#[derive(Default)]
struct Shares(Vec<Vec<f64>>);

impl Observer<Cost> for Shares {
    fn observe_update(&mut self, state: &UpdateState<'_, Cost>) {
        let total: f64 = state.lambdas.iter().sum();
        self.0.push(state.lambdas.iter().map(|l| l / total).collect());
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // 1. The arm: a URDF file, validated into a planar chain of 6 revolute
    //    joints (link lengths 0.42, 0.35, 0.11, 0.04, 0.04, 0.03), then
    //    built as a rapier2d multibody.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/human.urdf");
    let morphology = Morphology::from_file(path)?;
    let arm = Arm::new(&morphology);
    println!(
        "{}: {} joints, link lengths {:.3?}",
        morphology.name,
        arm.dofs(),
        morphology.lengths()
    );

    // 2. One session with the paper's settings: 100 updates of K = 20
    //    rollouts, each joint exploring with its own Gaussian.
    let session = Session::new(&arm, [0.0, 0.85], SessionConfig::default(), 1)?;
    let mut shares = Shares::default();
    let record = session.run(&mut [&mut shares])?;

    // 3. What happened: which joint explores most, update by update.
    println!("\nrelative exploration per joint (shoulder first):");
    println!("update  j1   j2   j3   j4   j5   j6   total lambda");
    for u in [0, 2, 4, 6, 9, 14, 19, 29, 49, 99] {
        let row: Vec<String> = shares.0[u].iter().map(|s| format!("{s:.2}")).collect();
        println!(
            "{:>6}  {}  {:.2}",
            u + 1,
            row.join(" "),
            record.total_exploration()[u]
        );
    }
    println!(
        "\nthe hand ends at ({:.3}, {:.3}), {:.3} from the target (0, 0.85)",
        record.final_tip[0], record.final_tip[1], record.final_error
    );
    Ok(())
}
