//! Sharded studies: `--shard I/N` on reproduce, paper, ablate and sweep,
//! assembled by a final `--resume`, byte for byte an unsharded run; shards
//! running at once into one folder; bad shards and mismatched shards.

use std::path::Path;
use std::process::{Command, Stdio};

use crate::helpers::*;

/// Runs shards 1..=n of `run` into `out`, one after the other, then the
/// merge (`--resume`); asserts each succeeds.
fn sharded(out: &Path, n: usize, run: &dyn Fn(&Path, &[&str]) -> std::process::Output) {
    for i in 1..=n {
        let shard = format!("{i}/{n}");
        let o = run(out, &["--shard", &shard]);
        let (stdout, err) = text(&o);
        assert!(o.status.success(), "shard {shard}: {err}");
        assert!(stdout.contains(&format!("shard {shard}: ")), "{stdout}");
    }
    assert!(
        !out.join("REPORT.md").exists() && !out.join("ablation/ABLATION.md").exists(),
        "shards write no report"
    );
    let o = run(out, &["--resume"]);
    assert!(o.status.success(), "merge: {:?}", text(&o));
}

#[test]
fn any_sharding_of_a_study_gives_the_unsharded_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    assert!(small_study(&whole, &[]).status.success());
    // 2 presets x 2 arms x 2 targets x 3 sessions.
    assert_eq!(session_files(&whole), 24);
    for n in [1, 2, 3, 7] {
        let parts = dir.path().join(format!("parts{n}"));
        // Each shard stores its share and nothing else.
        let o = small_study(&parts, &["--shard", &format!("1/{n}")]);
        assert!(o.status.success(), "{:?}", text(&o));
        assert_eq!(session_files(&parts), 4 * 6_usize.div_ceil(n), "shard 1 of {n}");
        sharded(&parts, n, &|out, extra| small_study(out, extra));
        same_tree(&whole, &parts);
    }
}

#[test]
fn a_sharded_paper_with_its_seeds_ablation_and_sweep_gives_the_unsharded_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, parts) = (dir.path().join("whole"), dir.path().join("parts"));
    let run = |out: &Path, extra: &[&str]| small_paper(out, &[&["--seeds", "1,2"], extra].concat());
    assert!(run(&whole, &[]).status.success());
    let o = run(&parts, &["--shard", "2/3"]);
    let (stdout, err) = text(&o);
    assert!(o.status.success(), "{err}");
    // 2 seeds x 2 presets x 3 arms x 2 sessions (a seed's 12 sessions are
    // its pieces 0 to 11, shard 2 of 3 owns 1, 4, 7 and 10), 128 variants,
    // 12 sweep arms.
    assert!(
        stdout.contains("8 of 24 sessions")
            && stdout.contains("43 of 128 ablation variants")
            && stdout.contains("4 of 12 sweep arms"),
        "{stdout}"
    );
    sharded(&parts, 3, &run);
    same_tree(&whole, &parts);
}

/// A small ablation into `out` (1 target, 1 session, 5 updates).
fn small_ablation(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "ablate",
        "--targets",
        "1",
        "--sessions",
        "1",
        "--updates",
        "5",
        "-q",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    pdff(&args)
}

/// A small sweep into `out` (4 ratios, 2 targets, 1 session, 10 updates).
fn small_sweep(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "sweep",
        "--steps",
        "4",
        "--targets",
        "2",
        "--sessions",
        "1",
        "--updates",
        "10",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    pdff(&args)
}

#[test]
fn sharded_ablations_sweeps_and_maps_give_the_unsharded_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (ablate, sweep, map) = (small_ablation, small_sweep, crate::robustness::small_map);
    for (name, run) in [
        ("ablate", &ablate as &dyn Fn(&Path, &[&str]) -> _),
        ("sweep", &sweep),
        ("map", &map),
    ] {
        let (whole, parts) = (dir.path().join(format!("{name}_whole")), dir.path().join(name));
        assert!(run(&whole, &[]).status.success(), "{name}");
        sharded(&parts, 3, run);
        same_tree(&whole, &parts);
    }
    let o = ablate(&dir.path().join("one"), &["--shard", "3/5"]);
    assert!(
        text(&o).0.contains("shard 3/5: 26 of 128 ablation variants"),
        "{:?}",
        text(&o)
    );
    assert_eq!(
        std::fs::read_dir(dir.path().join("one/ablation/variants"))
            .unwrap()
            .count(),
        26
    );
}

