//! `pdff sensitivity` and `pdff interactions`.

use crate::helpers::*;

#[test]
fn sensitivity_and_interactions_commands() {
    let dir = tempfile::tempdir().unwrap();
    let o = pdff(&["sensitivity", "--out", dir.path().to_str().unwrap()]);
    let (out, _) = text(&o);
    assert!(
        o.status.success() && out.contains("human") && out.contains("inverted_human"),
        "{out}"
    );
    let csv = std::fs::read_to_string(dir.path().join("sensitivity.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 18);
    let o = pdff(&[
        "interactions",
        "--draws",
        "20",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert!(
        o.status.success() && text(&o).0.contains("median"),
        "{:?}",
        text(&o)
    );
    fails_with(&pdff(&["interactions", "--draws", "0"]), 2, &["draws"]);
}
