//! `REPORT.md` and its sections: the published numbers beside the measured
//! ones, the checks of the published claims, the figures.

use std::fmt::Write as _;

use crate::analysis::{Analyses, Variance, claims, order_string, peaks_string, yes};
use crate::study::{BOOTSTRAP_RESAMPLES, Mode, PresetRun, published};

/// `REPORT.md`: for every run and arm, the published and the measured
/// numbers side by side, the checks of each published claim, and the figures.
pub fn report_markdown(runs: &[PresetRun], figures: &[Vec<String>]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Optimisation study (E1): published and measured\n");
    let _ = writeln!(
        s,
        "Written by `pdff reproduce` (pdff {}). Every number below was measured by this run; \
         the published ones are from Stulp & Oudeyer's text (Developmental Science, 2017; arXiv:1712.05249).\n",
        env!("CARGO_PKG_VERSION")
    );
    if let Some(r) = runs.first() {
        let c = &r.config;
        let _ = writeln!(
            s,
            "Per arm: {} targets x {} sessions = {} sessions of {} updates x K = {} rollouts; seed {}.\n",
            c.targets.len(),
            c.sessions_per_target,
            c.targets.len() * c.sessions_per_target,
            c.session.updates,
            c.session.optimizer.samples,
            c.seed
        );
    }
    let _ = writeln!(s, "## Peaks of relative exploration\n");
    let _ = writeln!(
        s,
        "In brackets: 90% bootstrap intervals over sessions ({} resamples). Joints that peak at \
         update 1 are left out of the order, as in the paper.\n",
        BOOTSTRAP_RESAMPLES
    );
    let _ = writeln!(
        s,
        "| arm | published | preset | measured peaks (joint: value @ update) | measured order | published order |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    let arms: Vec<&str> = runs
        .first()
        .map(|r| r.studies.iter().map(|s| s.name.as_str()).collect())
        .unwrap_or_default();
    for arm in &arms {
        let p = published::e1(arm);
        for r in runs {
            if let Some(st) = r.studies.iter().find(|s| s.name == *arm) {
                let _ = writeln!(
                    s,
                    "| {arm} | {} | {} | {} | {} | {} |",
                    p.map_or("-", |p| p.statement),
                    r.label,
                    peaks_string(&st.summary),
                    order_string(&st.summary.order),
                    p.map_or("-".into(), |p| order_string(p.order))
                );
            }
        }
    }
    let _ = writeln!(s, "\n## Reaching\n");
    let _ = writeln!(
        s,
        "| arm | preset | mean final error | max final error | sessions within 5% of reach | mean final cost |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for arm in &arms {
        for r in runs {
            if let Some(st) = r.studies.iter().find(|s| s.name == *arm) {
                let m = &st.summary;
                let _ = writeln!(
                    s,
                    "| {arm} | {} | {:.4} | {:.4} | {:.0}% | {:.4} |",
                    r.label,
                    m.final_error_mean,
                    m.final_error_max,
                    100.0 * m.reached,
                    m.final_cost_mean
                );
            }
        }
    }
    for (r, figs) in runs.iter().zip(figures) {
        let _ = writeln!(s, "\n## Preset `{}`\n", r.label);
        if !r.switches.is_empty() {
            let _ = writeln!(s, "Switches on top of the preset: {}.\n", r.switches.join(", "));
        }
        if let Some(seconds) = r.seconds {
            let sessions: usize = r.studies.iter().map(|st| st.summary.sessions).sum();
            match r.resumed {
                0 => {
                    let _ = writeln!(s, "Run time {seconds:.2} s.\n");
                }
                n => {
                    let _ = writeln!(
                        s,
                        "Run time {seconds:.2} s ({n} of {sessions} sessions read from the study folder).\n"
                    );
                }
            }
        }
        for (st, fig) in r.studies.iter().zip(figs) {
            let _ = writeln!(s, "### {}\n", st.name);
            for c in claims(st) {
                let _ = writeln!(s, "- {c}");
            }
            if st.summary.non_finite > 0 {
                let _ = writeln!(
                    s,
                    "- {} rollouts had a NaN or infinite cost and got weight 0.",
                    st.summary.non_finite
                );
            }
            let _ = writeln!(s, "\n![{} arm, {}]({fig})\n", st.name, r.label);
        }
    }
    s
}

/// E2 and E3 (the parts computed) as Markdown, published beside measured.
pub fn analyses_markdown(a: &Analyses) -> String {
    let mut s = String::new();
    if !a.sensitivity.is_empty() {
        sensitivity_markdown(&mut s, a);
    }
    if !a.interactions.is_empty() {
        interactions_markdown(&mut s, a);
    }
    s
}

fn sensitivity_markdown(s: &mut String, a: &Analyses) {
    let _ = writeln!(s, "## Sensitivity analysis (E2)\n");
    let _ = writeln!(
        s,
        "Mean over the 20 targets of `100 d²` at the straight posture minus the same with one joint at π/10. \
         Published: for every arm the difference decreases from proximal to distal joints.\n"
    );
    let dofs = a.sensitivity.iter().map(|(_, _, v)| v.len()).max().unwrap_or(0);
    let _ = write!(s, "| arm |");
    for m in 1..=dofs {
        let _ = write!(s, " j{m} |");
    }
    let _ = writeln!(s, " decreases proximal to distal |");
    let _ = writeln!(s, "|---|{}---|", "---|".repeat(dofs));
    for (name, _, v) in &a.sensitivity {
        let _ = write!(s, "| {name} |");
        for x in v {
            let _ = write!(s, " {x:.3} |");
        }
        for _ in v.len()..dofs {
            let _ = write!(s, " |");
        }
        let _ = writeln!(s, " {} |", yes(v.windows(2).all(|w| w[0] > w[1])));
    }
    let _ = writeln!(s, "\n![sensitivity](sensitivity.svg)\n");
}

fn interactions_markdown(s: &mut String, a: &Analyses) {
    let _ = writeln!(s, "## Joint interactions (E3)\n");
    let _ = writeln!(
        s,
        "Ratio of unchanged cost rankings over {} draws x 20 targets per (proximal, distal) pair, \
         perturbations N(0, (π/10)²).\n",
        a.draws
    );
    let _ = writeln!(s, "| quantity | published | measured |");
    let _ = writeln!(s, "|---|---|---|");
    let get = |arm: &str| a.interactions.iter().find(|(n, _)| n == arm).map(|(_, i)| i);
    for p in &published::E3 {
        let measured = get(p.arm).and_then(|i| match p.pair {
            Some((prox, dist)) => i.ratio.get(prox - 1).and_then(|row| row.get(dist - 1)).copied(),
            None => Some(i.median),
        });
        if let Some(v) = measured {
            let _ = writeln!(s, "| {} | {:.2} | {v:.3} |", p.quantity, p.value);
        }
    }
    for (name, i) in &a.interactions {
        if published::e1(name).is_none() {
            let _ = writeln!(s, "| median, {name} | - | {:.3} |", i.median);
        }
    }
    let _ = writeln!(s, "\n![interactions](interactions.svg)\n");
}

/// The variance section's heading and explanation.
pub fn variance_intro() -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "## Variance of the shoulder's exploration (dynamic time warping)\n"
    );
    let _ = writeln!(
        md,
        "Joint 1 of the human arm over its sessions: mean ± one standard deviation per update after \
         aligning every session's λ1 curve onto the mean curve with dynamic time warping (band), and \
         without alignment (lines). Published: variance is highest where exploration is.\n"
    );
    md
}

