//! Beyond the paper: the authors' code as a reference, claims over seeds,
//! the ablation's design.

use pdff::analysis::ablation::{VARIANTS, variant_config};
use pdff::analysis::{ArmCurves, Claim, SeedRun, replicate};
use pdff::prelude::*;
use pdff::sim::Kinematics;
use pdff::study::{Experiment, Preset, StudyConfig};

use crate::common::root;

/// The 2013 preset's full E1 study (3 arms x 20 targets x 10 sessions)
/// with seeds 1, 2 and 3: its distance to the authors' code's curves lies
/// within the seed-to-seed noise. Why these numbers: both are distances
/// between two independent 200-session means (pdff's and the authors',
/// or two pdff seeds), so if pdff implements the code's choices they have
/// the same expectation. Three seeds give three seed-to-seed pairs, a
/// narrow sample of a noisy quantity, so the test allows the mean distance
/// to the authors to exceed the largest seed-to-seed distance by 25%
/// (measured with seeds 1-4: to the authors 0.018 / 0.020 / 0.023, seed to
/// seed at most 0.025 / 0.023 / 0.022 for the human / equidistant /
/// inverted arm). The paper preset, a different algorithm, must be far
/// farther from the code's curves than every 2013 seed, on the human arm
/// (where the presets differ most) by more than twice the noise floor:
/// that shows the measure can tell (measured: paper preset 0.059 / 0.037
/// for the human / equidistant arm).
#[test]
fn the_2013_preset_is_as_close_to_the_authors_code_as_two_seeds_are_to_each_other() {
    let arms: Vec<(String, Morphology)> = ["human", "equidistant", "inverted_human"]
        .iter()
        .map(|n| {
            (
                n.to_string(),
                Morphology::from_file(root().join(format!("urdf/{n}.urdf"))).unwrap(),
            )
        })
        .collect();
    let run = |preset: Preset, seed: u64| -> SeedRun {
        let config = {
            let mut c = StudyConfig::default();
            c.session = {
                let mut c = preset.config();
                c.kinematics = Kinematics::Analytic;
                c
            };
            c.seed = seed;
            c
        };
        let curves = arms
            .iter()
            .map(|(n, m)| {
                ArmCurves::new(
                    n.clone(),
                    Experiment::new(m, n, &config).run().unwrap().summary.mean_lambda,
                )
            })
            .collect();
        SeedRun::new(seed, vec![(preset.name().to_string(), curves)], vec![])
    };
    let code: Vec<SeedRun> = (1..=3).map(|s| run(Preset::Matlab2013, s)).collect();
    let r = replicate(&code).unwrap();
    assert_eq!(r.authors.len(), 3);
    for a in &r.authors {
        eprintln!(
            "{}: to the authors {:.4} [{:.4}-{:.4}], seed to seed {:.4} [{:.4}-{:.4}], correlation {:.3}",
            a.arm,
            a.to_authors.mean,
            a.to_authors.min,
            a.to_authors.max,
            a.seed_to_seed.mean,
            a.seed_to_seed.min,
            a.seed_to_seed.max,
            a.total_correlation.mean
        );
        assert!(
            a.to_authors.mean <= 1.25 * a.seed_to_seed.max,
            "{}: {:.4} against a noise floor of {:.4}",
            a.arm,
            a.to_authors.mean,
            a.seed_to_seed.max
        );
        assert!(
            a.total_correlation.min > 0.95,
            "{}: the totals rise and fall together",
            a.arm
        );
    }
    let paper = replicate(&[run(Preset::Paper, 1)]).unwrap();
    for (p, c) in paper.authors.iter().zip(&r.authors) {
        eprintln!(
            "paper preset, {}: to the authors {:.4}, correlation {:.3}",
            p.arm, p.to_authors.mean, p.total_correlation.mean
        );
        assert!(
            p.to_authors.mean > c.to_authors.max,
            "{}: the paper preset ({:.4}) should be farther from the code's curves than any 2013 seed ({:.4})",
            p.arm,
            p.to_authors.mean,
            c.to_authors.max
        );
        if p.arm == "human" {
            assert!(
                p.to_authors.mean > 2.0 * c.seed_to_seed.max,
                "human: the presets differ most here ({:.4} against a noise floor of {:.4})",
                p.to_authors.mean,
                c.seed_to_seed.max
            );
        }
    }
}

