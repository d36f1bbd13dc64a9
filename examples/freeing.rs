//! Tutorial: when is each joint freed? The paper reads the freeing order off
//! the update at which each joint's relative exploration peaks; this example
//! puts that beside a measure a small bump cannot fool
//! ([`pdff::analysis::freeing`]): the first update from which a joint's
//! share stays above `margin / n` for `hold` updates, with 90 % bootstrap
//! intervals over the study's sessions, for the paper's three arms.
//!
//! ```text
//! cargo run --example freeing                 # the 2013 preset, 100 updates
//! cargo run --example freeing -- paper 200    # the paper preset, 200 updates
//! ```
//!
//! It ends with how the verdict depends on the rule and the run length:
//! the freeing index (Spearman's rank correlation of joint number and
//! freeing update; +1 is shoulder first) for margins 1.25, 1.5 and 2 and
//! holds 3, 5 and 10, then for the first 25, 50, 100 and 200 updates.

use pdff::analysis::freeing::{FreeingRule, bootstrap_freeing, freeing, freeing_index};
use pdff::prelude::*;
use pdff::study::{Experiment, StudyConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let preset = match args.next().as_deref() {
        None | Some("matlab2013") => Preset::Matlab2013,
        Some("paper") => Preset::Paper,
        Some(other) => return Err(format!("unknown preset '{other}': use paper or matlab2013").into()),
    };
    let updates: usize = args.next().map_or(Ok(100), |u| u.parse())?;

    // 1. The study: every arm, the paper's 20 targets x 10 sessions.
    let mut config = StudyConfig::new(preset.config(), paper_targets(), 10, 1);
    config.session.updates = updates;
    config.session.kinematics = pdff::sim::Kinematics::Analytic;
    let rule = FreeingRule::default();
    println!(
        "preset {}, {updates} updates, 200 sessions per arm; freed: share above {} x 1/n for {} updates",
        preset.name(),
        rule.margin,
        rule.hold
    );
    let mut studies = Vec::new();
    for arm in PaperArm::ALL {
        let morphology = Morphology::paper(arm)?;
        let study = Experiment::new(&morphology, arm.name(), &config).run()?;

        // 2. The paper's peak order and the freeing measure, side by side.
        let s = &study.summary;
        let joints = freeing(&s.mean_lambda, rule);
        let boot = bootstrap_freeing(&study.sessions, rule, 200, 1)?;
        println!("\n{} (paper's peak order {:?}):", arm.name(), s.order);
        for ((peak, j), b) in s.peaks.iter().zip(&joints).zip(&boot.joints) {
            let freed = match (j.freed_at, b.freed_at) {
                (Some(u), Some([lo, hi])) => format!("freed at {u:3} [{lo}-{hi}]"),
                (None, Some([lo, hi])) => format!(
                    "never freed (in {:.1} % of resamples: [{lo}-{hi}])",
                    100.0 * b.freed_fraction
                ),
                _ => "never freed".to_string(),
            };
            let centroid = j.excess_centroid.map_or("-".into(), |c| format!("{c:.1}"));
            println!(
                "  j{}: peak {:.2} @ {:3}   {freed:40} excess centroid {centroid}",
                peak.joint, peak.value, peak.update
            );
        }
        let index = freeing_index(&joints);
        let interval = boot
            .index
            .map_or("-".into(), |[a, b]| format!("[{a:+.2}, {b:+.2}]"));
        println!(
            "  freeing index {:+.2} over {} freed joints; 90 % interval {interval} over the {:.0} % of resamples \
             that free two or more",
            index.rank_correlation,
            index.freed,
            100.0 * boot.index_defined
        );
        studies.push((arm.name(), study));
    }

    // 3. How the verdict depends on the rule.
    println!("\nfreeing index (freed joints) by margin x hold:");
    println!(
        "{:20} {:>14} {:>14} {:>14}",
        "arm, margin", "hold 3", "hold 5", "hold 10"
    );
    for (name, study) in &studies {
        for margin in [1.25, 1.5, 2.0] {
            let cells: Vec<String> = [3, 5, 10]
                .into_iter()
                .map(|hold| {
                    let rule = FreeingRule::new(margin, hold)?;
                    let i = freeing_index(&freeing(&study.summary.mean_lambda, rule));
                    Ok(format!("{:+.2} ({})", i.rank_correlation, i.freed))
                })
                .collect::<Result<_, pdff::error::ParameterError>>()?;
            println!(
                "{:20} {:>14} {:>14} {:>14}",
                format!("{name}, {margin}"),
                cells[0],
                cells[1],
                cells[2]
            );
        }
    }

    // 4. How it depends on the run length: the first 50, 100, ... updates
    // of the same sessions (a session's first N updates do not depend on
    // how many follow), with the default rule.
    let lengths: Vec<usize> = [25, 50, 100, 200].into_iter().filter(|&n| n <= updates).collect();
    println!(
        "
freeing index (freed joints) by run length, default rule:"
    );
    print!("{:20}", "arm");
    for n in &lengths {
        print!(" {:>14}", format!("{n} updates"));
    }
    println!();
    for (name, study) in &studies {
        print!("{name:20}");
        for &n in &lengths {
            let first = &study.summary.mean_lambda[..n];
            let i = freeing_index(&freeing(first, rule));
            print!(" {:>14}", format!("{:+.2} ({})", i.rank_correlation, i.freed));
        }
        println!();
    }
    Ok(())
}
