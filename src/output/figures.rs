//! Figures as SVG text, drawn with plotters (no system fonts needed).
//!
//! Every function renders plain data (numbers, names, points) and returns
//! the SVG; it computes nothing and imports nothing from the study or
//! analysis layers. Joints are coloured by [`joint_colour`], the palette
//! the rerun stream shares.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::FigureError;
use crate::output::numbers::rounded;
use crate::output::palette::{
    DIVERGING_NEGATIVE, DIVERGING_POSITIVE, HEAT_FULL, NEUTRAL, PIBB_AFTER, PIBB_BEFORE, PIBB_SAMPLES, Rgb,
    WHITE as PAPER, blend, joint_colour, text_on,
};

fn fail(figure: &'static str) -> impl Fn(String) -> FigureError {
    move |message| FigureError { figure, message }
}

/// The top of an axis that shows `values`: the largest finite one (at
/// least `floor`) times `margin`, and never infinite: plotters places no
/// ticks on an infinite range (it loops), so infinities and values near
/// `f64::MAX` are left above the axis instead.
fn axis_top(values: impl Iterator<Item = f64>, floor: f64, margin: f64) -> f64 {
    let top = values.filter(|v| v.is_finite()).fold(floor, f64::max);
    (top * margin).min(f64::MAX / 4.0)
}

fn rgb(joint: usize) -> RGBColor {
    colour(joint_colour(joint))
}

fn colour((r, g, b): Rgb) -> RGBColor {
    RGBColor(r, g, b)
}

/// The style of a number written on a heat-map cell filled with `fill`.
fn ink_on(fill: Rgb) -> TextStyle<'static> {
    ("sans-serif", 12).into_font().color(&colour(text_on(fill)))
}

/// One arm of the task figure: its caption, its poses (each the joint
/// positions from the base to the tip), and its target.
pub type ArmPoses = (String, Vec<Vec<[f64; 2]>>, [f64; 2]);

/// The curves of a results figure: per update the relative exploration of
/// every joint and the total, and each joint's peak as `(joint from 1,
/// update from 1, value)`.
#[derive(Debug, Clone, Copy)]
pub struct ExplorationCurves<'a> {
    /// `relative[u][m]`: `lambda_m / Σ lambda` at update `u + 1`.
    pub relative: &'a [Vec<f64>],
    /// `Σ lambda` per update.
    pub total: &'a [f64],
    /// Each joint's peak.
    pub peaks: &'a [(usize, usize, f64)],
}

