//! The figures' unit tests: axes that stay finite, heat-map numbers
//! readable on their cells, tick labels without a negative zero.

use super::style::axis_top;
use super::*;
use crate::error::FigureError;

/// The fill of the text element whose content is `content`.
fn text_fill<'a>(svg: &'a str, content: &str) -> Option<&'a str> {
    let at = svg.find(&format!(">\n{content}\n</text>"))?;
    let open = svg[..at].rfind("<text")?;
    let fill = svg[open..at].find("fill=\"")? + open + 6;
    Some(&svg[fill..fill + 7])
}

/// Runs `draw` on a thread of its own, failing the test if it has not
/// returned within 20 s (plotters loops on an infinite axis).
fn within_20_s(draw: impl FnOnce() -> Result<String, FigureError> + Send + 'static) -> String {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(draw());
    });
    let svg = rx
        .recv_timeout(std::time::Duration::from_secs(20))
        .expect("the figure was drawn within 20 s");
    svg.expect("the figure was drawn")
}

#[test]
fn infinite_and_huge_values_leave_the_axes_finite() {
    for bad in [f64::INFINITY, f64::MAX, f64::NAN] {
        let svg = within_20_s(move || sensitivity_figure(&[("x".into(), vec![0.0, 0.5], vec![1.0, bad])]));
        assert!(svg.contains("cost decrease"));
        let family = vec![("".to_string(), 0.5, 0.2, 0.3), ("".to_string(), bad, 0.4, 0.5)];
        within_20_s(move || sweep_figure(&family, &[]));
    }
    within_20_s(|| sweep_figure(&[], &[]));
    assert_eq!(axis_top([1.0, 3.0, f64::INFINITY].into_iter(), 0.0, 1.5), 4.5);
    assert!(axis_top([f64::MAX].into_iter(), 0.0, 1.1).is_finite());
    assert_eq!(axis_top(std::iter::empty(), 1e-9, 1.1), 1e-9 * 1.1);
}

#[test]
fn heat_map_numbers_are_white_on_dark_cells_and_black_on_light_ones() {
    // Each column is scaled by its largest magnitude.
    let values = [vec![1.0, -1.0, 0.01], vec![0.5, -0.5, 2.0]];
    let svg = effects_figure("t", &["a", "b"], &["x", "y", "z"], &values).unwrap();
    assert_eq!(text_fill(&svg, "+1.000"), Some("#FFFFFF"), "darkest red");
    assert_eq!(text_fill(&svg, "-1.000"), Some("#FFFFFF"), "darkest blue");
    assert_eq!(text_fill(&svg, "+0.010"), Some("#000000"), "nearly white");
}

#[test]
fn the_sweep_figure_labels_zero_without_a_sign() {
    let point = |r: f64, index: f64| (String::new(), r, index, 0.5);
    let family = [point(0.5, 0.8), point(1.0, -0.3), point(2.0, 0.4)];
    let svg = sweep_figure(&family, &[("human".into(), 0.6, 0.0, 0.7)]).unwrap();
    assert!(svg.contains(">\n0.0\n</text>"), "a tick at 0");
    assert!(!svg.contains(">\n-0.0\n</text>"));
}
