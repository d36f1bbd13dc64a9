//! Why PDFF emerges (`pdff mechanism`): the covariance learning rate and
//! CMA-ES's block options do what they say, the study's controls behave as
//! they must (fixed σ frees nothing; PI^BB at rate 1 on the old mean is
//! the E1 study, index and interval alike), and the study shards and
//! resumes bit for bit.

use pdff::analysis::covariance::{Cell, Centre, Rate};
use pdff::analysis::freeing::{ArmFreeing, FreeingRule};
use pdff::optim::{AskTell, CmaEs, CmaEsOptions, PiBB, PiBBConfig, Samples, rank_mu_rate};
use pdff::prelude::*;
use pdff::reproduce::plan::{Arms, Folder, MechanismPlan};
use pdff::study::{Experiment, Shard, Silent};
use rand::SeedableRng;

use crate::common;

/// One update of a 1-joint, 2-weight PI^BB with `rate`, from the same
/// samples and costs: its covariance.
fn covariance_after_one_update(rate: f64) -> Vec<f64> {
    let mut config = PiBBConfig::default();
    config.samples = 3;
    config.covariance_rate = rate;
    config.bounds.floor = 1e-9;
    let mut pibb = PiBB::new(config, 1, 2).unwrap();
    let samples = vec![vec![1.0, 0.0], vec![0.0, 2.0], vec![-1.0, 1.0]];
    pibb.tell(&samples, &[1.0, 2.0, 3.0]).unwrap();
    pibb.distributions()[0].covariance().as_slice().to_vec()
}

#[test]
fn a_covariance_rate_blends_the_estimate_into_the_old_covariance() {
    let replaced = covariance_after_one_update(1.0);
    let halfway = covariance_after_one_update(0.5);
    let start = PiBBConfig::default().lambda_init;
    let identity = [start, 0.0, 0.0, start];
    for ((h, r), i) in halfway.iter().zip(&replaced).zip(identity) {
        assert!((h - 0.5 * (r + i)).abs() < 1e-12, "{halfway:?} from {replaced:?}");
    }
    assert_ne!(halfway, replaced);
}

#[test]
fn an_impossible_covariance_rate_is_refused_by_name() {
    for rate in [0.0, -0.5, 1.5, f64::NAN] {
        let mut config = PiBBConfig::default();
        config.covariance_rate = rate;
        let e = PiBB::new(config, 2, 3).unwrap_err();
        assert_eq!(e.name, "covariance_rate", "{rate}: {e}");
    }
    let mut o = CmaEsOptions::default();
    o.rank_mu_rate = Some(0.0);
    let e = CmaEs::with_options(10, 0.05, 2, 3, o).unwrap_err();
    assert_eq!(e.name, "rank_mu_rate");
}

#[test]
fn cma_es_blocks_keep_joints_apart_and_a_fixed_step_size_stays() {
    let mut o = CmaEsOptions::default();
    o.blocks = true;
    o.rank_mu_rate = Some(1.0);
    o.fixed_step_size = true;
    let mut es = CmaEs::with_options(10, 0.05, 3, 2, o).unwrap();
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(3);
    let (mut samples, mut weights) = (Samples::default(), Vec::new());
    let sigma = es.sigma();
    for _ in 0..5 {
        es.ask_into(&mut rng, &mut samples);
        let costs: Vec<f64> = samples.rows().map(|x| x.iter().sum::<f64>()).collect();
        es.weigh(&costs, &mut weights).unwrap();
        es.update_samples(&samples, &weights).unwrap();
    }
    assert_eq!(es.sigma(), sigma);
    let c = es.covariance();
    for i in 0..6 {
        for j in 0..6 {
            if i / 2 != j / 2 {
                assert_eq!(c[(i, j)], 0.0, "entry ({i}, {j})");
            }
        }
    }
    assert!(c[(0, 1)] != 0.0, "within a block the weights correlate");
    // CMA-ES proper in the same run adapts its step size.
    let mut proper = CmaEs::new(10, 0.05, 3, 2).unwrap();
    proper.ask_into(&mut rng, &mut samples);
    let costs: Vec<f64> = samples.rows().map(|x| x.iter().sum::<f64>()).collect();
    proper.weigh(&costs, &mut weights).unwrap();
    proper.update_samples(&samples, &weights).unwrap();
    assert_ne!(proper.sigma(), sigma);
    assert!((rank_mu_rate(30, 20) - 0.008).abs() < 5e-4);
}

