//! The layouts pdff's recordings open with: a session (the arm beside its
//! curves) and a study (per preset and arm, a tab of the study's curves and
//! a tab of the session shown).

use rerun::components::{Plane3D, Range1D};
use rerun::external::re_sdk_types::blueprint::archetypes as bp;
use rerun::external::re_sdk_types::blueprint::components as bpc;

use crate::observer::rerun::blueprint::{Layout, Part, View};
use crate::observer::rerun::session::{UPDATE_TIMELINE, colour, join};
use crate::output::palette::{DARK_BACKGROUND, NEUTRAL};

/// The vertical field of view of rerun's 3-D eye (degrees), used to place
/// the eye so that the reach disc fits the view.
pub const EYE_FOV_DEGREES: f64 = 50.0;

/// The margin around the reach disc in the arm view (10 % of the radius).
pub const VIEW_MARGIN: f64 = 0.1;

/// The arm's view: a 3-D view looking down the plane's normal (+z) at the
/// base, +y up (so the arm is drawn the right way up, counter-clockwise as
/// counter-clockwise), the eye fixed by the blueprint far enough to show the
/// disc of radius `radius` around the base with a margin: the camera never
/// moves by itself.
pub fn arm_view(name: &str, origin: &str, radius: f64) -> View {
    let half = radius * (1.0 + VIEW_MARGIN);
    let distance = half / (EYE_FOV_DEGREES.to_radians() / 2.0).tan();
    let grid = nice_spacing(radius / 5.0);
    View::spatial3d(name, origin)
        .with_property(
            "EyeControls3D",
            &bp::EyeControls3D::new()
                .with_kind(bpc::Eye3DKind::Orbital)
                .with_position([0.0, 0.0, distance as f32])
                .with_look_target([0.0, 0.0, 0.0])
                .with_eye_up([0.0, 1.0, 0.0]),
        )
        .with_property(
            "LineGrid3D",
            &bp::LineGrid3D::new()
                .with_visible(true)
                .with_plane(Plane3D::XY)
                .with_spacing(grid as f32)
                .with_color(colour(NEUTRAL, 40))
                .with_stroke_width(1.0),
        )
        .with_property(
            "Background",
            &bp::Background::new(bpc::BackgroundKind::SolidColor).with_color(colour(DARK_BACKGROUND, 255)),
        )
}

/// 1, 2 or 5 times a power of ten, the nearest at or below `x`.
fn nice_spacing(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 0.1;
    }
    let p = 10f64.powf(x.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|k| k * p)
        .find(|v| *v <= x)
        .unwrap_or(p)
}

/// Where a plot's legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Legend {
    /// No legend (the series' names show on hover).
    Hidden,
    /// In the top right corner (away from the early updates).
    TopRight,
    /// In the bottom right corner.
    BottomRight,
}

/// A plot of `contents`, its y axis fixed to `range` (or fitted to the data).
pub fn plot(name: &str, contents: Vec<String>, range: Option<[f64; 2]>, legend: Legend) -> View {
    let mut view = View::time_series(name, contents);
    if let Some(r) = range {
        view = view.with_property("ScalarAxis", &bp::ScalarAxis::new().with_range(Range1D::from(r)));
    }
    let corner = match legend {
        Legend::BottomRight => bpc::Corner2D::RightBottom,
        _ => bpc::Corner2D::RightTop,
    };
    view.with_property(
        "PlotLegend",
        &bp::PlotLegend::new()
            .with_corner(corner)
            .with_visible(legend != Legend::Hidden),
    )
}

/// The y range of relative-exploration plots: shares lie in [0, 1]; the
/// band above 1 holds the legend, which then hides no curve.
pub const SHARE_RANGE: [f64; 2] = [0.0, 1.55];

/// The part of one session logged under `prefix`: the arm (of reach
/// `radius`, target included) on the left, on the right a grid of four
/// plots: the relative exploration (legend top right, above the curves:
/// see [`SHARE_RANGE`]), `log₁₀ lambda_m` of
/// each joint, `Σ lambda` alone (its peak would flatten the others), and
/// `log₁₀` of the cost and its parts (the first update's reach cost is
/// hundreds of times the learned one).
pub fn session_part(title: &str, prefix: &str, radius: f64) -> Part {
    let e = |p: &str| join(prefix, p);
    let plots = vec![
        plot(
            "relative exploration λ_m / Σλ",
            vec![e("exploration/relative/**")],
            Some(SHARE_RANGE),
            Legend::TopRight,
        )
        .into(),
        plot(
            "exploration λ_m, log₁₀",
            vec![e("exploration/log10/**")],
            None,
            Legend::Hidden,
        )
        .into(),
        plot(
            "total exploration Σλ",
            vec![e("exploration/total")],
            None,
            Legend::Hidden,
        )
        .into(),
        plot(
            "cost of the mean, log₁₀",
            vec![e("cost/log10/**")],
            None,
            Legend::BottomRight,
        )
        .into(),
    ];
    Part::horizontal(
        title,
        vec![
            arm_view(&format!("{title}: the arm"), &e("arm"), radius).into(),
            Part::grid(&format!("{title}: curves"), plots),
        ],
        vec![0.5, 0.5],
    )
}

/// The layout of one session's recording under `prefix` (`""` for the
/// root), opening on the update timeline.
pub fn session_layout(title: &str, prefix: &str, radius: f64) -> Layout {
    Layout::new(
        Part::tabs("sessions", vec![session_part(title, prefix, radius)]),
        UPDATE_TIMELINE,
    )
}

/// What one study tab shows: the curves of `sessions` sessions logged under
/// `prefix` (see [`log_summary`](crate::observer::rerun::log_summary)) for
/// an arm with these joint names.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct StudyTab {
    /// The tab's title.
    pub title: String,
    /// Where the study's curves are.
    pub prefix: String,
    /// The arm's joint names (for the per-joint plots).
    pub joints: Vec<String>,
}

/// A study's part: the mean relative exploration and `Σ lambda` on the left;
/// on the right one plot per joint of the mean `lambda_m` between its first
/// and third quartiles.
pub fn study_part(tab: &StudyTab) -> Part {
    let e = |p: &str| join(&tab.prefix, p);
    let left = Part::vertical(
        &format!("{}: exploration", tab.title),
        vec![
            plot(
                "mean relative exploration λ_m / Σλ",
                vec![e("exploration/relative/**")],
                Some(SHARE_RANGE),
                Legend::TopRight,
            )
            .into(),
            plot(
                "total exploration Σλ (mean)",
                vec![e("exploration/total")],
                None,
                Legend::Hidden,
            )
            .into(),
        ],
        Vec::new(),
    );
    let joints: Vec<Part> = tab
        .joints
        .iter()
        .enumerate()
        .map(|(m, name)| {
            plot(
                &format!("λ of {name}: mean, quartiles"),
                vec![
                    e(&format!("exploration/lambda/joint_{}", m + 1)),
                    e(&format!("exploration/quartiles/joint_{}/**", m + 1)),
                ],
                None,
                Legend::Hidden,
            )
            .into()
        })
        .collect();
    Part::horizontal(
        &tab.title,
        vec![left, Part::grid(&format!("{}: λ per joint", tab.title), joints)],
        vec![0.5, 0.5],
    )
}

/// A study's layout: `parts` as tabs (study tabs from [`study_part`] and
/// session tabs from [`session_part`]), opening on the update timeline.
pub fn tabs_layout(parts: Vec<Part>) -> Layout {
    Layout::new(Part::tabs("study", parts), UPDATE_TIMELINE)
}
