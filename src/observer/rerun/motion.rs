//! A free motion ([`simulate`](crate::sim::simulate)) as a recording: the
//! arm swinging on a `time` timeline, its hand's path, the gravity it feels
//! as an arrow, and its kinetic, potential and total energy; with the
//! layout it opens with.

use rerun::{LineStrips3D, Points3D, RecordingStream, Scalars, SeriesLines};

use crate::model::Morphology;
use crate::observer::rerun::blueprint::{Layout, Part};
use crate::observer::rerun::layout::{Legend, arm_view, plot};
use crate::observer::rerun::session::{colour, gravity_arrow, xyz};
use crate::observer::sink::StreamError;
use crate::output::palette::{COST_PARTS, NEUTRAL, joint_colour};
use crate::sim::Motion;

/// The timeline a free motion plays on (seconds).
pub const TIME_TIMELINE: &str = "time";

/// Logs `motion` of `morphology`, which felt `gravity` (plane frame, m/s²),
/// and sends the layout: the arm beside its energies, opening on the `time`
/// timeline.
pub fn log_motion(
    rec: &RecordingStream,
    title: &str,
    morphology: &Morphology,
    motion: &Motion,
    gravity: [f64; 2],
) -> Result<(), StreamError> {
    motion
        .check(morphology.dofs())
        .map_err(|e| StreamError::Deliver(e.to_string()))?;
    let radius = morphology.total_length();
    Layout::new(
        Part::horizontal(
            title,
            vec![
                arm_view(&format!("{title}: the arm"), "arm", radius).into(),
                plot(
                    "energy (J)",
                    vec!["energy/**".to_string()],
                    None,
                    Legend::TopRight,
                )
                .into(),
            ],
            vec![0.5, 0.5],
        ),
        TIME_TIMELINE,
    )
    .send(rec)?;
    let log_static = |path: &str, what: &dyn rerun::AsComponents| {
        let _ = rec.log_static(path, what);
    };
    if let Some(arrow) = gravity_arrow(gravity, radius) {
        log_static("arm/gravity", &arrow);
    }
    log_static(
        "arm/reach",
        &LineStrips3D::new([(0..=64)
            .map(|i| {
                let a = i as f64 / 64.0 * std::f64::consts::TAU;
                xyz([radius * a.cos(), radius * a.sin()])
            })
            .collect::<Vec<_>>()])
        .with_colors([colour(NEUTRAL, 80)]),
    );
    let path: Vec<[f32; 3]> = motion.tip.iter().copied().map(xyz).collect();
    log_static(
        "arm/hand_path",
        &LineStrips3D::new([path]).with_colors([colour(NEUTRAL, 120)]),
    );
    for (name, c) in [
        ("kinetic", COST_PARTS[0]),
        ("potential", COST_PARTS[1]),
        ("total", COST_PARTS[2]),
    ] {
        log_static(
            &format!("energy/{name}"),
            &SeriesLines::new()
                .with_names([name])
                .with_colors([colour(c, 255)]),
        );
    }
    let dofs = morphology.dofs();
    let energy = motion.energy();
    for (i, &t) in motion.time.iter().enumerate() {
        rec.set_duration_secs(TIME_TIMELINE, t);
        let joints = morphology
            .joint_positions(&motion.angles[i])
            .map_err(|e| StreamError::Deliver(e.to_string()))?;
        let strips: Vec<Vec<[f32; 3]>> = joints.windows(2).map(|w| vec![xyz(w[0]), xyz(w[1])]).collect();
        let colours: Vec<_> = (0..dofs).map(|m| colour(joint_colour(m), 255)).collect();
        let _ = rec.log("arm/links", &LineStrips3D::new(strips).with_colors(colours));
        let _ = rec.log(
            "arm/joints",
            &Points3D::new(joints.iter().copied().map(xyz)).with_colors(
                (0..=dofs)
                    .map(|m| colour(if m < dofs { joint_colour(m) } else { NEUTRAL }, 255))
                    .collect::<Vec<_>>(),
            ),
        );
        let _ = rec.log("energy/kinetic", &Scalars::single(motion.kinetic[i]));
        let _ = rec.log("energy/potential", &Scalars::single(motion.potential[i]));
        let _ = rec.log("energy/total", &Scalars::single(energy[i]));
    }
    Ok(())
}
