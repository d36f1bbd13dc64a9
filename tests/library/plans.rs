//! The front door: every plan resolves any request into a study or a typed
//! error, never a panic; a plan owns its defaults, target selection, arm
//! naming and validation; and the errors name parameters, not flags.

use pdff::error::{Error, RequestError};
use pdff::model::{Morphology, PaperArm};
use pdff::reproduce::plan::{
    AblationPlan, Arms, LearnPlan, MapPlan, PaperPlan, SimulatePlan, StreamPlan, StudyPlan, SweepPlan,
};
use pdff::study::{Preset, SessionOptions, Silent};
use rand::{RngExt, SeedableRng};

/// A number from the awkward ones (0, 1, huge, negative, NaN, infinite)
/// or a plain one.
fn awkward_f64(rng: &mut impl rand::Rng) -> f64 {
    match rng.random_range(0..10) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => -1.0,
        3 => 0.0,
        4 => 1e300,
        5 => f64::MIN_POSITIVE,
        _ => rng.random_range(0.001..3.0),
    }
}

fn awkward_usize(rng: &mut impl rand::Rng) -> usize {
    match rng.random_range(0..8) {
        0 => 0,
        1 => usize::MAX,
        2 => 1 << 40,
        _ => rng.random_range(1..30),
    }
}

fn awkward_options(rng: &mut impl rand::Rng) -> SessionOptions {
    let mut o = SessionOptions::default();
    let maybe = |rng: &mut dyn rand::Rng| rng.random_bool(0.3);
    if maybe(rng) {
        o.preset = Some(if rng.random_bool(0.5) {
            Preset::Paper
        } else {
            Preset::Matlab2013
        });
    }
    if maybe(rng) {
        o.updates = Some(awkward_usize(rng));
    }
    if maybe(rng) {
        o.samples = Some(awkward_usize(rng));
    }
    if maybe(rng) {
        o.lambda_init = Some(awkward_f64(rng));
    }
    if maybe(rng) {
        o.lambda_min = Some(awkward_f64(rng));
    }
    if maybe(rng) {
        o.lambda_max = Some(awkward_f64(rng));
    }
    if maybe(rng) {
        o.h = Some(awkward_f64(rng));
    }
    if maybe(rng) {
        o.n_basis = Some(awkward_usize(rng));
    }
    if maybe(rng) {
        o.width = Some(awkward_f64(rng));
    }
    if maybe(rng) {
        o.dt = Some(awkward_f64(rng));
    }
    if maybe(rng) {
        o.dynamics.dynamic = true;
    }
    if maybe(rng) {
        o.dynamics.substeps = Some(awkward_usize(rng));
    }
    if maybe(rng) {
        o.dynamics.kp = Some(awkward_f64(rng));
    }
    o
}

/// Resolving a plan built from any numbers returns (never panics); what it
/// refuses is a typed error with a message.
#[test]
fn every_plan_resolves_any_request_or_says_why_not() {
    let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(34);
    let mut refused = 0;
    for case in 0..300 {
        let options = awkward_options(&mut rng);
        let mut study = StudyPlan::default();
        study.session = options.clone();
        study.targets = awkward_usize(&mut rng);
        study.sessions = awkward_usize(&mut rng);
        study.seed = if rng.random_bool(0.2) {
            u64::MAX
        } else {
            rng.random_range(0..100)
        };
        if rng.random_bool(0.2) {
            study.seeds = Some(vec![]);
        }
        if rng.random_bool(0.2) {
            let mut s = StreamPlan::new(pdff::observer::RerunSink::Off);
            s.session = [awkward_usize(&mut rng), awkward_usize(&mut rng)];
            s.timeout = awkward_f64(&mut rng);
            study.stream = Some(s);
        }
        let mut results: Vec<Result<(), Error>> = vec![study.resolve().map(|_| ())];
        let mut paper = PaperPlan::default();
        paper.study = study.clone();
        paper.draws = awkward_usize(&mut rng);
        results.push(paper.resolve(&Silent).map(|_| ()));
        let mut ablation = AblationPlan::default();
        ablation.session = options.clone();
        ablation.targets = awkward_usize(&mut rng);
        ablation.sessions = awkward_usize(&mut rng);
        results.push(ablation.resolve().map(|_| ()));
        let mut sweep = SweepPlan::default();
        sweep.session = options.clone();
        (sweep.from, sweep.to, sweep.steps) = (
            awkward_f64(&mut rng),
            awkward_f64(&mut rng),
            awkward_usize(&mut rng),
        );
        results.push(sweep.resolve().map(|_| ()));
        let mut map = MapPlan::default();
        map.session = options.clone();
        (map.min_joints, map.max_joints) = (awkward_usize(&mut rng), awkward_usize(&mut rng));
        (map.margin, map.hold) = (awkward_f64(&mut rng), awkward_usize(&mut rng));
        results.push(map.resolve().map(|_| ()));
        let mut mechanism = pdff::reproduce::plan::MechanismPlan::default();
        mechanism.session = options.clone();
        (mechanism.targets, mechanism.sessions) = (awkward_usize(&mut rng), awkward_usize(&mut rng));
        (mechanism.rule.margin, mechanism.rule.hold) = (awkward_f64(&mut rng), awkward_usize(&mut rng));
        results.push(mechanism.resolve().map(|_| ()));
        let mut robots = pdff::reproduce::plan::RobotsPlan::default();
        robots.session = options.clone();
        (robots.targets, robots.sessions) = (awkward_usize(&mut rng), awkward_usize(&mut rng));
        results.push(robots.resolve().map(|_| ()));
        let mut learn = LearnPlan::default();
        learn.session = options;
        let frame = if rng.random_bool(0.5) {
            pdff::learn::TargetFrame::Plane
        } else {
            pdff::learn::TargetFrame::Task
        };
        learn.target = pdff::learn::Target::new([awkward_f64(&mut rng), awkward_f64(&mut rng)], frame);
        results.push(learn.resolve().map(|_| ()));
        let mut simulate = SimulatePlan::default();
        // Short motions (a long one is refused or takes its time, not a panic).
        simulate.seconds = awkward_f64(&mut rng).min(0.05);
        simulate.dt = awkward_f64(&mut rng);
        simulate.angles = vec![awkward_f64(&mut rng); rng.random_range(0..8)];
        results.push(simulate.run().map(|_| ()));
        for r in results {
            if let Err(e) = r {
                refused += 1;
                assert!(!e.to_string().is_empty(), "case {case}");
            }
        }
    }
    assert!(refused > 300, "most awkward requests are refused: {refused}");
}

