//! `pdff sensitivity` (E2) and `pdff interactions` (E3) alone.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::analysis::Analyses;
use pdff::output::write_analyses;

use crate::args::{UrdfOptions, load_arms};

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
}

/// Runs E3 (`interactions`) or E2 and writes its files.
pub fn run(args: &AnalysisArgs, interactions: bool) -> Result<()> {
    let arms = load_arms(&args.urdf, &args.urdf_options)?;
    let a = if interactions {
        Analyses::default().with_interactions(&arms, args.draws, args.seed)?
    } else {
        Analyses::default().with_sensitivity(&arms)?
    };
    write_analyses(&args.out, &a)?;
    if interactions {
        for (name, i) in &a.interactions {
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
        for (name, _, v) in &a.sensitivity {
            let cells: Vec<String> = v.iter().map(|x| format!("{x:.3}")).collect();
            println!("{name:<16} {}", cells.join(" "));
        }
        println!("wrote {}", args.out.join("sensitivity.csv").display());
    }
    Ok(())
}
