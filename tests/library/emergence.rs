//! Where PDFF emerges: the optimizer comparison (its control frees
//! nothing, PI^BB frees the human shoulder), CMA-ES sessions reproducible
//! on any number of threads, and sensitivity against freeing.

use pdff::analysis::arm_sensitivity;
use pdff::analysis::freeing::{FreeingRule, freeing};
use pdff::analysis::mechanism::sensitivity_freeing_correlation;
use pdff::analysis::optimizers::compare_optimizers;
use pdff::prelude::*;
use pdff::study::Optimizer;
use pdff::study::{Algorithm, Experiment, Silent, StudyConfig};

/// The 2013 preset on 5 of the paper's targets, 4 sessions each, 60 updates.
fn small_study() -> StudyConfig {
    let mut session = Preset::Matlab2013.config();
    session.kinematics = pdff::sim::Kinematics::Analytic;
    session.updates = 60;
    let targets: Vec<[f64; 2]> = paper_targets().into_iter().step_by(4).collect();
    StudyConfig::new(session, targets, 4, 1)
}

#[test]
fn the_fixed_control_frees_nothing_and_pibb_frees_the_human_shoulder() {
    let human = vec![("human".to_string(), Morphology::paper(PaperArm::Human).unwrap())];
    let optimizers = [
        Optimizer::PiBB,
        Optimizer::FixedSigma,
        Optimizer::CmaEs,
        Optimizer::CrossEntropy,
    ];
    let runs = compare_optimizers(
        &human,
        &small_study(),
        &optimizers,
        FreeingRule::default(),
        &Silent,
    )
    .unwrap();
    assert_eq!(runs.len(), 4);
    let [pibb, fixed, cma, cem] = [&runs[0], &runs[1], &runs[2], &runs[3]];
    assert_eq!(
        (pibb.optimizer, fixed.optimizer, cma.optimizer, cem.optimizer),
        (
            Optimizer::PiBB,
            Optimizer::FixedSigma,
            Optimizer::CmaEs,
            Optimizer::CrossEntropy
        )
    );
    // PI^BB: the shoulder is freed first, early.
    let shoulder = pibb.freeing.joints[0]
        .freed_at
        .expect("PI^BB frees the human shoulder");
    assert!(shoulder <= 10, "freed at {shoulder}");
    assert_eq!(pibb.freeing.peak_order.first(), Some(&1));
    // The control's exploration never changes: nothing is freed, in no
    // resample, and no joint peaks after update 1.
    assert!(
        fixed.freeing.joints.iter().all(|j| j.freed_at.is_none()),
        "{:?}",
        fixed.freeing.joints
    );
    assert_eq!(fixed.freeing.index.freed, 0);
    assert!(
        fixed
            .freeing
            .bootstrap
            .joints
            .iter()
            .all(|j| j.freed_fraction == 0.0)
    );
    assert!(
        fixed.freeing.peak_order.is_empty(),
        "{:?}",
        fixed.freeing.peak_order
    );
    // All but the cross-entropy method learn to reach in 60 updates (its
    // equal weights on the 10 best make smaller steps; measured: a median
    // error of 0.26 of the reach here).
    for r in [pibb, fixed, cma] {
        assert!(r.median_error < 0.05, "{:?}: {}", r.optimizer, r.median_error);
    }
    assert!(cem.median_error.is_finite() && cem.median_error < 1.0);
    assert!(
        pibb.reached > 0.8 && cma.reached > 0.8,
        "{} {}",
        pibb.reached,
        cma.reached
    );
}

#[test]
fn cmaes_studies_give_the_same_bits_on_one_thread_and_on_two() {
    let arm = Morphology::paper(PaperArm::Equidistant).unwrap();
    let mut study = small_study();
    study.session = Optimizer::CmaEs.session(&study.session);
    assert_eq!(study.session.algorithm, Algorithm::CmaEs);
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| Experiment::new(&arm, "equidistant", &study).run().unwrap())
    };
    let (one, two) = (on(1), on(2));
    let bits = |s: &pdff::study::ArmStudy| -> Vec<u64> {
        s.summary
            .mean_lambda
            .iter()
            .flatten()
            .map(|v| v.to_bits())
            .collect()
    };
    assert_eq!(bits(&one), bits(&two));
    assert_eq!(
        one.sessions[3].final_error.to_bits(),
        two.sessions[3].final_error.to_bits()
    );
    // CMA-ES's exploration is its own: not PI^BB's curves.
    let pibb = Experiment::new(&arm, "equidistant", &small_study())
        .run()
        .unwrap();
    assert_ne!(bits(&one), bits(&pibb));
}

#[test]
fn on_the_human_arm_the_most_sensitive_joints_are_freed_first() {
    let arm = Morphology::paper(PaperArm::Human).unwrap();
    let study = Experiment::new(&arm, "human", &small_study()).run().unwrap();
    let joints = freeing(&study.summary.mean_lambda, FreeingRule::default());
    let sensitivity = arm_sensitivity(&Arm::new(&arm).unwrap()).unwrap();
    // E2 falls from the shoulder to the hand on the human arm.
    assert!(sensitivity.windows(2).all(|w| w[0] > w[1]), "{sensitivity:?}");
    let c = sensitivity_freeing_correlation(&sensitivity, &joints, study.summary.mean_lambda.len());
    assert!(c > 0.5, "correlation {c} ({joints:?})");
}
