//! `pdff learn`: one session, through the library's [`LearnPlan`].

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;

use pdff::error::ObserverError;
use pdff::learn::{Cost, Target, TargetFrame};
use pdff::model::Note;
use pdff::optim::{Flow, Observer, UpdateState};
use pdff::output::{rounded, write_session_csv};
use pdff::reproduce::plan::{ArmChoice, LearnPlan};
use pdff::study::{Mode, REACHED_FRACTION};

use crate::args::{
    DynamicsArgs, NumericArgs, OptimizerArgs, PresetArgs, RerunArgs, UrdfOptions, parse_point,
    session_options,
};
use crate::live::{finish_live, open_live};

/// `pdff learn`.
#[derive(Args, Debug)]
pub struct LearnArgs {
    /// The arm's URDF file (default: the paper's human arm, built into pdff).
    #[arg(long)]
    pub urdf: Option<PathBuf>,
    #[command(flatten)]
    pub urdf_options: UrdfOptions,
    /// The target x,y: in the arm's plane (metres), or with `--target-frame
    /// task` in its task frame (units of the reach, x along the arm's rest
    /// direction) [default: 0,0.85 in the task frame: 0.85 of the reach, a
    /// quarter turn from the rest direction; for the paper's arms the plane
    /// point (0, 0.85)]
    #[arg(long, value_parser = parse_point, allow_negative_numbers = true)]
    pub target: Option<[f64; 2]>,
    /// The frame of `--target`: `plane` (metres in the arm's plane) or
    /// `task` (units of the reach, along the rest direction and its
    /// counter-clockwise perpendicular) [default: plane for a given target]
    #[arg(long, value_enum)]
    pub target_frame: Option<TargetFrameArg>,
    /// Random seed: the same seed gives the same numbers.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Per-update CSV file to write.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print only the final result.
    #[arg(long, short)]
    pub quiet: bool,
    /// The preset (default: paper) and its switches.
    #[command(flatten)]
    pub preset: PresetArgs,
    #[command(flatten)]
    pub optimizer: OptimizerArgs,
    #[command(flatten)]
    pub numeric: NumericArgs,
    #[command(flatten)]
    pub dynamics: DynamicsArgs,
    #[command(flatten)]
    pub rerun: RerunArgs,
}

impl LearnArgs {
    /// The library's plan.
    pub fn plan(&self) -> LearnPlan {
        let mut p = LearnPlan::default();
        if let Some(path) = &self.urdf {
            p.arm = ArmChoice::File(path.clone());
        }
        p.loader = self.urdf_options.loader();
        p.target = Target::requested(self.target, self.target_frame.map(TargetFrame::from));
        p.seed = self.seed;
        p.session = session_options(
            Some(&self.preset),
            Some(&self.optimizer),
            &self.numeric,
            Some(&self.dynamics),
        );
        p
    }
}

/// Prints one line every `every` updates.
struct Progress {
    every: usize,
    total: usize,
}

impl Observer<Cost> for Progress {
    fn observe_update(&mut self, s: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        if s.update == 1 || s.update.is_multiple_of(self.every) || s.update == self.total {
            let total: f64 = s.lambdas.iter().sum();
            let c = s.mean_evaluation;
            eprintln!(
                "update {:>4}/{}  sum lambda {:7.4}  cost of mean {:9.5} (reach {:.5}, comfort {:.5}, accel {:.5})",
                s.update,
                self.total,
                total,
                c.total(),
                c.reach,
                c.comfort,
                c.acceleration
            );
        }
        Ok(Flow::Continue)
    }
}

