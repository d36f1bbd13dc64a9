//! The optimisation study (E1): structural facts of the aggregate that can
//! fail, reproducibility across thread counts, and the files it writes.

use crate::common::root;
use pdff::prelude::*;
use pdff::sim::Kinematics;
use pdff::study::Preset;
use pdff::study::statistics::quartiles;
use pdff::study::{ArmStudy, ArmSummary, Silent, StudyConfig, run_arm, session_seed};

fn human() -> Morphology {
    Morphology::from_file(root().join("urdf/human.urdf")).unwrap()
}

fn study(arm: &Morphology, preset: Preset, sessions: usize, updates: usize, threads: usize) -> ArmStudy {
    let mut session = preset.config();
    session.updates = updates;
    session.kinematics = Kinematics::Analytic;
    let config = StudyConfig {
        session,
        sessions_per_target: sessions,
        ..StudyConfig::default()
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| run_arm(arm, "human", &config, &Silent)).unwrap()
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
    let (at, peak) = pdff::study::statistics::argmax(total);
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
    // The paper preset's sessions are far noisier (see the README), so its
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
    let mut config = StudyConfig {
        sessions_per_target: 1,
        seed: 2,
        ..StudyConfig::default()
    };
    config.session.updates = 30;
    config.session.kinematics = Kinematics::Analytic;
    let other = run_arm(&arm, "human", &config, &Silent).unwrap();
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
fn aggregation_by_hand() {
    use pdff::study::SessionResult;
    let session = |l: [f64; 2]| SessionResult {
        target_index: 0,
        session: 0,
        target: [0.0, 0.5],
        seed: 0,
        lambdas: vec![vec![1.0, 1.0], l.to_vec(), vec![1.0, 3.0]],
        final_error: 0.01,
        final_cost: Cost::default(),
        non_finite: 0,
    };
    let s = ArmSummary::new(&[session([3.0, 1.0]), session([1.0, 1.0])], 1.0, 1).unwrap();
    // Update 2: mean (2, 1), relative (2/3, 1/3); update 3: (1, 3) -> (1/4, 3/4).
    assert_eq!(s.mean_lambda[1], vec![2.0, 1.0]);
    assert!((s.relative[1][0] - 2.0 / 3.0).abs() < 1e-15);
    assert_eq!((s.peaks[0].update, s.peaks[1].update), (2, 3));
    assert!((s.peaks[1].value - 0.75).abs() < 1e-15);
    assert_eq!(s.order, vec![1, 2]);
    assert_eq!(s.total_peak, (3, 4.0));
    assert!((s.std_lambda[1][0] - 2f64.sqrt()).abs() < 1e-15);
    assert_eq!(s.reached, 1.0);
    assert_eq!(
        quartiles(&mut [4.0, 1.0, 3.0, 2.0, 5.0]).unwrap(),
        [2.0, 3.0, 4.0]
    );
}

#[test]
fn empty_statistics_are_errors_not_panics() {
    use pdff::study::SessionResult;
    use pdff::study::statistics::bootstrap_peaks;
    assert!(quartiles(&mut []).is_err());
    assert!(bootstrap_peaks(&[], 10, 1).is_err());
    assert!(ArmSummary::new(&[], 1.0, 1).is_err());
    let no_updates = SessionResult {
        target_index: 0,
        session: 0,
        target: [0.0, 0.5],
        seed: 0,
        lambdas: vec![],
        final_error: 0.0,
        final_cost: Cost::default(),
        non_finite: 0,
    };
    assert!(ArmSummary::new(std::slice::from_ref(&no_updates), 1.0, 1).is_err());
    let mut two = no_updates.clone();
    two.lambdas = vec![vec![1.0, 1.0]];
    let mut three = no_updates;
    three.lambdas = vec![vec![1.0, 1.0, 1.0]];
    assert!(
        ArmSummary::new(&[two, three], 1.0, 1).is_err(),
        "sessions of different sizes"
    );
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
    use pdff::study::run_arm_stored;
    let arm = human();
    let mut session = Preset::Matlab2013.config();
    session.updates = 15;
    session.kinematics = Kinematics::Analytic;
    let config = StudyConfig {
        session,
        targets: pdff::learn::paper_targets()[..3].to_vec(),
        sessions_per_target: 3,
        seed: 5,
    };
    let whole = run_arm(&arm, "human", &config, &Silent).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let files = SessionFiles::new(dir.path(), true);
    for (limit, stored) in [(2, 2), (3, 5)] {
        let stop = StopAfter(Default::default(), limit);
        let e = run_arm_stored(&arm, "human", &config, &stop, Some(&files)).unwrap_err();
        assert!(matches!(e, pdff::error::Error::Interrupted), "{e}");
        assert_eq!(
            std::fs::read_dir(dir.path().join("human")).unwrap().count(),
            stored
        );
    }
    let resumed = run_arm_stored(&arm, "human", &config, &Silent, Some(&files)).unwrap();
    assert!(resumed == whole, "the resumed study equals the uninterrupted one");
    // Another configuration never reuses these files: it recomputes them all.
    let other = StudyConfig {
        seed: 6,
        ..config.clone()
    };
    let stop = StopAfter(Default::default(), 0);
    assert!(run_arm_stored(&arm, "human", &other, &stop, Some(&files)).is_err());
}

#[test]
fn session_files_keep_every_bit_and_refuse_damage() {
    use pdff::study::{decode_session, encode_session};
    let r = pdff::study::SessionResult {
        target_index: 3,
        session: 7,
        target: [0.1 + 0.2, -0.0],
        seed: u64::MAX,
        lambdas: vec![
            vec![0.05, f64::MIN_POSITIVE, 1e300],
            vec![f64::NAN, f64::INFINITY, 5e-324],
        ],
        final_error: 0.012345678901234567,
        final_cost: Cost {
            reach: 1.0 / 3.0,
            comfort: f64::EPSILON,
            acceleration: 2.5e-7,
            collision: 0.75,
            saturated: 0,
        },
        non_finite: 11,
    };
    let bytes = encode_session(42, &r);
    assert_eq!(bytes.len(), 112 + 6 * 8 + 8);
    assert_eq!(&bytes[..8], b"PDFFSES3");
    let (fingerprint, back) = decode_session(&bytes).unwrap();
    assert_eq!(fingerprint, 42);
    let bits = |r: &pdff::study::SessionResult| {
        let mut v: Vec<u64> = r.lambdas.iter().flatten().map(|x| x.to_bits()).collect();
        v.extend(r.target.map(f64::to_bits));
        v.extend(
            [
                r.final_error,
                r.final_cost.reach,
                r.final_cost.comfort,
                r.final_cost.acceleration,
                r.final_cost.collision,
            ]
            .map(f64::to_bits),
        );
        v
    };
    assert_eq!(bits(&back), bits(&r));
    assert_eq!(
        (back.target_index, back.session, back.seed, back.non_finite),
        (3, 7, u64::MAX, 11)
    );
    for cut in [0, 7, 8, 50, bytes.len() - 1] {
        assert!(decode_session(&bytes[..cut]).is_err(), "truncated at {cut}");
    }
    for i in (0..bytes.len()).step_by(7) {
        let mut damaged = bytes.clone();
        damaged[i] ^= 0x10;
        assert!(decode_session(&damaged).is_err(), "byte {i} flipped");
    }
}

#[test]
fn a_dynamic_study_is_the_same_on_one_thread_and_on_two() {
    let arm = human();
    let mut config = StudyConfig {
        sessions_per_target: 1,
        targets: pdff::learn::paper_targets().into_iter().step_by(5).collect(),
        ..StudyConfig::default()
    };
    config.session.updates = 10;
    config.session.mode = Mode::Dynamic(pdff::sim::DynamicsConfig {
        obstacles: vec![Obstacle::ball([0.3, 0.3], 0.05)],
        collision_weight: 1.0,
        ..pdff::sim::DynamicsConfig::default()
    });
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| run_arm(&arm, "human", &config, &Silent)).unwrap()
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one, two);
    let mut kinematic = config.clone();
    kinematic.session.mode = Mode::Kinematic;
    let k = run_arm(&arm, "human", &kinematic, &Silent).unwrap();
    assert_ne!(k.sessions, one.sessions, "the mode matters");
}

