//! The study's curves: the results figure of one arm (the relative and
//! total exploration per update) and the variance figure (one joint's
//! `lambda` over the sessions, aligned by dynamic time warping or not).

use plotters::prelude::*;

use crate::error::FigureError;
use crate::output::figures::style::{axis_top, colour, fail, rgb};
use crate::output::palette::NEUTRAL;

/// The curves of a results figure: per update the relative exploration of
/// every joint and the total, and each joint's peak as `(joint from 1,
/// update from 1, value)`.
#[derive(Debug, Clone, Copy)]
#[non_exhaustive]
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
