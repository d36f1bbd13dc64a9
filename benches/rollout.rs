//! Speed of the kinematic core: one rollout, and one 100-update session.
//!
//! `cargo bench -p pdff-benches --bench rollout`; the README quotes the numbers.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use pdff::prelude::*;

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
        b.iter(|| rollout.cost_unchecked(black_box(&theta)))
    });
    let mut analytic = Rollout::new(&arm, &policy, &task)
        .unwrap()
        .with_kinematics(pdff::sim::Kinematics::Analytic);
    c.bench_function("kinematic rollout (human arm, analytic FK)", |b| {
        b.iter(|| analytic.cost_unchecked(black_box(&theta)))
    });
    c.bench_function(
        "step-by-step reference rollout with trajectory (human arm)",
        |b| b.iter(|| rollout.run(black_box(&theta)).unwrap()),
    );
    c.bench_function("rapier end-effector FK (human arm)", |b| {
        let q = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
        let mut scratch = pdff::sim::PoseScratch::default();
        b.iter(|| arm.end_effector_unchecked(black_box(&q), &mut scratch))
    });
}

fn session(c: &mut Criterion) {
    let arm = human();
    let mut group = c.benchmark_group("session");
    group.sample_size(30);
    group.bench_function("100 updates x K=20 (human arm)", |b| {
        b.iter(|| {
            Session::new(&arm, [0.0, 0.85], SessionConfig::default(), black_box(1))
                .unwrap()
                .run(&mut [])
                .unwrap()
        })
    });
    let analytic = SessionConfig {
        kinematics: pdff::sim::Kinematics::Analytic,
        ..SessionConfig::default()
    };
    group.bench_function("100 updates x K=20 (human arm, analytic FK)", |b| {
        b.iter(|| {
            Session::new(&arm, [0.0, 0.85], analytic.clone(), black_box(1))
                .unwrap()
                .run(&mut [])
                .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, rollout, session);

fn optimizer(c: &mut Criterion) {
    let mut es = PiBB::new(PiBBConfig::default(), 6, 5).unwrap();
    let mut rng = pdff::study::rng_from_seed(3);
    let costs: Vec<f64> = (0..20).map(|k| k as f64).collect();
    c.bench_function("PI^BB ask + tell (6 joints x 5, K=20)", |b| {
        b.iter(|| {
            let s = es.ask(&mut rng);
            es.tell(&s, black_box(&costs)).unwrap()
        })
    });
}

criterion_group!(optimizer_benches, optimizer);
criterion_main!(benches, optimizer_benches);
