//! `pdff simulate`: a free motion of the simulated arm, to check a URDF's
//! physics before learning on it, through the library's [`SimulatePlan`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::learn::DEFAULT_DT;
use pdff::output::write_motion_csv;
use pdff::reproduce::plan::{ArmChoice, SimulatePlan};
use pdff::sim::{DEFAULT_SOLVER_ITERATIONS, DEFAULT_SUBSTEPS};

use crate::args::{GravityArg, RerunArgs, UrdfOptions};
use crate::live::{finish_live, open_live};

/// `pdff simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// The arm's URDF file (default: the paper's human arm, built into pdff).
    #[arg(long)]
    pub urdf: Option<PathBuf>,
    #[command(flatten)]
    pub urdf_options: UrdfOptions,
    /// Joint angles at release, radians in the URDF's convention, comma separated (default:
    /// all 0).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub angles: Vec<f64>,
    /// Joint velocities at release (rad/s; default: all 0).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub velocities: Vec<f64>,
    /// Constant joint torques (N m; default: all 0).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub torques: Vec<f64>,
    /// How long to simulate (s).
    #[arg(long, default_value_t = 10.0)]
    pub seconds: f64,
    /// The step that, divided by --substeps, is the physics step (s): the policies' step.
    #[arg(long, default_value_t = DEFAULT_DT)]
    pub dt: f64,
    /// Physics steps per --dt.
    #[arg(long, default_value_t = DEFAULT_SUBSTEPS)]
    pub substeps: usize,
    /// rapier solver iterations per physics step.
    #[arg(long, default_value_t = DEFAULT_SOLVER_ITERATIONS)]
    pub solver_iterations: usize,
    /// Gravity: world (the URDF's (0, 0, -9.81) m/s² projected into the arm's plane), off, or
    /// plane (-9.81 m/s² along the plane's -y; also `--gravity` alone).
    #[arg(long, value_enum, num_args = 0..=1, default_value_t = GravityArg::World, default_missing_value = "plane")]
    pub gravity: GravityArg,
    /// CSV file of the motion: time, angle_JOINT and velocity_JOINT per joint, tip_x, tip_y,
    /// kinetic, potential, energy; one row per physics step.
    #[arg(long)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub rerun: RerunArgs,
}

impl SimulateArgs {
    /// The library's plan.
    pub fn plan(&self) -> SimulatePlan {
        let mut p = SimulatePlan::default();
        if let Some(path) = &self.urdf {
            p.arm = ArmChoice::File(path.clone());
        }
        p.loader = self.urdf_options.loader();
        p.angles = self.angles.clone();
        p.velocities = self.velocities.clone();
        p.torques = self.torques.clone();
        p.seconds = self.seconds;
        p.dt = self.dt;
        p.substeps = self.substeps;
        p.solver_iterations = self.solver_iterations;
        p.gravity = self.gravity.into();
        p
    }
}

/// Runs `pdff simulate`.
pub fn run(args: &SimulateArgs) -> Result<()> {
    let started = std::time::Instant::now();
    let simulated = args.plan().run()?;
    let wall = started.elapsed().as_secs_f64();
    let (morphology, source, motion, gravity) = (
        &simulated.morphology,
        &simulated.source,
        &simulated.motion,
        simulated.gravity,
    );
    let energy = motion.energy();
    let (first, last) = (energy[0], energy[energy.len() - 1]);
    let largest = motion.largest_energy_change().unwrap_or(0.0);
    let names: Vec<&str> = morphology.joints().iter().map(|j| j.name.as_str()).collect();
    let fmt = |v: &[f64]| v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", ");
    println!(
        "simulated '{}' ({source}, joints {}) for {} s: {} physics steps of {} s, gravity ({}) {:?} m/s² in the plane, {:.2} s wall",
        morphology.name(),
        names.join(", "),
        args.seconds,
        motion.time.len() - 1,
        args.dt / args.substeps as f64,
        simulated.dynamics.gravity.name(),
        gravity,
        wall
    );
    println!(
        "end: angles ({}), velocities ({}), tip ({:.4}, {:.4})",
        fmt(&motion.angles[motion.angles.len() - 1]),
        fmt(&motion.velocities[motion.velocities.len() - 1]),
        motion.tip[motion.tip.len() - 1][0],
        motion.tip[motion.tip.len() - 1][1]
    );
    let dissipative = morphology
        .joints()
        .iter()
        .any(|j| j.damping > 0.0 || j.friction > 0.0)
        || !args.torques.iter().all(|t| *t == 0.0);
    let drift = match motion.energy_drift() {
        Some(d) => format!(
            " = {:.4} % of the largest kinetic energy{}",
            100.0 * d,
            if dissipative {
                " (the joints' damping, friction or torques change it: not all of it is drift)"
            } else {
                ""
            }
        ),
        None => String::new(),
    };
    println!(
        "energy: {first:.6} J at release, {last:.6} J at the end, the largest change {largest:.6} J{drift}"
    );
    for (j, name) in names.iter().enumerate() {
        let mut parts = Vec::new();
        if let Some(p) = motion.period(j) {
            parts.push(format!("period {p:.5} s"));
        }
        if let Some(r) = motion.amplitude_rate(j) {
            parts.push(format!("amplitude rate {r:.3e} /s"));
        }
        if !parts.is_empty() {
            println!("{name}: {}", parts.join(", "));
        }
    }
    if let Some(out) = &args.out {
        write_motion_csv(out, morphology, motion)?;
        println!("wrote {}", out.display());
    }
    let title = format!("simulate {}", morphology.name());
    let live = open_live(
        &args.rerun,
        &title,
        &PathBuf::from(format!("simulate_{}.rrd", morphology.name())),
    )?;
    if let Some(live) = &live {
        live.show_motion(&title, morphology, motion, gravity)?;
    }
    finish_live(live)
}
