//! Speed of dynamic mode: one simulated rollout, and one 100-update session.
//!
//! `cargo bench -p pdff-benches --bench dynamic`; the README quotes the numbers.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

use pdff::prelude::*;

fn human() -> Morphology {
    Morphology::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../urdf/human.urdf"))
        .expect("human.urdf loads")
}

fn rollout(c: &mut Criterion) {
    let m = human();
    let policy = Policy::new(PolicyConfig::default(), m.dofs()).unwrap();
    let task = Task::new([0.0, 0.85]);
    let theta: Vec<f64> = (0..policy.n_params())
        .map(|i| (((i * 7919) % 13) as f64 - 6.0) * 0.5)
        .collect();
    let configs = [
        ("computed torque", DynamicsConfig::default()),
        ("PD motors", {
            let mut c = DynamicsConfig::default();
            c.controller = Controller::pd();
            c
        }),
        ("computed torque, one ball obstacle", {
            let mut c = DynamicsConfig::default();
            c.obstacles = vec![Obstacle::ball([0.3, 0.3], 0.05)];
            c
        }),
    ];
    for (name, config) in configs {
        let arm = DynamicArm::new(&m, &config).unwrap();
        let mut rollout = DynamicRollout::new(arm, &policy, &task).unwrap();
        c.bench_function(
            &format!("dynamic rollout to t_N (human arm, 25 steps, {name})"),
            |b| b.iter(|| rollout.cost(black_box(&theta)).unwrap()),
        );
    }
}

fn session(c: &mut Criterion) {
    let arm = human();
    let config = {
        let mut c = SessionConfig::default();
        c.mode = Mode::Dynamic(DynamicsConfig::default());
        c
    };
    let mut group = c.benchmark_group("dynamic session");
    group.sample_size(10);
    group.bench_function("100 updates x K=20 (human arm, computed torque)", |b| {
        b.iter(|| {
            Session::new(&arm, [0.0, 0.85], config.clone(), black_box(1))
                .unwrap()
                .run(&mut [])
                .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, rollout, session);
criterion_main!(benches);
