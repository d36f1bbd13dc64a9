//! The numbers the README and the guide quote, against what pdff computes:
//! the README's transcript of its first command and its table of results,
//! the science chapter's readings of E1, of the replication over ten seeds
//! and of the factorial ablation, the robots chapter's dynamic table and its
//! count of test robots, and the versions the README states.

use crate::common::{between, guide_block_is, root};
use crate::helpers::{pdff, text};

fn readme() -> String {
    std::fs::read_to_string(root().join("README.md")).unwrap()
}

/// The README's transcript of `cargo run -- reproduce`: the text block
/// after "What the first command prints:".
fn readme_transcript(readme: &str) -> &str {
    readme
        .split_once("What the first command prints:")
        .and_then(|(_, a)| a.split_once("```text\n"))
        .and_then(|(_, a)| a.split_once("```"))
        .expect("the README shows what the first command prints in a text block")
        .0
}

/// Runs `pdff ARGS` in a fresh folder, where it writes what `--out`
/// names: the folder and what pdff printed.
fn pdff_in_fresh_folder(args: &[&str]) -> (tempfile::TempDir, std::process::Output) {
    let dir = tempfile::tempdir().unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_pdff"))
        .args(args)
        .current_dir(dir.path())
        .output()
        .unwrap();
    (dir, o)
}

/// `s` with run times (`(0.62 s)`, `in 1.09 s`) written as `(T s)`, `in T s`.
fn without_run_times(s: &str) -> String {
    let mut out = String::new();
    for line in s.lines() {
        let mut words: Vec<String> = Vec::new();
        let tokens: Vec<&str> = line.split(' ').collect();
        for (i, w) in tokens.iter().enumerate() {
            let next_is_seconds = tokens.get(i + 1).is_some_and(|n| n.starts_with('s'));
            let number = w.trim_start_matches('(');
            if next_is_seconds && !number.is_empty() && number.parse::<f64>().is_ok() {
                words.push(w.replace(number, "T"));
            } else {
                words.push(w.to_string());
            }
        }
        out.push_str(&words.join(" "));
        out.push('\n');
    }
    out
}

