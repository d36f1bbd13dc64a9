//! The covariance update as the variable (`pdff mechanism`): which of its
//! ingredients makes PI^BB free joints?
//!
//! PI^BB re-estimates each joint's covariance from the weighted samples
//! around the *old* mean and replaces the covariance with it at every
//! update. The cross-entropy method centres the estimate on the *new* mean;
//! CMA-ES centres it on the old mean too but blends it in at a small rate
//! `c_μ`. Two factors, the centre and the learning rate `α` of
//! `C ← (1 − α) C + α Ĉ`, are crossed here, everything else PI^BB's
//! ([`Cell::PiBB`]); beside them CMA-ES with per-joint blocks and its
//! rank-μ rate raised to 1, with and without step-size adaptation
//! ([`Cell::CmaEsBlocks`]), and the control whose covariances never adapt
//! ([`Cell::FixedSigma`]), which must free nothing.
//!
//! [`MechanismRow`] is one cell's study of one arm; [`conclusion`] reads
//! the rows: which centre frees joints, and between which rates the
//! freeing starts.

use serde::Serialize;

use crate::analysis::freeing::FreeingColumns;
use crate::optim::{CmaEsOptions, CovarianceUpdate, rank_mu_rate};
use crate::study::{Algorithm, SessionConfig, first_seen};

/// Where an update centres the covariance it estimates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[non_exhaustive]
pub enum Centre {
    /// Around the mean the samples were drawn from (PI^BB's, CMA-ES's).
    OldMean,
    /// Around the mean the update moves to (the cross-entropy method's).
    NewMean,
}

impl Centre {
    /// `old mean`, `new mean`.
    pub fn name(self) -> &'static str {
        match self {
            Self::OldMean => "old mean",
            Self::NewMean => "new mean",
        }
    }

    fn key(self) -> &'static str {
        match self {
            Self::OldMean => "old",
            Self::NewMean => "new",
        }
    }
}

/// A covariance learning rate of the study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub enum Rate {
    /// This rate, in (0, 1].
    Value(f64),
    /// CMA-ES's default rank-μ rate `c_μ` for the arm's number of weights
    /// (joints x basis functions) and `K` ([`rank_mu_rate`]).
    CmaMu,
}

impl Rate {
    /// The rate for `dimension` weights and `samples` samples per update.
    pub fn value(self, dimension: usize, samples: usize) -> f64 {
        match self {
            Self::Value(v) => v,
            Self::CmaMu => rank_mu_rate(dimension, samples),
        }
    }

    fn key(self) -> String {
        match self {
            Self::Value(v) => format!("{v}"),
            Self::CmaMu => "cmu".into(),
        }
    }
}

/// The learning rates the study crosses with the centres, largest first:
/// PI^BB's 1, CMA-ES's `c_μ`, and between them enough to place the rate
/// below which no joint is freed.
pub const RATES: [Rate; 7] = [
    Rate::Value(1.0),
    Rate::Value(0.5),
    Rate::Value(0.2),
    Rate::Value(0.1),
    Rate::Value(0.05),
    Rate::Value(0.02),
    Rate::CmaMu,
];

/// One cell of the study: how the covariance is updated.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub enum Cell {
    /// The control: covariances fixed at `lambda_init I`.
    FixedSigma,
    /// PI^BB with its covariance estimated around `centre` and blended in
    /// at `rate` (old mean at rate 1: PI^BB itself).
    PiBB {
        /// Where the estimate is centred.
        centre: Centre,
        /// How much of it an update takes.
        rate: Rate,
    },
    /// CMA-ES with one covariance block per joint, its rank-μ rate raised
    /// to 1 (no rank-one update), with or without step-size adaptation.
    CmaEsBlocks {
        /// Cumulative step-size adaptation on.
        step_size: bool,
    },
}

impl Cell {
    /// Every cell, in the table's order: the control, PI^BB's centres x
    /// rates, the two CMA-ES variants.
    pub fn all() -> Vec<Cell> {
        let mut cells = vec![Self::FixedSigma];
        for centre in [Centre::OldMean, Centre::NewMean] {
            cells.extend(RATES.iter().map(|&rate| Self::PiBB { centre, rate }));
        }
        cells.push(Self::CmaEsBlocks { step_size: false });
        cells.push(Self::CmaEsBlocks { step_size: true });
        cells
    }

    /// Its key in files: `fixed`, `old-1`, `new-0.1`, `old-cmu`,
    /// `cmaes-blocks-fixed-step`, `cmaes-blocks-csa`.
    pub fn key(&self) -> String {
        match self {
            Self::FixedSigma => "fixed".into(),
            Self::PiBB { centre, rate } => format!("{}-{}", centre.key(), rate.key()),
            Self::CmaEsBlocks { step_size: false } => "cmaes-blocks-fixed-step".into(),
            Self::CmaEsBlocks { step_size: true } => "cmaes-blocks-csa".into(),
        }
    }

