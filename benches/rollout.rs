//! Speed of the kinematic core: one rollout, and one 100-update session.
//!
//! `cargo bench -p pdff-benches --bench rollout`; the README quotes the numbers.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use pdff::prelude::*;
use pdff::study::Preset;

fn human() -> Morphology {
    Morphology::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../urdf/human.urdf"))
        .expect("human.urdf loads")
}

fn rollout(c: &mut Criterion) {
    let arm = Arm::new(&human()).unwrap();
    let policy = Policy::new(PolicyConfig::default(), arm.dofs()).unwrap();
    let task = Task::new([0.0, 0.85]);
    let mut rollout = Rollout::new(&arm, &policy, &task).unwrap();
    let theta: Vec<f64> = (0..policy.n_params())
        .map(|i| ((i * 7919) % 13) as f64 - 6.0)
        .collect();
    c.bench_function("kinematic rollout (human arm, 31 steps, rapier FK)", |b| {
        b.iter(|| rollout.cost(black_box(&theta)).unwrap())
    });
    let mut analytic = Rollout::new(&arm, &policy, &task)
        .unwrap()
        .with_kinematics(pdff::sim::Kinematics::Analytic);
    c.bench_function("kinematic rollout (human arm, analytic FK)", |b| {
        b.iter(|| analytic.cost(black_box(&theta)).unwrap())
    });
    // The 2013 preset's cost: the comfort term is the last joint's largest
    // angle over the whole movement, so every step's angle is computed.
    let morphology = human();
    let task_2013 = Task::for_arm(&morphology, [0.0, 0.85], Preset::Matlab2013.config().cost);
    let mut rollout_2013 = Rollout::new(&arm, &policy, &task_2013)
        .unwrap()
        .with_kinematics(pdff::sim::Kinematics::Analytic);
    c.bench_function(
        "kinematic rollout (human arm, analytic FK, 2013 preset's cost)",
        |b| b.iter(|| rollout_2013.cost(black_box(&theta)).unwrap()),
    );
    c.bench_function(
        "step-by-step reference rollout with trajectory (human arm)",
        |b| b.iter(|| rollout.run(black_box(&theta)).unwrap()),
    );
    c.bench_function("rapier end-effector FK (human arm)", |b| {
        let q = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
        b.iter(|| arm.end_effector(black_box(&q)).unwrap())
    });
}

fn session(c: &mut Criterion) {
    let arm = human();
    let mut group = c.benchmark_group("session");
    group.sample_size(30);
    let analytic = |config: SessionConfig| {
        let mut c = config;
        c.kinematics = pdff::sim::Kinematics::Analytic;
        c
    };
    for (label, config) in [
        ("", SessionConfig::default()),
        (", analytic FK", analytic(SessionConfig::default())),
        (
            ", analytic FK, 2013 preset",
            analytic(Preset::Matlab2013.config()),
        ),
    ] {
        group.bench_function(format!("100 updates x K=20 (human arm{label})"), |b| {
            b.iter(|| {
                Session::new(&arm, [0.0, 0.85], config.clone(), black_box(1))
                    .unwrap()
                    .run(&mut [])
                    .unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, rollout, session);

fn optimizer(c: &mut Criterion) {
    use pdff::optim::{CovarianceForm, Samples};
    let costs: Vec<f64> = (0..20).map(|k| k as f64).collect();
    for (name, covariance) in [
        ("full", CovarianceForm::Full),
        ("diagonal", CovarianceForm::Diagonal),
    ] {
        let config = {
            let mut c = PiBBConfig::default();
            c.covariance = covariance;
            c
        };
        let mut es = PiBB::new(config, 6, 5).unwrap();
        let mut rng = pdff::study::rng_from_seed(3);
        let mut samples = Samples::default();
        c.bench_function(
            &format!("PI^BB update, ask_into + tell_samples (6 joints x 5, K=20, {name} covariance)"),
            |b| {
                b.iter(|| {
                    es.ask_into(&mut rng, &mut samples);
                    es.tell_samples(&samples, black_box(&costs)).unwrap().len()
                })
            },
        );
    }
    let mut es = PiBB::new(PiBBConfig::default(), 6, 5).unwrap();
    let mut rng = pdff::study::rng_from_seed(3);
    c.bench_function("PI^BB ask + tell, one Vec per sample (6 joints x 5, K=20)", |b| {
        b.iter(|| {
            let s = es.ask(&mut rng);
            es.tell(&s, black_box(&costs)).unwrap()
        })
    });
}

/// The eigen-decomposition of one 5 x 5 covariance: pdff's solver against
/// nalgebra's `SymmetricEigen` (dynamically and statically sized), on the
/// covariances of a real session (the paper preset's human arm).
fn eigen(c: &mut Criterion) {
    use nalgebra::{DMatrix, Matrix5, SymmetricEigen};
    use pdff::__bench::EigenSolver;
    use pdff::optim::{Flow, Observer, UpdateState};
    /// The weighted covariances each update decomposes, before the bounds.
    struct Covariances(Vec<DMatrix<f64>>);
    impl Observer<Cost> for Covariances {
        fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, pdff::error::ObserverError> {
            for (m, d) in s.distributions.iter().enumerate() {
                let mut cov = DMatrix::zeros(5, 5);
                for (x, w) in s.samples.rows().zip(s.weights) {
                    let dev = nalgebra::DVector::from_fn(5, |i, _| x[m * 5 + i] - d.mean()[i]);
                    cov += &dev * dev.transpose() * *w;
                }
                self.0.push(cov);
            }
            Ok(Flow::Continue)
        }
    }
    let mut all = Covariances(Vec::new());
    Session::new(&human(), [0.0, 0.85], SessionConfig::default(), 1)
        .unwrap()
        .run(&mut [&mut all])
        .unwrap();
    let dynamic = all.0;
    let fixed: Vec<Matrix5<f64>> = dynamic
        .iter()
        .map(|m| Matrix5::from_column_slice(m.as_slice()))
        .collect();
    let per = dynamic.len() as u64;
    let mut group = c.benchmark_group("eigen-decomposition of 5x5 covariances");
    group.throughput(criterion::Throughput::Elements(per));
    let mut solver = EigenSolver::new(5);
    group.bench_function("pdff EigenSolver (buffers reused)", |b| {
        b.iter(|| {
            for m in &dynamic {
                solver.decompose(black_box(m.as_slice())).unwrap();
                black_box(solver.eigenvectors());
            }
        })
    });
    group.bench_function("nalgebra SymmetricEigen, DMatrix", |b| {
        b.iter(|| {
            for m in &dynamic {
                black_box(SymmetricEigen::new(black_box(m.clone())));
            }
        })
    });
    group.bench_function("nalgebra SymmetricEigen, Matrix5", |b| {
        b.iter(|| {
            for m in &fixed {
                black_box(SymmetricEigen::new(black_box(*m)));
            }
        })
    });
    group.finish();
}

criterion_group!(optimizer_benches, optimizer, eigen);
criterion_main!(benches, optimizer_benches);
