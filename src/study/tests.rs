//! Unit tests of the study layer's internals: the aggregation by hand, the
//! statistics' edge cases, the session files' format, the fingerprints and
//! the parallel bootstrap.

use crate::learn::Cost;
use crate::model::{Morphology, PaperArm};
use crate::sim::Kinematics;
use crate::study::statistics::{bootstrap_peaks, quartiles};
use crate::study::store::{decode_session, encode_session, study_fingerprint};
use crate::study::{ArmStudy, ArmSummary, Experiment, Preset, SessionResult, StudyConfig};

fn human() -> Morphology {
    Morphology::paper(PaperArm::Human).unwrap()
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
    pool.install(|| Experiment::new(arm, "human", &config).run())
        .unwrap()
}

#[test]
fn aggregation_by_hand() {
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
fn session_files_keep_every_bit_and_refuse_damage() {
    let r = SessionResult {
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
    assert_eq!(&bytes[..8], b"PDFFSES5");
    let (fingerprint, back) = decode_session(&bytes).unwrap();
    assert_eq!(fingerprint, 42);
    let bits = |r: &SessionResult| {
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
fn fingerprints_come_from_serde_and_see_every_number() {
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
    longer.links[5].length = f64::from_bits(longer.links()[5].length.to_bits() + 1);
    assert_ne!(
        a,
        study_fingerprint(&config, "human", &longer).unwrap(),
        "one ulp of a link"
    );
    assert_ne!(a, study_fingerprint(&config, "equidistant", &arm).unwrap());
}

#[test]
fn a_session_file_of_an_older_format_says_so() {
    let r = SessionResult {
        target_index: 0,
        session: 0,
        target: [0.0, 0.5],
        seed: 1,
        lambdas: vec![vec![0.05; 6]; 3],
        final_error: 0.01,
        final_cost: Cost::default(),
        non_finite: 0,
    };
    // Formats 1 and 2, and 3 and 4: the first sampler's sessions.
    for old in [b"PDFFSES2", b"PDFFSES3", b"PDFFSES4"] {
        let mut bytes = encode_session(7, &r);
        bytes[..8].copy_from_slice(old);
        let e = decode_session(&bytes).unwrap_err();
        assert!(e.contains("older pdff (session format 1 to 4)"), "{e}");
    }
}

/// The bootstrap as one serial loop: each resample draws its sessions from
/// one random sequence, sums their lambdas in the order drawn and takes the
/// relative peaks; the 5 % and 95 % order statistics of the resamples.
fn serial_bootstrap(
    sessions: &[SessionResult],
    resamples: usize,
    seed: u64,
) -> Vec<crate::study::statistics::PeakInterval> {
    use crate::study::statistics::{PeakInterval, relative_peaks};
    use rand::RngExt;
    let mut rng = crate::study::rng_from_seed(seed);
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

#[test]
fn saturated_sessions_keep_their_count_in_session_files() {
    let mut r = SessionResult {
        target_index: 1,
        session: 2,
        target: [0.1, 0.2],
        seed: 3,
        lambdas: vec![vec![0.05, 0.06]],
        final_error: 0.5,
        final_cost: Default::default(),
        non_finite: 0,
    };
    let plain = encode_session(9, &r);
    assert_eq!(&plain[..8], b"PDFFSES5");
    r.final_cost.saturated = 17;
    let bytes = encode_session(9, &r);
    assert_eq!(&bytes[..8], b"PDFFSES6");
    assert_eq!(bytes.len(), plain.len() + 8);
    let (_, back) = decode_session(&bytes).unwrap();
    assert_eq!(back.final_cost.saturated, 17);
}
