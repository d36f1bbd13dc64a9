//! The analyses' figures: the sensitivity of every joint (E2) and the
//! interactions of every pair of joints (E3).

use plotters::prelude::*;

use crate::error::FigureError;
use crate::output::figures::style::{axis_top, colour, fail, ink_on, rgb};
use crate::output::palette::{HEAT_FULL, NEUTRAL, WHITE as PAPER, blend};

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