#[test]
fn a_plan_spreads_fewer_targets_over_the_papers_twenty_and_names_arms_by_their_files() {
    let mut plan = StudyPlan::default();
    plan.targets = 4;
    plan.arms = Arms::Files(vec![pdff_root().join("urdf/three_link.urdf")]);
    let r = plan.resolve().unwrap();
    let all = pdff::learn::paper_targets();
    assert_eq!(r.runs[0].config.targets, vec![all[0], all[5], all[10], all[15]]);
    assert_eq!(r.arms[0].0, "three_link");
    assert_eq!(r.seeds, vec![1]);
    assert_eq!(r.runs.len(), 2, "both presets by default");
    // Dynamic mode runs the paper preset alone (with its kinematic twin).
    plan.session.dynamics.dynamic = true;
    let r = plan.resolve().unwrap();
    assert_eq!(
        r.runs.iter().map(|run| run.label.as_str()).collect::<Vec<_>>(),
        ["paper", "paper_dynamic"]
    );
    // Two arms of one name are refused.
    plan.arms = Arms::Given(vec![
        ("a".into(), Morphology::paper(PaperArm::Human).unwrap()),
        ("a".into(), Morphology::paper(PaperArm::Equidistant).unwrap()),
    ]);
    let e = plan.resolve().unwrap_err();
    assert!(
        matches!(e, Error::Request(RequestError::DuplicateArm { .. })),
        "{e}"
    );
}

#[test]
fn plans_refuse_what_does_not_apply_naming_parameters_not_flags() {
    let mut said = Vec::new();
    let mut plan = StudyPlan::default();
    plan.session.dynamics.gravity = Some(pdff::sim::Gravity::Off);
    plan.session.dynamics.substeps = Some(2);
    let e = plan.resolve().unwrap_err().to_string();
    assert!(
        e.contains("`gravity`, `substeps` apply to dynamic mode only") && e.contains("`mode`"),
        "{e}"
    );
    said.push(e);
    let mut map = MapPlan::default();
    map.session.dynamics.dynamic = true;
    let e = map.resolve().unwrap_err().to_string();
    assert!(e.contains("the map runs kinematic studies only"), "{e}");
    said.push(e);
    let mut ablation = AblationPlan::default();
    ablation.session.preset = Some(Preset::Paper);
    let e = ablation.resolve().unwrap_err().to_string();
    assert!(e.contains("the ablation sets `preset` itself"), "{e}");
    said.push(e);
    let mut paper = PaperPlan::default();
    paper.study.session.optimizer = Some(pdff::study::Optimizer::CmaEs);
    let e = paper.resolve(&Silent).unwrap_err().to_string();
    assert!(
        e.contains("sets `optimizer` itself") && e.contains("(`map`)"),
        "{e}"
    );
    said.push(e);
    let mut shard = StudyPlan::default();
    shard.folder.shard = Some("1/2".parse().unwrap());
    shard.stream = Some(StreamPlan::new(pdff::observer::RerunSink::Spawn));
    let e = shard.resolve().unwrap_err().to_string();
    assert!(e.contains("`rerun` and `shard` exclude each other"), "{e}");
    said.push(e);
    let mut stream = StreamPlan::new(pdff::observer::RerunSink::Spawn);
    stream.session = [21, 1];
    plan = StudyPlan::default();
    plan.stream = Some(stream);
    let e = plan.resolve().unwrap_err().to_string();
    assert!(e.contains("invalid `rerun_session` = 21,1"), "{e}");
    said.push(e);
    for e in &said {
        assert!(!e.contains("--"), "a library error names no flag: {e}");
    }
}

fn pdff_root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}
