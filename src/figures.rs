//! Figures as SVG files, drawn with plotters (no system fonts needed).
//!
//! Every figure that shows joints colours joint `m` with [`joint_colour`],
//! the same colours the rerun stream uses.

use std::path::Path;

use plotters::prelude::*;

use crate::experiment::ArmSummary;

/// Why a figure could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw figure '{path}': {message}")]
pub struct FigureError {
    /// The file being written.
    pub path: String,
    /// What went wrong.
    pub message: String,
}

fn fail(path: &Path) -> impl Fn(String) -> FigureError + '_ {
    move |message| FigureError {
        path: path.display().to_string(),
        message,
    }
}

/// The colour of joint `joint` (0-based): shoulder dark red through the
/// spectrum to the distal joints in blue and purple, cycling after ten.
pub fn joint_colour(joint: usize) -> (u8, u8, u8) {
    const COLOURS: [(u8, u8, u8); 10] = [
        (178, 24, 43),
        (239, 138, 98),
        (240, 200, 60),
        (102, 189, 99),
        (67, 147, 195),
        (33, 102, 172),
        (118, 42, 131),
        (194, 165, 207),
        (140, 81, 10),
        (128, 128, 128),
    ];
    COLOURS[joint % COLOURS.len()]
}

fn rgb(joint: usize) -> RGBColor {
    let (r, g, b) = joint_colour(joint);
    RGBColor(r, g, b)
}

/// The paper's results figure for one arm: the relative exploration
/// `lambda_m / Σ lambda` of every joint stacked (joint 1 at the bottom), the
/// total exploration `Σ lambda` as a thick black line on the right axis,
/// and at each joint's peak a vertical bar as high as the peak value.
pub fn results_figure(path: &Path, title: &str, summary: &ArmSummary) -> Result<(), FigureError> {
    let err = fail(path);
    let updates = summary.total.len();
    let dofs = summary.peaks.len();
    let total_max = summary.total.iter().copied().fold(0.0, f64::max) * 1.05;
    let root = SVGBackend::new(path, (900, 480)).into_drawing_area();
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
        let points: Vec<(f64, f64)> = summary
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
    for p in &summary.peaks {
        let x = p.update as f64;
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x - 0.45, 0.0), (x + 0.45, p.value)],
                ShapeStyle::from(&BLACK).filled(),
            )))
            .map_err(|e| err(e.to_string()))?;
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x - 0.3, 0.0), (x + 0.3, p.value)],
                rgb(p.joint - 1).filled(),
            )))
            .map_err(|e| err(e.to_string()))?;
    }
    chart
        .draw_secondary_series(LineSeries::new(
            summary
                .total
                .iter()
                .enumerate()
                .map(|(u, &t)| ((u + 1) as f64, t)),
            BLACK.stroke_width(3),
        ))
        .map_err(|e| err(e.to_string()))?
        .label("Σλ (right axis)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 12, y)], BLACK.stroke_width(3)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| err(e.to_string()))?;
    root.present().map_err(|e| err(e.to_string()))?;
    Ok(())
}