/// One preset's line of the variance section, with its figure `figure`.
pub fn variance_markdown(label: &str, v: &Variance, figure: &str) -> String {
    format!(
        "- `{label}`: aligned mean peaks at update {} ({:.3}), aligned standard deviation peaks at update {} ({:.3}).\n\n![variance]({figure})\n\n",
        v.mean_peak.0 + 1,
        v.mean_peak.1,
        v.std_peak.0 + 1,
        v.std_peak.1
    )
}

/// The task section's heading.
pub fn task_intro() -> String {
    "## The task: learned movements to (0, 0.85)\n\n".to_string()
}

/// One preset's task figure.
pub fn task_markdown(label: &str, figure: &str) -> String {
    format!("![task, {label}]({figure})\n\n")
}

/// The PI^BB illustration's section; `end` is the mean after the last of
/// `updates` updates.
pub fn pibb_markdown(end: [f64; 2], updates: usize, figure: &str) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "## PI^BB on J(θ) = ‖θ‖ (the paper's Fig. 2)\n");
    let _ = writeln!(
        md,
        "K = 15, h = 10, from θ = (10, 10) with Σ = 4 I (the paper does not give λ_init; 4 makes the first \
         samples' costs span about 8 to 20, as in its figure). Left: one update, samples sized by weight, the \
         distribution before (blue) and after (red); right: 15 updates.\n"
    );
    let _ = writeln!(
        md,
        "The mean moves from (10, 10) to ({:.2}, {:.2}) in {updates} updates.\n\n![PI^BB]({figure})\n",
        end[0], end[1]
    );
    md
}

