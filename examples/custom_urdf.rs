//! Tutorial: swap in your own arm. Any planar chain of revolute joints
//! described as a URDF file learns the same task, and streams to rerun.
//!
//! ```text
//! cargo run --release --example custom_urdf -- urdf/three_link.urdf 0.3,0.5
//! cargo run --release --example custom_urdf -- mine.urdf 0.2,0.6 save=mine.rrd
//! ```
//!
//! Arguments: the URDF file, optionally the target x,y, optionally the rerun
//! sink (default spawn: a viewer, or `custom_urdf.rrd` without one).
//! Write your own arm with
//! `cargo run --release -- urdf --name mine --lengths 0.5,0.3,0.2 --out mine.urdf`.

use std::path::Path;

use pdff::observer::RerunSink;
use pdff::observer::rerun::{RerunObserver, Stream, session_layout, shape_notes};
use pdff::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "urdf/three_link.urdf".into());
    let target: Vec<f64> = args
        .next()
        .unwrap_or_else(|| "0.3,0.5".into())
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()?;
    let [x, y] = target[..] else {
        return Err("the target is two numbers x,y".into());
    };
    let sink: RerunSink = args.next().map_or(Ok(RerunSink::Spawn), |s| s.parse())?;

    // A bad file gets an error that names the joint or link to fix.
    let morphology = Morphology::from_file(&path)?;
    let session = Session::new(&morphology, [x, y], SessionConfig::default(), 1)?;

    // The same three steps as in human_urdf: open, lay out, observe.
    let stream = Stream::open(&sink, morphology.name(), Path::new("custom_urdf.rrd"))?;
    let record = match &stream {
        Some(stream) => {
            if let Some(notice) = stream.notice() {
                println!("{notice}");
            }
            // The arm is drawn with its own URDF shapes; what cannot be drawn is said.
            for note in shape_notes(&morphology) {
                println!("{note}");
            }
            let radius = morphology.total_length().max(x.hypot(y));
            stream.send_layout(&session_layout(morphology.name(), "", radius))?;
            let mut viewer = RerunObserver::new(stream.recording(), &session, "")?;
            session.run(&mut [&mut viewer])?
        }
        None => session.run(&mut [])?,
    };
    if let Some(stream) = stream {
        // Where the recording went, in one line (the viewer, a file, or a file instead).
        println!("{}", stream.finish()?);
    }

    println!(
        "{path}: {} joints, reach error {:.4}",
        morphology.dofs(),
        record.final_error
    );
    for (m, lambda) in record.final_lambdas.iter().enumerate() {
        let peak = record.lambda_of(m)?.iter().copied().fold(0.0, f64::max);
        println!("joint {}: peak lambda {peak:.3}, final {lambda:.3}", m + 1);
    }
    Ok(())
}