#[test]
fn the_readmes_first_command_prints_what_the_readme_shows() {
    let readme = readme();
    let block = readme_transcript(&readme);
    let (_dir, o) = pdff_in_fresh_folder(&["reproduce"]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert_eq!(
        without_run_times(block),
        without_run_times(&out),
        "README.md's transcript of `cargo run -- reproduce` differs from what it prints"
    );
}

/// A transcript line's numbers: the peaks (joint, value, update, as
/// printed), the order of the peaks and the update of the total's peak.
struct Line {
    peaks: Vec<(usize, String, String)>,
    order: String,
    total_update: String,
}

/// Per (preset, arm), the numbers of `reproduce`'s transcript lines
/// (`  human  peaks j1 0.70@6 ...  order [1, 4, ...] ... total peak 60.73@17 ...`).
fn printed(transcript: &str) -> std::collections::BTreeMap<(String, String), Line> {
    let mut out = std::collections::BTreeMap::new();
    let mut preset = String::new();
    for line in transcript.lines() {
        if let Some(rest) = line.strip_prefix("preset ") {
            preset = rest.split(' ').next().unwrap().to_string();
            continue;
        }
        let Some((arm, rest)) = line.trim().split_once(" peaks ") else {
            continue;
        };
        let (peaks, rest) = rest.split_once("order [").unwrap();
        let (order, rest) = rest.split_once(']').unwrap();
        let total = rest.split_once("total peak ").unwrap().1;
        let total_update = total.split(' ').next().unwrap().split_once('@').unwrap().1;
        let tokens: Vec<&str> = peaks.split_whitespace().collect();
        let peaks = tokens
            .chunks(2)
            .map(|pair| {
                let joint = pair[0].trim_start_matches('j').parse().unwrap();
                let (value, update) = pair[1].split_once('@').unwrap();
                (joint, value.to_string(), update.to_string())
            })
            .collect();
        out.insert(
            (preset.clone(), arm.trim().to_string()),
            Line {
                peaks,
                order: order.to_string(),
                total_update: total_update.to_string(),
            },
        );
    }
    out
}

#[test]
fn the_readmes_table_of_results_is_the_transcripts() {
    let readme = readme();
    let transcript = readme_transcript(&readme);
    let lines = printed(transcript);
    let science = std::fs::read_to_string(root().join("src/guide/science.md")).unwrap();
    for doc in [&readme, &science] {
        results_table_is_the_transcripts(doc, &lines);
    }
    // Every "value @ update" the science chapter's reading of the table
    // quotes is the transcript's (or the paper's).
    let reading = science
        .split_once("### Reading the table")
        .and_then(|(_, r)| r.split_once("\n### "))
        .expect("the reading of the table")
        .0;
    let published: String = pdff::study::published::E1.iter().map(|e| e.statement).collect();
    let words: Vec<&str> = reading.split_whitespace().collect();
    let mut checked = 0;
    for (i, w) in words.iter().enumerate() {
        let w = w.trim_matches(|c: char| "(),;:".contains(c));
        let (value, update) = if let Some((v, u)) = w.split_once('@') {
            (v.to_string(), u.to_string())
        } else if words.get(i + 1) == Some(&"@") {
            let u = words
                .get(i + 2)
                .map_or("", |u| u.trim_matches(|c: char| !c.is_ascii_digit()));
            (w.to_string(), u.to_string())
        } else {
            continue;
        };
        if value.parse::<f64>().is_err() || update.parse::<usize>().is_err() {
            continue;
        }
        let ours = format!("{value}@{update}");
        let theirs = format!("{value} @ {update}");
        assert!(
            transcript.contains(&ours) || published.contains(&theirs),
            "science.md's reading of the table quotes {value} @ {update}, which neither the transcript nor the paper has"
        );
        checked += 1;
    }
    assert!(checked >= 10, "only {checked} numbers found in the reading");
}

/// The table of results in `doc` (README.md, science.md) against the
/// transcript's numbers.
fn results_table_is_the_transcripts(doc: &str, lines: &std::collections::BTreeMap<(String, String), Line>) {
    let table = doc
        .split_once("| arm | published | `--preset paper` | `--preset matlab2013` |")
        .expect("the table of results")
        .1
        .split("\n\n")
        .next()
        .unwrap();
    let rows: Vec<Vec<&str>> = table
        .lines()
        .skip(2)
        .map(|l| l.trim_matches('|').split(" | ").map(str::trim).collect())
        .collect();
    assert_eq!(rows.len(), 5, "{table}");
    for (column, preset) in [(2, "paper"), (3, "matlab2013")] {
        let line = |arm: &str| &lines[&(preset.to_string(), arm.to_string())];
        let peak = |l: &Line, j: usize| {
            let p = l.peaks.iter().find(|p| p.0 == j).unwrap();
            format!("j{j} {} @ {}", p.1, p.2)
        };
        let largest = |l: &Line, but: Option<usize>| {
            l.peaks
                .iter()
                .filter(|p| Some(p.0) != but)
                .map(|p| p.1.clone())
                .max_by(|a, b| a.parse::<f64>().unwrap().total_cmp(&b.parse::<f64>().unwrap()))
                .unwrap()
        };
        let human = line("human");
        let cell = rows[0][column];
        for j in [1, 2, 3, 6] {
            assert!(
                cell.contains(&peak(human, j)),
                "{preset}: '{cell}' lacks {}",
                peak(human, j)
            );
        }
        assert_eq!(rows[1][column], human.order, "{preset} human order");
        let (equi, inverted) = (line("equidistant"), line("inverted_human"));
        let cell = rows[2][column];
        assert!(
            cell.contains(&format!("largest {}", largest(equi, None))),
            "{preset}: {cell}"
        );
        assert!(
            cell.contains(&format!("order {}", equi.order)),
            "{preset}: {cell}"
        );
        let cell = rows[3][column];
        assert!(cell.contains(&peak(inverted, 6)), "{preset}: {cell}");
        assert!(
            cell.contains(&format!("others ≤ {}", largest(inverted, Some(6)))),
            "{preset}: {cell}"
        );
        assert!(
            cell.contains(&format!("order {}", inverted.order)),
            "{preset}: {cell}"
        );
        assert_eq!(
            rows[4][column],
            format!("peaks @ {} (human)", human.total_update),
            "{preset}"
        );
    }
}

#[test]
fn the_readme_states_the_rust_version_and_the_viewers_version_of_the_build() {
    let manifest = std::fs::read_to_string(root().join("Cargo.toml")).unwrap();
    let rust = manifest
        .lines()
        .find_map(|l| l.strip_prefix("rust-version = "))
        .expect("Cargo.toml's rust-version")
        .trim_matches('"');
    let lock = std::fs::read_to_string(root().join("Cargo.lock")).unwrap();
    let rerun = lock
        .split("[[package]]")
        .find(|p| p.contains("\nname = \"rerun\"\n"))
        .and_then(|p| p.lines().find_map(|l| l.strip_prefix("version = ")))
        .expect("rerun in Cargo.lock")
        .trim_matches('"');
    let readme = readme();
    let viewer = std::fs::read_to_string(root().join("src/guide/viewer.md")).unwrap();
    assert!(
        readme.contains(&format!("Rust {rust} or newer")),
        "README: Rust {rust}"
    );
    for doc in [&readme, &viewer] {
        assert!(doc.contains(&format!("cargo install rerun-cli --locked --version {rerun}")));
        assert!(doc.contains(&format!("pip install rerun-sdk=={rerun}")));
    }
}

#[test]
fn the_robots_chapter_counts_the_test_robots_there_are() {
    let count = std::fs::read_dir(root().join("urdf/robots"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "urdf")
        })
        .count();
    let words = [
        "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
        "twelve",
    ];
    let word = words[count];
    let mut capitalised = word.to_string();
    capitalised[..1].make_ascii_uppercase();
    let chapter = std::fs::read_to_string(root().join("src/guide/robots.md")).unwrap();
    assert!(
        chapter.contains(&format!("{capitalised} test robots")),
        "robots.md should say '{capitalised} test robots' ({count} files in urdf/robots)"
    );
}

