//! The morphology sweep (`pdff sweep`): the family of six-link arms with
//! lengths proportional to `r^i` (see [`crate::analysis::sweep`]), each
//! generated as a URDF file (`OUT/sweep/urdf/`), loaded like any user's
//! arm, and studied; beside them the paper's arms with the same study.
//! Every finished arm is stored (`OUT/sweep/arms/NAME.json`, with a
//! fingerprint), so an interrupted sweep resumes.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::analysis::sweep::{effective_ratio, geometric_lengths, proximodistal_index};
use crate::error::{Error, StoreError};
use crate::model::{Morphology, planar_arm_urdf};
use crate::output::figures::sweep_figure;
use crate::output::robustness::{SweepRow, sweep_markdown};
use crate::output::{sweep_csv, write_result};
use crate::study::seeds::fnv1a;
use crate::study::{CurveStats, StudyConfig, StudyObserver, canonical_json, run_arm};

/// Links of every arm of the family (the paper's six).
pub const LINKS: usize = 6;

/// What to sweep and where.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The family's ratios `r`.
    pub ratios: Vec<f64>,
    /// Arms to study beside the family (the paper's), by name.
    pub marks: Vec<(String, Morphology)>,
    /// The study of every arm.
    pub config: StudyConfig,
    /// The output folder (the sweep writes `OUT/sweep/`).
    pub out: PathBuf,
    /// Reuse stored arms of the same configuration.
    pub resume: bool,
}

/// A stored arm: its mean curves as bits (`f64::to_bits`), so that a
/// resumed sweep is bit for bit the uninterrupted one.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Stored {
    fingerprint: String,
    mean_lambda: Vec<Vec<u64>>,
}

/// What [`sweep`] did.
#[derive(Debug, Clone)]
pub struct Swept {
    /// The family's arms, then the marks.
    pub rows: Vec<SweepRow>,
    /// Its `REPORT.md` section (figure path relative to `OUT`).
    pub markdown: String,
    /// Arms read from the folder instead of computed.
    pub resumed: usize,
}

/// The family arm of ratio `r`: its name and URDF text.
pub fn family_arm(r: f64) -> Result<(String, String), Error> {
    let name = format!("r_{r:.2}");
    let lengths = geometric_lengths(r, LINKS)?;
    Ok((name.clone(), planar_arm_urdf(&name, &lengths)))
}

/// Runs the sweep (see the module documentation).
pub fn sweep(s: &Sweep, observer: &dyn StudyObserver) -> Result<Swept, Error> {
    s.config.validate()?;
    let dir = s.out.join("sweep");
    let mut arms: Vec<(String, Morphology, bool)> = Vec::new();
    for &r in &s.ratios {
        let (name, text) = family_arm(r)?;
        write_result(&dir.join("urdf").join(format!("{name}.urdf")), &text)?;
        arms.push((name, Morphology::from_urdf_str(&text)?, false));
    }
    for (name, m) in &s.marks {
        arms.push((name.clone(), m.clone(), true));
    }
    let mut rows = Vec::with_capacity(arms.len());
    let mut resumed = 0;
    for (name, morphology, paper) in &arms {
        let fingerprint = fingerprint(&s.config, name, morphology)?;
        let file = dir.join("arms").join(format!("{name}.json"));
        let stored = s
            .resume
            .then(|| std::fs::read_to_string(&file).ok())
            .flatten()
            .and_then(|t| serde_json::from_str::<Stored>(&t).ok())
            .filter(|st| st.fingerprint == fingerprint);
        let mean_lambda = match stored {
            Some(st) => {
                resumed += 1;
                st.mean_lambda
                    .iter()
                    .map(|l| l.iter().map(|&b| f64::from_bits(b)).collect())
                    .collect()
            }
            None => {
                observer.starting("sweep", name);
                let study = run_arm(morphology, name, &s.config, observer)?;
                let stored = Stored {
                    fingerprint,
                    mean_lambda: study
                        .summary
                        .mean_lambda
                        .iter()
                        .map(|l| l.iter().map(|v| v.to_bits()).collect())
                        .collect(),
                };
                let json = serde_json::to_string(&stored).map_err(crate::error::OutputError::from)?;
                write_result(&file, &(json + "\n"))?;
                study.summary.mean_lambda
            }
        };
        let stats = CurveStats::of(&mean_lambda)?;
        let index = proximodistal_index(&stats);
        let lengths = morphology.lengths();
        rows.push(SweepRow {
            arm: name.clone(),
            ratio: effective_ratio(&lengths),
            lengths,
            rank_correlation: index.rank_correlation,
            freed: index.freed,
            shoulder_peak: index.shoulder_peak,
            order: stats.order,
            paper_arm: *paper,
        });
    }
    write_result(&dir.join("sweep.csv"), &sweep_csv(&rows)?)?;
    let point = |r: &SweepRow| {
        let label = if r.paper_arm { r.arm.clone() } else { String::new() };
        (label, r.ratio, r.rank_correlation, r.shoulder_peak)
    };
    let family: Vec<_> = rows.iter().filter(|r| !r.paper_arm).map(point).collect();
    let marks: Vec<_> = rows.iter().filter(|r| r.paper_arm).map(point).collect();
    write_result(&dir.join("sweep.svg"), &sweep_figure(&family, &marks)?)?;
    let c = &s.config;
    let about = format!(
        "Each arm: {} targets x {} sessions of {} updates (seed {}).",
        c.targets.len(),
        c.sessions_per_target,
        c.session.updates,
        c.seed
    );
    let markdown = sweep_markdown(&rows, &about, "sweep/sweep.svg");
    write_result(&dir.join("SWEEP.md"), &markdown)?;
    Ok(Swept {
        rows,
        markdown,
        resumed,
    })
}

fn fingerprint(config: &StudyConfig, name: &str, m: &Morphology) -> Result<String, StoreError> {
    let json = canonical_json(&(env!("CARGO_PKG_VERSION"), config, name, m))?;
    Ok(format!("{:016x}", fnv1a(json.as_bytes())))
}
