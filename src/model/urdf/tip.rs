//! Phase 5, the tip: a link of the end group, or the far end of the last
//! link's geometry.

use std::collections::{HashMap, HashSet};

use nalgebra::{Isometry3, Vector3};
use urdf_rs::{Geometry, JointType};

use crate::error::MorphologyError;
use crate::model::meshes::{Found, MeshFinder, mesh_vertices};
use crate::model::morphology::LENGTH_EPS;
use crate::model::selection::{Note, Selection, capped_list};
use crate::model::urdf::common::{Problems, check_lock, is_movable, isometry, lock_angle, positive_size};
use crate::model::urdf::frames::Frames;
use crate::model::urdf::select::Chain;
use crate::model::urdf::structure::Tree;
use crate::model::urdf_xml::Prepared;

/// The tip: a link, and the point in the root frame.
pub(super) struct Tip<'a> {
    pub(super) link: &'a str,
    pub(super) point: Vector3<f64>,
    /// The links from the last joint's child to the tip link.
    pub(super) path: Vec<&'a str>,
}

/// The largest of `p · d` over the points `p` of a primitive shape centred
/// at its origin (`d` a unit vector of the shape's frame), and the shape's name.
fn support(
    g: &Geometry,
    d: &Vector3<f64>,
    link: &str,
    element: &str,
) -> Result<Option<(f64, &'static str)>, MorphologyError> {
    let size = |v: f64| positive_size(v, link, element);
    Ok(Some(match g {
        Geometry::Box { size: s } => {
            let [x, y, z] = s.0;
            (
                (size(x)? * d.x.abs() + size(y)? * d.y.abs() + size(z)? * d.z.abs()) / 2.0,
                "box",
            )
        }
        Geometry::Cylinder { radius, length } => {
            let (r, h) = (size(*radius)?, size(*length)? / 2.0);
            (h * d.z.abs() + r * (1.0 - d.z * d.z).max(0.0).sqrt(), "cylinder")
        }
        Geometry::Capsule { radius, length } => {
            (size(*length)? / 2.0 * d.z.abs() + size(*radius)?, "capsule")
        }
        Geometry::Sphere { radius } => (size(*radius)?, "sphere"),
        Geometry::Mesh { .. } => return Ok(None),
    }))
}

