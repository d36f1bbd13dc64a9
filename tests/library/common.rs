//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// The crate's root folder.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The text between `begin` and `end` in `text` (markers left out).
pub fn between<'a>(text: &'a str, begin: &str, end: &str) -> Option<&'a str> {
    let start = text.find(begin)? + begin.len();
    let stop = start + text[start..].find(end)?;
    Some(&text[start..stop])
}

/// Checks that the guide chapter `chapter` (`src/guide/CHAPTER.md`) holds
/// `fresh`, what the code computes now, between the markers `begin` and
/// `end`; with `PDFF_WRITE_GUIDE` set, writes `fresh` there instead. `what`
/// names the block and `test` the test command that rewrites it.
pub fn guide_block_is(chapter: &str, begin: &str, end: &str, fresh: &str, what: &str, test: &str) {
    let path = root().join("src/guide").join(format!("{chapter}.md"));
    let text = std::fs::read_to_string(&path).unwrap();
    let shown = between(&text, begin, end).unwrap_or_else(|| panic!("{chapter}.md has no {begin:?}"));
    if std::env::var_os("PDFF_WRITE_GUIDE").is_some() {
        let start = text.find(begin).unwrap() + begin.len();
        let stop = start + shown.len();
        std::fs::write(&path, format!("{}{fresh}{}", &text[..start], &text[stop..])).unwrap();
        return;
    }
    assert_eq!(
        shown, fresh,
        "src/guide/{chapter}.md's {what} differs from the code's; PDFF_WRITE_GUIDE=1 {test} rewrites it"
    );
}

/// Every URDF shipped in `urdf/`.
pub fn shipped_urdfs() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("urdf"))
        .expect("urdf/ exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    v.sort();
    v
}

/// A link element with an inertial block.
pub fn link(name: &str) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0.05 0 0"/><mass value="0.1"/>
           <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.001"/></inertial></link>"#
    )
}

/// A joint element; `extra` goes inside (e.g. an `<axis>` or `<limit>`).
pub fn joint(name: &str, kind: &str, parent: &str, child: &str, xyz: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>
           <origin xyz="{xyz}" rpy="0 0 0"/>{extra}</joint>"#
    )
}

/// A revolute joint about `axis` with limits ±3.
pub fn revolute(name: &str, parent: &str, child: &str, xyz: &str, axis: &str) -> String {
    joint(
        name,
        "revolute",
        parent,
        child,
        xyz,
        &format!(r#"<axis xyz="{axis}"/><limit lower="-3" upper="3" effort="1" velocity="1"/>"#),
    )
}

/// A robot document from its elements.
pub fn robot(elements: &[String]) -> String {
    format!("<robot name=\"test\">{}</robot>", elements.concat())
}

/// A valid two-joint arm (link lengths 0.3 and 0.2) as a list of elements,
/// for tests to alter.
pub fn two_link_elements() -> Vec<String> {
    vec![
        link("base"),
        link("a"),
        link("b"),
        link("tip"),
        revolute("j1", "base", "a", "0 0 0", "0 0 1"),
        revolute("j2", "a", "b", "0.3 0 0", "0 0 1"),
        joint("tip_joint", "fixed", "b", "tip", "0.2 0 0", ""),
    ]
}
