//! Whole learning sessions: the arm reaches, exploration rises then falls,
//! a seed fixes every number.

use crate::common::root;
use pdff::prelude::*;
use pdff::study::Preset;

fn human() -> Morphology {
    Morphology::from_file(root().join("urdf/human.urdf")).unwrap()
}

/// Total exploration rises well above its start, peaks inside the session
/// and falls back below half its peak by the end.
fn rises_then_falls(total: &[f64]) -> Result<(), String> {
    let (peak_at, peak) =
        total.iter().copied().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |b, (i, v)| if v > b.1 { (i, v) } else { b },
        );
    let last = total[total.len() - 1];
    if peak > 10.0 * total[0] && (2..total.len() - 10).contains(&peak_at) && last < 0.5 * peak {
        Ok(())
    } else {
        Err(format!(
            "start {}, peak {peak} at {}, end {last}",
            total[0],
            peak_at + 1
        ))
    }
}

/// Every session reaches, and the total exploration of a single session
/// rises then falls in at least 90 % of the 40 sessions of four targets x
/// seeds 1-10. One session's curve is noisy (the paper's claim is about
/// the mean of 200): over seeds 1-20 of these targets, 1 of 80 sessions
/// of the first sampler and 3 of 80 of the second (issue #25) peak too late
/// or do not fall to half their peak by update 100; in seeds 1-10, 1 and 2
/// of 40. The second sampler's three are all at the far target (0.8, 0.2),
/// where the first had none: 3 in 20 against 0 in 20, Fisher's exact
/// p = 0.23.
#[test]
fn human_arm_reaches_the_paper_targets_and_exploration_rises_then_falls() {
    let arm = human();
    let mut shapes = Vec::new();
    for target in [[0.0, 0.85], [0.4, 0.6], [0.2, 0.4], [0.8, 0.2]] {
        for seed in 1..=10 {
            let record = Session::new(&arm, target, SessionConfig::default(), seed)
                .unwrap()
                .run(&mut [])
                .unwrap();
            assert!(
                record.final_error < 0.05,
                "{target:?}, seed {seed}: reach error {}",
                record.final_error
            );
            assert_eq!(record.lambdas.len(), 100);
            assert!(
                record.lambdas[0].iter().all(|&l| l == 0.05),
                "update 1 shows lambda_init"
            );
            assert!(record.mean_costs[99].total() < 0.1 * record.mean_costs[0].total());
            assert_eq!(record.sample_costs[0].len(), 20);
            shapes.push((target, seed, rises_then_falls(&record.total_exploration())));
        }
    }
    let falls = shapes.iter().filter(|s| s.2.is_ok()).count();
    let exceptions: Vec<_> = shapes.iter().filter(|s| s.2.is_err()).collect();
    assert!(
        falls >= 36,
        "{falls} of 40 sessions rise then fall; the others: {exceptions:?}"
    );
}

#[test]
fn same_seed_same_record_different_seed_different_record() {
    let arm = human();
    let run = |seed| {
        Session::new(&arm, [0.2, 0.6], SessionConfig::default(), seed)
            .unwrap()
            .run(&mut [])
            .unwrap()
    };
    let (a, b, c) = (run(3), run(3), run(4));
    assert_eq!(a, b);
    assert_ne!(a.lambdas, c.lambdas);
}

