//! The optimisation study (E1): structural facts of the aggregate that can
//! fail, reproducibility across thread counts, and the files it writes.

use pdff::prelude::*;
use pdff::sim::Kinematics;
use pdff::study::Preset;
use pdff::study::{ArmStudy, ArmSummary, Experiment, StudyConfig, session_seed};

fn human() -> Morphology {
    Morphology::paper(PaperArm::Human).unwrap()
}

fn study(arm: &Morphology, preset: Preset, sessions: usize, updates: usize, threads: usize) -> ArmStudy {
    let mut session = preset.config();
    session.updates = updates;
    session.kinematics = Kinematics::Analytic;
    let config = {
        let mut c = StudyConfig::default();
        c.session = session;
        c.sessions_per_target = sessions;
        c
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| Experiment::new(arm, "human", &config).run())
        .unwrap()
}

/// The shoulder's relative exploration peaks highest, and before every
/// other joint that is ever freed: a joint whose peak stays within 10% of
/// the share it starts with (1/M) is frozen throughout, and where its flat
/// curve happens to be highest means nothing (the paper's footnote on
/// joint 6).
fn shoulder_first_and_highest(s: &ArmSummary) -> Result<(), String> {
    let start = 1.0 / s.peaks.len() as f64;
    let j1 = s.peaks[0];
    for p in &s.peaks[1..] {
        if p.value >= j1.value {
            return Err(format!(
                "joint {} peaks higher than the shoulder: {:?}",
                p.joint, s.peaks
            ));
        }
        if p.update <= j1.update && p.value > 1.1 * start {
            return Err(format!(
                "joint {} is freed before the shoulder: {:?}",
                p.joint, s.peaks
            ));
        }
    }
    Ok(())
}

fn rises_then_falls(total: &[f64]) -> Result<(), String> {
    let (at, peak) =
        total.iter().copied().enumerate().fold(
            (0, f64::NEG_INFINITY),
            |b, (i, v)| if v > b.1 { (i, v) } else { b },
        );
    let end = total[total.len() - 1];
    if peak > 5.0 * total[0] && at > 0 && at < total.len() / 2 && end < 0.5 * peak {
        Ok(())
    } else {
        Err(format!(
            "start {}, peak {peak} at update {}, end {end}",
            total[0],
            at + 1
        ))
    }
}

#[test]
fn reduced_study_2013_preset_frees_the_shoulder_first_and_exploration_rises_then_falls() {
    // 20 targets x 3 sessions x 50 updates of the preset that reproduces the paper.
    let s = study(&human(), Preset::Matlab2013, 3, 50, 2);
    assert_eq!(s.sessions.len(), 60);
    shoulder_first_and_highest(&s.summary).unwrap();
    rises_then_falls(&s.summary.total).unwrap();
    // Update 1 shows lambda_init everywhere: the relative share is 1/6.
    assert!(
        s.summary.relative[0]
            .iter()
            .all(|r| (r - 1.0 / 6.0).abs() < 1e-12)
    );
}

#[test]
fn full_human_study_paper_preset_frees_the_shoulder_first() {
    // The paper preset's sessions are far noisier (see the guide, chapter *What the study shows*), so its
    // structural facts are checked on the full 200-session study.
    let s = study(&human(), Preset::Paper, 10, 100, 2);
    assert_eq!(s.sessions.len(), 200);
    shoulder_first_and_highest(&s.summary).unwrap();
    rises_then_falls(&s.summary.total).unwrap();
    assert!(
        s.summary.final_error_mean < 0.05,
        "{}",
        s.summary.final_error_mean
    );
}

#[test]
fn same_seed_same_study_on_one_thread_and_on_two() {
    let arm = human();
    let one = study(&arm, Preset::Paper, 1, 30, 1);
    let two = study(&arm, Preset::Paper, 1, 30, 2);
    assert_eq!(one, two);
    let mut config = {
        let mut c = StudyConfig::default();
        c.sessions_per_target = 1;
        c.seed = 2;
        c
    };
    config.session.updates = 30;
    config.session.kinematics = Kinematics::Analytic;
    let other = Experiment::new(&arm, "human", &config).run().unwrap();
    assert_ne!(one.summary, other.summary);
}

#[test]
fn session_seeds_depend_on_every_part_and_nothing_else() {
    let base = session_seed(1, "human", 3, 4);
    assert_eq!(base, session_seed(1, "human", 3, 4));
    for other in [
        session_seed(2, "human", 3, 4),
        session_seed(1, "equidistant", 3, 4),
        session_seed(1, "human", 4, 4),
        session_seed(1, "human", 3, 5),
        session_seed(1, "human", 4, 3),
    ] {
        assert_ne!(base, other);
    }
}

