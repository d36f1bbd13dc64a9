//! What a crates.io user gets: `rust-version` says the oldest Rust that
//! builds pdff with its default features (the highest any of its default
//! dependencies declares), and `cargo package` ships the source, the guide,
//! the URDF arms, the reference data and the licenses, and nothing of the
//! CI, the fuzzer, results or unused screenshots.

use std::process::Command;

use crate::common::root;

fn cargo(args: &[&str]) -> String {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let o = Command::new(cargo)
        .args(args)
        .current_dir(root())
        .output()
        .expect("cargo runs");
    assert!(
        o.status.success(),
        "cargo {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// `1.95` as `(1, 95)`.
fn version(v: &str) -> (u64, u64) {
    let mut parts = v.split('.').map(|p| p.parse::<u64>().unwrap_or(0));
    (parts.next().unwrap_or(0), parts.next().unwrap_or(0))
}

#[test]
fn rust_version_is_the_highest_a_default_dependency_declares() {
    let rustc = Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .arg("-vV")
        .output()
        .expect("rustc runs");
    let host = String::from_utf8_lossy(&rustc.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: ").map(str::to_string))
        .expect("rustc names its host");
    let json = cargo(&["metadata", "--format-version", "1", "--filter-platform", &host]);
    let m: serde_json::Value = serde_json::from_str(&json).unwrap();
    let packages = m["packages"].as_array().unwrap();
    let package = |id: &str| packages.iter().find(|p| p["id"] == id).unwrap();
    let nodes = m["resolve"]["nodes"].as_array().unwrap();
    let root_id = packages.iter().find(|p| p["name"] == "pdff").unwrap()["id"]
        .as_str()
        .unwrap()
        .to_string();
    // Every package a default build of pdff compiles: normal and build
    // dependencies, transitively (the resolve has the default features).
    let mut seen = std::collections::BTreeSet::new();
    let mut stack = vec![root_id.clone()];
    while let Some(id) = stack.pop() {
        if !seen.insert(id.clone()) {
            continue;
        }
        let node = nodes.iter().find(|n| n["id"] == id.as_str()).unwrap();
        for dep in node["deps"].as_array().unwrap() {
            let kinds = dep["dep_kinds"].as_array().unwrap();
            if kinds.iter().any(|k| k["kind"].is_null() || k["kind"] == "build") {
                stack.push(dep["pkg"].as_str().unwrap().to_string());
            }
        }
    }
    assert!(
        seen.len() > 100,
        "the default build has rerun's tree: {}",
        seen.len()
    );
    let highest = seen
        .iter()
        .filter(|id| **id != root_id)
        .filter_map(|id| {
            let p = package(id);
            p["rust_version"]
                .as_str()
                .map(|v| (version(v), p["name"].to_string()))
        })
        .max()
        .unwrap();
    let ours = package(&root_id)["rust_version"].as_str().unwrap();
    assert_eq!(
        version(ours),
        highest.0,
        "Cargo.toml says rust-version {ours}; {} declares {:?}",
        highest.1,
        highest.0
    );
}

#[test]
fn the_package_ships_the_source_the_guide_the_arms_and_the_licenses_only() {
    let list = cargo(&["package", "--list", "--allow-dirty"]);
    let files: Vec<&str> = list.lines().collect();
    for needed in [
        "Cargo.toml",
        "build.rs",
        "README.md",
        "CHANGELOG.md",
        "CITATION.cff",
        "LICENSE-MIT",
        "LICENSE-APACHE",
        "src/lib.rs",
        "src/bin/pdff/main.rs",
        "src/guide/mod.rs",
        "src/guide/tutorial.md",
        "src/guide/cli.out/.keep",
        "urdf/human.urdf",
        "urdf/equidistant.urdf",
        "urdf/inverted_human.urdf",
        "urdf/robots/ur_like.urdf",
        "reference/authors-code-octave/human.mean",
        "examples/human_urdf.rs",
        "docs/rerun_session.png",
        "docs/rerun_ur_like_upright.png",
        "docs/python_tour_relative.png",
        "docs/map.png",
    ] {
        assert!(files.contains(&needed), "{needed} is not packaged: {files:?}");
    }
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    // The paper is cited, with BibTeX, and CITATION.cff points at it.
    let citation = std::fs::read_to_string(root().join("CITATION.cff")).unwrap();
    for cited in [
        "Freek Stulp and Pierre-Yves Oudeyer",
        "arXiv:1712.05249",
        "hal-01664171",
        "@article{",
    ] {
        assert!(
            readme.contains(cited),
            "the README does not cite the paper: {cited}"
        );
    }
    for field in [
        "cff-version: 1.2.0",
        "preferred-citation:",
        "Developmental Science",
        "hal-01664171",
    ] {
        assert!(citation.contains(field), "CITATION.cff lacks {field}");
    }
    for f in &files {
        assert!(
            !(f.starts_with("fuzz/")
                || f.starts_with(".ci/")
                || f.starts_with("benches/")
                || f.starts_with("results/")
                || f.starts_with("runs/")
                || f.starts_with("target/")
                || f.ends_with(".rrd")),
            "{f} is packaged"
        );
        if f.starts_with("docs/") {
            assert!(
                readme.contains(f),
                "{f} is packaged but the README does not show it"
            );
        }
    }
}