/// Mean curves whose relative peaks come where `peaks` says: joint m gets a
/// bump of `height` at update `peaks[m].0` (from 1) over a flat 1.
fn curves(peaks: &[(usize, f64)], total_bump: usize) -> Vec<Vec<f64>> {
    (1..=100)
        .map(|u| {
            let base = if u == total_bump { 3.0 } else { 1.0 };
            peaks
                .iter()
                .map(|&(at, height)| if at == u { base * height } else { base })
                .collect()
        })
        .collect()
}

#[test]
fn claim_fractions_from_hand_made_seeds() {
    // Seed a: the human arm frees 1, 2, 3 in order (7, 18, 27), the shoulder
    // highest; the total peaks at 22. Seed b: joint 3 before joint 2, total
    // at 10. Seed c: as a, but joint 2 peaks highest.
    let human = |j2: (usize, f64), j3: (usize, f64), total: usize| {
        curves(&[(7, 9.0), j2, j3, (40, 2.0), (50, 2.0), (60, 2.0)], total)
    };
    let flat = curves(&[(5, 1.2), (6, 1.2), (7, 1.2), (8, 1.2), (9, 1.2), (10, 1.2)], 22);
    let inverted = curves(
        &[(5, 1.5), (6, 1.5), (7, 1.5), (8, 1.5), (9, 1.5), (50, 12.0)],
        22,
    );
    let seed = |s: u64, human_curves: Vec<Vec<f64>>, e3: [f64; 3]| {
        SeedRun::new(
            s,
            vec![(
                "p".to_string(),
                vec![
                    ArmCurves::new("human", human_curves),
                    ArmCurves::new("equidistant", flat.clone()),
                    ArmCurves::new("inverted_human", inverted.clone()),
                ],
            )],
            vec![
                ("human".into(), e3[0]),
                ("equidistant".into(), e3[1]),
                ("inverted_human".into(), e3[2]),
            ],
        )
    };
    let runs = [
        seed(1, human((18, 5.0), (27, 3.0), 22), [0.9, 0.8, 0.7]),
        seed(2, human((27, 5.0), (18, 3.0), 10), [0.9, 0.7, 0.8]),
        seed(3, human((18, 12.0), (27, 3.0), 22), [0.9, 0.8, 0.7]),
    ];
    let r = replicate(&runs).unwrap();
    let fraction = |c: Claim| {
        let f = r.claims.iter().find(|f| f.claim == c).unwrap();
        (f.holds, f.seeds)
    };
    assert_eq!(fraction(Claim::HumanProximodistal), (2, 3));
    assert_eq!(fraction(Claim::HumanShoulderHighest), (2, 3));
    assert_eq!(fraction(Claim::EquidistantFlat), (3, 3));
    assert_eq!(fraction(Claim::InvertedDistalPeak), (3, 3));
    assert_eq!(fraction(Claim::InvertedOthersLow), (3, 3));
    assert_eq!(fraction(Claim::TotalHuman), (2, 3));
    assert_eq!(fraction(Claim::InteractionsOrdered), (2, 3));
    let verdict = |c: Claim| r.claims.iter().find(|f| f.claim == c).unwrap().verdict();
    assert_eq!(verdict(Claim::EquidistantFlat), "robust");
    assert_eq!(verdict(Claim::HumanProximodistal), "seed-dependent");
    // Peaks as mean and range; the orders with their counts.
    let human = &r.arms[0];
    assert_eq!(
        (human.peak_updates[1].min, human.peak_updates[1].max),
        (18.0, 27.0)
    );
    assert!((human.peak_updates[1].mean - 21.0).abs() < 1e-12);
    assert_eq!(human.orders[0], (vec![1, 2, 3, 4, 5, 6], 2));
    // Runs of different arms are refused.
    let mut odd = runs[0].clone();
    odd.presets[0].1.pop();
    assert!(replicate(&[runs[0].clone(), odd]).is_err());
    assert!(replicate(&[]).is_err());
}

#[test]
fn the_ablation_has_128_distinct_configurations() {
    let base = {
        let mut c = Preset::Paper.config();
        c.kinematics = Kinematics::Analytic;
        c
    };
    let configs: Vec<SessionConfig> = (0..VARIANTS).map(|i| variant_config(i, &base)).collect();
    for i in 0..VARIANTS {
        for j in 0..i {
            assert_ne!(configs[i], configs[j], "variants {i} and {j}");
        }
    }
    assert_eq!(configs[0].optimizer, Preset::Paper.config().optimizer);
    assert_eq!(configs[VARIANTS - 1].cost, Preset::Matlab2013.config().cost);
}
