//! A fixed workload for a profiler: `N` kinematic sessions (100 updates x
//! K = 20) of the human arm with the studies' closed-form kinematics, one
//! seed each, for the preset named by the second argument (`paper` or
//! `matlab2013`). The session of `benches/rollout.rs`, many times.
//!
//! ```text
//! cargo build --release -p pdff-benches --example profile_session
//! valgrind --tool=callgrind target/release/examples/profile_session 20 matlab2013
//! ```
//! Instruction counts do not depend on the machine's load, so two builds
//! compare by them where timings drown in noise (README, "Speed and memory").

use pdff::prelude::*;
use pdff::sim::Kinematics;
use pdff::study::Preset;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: u64 = args
        .next()
        .map(|a| a.parse().expect("the number of sessions"))
        .unwrap_or(20);
    let preset = match args.next().as_deref() {
        None | Some("paper") => Preset::Paper,
        Some("matlab2013") => Preset::Matlab2013,
        Some(other) => panic!("unknown preset {other}: paper or matlab2013"),
    };
    let m = Morphology::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../urdf/human.urdf"))
        .expect("human.urdf loads");
    let config = {
        let mut c = preset.config();
        c.kinematics = Kinematics::Analytic;
        c
    };
    let mut error = 0.0;
    for seed in 0..n {
        let record = Session::new(&m, [0.0, 0.85], config.clone(), seed)
            .and_then(|s| s.run(&mut []))
            .expect("the session runs");
        error += record.final_error;
    }
    println!("{n} sessions, mean final error {}", error / n as f64);
}
