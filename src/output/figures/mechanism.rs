//! The mechanism study's figure: how many joints each arm frees against
//! the covariance learning rate, one line per arm and centre, CMA-ES's
//! block variants as marks, one panel per preset.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::FigureError;
use crate::output::figures::style::{colour, fail};
use crate::output::numbers::rounded;
use crate::output::palette::JOINT_COLOURS;

/// How a [`RateLine`] is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum LineStyle {
    /// A solid line through filled circles (covariance around the old mean).
    Solid,
    /// A dashed line through hollow circles (around the new mean).
    Dashed,
    /// Triangles pointing up, no line (CMA-ES, step size fixed).
    Up,
    /// Squares, no line (CMA-ES, step size adapted).
    Square,
}

/// One line of the mechanism figure: an arm's joints freed at each rate.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct RateLine {
    /// The legend's text (`None`: not in the legend).
    pub label: Option<String>,
    /// Which arm (its colour, and a small vertical offset so that arms
    /// with the same count stay visible).
    pub arm: usize,
    /// How it is drawn.
    pub style: LineStyle,
    /// `(rate, joints freed)`, any order.
    pub points: Vec<(f64, usize)>,
}

impl RateLine {
    /// A line of these points.
    pub fn new(label: Option<String>, arm: usize, style: LineStyle, points: Vec<(f64, usize)>) -> Self {
        Self {
            label,
            arm,
            style,
            points,
        }
    }
}

/// The figure: per panel (a title and its lines), joints freed against the
/// rate on a log axis; `joints` is the top of the y axis.
pub fn mechanism_figure(panels: &[(String, Vec<RateLine>)], joints: usize) -> Result<String, FigureError> {
    let err = fail("mechanism");
    let rates = || {
        panels
            .iter()
            .flat_map(|(_, l)| l.iter().flat_map(|l| l.points.iter().map(|p| p.0)))
    };
    let lo = rates()
        .filter(|r| *r > 0.0 && r.is_finite())
        .fold(1.0f64, f64::min)
        * 0.7;
    let top = joints.max(1) as f64 + 0.5;
    let mut svg = String::new();
    {
        let width = 520 * panels.len().max(1) as u32;
        let root = SVGBackend::with_string(&mut svg, (width, 490)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let (plots, foot) = root.split_vertically(460);
        let areas = plots.split_evenly((1, panels.len().max(1)));
        for (area, (title, lines)) in areas.iter().zip(panels) {
            let mut chart = ChartBuilder::on(area)
                .caption(title, ("sans-serif", 16))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(40)
                .build_cartesian_2d((lo..1.4f64).log_scale(), -0.3f64..top)
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .x_desc("covariance learning rate α (log scale; 1: PI^BB's)")
                .y_desc("joints freed")
                .x_label_formatter(&|x| format!("{}", rounded(*x, 3)))
                .y_label_formatter(&|y| format!("{y:.0}"))
                .draw()
                .map_err(|e| err(e.to_string()))?;
            for line in lines {
                let c = colour(JOINT_COLOURS[(2 * line.arm) % JOINT_COLOURS.len()]);
                let offset = 0.07 * (line.arm as f64 - 1.0);
                let mut points: Vec<(f64, f64)> = line
                    .points
                    .iter()
                    .filter(|p| p.0 > 0.0 && p.0.is_finite())
                    .map(|&(r, f)| (r, f as f64 + offset))
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                let style = c.stroke_width(2);
                let drawn = match line.style {
                    LineStyle::Solid => chart.draw_series(LineSeries::new(points.clone(), style)),
                    LineStyle::Dashed => {
                        chart.draw_series(DashedLineSeries::new(points.clone(), 6, 4, style))
                    }
                    LineStyle::Up => {
                        chart.draw_series(points.iter().map(|&p| TriangleMarker::new(p, 7, c.filled())))
                    }
                    LineStyle::Square => chart.draw_series(points.iter().map(|&(x, y)| {
                        EmptyElement::at((x, y)) + Rectangle::new([(-5, -5), (5, 5)], c.stroke_width(2))
                    })),
                }
                .map_err(|e| err(e.to_string()))?;
                if let Some(label) = &line.label {
                    drawn
                        .label(label.clone())
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
                }
                if matches!(line.style, LineStyle::Solid | LineStyle::Dashed) {
                    let filled = line.style == LineStyle::Solid;
                    chart
                        .draw_series(points.iter().map(|&p| {
                            let style = if filled { c.filled() } else { c.stroke_width(2) };
                            EmptyElement::at(p) + Circle::new((0, 0), 4, style)
                        }))
                        .map_err(|e| err(e.to_string()))?;
                }
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.3))
                .label_font(("sans-serif", 12))
                .draw()
                .map_err(|e| err(e.to_string()))?;
        }
        let note = TextStyle::from(("sans-serif", 12).into_font()).pos(Pos::new(HPos::Left, VPos::Bottom));
        foot.draw(&Text::new(
            "solid line, filled circles: PI^BB, covariance around the old mean; dashed, hollow: around the new mean; \
             at α = 1, triangles: CMA-ES with per-joint blocks and c_μ = 1, σ fixed; squares: σ adapted",
            (14, 22),
            note,
        ))
        .map_err(|e| err(e.to_string()))?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}
