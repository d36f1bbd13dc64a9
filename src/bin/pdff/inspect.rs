//! `pdff inspect`: check URDF files and print each morphology, with
//! everything the loader found and assumed.

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::Args;

use pdff::learn::TaskFrame;
use pdff::model::{Morphology, Note};
use pdff::output::rounded;
use pdff::reproduce::plan::ArmChoice;

use crate::args::UrdfOptions;
use crate::error_chain;

/// `pdff inspect`.
#[derive(Args, Debug)]
pub struct InspectArgs {
    /// URDF files to check.
    pub files: Vec<PathBuf>,
    /// More URDF files to check (as for learn).
    #[arg(long, num_args = 1..)]
    pub urdf: Vec<PathBuf>,
    #[command(flatten)]
    pub urdf_options: UrdfOptions,
}

/// A vector of the root frame, rounded for reading.
fn vector(v: [f64; 3]) -> String {
    let r = v.map(|c| rounded(c, 6));
    format!("({}, {}, {})", r[0], r[1], r[2])
}

/// Prints one morphology.
fn print(path: &std::path::Path, m: &Morphology) {
    let info = m.info();
    println!(
        "{}: '{}', {} joints, reach {:.6}, base link '{}', tip link '{}'",
        path.display(),
        m.name(),
        m.dofs(),
        m.total_length(),
        info.base_link,
        m.tip_link()
    );
    println!(
        "  plane: normal {} and +x {} in the root frame",
        vector(m.normal()),
        vector(info.plane_x)
    );
    println!(
        "  frame: {}; world up in plane coordinates (x, y, normal): {}",
        info.plane_rule,
        vector(info.world_up)
    );
    let task = TaskFrame::of(m);
    let targets = task.paper_targets();
    let point = |p: [f64; 2]| format!("({}, {})", rounded(p[0], 4), rounded(p[1], 4));
    println!(
        "  task frame: x along {} (the rest direction), y along {}, unit the reach; the paper's targets from {} to {} in plane coordinates",
        point(task.x_axis),
        point(task.y_axis()),
        targets.first().map(|&p| point(p)).unwrap_or_default(),
        targets.last().map(|&p| point(p)).unwrap_or_default(),
    );
    for (i, (j, l)) in m.joints().iter().zip(m.links()).enumerate() {
        let limits = if j.continuous {
            "unlimited".to_string()
        } else {
            format!("[{:.3}, {:.3}]", j.lower, j.upper)
        };
        println!(
            "  {:<12} -> {:<12} length {:.6}  rest {:+.4}  axis {}n  mass {:.4}  inertia {:.3e}  limits {}  effort {}  out of plane {:+.6}",
            j.name,
            l.name,
            l.length,
            rounded(l.rest_angle, 4),
            if j.sign > 0.0 { "+" } else { "-" },
            l.mass,
            l.inertia,
            limits,
            if j.effort > 0.0 {
                format!("{}", j.effort)
            } else {
                "none".into()
            },
            rounded(info.out_of_plane.get(i).copied().unwrap_or(0.0), 6)
        );
    }
    println!(
        "  tip '{}' out of plane {:+.6}",
        m.tip_link(),
        rounded(info.out_of_plane.last().copied().unwrap_or(0.0), 6)
    );
    if info.locked.is_empty() {
        println!("  locked: none");
    } else {
        let locked: Vec<String> = info.locked.iter().map(|(n, a)| format!("{n}={a}")).collect();
        println!("  locked: {}", locked.join(", "));
    }
    // (The locked joints are listed above.)
    for note in info.notes.iter().filter(|n| !matches!(n, Note::Locked { .. })) {
        println!("  note: {}", crate::errors::render(note));
    }
}

/// Runs `pdff inspect` on every file; fails when one does.
pub fn run(args: &InspectArgs) -> Result<()> {
    let paths: Vec<&PathBuf> = args.files.iter().chain(&args.urdf).collect();
    if paths.is_empty() {
        return Err(pdff::error::ParameterError::new(
            "urdf",
            "none",
            "give at least one URDF file (pdff inspect FILE... or --urdf FILE...)",
        )
        .into());
    }
    let loader = args.urdf_options.loader();
    let mut failed = 0;
    for path in &paths {
        match ArmChoice::File(path.to_path_buf()).resolve(&loader) {
            Ok((m, _)) => print(path, &m),
            Err(e) => {
                failed += 1;
                eprintln!("error: {}", error_chain(&e.into()));
            }
        }
    }
    if failed > 0 {
        bail!("{failed} of {} files failed", paths.len());
    }
    Ok(())
}
