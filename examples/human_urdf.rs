//! Tutorial: the human arm learns to reach (0, 0.85), and we watch it in
//! the rerun viewer, its joints freed one after the other, shoulder first.
//!
//! ```text
//! cargo run --release --example human_urdf                 # spawn a viewer, or write human_urdf.rrd
//! cargo run --release --example human_urdf -- save=me.rrd  # always write a file
//! ```
//!
//! With no rerun viewer of the same version on your PATH, the example saves
//! the stream to `human_urdf.rrd` and tells you how to open it
//! (`rerun human_urdf.rrd`) and how to install the viewer.

use std::path::Path;

use pdff::error::ObserverError;
use pdff::observer::RerunSink;
use pdff::observer::rerun::{RerunObserver, Stream, session_layout};
use pdff::optim::{Flow, Observer, UpdateState};
use pdff::prelude::*;

/// An observer sees the optimizer's state at every update. Besides the
/// viewer, this one keeps the relative exploration `lambda_m / Σ lambda` of
/// every joint, to print a table at the end.
#[derive(Default)]
struct Shares(Vec<Vec<f64>>);

impl Observer<Cost> for Shares {
    fn observe_update(&mut self, state: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        let total: f64 = state.lambdas.iter().sum();
        self.0.push(state.lambdas.iter().map(|l| l / total).collect());
        // An observer could also stop the run here (`Flow::Stop`), or fail it.
        Ok(Flow::Continue)
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // 1. The arm: the paper's human arm, whose URDF file (urdf/human.urdf)
    //    is built into pdff, validated into a planar chain of 6 revolute
    //    joints (link lengths 0.42, 0.35, 0.11, 0.04, 0.04, 0.03). Your own
    //    arm would be `Morphology::from_file("my_arm.urdf")?`. The session
    //    builds it as a rapier2d multibody.
    let morphology = Morphology::paper(PaperArm::Human)?;
    println!(
        "{}: {} joints, link lengths {:.3?}",
        morphology.name(),
        morphology.dofs(),
        morphology.lengths()
    );

    // 2. One session with the paper's settings: 100 updates of K = 20
    //    rollouts, each joint exploring with its own Gaussian.
    let target = [0.0, 0.85];
    let session = Session::new(&morphology, target, SessionConfig::default(), 1)?;

    // 3. Where to stream: a viewer by default (the first argument may say
    //    otherwise: off, connect, save=FILE.rrd). The layout puts the arm
    //    (seen down the plane's normal, y up, the reach disc in view) beside
    //    the exploration and cost plots.
    let sink: RerunSink = match std::env::args().nth(1) {
        Some(arg) => arg.parse()?,
        None => RerunSink::Spawn,
    };
    let stream = Stream::open(&sink, "human_urdf", Path::new("human_urdf.rrd"))?;
    if let Some(stream) = &stream {
        if let Some(notice) = stream.notice() {
            println!("{notice}");
        }
        stream.send_layout(&session_layout("human_urdf", "", morphology.total_length()))?;
    }

    // 4. Learn, with the viewer's observer watching every update: the mean
    //    movement, the 20 exploratory rollouts, lambda of each joint, costs.
    let mut shares = Shares::default();
    let record = match &stream {
        Some(stream) => {
            let mut viewer = RerunObserver::new(stream.recording(), &session, "")?;
            session.run(&mut [&mut shares, &mut viewer])?
        }
        None => session.run(&mut [&mut shares])?,
    };

    // 5. Deliver before exit, or the file may miss its end. A viewer gets
    //    5 s to take the recording; if it does not, the recording is saved
    //    to human_urdf.rrd instead.
    if let Some(stream) = stream {
        // One line: the viewer has it, or the file it was written to.
        println!("{}", stream.finish()?);
    }

    // 6. What the viewer shows, as a table: which joint explores most.
    println!("\nrelative exploration per joint (shoulder first):");
    println!("update  j1   j2   j3   j4   j5   j6   total lambda");
    for u in [0, 2, 4, 6, 9, 14, 19, 29, 49, 99] {
        let row: Vec<String> = shares.0[u].iter().map(|s| format!("{s:.2}")).collect();
        println!(
            "{:>6}  {}  {:.2}",
            u + 1,
            row.join(" "),
            record.total_exploration()[u]
        );
    }
    println!(
        "\nthe hand ends at ({:.3}, {:.3}), {:.3} from the target (0, 0.85)",
        record.final_tip[0], record.final_tip[1], record.final_error
    );
    Ok(())
}
