//! Any bytes into the front door's plans: every plan must resolve them into
//! a study or a typed error; never panic. The bytes choose each field's
//! value among awkward ones (0, huge, negative, NaN, infinite) and plain.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pdff::reproduce::plan::{AblationPlan, LearnPlan, MapPlan, PaperPlan, StreamPlan, StudyPlan, SweepPlan};
use pdff::study::{Preset, SessionOptions, Silent};

/// Reads the fuzzer's bytes one choice at a time (0 when they run out).
struct Bytes<'a>(std::slice::Iter<'a, u8>);

impl Bytes<'_> {
    fn byte(&mut self) -> u8 {
        self.0.next().copied().unwrap_or(0)
    }
    fn f64(&mut self) -> f64 {
        match self.byte() % 8 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => -1.0,
            3 => 0.0,
            4 => 1e300,
            _ => f64::from(self.byte()) / 64.0,
        }
    }
    fn usize(&mut self) -> usize {
        match self.byte() % 6 {
            0 => 0,
            1 => usize::MAX,
            2 => 1 << 40,
            _ => usize::from(self.byte() % 24),
        }
    }
    fn maybe<T>(&mut self, value: impl FnOnce(&mut Self) -> T) -> Option<T> {
        (self.byte() % 3 == 0).then(|| value(self))
    }
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data.iter());
    let mut o = SessionOptions::default();
    o.preset = b.maybe(|b| if b.byte() % 2 == 0 { Preset::Paper } else { Preset::Matlab2013 });
    o.updates = b.maybe(Bytes::usize);
    o.samples = b.maybe(Bytes::usize);
    o.lambda_init = b.maybe(Bytes::f64);
    o.lambda_min = b.maybe(Bytes::f64);
    o.lambda_max = b.maybe(Bytes::f64);
    o.h = b.maybe(Bytes::f64);
    o.n_basis = b.maybe(Bytes::usize);
    o.width = b.maybe(Bytes::f64);
    o.dt = b.maybe(Bytes::f64);
    o.dynamics.dynamic = b.byte() % 4 == 0;
    o.dynamics.substeps = b.maybe(Bytes::usize);
    let mut study = StudyPlan::default();
    study.session = o.clone();
    study.targets = b.usize();
    study.sessions = b.usize();
    study.seed = u64::from(b.byte()) * (u64::MAX / 255);
    if b.byte() % 4 == 0 {
        let mut s = StreamPlan::new(pdff::observer::RerunSink::Off);
        s.session = [b.usize(), b.usize()];
        s.timeout = b.f64();
        study.stream = Some(s);
    }
    let _ = study.resolve();
    let mut paper = PaperPlan::default();
    paper.study = study;
    paper.draws = b.usize();
    let _ = paper.resolve(&Silent);
    let mut ablation = AblationPlan::default();
    ablation.session = o.clone();
    ablation.targets = b.usize();
    let _ = ablation.resolve();
    let mut sweep = SweepPlan::default();
    sweep.session = o.clone();
    (sweep.from, sweep.to, sweep.steps) = (b.f64(), b.f64(), b.usize());
    let _ = sweep.resolve();
    let mut map = MapPlan::default();
    map.session = o.clone();
    (map.min_joints, map.max_joints, map.margin, map.hold) = (b.usize(), b.usize(), b.f64(), b.usize());
    let _ = map.resolve();
    let mut learn = LearnPlan::default();
    learn.session = o;
    learn.target = [b.f64(), b.f64()];
    let _ = learn.resolve();
});
