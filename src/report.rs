//! Study outputs: CSV curves, compact per-session data, a JSON summary,
//! SVG figures and `REPORT.md` with the published numbers beside ours.
//!
//! Every file is written atomically (a temporary file, then a rename), so
//! an interrupted or failed run never leaves a half-written file and never
//! destroys an earlier result.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::experiment::{ArmStudy, ArmSummary, StudyConfig};
use crate::figures::{FigureError, results_figure};
use crate::paper;

/// Why an output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file or folder could not be written.
    #[error("cannot write '{path}': {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// A figure failed.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// The summary could not be serialised.
    #[error("cannot encode the summary: {0}")]
    Json(#[from] serde_json::Error),
    /// A session of a figure failed.
    #[error(transparent)]
    Study(#[from] crate::error::Error),
}

/// Writes `contents` to `path` through `path.tmp` and a rename, creating
/// the parent folders.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), OutputError> {
    replace_atomic(path, ".tmp", |tmp| {
        let mut f = std::fs::File::create(tmp).map_err(io_error(tmp))?;
        f.write_all(contents)
            .and_then(|_| f.sync_all())
            .map_err(io_error(tmp))
    })
}

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + use<> {
    let path = path.to_path_buf();
    move |source| OutputError::Io { path, source }
}

/// Creates `path`'s parent folders, lets `write` fill `path` + `suffix`,
/// then renames that file onto `path`.
fn replace_atomic(
    path: &Path,
    suffix: &str,
    write: impl FnOnce(&Path) -> Result<(), OutputError>,
) -> Result<(), OutputError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io_error(dir))?;
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(suffix);
    let tmp = PathBuf::from(tmp);
    write(&tmp)?;
    std::fs::rename(&tmp, path).map_err(io_error(path))
}

/// Per-update aggregate curves of one arm: mean `lambda_m`, total, relative,
/// standard deviation and quartiles of `lambda_m` over sessions.
pub fn curves_csv(summary: &ArmSummary) -> String {
    let dofs = summary.peaks.len();
    let mut s = String::from("update,total");
    for (prefix, m) in ["lambda", "relative", "std", "q1", "median", "q3"]
        .iter()
        .flat_map(|p| (1..=dofs).map(move |m| (p, m)))
    {
        let _ = write!(s, ",{prefix}_{m}");
    }
    s.push('\n');
    for u in 0..summary.total.len() {
        let _ = write!(s, "{},{}", u + 1, summary.total[u]);
        for v in summary.mean_lambda[u]
            .iter()
            .chain(&summary.relative[u])
            .chain(&summary.std_lambda[u])
        {
            let _ = write!(s, ",{v}");
        }
        for k in 0..3 {
            for q in &summary.quartiles[u] {
                let _ = write!(s, ",{}", q[k]);
            }
        }
        s.push('\n');
    }
    s
}

/// Every session's raw `lambda_m` curves, one row per (session, joint):
/// `target_index,target_x,target_y,session,seed,final_error,joint,u1,...,uN`
/// with 6 significant digits.
pub fn sessions_csv(study: &ArmStudy) -> String {
    let updates = study.sessions.first().map_or(0, |s| s.lambdas.len());
    let mut s = String::from("target_index,target_x,target_y,session,seed,final_error,joint");
    for u in 1..=updates {
        let _ = write!(s, ",u{u}");
    }
    s.push('\n');
    for r in &study.sessions {
        for m in 0..study.dofs {
            let _ = write!(
                s,
                "{},{},{},{},{},{:.6e},{}",
                r.target_index,
                r.target[0],
                r.target[1],
                r.session,
                r.seed,
                r.final_error,
                m + 1
            );
            for l in &r.lambdas {
                let _ = write!(s, ",{:.6e}", l[m]);
            }
            s.push('\n');
        }
    }
    s
}

