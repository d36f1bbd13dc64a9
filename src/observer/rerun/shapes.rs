//! The URDF shapes of the arm's links and base, and the obstacles, logged
//! once (static); [`shape_notes`]: what cannot be drawn.

use rerun::{Color, Transform3D, components::FillMode};

use crate::model::{LinkShape, Morphology, ShapeGeometry};
use crate::observer::rerun::session::{RerunObserver, colour};
use crate::output::palette::{NEUTRAL, Rgb};

/// What cannot be drawn of a morphology's shapes, one line per shape
/// (meshes whose file was not found or not read, or of a kind rerun cannot
/// read); the loader's notes say why a file was not found.
pub fn shape_notes(morphology: &Morphology) -> Vec<String> {
    let mut notes = Vec::new();
    let all = morphology
        .base_shapes
        .iter()
        .chain(morphology.links.iter().flat_map(|l| &l.shapes));
    for shape in all {
        if let ShapeGeometry::Mesh { filename, file, .. } = &shape.geometry {
            let why = match file {
                None => Some("its file was not found or is too large (see the loader's notes)".to_string()),
                Some(path) => mesh_media_type(path)
                    .is_none()
                    .then(|| "rerun shows .stl, .obj, .glb and .gltf meshes only".to_string()),
            };
            if let Some(why) = why {
                notes.push(format!(
                    "link '{}': mesh '{filename}' is not drawn: {why}",
                    shape.urdf_link
                ));
            }
        }
    }
    notes
}

fn mesh_media_type(path: &std::path::Path) -> Option<&'static str> {
    let ext = path.extension()?.to_str()?.to_ascii_lowercase();
    match ext.as_str() {
        "stl" => Some("model/stl"),
        "obj" => Some("model/obj"),
        "glb" => Some("model/gltf-binary"),
        "gltf" => Some("model/gltf+json"),
        _ => None,
    }
}

impl RerunObserver<'_> {
    /// A URDF shape, static, at its pose in its link's frame; in the
    /// URDF's material colour, or `fallback` (translucent) without one.
    pub(super) fn log_shape(&self, path: &str, shape: &LinkShape, fallback: Rgb) {
        let c = match shape.rgba {
            Some([r, g, b, a]) => Color::from_unmultiplied_rgba(
                (r.clamp(0.0, 1.0) * 255.0) as u8,
                (g.clamp(0.0, 1.0) * 255.0) as u8,
                (b.clamp(0.0, 1.0) * 255.0) as u8,
                (a.clamp(0.0, 1.0) * 255.0) as u8,
            ),
            None => colour(fallback, 150),
        };
        let [x, y, z] = shape.position.map(|v| v as f32);
        let [qx, qy, qz, qw] = shape.rotation.map(|v| v as f32);
        let mut pose =
            Transform3D::from_translation_rotation([x, y, z], rerun::Quaternion::from_xyzw([qx, qy, qz, qw]));
        match &shape.geometry {
            ShapeGeometry::Box { size } => {
                let half = size.map(|s| (s / 2.0) as f32);
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Boxes3D::from_half_sizes([half])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Cylinder { radius, length } => {
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Cylinders3D::from_lengths_and_radii([*length as f32], [*radius as f32])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Capsule { radius, length } => {
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Capsules3D::from_lengths_and_radii([*length as f32], [*radius as f32])
                        .with_translations([[0.0, 0.0, -(*length as f32) / 2.0]])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Sphere { radius } => {
                self.log_static(path, &pose);
                self.log_static(
                    path,
                    &rerun::Ellipsoids3D::from_radii([*radius as f32])
                        .with_colors([c])
                        .with_fill_mode(FillMode::Solid),
                );
            }
            ShapeGeometry::Mesh {
                file: Some(file),
                scale,
                ..
            } if mesh_media_type(file).is_some() => {
                let Ok(asset) = rerun::Asset3D::from_file_path(file) else {
                    return;
                };
                pose = pose.with_scale(scale.map(|s| s as f32));
                self.log_static(path, &pose);
                let asset = match shape.rgba {
                    Some(_) => asset.with_albedo_factor(c.0),
                    None => asset,
                };
                self.log_static(path, &asset);
            }
            // Not drawn; `shape_notes` says why.
            ShapeGeometry::Mesh { .. } => {}
        }
    }

    pub(super) fn log_obstacles(&self, obstacles: &[crate::sim::Obstacle]) {
        use crate::sim::Shape as ObstacleShape;
        for (k, o) in obstacles.iter().enumerate() {
            let path = format!("arm/obstacles/obstacle_{}", k + 1);
            let [x, y] = o.center.map(|v| v as f32);
            let pose = Transform3D::from_translation_rotation(
                [x, y, 0.0],
                rerun::RotationAxisAngle::new([0.0, 0.0, 1.0], rerun::Angle::from_radians(o.angle as f32)),
            );
            self.log_static(&path, &pose);
            let c = colour(NEUTRAL, 200);
            match o.shape {
                ObstacleShape::Ball { radius } => self.log_static(
                    &path,
                    &rerun::Ellipsoids3D::from_radii([radius as f32]).with_colors([c]),
                ),
                ObstacleShape::Box { half_extents } => self.log_static(
                    &path,
                    &rerun::Boxes3D::from_half_sizes([[
                        half_extents[0] as f32,
                        half_extents[1] as f32,
                        0.02,
                    ]])
                    .with_colors([c]),
                ),
            }
        }
    }
}