/// The paper's results figure for one arm: the relative exploration
/// `lambda_m / Σ lambda` of every joint stacked (joint 1 at the bottom), the
/// total exploration `Σ lambda` as a thick line in the palette's neutral on the right axis,
/// and at each joint's peak a vertical bar as high as the peak value.
pub fn results_figure(title: &str, curves: &ExplorationCurves<'_>) -> Result<String, FigureError> {
    let err = fail("results");
    let mut svg = String::new();
    {
        let updates = curves.total.len();
        let dofs = curves.peaks.len();
        let total_max = axis_top(curves.total.iter().copied(), 0.0, 1.05);
        let root = SVGBackend::with_string(&mut svg, (900, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .right_y_label_area_size(60)
            .build_cartesian_2d(1f64..updates as f64, 0f64..1f64)
            .map_err(|e| err(e.to_string()))?
            .set_secondary_coord(1f64..updates as f64, 0f64..total_max.max(1e-9));
        chart
            .configure_mesh()
            .x_desc("update")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("relative exploration λm / Σλ")
            .light_line_style(WHITE)
            .draw()
            .map_err(|e| err(e.to_string()))?;
        chart
            .configure_secondary_axes()
            .y_desc("total exploration Σλ")
            .draw()
            .map_err(|e| err(e.to_string()))?;
        // Stacked areas: draw the cumulative sum up to joint m, from the top
        // joint down, so that each lower band paints over the one above.
        for m in (0..dofs).rev() {
            let points: Vec<(f64, f64)> = curves
                .relative
                .iter()
                .enumerate()
                .map(|(u, r)| ((u + 1) as f64, r[..=m].iter().sum()))
                .collect();
            chart
                .draw_series(AreaSeries::new(points, 0.0, rgb(m).mix(0.85)).border_style(rgb(m)))
                .map_err(|e| err(e.to_string()))?
                .label(format!("joint {}", m + 1))
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], rgb(m).filled()));
        }
        for &(joint, update, value) in curves.peaks {
            let x = update as f64;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - 0.45, 0.0), (x + 0.45, value)],
                    ShapeStyle::from(&BLACK).filled(),
                )))
                .map_err(|e| err(e.to_string()))?;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - 0.3, 0.0), (x + 0.3, value)],
                    rgb(joint.saturating_sub(1)).filled(),
                )))
                .map_err(|e| err(e.to_string()))?;
        }
        chart
            .draw_secondary_series(LineSeries::new(
                curves.total.iter().enumerate().map(|(u, &t)| ((u + 1) as f64, t)),
                colour(NEUTRAL).stroke_width(3),
            ))
            .map_err(|e| err(e.to_string()))?
            .label("Σλ (right axis)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 12, y)], colour(NEUTRAL).stroke_width(3)));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| err(e.to_string()))?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

/// E2's figure: for each arm, a bar per joint at the joint's position along
/// the arm (0 = shoulder, 1 = the tip), as high as the joint's sensitivity.
/// `arms` holds (name, joint positions along the arm, sensitivities).
pub fn sensitivity_figure(arms: &[(String, Vec<f64>, Vec<f64>)]) -> Result<String, FigureError> {
    let err = fail("sensitivity");
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (800, 260 * arms.len().max(1) as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let max = axis_top(arms.iter().flat_map(|(_, _, s)| s.iter().copied()), 1e-9, 1.1);
        for (area, (name, positions, values)) in root.split_evenly((arms.len().max(1), 1)).iter().zip(arms) {
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("{name}: cost decrease when one joint turns by π/10"),
                    ("sans-serif", 16),
                )
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(55)
                .build_cartesian_2d(-0.02f64..1.02f64, 0f64..max)
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .x_desc("joint position along the arm")
                .y_desc("Δ cost")
                .draw()
                .map_err(|e| err(e.to_string()))?;
            // The arm itself along the x axis, joints as dots.
            chart
                .draw_series(LineSeries::new(
                    [(0.0, 0.0), (1.0, 0.0)],
                    colour(NEUTRAL).stroke_width(3),
                ))
                .map_err(|e| err(e.to_string()))?;
            for (m, (&x, &v)) in positions.iter().zip(values).enumerate() {
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x - 0.008, 0.0), (x + 0.008, v)],
                        rgb(m).filled(),
                    )))
                    .map_err(|e| err(e.to_string()))?;
                chart
                    .draw_series(std::iter::once(Circle::new((x, 0.0), 4, rgb(m).filled())))
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

