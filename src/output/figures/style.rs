//! What every figure shares: the error of a failed drawing, the top of an
//! axis, and the palette as plotters colours.

use plotters::prelude::*;

use crate::error::FigureError;
use crate::output::palette::{Rgb, joint_colour, text_on};

/// The error of figure `figure` from plotters' message.
pub(super) fn fail(figure: &'static str) -> impl Fn(String) -> FigureError {
    move |message| FigureError { figure, message }
}

/// The top of an axis that shows `values`: the largest finite one (at
/// least `floor`) times `margin`, and never infinite: plotters places no
/// ticks on an infinite range (it loops), so infinities and values near
/// `f64::MAX` are left above the axis instead.
pub(super) fn axis_top(values: impl Iterator<Item = f64>, floor: f64, margin: f64) -> f64 {
    let top = values.filter(|v| v.is_finite()).fold(floor, f64::max);
    (top * margin).min(f64::MAX / 4.0)
}

/// Joint `joint`'s colour.
pub(super) fn rgb(joint: usize) -> RGBColor {
    colour(joint_colour(joint))
}

/// A palette colour as plotters'.
pub(super) fn colour((r, g, b): Rgb) -> RGBColor {
    RGBColor(r, g, b)
}

/// The style of a number written on a heat-map cell filled with `fill`.
pub(super) fn ink_on(fill: Rgb) -> TextStyle<'static> {
    ("sans-serif", 12).into_font().color(&colour(text_on(fill)))
}