    /// Its name in tables: `fixed σ`, `PI^BB, old mean, α = 0.5`, `PI^BB,
    /// new mean, α = c_μ`, `CMA-ES blocks, c_μ = 1, σ fixed` (or `σ
    /// adapted`).
    pub fn name(&self) -> String {
        match self {
            Self::FixedSigma => "fixed σ".into(),
            Self::PiBB { centre, rate } => {
                let rate = match rate {
                    Rate::Value(v) => format!("{v}"),
                    Rate::CmaMu => "c_μ".into(),
                };
                format!("PI^BB, {}, α = {rate}", centre.name())
            }
            Self::CmaEsBlocks { step_size } => format!(
                "CMA-ES blocks, c_μ = 1, σ {}",
                if *step_size { "adapted" } else { "fixed" }
            ),
        }
    }

    /// `base` (a PI^BB preset's session) with this cell's covariance
    /// update, for an arm of `joints` joints; everything else is `base`'s.
    /// CMA-ES takes `base`'s `K` and `lambda_init` only.
    pub fn session(&self, base: &SessionConfig, joints: usize) -> SessionConfig {
        let mut c = base.clone();
        match *self {
            Self::FixedSigma => c.optimizer.covariance_update = CovarianceUpdate::Fixed,
            Self::PiBB { centre, rate } => {
                c.optimizer.covariance_update = match centre {
                    Centre::OldMean => CovarianceUpdate::AboutOldMean,
                    Centre::NewMean => CovarianceUpdate::AboutNewMean,
                };
                let dimension = joints * c.policy.basis.n_basis;
                c.optimizer.covariance_rate = rate.value(dimension, c.optimizer.samples);
            }
            Self::CmaEsBlocks { step_size } => {
                c.algorithm = Algorithm::CmaEs;
                c.cmaes = CmaEsOptions {
                    blocks: true,
                    rank_mu_rate: Some(1.0),
                    fixed_step_size: !step_size,
                };
            }
        }
        c
    }

    /// The covariance rate it uses for `dimension` weights and `samples`
    /// samples (NaN for the control, 1 for the CMA-ES variants).
    pub fn rate(&self, dimension: usize, samples: usize) -> f64 {
        match self {
            Self::FixedSigma => f64::NAN,
            Self::PiBB { rate, .. } => rate.value(dimension, samples),
            Self::CmaEsBlocks { .. } => 1.0,
        }
    }
}

/// One cell's study of one arm with one preset.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct MechanismRow {
    /// The preset's name (`paper`, `matlab2013`).
    pub preset: String,
    /// The cell.
    pub cell: Cell,
    /// The covariance rate it ran with (see [`Cell::rate`]).
    pub rate: f64,
    /// The arm's name.
    pub arm: String,
    /// When each joint is freed, the index and its 90 % interval.
    pub freeing: FreeingColumns,
    /// The joint (from 1) with the largest peak share, and that share.
    pub largest_share: (usize, f64),
    /// The fraction of sessions that reach the target.
    pub reached: f64,
}

impl MechanismRow {
    /// A row of these values.
    pub fn new(
        preset: &str,
        cell: Cell,
        rate: f64,
        arm: &str,
        freeing: FreeingColumns,
        largest_share: (usize, f64),
        reached: f64,
    ) -> Self {
        Self {
            preset: preset.to_string(),
            cell,
            rate,
            arm: arm.to_string(),
            freeing,
            largest_share,
            reached,
        }
    }
}

/// How many joints a preset's cell frees over all arms, and on how many
/// arms the freeing is robustly shoulder first (the index's interval
/// above 0).
fn tally<'a>(rows: impl Iterator<Item = &'a MechanismRow>) -> (usize, usize, usize) {
    let (mut freed, mut shoulder_first, mut arms) = (0, 0, 0);
    for r in rows {
        arms += 1;
        freed += r.freeing.freed;
        if r.freeing.shoulder_first() {
            shoulder_first += 1;
        }
    }
    (freed, shoulder_first, arms)
}