#[test]
fn analytic_and_rapier_kinematics_give_the_same_costs_in_a_study_session() {
    // One session's first update evaluates identical samples either way;
    // their costs agree to rounding.
    let arm = Arm::new(&human()).unwrap();
    let policy = Policy::new(PolicyConfig::default(), 6).unwrap();
    let task = Task::new([0.4, 0.6]);
    let mut a = Rollout::new(&arm, &policy, &task).unwrap();
    let mut b = Rollout::new(&arm, &policy, &task)
        .unwrap()
        .with_kinematics(Kinematics::Analytic);
    let theta: Vec<f64> = (0..30).map(|i| ((i * 37) % 11) as f64 - 5.0).collect();
    let (x, y) = (a.cost(&theta).unwrap(), b.cost(&theta).unwrap());
    assert!(
        (x.total() - y.total()).abs() < 1e-12 * x.total(),
        "{x:?} vs {y:?}"
    );
}

/// Stops after `limit` computed sessions, as an interruption would.
struct StopAfter(std::sync::atomic::AtomicUsize, usize);

impl pdff::study::StudyObserver for StopAfter {
    fn proceed(&self) -> bool {
        self.0.fetch_add(1, std::sync::atomic::Ordering::Relaxed) < self.1
    }
}

#[test]
fn a_stored_study_resumes_to_the_same_study_bit_for_bit() {
    use pdff::study::SessionFiles;
    let arm = human();
    let mut session = Preset::Matlab2013.config();
    session.updates = 15;
    session.kinematics = Kinematics::Analytic;
    let config = StudyConfig::new(session, pdff::learn::paper_targets()[..3].to_vec(), 3, 5);
    let whole = Experiment::new(&arm, "human", &config).run().unwrap();
    let dir = tempfile::tempdir().unwrap();
    let files = SessionFiles::new(dir.path(), true);
    for (limit, stored) in [(2, 2), (3, 5)] {
        let stop = StopAfter(Default::default(), limit);
        let e = Experiment::new(&arm, "human", &config)
            .observer(&stop)
            .store(&files)
            .run()
            .unwrap_err();
        assert!(matches!(e, pdff::error::Error::Interrupted), "{e}");
        assert_eq!(
            std::fs::read_dir(dir.path().join("human")).unwrap().count(),
            stored
        );
    }
    let resumed = Experiment::new(&arm, "human", &config)
        .store(&files)
        .run()
        .unwrap();
    assert!(resumed == whole, "the resumed study equals the uninterrupted one");
    // Another configuration never reuses these files: it recomputes them all.
    let other = {
        let mut c = config.clone();
        c.seed = 6;
        c
    };
    let stop = StopAfter(Default::default(), 0);
    assert!(
        Experiment::new(&arm, "human", &other)
            .observer(&stop)
            .store(&files)
            .run()
            .is_err()
    );
}

#[test]
fn a_dynamic_study_is_the_same_on_one_thread_and_on_two() {
    let arm = human();
    let mut config = {
        let mut c = StudyConfig::default();
        c.sessions_per_target = 1;
        c.targets = pdff::learn::paper_targets().into_iter().step_by(5).collect();
        c
    };
    config.session.updates = 10;
    config.session.mode = Mode::Dynamic({
        let mut c = pdff::sim::DynamicsConfig::default();
        c.obstacles = vec![Obstacle::ball([0.3, 0.3], 0.05)];
        c.collision_weight = 1.0;
        c
    });
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| Experiment::new(&arm, "human", &config).run())
            .unwrap()
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one, two);
    let mut kinematic = config.clone();
    kinematic.session.mode = Mode::Kinematic;
    let k = Experiment::new(&arm, "human", &kinematic).run().unwrap();
    assert_ne!(k.sessions, one.sessions, "the mode matters");
}

/// Collects a plan's notices.
#[derive(Default)]
struct Notices(std::sync::Mutex<Vec<String>>);

impl pdff::study::StudyObserver for Notices {
    fn notice(&self, message: &str) {
        self.0.lock().unwrap().push(message.to_string());
    }
}