#[test]
fn two_shards_running_at_once_into_one_folder_give_the_unsharded_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    // 3 arms x 20 targets x 2 sessions of 30 updates, both presets: long
    // enough for the two processes to overlap.
    let args = |out: &Path| -> Vec<String> {
        [
            "reproduce",
            "--sessions",
            "2",
            "--updates",
            "30",
            "--threads",
            "1",
            "--no-timings",
            "-q",
            "--out",
            out.to_str().unwrap(),
        ]
        .map(String::from)
        .to_vec()
    };
    let o = pdff(&args(&whole).iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{:?}", text(&o));
    for attempt in 0..3 {
        let parts = dir.path().join(format!("parts{attempt}"));
        let children: Vec<_> = ["1/2", "2/2"]
            .iter()
            .map(|shard| {
                Command::new(env!("CARGO_BIN_EXE_pdff"))
                    .args(args(&parts))
                    .args(["--shard", shard])
                    .current_dir(crate::common::root())
                    .stdout(Stdio::piped())
                    .stderr(Stdio::piped())
                    .spawn()
                    .expect("the binary runs")
            })
            .collect();
        for child in children {
            let o = child.wait_with_output().unwrap();
            assert!(o.status.success(), "{:?}", text(&o));
        }
        assert_eq!(session_files(&parts), 240, "every session stored once");
        let mut merge = args(&parts);
        merge.push("--resume".into());
        let o = pdff(&merge.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(o.status.success(), "{:?}", text(&o));
        assert!(
            text(&o).0.contains("240 of 240 sessions were read"),
            "{:?}",
            text(&o)
        );
        same_tree(&whole, &parts);
    }
}

#[test]
fn a_bad_shard_is_a_usage_error_showing_the_form() {
    for command in ["reproduce", "paper", "ablate", "sweep"] {
        for bad in ["0/3", "4/3", "1/0", "0/0", "two/3", "3", "1/2/3", ""] {
            fails_with(
                &pdff(&[command, "--shard", bad, "--out", "/nonexistent/never"]),
                2,
                &["--shard", "expected I/N with 1 <= I <= N", "e.g. 2/8"],
            );
        }
    }
}

#[test]
fn a_shard_of_another_study_is_refused_and_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("parts");
    assert!(small_study(&out, &["--shard", "1/2"]).status.success());
    let before = tree(&out);
    fails_with(
        &small_study(&out, &["--shard", "2/2", "--seed", "7"]),
        1,
        &[
            "shard 2/2",
            "holds another study",
            "seed: 7 here, 1 in the folder",
            "same command",
            "nothing in the folder was changed",
        ],
    );
    assert!(tree(&out) == before, "the folder is intact");
    // The right shard still completes the study.
    sharded(&out, 2, &|o, extra| small_study(o, extra));
    let whole = dir.path().join("whole");
    assert!(small_study(&whole, &[]).status.success());
    same_tree(&whole, &out);
    // --rerun belongs to the merge.
    fails_with(
        &small_study(&out, &["--shard", "1/2", "--rerun", "spawn"]),
        2,
        &["--rerun", "final run (--resume), not to a shard"],
    );
}

#[test]
fn a_shard_of_another_ablation_or_sweep_is_refused_and_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for (name, run) in [
        ("ablation", &small_ablation as &dyn Fn(&Path, &[&str]) -> _),
        ("sweep", &small_sweep),
    ] {
        let out = dir.path().join(name);
        assert!(run(&out, &["--shard", "1/2"]).status.success(), "{name}");
        assert!(
            out.join(name).join("study.json").exists(),
            "{name}: the first shard records it"
        );
        let before = tree(&out);
        fails_with(
            &run(&out, &["--shard", "2/2", "--seed", "7"]),
            1,
            &[
                "shard 2/2",
                "holds another study",
                "seed: 7 here, 1 in the folder",
            ],
        );
        assert!(tree(&out) == before, "{name}: the folder is intact");
        // Merging with other settings is refused too, unless forced.
        fails_with(
            &run(&out, &["--resume", "--seed", "7"]),
            2,
            &["another configuration", "--force"],
        );
        assert!(tree(&out) == before, "{name}: the folder is intact");
        let o = run(&out, &["--resume", "--seed", "7", "--force"]);
        assert!(o.status.success(), "{name}: {:?}", text(&o));
    }
}

#[test]
fn an_ablation_sweep_or_map_of_another_configuration_is_refused_and_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for (name, run) in [
        ("ablation", &small_ablation as &dyn Fn(&Path, &[&str]) -> _),
        ("sweep", &small_sweep),
        ("map", &crate::robustness::small_map),
    ] {
        let out = dir.path().join(name);
        assert!(run(&out, &[]).status.success(), "{name}");
        let before = tree(&out);
        for extra in [&["--seed", "7"][..], &["--seed", "7", "--resume"]] {
            fails_with(&run(&out, extra), 2, &["another configuration", "--force"]);
            assert!(tree(&out) == before, "{name} {extra:?}: the folder is intact");
        }
        let o = run(&out, &["--seed", "7", "--force"]);
        assert!(o.status.success(), "{name}: {:?}", text(&o));
        assert!(tree(&out) != before, "{name}: forced, it is the new study");
    }
    // A run that fails on its own options leaves the folder as it was.
    let out = dir.path().join("sweep");
    let before = tree(&out);
    fails_with(
        &small_sweep(&out, &["--seed", "7", "--force", "--to", "1e300"]),
        2,
        &["ratio", "closer to 1"],
    );
    assert!(tree(&out) == before, "a failing sweep wrote nothing");
}