/// E3's figure: per arm, a heat map of the ratio of unchanged rankings for
/// every (proximal, distal) pair, the value written in each cell.
pub fn interactions_figure(arms: &[(String, Vec<Vec<f64>>, f64)]) -> Result<String, FigureError> {
    let err = fail("interactions");
    let mut svg = String::new();
    {
        let n = arms.len().max(1) as u32;
        let root = SVGBackend::with_string(&mut svg, (360 * n, 380)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        for (area, (name, ratio, median)) in root.split_evenly((1, arms.len().max(1))).iter().zip(arms) {
            let m = ratio.len();
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{name} (median {median:.2})"), ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(35)
                .build_cartesian_2d(0.5f64..m as f64 + 0.5, m as f64 + 0.5..0.5f64)
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("distal joint")
                .y_desc("proximal joint")
                .x_labels(m)
                .y_labels(m)
                .x_label_formatter(&|x| format!("{x:.0}"))
                .y_label_formatter(&|y| format!("{y:.0}"))
                .draw()
                .map_err(|e| err(e.to_string()))?;
            for (p, row) in ratio.iter().enumerate() {
                for (d, &v) in row.iter().enumerate() {
                    if !v.is_finite() {
                        continue;
                    }
                    // 0.5 -> white, 1.0 -> dark blue.
                    let k = ((v - 0.5) * 2.0).clamp(0.0, 1.0);
                    let fill = blend(PAPER, HEAT_FULL, k);
                    let shade = colour(fill);
                    let (x, y) = ((d + 1) as f64, (p + 1) as f64);
                    chart
                        .draw_series(std::iter::once(Rectangle::new(
                            [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)],
                            shade.filled(),
                        )))
                        .map_err(|e| err(e.to_string()))?;
                    chart
                        .draw_series(std::iter::once(Text::new(
                            format!("{v:.2}"),
                            (x - 0.3, y - 0.1),
                            ink_on(fill),
                        )))
                        .map_err(|e| err(e.to_string()))?;
                }
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

/// The variance figure: mean ± one standard deviation per update of one
/// joint's `lambda`, after aligning the sessions' curves with dynamic time
/// warping (filled band) and without (dashed lines).
pub fn variance_figure(
    title: &str,
    aligned: (&[f64], &[f64]),
    plain: (&[f64], &[f64]),
) -> Result<String, FigureError> {
    let err = fail("variance");
    let mut svg = String::new();
    {
        let n = aligned.0.len();
        let top = axis_top(
            aligned
                .0
                .iter()
                .zip(aligned.1)
                .chain(plain.0.iter().zip(plain.1))
                .map(|(m, s)| m + s),
            1e-9,
            1.05,
        );
        let root = SVGBackend::with_string(&mut svg, (900, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(1f64..n as f64, 0f64..top)
            .map_err(|e| err(e.to_string()))?;
        chart
            .configure_mesh()
            .x_desc("update")
            .y_desc("λ1")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .draw()
            .map_err(|e| err(e.to_string()))?;
        let band: Vec<(f64, f64)> = (0..n)
            .map(|u| ((u + 1) as f64, aligned.0[u] + aligned.1[u]))
            .chain(
                (0..n)
                    .rev()
                    .map(|u| ((u + 1) as f64, (aligned.0[u] - aligned.1[u]).max(0.0))),
            )
            .collect();
        chart
            .draw_series(std::iter::once(Polygon::new(band, rgb(0).mix(0.3))))
            .map_err(|e| err(e.to_string()))?
            .label("aligned: mean ± std")
            .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], rgb(0).mix(0.3).filled()));
        chart
            .draw_series(LineSeries::new(
                (0..n).map(|u| ((u + 1) as f64, aligned.0[u])),
                rgb(0).stroke_width(3),
            ))
            .map_err(|e| err(e.to_string()))?;
        for sign in [1.0, -1.0] {
            chart
                .draw_series(LineSeries::new(
                    (0..n).map(|u| ((u + 1) as f64, (plain.0[u] + sign * plain.1[u]).max(0.0))),
                    colour(NEUTRAL).mix(0.6),
                ))
                .map_err(|e| err(e.to_string()))?;
        }
        chart
            .draw_series(LineSeries::new(
                (0..n).map(|u| ((u + 1) as f64, plain.0[u])),
                colour(NEUTRAL).stroke_width(1),
            ))
            .map_err(|e| err(e.to_string()))?
            .label("not aligned: mean, mean ± std")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 12, y)], colour(NEUTRAL)));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| err(e.to_string()))?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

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

