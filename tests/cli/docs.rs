//! The README and the guide (`src/guide/*.md`) hold no broken link and no
//! stale command: every relative link leads to a file that exists (and to a
//! heading of it, for `file#anchor`); chapters link to one another as files
//! (`cli.md#anchor`), which work where the repository host shows them and
//! which the build script makes intra-doc links for rustdoc, never as
//! rustdoc paths (`crate::guide::cli`), which are dead on the host; and
//! every `pdff` subcommand and `--flag` they show is one that `pdff --help`
//! lists. (rustdoc, run with `-D warnings`, checks the links to library
//! items.)

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::common::root;
use crate::helpers::{pdff, text};

/// Flags the documents show that belong to other programs (cargo, rustc,
/// criterion, Slurm, valgrind, rerun, /usr/bin/time, the fuzzer, git), not
/// to pdff.
const OTHER_PROGRAMS_FLAGS: &[&str] = &[
    "--release",
    "--example",
    "--features",
    "--no-default-features",
    "--all-features",
    "--all-targets",
    "--bench",
    "--test",
    "--lib",
    "--path",
    "--open",
    "--no-deps",
    "--check",
    "--workspace",
    "--doc",
    "--list",
    "--dry-run",
    "--no-verify",
    "--allow-dirty",
    "--warm-up-time",
    "--measurement-time",
    "--save-baseline",
    "--baseline",
    "--tool",
    "--array",
    "--dependency",
    "--wrap",
    "--parsable2",
    "--cpus-per-task",
    "--no-run",
    "--nocapture",
    "--edges",
    "--target",
    "--locked",
    "--jobs",
    "--",
];

/// Flags the guide names on purpose though `--help` does not list them: the
/// hidden options of the resume tests, and an unknown flag as an example of
/// bad input.
const NAMED_ON_PURPOSE: &[&str] = &["--frobnicate"];

/// The README and every chapter of the guide.
fn documents() -> Vec<PathBuf> {
    let mut docs = vec![root().join("README.md")];
    let mut chapters: Vec<PathBuf> = std::fs::read_dir(root().join("src/guide"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    chapters.sort();
    assert!(chapters.len() >= 12, "the guide's chapters: {chapters:?}");
    docs.extend(chapters);
    docs
}

/// A heading's anchor, as GitHub and rustdoc make it: lower case, spaces
/// to `-`, everything but letters, digits, `-` and `_` dropped.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .chars()
        .filter_map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                Some(c.to_lowercase().next().unwrap_or(c))
            } else if c == ' ' {
                Some('-')
            } else {
                None
            }
        })
        .collect()
}

/// Lines of a document, each with its 1-based number.
type Lines<'a> = Vec<(usize, &'a str)>;

/// The lines of `text` outside fenced code blocks, and those inside them.
fn split_fences(text: &str) -> (Lines<'_>, Lines<'_>) {
    let (mut prose, mut code) = (Vec::new(), Vec::new());
    let mut fenced = false;
    for (i, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            code.push((i + 1, line));
        } else {
            prose.push((i + 1, line));
        }
    }
    (prose, code)
}

/// The anchors of a Markdown file: one per heading.
fn anchors(path: &Path) -> BTreeSet<String> {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    split_fences(&text)
        .0
        .iter()
        .filter_map(|(_, l)| l.strip_prefix('#'))
        .map(|h| slug(h.trim_start_matches('#')))
        .collect()
}

/// Every Markdown link target of the prose: `[text](target)`.
fn link_targets(prose: &[(usize, &str)]) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for &(n, line) in prose {
        let mut rest = line;
        while let Some(i) = rest.find("](") {
            let after = &rest[i + 2..];
            let Some(end) = after.find(')') else { break };
            out.push((n, after[..end].to_string()));
            rest = &after[end..];
        }
    }
    out
}

/// Whether `file` (a link's target without its anchor) is a chapter of
/// the guide beside the linking one (`cli.md`).
fn is_chapter(file: &str) -> bool {
    !file.contains('/') && file.ends_with(".md") && root().join("src/guide").join(file).exists()
}

/// The inline code spans of a line.
fn code_spans(line: &str) -> Vec<&str> {
    line.split('`').skip(1).step_by(2).collect()
}

