//! Tutorial: swap in your own arm. Any planar chain of revolute joints
//! described as a URDF file learns the same task.
//!
//! `cargo run --release --example custom_urdf -- urdf/three_link.urdf 0.3,0.5`
//! (arguments: the URDF file, and optionally the target x,y).
//! Write your own arm with `cargo run --release -- urdf --name mine --lengths 0.5,0.3,0.2 --out mine.urdf`.

use pdff::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "urdf/three_link.urdf".into());
    let target: Vec<f64> = args
        .next()
        .unwrap_or_else(|| "0.3,0.5".into())
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let [x, y] = target[..] else {
        return Err("the target is two numbers x,y".into());
    };
    // A bad file gets an error that names the joint or link to fix.
    let morphology = Morphology::from_file(&path)?;
    let arm = Arm::new(&morphology);
    let record = Session::new(&arm, [x, y], SessionConfig::default(), 1)?.run(&mut [])?;
    println!(
        "{path}: {} joints, reach error {:.4}",
        arm.dofs(),
        record.final_error
    );
    for (m, lambda) in record.final_lambdas.iter().enumerate() {
        let peak = record.lambda_of(m).iter().copied().fold(0.0, f64::max);
        println!("joint {}: peak lambda {peak:.3}, final {lambda:.3}", m + 1);
    }
    Ok(())
}
