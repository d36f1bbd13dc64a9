//! `pdff ablate`: the factorial ablation of the seven paper-vs-code
//! switches, 128 studies of the paper's three arms, through the library's
//! [`AblationPlan`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::reproduce::plan::{AblationPlan, Arms};
use pdff::reproduce::{Ablation, ablate};
use pdff::study::DEFAULT_SESSIONS_PER_TARGET;

use crate::args::{NumericArgs, StudyArgs, session_options};

/// `pdff ablate`.
#[derive(Args, Debug)]
pub struct AblateArgs {
    /// The three paper arms' URDF files (named by their stems: human, equidistant,
    /// inverted_human; default: the paper's, built into pdff).
    #[arg(long, num_args = 3)]
    pub urdf: Vec<PathBuf>,
    /// Sessions per target of every variant's study.
    #[arg(long, default_value_t = DEFAULT_SESSIONS_PER_TARGET)]
    pub sessions: usize,
    /// How many of the paper's 20 targets every variant's study uses.
    #[arg(long, default_value_t = 20)]
    pub targets: usize,
    /// Master seed (the same for every variant).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// How many of the best variants the ranking in ABLATION.md shows (the paper and the 2013
    /// code are always shown).
    #[arg(long, default_value_t = 10)]
    pub shown: usize,
    /// The ablation writes OUT/ablation/ (variants, tables, figure, ABLATION.md); its
    /// pieces are the 128 variants.
    #[command(flatten)]
    pub study: StudyArgs,
    /// The numbers every variant shares (each variant sets the preset's switches itself).
    #[command(flatten)]
    pub numeric: NumericArgs,
}

impl AblateArgs {
    /// The library's plan.
    pub fn plan(&self) -> AblationPlan {
        let mut p = AblationPlan::default();
        p.arms = Arms::files_or_paper(&self.urdf);
        p.session = session_options(None, None, &self.numeric, None);
        p.targets = self.targets;
        p.sessions = self.sessions;
        p.seed = self.seed;
        p.shown = self.shown;
        p.folder = self.study.folder();
        p.threads = self.study.threads;
        p
    }
}

/// Runs `pdff ablate`.
pub fn run(args: &AblateArgs) -> Result<()> {
    let a = args.plan().resolve()?;
    let started = std::time::Instant::now();
    let sessions = a.sessions(a.shard.unwrap_or_else(pdff::study::Shard::whole));
    let Some(done) = args.study.run(sessions, |progress| ablate(&a, progress))? else {
        return Ok(());
    };
    let mut ranked = done.analysis.variants.clone();
    ranked.sort_by(|x, y| x.score.total_cmp(&y.score));
    println!("best variants (score: mean normalised error against the published numbers):");
    for v in ranked.iter().take(5) {
        println!(
            "  {:<10} score {:.3}  human j1 {:.2}@{} j2 {:.2}@{} j3 {:.2}@{}",
            v.name,
            v.score,
            v.statistics[0],
            v.statistics[1],
            v.statistics[2],
            v.statistics[3],
            v.statistics[4],
            v.statistics[5]
        );
    }
    let reproducing: Vec<&str> = done
        .analysis
        .variants
        .iter()
        .filter(|v| v.reproduces_human_j2())
        .map(|v| v.name.as_str())
        .collect();
    println!(
        "variants giving the published human j2 peak (0.42 @ 18, within 0.05 and 4 updates): {}",
        if reproducing.is_empty() {
            "none".to_string()
        } else {
            reproducing.join(", ")
        }
    );
    println!(
        "{} variants ({} read from the folder) in {:.1} s; wrote {}",
        Ablation::VARIANTS,
        done.resumed,
        started.elapsed().as_secs_f64(),
        args.study.out.join("ablation/ABLATION.md").display()
    );
    Ok(())
}
