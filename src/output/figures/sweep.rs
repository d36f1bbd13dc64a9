//! The morphology sweep's figure: the proximodistal index and the
//! shoulder's peak share against the link ratio.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::FigureError;
use crate::output::figures::style::{axis_top, colour, fail};
use crate::output::numbers::rounded;
use crate::output::palette::{DIVERGING_NEGATIVE, DIVERGING_POSITIVE};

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
