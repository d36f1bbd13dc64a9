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

/// pdff in an empty folder (where `cargo install` users run it): the
/// paper's arms are built into the binary, so the main jobs need no file.
#[test]
fn an_installed_pdff_runs_the_paper_arms_in_an_empty_folder() {
    let dir = tempfile::tempdir().unwrap();
    let run = |args: &[&str]| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_pdff"))
            .args(args)
            .current_dir(dir.path())
            .output()
            .expect("the binary runs");
        let (out, err) = text(&o);
        assert!(o.status.success(), "{args:?}: {out}\n{err}");
        out
    };
    assert!(run(&["learn", "--target", "0,0.85", "--quiet"]).contains("reach error"));
    const STUDY: [&str; 8] = [
        "reproduce",
        "--targets",
        "2",
        "--sessions",
        "1",
        "--updates",
        "10",
        "-q",
    ];
    let built_in = [&STUDY[..], &["--no-timings", "--out", "built_in"]].concat();
    let out = run(&built_in);
    for arm in ["human", "equidistant", "inverted_human"] {
        assert!(out.contains(arm), "{arm}: {out}");
        assert!(
            dir.path()
                .join(format!("built_in/paper/curves_{arm}.csv"))
                .exists()
        );
    }
    // The built-in arms are the files of urdf/: the same study, bit for bit.
    let from_files = dir.path().join("from_files");
    let paths = [
        "urdf/human.urdf",
        "urdf/equidistant.urdf",
        "urdf/inverted_human.urdf",
    ];
    let with_files = [
        &STUDY[..],
        &["--no-timings", "--out", from_files.to_str().unwrap(), "--urdf"],
        &paths,
    ]
    .concat();
    let o = pdff(&with_files);
    assert!(o.status.success(), "{:?}", text(&o));
    same_tree(&dir.path().join("built_in"), &from_files);
    // `pdff urdf --paper` writes the built-in file, byte for byte urdf/'s.
    for (arm, path) in ["human", "equidistant", "inverted_human"].iter().zip(paths) {
        run(&["urdf", "--paper", arm, "--out", "out.urdf"]);
        assert_eq!(
            std::fs::read(dir.path().join("out.urdf")).unwrap(),
            std::fs::read(crate::common::root().join(path)).unwrap(),
            "{arm}"
        );
    }
}