/// A heat map of effects: one row per `rows` entry (e.g. a switch), one
/// column per `columns` entry (e.g. a statistic); `values[r][c]`. Each
/// column is scaled by its largest magnitude (so columns of different units
/// compare), red for positive, blue for negative, the value written in the cell.
pub fn effects_figure(
    title: &str,
    rows: &[&str],
    columns: &[&str],
    values: &[Vec<f64>],
) -> Result<String, FigureError> {
    let err = fail("effects");
    let (nr, nc) = (rows.len().max(1), columns.len().max(1));
    let (cell_w, cell_h, left, top) = (96i32, 34i32, 130i32, 180i32);
    let width = (left + cell_w * nc as i32 + 20) as u32;
    let height = (top + cell_h * nr as i32 + 30) as u32;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        root.draw(&Text::new(title.to_string(), (10, 10), ("sans-serif", 18)))
            .map_err(|e| err(e.to_string()))?;
        let scale: Vec<f64> = (0..columns.len())
            .map(|c| {
                values
                    .iter()
                    .filter_map(|r| r.get(c))
                    .fold(0.0f64, |m, v| m.max(v.abs()))
                    .max(1e-300)
            })
            .collect();
        for (c, name) in columns.iter().enumerate() {
            let x = left + cell_w * c as i32 + 4;
            let style = ("sans-serif", 12).into_font().transform(FontTransform::Rotate270);
            root.draw(&Text::new(name.to_string(), (x + cell_w / 2 - 6, top - 6), style))
                .map_err(|e| err(e.to_string()))?;
        }
        for (r, name) in rows.iter().enumerate() {
            let y = top + cell_h * r as i32;
            root.draw(&Text::new(
                name.to_string(),
                (8, y + cell_h / 2 - 7),
                ("sans-serif", 13),
            ))
            .map_err(|e| err(e.to_string()))?;
            for (c, scale) in scale.iter().enumerate() {
                let v = values
                    .get(r)
                    .and_then(|row| row.get(c))
                    .copied()
                    .unwrap_or(f64::NAN);
                let f = if v.is_finite() {
                    (v / scale).clamp(-1.0, 1.0)
                } else {
                    0.0
                };
                let end = if f >= 0.0 {
                    DIVERGING_POSITIVE
                } else {
                    DIVERGING_NEGATIVE
                };
                let fill = blend(PAPER, end, f.abs());
                let x = left + cell_w * c as i32;
                root.draw(&Rectangle::new(
                    [(x, y), (x + cell_w - 2, y + cell_h - 2)],
                    colour(fill).filled(),
                ))
                .map_err(|e| err(e.to_string()))?;
                let text = if v.is_finite() {
                    format!("{v:+.3}")
                } else {
                    "-".into()
                };
                root.draw(&Text::new(text, (x + 10, y + cell_h / 2 - 7), ink_on(fill)))
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

/// One point of the sweep figure: a label (empty for the family's arms),
/// the ratio `r`, the proximodistal index and the shoulder's peak share.
pub type SweepPoint = (String, f64, f64, f64);

/// The sweep figure: left, the proximodistal index against `r` (log axis);
/// right, the shoulder's peak share; the family as a line, the paper's
/// arms (`marks`) as labelled diamonds.
pub fn sweep_figure(family: &[SweepPoint], marks: &[SweepPoint]) -> Result<String, FigureError> {
    let err = fail("sweep");
    let all = || family.iter().chain(marks);
    let lo = all()
        .map(|p| p.1)
        .filter(|v| v.is_finite())
        .fold(f64::INFINITY, f64::min)
        .clamp(1e-3, f64::MAX / 8.0)
        * 0.9;
    let hi = axis_top(all().map(|p| p.1), lo * 1.5, 1.1);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1000, 430)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let panels = root.split_evenly((1, 2));
        for (k, (area, (caption, y_range))) in panels
            .iter()
            .zip([
                ("proximodistal index (rank correlation)", -1.05f64..1.05f64),
                ("shoulder's peak share λ1 / Σλ", 0.0f64..1.0f64),
            ])
            .enumerate()
        {
            let mut chart = ChartBuilder::on(area)
                .caption(caption, ("sans-serif", 16))
                .margin(12)
                .x_label_area_size(35)
                .y_label_area_size(45)
                .build_cartesian_2d((lo..hi).log_scale(), y_range)
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .x_desc("link ratio r (log scale): < 1 proximal links long, > 1 distal links long")
                .x_label_formatter(&|x| format!("{x:.2}"))
                // A tick a rounding error below zero is labelled "0.0",
                // not "-0.0".
                .y_label_formatter(&|y| format!("{:.1}", rounded(*y, 1)))
                .draw()
                .map_err(|e| err(e.to_string()))?;
            let y = |p: &SweepPoint| if k == 0 { p.2 } else { p.3 };
            let line: Vec<(f64, f64)> = family
                .iter()
                .filter(|p| y(p).is_finite())
                .map(|p| (p.1, y(p)))
                .collect();
            let blue = colour(DIVERGING_NEGATIVE);
            chart
                .draw_series(LineSeries::new(line.clone(), blue.stroke_width(2)))
                .map_err(|e| err(e.to_string()))?;
            chart
                .draw_series(line.iter().map(|&(x, v)| Circle::new((x, v), 4, blue.filled())))
                .map_err(|e| err(e.to_string()))?;
            let red = colour(DIVERGING_POSITIVE);
            for m in marks.iter().filter(|m| y(m).is_finite()) {
                let (x, v) = (m.1, y(m));
                chart
                    .draw_series(std::iter::once(TriangleMarker::new((x, v), 7, red.filled())))
                    .map_err(|e| err(e.to_string()))?;
                // A label in the right half of the log axis ends at its
                // mark, so that it stays inside the panel.
                let right_half = x.ln() > 0.5 * (lo.ln() + hi.ln());
                let anchor = if right_half { HPos::Right } else { HPos::Left };
                let style =
                    TextStyle::from(("sans-serif", 12).into_font()).pos(Pos::new(anchor, VPos::Bottom));
                chart
                    .draw_series(std::iter::once(Text::new(m.0.clone(), (x, v), style)))
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

/// One cell of the morphology map: its link ratio `r`, its number of
/// joints, the freeing index (NaN: undefined) with its 90 % interval, and
/// the shoulder's peak share.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapCell {
    /// The link ratio `r`.
    pub ratio: f64,
    /// The number of joints.
    pub joints: usize,
    /// The freeing index (NaN: fewer than two joints freed).
    pub index: f64,
    /// Its 90 % bootstrap interval, if any resample defines it.
    pub interval: Option<[f64; 2]>,
    /// The shoulder's relative exploration at its peak.
    pub shoulder_peak: f64,
    /// How many joints are freed.
    pub freed: usize,
}

/// The axes of a morphology map: its distinct link ratios and numbers of
/// joints, each ascending, from every cell's `(ratio, joints)`.
pub(crate) fn map_axes(cells: impl Iterator<Item = (f64, usize)>) -> (Vec<f64>, Vec<usize>) {
    let (mut ratios, mut joints): (Vec<f64>, Vec<usize>) = cells.unzip();
    ratios.sort_by(f64::total_cmp);
    ratios.dedup();
    joints.sort_unstable();
    joints.dedup();
    (ratios, joints)
}

/// The morphology map: a heat map of the freeing index over link ratio
/// (columns) and number of joints (rows), diverging from blue (-1, hand
/// first) through white (0) to red (+1, shoulder first), in full colour
/// only where the 90 % interval lies on one side of 0 (pale where it holds
/// 0), grey where the index is undefined; every cell carries the index,
/// its interval, the number of freed joints and the shoulder's peak share
/// as text.
pub fn map_figure(cells: &[MapCell]) -> Result<String, FigureError> {
    let err = fail("map");
    let (ratios, joints) = map_axes(cells.iter().map(|c| (c.ratio, c.joints)));
    let (nx, ny) = (ratios.len().max(1), joints.len().max(1));
    let mut svg = String::new();
    {
        let size = (130 * nx as u32 + 140, 62 * ny as u32 + 150);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "freeing index [90 % interval]: red shoulder first, blue hand first, pale: interval holds 0, grey: undefined",
                ("sans-serif", 15),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(-0.5f64..nx as f64 - 0.5, -0.5f64..ny as f64 - 0.5)
            .map_err(|e| err(e.to_string()))?;
        let ratio_labels = ratios.clone();
        let joint_labels = joints.clone();
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("link ratio r (lengths proportional to r^i): < 1 proximal links long")
            .y_desc("joints")
            .x_labels(nx)
            .y_labels(ny)
            .x_label_formatter(&|x| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && i >= 0.0 {
                    ratio_labels
                        .get(i as usize)
                        .map_or(String::new(), |r| format!("{r:.2}"))
                } else {
                    String::new()
                }
            })
            .y_label_formatter(&|y| {
                let i = y.round();
                if (y - i).abs() < 1e-6 && i >= 0.0 {
                    joint_labels
                        .get(i as usize)
                        .map_or(String::new(), usize::to_string)
                } else {
                    String::new()
                }
            })
            .draw()
            .map_err(|e| err(e.to_string()))?;
        for c in cells {
            let (Some(x), Some(y)) = (
                ratios.iter().position(|r| *r == c.ratio),
                joints.iter().position(|j| *j == c.joints),
            ) else {
                continue;
            };
            // Full colour only where the interval is on one side of 0.
            let decided = c.interval.is_some_and(|[lo, hi]| lo > 0.0 || hi < 0.0);
            let fill = if c.index.is_finite() {
                let k = c.index.clamp(-1.0, 1.0) * if decided { 1.0 } else { 0.3 };
                if k >= 0.0 {
                    blend(PAPER, DIVERGING_POSITIVE, k)
                } else {
                    blend(PAPER, DIVERGING_NEGATIVE, -k)
                }
            } else {
                blend(PAPER, NEUTRAL, 0.6)
            };
            let (x, y) = (x as f64, y as f64);
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x - 0.48, y - 0.46), (x + 0.48, y + 0.46)],
                    colour(fill).filled(),
                )))
                .map_err(|e| err(e.to_string()))?;
            let index = if c.index.is_finite() {
                format!("{:+.2}", rounded(c.index, 2))
            } else {
                "undefined".to_string()
            };
            let interval = c.interval.map_or("no interval".to_string(), |[a, b]| {
                format!("[{:+.2}, {:+.2}]", rounded(a, 2), rounded(b, 2))
            });
            let lines = [
                (index, 0.28),
                (interval, 0.02),
                (
                    format!("{} freed, shoulder {:.2}", c.freed, c.shoulder_peak),
                    -0.24,
                ),
            ];
            for (text, dy) in lines {
                let style = ink_on(fill).pos(Pos::new(HPos::Center, VPos::Center));
                chart
                    .draw_series(std::iter::once(Text::new(text, (x, y + dy), style)))
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fill of the text element whose content is `content`.
    fn text_fill<'a>(svg: &'a str, content: &str) -> Option<&'a str> {
        let at = svg.find(&format!(">\n{content}\n</text>"))?;
        let open = svg[..at].rfind("<text")?;
        let fill = svg[open..at].find("fill=\"")? + open + 6;
        Some(&svg[fill..fill + 7])
    }

    /// Runs `draw` on a thread of its own, failing the test if it has not
    /// returned within 20 s (plotters loops on an infinite axis).
    fn within_20_s(draw: impl FnOnce() -> Result<String, FigureError> + Send + 'static) -> String {
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let _ = tx.send(draw());
        });
        let svg = rx
            .recv_timeout(std::time::Duration::from_secs(20))
            .expect("the figure was drawn within 20 s");
        svg.expect("the figure was drawn")
    }

    #[test]
    fn infinite_and_huge_values_leave_the_axes_finite() {
        for bad in [f64::INFINITY, f64::MAX, f64::NAN] {
            let svg =
                within_20_s(move || sensitivity_figure(&[("x".into(), vec![0.0, 0.5], vec![1.0, bad])]));
            assert!(svg.contains("cost decrease"));
            let family = vec![("".to_string(), 0.5, 0.2, 0.3), ("".to_string(), bad, 0.4, 0.5)];
            within_20_s(move || sweep_figure(&family, &[]));
        }
        within_20_s(|| sweep_figure(&[], &[]));
        assert_eq!(axis_top([1.0, 3.0, f64::INFINITY].into_iter(), 0.0, 1.5), 4.5);
        assert!(axis_top([f64::MAX].into_iter(), 0.0, 1.1).is_finite());
        assert_eq!(axis_top(std::iter::empty(), 1e-9, 1.1), 1e-9 * 1.1);
    }

    #[test]
    fn heat_map_numbers_are_white_on_dark_cells_and_black_on_light_ones() {
        // Each column is scaled by its largest magnitude.
        let values = [vec![1.0, -1.0, 0.01], vec![0.5, -0.5, 2.0]];
        let svg = effects_figure("t", &["a", "b"], &["x", "y", "z"], &values).unwrap();
        assert_eq!(text_fill(&svg, "+1.000"), Some("#FFFFFF"), "darkest red");
        assert_eq!(text_fill(&svg, "-1.000"), Some("#FFFFFF"), "darkest blue");
        assert_eq!(text_fill(&svg, "+0.010"), Some("#000000"), "nearly white");
    }

    #[test]
    fn the_sweep_figure_labels_zero_without_a_sign() {
        let point = |r: f64, index: f64| (String::new(), r, index, 0.5);
        let family = [point(0.5, 0.8), point(1.0, -0.3), point(2.0, 0.4)];
        let svg = sweep_figure(&family, &[("human".into(), 0.6, 0.0, 0.7)]).unwrap();
        assert!(svg.contains(">\n0.0\n</text>"), "a tick at 0");
        assert!(!svg.contains(">\n-0.0\n</text>"));
    }
}
