//! Static obstacles in the arm's plane for dynamic mode.
//!
//! An obstacle is a parry2d ball or box fixed in the plane frame; the
//! dynamic arm gives it a rapier collider, and the links (capsules along
//! each link) collide with it physically. Obstacles come from a small TOML
//! file:
//!
//! ```toml
//! [[obstacle]]
//! shape = "ball"
//! center = [0.35, 0.35]
//! radius = 0.05
//!
//! [[obstacle]]
//! shape = "box"
//! center = [0.6, 0.1]
//! half_extents = [0.05, 0.2]
//! angle = 0.3          # radians, optional
//! ```
//!
//! or from the command line, `ball:x,y,r` and `box:x,y,hx,hy[,angle]`
//! ([`Obstacle::parse`]).

use std::path::Path;

use crate::error::{IoError, ObstacleError, ParameterError};

/// The shape of an obstacle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub enum Shape {
    /// A disc of the given radius (m).
    Ball {
        /// Radius (m).
        radius: f64,
    },
    /// A rectangle with the given half widths along its own x and y (m).
    Box {
        /// Half extents (m).
        half_extents: [f64; 2],
    },
}

/// One static obstacle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct Obstacle {
    /// Its shape.
    pub shape: Shape,
    /// Its centre in the arm's plane frame (m).
    pub center: [f64; 2],
    /// Its rotation in the plane (rad).
    pub angle: f64,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    obstacle: Vec<Entry>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    shape: String,
    center: [f64; 2],
    radius: Option<f64>,
    half_extents: Option<[f64; 2]>,
    #[serde(default)]
    angle: f64,
}

impl Obstacle {
    /// A ball of radius `radius` at `center`.
    pub fn ball(center: [f64; 2], radius: f64) -> Self {
        Self {
            shape: Shape::Ball { radius },
            center,
            angle: 0.0,
        }
    }

    /// A box of half extents `half_extents` at `center`, rotated by `angle`.
    pub fn cuboid(center: [f64; 2], half_extents: [f64; 2], angle: f64) -> Self {
        Self {
            shape: Shape::Box { half_extents },
            center,
            angle,
        }
    }

    /// Checks that every number is finite and every size positive.
    pub fn validate(&self) -> Result<(), ParameterError> {
        if !self.center.iter().chain([&self.angle]).all(|v| v.is_finite()) {
            return Err(ParameterError::new(
                "obstacle",
                format!("{:?} angle {}", self.center, self.angle),
                "centre and angle must be finite numbers",
            ));
        }
        match self.shape {
            Shape::Ball { radius } => crate::error::positive("radius", radius),
            Shape::Box { half_extents } => {
                crate::error::positive("half_extents", half_extents[0])?;
                crate::error::positive("half_extents", half_extents[1])
            }
        }
    }

    /// Parses a command-line obstacle: `ball:x,y,r` or `box:x,y,hx,hy[,angle]`.
    pub fn parse(spec: &str) -> Result<Self, ObstacleError> {
        let bad = |why: &str| ObstacleError::Spec {
            spec: spec.to_string(),
            why: why.to_string(),
        };
        let (kind, rest) = spec.split_once(':').ok_or_else(|| bad("missing 'shape:'"))?;
        let numbers = rest
            .split(',')
            .map(|v| v.trim().parse::<f64>())
            .collect::<Result<Vec<f64>, _>>()
            .map_err(|_| bad("every value must be a number"))?;
        let o = match (kind.trim(), numbers.as_slice()) {
            ("ball", &[x, y, r]) => Obstacle::ball([x, y], r),
            ("box", &[x, y, hx, hy]) => Obstacle::cuboid([x, y], [hx, hy], 0.0),
            ("box", &[x, y, hx, hy, a]) => Obstacle::cuboid([x, y], [hx, hy], a),
            ("ball" | "box", _) => return Err(bad("wrong number of values")),
            _ => return Err(bad("the shape must be ball or box")),
        };
        o.validate()?;
        Ok(o)
    }

    /// Reads obstacles from TOML text (a list of `[[obstacle]]` tables).
    pub fn from_toml_str(text: &str) -> Result<Vec<Self>, ObstacleError> {
        let file: File = toml::from_str(text).map_err(|e| ObstacleError::Toml {
            message: e.to_string(),
            source: Some(Box::new(e)),
        })?;
        file.obstacle
            .into_iter()
            .enumerate()
            .map(|(i, e)| {
                let schema = |why: &str| ObstacleError::Toml {
                    message: format!("obstacle {}: {why}", i + 1),
                    source: None,
                };
                let o = match (e.shape.as_str(), e.radius, e.half_extents) {
                    ("ball", Some(r), None) => Obstacle::ball(e.center, r),
                    ("box", None, Some(h)) => Obstacle::cuboid(e.center, h, e.angle),
                    ("ball", _, _) => return Err(schema("a ball needs radius and no half_extents")),
                    ("box", _, _) => return Err(schema("a box needs half_extents and no radius")),
                    (other, _, _) => return Err(schema(&format!("unknown shape '{other}' (ball or box)"))),
                };
                o.validate()?;
                Ok(o)
            })
            .collect()
    }

    /// Reads obstacles from a TOML file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Vec<Self>, ObstacleError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|source| IoError::new("read obstacle file", path, source))?;
        Self::from_toml_str(&text)
    }
}
