//! The robots study's figure: when each joint is freed, one row per robot
//! and mode.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::FigureError;
use crate::output::figures::style::{fail, rgb};

/// The figure: per row (a label and each joint's freeing update, `None`:
/// never freed) a marker at the update each joint is freed, in the joint's
/// colour and with its number; `updates` is the end of the x axis.
pub fn robots_figure(rows: &[(String, Vec<Option<usize>>)], updates: usize) -> Result<String, FigureError> {
    let err = fail("robots");
    let n = rows.len().max(1);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 60 + 28 * n as u32 + 50)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                "when each joint is freed (joint number in its colour; missing: never freed)",
                ("sans-serif", 16),
            )
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(300)
            .build_cartesian_2d(0f64..updates.max(1) as f64 + 1.0, -0.5f64..n as f64 - 0.5)
            .map_err(|e| err(e.to_string()))?;
        let label = |y: &f64| {
            let k = y.round();
            if (y - k).abs() > 1e-6 || k < 0.0 {
                return String::new();
            }
            rows.get(n - 1 - k as usize)
                .map_or(String::new(), |r| r.0.clone())
        };
        chart
            .configure_mesh()
            .x_desc("update")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_labels(n)
            .y_label_formatter(&label)
            .disable_y_mesh()
            .draw()
            .map_err(|e| err(e.to_string()))?;
        for (k, (_, freed)) in rows.iter().enumerate() {
            let y = (n - 1 - k) as f64;
            for (m, at) in freed.iter().enumerate() {
                let Some(u) = at else { continue };
                let c = rgb(m);
                let style = TextStyle::from(("sans-serif", 13).into_font())
                    .color(&c)
                    .pos(Pos::new(HPos::Center, VPos::Bottom));
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((*u as f64, y))
                            + Circle::new((0, 0), 5, c.filled())
                            + Text::new(format!("{}", m + 1), (0, -6), style),
                    ))
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}