/// Runs `pdff learn`.
pub fn learn(args: &LearnArgs) -> Result<()> {
    let learning = args.plan().resolve()?;
    let (morphology, source, target, config) = (
        &learning.morphology,
        &learning.source,
        learning.target,
        &learning.config,
    );
    let session = learning.session()?;
    let dynamic = matches!(config.mode, Mode::Dynamic(_));
    for note in &morphology.info().notes {
        // Unlimited joints matter in dynamic mode only: there they are a warning.
        if dynamic && matches!(note, Note::UnlimitedRevolute { .. }) {
            eprintln!("warning: {}", crate::errors::render(note));
        } else if !args.quiet {
            eprintln!("note: {}", crate::errors::render(note));
        }
    }
    for notice in learning.notices() {
        eprintln!("warning: {}", crate::errors::render(notice));
    }
    if !args.quiet {
        eprintln!(
            "learning: arm '{}' ({} joints, reach {:.3}) from {}, target ({}, {}), {} updates x {} rollouts, seed {}, {}{}",
            morphology.name(),
            morphology.dofs(),
            morphology.total_length(),
            source,
            rounded(target[0], 6),
            rounded(target[1], 6),
            config.updates,
            config.optimizer.samples,
            args.seed,
            match &config.mode {
                Mode::Kinematic => "kinematic".to_string(),
                Mode::Dynamic(d) => format!(
                    "dynamic ({}, gravity {} {:?} m/s² in the plane, {} substep(s), {} obstacle(s))",
                    d.controller.label(),
                    d.gravity.name(),
                    d.gravity.in_plane(morphology),
                    d.substeps,
                    d.obstacles.len()
                ),
            },
            match learning_optimizer(args) {
                Some(o) if o != pdff::study::Optimizer::PiBB => format!(", optimizer {}", o.name()),
                _ => String::new(),
            }
        );
    }
    let mut progress = Progress {
        every: (config.updates / 10).max(1),
        total: config.updates,
    };
    let title = format!(
        "learn {} ({}, {}) seed {}",
        morphology.name(),
        rounded(target[0], 6),
        rounded(target[1], 6),
        learning.seed
    );
    let live = open_live(
        &args.rerun,
        &title,
        &PathBuf::from(format!("learn_{}.rrd", morphology.name())),
    )?;
    let mut viewer = match &live {
        Some(live) => {
            for note in live.shape_notes(morphology) {
                eprintln!("rerun: {note}");
            }
            live.show_session(&session, "", &title)?;
            Some(live.session_observer(&session, "")?)
        }
        None => None,
    };
    let mut observers: Vec<&mut dyn Observer<Cost>> = Vec::new();
    if !args.quiet {
        observers.push(&mut progress);
    }
    if let Some(v) = viewer.as_mut() {
        observers.push(&mut **v);
    }
    let record = session.run(&mut observers)?;
    drop(observers);
    drop(viewer);
    // Results first: a viewer problem must never cost them.
    let total = record.total_exploration();
    let (peak_update, peak) = record.total_peak();
    println!(
        "final: end effector ({:.4}, {:.4}), reach error {:.4}, cost {:.5} (reach {:.5}, comfort {:.5}, accel {:.5})",
        record.final_tip[0],
        record.final_tip[1],
        record.final_error,
        record.final_cost.total(),
        record.final_cost.reach,
        record.final_cost.comfort,
        record.final_cost.acceleration
    );
    println!(
        "exploration: sum lambda {:.4} at update 1, peak {:.4} at update {}, {:.4} at update {}",
        total[0],
        peak,
        peak_update,
        total[total.len() - 1],
        total.len()
    );
    if record.non_finite > 0 {
        println!(
            "warning: {} rollouts had a NaN or infinite cost and got weight 0",
            record.non_finite
        );
    }
    let reach = morphology.total_length();
    if record.dynamic {
        let terminal = config.cost.terminal.step(&config.policy.timing);
        let pairs = terminal * morphology.dofs();
        let saturated = record.final_cost.saturated;
        println!(
            "torque saturation: {saturated} of the final movement's {pairs} (step, joint) pairs at the effort limit"
        );
        if saturated > 0 {
            eprintln!(
                "warning: the learned movement saturates the torque ({saturated} of {pairs} (step, joint) pairs at <limit effort>): the arm cannot follow the policy; expect a larger reach error"
            );
        }
    }
    if record.final_error > REACHED_FRACTION * reach {
        eprintln!(
            "warning: the final reach error {:.4} is more than {}% of the arm's reach {:.4}",
            record.final_error,
            100.0 * REACHED_FRACTION,
            reach
        );
    }
    if let Some(out) = &args.out {
        write_session_csv(out, &record)?;
        println!("wrote {}", out.display());
    }
    finish_live(live)
}

/// The optimizer asked for.
fn learning_optimizer(args: &LearnArgs) -> Option<pdff::study::Optimizer> {
    args.optimizer.optimizer.map(pdff::study::Optimizer::from)
}

/// `pdff learn --target-frame`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TargetFrameArg {
    /// Metres in the arm's plane.
    Plane,
    /// Units of the reach along the arm's rest direction and its perpendicular.
    Task,
}

impl From<TargetFrameArg> for TargetFrame {
    fn from(frame: TargetFrameArg) -> Self {
        match frame {
            TargetFrameArg::Plane => TargetFrame::Plane,
            TargetFrameArg::Task => TargetFrame::Task,
        }
    }
}