#[test]
fn the_science_chapters_replication_table_is_what_ten_seeds_give() {
    let (dir, o) = pdff_in_fresh_folder(&[
        "reproduce",
        "--seeds",
        "1..10",
        "--no-timings",
        "-q",
        "--out",
        "r",
    ]);
    assert!(o.status.success(), "{}", text(&o).1);
    let report = std::fs::read_to_string(dir.path().join("r/REPORT.md")).unwrap();
    // The report's rows: | claim | preset | N of 10 seeds (P%) | verdict |
    let mut held = std::collections::BTreeMap::new();
    for line in report.lines() {
        let cells: Vec<&str> = line.trim_matches('|').split(" | ").map(str::trim).collect();
        if cells.len() == 4 && cells[2].ends_with("%)") && cells[2].contains(" of 10 seeds") {
            let count = cells[2].split(" of ").next().unwrap().to_string();
            held.insert((cells[0].to_string(), cells[1].to_string()), count);
        }
    }
    assert!(held.len() >= 10, "{report}");
    let science = std::fs::read_to_string(root().join("src/guide/science.md")).unwrap();
    // The 2013 preset against the authors' code: each arm's row is the
    // report's, and the paper preset's ranges are the report's extremes.
    let mut paper: Vec<(f64, f64)> = Vec::new();
    for line in report.lines() {
        let cells: Vec<&str> = line.trim_matches('|').split(" | ").map(str::trim).collect();
        if cells.len() != 5 || !cells[2].contains(" [") || !cells[4].starts_with("0.") {
            continue;
        }
        let number = |c: &str| c.split(' ').next().unwrap().parse::<f64>().unwrap();
        match cells[0] {
            "matlab2013" => {
                let row = format!(
                    "| {} | {} | {} | {} |",
                    cells[1].replace('_', " "),
                    cells[2],
                    cells[3],
                    cells[4]
                );
                assert!(science.contains(&row), "science.md lacks the authors' row {row}");
            }
            "paper" => paper.push((number(cells[2]), number(cells[4]))),
            _ => {}
        }
    }
    assert_eq!(paper.len(), 3, "{report}");
    let range = |v: Vec<f64>, decimals: usize| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        format!("{lo:.decimals$}-{hi:.decimals$}")
    };
    let sentence = format!(
        "The paper preset is {} from the authors' curves, with a\ncorrelation of {}.",
        range(paper.iter().map(|p| p.0).collect(), 3),
        range(paper.iter().map(|p| p.1).collect(), 2)
    );
    assert!(science.contains(&sentence), "science.md should say: {sentence}");
    let table = science
        .split_once("| claim | `--preset matlab2013` | `--preset paper` |")
        .expect("the replication table")
        .1
        .split("\n\n")
        .next()
        .unwrap();
    let mut checked = 0;
    for row in table.lines().skip(2) {
        let cells: Vec<&str> = row.trim_matches('|').split(" | ").map(str::trim).collect();
        for (column, preset) in [(1, "matlab2013"), (2, "paper")] {
            if let Some(count) = held.get(&(cells[0].to_string(), preset.to_string())) {
                assert!(
                    cells[column].starts_with(&format!("{count} of 10")),
                    "science.md says '{}' for '{}' ({preset}); ten seeds give {count} of 10",
                    cells[column],
                    cells[0]
                );
                checked += 1;
            }
        }
        if cells[0].starts_with("the total rises") {
            for (arm, name) in [
                ("human", "human"),
                ("equidistant", "equidistant"),
                ("inverted", "inverted"),
            ] {
                let claim = format!("{arm}: the total rises, peaks at 20-25, falls");
                let paper = &held[&(claim.clone(), "paper".to_string())];
                let code = &held[&(claim, "matlab2013".to_string())];
                assert_eq!(code, "0", "the 2013 preset's total on the {name} arm");
                assert!(
                    cells[2].contains(&format!("{paper} of 10")),
                    "{name}: {paper} of 10 in '{}'",
                    cells[2]
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 12, "only {checked} cells checked");
}

#[test]
fn the_science_chapters_ablation_numbers_are_what_pdff_ablate_writes() {
    let (dir, o) = pdff_in_fresh_folder(&["ablate", "-q", "--out", "a"]);
    assert!(o.status.success(), "{}", text(&o).1);
    let ablation = std::fs::read_to_string(dir.path().join("a/ablation/ABLATION.md")).unwrap();
    let science = std::fs::read_to_string(root().join("src/guide/science.md")).unwrap();
    let says = science
        .split_once("What the ablation says")
        .and_then(|(_, r)| r.split_once("The heat map of main effects"))
        .expect("the reading of the ablation")
        .0
        .replace('−', "-");
    let mut checked = 0;
    for word in says.split(|c: char| c.is_whitespace() || "(),;:`".contains(c)) {
        let number = word.trim_start_matches('-').trim_end_matches('.');
        let is_decimal = number.contains('.') && number.parse::<f64>().is_ok();
        if !is_decimal {
            continue;
        }
        assert!(
            ablation.contains(number),
            "science.md's reading of the ablation quotes {number}, which ABLATION.md does not have"
        );
        checked += 1;
    }
    assert!(checked >= 25, "only {checked} numbers checked");
    // The ranks of the full 2013 code and of the paper's text.
    for (variant, rank) in [("`bcavnft` (2013 code)", "56"), ("`paper` (paper)", "91")] {
        assert!(
            ablation.contains(&format!("| {rank} | {variant} |")),
            "{variant} is not rank {rank}"
        );
        assert!(
            says.contains(&format!("{rank}th")) || says.contains(&format!("{rank}st")),
            "science.md's rank {rank}"
        );
    }
}

#[test]
fn the_robots_chapters_dynamic_table_is_what_learn_gives() {
    let chapter = std::fs::read_to_string(root().join("src/guide/robots.md")).unwrap();
    let table = chapter
        .split_once("| robot | reach (m) | target | final reach error | % of reach | saturated pairs | peaks (update, shoulder first) |")
        .expect("the dynamic table")
        .1
        .split("\n\n")
        .next()
        .unwrap();
    let arms: [(&str, &str, &[&str]); 6] = [
        (
            "UR-like",
            "ur_like.urdf",
            &["--joints", "shoulder_lift_joint,elbow_joint,wrist_1_joint"],
        ),
        (
            "Panda-like",
            "panda_like.urdf",
            &["--joints", "panda_joint2,panda_joint4,panda_joint6"],
        ),
        (
            "iiwa-like",
            "iiwa_like.urdf",
            &["--joints", "joint2,joint4,joint6"],
        ),
        ("acrobot", "acrobot.urdf", &[]),
        ("rrbot", "rrbot.urdf", &[]),
        ("double pendulum", "double_pendulum.urdf", &[]),
    ];
    let dir = tempfile::tempdir().unwrap();
    let mut checked = 0;
    for row in table.lines().skip(1) {
        let cells: Vec<&str> = row.trim_matches('|').split(" | ").map(str::trim).collect();
        let Some((_, file, joints)) = arms.iter().find(|(name, _, _)| cells[0].starts_with(name)) else {
            continue;
        };
        let target = cells[2].trim_matches(|c| c == '(' || c == ')').replace(", ", ",");
        let csv = dir.path().join(format!("{file}.csv"));
        let urdf = root().join("urdf/robots").join(file);
        let mut args = vec!["learn", "--urdf", urdf.to_str().unwrap()];
        args.extend(joints.iter());
        args.extend([
            "--mode",
            "dynamic",
            "--gravity-compensation",
            "--seed",
            "1",
            "-q",
            "--target",
        ]);
        args.push(&target);
        args.extend(["--out", csv.to_str().unwrap()]);
        let o = pdff(&args);
        let (out, err) = text(&o);
        assert!(o.status.success(), "{err}");
        let error = out
            .split_once("reach error ")
            .unwrap()
            .1
            .split(',')
            .next()
            .unwrap();
        assert_eq!(error, cells[3], "{}: final reach error", cells[0]);
        let saturated = out.split_once("torque saturation: ").unwrap().1;
        let (count, pairs) = cells[5].split_once(" of ").unwrap();
        assert!(
            saturated.starts_with(&format!("{count} of the final movement's {pairs} ")),
            "{}: saturation '{saturated}' against '{}'",
            cells[0],
            cells[5]
        );
        // Each joint's λ peak, from the CSV's lambda_J columns.
        let text_csv = std::fs::read_to_string(&csv).unwrap();
        let mut lines = text_csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let rows: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect())
            .collect();
        let peaks: Vec<String> = header
            .iter()
            .enumerate()
            .filter(|(_, h)| h.starts_with("lambda_") && **h != "lambda_total")
            .map(|(c, _)| {
                let best = rows.iter().max_by(|a, b| a[c].total_cmp(&b[c])).unwrap();
                format!("{}", best[0] as usize)
            })
            .collect();
        assert_eq!(peaks.join(", "), cells[6], "{}: peaks", cells[0]);
        checked += 1;
    }
    assert_eq!(checked, 6);
}

/// Runs `pdff ARGS -q --out r` in a fresh folder and returns the summary
/// block of `r/REPORT` between `begin` and `end`; then checks that the
/// science chapter holds the same block (rewriting it instead with
/// PDFF_WRITE_GUIDE=1).
fn the_science_chapter_holds(args: &[&str], report: &str, begin: &str, end: &str) {
    let (dir, o) = pdff_in_fresh_folder(&[args, &["-q", "--out", "r"]].concat());
    assert!(o.status.success(), "{}", text(&o).1);
    let written = std::fs::read_to_string(dir.path().join("r").join(report)).unwrap();
    let block = between(&written, begin, end).unwrap_or_else(|| panic!("{report} has no summary"));
    guide_block_is(
        "science",
        begin,
        end,
        block,
        &format!("copy of {report}'s summary"),
        "cargo test --test cli guide_numbers::",
    );
}

#[test]
fn the_science_chapters_mechanism_table_is_what_pdff_mechanism_writes() {
    the_science_chapter_holds(
        &["mechanism"],
        "mechanism/MECHANISM.md",
        "<!-- mechanism summary: pdff mechanism -->\n",
        "<!-- end of mechanism summary -->",
    );
}

#[test]
fn the_science_chapters_robots_table_is_what_pdff_robots_writes() {
    the_science_chapter_holds(
        &["robots"],
        "robots/ROBOTS.md",
        "<!-- robots summary: pdff robots -->\n",
        "<!-- end of robots summary -->",
    );
}

#[test]
fn the_forty_seed_claim_counts_are_what_forty_seeds_give() {
    let (dir, o) = pdff_in_fresh_folder(&[
        "reproduce",
        "--preset",
        "matlab2013",
        "--seeds",
        "1..40",
        "--no-timings",
        "-q",
        "--out",
        "r",
    ]);
    assert!(o.status.success(), "{}", text(&o).1);
    let report = std::fs::read_to_string(dir.path().join("r/REPORT.md")).unwrap();
    let count = |claim: &str| {
        report
            .lines()
            .find(|l| l.starts_with(&format!("| {claim} | matlab2013 | ")))
            .and_then(|l| l.split(" | ").nth(2))
            .and_then(|c| c.split(" of 40").next())
            .unwrap_or_else(|| panic!("no 40-seed count of {claim}"))
            .to_string()
    };
    let order = count("human: joints 1, 2, 3 freed in that order");
    let shoulder = count("human: the shoulder's peak is the highest");
    let science = std::fs::read_to_string(root().join("src/guide/science.md"))
        .unwrap()
        .replace('\n', " ");
    assert!(
        science.contains(&format!(
            "in {order} of 40 seeds, and its shoulder peaks highest in {shoulder} of 40"
        )),
        "science.md's forty-seed counts: {order} and {shoulder}"
    );
    let readme = readme().replace('\n', " ");
    assert!(
        readme.contains(&format!("highest of all joints in {shoulder} of 40 seeds"))
            && readme.contains(&format!("peak in that order in {order} of 40 seeds")),
        "README's forty-seed counts: {order} and {shoulder}"
    );
}