#[test]
fn every_relative_link_and_guide_anchor_of_the_readme_and_the_guide_exists() {
    let mut problems = Vec::new();
    for doc in documents() {
        let text = std::fs::read_to_string(&doc).unwrap();
        let (prose, _) = split_fences(&text);
        let name = doc.strip_prefix(root()).unwrap().display().to_string();
        let is_guide = name.starts_with("src/guide/");
        for (line, target) in link_targets(&prose) {
            let at = format!("{name}:{line}: {target}");
            if target.starts_with("http://")
                || target.starts_with("https://")
                || target.starts_with("mailto:")
            {
                continue;
            }
            if target.starts_with("crate::guide::") {
                problems.push(format!(
                    "{at}: a rustdoc path is dead where the repository host shows the file; link a chapter as NAME.md (the build script makes it crate::guide::NAME for rustdoc)"
                ));
                continue;
            }
            if target.starts_with("crate::") || target.starts_with("fn@") || target.starts_with("mod@") {
                continue; // rustdoc checks these
            }
            if is_guide
                && target
                    .split('#')
                    .next()
                    .is_some_and(|f| !f.is_empty() && !is_chapter(f))
            {
                problems.push(format!(
                    "{at}: rustdoc shows a chapter as a module page, where only links to other chapters (NAME.md) are rewritten; this file link would break there"
                ));
                continue;
            }
            let (file, anchor) = target.split_once('#').unwrap_or((&target, ""));
            let path = if file.is_empty() {
                doc.clone()
            } else {
                doc.parent().unwrap().join(file)
            };
            if !path.exists() {
                problems.push(format!("{at}: no file {}", path.display()));
            } else if !anchor.is_empty() && !anchors(&path).contains(anchor) {
                problems.push(format!("{at}: no heading #{anchor} in {file}"));
            }
        }
    }
    assert!(problems.is_empty(), "broken links:\n{}", problems.join("\n"));
}

#[test]
fn every_pdff_command_and_flag_the_readme_and_the_guide_show_is_in_its_help() {
    let (top, _) = text(&pdff(&["--help"]));
    let commands: Vec<String> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|c| c != "help")
        .collect();
    assert!(commands.len() >= 9, "{commands:?}");
    let mut flags = BTreeSet::from(["--help".to_string(), "--version".to_string()]);
    for c in &commands {
        let (help, _) = text(&pdff(&[c, "--help"]));
        for word in help.split(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '-')) {
            if word.starts_with("--") && word.len() > 2 {
                flags.insert(word.to_string());
            }
        }
    }
    let mut problems = Vec::new();
    for doc in documents() {
        let text = std::fs::read_to_string(&doc).unwrap();
        let name = doc.strip_prefix(root()).unwrap().display().to_string();
        let (prose, code) = split_fences(&text);
        // Command lines: code lines and code spans that run pdff.
        let mut commands_shown: Vec<(usize, String)> = Vec::new();
        for &(n, line) in &code {
            let l = line.trim_start().trim_start_matches("$ ");
            if l.starts_with("pdff ") {
                commands_shown.push((n, l.to_string()));
            }
        }
        for &(n, line) in &prose {
            for span in code_spans(line) {
                if span.starts_with("pdff ") || span.starts_with("--") {
                    commands_shown.push((n, span.to_string()));
                }
            }
        }
        for (n, shown) in commands_shown {
            let words: Vec<&str> = shown.split_whitespace().collect();
            if words.first() == Some(&"pdff")
                && let Some(sub) = words.get(1)
                && !sub.starts_with('-')
                && sub.chars().all(|c| c.is_ascii_lowercase())
                && !commands.iter().any(|c| c == sub)
            {
                problems.push(format!("{name}:{n}: `pdff {sub}` is no command ({shown})"));
            }
            for w in &words {
                let flag = w
                    .split(['=', ','])
                    .next()
                    .unwrap_or(w)
                    .trim_end_matches(|c: char| !(c.is_ascii_alphanumeric() || c == '-'));
                if flag.starts_with("--")
                    && flag.len() > 2
                    && !flags.contains(flag)
                    && !OTHER_PROGRAMS_FLAGS.contains(&flag)
                    && !NAMED_ON_PURPOSE.contains(&flag)
                {
                    problems.push(format!("{name}:{n}: {flag} is in no command's --help ({shown})"));
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "stale commands or flags:\n{}",
        problems.join("\n")
    );
}