/// One preset's run of the study over several arms.
#[derive(Debug, Clone)]
pub struct PresetRun {
    /// `paper` or `matlab2013` (or a custom label).
    pub label: String,
    /// The switches applied on top of the preset, e.g. `basis=matlab2013`.
    pub switches: Vec<String>,
    /// The configuration.
    pub config: StudyConfig,
    /// One study per arm.
    pub studies: Vec<ArmStudy>,
    /// Wall time of the run (s); `None` leaves run times out of the
    /// summary and the report, so that two runs can be compared byte for byte.
    pub seconds: Option<f64>,
    /// How many of the run's sessions were read from the study folder
    /// instead of computed (reported beside the run time).
    pub resumed: usize,
}

#[derive(Serialize)]
struct JsonArm<'a> {
    arm: &'a str,
    reach: f64,
    dofs: usize,
    sessions: usize,
    peaks: &'a [crate::experiment::Peak],
    order: &'a [usize],
    total_peak_update: usize,
    total_peak_value: f64,
    final_error_mean: f64,
    final_error_max: f64,
    reached_fraction: f64,
    final_cost_mean: f64,
    non_finite_rollouts: usize,
    published_order: Option<&'a [usize]>,
    published: Option<&'a str>,
}

#[derive(Serialize)]
struct JsonRun<'a> {
    preset: &'a str,
    switches: &'a [String],
    seed: u64,
    targets: usize,
    sessions_per_target: usize,
    updates: usize,
    samples: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    seconds: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    resumed_sessions: Option<usize>,
    /// Dynamic mode only (absent from kinematic runs' JSON).
    #[serde(skip_serializing_if = "Option::is_none")]
    dynamics: Option<JsonDynamics>,
    arms: Vec<JsonArm<'a>>,
}

#[derive(Serialize)]
struct JsonDynamics {
    controller: String,
    gravity: [f64; 2],
    substeps: usize,
    solver_iterations: usize,
    obstacles: usize,
    collision_weight: f64,
}

/// The machine-readable summary of several preset runs.
pub fn summary_json(runs: &[PresetRun]) -> Result<String, OutputError> {
    let runs: Vec<JsonRun> = runs
        .iter()
        .map(|r| JsonRun {
            preset: &r.label,
            switches: &r.switches,
            seed: r.config.seed,
            targets: r.config.targets.len(),
            sessions_per_target: r.config.sessions_per_target,
            updates: r.config.session.updates,
            samples: r.config.session.optimizer.samples,
            seconds: r.seconds,
            resumed_sessions: r.seconds.and(Some(r.resumed).filter(|&n| n > 0)),
            dynamics: match &r.config.session.mode {
                crate::session::Mode::Kinematic => None,
                crate::session::Mode::Dynamic(d) => Some(JsonDynamics {
                    controller: d.controller.label(),
                    gravity: d.gravity,
                    substeps: d.substeps,
                    solver_iterations: d.solver_iterations,
                    obstacles: d.obstacles.len(),
                    collision_weight: d.collision_weight,
                }),
            },
            arms: r
                .studies
                .iter()
                .map(|s| {
                    let p = paper::e1(&s.name);
                    JsonArm {
                        arm: &s.name,
                        reach: s.reach,
                        dofs: s.dofs,
                        sessions: s.summary.sessions,
                        peaks: &s.summary.peaks,
                        order: &s.summary.order,
                        total_peak_update: s.summary.total_peak.0,
                        total_peak_value: s.summary.total_peak.1,
                        final_error_mean: s.summary.final_error_mean,
                        final_error_max: s.summary.final_error_max,
                        reached_fraction: s.summary.reached,
                        final_cost_mean: s.summary.final_cost_mean,
                        non_finite_rollouts: s.summary.non_finite,
                        published_order: p.map(|p| p.order),
                        published: p.map(|p| p.statement),
                    }
                })
                .collect(),
        })
        .collect();
    Ok(serde_json::to_string_pretty(&runs)? + "\n")
}

fn order_string(order: &[usize]) -> String {
    order.iter().map(|j| j.to_string()).collect::<Vec<_>>().join(", ")
}

