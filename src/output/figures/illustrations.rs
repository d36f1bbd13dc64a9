//! The paper's illustrations: the task (the learned movements as
//! stroboscopic poses) and one PI^BB update on a toy problem.

use plotters::prelude::*;

use crate::error::FigureError;
use crate::output::figures::style::{colour, fail, rgb};
use crate::output::palette::{NEUTRAL, PIBB_AFTER, PIBB_BEFORE, PIBB_SAMPLES, blend};

/// One arm of the task figure: its caption, its poses (each the joint
/// positions from the base to the tip), and its target.
pub type ArmPoses = (String, Vec<Vec<[f64; 2]>>, [f64; 2]);

/// The task figure: for each arm, the learned movement as stroboscopic arm
/// poses (link segments coloured by joint, lighter for earlier poses), the
/// end-effector path and the target. `arms` holds (name, poses as joint
/// positions, target).
pub fn task_figure(arms: &[ArmPoses]) -> Result<String, FigureError> {
    let err = fail("task");
    let mut svg = String::new();
    {
        let n = arms.len().max(1) as u32;
        let root = SVGBackend::with_string(&mut svg, (340 * n, 380)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        for (area, (name, poses, target)) in root.split_evenly((1, arms.len().max(1))).iter().zip(arms) {
            let mut chart = ChartBuilder::on(area)
                .caption(name, ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(35)
                .build_cartesian_2d(-0.6f64..1.1f64, -0.3f64..1.1f64)
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .disable_mesh()
                .draw()
                .map_err(|e| err(e.to_string()))?;
            let k = poses.len().max(2) as f64 - 1.0;
            for (i, pose) in poses.iter().enumerate() {
                let fade = 0.25 + 0.75 * i as f64 / k;
                for (m, seg) in pose.windows(2).enumerate() {
                    chart
                        .draw_series(LineSeries::new(
                            [(seg[0][0], seg[0][1]), (seg[1][0], seg[1][1])],
                            rgb(m).mix(fade).stroke_width(2),
                        ))
                        .map_err(|e| err(e.to_string()))?;
                }
            }
            chart
                .draw_series(LineSeries::new(
                    poses.iter().filter_map(|p| p.last()).map(|t| (t[0], t[1])),
                    colour(NEUTRAL).stroke_width(1),
                ))
                .map_err(|e| err(e.to_string()))?;
            chart
                .draw_series(std::iter::once(Cross::new(
                    (target[0], target[1]),
                    6,
                    colour(NEUTRAL).stroke_width(2),
                )))
                .map_err(|e| err(e.to_string()))?;
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

/// A 2-D Gaussian: mean and covariance `[[a, b], [b, c]]`.
pub type Gaussian2 = ([f64; 2], [[f64; 2]; 2]);

/// One PI^BB update, as the illustration draws it.
#[derive(Debug, Clone, Copy)]
#[non_exhaustive]
pub struct PibbUpdate<'a> {
    /// The samples.
    pub samples: &'a [[f64; 2]],
    /// Their weights.
    pub weights: &'a [f64],
    /// The distribution before the update.
    pub before: Gaussian2,
    /// The distribution after it.
    pub after: Gaussian2,
}

fn ellipse(mean: [f64; 2], cov: [[f64; 2]; 2]) -> Vec<(f64, f64)> {
    // One standard deviation: mean + L (cos t, sin t) with L L' = cov.
    let l11 = cov[0][0].max(0.0).sqrt();
    let l21 = if l11 > 0.0 { cov[1][0] / l11 } else { 0.0 };
    let l22 = (cov[1][1] - l21 * l21).max(0.0).sqrt();
    (0..=64)
        .map(|i| {
            let t = i as f64 / 64.0 * std::f64::consts::TAU;
            let (c, s) = (t.cos(), t.sin());
            (mean[0] + l11 * c, mean[1] + l21 * c + l22 * s)
        })
        .collect()
}

/// The paper's PI^BB illustration (its Fig. 2) on `J(θ) = ‖θ‖`: left, one
/// update (samples sized by weight, the distribution before in blue and
/// after in red); right, the means and covariances of several updates
/// converging to the origin.
pub fn pibb_figure(first: &PibbUpdate<'_>, history: &[Gaussian2]) -> Result<String, FigureError> {
    let err = fail("pibb");
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let areas = root.split_evenly((1, 2));
        let blue = colour(PIBB_BEFORE);
        let red = colour(PIBB_AFTER);
        let green = colour(PIBB_SAMPLES);
        {
            let mut chart = ChartBuilder::on(&areas[0])
                .caption("one update: samples sized by weight", ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(35)
                .build_cartesian_2d(0f64..20f64, 0f64..20f64)
                .map_err(|e| err(e.to_string()))?;
            chart.configure_mesh().draw().map_err(|e| err(e.to_string()))?;
            let wmax = first.weights.iter().copied().fold(0.0, f64::max).max(1e-12);
            for (s, w) in first.samples.iter().zip(first.weights) {
                let r = (2.0 + 10.0 * (w / wmax).sqrt()) as i32;
                chart
                    .draw_series(std::iter::once(Circle::new(
                        (s[0], s[1]),
                        r,
                        green.mix(0.6).filled(),
                    )))
                    .map_err(|e| err(e.to_string()))?;
            }
            for ((m, c), colour) in [(first.before, blue), (first.after, red)] {
                chart
                    .draw_series(LineSeries::new(ellipse(m, c), colour.stroke_width(2)))
                    .map_err(|e| err(e.to_string()))?;
                chart
                    .draw_series(std::iter::once(Circle::new((m[0], m[1]), 5, colour.filled())))
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        let mut chart = ChartBuilder::on(&areas[1])
            .caption("several updates converge to θ* = (0, 0)", ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(35)
            .build_cartesian_2d(-4f64..16f64, -4f64..16f64)
            .map_err(|e| err(e.to_string()))?;
        chart.configure_mesh().draw().map_err(|e| err(e.to_string()))?;
        let k = history.len().max(2) as f64 - 1.0;
        for (i, u) in history.iter().enumerate() {
            let f = i as f64 / k;
            let shade = colour(blend(PIBB_BEFORE, PIBB_AFTER, f));
            chart
                .draw_series(LineSeries::new(ellipse(u.0, u.1), shade.stroke_width(1)))
                .map_err(|e| err(e.to_string()))?;
        }
        chart
            .draw_series(LineSeries::new(
                history.iter().map(|u| (u.0[0], u.0[1])),
                colour(NEUTRAL).stroke_width(2),
            ))
            .map_err(|e| err(e.to_string()))?;
        chart
            .draw_series(std::iter::once(Cross::new(
                (0.0, 0.0),
                6,
                colour(NEUTRAL).stroke_width(2),
            )))
            .map_err(|e| err(e.to_string()))?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}
