//! `pdff inspect`: check URDF files and print each morphology.

use std::path::PathBuf;

use anyhow::{Result, bail};

use crate::args::load;
use crate::error_chain;

/// Runs `pdff inspect` on every file; fails when one does.
pub fn run(paths: &[PathBuf]) -> Result<()> {
    let mut failed = 0;
    for path in paths {
        match load(path) {
            Ok(m) => {
                println!(
                    "{}: '{}', {} joints, reach {:.6}, tip link '{}'",
                    path.display(),
                    m.name,
                    m.dofs(),
                    m.total_length(),
                    m.tip_link
                );
                for (j, l) in m.joints.iter().zip(&m.links) {
                    let limits = if j.continuous {
                        "continuous".to_string()
                    } else {
                        format!("[{:.3}, {:.3}]", j.lower, j.upper)
                    };
                    println!(
                        "  {:<12} -> {:<12} length {:.6}  mass {:.4}  inertia {:.3e}  limits {}",
                        j.name, l.name, l.length, l.mass, l.inertia, limits
                    );
                }
            }
            Err(e) => {
                failed += 1;
                eprintln!("error: {}", error_chain(&e));
            }
        }
    }
    if failed > 0 {
        bail!("{failed} of {} files failed", paths.len());
    }
    Ok(())
}
