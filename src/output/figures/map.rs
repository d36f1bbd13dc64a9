//! The morphology map: its cells, its axes and its heat map of the
//! freeing index over link ratio and number of joints.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::FigureError;
use crate::output::figures::style::{colour, fail, ink_on};
use crate::output::numbers::rounded;
use crate::output::palette::{DIVERGING_NEGATIVE, DIVERGING_POSITIVE, NEUTRAL, WHITE as PAPER, blend};

/// One cell of the morphology map: its link ratio `r`, its number of
/// joints, the freeing index (NaN: undefined) with its 90 % interval, and
/// the shoulder's peak share.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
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
