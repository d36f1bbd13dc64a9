//! `pdff sensitivity` (E2) and `pdff interactions` (E3) alone, through the
//! library's [`AnalysisPlan`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::reproduce::plan::{Analysis, AnalysisPlan, Arms, on_threads};

use crate::args::UrdfOptions;

/// `pdff sensitivity` and `pdff interactions`.
#[derive(Args, Debug)]
pub struct AnalysisArgs {
    /// The arms' URDF files (each file's stem names the arm; default: the paper's three
    /// arms, built into pdff).
    #[arg(long, num_args = 1..)]
    pub urdf: Vec<PathBuf>,
    #[command(flatten)]
    pub urdf_options: UrdfOptions,
    /// Draws per target of the interaction analysis.
    #[arg(long, default_value_t = 100)]
    pub draws: usize,
    /// Master seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output folder.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Worker threads (0: one per core). The results do not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Print only where the tables went.
    #[arg(long, short)]
    pub quiet: bool,
}

impl AnalysisArgs {
    /// The library's plan of `analysis`.
    pub fn plan(&self, analysis: Analysis) -> AnalysisPlan {
        let mut p = AnalysisPlan::new(analysis);
        p.arms = Arms::files_or_paper(&self.urdf);
        p.loader = self.urdf_options.loader();
        p.draws = self.draws;
        p.seed = self.seed;
        p.out = self.out.clone();
        p
    }
}

/// Runs E3 (`interactions`) or E2 and writes its files.
pub fn run(args: &AnalysisArgs, interactions: bool) -> Result<()> {
    let plan = args.plan(if interactions {
        Analysis::Interactions
    } else {
        Analysis::Sensitivity
    });
    let a = on_threads(args.threads, || plan.run())?;
    if interactions {
        for (name, i) in a.interactions.iter().filter(|_| !args.quiet) {
            println!("{name:<16} median {:.3}", i.median);
            for (p, row) in i.ratio.iter().enumerate() {
                let cells: Vec<String> = row
                    .iter()
                    .map(|v| {
                        if v.is_finite() {
                            format!("{v:.2}")
                        } else {
                            "  - ".into()
                        }
                    })
                    .collect();
                println!("  j{}: {}", p + 1, cells.join(" "));
            }
        }
        println!("wrote {}", args.out.join("interactions.csv").display());
    } else {
        for (name, _, v) in a.sensitivity.iter().filter(|_| !args.quiet) {
            let cells: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
            println!("{name:<16} {}", cells.join(" "));
        }
        println!("wrote {}", args.out.join("sensitivity.csv").display());
    }
    Ok(())
}
