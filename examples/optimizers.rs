//! Tutorial: is PDFF a property of PI^BB, or of optimisation in general?
//! E1 on the paper's three arms with four optimizers, the same targets and
//! session seeds for each ([`pdff::analysis::optimizers`]):
//!
//! * PI^BB, the paper's optimizer;
//! * CMA-ES proper, one covariance over all 30 weights with evolution paths
//!   (a joint's exploration: the trace of its block);
//! * the cross-entropy method (the 10 best samples weighted equally, the
//!   covariance around the new mean);
//! * a control with the covariances fixed: only the means learn;
//! * and PI^BB with its covariance fitted around the new mean, as CEM fits
//!   it: which of CEM's two differences from PI^BB matters.
//!
//! ```text
//! cargo run --release --example optimizers               # the 2013 preset
//! cargo run --release --example optimizers -- paper      # the paper preset
//! ```
//!
//! For each it prints the paper's peak order beside the freeing measure:
//! when each joint is freed (its share of the exploration above 1.5 x 1/6
//! for 5 updates), the freeing index (+1: strictly shoulder first) with its
//! 90 % bootstrap interval, and how well the arm learned to reach.

use pdff::analysis::freeing::FreeingRule;
use pdff::analysis::optimizers::compare_optimizers;
use pdff::prelude::*;
use pdff::study::Optimizer;
use pdff::study::{Silent, StudyConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let preset = match std::env::args().nth(1).as_deref() {
        None | Some("matlab2013") => Preset::Matlab2013,
        Some("paper") => Preset::Paper,
        Some(other) => return Err(format!("unknown preset '{other}': use paper or matlab2013").into()),
    };
    // 1. The paper's study of each arm: 20 targets x 10 sessions, 100 updates.
    let mut session = preset.config();
    session.kinematics = pdff::sim::Kinematics::Analytic;
    let study = StudyConfig::new(session, paper_targets(), 10, 1);
    let arms: Vec<(String, Morphology)> = PaperArm::ALL
        .iter()
        .map(|a| Ok((a.name().to_string(), Morphology::paper(*a)?)))
        .collect::<Result<_, pdff::error::Error>>()?;

    // 2. Every arm with every optimizer, judged by the default freeing rule.
    let started = std::time::Instant::now();
    let runs = compare_optimizers(
        &arms,
        &study,
        &Optimizer::WITH_DIAGNOSTIC,
        FreeingRule::default(),
        &Silent,
    )?;
    println!(
        "preset {}, {} sessions per arm and optimizer, {:.1} s\n",
        preset.name(),
        200,
        started.elapsed().as_secs_f64()
    );

    // 3. The table.
    println!(
        "{:<15} {:<27} {:<20} {:<34} {:<26} {:>7} {:>7}",
        "arm", "optimizer", "peak order", "freed at (j1..j6)", "freeing index [90 %]", "reached", "error"
    );
    for r in &runs {
        let f = &r.freeing;
        let order: Vec<String> = f.peak_order.iter().map(usize::to_string).collect();
        let freed: Vec<String> = f
            .joints
            .iter()
            .map(|j| j.freed_at.map_or("-".into(), |u| u.to_string()))
            .collect();
        let interval = f
            .bootstrap
            .index
            .map_or("".into(), |[a, b]| format!(" [{a:+.2}, {b:+.2}]"));
        let index = if f.index.rank_correlation.is_finite() {
            format!("{:+.2}{interval} ({})", f.index.rank_correlation, f.index.freed)
        } else {
            format!("undefined ({} freed)", f.index.freed)
        };
        println!(
            "{:<15} {:<27} {:<20} {:<34} {:<26} {:>6.0}% {:>7.3}",
            r.arm,
            r.optimizer.name(),
            order.join(","),
            freed.join(" "),
            index,
            100.0 * r.reached,
            r.median_error
        );
    }
    Ok(())
}