#[test]
fn fingerprints_come_from_serde_and_see_every_number() {
    use pdff::study::study_fingerprint;
    let arm = human();
    let config = StudyConfig::default();
    let a = study_fingerprint(&config, "human", &arm).unwrap();
    assert_eq!(
        a,
        study_fingerprint(&config.clone(), "human", &arm.clone()).unwrap()
    );
    let mut other = config.clone();
    other.session.optimizer.lambda_init = f64::from_bits(0.05f64.to_bits() + 1);
    assert_ne!(
        a,
        study_fingerprint(&other, "human", &arm).unwrap(),
        "one ulp of lambda_init"
    );
    let mut longer = arm.clone();
    longer.links[5].length = f64::from_bits(longer.links[5].length.to_bits() + 1);
    assert_ne!(
        a,
        study_fingerprint(&config, "human", &longer).unwrap(),
        "one ulp of a link"
    );
    assert_ne!(a, study_fingerprint(&config, "equidistant", &arm).unwrap());
}

#[test]
fn a_session_file_of_an_older_format_says_so() {
    use pdff::study::{decode_session, encode_session};
    let r = pdff::study::SessionResult {
        target_index: 0,
        session: 0,
        target: [0.0, 0.5],
        seed: 1,
        lambdas: vec![vec![0.05; 6]; 3],
        final_error: 0.01,
        final_cost: Cost::default(),
        non_finite: 0,
    };
    let mut bytes = encode_session(7, &r);
    bytes[..8].copy_from_slice(b"PDFFSES2");
    let e = decode_session(&bytes).unwrap_err();
    assert!(e.contains("older pdff"), "{e}");
}