/// The mechanism study of the human arm on 4 targets x 3 sessions, the
/// paper preset, into `dir`.
fn small_plan(dir: &std::path::Path) -> MechanismPlan {
    let mut plan = MechanismPlan::default();
    plan.arms = Arms::Files(vec![common::root().join("urdf/human.urdf")]);
    plan.presets = vec![Preset::Paper];
    plan.targets = 4;
    plan.sessions = 3;
    plan.folder = Folder::new(dir);
    plan
}

#[test]
fn the_controls_behave_as_they_must() {
    let dir = tempfile::tempdir().unwrap();
    let plan = small_plan(dir.path());
    let m = plan.resolve().unwrap();
    let done = plan.run(&Silent).unwrap().complete().unwrap();
    assert_eq!(done.rows.len(), Cell::all().len());
    // Fixed σ: its exploration never changes, so nothing is freed.
    let fixed = done.rows.iter().find(|r| r.cell == Cell::FixedSigma).unwrap();
    assert_eq!(fixed.freeing.freed, 0, "{:?}", fixed.freeing);
    // PI^BB at rate 1 on the old mean is the E1 study of the same seeds.
    let pibb = done
        .rows
        .iter()
        .find(|r| {
            r.cell
                == Cell::PiBB {
                    centre: Centre::OldMean,
                    rate: Rate::Value(1.0),
                }
        })
        .unwrap();
    let (name, morphology) = &m.arms[0];
    let e1 = Experiment::new(morphology, name, &m.presets[0].1).run().unwrap();
    let freeing = ArmFreeing::of(&e1, FreeingRule::default(), 1).unwrap().columns();
    assert_eq!(pibb.freeing.freed_at, freeing.freed_at);
    assert_eq!(pibb.freeing.index.to_bits(), freeing.index.to_bits());
    assert_eq!(pibb.freeing.interval, freeing.interval);
    assert_eq!(pibb.reached, e1.summary.reached);
    assert!(
        pibb.freeing.freed >= 1,
        "PI^BB frees the human shoulder: {:?}",
        pibb.freeing
    );
    // The files a reader opens.
    let folder = dir.path().join("mechanism");
    let csv = std::fs::read_to_string(folder.join("mechanism.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + Cell::all().len());
    let md = std::fs::read_to_string(folder.join("MECHANISM.md")).unwrap();
    assert!(md.contains(&done.conclusion[0]), "{md}");
    assert!(
        std::fs::read_to_string(folder.join("mechanism.svg"))
            .unwrap()
            .starts_with("<svg")
    );
}

#[test]
fn the_mechanism_study_shards_and_resumes_bit_for_bit() {
    let whole = tempfile::tempdir().unwrap();
    let plan = small_plan(whole.path());
    plan.run(&Silent).unwrap().complete().unwrap();
    let sharded = tempfile::tempdir().unwrap();
    let mut shard_plan = small_plan(sharded.path());
    for i in 1..=2 {
        shard_plan.folder.shard = Some(Shard::new(i, 2).unwrap());
        assert!(shard_plan.run(&Silent).unwrap().complete().is_none());
    }
    shard_plan.folder.shard = None;
    shard_plan.folder.resume = true;
    let done = shard_plan.run(&Silent).unwrap().complete().unwrap();
    assert_eq!(
        done.resumed,
        Cell::all().len(),
        "every piece read from the shards"
    );
    for file in ["mechanism.csv", "MECHANISM.md", "mechanism.svg"] {
        let a = std::fs::read(whole.path().join("mechanism").join(file)).unwrap();
        let b = std::fs::read(sharded.path().join("mechanism").join(file)).unwrap();
        assert!(a == b, "{file} differs");
    }
}

#[test]
fn the_mechanism_plan_refuses_what_its_cells_set() {
    let dir = tempfile::tempdir().unwrap();
    let mut plan = small_plan(dir.path());
    plan.session.optimizer = Some(pdff::study::Optimizer::CmaEs);
    let e = plan.resolve().unwrap_err().to_string();
    assert!(e.contains("optimizer"), "{e}");
    let mut plan = small_plan(dir.path());
    plan.session.dynamics.dynamic = true;
    assert!(plan.resolve().is_err());
    assert!(!dir.path().join("mechanism").exists(), "nothing written");
}

#[test]
fn the_example_robots_compiled_in_are_the_files_in_urdf_robots() {
    use pdff::model::{ExampleRobot, Selection};
    for robot in ExampleRobot::ALL {
        let selection = robot.joints().map_or_else(Selection::all, Selection::joints);
        let from_file = Morphology::loader()
            .selection(selection)
            .file(
                common::root()
                    .join("urdf/robots")
                    .join(format!("{}.urdf", robot.name())),
            )
            .unwrap();
        let compiled = robot.morphology().unwrap();
        assert_eq!(compiled.dofs(), from_file.dofs(), "{}", robot.name());
        assert_eq!(
            compiled.total_length(),
            from_file.total_length(),
            "{}",
            robot.name()
        );
        assert_eq!(compiled.joints(), from_file.joints(), "{}", robot.name());
        assert_eq!(
            compiled.info().world_up,
            from_file.info().world_up,
            "{}",
            robot.name()
        );
    }
}

#[test]
fn the_robots_plan_runs_the_same_seeds_in_both_modes_and_refuses_bad_values() {
    use pdff::analysis::robots::RobotMode;
    use pdff::model::ExampleRobot;
    use pdff::reproduce::plan::RobotsPlan;
    let dir = tempfile::tempdir().unwrap();
    let mut plan = RobotsPlan::default();
    plan.robots = vec![ExampleRobot::Rrbot];
    plan.arms = Arms::Files(vec![]);
    plan.targets = 2;
    plan.sessions = 2;
    plan.session.updates = Some(30);
    plan.folder = Folder::new(dir.path());
    let r = plan.resolve().unwrap();
    assert_eq!(r.kinematic.targets, r.dynamic.targets);
    assert_eq!(r.kinematic.seed, r.dynamic.seed);
    assert!(matches!(r.dynamic.session.mode, pdff::study::Mode::Dynamic(_)));
    assert!(matches!(r.kinematic.session.mode, pdff::study::Mode::Kinematic));
    let done = plan.run(&Silent).unwrap().complete().unwrap();
    let modes: Vec<RobotMode> = done.rows.iter().map(|r| r.mode).collect();
    assert_eq!(modes, RobotMode::BOTH);
    assert_eq!(done.rows[0].gravity, 0.0);
    assert!((done.rows[1].gravity - pdff::sim::STANDARD_GRAVITY).abs() < 1e-9);
    // The kinematic row is the E1 study of the same seeds.
    let e1 = Experiment::new(&r.robots[0].morphology, "rrbot", &r.kinematic)
        .run()
        .unwrap();
    assert_eq!(done.rows[0].reached, e1.summary.reached);
    let mut bad = plan.clone();
    bad.sessions = 0;
    assert!(bad.resolve().is_err());
    let mut bad = plan.clone();
    bad.arms = Arms::Files(vec![common::root().join("urdf/robots/rrbot.urdf")]);
    let e = bad.resolve().unwrap_err().to_string();
    assert!(e.contains("rrbot"), "two arms named rrbot: {e}");
}
