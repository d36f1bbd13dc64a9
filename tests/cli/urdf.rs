//! `pdff urdf`: generated arms load and learn.

use crate::helpers::*;

#[test]
fn urdf_command_writes_loadable_arms_and_refuses_bad_lengths() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("four.urdf");
    let o = pdff(&[
        "urdf",
        "--name",
        "four",
        "--lengths",
        "0.4,0.3,0.2,0.1",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let o = pdff(&[
        "learn",
        "-q",
        "--urdf",
        path.to_str().unwrap(),
        "--target",
        "0.3,0.5",
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    fails_with(
        &pdff(&["urdf", "--name", "bad", "--lengths", "0.5,0,0.2"]),
        2,
        &["lengths = 0", "finite number > 0"],
    );
    fails_with(
        &pdff(&["urdf", "--name", "bad", "--lengths", "0.5,nan"]),
        2,
        &["finite"],
    );
}