/// The REPORT.md section of a dynamic-mode study: for every arm, the peaks
/// of the kinematic and the dynamic run side by side (runs are paired by
/// their mode: each dynamic run is compared with the kinematic run of the
/// same preset, if there is one).
pub fn dynamic_comparison_markdown(runs: &[PresetRun]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Dynamic mode: does PDFF still emerge?\n");
    for d in runs
        .iter()
        .filter(|r| matches!(r.config.session.mode, Mode::Dynamic(_)))
    {
        let Mode::Dynamic(dc) = &d.config.session.mode else {
            continue;
        };
        let _ = writeln!(
            s,
            "Run `{}`: rapier2d multibody, controller {}, gravity {} (in each arm's plane: {} m/s²), {} \
             substep(s), {} solver iteration(s), {} obstacle(s){}. The cost is that of the simulated \
             movement (angles reached, realised accelerations).\n",
            d.label,
            dc.controller.label(),
            dc.gravity.name(),
            d.studies
                .iter()
                .map(|st| format!("{} {:?}", st.name, st.gravity))
                .collect::<Vec<_>>()
                .join(", "),
            dc.substeps,
            dc.solver_iterations,
            dc.obstacles.len(),
            d.seconds
                .map(|t| format!("; {t:.0} s wall time"))
                .unwrap_or_default()
        );
        let kinematic = d.kinematic_twin.and_then(|i| runs.get(i));
        let _ = writeln!(
            s,
            "| arm | mode | peaks (joint: value @ update) | order | total peak | mean final error |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|---|");
        for st in &d.studies {
            let rows = kinematic
                .and_then(|k| k.studies.iter().find(|x| x.name == st.name))
                .map(|k| ("kinematic", k))
                .into_iter()
                .chain(std::iter::once(("dynamic", st)));
            for (mode, x) in rows {
                let _ = writeln!(
                    s,
                    "| {} | {mode} | {} | {} | {:.2} @ {} | {:.4} |",
                    st.name,
                    peaks_string(&x.summary),
                    order_string(&x.summary.order),
                    x.summary.total_peak.1,
                    x.summary.total_peak.0,
                    x.summary.final_error_mean
                );
            }
        }
        let _ = writeln!(s);
        for st in d.studies.iter().filter(|st| st.summary.saturated_sessions > 0.0) {
            let _ = writeln!(
                s,
                "Torque saturation, {}: in {:.0} % of the sessions the learned movement reaches the \
                 joints' effort limits (mean {:.1} (step, joint) pairs at the limit): the arm cannot \
                 follow the policy there.\n",
                st.name,
                100.0 * st.summary.saturated_sessions,
                st.summary.saturated_mean
            );
        }
    }
    s
}