/// The conclusion of the study, per preset, written from `rows`: how many
/// joints each centre frees at each rate over the arms, which factor frees
/// joints, between which rates the old-mean freeing stops, and what the
/// CMA-ES variants and the control do.
pub fn conclusion(rows: &[MechanismRow]) -> Vec<String> {
    first_seen(rows.iter().map(|r| r.preset.as_str()))
        .into_iter()
        .map(|preset| {
            let of = |cell: Cell| tally(rows.iter().filter(|r| r.preset == preset && r.cell == cell));
            let rate_of = |cell: Cell| {
                rows.iter()
                    .find(|r| r.preset == preset && r.cell == cell)
                    .map_or(f64::NAN, |r| r.rate)
            };
            // Per centre, per rate (largest first): (rate, freed, shoulder first, arms).
            let counts = |centre: Centre| -> Vec<(f64, usize, usize, usize)> {
                RATES
                    .iter()
                    .map(|&rate| {
                        let cell = Cell::PiBB { centre, rate };
                        let (freed, first, arms) = of(cell);
                        (rate_of(cell), freed, first, arms)
                    })
                    .filter(|c| c.3 > 0)
                    .collect()
            };
            let (old, new) = (counts(Centre::OldMean), counts(Centre::NewMean));
            let frees = |c: &[(f64, usize, usize, usize)]| c.iter().any(|x| x.1 > 0);
            let factor = match (frees(&old), frees(&new)) {
                (true, false) => "The centre frees joints: around the new mean no rate frees one. Around the old mean the rate sets how many",
                (false, true) => "The centre decides, the other way round: only around the new mean are joints freed",
                (true, true) => "Both centres free joints",
                (false, false) => "No cell of PI^BB frees a joint",
            };
            let cma: Vec<String> = [false, true]
                .iter()
                .map(|&step_size| {
                    let (freed, first, arms) = of(Cell::CmaEsBlocks { step_size });
                    format!(
                        "{freed} with σ {} (shoulder first on {first} of {arms} arms)",
                        if step_size { "adapted" } else { "fixed" }
                    )
                })
                .collect();
            let (control, _, _) = of(Cell::FixedSigma);
            format!(
                "{preset}: {factor}{}. Joints freed over the arms at α = {}: {} around the old mean, {} around the new. \
                 CMA-ES with one block per joint and c_μ = 1 frees {}. The fixed-σ control frees {control}.",
                threshold_text(&old),
                joined(&old, |c| rate_text(c.0)),
                joined(&old, |c| c.1.to_string()),
                joined(&new, |c| c.1.to_string()),
                cma.join(" and "),
            )
        })
        .collect()
}

/// The counts' fields joined by commas.
fn joined(
    counts: &[(f64, usize, usize, usize)],
    field: impl Fn(&(f64, usize, usize, usize)) -> String,
) -> String {
    counts.iter().map(field).collect::<Vec<_>>().join(", ")
}

/// A rate as the conclusion writes it (`1`, `0.5`, `0.0080`).
fn rate_text(rate: f64) -> String {
    if rate >= 0.01 {
        format!("{rate}")
    } else {
        format!("{rate:.4}")
    }
}

/// What the old-mean counts (rates in decreasing order) say about the
/// rate: `; it frees none below α = 0.02 (none at 0.0080)` when the
/// freeing stops, and whether it stops once.
fn threshold_text(counts: &[(f64, usize, usize, usize)]) -> String {
    let frees: Vec<bool> = counts.iter().map(|c| c.1 > 0).collect();
    if frees.iter().all(|f| !*f) {
        return String::new();
    }
    if frees.iter().all(|f| *f) {
        return format!(
            ", and every rate frees some, down to α = {}",
            counts.last().map_or(String::new(), |c| rate_text(c.0))
        );
    }
    let monotone = frees.windows(2).all(|w| w[0] || !w[1]);
    let last = frees.iter().rposition(|f| *f).unwrap_or(0);
    let edge = format!(
        ": the freeing stops between α = {} and α = {}",
        rate_text(counts[last].0),
        rate_text(counts.get(last + 1).map_or(f64::NAN, |c| c.0))
    );
    if monotone {
        edge
    } else {
        format!("{edge} (not monotone in the rate: some rate above frees none)")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::Preset;

    #[test]
    fn each_cell_changes_only_the_covariance_update() {
        let base = Preset::Paper.config();
        let cells = Cell::all();
        assert_eq!(cells.len(), 17);
        let keys: std::collections::BTreeSet<String> = cells.iter().map(Cell::key).collect();
        assert_eq!(keys.len(), cells.len(), "keys are unique");
        let pibb = Cell::PiBB {
            centre: Centre::OldMean,
            rate: Rate::Value(1.0),
        };
        assert_eq!(pibb.session(&base, 6), base, "old mean at rate 1 is PI^BB");
        let cmu = Cell::PiBB {
            centre: Centre::NewMean,
            rate: Rate::CmaMu,
        }
        .session(&base, 6);
        assert!(
            (cmu.optimizer.covariance_rate - 0.0080).abs() < 5e-5,
            "{}",
            cmu.optimizer.covariance_rate
        );
        assert_eq!(cmu.optimizer.covariance_update, CovarianceUpdate::AboutNewMean);
        assert_eq!(cmu.optimizer.weighting, base.optimizer.weighting);
        let cma = Cell::CmaEsBlocks { step_size: false }.session(&base, 6);
        assert_eq!(cma.algorithm, Algorithm::CmaEs);
        assert!(cma.cmaes.blocks && cma.cmaes.fixed_step_size);
        assert_eq!(cma.cmaes.rank_mu_rate, Some(1.0));
    }

    #[test]
    fn the_threshold_is_read_from_the_counts() {
        let c = |rate, freed| (rate, freed, 0, 3);
        assert_eq!(
            threshold_text(&[c(1.0, 4), c(0.5, 2), c(0.1, 0), c(0.008, 0)]),
            ": the freeing stops between α = 0.5 and α = 0.1"
        );
        assert!(threshold_text(&[c(1.0, 0), c(0.5, 2), c(0.1, 0)]).contains("not monotone"));
        assert_eq!(threshold_text(&[c(1.0, 0), c(0.5, 0)]), "");
        assert_eq!(
            threshold_text(&[c(1.0, 3), c(0.008, 1)]),
            ", and every rate frees some, down to α = 0.0080"
        );
    }
}
