//! The architecture, held against the code: reads every file of `src/`
//! (but the binary's) and fails on an import that climbs a layer or on an
//! import cycle between modules (files). The layer table is the guide's
//! (chapter "Architecture") and `src/lib.rs`'s.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use crate::common::root;

/// The layers, lowest first: a module may import its own layer and the ones
/// before it in this list, never a later one.
const LAYERS: [&[&str]; 10] = [
    // The foundation, and the guide: documentation only, it imports nothing.
    &["error", "files", "guide"],
    &["model"],
    &["sim"],
    &["learn"],
    &["optim"],
    &["study"],
    &["analysis"],
    &["output"],
    &["observer"],
    &["reproduce"],
];

/// The core must never import these (the layer order says so too; this
/// states the guide's promise on its own).
const CORE: [&str; 4] = ["model", "sim", "learn", "optim"];
const ABOVE_CORE: [&str; 5] = ["study", "analysis", "output", "observer", "reproduce"];

fn layer_of(module: &str) -> Option<usize> {
    let top = module.split("::").next()?;
    LAYERS.iter().position(|l| l.contains(&top))
}

/// The module path of a file under `src/` (`study/session.rs` ->
/// `study::session`, `study/mod.rs` -> `study`); `None` for the crate root
/// and the binary.
fn module_of(relative: &Path) -> Option<String> {
    let parts: Vec<String> = relative
        .with_extension("")
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    match parts.as_slice() {
        [first, ..] if first == "bin" => None,
        [only] if only == "lib" => None,
        [.., last] if last == "mod" => Some(parts[..parts.len() - 1].join("::")),
        _ => Some(parts.join("::")),
    }
}

/// `source` without comments and without the contents of string literals
/// (so that a doc link or a URL in a message is not an import).
fn code_only(source: &str) -> String {
    let mut out = String::with_capacity(source.len());
    for line in source.lines() {
        let mut in_string = false;
        let mut prev = ' ';
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            if in_string {
                if c == '"' && prev != '\\' {
                    in_string = false;
                    out.push('"');
                }
                prev = if prev == '\\' && c == '\\' { ' ' } else { c };
                i += 1;
                continue;
            }
            if c == '/' && chars.get(i + 1) == Some(&'/') {
                break;
            }
            if c == '"' {
                in_string = true;
            }
            out.push(c);
            prev = c;
            i += 1;
        }
        out.push('\n');
    }
    out
}

/// Every module `module`'s code refers to through `crate::` or `super::`
/// paths, resolved to the longest known module prefix.
fn imports(module: &str, source: &str, known: &BTreeSet<String>) -> BTreeSet<String> {
    // Unit tests (`#[cfg(test)] mod tests`, at the end of a file by this
    // crate's habit) are not part of the architecture.
    let source = source.split("#[cfg(test)]\nmod ").next().unwrap_or(source);
    let code = code_only(source);
    let mut found = BTreeSet::new();
    let resolve = |path: Vec<&str>| -> Option<String> {
        (1..=path.len())
            .rev()
            .map(|n| path[..n].join("::"))
            .find(|p| known.contains(p))
    };
    for (keyword, base) in [("crate::", Vec::new()), ("super::", parent(module))] {
        let mut rest = code.as_str();
        while let Some(at) = rest.find(keyword) {
            let before = rest[..at].chars().last();
            rest = &rest[at + keyword.len()..];
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
                continue; // `pdff::crate::`? or a longer identifier
            }
            let mut path = base.clone();
            for segment in rest.split("::") {
                let ident: String = segment
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                if ident.is_empty() {
                    break;
                }
                let whole = ident.len() == segment.len();
                if ident == "super" {
                    path.pop();
                } else {
                    path.push(leak(ident));
                }
                if !whole {
                    break;
                }
            }
            if let Some(target) = resolve(path)
                && target != module
            {
                found.insert(target);
            }
        }
    }
    // A relative `use child::...` (a facade re-exporting its children).
    for line in code.lines() {
        let line = line.trim_start();
        let line = line
            .strip_prefix("pub(crate) ")
            .or_else(|| line.strip_prefix("pub "))
            .unwrap_or(line);
        let Some(path) = line.strip_prefix("use ") else {
            continue;
        };
        let mut full: Vec<&str> = module.split("::").collect();
        full.extend(
            path.split("::")
                .map(|s| s.trim_end_matches([';', ' ']))
                .take_while(|s| s.chars().all(|c| c.is_alphanumeric() || c == '_')),
        );
        if let Some(target) = resolve(full)
            && target != module
        {
            found.insert(target);
        }
    }
    found
}

fn parent(module: &str) -> Vec<&'static str> {
    let mut parts: Vec<&'static str> = module.split("::").map(|s| leak(s.to_string())).collect();
    parts.pop();
    parts
}

fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// What is wrong with the import graph of `files` (module -> source).
fn violations(files: &BTreeMap<String, String>) -> Vec<String> {
    let known: BTreeSet<String> = files.keys().cloned().collect();
    let graph: BTreeMap<&str, BTreeSet<String>> = files
        .iter()
        .map(|(m, src)| (m.as_str(), imports(m, src, &known)))
        .collect();
    let mut problems = Vec::new();
    for (from, targets) in &graph {
        let Some(own) = layer_of(from) else {
            problems.push(format!("module {from} is in no layer of the table"));
            continue;
        };
        for to in targets {
            match layer_of(to) {
                Some(l) if l > own => problems.push(format!("{from} imports {to}, a higher layer")),
                None => problems.push(format!("{from} imports {to}, which is in no layer")),
                _ => {}
            }
            let top = |m: &str| m.split("::").next().unwrap_or("").to_string();
            if CORE.contains(&top(from).as_str()) && ABOVE_CORE.contains(&top(to).as_str()) {
                problems.push(format!("the core module {from} imports {to}"));
            }
        }
    }
    // Cycles: depth-first search, reporting each cycle's modules once.
    let mut state: BTreeMap<&str, u8> = BTreeMap::new(); // 1 on the stack, 2 done
    let mut stack: Vec<&str> = Vec::new();
    fn visit<'a>(
        m: &'a str,
        graph: &'a BTreeMap<&str, BTreeSet<String>>,
        state: &mut BTreeMap<&'a str, u8>,
        stack: &mut Vec<&'a str>,
        problems: &mut Vec<String>,
    ) {
        state.insert(m, 1);
        stack.push(m);
        for next in graph.get(m).into_iter().flatten() {
            let next = next.as_str();
            match state.get(next) {
                Some(1) => {
                    let from = stack.iter().position(|s| *s == next).unwrap_or(0);
                    let mut cycle: Vec<&str> = stack[from..].to_vec();
                    cycle.push(next);
                    problems.push(format!("import cycle: {}", cycle.join(" -> ")));
                }
                Some(_) => {}
                None => {
                    if let Some((key, _)) = graph.get_key_value(next) {
                        visit(key, graph, state, stack, problems);
                    }
                }
            }
        }
        stack.pop();
        state.insert(m, 2);
    }
    for m in graph.keys() {
        if !state.contains_key(m) {
            visit(m, &graph, &mut state, &mut stack, &mut problems);
        }
    }
    problems
}

fn source_files(dir: &Path, base: &Path, out: &mut BTreeMap<String, String>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            source_files(&path, base, out);
        } else if path.extension().is_some_and(|e| e == "rs")
            && let Some(module) = module_of(path.strip_prefix(base).unwrap())
        {
            out.insert(module, std::fs::read_to_string(&path).unwrap());
        }
    }
}

#[test]
fn no_import_climbs_a_layer_and_no_modules_import_each_other() {
    let src = root().join("src");
    let mut files = BTreeMap::new();
    source_files(&src, &src, &mut files);
    assert!(files.len() > 40, "read {} modules", files.len());
    for layer in LAYERS.iter().flat_map(|l| l.iter()) {
        assert!(files.contains_key(*layer), "no module {layer}");
    }
    let problems = violations(&files);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The checker itself: a forbidden import and a cycle are found, comments,
/// strings and the binary are not imports.
#[test]
fn the_checker_finds_a_climbing_import_and_a_cycle() {
    let files = |entries: &[(&str, &str)]| -> BTreeMap<String, String> {
        entries
            .iter()
            .map(|(m, s)| (m.to_string(), s.to_string()))
            .collect()
    };
    let fine = files(&[
        ("error", ""),
        ("model", "pub use morphology::Morphology;"),
        ("model::morphology", "use crate::error::MorphologyError;"),
        ("learn", "mod cost;"),
        (
            "learn::cost",
            "use super::super::model::Morphology; // crate::study::x\nlet s = \"crate::output\";",
        ),
        ("study", "use crate::learn::cost::Cost;"),
    ]);
    assert_eq!(violations(&fine), Vec::<String>::new());
    let climbing = files(&[("model", "use crate::study::Session;"), ("study", "")]);
    let v = violations(&climbing);
    assert!(
        v.iter()
            .any(|p| p.contains("model imports study, a higher layer")),
        "{v:?}"
    );
    assert!(
        v.iter()
            .any(|p| p.contains("the core module model imports study")),
        "{v:?}"
    );
    let cycle = files(&[
        ("study", "pub use session::Session;"),
        ("study::session", "use crate::study::experiment::run;"),
        ("study::experiment", "use super::Session;"),
    ]);
    let v = violations(&cycle);
    assert!(v.iter().any(|p| p.starts_with("import cycle")), "{v:?}");
    assert_eq!(module_of(Path::new("study/mod.rs")).as_deref(), Some("study"));
    assert_eq!(
        module_of(Path::new("study/session.rs")).as_deref(),
        Some("study::session")
    );
    assert_eq!(module_of(Path::new("bin/pdff/main.rs")), None);
}
