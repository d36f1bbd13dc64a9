//! `pdff urdf`: write the URDF of a straight planar arm.

use std::path::Path;

use anyhow::{Context, Result};

use pdff::error::ParameterError;
use pdff::model::{Morphology, PaperArm, planar_arm_urdf};
use pdff::output::write_result;

/// Writes the arm `name` with link `lengths` to `out` (or standard output).
pub fn run(name: &str, lengths: &[f64], out: Option<&Path>) -> Result<()> {
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    {
        return Err(ParameterError::new(
            "name",
            format!("'{name}'"),
            "use letters, digits, '_', '-' and '.' only",
        )
        .into());
    }
    if let Some(l) = lengths.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
        return Err(
            ParameterError::new("lengths", l, "every link length must be a finite number > 0").into(),
        );
    }
    // Validate through the loader: the written file must load.
    let text = planar_arm_urdf(name, lengths);
    Morphology::from_urdf_str(&text).context("these lengths do not make a valid arm")?;
    write(&text, out)
}

/// Writes the paper's arm `arm`, as built into pdff, to `out` (or standard output).
pub fn paper(arm: PaperArm, out: Option<&Path>) -> Result<()> {
    write(arm.urdf(), out)
}

fn write(text: &str, out: Option<&Path>) -> Result<()> {
    match out {
        Some(path) => Ok(write_result(path, text)?),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}
