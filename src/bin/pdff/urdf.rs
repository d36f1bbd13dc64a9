//! `pdff urdf`: write the URDF of a straight planar arm.

use std::path::Path;

use anyhow::Result;

use pdff::model::{PaperArm, checked_planar_arm_urdf};
use pdff::output::write_urdf;

/// Writes the arm `name` with link `lengths` to `out` (or standard output).
pub fn run(name: &str, lengths: &[f64], out: Option<&Path>) -> Result<()> {
    write(&checked_planar_arm_urdf(name, lengths)?, out)
}

/// Writes the paper's arm `arm`, as built into pdff, to `out` (or standard output).
pub fn paper(arm: PaperArm, out: Option<&Path>) -> Result<()> {
    write(arm.urdf(), out)
}

fn write(text: &str, out: Option<&Path>) -> Result<()> {
    match out {
        Some(path) => Ok(write_urdf(path, text)?),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}

/// `pdff urdf --paper`.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PaperArmArg {
    Human,
    Equidistant,
    /// Also `inverted_human`, the arm's name in files and reports.
    #[value(alias = "inverted_human")]
    InvertedHuman,
}

impl From<PaperArmArg> for PaperArm {
    fn from(a: PaperArmArg) -> Self {
        match a {
            PaperArmArg::Human => PaperArm::Human,
            PaperArmArg::Equidistant => PaperArm::Equidistant,
            PaperArmArg::InvertedHuman => PaperArm::InvertedHuman,
        }
    }
}
