//! The ablation's heat map of effects: one row per switch, one column per
//! statistic.

use plotters::prelude::*;

use crate::error::FigureError;
use crate::output::figures::style::{colour, fail, ink_on};
use crate::output::palette::{DIVERGING_NEGATIVE, DIVERGING_POSITIVE, WHITE as PAPER, blend};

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
