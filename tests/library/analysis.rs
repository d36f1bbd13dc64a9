//! The paper's analyses E2 (sensitivity) and E3 (interactions) on the
//! shipped arms.

use crate::common::root;
use pdff::analysis::{interactions, sensitivity};
use pdff::prelude::*;
use pdff::sim::Kinematics;

fn arm(name: &str) -> Arm {
    Arm::new(&Morphology::from_file(root().join(format!("urdf/{name}.urdf"))).unwrap()).unwrap()
}

#[test]
fn sensitivity_decreases_from_proximal_to_distal_on_every_paper_arm() {
    for name in ["human", "equidistant", "inverted_human"] {
        let s = sensitivity(&arm(name), &paper_targets(), std::f64::consts::PI / 10.0).unwrap();
        eprintln!("{name}: {s:?}");
        assert!(s.windows(2).all(|w| w[0] > w[1]), "{name}: {s:?}");
        assert!(
            s[5] > 0.0,
            "{name}: turning towards the targets always helps: {s:?}"
        );
    }
}

#[test]
fn interaction_medians_are_ordered_human_equidistant_inverted() {
    let medians: Vec<f64> = ["human", "equidistant", "inverted_human"]
        .iter()
        .map(|n| {
            let r = interactions(
                &arm(n),
                Kinematics::Rapier,
                &paper_targets(),
                100,
                std::f64::consts::PI / 10.0,
                1,
            )
            .unwrap();
            eprintln!(
                "{n}: median {:.3}, (1,3) {:.3}, (1,6) {:.3}",
                r.median, r.ratio[0][2], r.ratio[0][5]
            );
            r.median
        })
        .collect();
    assert!(medians[0] > medians[1] && medians[1] > medians[2], "{medians:?}");
}

#[test]
fn impossible_analysis_parameters_are_errors_not_panics() {
    let human = arm("human");
    for sigma in [-0.1, 0.0, f64::NAN, f64::INFINITY] {
        assert!(
            interactions(&human, Kinematics::Rapier, &paper_targets(), 10, sigma, 1).is_err(),
            "sigma {sigma}"
        );
    }
    assert!(interactions(&human, Kinematics::Rapier, &[], 10, 0.3, 1).is_err());
    assert!(interactions(&human, Kinematics::Rapier, &paper_targets(), 0, 0.3, 1).is_err());
    // An absurd number of draws is refused at once, not run for ages.
    let err = interactions(&human, Kinematics::Analytic, &paper_targets(), usize::MAX, 0.3, 1)
        .unwrap_err()
        .to_string();
    assert!(err.contains("draws"), "{err}");
    assert!(sensitivity(&human, &[], 0.3).is_err());
    assert!(sensitivity(&human, &paper_targets(), f64::NAN).is_err());
}

#[test]
fn interactions_give_the_same_bits_on_one_thread_and_on_two() {
    // Every pair has its own stream and runs on whichever thread is free;
    // the ratios must not depend on which.
    let human = arm("human");
    let run = |threads: usize, seed: u64| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let r = pool
            .install(|| interactions(&human, Kinematics::Rapier, &paper_targets(), 20, 0.3, seed).unwrap());
        let mut bits: Vec<u64> = r.ratio.iter().flatten().map(|v| v.to_bits()).collect();
        bits.push(r.median.to_bits());
        bits
    };
    let one = run(1, 7);
    assert_eq!(one, run(2, 7));
    assert_ne!(one, run(2, 8), "the seed matters");
}

#[test]
fn interactions_are_the_same_with_rapier_and_with_closed_form_kinematics() {
    // The studies pose E3's arms by the closed form (3 times cheaper); it
    // agrees with rapier's to 1e-12, so a ranking can differ only where two
    // distances tie that closely. On the paper's arms, draws and seed, none
    // does: every ratio is the same number.
    for name in ["human", "equidistant", "inverted_human"] {
        let arm = arm(name);
        let by = |k: Kinematics| {
            let r = interactions(&arm, k, &paper_targets(), 100, std::f64::consts::PI / 10.0, 1).unwrap();
            r.ratio
                .iter()
                .flatten()
                .map(|v| v.to_bits())
                .collect::<Vec<u64>>()
        };
        assert_eq!(by(Kinematics::Rapier), by(Kinematics::Analytic), "{name}");
    }
}

#[test]
fn ragged_or_inconsistent_curves_give_errors_or_nothing_not_panics() {
    use pdff::analysis::freeing::{FreeingRule, freeing};
    use pdff::study::CurveStats;
    let ragged = vec![vec![1.0, 2.0], vec![1.0]];
    let err = CurveStats::of(&ragged).unwrap_err().to_string();
    assert!(err.contains("update 2 has 1 joints"), "{err}");
    let joints = freeing(&ragged, FreeingRule::default());
    assert_eq!(joints.len(), 2);
    // A motion with fewer times than rows has no period.
    let mut m = pdff::sim::Motion::default();
    m.angles = vec![vec![-1.0], vec![1.0], vec![-1.0], vec![1.0]];
    assert_eq!(m.period(0), None);
    assert_eq!(m.amplitude_rate(0), None);
    m.time = vec![0.0, 0.1, 0.2, 0.3];
    assert!(m.period(0).is_some());
}