/// The bootstrap as one serial loop: each resample draws its sessions from
/// one random sequence, sums their lambdas in the order drawn and takes the
/// relative peaks; the 5 % and 95 % order statistics of the resamples.
fn serial_bootstrap(
    sessions: &[pdff::study::SessionResult],
    resamples: usize,
    seed: u64,
) -> Vec<pdff::study::statistics::PeakInterval> {
    use pdff::study::statistics::{PeakInterval, relative_peaks};
    use rand::RngExt;
    let mut rng = pdff::study::rng_from_seed(seed);
    let (n, dofs) = (sessions.len(), sessions[0].lambdas[0].len());
    let mut values = vec![Vec::new(); dofs];
    let mut at = vec![Vec::new(); dofs];
    for _ in 0..resamples {
        let mut mean = vec![vec![0.0; dofs]; sessions[0].lambdas.len()];
        for _ in 0..n {
            let s = &sessions[rng.random_range(0..n)];
            for (acc, l) in mean.iter_mut().zip(&s.lambdas) {
                for (a, x) in acc.iter_mut().zip(l) {
                    *a += x;
                }
            }
        }
        for p in relative_peaks(&mean) {
            values[p.joint - 1].push(p.value);
            at[p.joint - 1].push(p.update as f64);
        }
    }
    let pick = |v: &mut Vec<f64>, q: f64| {
        v.sort_by(f64::total_cmp);
        v[((v.len() - 1) as f64 * q).round() as usize]
    };
    (0..dofs)
        .map(|m| PeakInterval {
            joint: m + 1,
            value: [pick(&mut values[m], 0.05), pick(&mut values[m], 0.95)],
            update: [pick(&mut at[m], 0.05) as usize, pick(&mut at[m], 0.95) as usize],
        })
        .collect()
}

#[test]
fn the_parallel_bootstrap_gives_the_serial_loops_bits_on_one_thread_and_on_two() {
    use pdff::study::statistics::bootstrap_peaks;
    let sessions = study(&human(), Preset::Paper, 2, 30, 2).sessions;
    let serial = serial_bootstrap(&sessions, 300, 11);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let parallel = pool.install(|| bootstrap_peaks(&sessions, 300, 11)).unwrap();
        assert_eq!(parallel, serial, "{threads} thread(s)");
    }
    assert_ne!(
        bootstrap_peaks(&sessions, 300, 12).unwrap(),
        serial,
        "the seed matters"
    );
}
