//! "Where PDFF emerges", the section `pdff paper` adds to `REPORT.md`: the
//! morphology map ([`Map`]), the rank correlation of sensitivity and
//! freeing pooled over the sweep's and the map's arms, and E1 of the
//! paper's arms under four optimizers and a diagnostic variant
//! ([`crate::analysis::optimizers`]), written to `OUT/optimizers/`.

use std::path::PathBuf;

use crate::analysis::freeing::FreeingRule;
use crate::analysis::mechanism::pooled_correlation;
use crate::analysis::optimizers::{OptimizerRun, compare_optimizers};
use crate::error::Error;
use crate::model::Morphology;
use crate::output::emergence::{emergence_markdown, optimizers_markdown, study_about};
use crate::study::Optimizer;

use crate::output::{optimizers_csv, write_result};
use crate::reproduce::map::{Map, Mapped};
use crate::reproduce::sweep::Swept;
use crate::study::{Shard, StudyConfig, StudyObserver, session_seed};

/// What the section runs.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Emergence {
    /// The morphology map.
    pub map: Map,
    /// The arms of the optimizer comparison (the paper's).
    pub arms: Vec<(String, Morphology)>,
    /// Their study; each optimizer sets its own session configuration.
    pub study: StudyConfig,
    /// The optimizers compared.
    pub optimizers: Vec<Optimizer>,
    /// When a joint counts as freed.
    pub rule: FreeingRule,
    /// The output folder (the comparison writes `OUT/optimizers/`).
    pub out: PathBuf,
}

/// What [`Emergence`] found.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct Emerged {
    /// The map.
    pub map: Mapped,
    /// Every arm under every optimizer.
    pub optimizers: Vec<OptimizerRun>,
    /// The section's text.
    pub markdown: String,
}

impl Emergence {
    /// The default map and the five optimizers
    /// ([`Optimizer::WITH_DIAGNOSTIC`]) on `arms`, every arm
    /// studied with `study`, into `out`.
    pub fn new(arms: Vec<(String, Morphology)>, study: StudyConfig, out: impl Into<PathBuf>) -> Self {
        let out = out.into();
        Self {
            map: Map::new(study.clone(), &out),
            arms,
            study,
            optimizers: Optimizer::WITH_DIAGNOSTIC.to_vec(),
            rule: FreeingRule::default(),
            out,
        }
    }
}

impl Emergence {
    /// How many sessions `shard`'s share runs: its map arms, and in the
    /// whole run the comparison's.
    pub fn sessions(&self, shard: Shard) -> usize {
        let comparison = if shard == Shard::whole() {
            self.arms.len()
                * self.optimizers.len()
                * self.study.targets.len()
                * self.study.sessions_per_target
        } else {
            0
        };
        self.map.sessions(shard) + comparison
    }
}

/// The rest of the section once the map is `map`: the comparison, the
/// pooled correlation over the map's arms and `sweep`'s (when it ran).
pub(crate) fn emergence_after_map(
    e: &Emergence,
    map: Mapped,
    sweep: Option<&Swept>,
    observer: &dyn StudyObserver,
) -> Result<Emerged, Error> {
    let optimizers = compare_optimizers(&e.arms, &e.study, &e.optimizers, e.rule, observer)?;
    let dir = e.out.join("optimizers");
    write_result(&dir.join("optimizers.csv"), &optimizers_csv(&optimizers)?)?;
    let about = study_about(&e.study, e.rule);
    let table = optimizers_markdown(&optimizers, &about);
    write_result(&dir.join("OPTIMIZERS.md"), &table)?;
    let correlations: Vec<f64> = sweep
        .into_iter()
        .flat_map(|s| s.rows.iter().map(|r| r.sensitivity_correlation))
        .chain(map.rows.iter().map(|r| r.sensitivity_correlation))
        .collect();
    let pooled = pooled_correlation(&correlations, 1000, session_seed(e.study.seed, "emergence", 0, 0))?;
    let markdown = emergence_markdown(&map.markdown, &pooled, &table);
    Ok(Emerged {
        map,
        optimizers,
        markdown,
    })
}
