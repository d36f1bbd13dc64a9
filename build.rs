//! Writes the guide's chapters (`src/guide/*.md`) for rustdoc into
//! `OUT_DIR/guide/`, with their links to one another made intra-doc links.
//!
//! In the repository a chapter links to another as a Markdown file
//! (`[the CLI chapter](cli.md#pdff-learn)`), which is what the repository
//! host renders; rustdoc renders each chapter as a module page, where that
//! file is not, so here the same link becomes `crate::guide::cli#pdff-learn`.
//! Nothing else in a chapter changes.

use std::path::Path;

fn main() {
    println!("cargo:rerun-if-changed=src/guide");
    let out = std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    let out = Path::new(&out).join("guide");
    std::fs::create_dir_all(&out).unwrap_or_else(|e| panic!("cannot make {}: {e}", out.display()));
    let root = std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let guide = Path::new(&root).join("src/guide");
    let mut chapters: Vec<String> = std::fs::read_dir(&guide)
        .expect("src/guide holds the guide's chapters")
        .filter_map(|e| e.ok())
        .filter_map(|e| e.file_name().into_string().ok())
        .filter_map(|name| name.strip_suffix(".md").map(str::to_string))
        .collect();
    chapters.sort();
    for chapter in &chapters {
        let source = guide.join(format!("{chapter}.md"));
        let text = std::fs::read_to_string(&source)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", source.display()));
        let target = out.join(format!("{chapter}.md"));
        std::fs::write(&target, rustdoc_links(&text, &chapters))
            .unwrap_or_else(|e| panic!("cannot write {}: {e}", target.display()));
    }
}

/// `text` with every link to a chapter's file, `](NAME.md)` or
/// `](NAME.md#anchor)`, written `](crate::guide::NAME)` or
/// `](crate::guide::NAME#anchor)`.
fn rustdoc_links(text: &str, chapters: &[String]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find("](") {
        let (before, after) = rest.split_at(at + 2);
        out.push_str(before);
        let link_end = after.find(')').unwrap_or(after.len());
        let link = &after[..link_end];
        let (file, anchor) = link.split_once('#').map_or((link, None), |(f, a)| (f, Some(a)));
        match file
            .strip_suffix(".md")
            .filter(|name| chapters.iter().any(|c| c == name))
        {
            Some(name) => {
                out.push_str("crate::guide::");
                out.push_str(name);
                if let Some(a) = anchor {
                    out.push('#');
                    out.push_str(a);
                }
            }
            None => out.push_str(link),
        }
        rest = &after[link_end..];
    }
    out.push_str(rest);
    out
}
