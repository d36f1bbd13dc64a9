//! Which planar chain to carve out of a URDF file, and how large a file
//! may be: the flags of every command that reads a user's URDF, translated
//! into the library's [`Loader`].

use std::path::PathBuf;

use clap::Args;

use pdff::model::{Loader, MAX_MESH_BYTES, MAX_URDF_BYTES, Morphology, Selection};

/// Which planar chain to carve out of each URDF file, and how large a file
/// may be (every command that reads URDF files).
#[derive(Args, Debug, Clone)]
pub struct UrdfOptions {
    /// The joints of the arm, comma separated (default: every revolute and continuous
    /// joint). Every other revolute or continuous joint between the base and the tip is
    /// locked (see --lock); prismatic joints and branches beyond the tip are ignored.
    #[arg(long, value_delimiter = ',')]
    pub joints: Option<Vec<String>>,
    /// Angles of locked joints in radians, NAME=ANGLE, comma separated (default: 0; an
    /// angle must lie within the joint's limits).
    #[arg(long, value_delimiter = ',', value_parser = parse_lock, allow_negative_numbers = true)]
    pub lock: Vec<(String, f64)>,
    /// The end-effector link (default: the rule of the guide's chapter "Bringing your own robot").
    #[arg(long)]
    pub tip: Option<String>,
    /// The largest URDF file read, in bytes (16 MiB); larger ones are refused unread.
    #[arg(long, default_value_t = MAX_URDF_BYTES)]
    pub max_urdf_bytes: u64,
    /// The folder of ROS package NAME, for meshes named package://NAME/...; repeatable.
    /// Without it, the package is looked for without ROS: the nearest folder above the
    /// URDF whose package.xml names it, a folder named NAME above or beside one, then
    /// ROS_PACKAGE_PATH.
    #[arg(long, value_name = "NAME=DIR", value_parser = parse_package)]
    pub package_path: Vec<(String, PathBuf)>,
    /// The largest mesh file read, in bytes (64 MiB); a larger one is not drawn, and is
    /// refused as the source of the tip.
    #[arg(long, default_value_t = MAX_MESH_BYTES)]
    pub max_mesh_bytes: u64,
}

impl Default for UrdfOptions {
    /// Every revolute and continuous joint, the tip by the rule, the 16 MiB limit.
    fn default() -> Self {
        Self {
            joints: None,
            lock: Vec::new(),
            tip: None,
            max_urdf_bytes: MAX_URDF_BYTES,
            package_path: Vec::new(),
            max_mesh_bytes: MAX_MESH_BYTES,
        }
    }
}

impl UrdfOptions {
    /// The library's selection.
    pub fn selection(&self) -> Selection {
        let mut selection = match &self.joints {
            Some(joints) => Selection::joints(joints.iter().cloned()),
            None => Selection::all(),
        };
        for (joint, angle) in &self.lock {
            selection = selection.lock(joint.clone(), *angle);
        }
        match &self.tip {
            Some(tip) => selection.tip(tip.clone()),
            None => selection,
        }
    }

    /// The library's loader with these options.
    pub fn loader(&self) -> Loader {
        let mut loader = Morphology::loader()
            .selection(self.selection())
            .max_bytes(self.max_urdf_bytes)
            .max_mesh_bytes(self.max_mesh_bytes);
        for (name, dir) in &self.package_path {
            loader = loader.package_path(name.clone(), dir.clone());
        }
        loader
    }
}

/// Parses `NAME=DIR` (a ROS package's folder).
pub fn parse_package(text: &str) -> std::result::Result<(String, PathBuf), String> {
    match text.split_once('=') {
        Some((name, dir)) if !name.trim().is_empty() && !dir.is_empty() => {
            Ok((name.trim().to_string(), PathBuf::from(dir)))
        }
        _ => Err(format!(
            "expected NAME=DIR (a package name and its folder), got '{text}'"
        )),
    }
}

/// Parses `NAME=ANGLE` (radians).
pub fn parse_lock(text: &str) -> std::result::Result<(String, f64), String> {
    let Some((name, angle)) = text.split_once('=') else {
        return Err(format!("expected NAME=ANGLE (radians), got '{text}'"));
    };
    let angle: f64 = angle
        .trim()
        .parse()
        .map_err(|_| format!("'{angle}' is not a number of radians"))?;
    if !angle.is_finite() {
        return Err(format!("'{angle}' is not a finite angle"));
    }
    Ok((name.trim().to_string(), angle))
}