#[test]
fn the_paper_plan_holds_pdff_papers_defaults() {
    use pdff::reproduce::plan::{Arms, PaperPlan};
    use pdff::reproduce::{Ablation, Extent};
    let arms: Vec<(String, Morphology)> = PaperArm::ALL
        .into_iter()
        .map(|a| (a.name().to_string(), Morphology::paper(a).unwrap()))
        .collect();
    let mut plan = PaperPlan::default();
    plan.study.folder = pdff::reproduce::Folder::new("out");
    let notices = Notices::default();
    let paper = plan.resolve(&notices).unwrap();
    assert!(notices.0.lock().unwrap().is_empty());
    assert_eq!(paper.extent, Extent::paper());
    assert_eq!(paper.seeds, (1..=10).collect::<Vec<u64>>());
    assert_eq!(paper.runs.len(), 2, "both presets");
    let ablation = paper.ablation.as_ref().expect("the paper's arms: an ablation");
    assert_eq!(ablation.arms.len(), 3);
    assert_eq!(ablation.base.session.kinematics, Kinematics::Analytic);
    let sweep = paper.sweep.as_ref().expect("a sweep");
    assert_eq!((sweep.ratios.len(), sweep.marks.len()), (9, 3));
    assert_eq!(sweep.config.session.policy, Preset::Matlab2013.config().policy);
    let emergence = paper.emergence.as_ref().expect("where PDFF emerges");
    assert_eq!((emergence.map.ratios.len(), emergence.map.joints.len()), (9, 8));
    assert_eq!((emergence.arms.len(), emergence.optimizers.len()), (3, 5));
    assert_eq!(emergence.map.config, sweep.config);
    // Every session it will go through: ten seeds of both presets' 3 x 200,
    // 128 variants of 3 x 200, 12 sweep arms of 200, 72 map arms of 200 and
    // the 3 arms x 5 optimizers of 200.
    assert_eq!(
        paper.planned_sessions(),
        10 * 2 * 3 * 200 + Ablation::VARIANTS * 3 * 200 + 12 * 200 + 72 * 200 + 3 * 5 * 200
    );
    // Without the paper's three arms there is no ablation and no map, and
    // the plan says why.
    let mut two = plan.clone();
    two.study.arms = Arms::Given(arms[..2].to_vec());
    let notices = Notices::default();
    let r = two.resolve(&notices).unwrap();
    assert!(r.ablation.is_none() && r.emergence.is_none());
    let said = notices.0.lock().unwrap().join("\n");
    assert!(
        said.contains("the ablation needs the paper's three arms"),
        "{said}"
    );
    assert!(
        said.contains("compares optimizers on the paper's three arms"),
        "{said}"
    );
    // A shard's share of the sessions.
    let mut shard = plan.clone();
    shard.study.folder.shard = Some(pdff::study::Shard::new(1, 4).unwrap());
    let shard = shard.resolve(&notices).unwrap();
    assert!(shard.planned_sessions() < paper.planned_sessions() / 3);
}

/// A study of two sessions of two updates on one target.
fn tiny_study() -> pdff::study::ArmStudy {
    let mut s = SessionConfig::default();
    s.updates = 2;
    s.optimizer.samples = 2;
    let c = StudyConfig::new(s, vec![[0.5, 0.5]], 2, 1);
    let human = Morphology::paper(PaperArm::Human).unwrap();
    Experiment::new(&human, "human", &c).run().unwrap()
}

#[test]
fn records_edited_out_of_shape_are_refused_by_the_writers_not_panicked_on() {
    let study = tiny_study();
    pdff::output::sessions_csv(&study).unwrap();
    pdff::output::curves_csv(&study.summary).unwrap();
    let mut st = study.clone();
    st.dofs += 1;
    let err = pdff::output::sessions_csv(&st).unwrap_err().to_string();
    assert!(err.contains("same number of updates and joints"), "{err}");
    let mut st = study.clone();
    st.summary.total.push(1.0);
    assert!(pdff::output::curves_csv(&st.summary).is_err());
    let mut st = study.clone();
    st.summary.peaks.clear();
    st.summary.total.clear();
    let _ = pdff::analysis::claims(&st);

    let mut r = SessionRecord::default();
    r.lambdas = vec![vec![0.1]];
    r.mean_costs = vec![pdff::learn::Cost::default()];
    r.final_lambdas = vec![0.1];
    let err = pdff::output::session_csv(&r).unwrap_err().to_string();
    assert!(err.contains("sample costs"), "{err}");
    r.sample_costs = vec![vec![1.0, 2.0]];
    pdff::output::session_csv(&r).unwrap();

    let human = Morphology::paper(PaperArm::Human).unwrap();
    let mut m = pdff::sim::Motion::default();
    m.time.push(0.0);
    let err = pdff::output::motion_csv(&human, &m).unwrap_err().to_string();
    assert!(err.contains("invalid angles = 0 rows for 1 times"), "{err}");
}
