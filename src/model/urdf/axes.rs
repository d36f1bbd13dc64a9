//! Phase 4, the axes: the arm's axes parallel to one normal.

use std::collections::HashSet;

use nalgebra::Vector3;

use crate::error::MorphologyError;
use crate::model::morphology::PARALLEL_EPS;
use crate::model::selection::capped_list;
use crate::model::urdf::common::{Problems, unit_axis};
use crate::model::urdf::frames::Frames;
use crate::model::urdf::select::Chain;

/// Phase 4: every axis of the arm parallel to the first one. Returns the
/// plane normal (the first joint's axis in the root frame) and each joint's
/// sign. `others` are the other revolute joints near the chain, to suggest a
/// planar sub-chain when the axes are not parallel.
pub(super) fn axes(
    chain: &Chain<'_>,
    frames: &Frames<'_>,
    others: &[&urdf_rs::Joint],
    problems: &mut Problems,
) -> (Vector3<f64>, Vec<f64>) {
    let world_axis = |j: &urdf_rs::Joint| unit_axis(j).map(|a| frames.joint[j.name.as_str()].rotation * a);
    let mut axes = Vec::with_capacity(chain.driven.len());
    for j in &chain.driven {
        match world_axis(j) {
            Some(a) => axes.push(a),
            None => {
                problems.push(MorphologyError::InvalidAxis {
                    joint: j.name.clone(),
                    axis: j.axis.xyz.0,
                });
                axes.push(Vector3::z());
            }
        }
    }
    let normal = axes[0];
    let mut signs = Vec::with_capacity(axes.len());
    let r = |v: &Vector3<f64>| [v.x, v.y, v.z].map(|c| (c * 1e9).round() / 1e9 + 0.0);
    let mut skew = false;
    for (j, a) in chain.driven.iter().zip(&axes) {
        if a.cross(&normal).norm() > PARALLEL_EPS {
            skew = true;
            problems.push(MorphologyError::NonParallelAxes {
                joint: j.name.clone(),
                axis: r(a),
                first: chain.driven[0].name.clone(),
                first_axis: r(&normal),
            });
        }
        signs.push(if a.dot(&normal) < 0.0 { -1.0 } else { 1.0 });
    }
    if skew {
        // The largest group of parallel axes among the revolute joints.
        let candidates: Vec<(&urdf_rs::Joint, Vector3<f64>)> = others
            .iter()
            .filter_map(|j| world_axis(j).map(|a| (*j, a)))
            .collect();
        let mut groups: Vec<Vec<&str>> = Vec::new();
        let mut grouped: HashSet<&str> = HashSet::new();
        for (j, a) in &candidates {
            if grouped.contains(j.name.as_str()) {
                continue;
            }
            let group: Vec<&str> = candidates
                .iter()
                .filter(|(_, b)| b.cross(a).norm() <= PARALLEL_EPS)
                .map(|(k, _)| k.name.as_str())
                .collect();
            grouped.extend(group.iter().copied());
            if group.len() >= 2 {
                groups.push(group);
            }
        }
        if !groups.is_empty() {
            let listed: Vec<String> = groups
                .iter()
                .map(|g| capped_list(g.iter().copied(), ""))
                .collect();
            problems.hint = format!(
                "\n  an arm needs parallel axes: carve a planar sub-chain out of it with `joints` (Selection::joints); joints with parallel axes here: {}",
                listed.join("; ")
            );
        }
    }
    (normal, signs)
}