#[test]
fn observers_see_every_update_in_order() {
    use pdff::error::ObserverError;
    use pdff::optim::{Flow, Observer, UpdateState};
    #[derive(Default)]
    struct Log(Vec<(char, usize, f64)>);
    impl Observer<Cost> for Log {
        fn observe_init(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
            self.0.push(('i', s.update, s.lambdas[0]));
            Ok(Flow::Continue)
        }
        fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
            assert_eq!(s.samples.len(), 20);
            assert!((s.weights.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            self.0.push(('u', s.update, s.lambdas[0]));
            Ok(Flow::Continue)
        }
        fn observe_final(&mut self, s: &UpdateState<'_, Cost>) -> Result<(), ObserverError> {
            self.0.push(('f', s.update, s.lambdas[0]));
            Ok(())
        }
    }
    let arm = human();
    let config = {
        let mut c = SessionConfig::default();
        c.updates = 5;
        c
    };
    let mut log = Log::default();
    let record = Session::new(&arm, [0.0, 0.85], config, 1)
        .unwrap()
        .run(&mut [&mut log])
        .unwrap();
    let kinds: Vec<(char, usize)> = log.0.iter().map(|(k, u, _)| (*k, *u)).collect();
    assert_eq!(
        kinds,
        vec![
            ('i', 1),
            ('u', 1),
            ('u', 2),
            ('u', 3),
            ('u', 4),
            ('u', 5),
            ('f', 6)
        ]
    );
    assert_eq!(log.0[1].2, 0.05);
    assert_eq!(log.0[6].2, record.final_lambdas[0]);
    let err = record.lambda_of(6).unwrap_err().to_string();
    assert!(err.contains("joint") && err.contains("6 of 6"), "{err}");
    assert_eq!(
        record.lambda_of(0).unwrap(),
        log.0[1..6].iter().map(|x| x.2).collect::<Vec<_>>()
    );
}

#[test]
fn any_chain_learns_ten_and_three_joints() {
    for (file, target) in [
        ("urdf/equidistant_10dof.urdf", [0.2, 0.6]),
        ("urdf/three_link.urdf", [0.4, 0.4]),
    ] {
        let arm = Morphology::from_file(root().join(file)).unwrap();
        let record = Session::new(&arm, target, SessionConfig::default(), 2)
            .unwrap()
            .run(&mut [])
            .unwrap();
        assert!(record.final_error < 0.05, "{file}: {}", record.final_error);
        assert_eq!(record.final_lambdas.len(), arm.dofs());
    }
}

#[test]
fn bad_session_parameters_are_refused() {
    let arm = human();
    let zero_updates = {
        let mut c = SessionConfig::default();
        c.updates = 0;
        c
    };
    assert!(Session::new(&arm, [0.0, 0.85], zero_updates, 1).is_err());
    assert!(Session::new(&arm, [f64::NAN, 0.85], SessionConfig::default(), 1).is_err());
    let mut negative_weight = SessionConfig::default();
    negative_weight.cost.reach_weight = -1.0;
    assert!(Session::new(&arm, [0.0, 0.85], negative_weight, 1).is_err());
}

#[test]
fn an_observer_can_stop_a_run_and_a_failing_one_stops_it_with_its_error() {
    use pdff::error::{Error, ObserverError};
    use pdff::optim::{Flow, Observer, UpdateState};
    struct StopAt(usize);
    impl Observer<Cost> for StopAt {
        fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
            Ok(if s.update == self.0 {
                Flow::Stop
            } else {
                Flow::Continue
            })
        }
    }
    let arm = human();
    let session = Session::new(&arm, [0.0, 0.85], SessionConfig::default(), 1).unwrap();
    let record = session.run(&mut [&mut StopAt(7)]).unwrap();
    assert_eq!(record.lambdas.len(), 7, "update 7 is the last");
    let full = session.run(&mut []).unwrap();
    assert_eq!(
        record.lambdas[..],
        full.lambdas[..7],
        "stopping changes nothing before"
    );
    struct Fail;
    impl Observer<Cost> for Fail {
        fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
            if s.update == 3 {
                return Err(ObserverError::new("the disk is full"));
            }
            Ok(Flow::Continue)
        }
    }
    match session.run(&mut [&mut Fail]) {
        Err(Error::Observer(e)) => assert!(e.to_string().contains("the disk is full"), "{e}"),
        other => panic!("expected the observer's error, got {other:?}"),
    }
}

#[test]
fn no_morphology_without_joints_or_with_a_broken_link_can_be_made() {
    // A morphology's invariants hold by construction: there is no way to
    // build one without joints, or to edit one into an invalid arm.
    assert!(matches!(
        Morphology::planar_chain("empty", &[]),
        Err(pdff::error::MorphologyError::NoMovableJoint)
    ));
    let arm = human();
    assert!(matches!(
        arm.with_link(6, |l| l.length = 0.1),
        Err(pdff::error::MorphologyError::NoSuchIndex {
            index: 6,
            count: 6,
            ..
        })
    ));
    assert!(arm.with_link(2, |l| l.length = 0.0).is_err());
    assert!(arm.with_link(2, |l| l.mass = f64::NAN).is_err());
    assert!(arm.with_joint(0, |j| j.sign = 0.5).is_err());
    // An edit that keeps the arm valid gives a valid arm.
    let heavier = arm.with_link(0, |l| l.mass *= 2.0).unwrap();
    assert_eq!(heavier.links()[0].mass, 2.0 * arm.links()[0].mass);
    assert!(Session::new(&heavier, [0.0, 0.5], SessionConfig::default(), 1).is_ok());
}

#[test]
fn sessions_sharing_one_arm_give_the_numbers_of_sessions_building_their_own() {
    let m = human();
    let arm = Arm::new(&m).unwrap();
    for preset in [Preset::Paper, Preset::Matlab2013] {
        let config = {
            let mut c = preset.config();
            c.updates = 15;
            c
        };
        for (seed, target) in [(1, [0.0, 0.85]), (2, [0.4, 0.5])] {
            let session = Session::new(&m, target, config.clone(), seed).unwrap();
            assert_eq!(
                session.run_on(&arm, &mut []).unwrap(),
                session.run(&mut []).unwrap()
            );
        }
    }
    // An arm of another morphology is refused, naming both.
    let other = Morphology::from_file(root().join("urdf/equidistant.urdf")).unwrap();
    let session = Session::new(&other, [0.0, 0.85], SessionConfig::default(), 1).unwrap();
    let e = session.run_on(&arm, &mut []).unwrap_err().to_string();
    assert!(e.contains("human") && e.contains("equidistant"), "{e}");
}
