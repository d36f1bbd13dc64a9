//! The guide's statement of the model (src/guide/presets.md, "The model as
//! the paper states it") against the library: every parameter it quotes is
//! the library's default, every published number the one the reports use.

use pdff::learn::{
    DEFAULT_DT, DEFAULT_DURATION, DEFAULT_HORIZON, DEFAULT_N_BASIS, DEFAULT_WIDTH, paper_targets,
};
use pdff::model::{Morphology, PaperArm};
use pdff::optim::{DEFAULT_FLOOR, DEFAULT_H, DEFAULT_LAMBDA_INIT, DEFAULT_SAMPLES};
use pdff::study::published::{E1, E1_TOTAL_PEAK_UPDATES, E3};
use pdff::study::{DEFAULT_SESSIONS_PER_TARGET, DEFAULT_UPDATES};

use crate::common::root;

/// The section of presets.md that states the model.
fn model_section() -> String {
    let text = std::fs::read_to_string(root().join("src/guide/presets.md")).unwrap();
    let start = text
        .find("## The model as the paper states it")
        .expect("the section");
    let end = text[start..]
        .find("\n## The switches")
        .map_or(text.len(), |e| start + e);
    text[start..end].to_string()
}

#[test]
fn the_guides_parameters_are_the_librarys_defaults() {
    let text = model_section();
    let quoted = [
        format!("K = {DEFAULT_SAMPLES} samples"),
        format!("h = {DEFAULT_H}"),
        format!("λ_init = {DEFAULT_LAMBDA_INIT}"),
        format!("λ_min = {DEFAULT_FLOOR}"),
        format!("T = {DEFAULT_DURATION} s"),
        format!("executed for {DEFAULT_HORIZON} s at dt = {DEFAULT_DT} s"),
        format!("B = {DEFAULT_N_BASIS} normalised"),
        format!("width w = {DEFAULT_WIDTH} s"),
        format!(
            "{} targets x {DEFAULT_SESSIONS_PER_TARGET} sessions of {DEFAULT_UPDATES} updates",
            paper_targets().len()
        ),
    ];
    for q in &quoted {
        assert!(text.contains(q.as_str()), "presets.md does not say '{q}'");
    }
    // The human arm's relative lengths, normalised, are the file's.
    let relative = [1.5, 1.25, 0.4, 0.15, 0.15, 0.1];
    assert!(text.contains("[1.5, 1.25, 0.4, 0.15, 0.15, 0.1]"));
    let sum: f64 = relative.iter().sum();
    let human = Morphology::from_file(root().join(format!("urdf/{}.urdf", PaperArm::Human.name()))).unwrap();
    for (l, r) in human.lengths().iter().zip(relative) {
        assert!((l - r / sum).abs() < 1e-12, "{l} against {}", r / sum);
    }
}

#[test]
fn the_guides_published_numbers_are_the_reports() {
    let text = model_section();
    let join = |v: &[usize]| v.iter().map(usize::to_string).collect::<Vec<_>>().join(", ");
    for e in &E1 {
        assert!(
            text.contains(e.statement),
            "presets.md lacks E1 {}: {}",
            e.arm,
            e.statement
        );
        assert!(
            text.contains(&join(e.order)),
            "presets.md lacks the order of {}",
            e.arm
        );
    }
    let (from, to) = E1_TOTAL_PEAK_UPDATES;
    assert!(text.contains(&format!("peaks around updates {from}-{to}")));
    for i in &E3 {
        let value = format!("{:.2}", i.value);
        let said = match i.pair {
            Some((p, d)) => format!("pair ({p},{d}) {value}"),
            None => value,
        };
        assert!(text.contains(&said), "presets.md lacks E3 {}: {said}", i.quantity);
    }
}

#[test]
fn the_readmes_freeing_table_is_what_the_freeing_measure_gives() {
    use pdff::analysis::freeing::{FreeingRule, bootstrap_freeing, freeing, freeing_index};
    use pdff::study::{Experiment, Preset, StudyConfig};
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let rule = FreeingRule::default();
    let mut rows = 0;
    for (preset, label) in [(Preset::Matlab2013, "2013"), (Preset::Paper, "paper")] {
        let mut config = StudyConfig::new(preset.config(), paper_targets(), 10, 1);
        config.session.kinematics = pdff::sim::Kinematics::Analytic;
        for arm in PaperArm::ALL {
            let morphology = Morphology::paper(arm).unwrap();
            let study = Experiment::new(&morphology, arm.name(), &config).run().unwrap();
            let joints = freeing(&study.summary.mean_lambda, rule);
            let mut freed: Vec<(usize, usize)> = joints
                .iter()
                .enumerate()
                .filter_map(|(j, f)| f.freed_at.map(|u| (u, j + 1)))
                .collect();
            freed.sort();
            let order = freed
                .iter()
                .map(|(u, j)| format!("j{j} ({u})"))
                .collect::<Vec<_>>()
                .join(", ");
            let index = freeing_index(&joints);
            let boot = bootstrap_freeing(&study.sessions, rule, 200, 1).unwrap();
            let shown = if index.rank_correlation.is_finite() {
                let [lo, hi] = boot.index.expect("an interval where the index is defined");
                format!("{:+.2} [{lo:+.2}, {hi:+.2}]", index.rank_correlation).replace('-', "−")
            } else {
                "undefined".to_string()
            };
            let peaks = study
                .summary
                .order
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ");
            let name = arm.name().replace('_', " ");
            let row = format!("| {name} | {label} | {peaks} | {order} | {shown} |");
            assert!(
                readme.contains(&row),
                "the README's freeing table lacks the row\n{row}"
            );
            rows += 1;
        }
    }
    assert_eq!(rows, 6);
}