/// The far end of `link`'s first collision (else visual) primitive along
/// the link in the plane, from the joint at `joint` (root frame); with no
/// primitive, of its first collision (else visual) mesh that can be read.
/// `Err` also for a link whose only geometry is meshes none of which can be
/// read.
fn geometry_tip(
    link: &urdf_rs::Link,
    frame: &Isometry3<f64>,
    joint: &Vector3<f64>,
    normal: &Vector3<f64>,
    scale: f64,
    meshes: &MeshFinder,
) -> Result<Option<(Vector3<f64>, Note)>, MorphologyError> {
    let shapes: Vec<(&'static str, &urdf_rs::Pose, &Geometry)> = link
        .collision
        .iter()
        .map(|c| ("collision", &c.origin, &c.geometry))
        .chain(link.visual.iter().map(|v| ("visual", &v.origin, &v.geometry)))
        .collect();
    let in_plane = |d: Vector3<f64>| d - normal * d.dot(normal);
    let note = |element, shape| Note::TipFromGeometry {
        link: link.name.clone(),
        element,
        shape,
    };
    for &(element, origin, geometry) in &shapes {
        if matches!(geometry, Geometry::Mesh { .. }) {
            continue;
        }
        let pose = frame * isometry(origin, || format!("link '{}' <{element}>", link.name))?;
        let centre = pose.translation.vector;
        let along = in_plane(centre - joint);
        if along.norm() <= LENGTH_EPS * scale {
            continue;
        }
        let d = along.normalize();
        let Some((reach, shape)) = support(geometry, &(pose.rotation.inverse() * d), &link.name, element)?
        else {
            continue;
        };
        let far = (centre - joint).dot(&d) + reach;
        let point = joint + d * far + normal * (centre - joint).dot(normal);
        return Ok(Some((point, note(element, shape))));
    }
    // Meshes: the direction from the joint to the vertices' centroid, and
    // the farthest vertex along it.
    let mut unusable: Option<(String, String)> = None;
    for &(element, origin, geometry) in &shapes {
        let Geometry::Mesh { filename, scale: s } = geometry else {
            continue;
        };
        let s = s.as_ref().map_or([1.0; 3], |s| s.0);
        let why = match meshes.find(filename) {
            Found::File { path, .. } => match mesh_vertices(&path, meshes.max_bytes) {
                Some(vertices) if s.iter().all(|v| v.is_finite()) => {
                    let pose = frame * isometry(origin, || format!("link '{}' <{element}>", link.name))?;
                    let points: Vec<Vector3<f64>> = vertices
                        .iter()
                        .map(|v| pose * nalgebra::Point3::new(v[0] * s[0], v[1] * s[1], v[2] * s[2]))
                        .map(|p| p.coords)
                        .collect();
                    let centroid = points.iter().sum::<Vector3<f64>>() / points.len() as f64;
                    let along = in_plane(centroid - joint);
                    if along.norm() <= LENGTH_EPS * scale {
                        format!("its vertices centre on the joint ({})", path.display())
                    } else {
                        let d = along.normalize();
                        let far = points
                            .iter()
                            .map(|p| (p - joint).dot(&d))
                            .fold(f64::MIN, f64::max);
                        let point = joint + d * far + normal * (centroid - joint).dot(normal);
                        return Ok(Some((point, note(element, "mesh"))));
                    }
                }
                Some(_) => "its scale is not finite".to_string(),
                None => format!(
                    "{} could not be read as a mesh (STL, OBJ or COLLADA)",
                    path.display()
                ),
            },
            Found::TooLarge { path, bytes } => format!(
                "{} is {bytes} bytes, more than the {} bytes meshes may have (`max_mesh_bytes`)",
                path.display(),
                meshes.max_bytes
            ),
            Found::Missing(why) => why,
        };
        unusable.get_or_insert((filename.clone(), why));
    }
    match unusable {
        Some((mesh, why)) => Err(MorphologyError::MeshTipUnavailable {
            link: link.name.clone(),
            mesh,
            why,
        }),
        None => Ok(None),
    }
}

/// Phase 5: the tip (see [`Loader`](crate::model::Loader)).
#[allow(clippy::too_many_arguments)]
pub(super) fn find_tip<'a>(
    tree: &Tree<'a>,
    frames: &Frames<'a>,
    chain: &Chain<'a>,
    driven: &HashSet<&str>,
    selection: &Selection,
    prepared: &Prepared,
    normal: &Vector3<f64>,
    meshes: &MeshFinder,
    notes: &mut Vec<Note>,
    problems: &mut Problems,
) -> Option<Tip<'a>> {
    let last = *chain.links.last().expect("a path");
    let joint = frames.joint[chain.driven.last().expect("a joint").name.as_str()]
        .translation
        .vector;
    // The end group: what hangs on the last link through fixed and locked joints.
    let mut group: Vec<&str> = Vec::new();
    let mut leaves: Vec<&str> = Vec::new();
    let mut stack = vec![last];
    while let Some(link) = stack.pop() {
        let mut has_child = false;
        for j in tree.kids(link).iter().rev() {
            let through = matches!(j.joint_type, JointType::Fixed)
                || (is_movable(&j.joint_type) && !driven.contains(j.name.as_str()));
            if through {
                has_child = true;
                if is_movable(&j.joint_type) {
                    let angle = lock_angle(selection, &j.name);
                    if let Err(e) = check_lock(j, angle, prepared)
                        && !selection.locks.iter().any(|(n, _)| *n == j.name)
                    {
                        problems.push(e);
                    }
                }
                stack.push(j.child.link.as_str());
            }
        }
        if link != last {
            group.push(link);
            if !has_child {
                leaves.push(link);
            }
        }
    }
    let path_to = |tip: &'a str| {
        let mut path = vec![tip];
        let mut cursor = tip;
        while cursor != last {
            cursor = tree.parent[cursor].parent.link.as_str();
            path.push(cursor);
        }
        path.reverse();
        path
    };
    let origin_of = |l: &str| frames.of[l].translation.vector;
    let scale = chain
        .links
        .iter()
        .chain(&group)
        .map(|l| origin_of(l).norm())
        .fold(1.0, f64::max);
    let from_geometry = |notes: &mut Vec<Note>| -> Result<Option<Vector3<f64>>, MorphologyError> {
        let Some(link) = tree.links.get(last).copied().flatten() else {
            return Ok(None);
        };
        let found = geometry_tip(link, &frames.of[last], &joint, normal, scale, meshes)?;
        Ok(found.map(|(point, note)| {
            notes.push(note);
            point
        }))
    };
    let at_last = |point| Tip {
        link: last,
        point,
        path: vec![last],
    };
    if let Some(asked) = &selection.tip {
        let asked = asked.as_str();
        if asked == last {
            return match from_geometry(notes) {
                Ok(Some(point)) => Some(at_last(point)),
                Ok(None) => {
                    problems.push(MorphologyError::MissingTip { link: last.into() });
                    None
                }
                Err(e) => {
                    problems.push(e);
                    None
                }
            };
        }
        return match group.iter().find(|l| **l == asked) {
            Some(&link) => Some(Tip {
                link,
                point: origin_of(link),
                path: path_to(link),
            }),
            None => {
                problems.push(MorphologyError::UnknownTip {
                    link: asked.into(),
                    candidates: std::iter::once(last)
                        .chain(group.iter().copied())
                        .map(String::from)
                        .collect(),
                });
                None
            }
        };
    }
    // Leaves in file order (the depth-first order of the document).
    let position: HashMap<&str, usize> = frames.order.iter().enumerate().map(|(i, l)| (*l, i)).collect();
    leaves.sort_by_key(|l| position[l]);
    let in_plane_from = |l: &str, p: Vector3<f64>| {
        let d = origin_of(l) - p;
        (d - normal * d.dot(normal)).norm()
    };
    if let Some((&first, rest)) = leaves.split_first()
        && rest
            .iter()
            .all(|l| in_plane_from(l, origin_of(first)) <= LENGTH_EPS * scale)
    {
        // A marker on the last joint marks nothing (some exporters put the
        // tool frame there and the hand in the mesh): the geometry, if any.
        if in_plane_from(first, joint) <= LENGTH_EPS * scale {
            let mut geometry_notes = Vec::new();
            if let Ok(Some(point)) = from_geometry(&mut geometry_notes) {
                notes.push(Note::TipMarkerAtJoint {
                    marker: first.into(),
                    joint: chain.driven.last().expect("a joint").name.clone(),
                });
                notes.extend(geometry_notes);
                return Some(at_last(point));
            }
        }
        if !rest.is_empty() {
            notes.push(Note::CoincidentTips {
                tip: first.into(),
                others: capped_list(rest.iter().copied(), "'"),
            });
        }
        return Some(Tip {
            link: first,
            point: origin_of(first),
            path: path_to(first),
        });
    }
    match from_geometry(notes) {
        Ok(Some(point)) => return Some(at_last(point)),
        Ok(None) if leaves.is_empty() => problems.push(MorphologyError::MissingTip { link: last.into() }),
        Err(e) if leaves.is_empty() => problems.push(e),
        _ => problems.push(MorphologyError::AmbiguousTip {
            link: last.into(),
            candidates: leaves.iter().map(|l| l.to_string()).collect(),
        }),
    }
    None
}