/// The measured peaks as `j1 0.56 [0.50-0.61] @ 7 [6-8], ...` (90%
/// bootstrap intervals in brackets).
fn peaks_string(summary: &ArmSummary) -> String {
    summary
        .peaks
        .iter()
        .zip(&summary.peak_intervals)
        .map(|(p, i)| {
            format!(
                "j{} {:.2} [{:.2}-{:.2}] @ {} [{}-{}]",
                p.joint, p.value, i.value[0], i.value[1], p.update, i.update[0], i.update[1]
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Plain-language checks of the published claims against one measured arm.
fn claims(study: &ArmStudy) -> Vec<String> {
    let s = &study.summary;
    let peak = |j: usize| s.peaks.get(j - 1);
    let mut out = Vec::new();
    let Some(published) = paper::e1(&study.name) else {
        return out;
    };
    for p in published.peaks {
        if let Some(m) = peak(p.joint) {
            out.push(format!(
                "joint {}: published {:.2} @ {}, measured {:.2} @ {} (value {:+.2}, update {:+})",
                p.joint,
                p.value,
                p.update,
                m.value,
                m.update,
                m.value - p.value,
                m.update as i64 - p.update as i64
            ));
        }
    }
    let same = s.order == published.order;
    out.push(format!(
        "order of peaks: published {}, measured {} ({})",
        order_string(published.order),
        order_string(&s.order),
        if same {
            "same".to_string()
        } else {
            let prefix = s
                .order
                .iter()
                .zip(published.order)
                .take_while(|(a, b)| a == b)
                .count();
            format!("same first {prefix}")
        }
    ));
    match study.name.as_str() {
        "human" => {
            let j6 = peak(6).map_or(0, |p| p.update);
            out.push(format!(
                "joint 6 peaks at update {j6} (published: 1); joints 1, 2, 3 peak in that order: {}",
                yes(peak(1)
                    .zip(peak(2))
                    .zip(peak(3))
                    .is_some_and(|((a, b), c)| a.update < b.update && b.update < c.update))
            ));
        }
        "equidistant" => {
            let max = s.peaks.iter().map(|p| p.value).fold(0.0, f64::max);
            out.push(format!(
                "largest relative peak {max:.2} (published: none above 0.3): {}",
                yes(max <= 0.3)
            ));
        }
        "inverted_human" => {
            let others = s.peaks[..s.peaks.len() - 1]
                .iter()
                .map(|p| p.value)
                .fold(0.0, f64::max);
            if let Some(j6) = peak(6) {
                out.push(format!(
                    "joint 6 peaks at {:.2} @ {} (published: above 0.42 around update 50): {}; the others at most {others:.2} (published: below 0.3): {}",
                    j6.value,
                    j6.update,
                    yes(j6.value > 0.42),
                    yes(others < 0.3)
                ));
            }
        }
        _ => {}
    }
    let (lo, hi) = paper::E1_TOTAL_PEAK_UPDATES;
    out.push(format!(
        "total exploration peaks at update {} (published: around {lo}-{hi}), {:.2} from {:.2} at update 1 to {:.2} at the end",
        s.total_peak.0,
        s.total_peak.1,
        s.total[0],
        s.total[s.total.len() - 1]
    ));
    out
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

/// Writes curves, sessions and figures of one run under `dir`; returns the
/// figure paths relative to `dir`'s parent, for the report.
pub fn write_run(dir: &Path, run: &PresetRun) -> Result<Vec<String>, OutputError> {
    let mut figures = Vec::new();
    for study in &run.studies {
        write_atomic(
            &dir.join(format!("curves_{}.csv", study.name)),
            curves_csv(&study.summary).as_bytes(),
        )?;
        write_atomic(
            &dir.join(format!("sessions_{}.csv", study.name)),
            sessions_csv(study).as_bytes(),
        )?;
        let name = format!("figure_{}.svg", study.name);
        let title = format!(
            "{} arm, {} preset: relative exploration per joint and total",
            study.name, run.label
        );
        figure_atomic(&dir.join(&name), |p| results_figure(p, &title, &study.summary))?;
        let folder = dir
            .file_name()
            .map(|f| f.to_string_lossy().into_owned())
            .unwrap_or_default();
        figures.push(format!("{folder}/{name}"));
    }
    Ok(figures)
}

/// `REPORT.md`: for every run and arm, the published and the measured
/// numbers side by side, the checks of each published claim, and the figures.
pub fn report_markdown(runs: &[PresetRun], figures: &[Vec<String>]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Optimisation study (E1): published and measured\n");
    let _ = writeln!(
        s,
        "Written by `pdff reproduce` (pdff {}). Every number below was measured by this run; \
         the published ones are from Stulp & Oudeyer's text (SPEC §6).\n",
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
        crate::experiment::BOOTSTRAP_RESAMPLES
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
        let p = paper::e1(arm);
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

/// The paper's analyses of the arms, E2 and E3; either may be left empty.
#[derive(Debug, Clone, Default)]
pub struct Analyses {
    /// Per arm: name, joint positions along the arm (0..1), E2 sensitivities.
    pub sensitivity: Vec<(String, Vec<f64>, Vec<f64>)>,
    /// Per arm: name and E3 interactions.
    pub interactions: Vec<(String, crate::analysis::Interactions)>,
    /// Draws per target behind `interactions`.
    pub draws: usize,
}

/// The perturbation of both analyses, π/10.
const PERTURBATION: f64 = std::f64::consts::PI / 10.0;

impl Analyses {
    /// E2 on every arm: perturbation π/10, the 20 targets scaled to each
    /// arm's reach.
    pub fn with_sensitivity(mut self, arms: &[(String, crate::arm::Arm)]) -> Self {
        for (name, arm) in arms {
            let reach = arm.morphology().total_length();
            let mut along = 0.0;
            let positions = arm
                .morphology()
                .lengths()
                .iter()
                .map(|l| {
                    let p = along / reach;
                    along += l;
                    p
                })
                .collect();
            let values = crate::analysis::sensitivity(arm, &crate::task::scaled_targets(reach), PERTURBATION);
            self.sensitivity.push((name.clone(), positions, values));
        }
        self
    }

    /// E3 on every arm: `draws` draws per target, sigma π/10, each arm's
    /// stream derived from `seed` and its name.
    pub fn with_interactions(
        mut self,
        arms: &[(String, crate::arm::Arm)],
        draws: usize,
        seed: u64,
    ) -> Result<Self, crate::error::ParameterError> {
        check_draws(draws)?;
        for (name, arm) in arms {
            let targets = crate::task::scaled_targets(arm.morphology().total_length());
            let arm_seed =
                crate::experiment::session_seed(seed, name, crate::experiment::STREAM_INTERACTIONS, 0);
            let i = crate::analysis::interactions(arm, &targets, draws, PERTURBATION, arm_seed);
            self.interactions.push((name.clone(), i));
        }
        self.draws = draws;
        Ok(self)
    }
}

/// Checks the number of E3 draws per target: between 1 and 1,000,000.
pub fn check_draws(draws: usize) -> Result<(), crate::error::ParameterError> {
    if draws == 0 || draws > 1_000_000 {
        return Err(crate::error::ParameterError::new(
            "draws",
            draws,
            "need between 1 and 1000000 draws per target",
        ));
    }
    Ok(())
}

/// E2 as CSV: `arm,joint,position,difference`.
pub fn sensitivity_csv(a: &Analyses) -> String {
    let mut s = String::from("arm,joint,position,difference\n");
    for (name, pos, vals) in &a.sensitivity {
        for (m, (p, v)) in pos.iter().zip(vals).enumerate() {
            let _ = writeln!(s, "{name},{},{p},{v}", m + 1);
        }
    }
    s
}

/// E3 as CSV: `arm,proximal,distal,ratio`.
pub fn interactions_csv(a: &Analyses) -> String {
    let mut s = String::from("arm,proximal,distal,ratio\n");
    for (name, i) in &a.interactions {
        for (p, row) in i.ratio.iter().enumerate() {
            for (d, v) in row.iter().enumerate().filter(|(_, v)| v.is_finite()) {
                let _ = writeln!(s, "{name},{},{},{v}", p + 1, d + 1);
            }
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
    if let Some(h) = get("human").filter(|h| h.ratio.len() >= 6) {
        let _ = writeln!(s, "| human (1,3) | 0.89 | {:.3} |", h.ratio[0][2]);
        let _ = writeln!(s, "| human (1,6) | 0.98 | {:.3} |", h.ratio[0][5]);
    }
    for (arm, published) in [
        ("human", "0.89"),
        ("equidistant", "0.79"),
        ("inverted_human", "0.70"),
    ] {
        if let Some(i) = get(arm) {
            let _ = writeln!(s, "| median, {arm} | {published} | {:.3} |", i.median);
        }
    }
    for (name, i) in &a.interactions {
        if crate::paper::e1(name).is_none() {
            let _ = writeln!(s, "| median, {name} | - | {:.3} |", i.median);
        }
    }
    let _ = writeln!(s, "\n![interactions](interactions.svg)\n");
}

/// Writes the computed parts of E2 and E3 (CSV, figures, `analyses.md`)
/// into `dir` and returns their Markdown.
pub fn write_analyses(dir: &Path, a: &Analyses) -> Result<String, OutputError> {
    if !a.sensitivity.is_empty() {
        write_atomic(&dir.join("sensitivity.csv"), sensitivity_csv(a).as_bytes())?;
        figure_atomic(&dir.join("sensitivity.svg"), |p| {
            crate::figures::sensitivity_figure(p, &a.sensitivity)
        })?;
    }
    if !a.interactions.is_empty() {
        write_atomic(&dir.join("interactions.csv"), interactions_csv(a).as_bytes())?;
        let heat: Vec<(String, Vec<Vec<f64>>, f64)> = a
            .interactions
            .iter()
            .map(|(n, i)| (n.clone(), i.ratio.clone(), i.median))
            .collect();
        figure_atomic(&dir.join("interactions.svg"), |p| {
            crate::figures::interactions_figure(p, &heat)
        })?;
    }
    let md = analyses_markdown(a);
    write_atomic(&dir.join("analyses.md"), md.as_bytes())?;
    Ok(md)
}

/// Draws a figure into `path.tmp.svg` and renames it onto `path`.
pub fn figure_atomic(
    path: &Path,
    draw: impl FnOnce(&Path) -> Result<(), FigureError>,
) -> Result<(), OutputError> {
    replace_atomic(path, ".tmp.svg", |tmp| Ok(draw(tmp)?))
}

/// The remaining figures of the paper, for every preset run: the DTW
/// variance figure of the human arm's joint 1 (if a `human` arm is in the
/// run), the task figure (the learned movement to (0, 0.85) x reach for
/// every arm) and the PI^BB illustration. `dtw_band` is the Sakoe-Chiba
/// band of the alignment (None: unconstrained). Returns their Markdown.
pub fn write_paper_figures(
    dir: &Path,
    arms: &[(String, crate::arm::Arm)],
    runs: &[PresetRun],
    seed: u64,
    dtw_band: Option<usize>,
) -> Result<String, OutputError> {
    use crate::analysis::aligned_mean_std;
    use crate::policy::Policy;
    use crate::rollout::Rollout;
    use crate::session::Session;
    use crate::task::Task;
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
    for run in runs {
        let Some(human) = run.studies.iter().find(|s| s.name == "human") else {
            continue;
        };
        let curves: Vec<Vec<f64>> = human
            .sessions
            .iter()
            .map(|s| s.lambdas.iter().map(|l| l[0]).collect())
            .collect();
        let plain_mean: Vec<f64> = human.summary.mean_lambda.iter().map(|l| l[0]).collect();
        let plain_std: Vec<f64> = human.summary.std_lambda.iter().map(|l| l[0]).collect();
        let (mean, std) = aligned_mean_std(&curves, &plain_mean, dtw_band);
        let peak_mean = crate::analysis::argmax(&mean);
        let peak_std = crate::analysis::argmax(&std);
        let name = format!("{}/variance_human_joint1.svg", run.label);
        figure_atomic(&dir.join(&name), |p| {
            crate::figures::variance_figure(
                p,
                &format!(
                    "human arm, joint 1, {} preset: λ1 over {} sessions",
                    run.label,
                    curves.len()
                ),
                (&mean, &std),
                (&plain_mean, &plain_std),
            )
        })?;
        let _ = writeln!(
            md,
            "- `{}`: aligned mean peaks at update {} ({:.3}), aligned standard deviation peaks at update {} ({:.3}).\n\n![variance]({name})\n",
            run.label,
            peak_mean.0 + 1,
            peak_mean.1,
            peak_std.0 + 1,
            peak_std.1
        );
    }
    let _ = writeln!(md, "## The task: learned movements to (0, 0.85)\n");
    for run in runs {
        let mut poses_per_arm = Vec::new();
        for (name, arm) in arms {
            let reach = arm.morphology().total_length();
            let target = [0.0, 0.85 * reach];
            let arm_seed =
                crate::experiment::session_seed(seed, name, crate::experiment::STREAM_TASK_FIGURE, 0);
            let record = Session::new(arm, target, run.config.session.clone(), arm_seed)?.run(&mut [])?;
            let policy =
                Policy::new(run.config.session.policy, arm.dofs()).map_err(crate::error::Error::from)?;
            let task = Task {
                target,
                cost: run.config.session.cost,
            };
            let mut rollout = Rollout::new(arm, &policy, &task);
            let (trajectory, _) = rollout.run(&record.final_mean);
            let last = rollout.terminal_step();
            let poses: Vec<Vec<[f64; 2]>> = (0..=last)
                .step_by(2)
                .chain(std::iter::once(last))
                .map(|t| arm.joint_positions(trajectory.angles(t)))
                .collect();
            poses_per_arm.push((format!("{name} (error {:.3})", record.final_error), poses, target));
        }
        let name = format!("{}/task.svg", run.label);
        figure_atomic(&dir.join(&name), |p| {
            crate::figures::task_figure(p, &poses_per_arm)
        })?;
        let _ = writeln!(md, "![task, {}]({name})\n", run.label);
    }
    let _ = writeln!(md, "## PI^BB on J(θ) = ‖θ‖ (the paper's Fig. 2)\n");
    let _ = writeln!(
        md,
        "K = 15, h = 10, from θ = (10, 10) with Σ = 4 I (the paper does not give λ_init; 4 makes the first \
         samples' costs span about 8 to 20, as in its figure). Left: one update, samples sized by weight, the \
         distribution before (blue) and after (red); right: 15 updates.\n"
    );
    let (first, history) = crate::analysis::pibb_illustration(4.0, 15, seed)?;
    figure_atomic(&dir.join("pibb.svg"), |p| {
        crate::figures::pibb_figure(p, &first, &history)
    })?;
    let end = history.last().map(|u| u.after.0).unwrap_or([0.0; 2]);
    let _ = writeln!(
        md,
        "The mean moves from (10, 10) to ({:.2}, {:.2}) in {} updates.\n\n![PI^BB](pibb.svg)\n",
        end[0],
        end[1],
        history.len()
    );
    Ok(md)
}

/// The REPORT.md section of a dynamic-mode study: for every arm, the peaks
/// of the kinematic and the dynamic run side by side (runs are paired by
/// their mode: each dynamic run is compared with the kinematic run of the
/// same preset, if there is one).
pub fn dynamic_comparison_markdown(runs: &[PresetRun]) -> String {
    use crate::session::Mode;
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
            "Run `{}`: rapier2d multibody, controller {}, gravity {:?} m/s², {} substep(s), {} solver \
             iteration(s), {} obstacle(s){}. The cost is that of the simulated \
             movement (angles reached, realised accelerations).\n",
            d.label,
            dc.controller.label(),
            dc.gravity,
            dc.substeps,
            dc.solver_iterations,
            dc.obstacles.len(),
            d.seconds
                .map(|t| format!("; {t:.0} s wall time"))
                .unwrap_or_default()
        );
        let kinematic = runs.iter().find(|k| {
            matches!(k.config.session.mode, Mode::Kinematic)
                && k.config.targets == d.config.targets
                && k.config.sessions_per_target == d.config.sessions_per_target
                && k.config.seed == d.config.seed
                && k.label == d.label.replace("_dynamic", "")
        });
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
    }
    s
}
