//! The sections of `REPORT.md` beyond the paper: the authors' code beside
//! pdff, replication over seeds, the factorial ablation and the morphology
//! sweep. Each renders data the analysis layer computed.

use std::fmt::Write as _;

use crate::analysis::ablation::{AblationAnalysis, STATISTICS, SWITCHES};
use crate::analysis::freeing::{FreeingColumns, FreeingRule};
use crate::analysis::sweep::SweepRow;
use crate::analysis::{AuthorsArm, Claim, ClaimFraction, Replication, Spread, order_string};
use crate::study::reference::PROVENANCE;
use crate::study::{CurveStats, Difference, published};

fn peak(s: &CurveStats, joint: usize) -> String {
    s.peaks
        .get(joint - 1)
        .map_or("-".into(), |p| format!("{:.2} @ {}", p.value, p.update))
}

/// "The authors' code beside pdff": per paper arm, every peak, the order
/// and the total's peak, published / authors' code / each run, and each
/// run's distance to the authors' curves.
pub fn authors_markdown(arms: &[AuthorsArm]) -> String {
    let mut s = String::new();
    if arms.is_empty() {
        return s;
    }
    let _ = writeln!(s, "## The authors' code beside pdff\n");
    let _ = writeln!(
        s,
        "The third column is the authors' own code: {PROVENANCE} (`reference/authors-code-octave/`). \
         pdff's `matlab2013` preset makes the same choices. The distance between two sets of mean curves \
         is the mean over updates and joints of |Δ| of the relative exploration λm / Σλ (0: the same shares) \
         and the correlation of the totals Σλ over updates (1: they rise and fall together). Two runs that \
         differ only in their seed are apart by the noise of a 200-session mean: `pdff reproduce --seeds \
         1..10` measures that floor (section \"Replication over seeds\").\n"
    );
    for a in arms {
        let p = published::e1(&a.arm);
        let labels: Vec<&str> = a.runs.iter().map(|(l, _, _)| l.as_str()).collect();
        let _ = writeln!(s, "### {}\n", a.arm);
        let _ = writeln!(
            s,
            "| statistic | published | authors' code | {} |",
            labels.join(" | ")
        );
        let _ = writeln!(s, "|---|---|---|{}", "---|".repeat(labels.len()));
        let row = |s: &mut String, label: &str, published: String, authors: String, runs: Vec<String>| {
            let _ = writeln!(s, "| {label} | {published} | {authors} | {} |", runs.join(" | "));
        };
        for j in 1..=a.authors.peaks.len() {
            let published = p
                .and_then(|p| p.peaks.iter().find(|q| q.joint == j))
                .map_or("-".into(), |q| format!("{:.2} @ {}", q.value, q.update));
            let runs = a.runs.iter().map(|(_, st, _)| peak(st, j)).collect();
            row(&mut s, &format!("j{j}"), published, peak(&a.authors, j), runs);
        }
        row(
            &mut s,
            "order",
            p.map_or("-".into(), |p| order_string(p.order)),
            order_string(&a.authors.order),
            a.runs.iter().map(|(_, st, _)| order_string(&st.order)).collect(),
        );
        let (lo, hi) = published::E1_TOTAL_PEAK_UPDATES;
        row(
            &mut s,
            "total peak",
            format!("{lo}-{hi}"),
            format!("@ {}", a.authors.total_peak.0),
            a.runs
                .iter()
                .map(|(_, st, _)| format!("@ {}", st.total_peak.0))
                .collect(),
        );
        row(
            &mut s,
            "mean abs Δ of the relative curves to the authors'",
            "-".into(),
            "0".into(),
            a.runs
                .iter()
                .map(|(_, _, d)| format!("{:.3}", d.mean_abs_relative))
                .collect(),
        );
        row(
            &mut s,
            "correlation of Σλ with the authors'",
            "-".into(),
            "1".into(),
            a.runs
                .iter()
                .map(|(_, _, d)| format!("{:.3}", d.total_correlation))
                .collect(),
        );
        s.push('\n');
    }
    s
}

fn spread(x: &Spread, digits: usize) -> String {
    format!(
        "{:.*} [{:.*}-{:.*}]",
        digits, x.mean, digits, x.min, digits, x.max
    )
}

/// "Replication over seeds": per preset and arm every peak as mean [range],
/// the orders, every published claim's fraction of seeds and verdict, and
/// the distance to the authors' code beside the seed-to-seed noise floor.
pub fn replication_markdown(r: &Replication) -> String {
    let mut s = String::new();
    let n = r.seeds.len();
    let seeds: Vec<String> = r.seeds.iter().map(u64::to_string).collect();
    let _ = writeln!(s, "## Replication over seeds\n");
    let _ = writeln!(
        s,
        "The same study with {n} master seeds ({}), every other option equal. Per preset and arm, each \
         joint's relative peak as value and update, mean [smallest-largest] over the seeds; the orders of \
         the peaks with the number of seeds that gave each.\n",
        seeds.join(", ")
    );
    let dofs = r.arms.iter().map(|a| a.peak_values.len()).max().unwrap_or(0);
    let _ = write!(s, "| preset | arm |");
    for j in 1..=dofs {
        let _ = write!(s, " j{j} value | j{j} update |");
    }
    let _ = writeln!(s, " total peak update | orders (seeds) |");
    let _ = writeln!(s, "|---|---|{}---|---|", "---|---|".repeat(dofs));
    for a in &r.arms {
        let _ = write!(s, "| {} | {} |", a.preset, a.arm);
        for j in 0..dofs {
            match (a.peak_values.get(j), a.peak_updates.get(j)) {
                (Some(v), Some(u)) => {
                    let _ = write!(s, " {} | {} |", spread(v, 2), spread(u, 0));
                }
                _ => {
                    let _ = write!(s, " | |");
                }
            }
        }
        let orders: Vec<String> = a
            .orders
            .iter()
            .map(|(o, k)| format!("{} ({k})", order_string(o)))
            .collect();
        let _ = writeln!(
            s,
            " {} | {} |",
            spread(&a.total_peak_update, 0),
            orders.join("; ")
        );
    }
    let _ = writeln!(s, "\n### Which published claims hold\n");
    let _ = writeln!(
        s,
        "A claim is robust where it holds in at least 90% of the seeds, fails where it holds in at most 10%, \
         and is seed-dependent (noise at this study's size) in between.\n"
    );
    let _ = writeln!(s, "| claim | preset | holds in | verdict |");
    let _ = writeln!(s, "|---|---|---|---|");
    for c in &r.claims {
        let _ = writeln!(
            s,
            "| {} | {} | {} of {} seeds ({:.0}%) | {} |",
            c.claim.describe(),
            c.preset.as_deref().unwrap_or("-"),
            c.holds,
            c.seeds,
            100.0 * c.fraction(),
            c.verdict()
        );
    }
    let _ = writeln!(s);
    for verdict in ["robust", "seed-dependent", "fails"] {
        let list: Vec<String> = r
            .claims
            .iter()
            .filter(|c| c.verdict() == verdict)
            .map(claim_label)
            .collect();
        if !list.is_empty() {
            let _ = writeln!(s, "- **{verdict}**: {}.", list.join("; "));
        }
    }
    if !r.authors.is_empty() {
        let _ = writeln!(s, "\n### The authors' code and the noise floor\n");
        let _ = writeln!(
            s,
            "Mean |Δ| of the relative curves from each seed's run to the authors' code, beside the same \
             between every two seeds: where the first lies inside the second, pdff and the authors' code \
             differ no more than two seeds of either do.\n"
        );
        let _ = writeln!(
            s,
            "| preset | arm | to the authors' code | seed to seed | correlation of Σλ with the authors' |"
        );
        let _ = writeln!(s, "|---|---|---|---|---|");
        for a in &r.authors {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                a.preset,
                a.arm,
                spread(&a.to_authors, 3),
                spread(&a.seed_to_seed, 3),
                spread(&a.total_correlation, 3)
            );
        }
    }
    let _ = writeln!(s);
    s
}

fn claim_label(c: &ClaimFraction) -> String {
    match &c.preset {
        Some(p) if c.claim != Claim::InteractionsOrdered => format!("{} ({p})", c.claim.describe()),
        _ => c.claim.describe().to_string(),
    }
}

/// The switches' names, as `--basis-form` etc.
fn switch_name(i: usize) -> &'static str {
    Difference::ALL[i].name()
}

/// "Factorial ablation": the variants ranked, the main effects (with the
/// heat map `figure`), the strongest interactions, and which variant (if
/// any) gives the published human joint-2 peak.
pub fn ablation_markdown(a: &AblationAnalysis, figure: &str, shown: usize) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Factorial ablation of the paper-vs-code differences\n");
    let _ = writeln!(
        s,
        "Every one of the 2^{SWITCHES} = {} combinations of the seven switches where the paper and the 2013 code differ (basis form, comfort, \
         acceleration factor, covariance, bounds, first sample, terminal time: `b c a v n f t` in the \
         variant names, a letter where the variant takes the 2013 code's choice), each a full study of \
         the three arms with the same seeds. The score is the mean of eleven normalised errors against the \
         published numbers (0: all of them; the guide, chapter *What the study shows*): human joints 1-3 value and \
         update, the equidistant arm's largest peak above 0.3, the inverted arm's joint 6 below 0.42 and \
         away from update 50, its other joints above 0.3, the human total's peak outside 20-25.\n",
        a.variants.len()
    );
    let mut ranked: Vec<&crate::analysis::ablation::VariantResult> = a.variants.iter().collect();
    ranked.sort_by(|x, y| x.score.total_cmp(&y.score));
    let _ = writeln!(s, "### The variants ranked\n");
    let _ = writeln!(
        s,
        "| rank | variant | score | human j1 | human j2 | human j3 | equidistant largest | inverted j6 | inverted largest other | human total peak |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    for (rank, v) in ranked.iter().enumerate() {
        let last = v.index == 0 || v.index == a.variants.len() - 1;
        if rank >= shown && !last {
            continue;
        }
        let st = &v.statistics;
        let _ = writeln!(
            s,
            "| {} | `{}`{} | {:.3} | {:.2} @ {} | {:.2} @ {} | {:.2} @ {} | {:.2} | {:.2} @ {} | {:.2} | {} |",
            rank + 1,
            v.name,
            match v.index {
                0 => " (paper)",
                i if i == a.variants.len() - 1 => " (2013 code)",
                _ => "",
            },
            v.score,
            st[0],
            st[1],
            st[2],
            st[3],
            st[4],
            st[5],
            st[6],
            st[7],
            st[8],
            st[9],
            st[10]
        );
    }
    let _ = writeln!(
        s,
        "\nAll {} variants are in `ablation/variants.csv`.\n",
        a.variants.len()
    );
    let _ = writeln!(s, "### Main effects\n");
    let _ = writeln!(
        s,
        "The change of each statistic when a switch goes from the paper's choice to the code's, averaged \
         over the 64 combinations of the other six.\n"
    );
    let _ = write!(s, "| switch | score |");
    for name in STATISTICS {
        let _ = write!(s, " {name} |");
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "|---|---|{}", "---|".repeat(STATISTICS.len()));
    for i in 0..SWITCHES {
        let _ = write!(
            s,
            "| {} | {:+.3} |",
            switch_name(i),
            a.main_effects[STATISTICS.len()][i]
        );
        for (k, name) in STATISTICS.iter().enumerate() {
            let digits = if name.ends_with("update") { 1 } else { 3 };
            let _ = write!(s, " {:+.*} |", digits, a.main_effects[k][i]);
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(s, "\n![main effects]({figure})\n");
    let _ = writeln!(s, "### Strongest two-way interactions\n");
    let _ = writeln!(s, "| on | pair | interaction |");
    let _ = writeln!(s, "|---|---|---|");
    for (on, list) in [
        ("score", &a.score_interactions),
        ("human j2 value", &a.j2_interactions),
    ] {
        for ((x, y), v) in list.iter().take(3) {
            let _ = writeln!(
                s,
                "| {on} | {} x {} | {v:+.3} |",
                switch_name(*x),
                switch_name(*y)
            );
        }
    }
    let _ = writeln!(s, "\n### The published human joint-2 peak (0.42 @ 18)\n");
    let names = |f: &dyn Fn(&crate::analysis::ablation::VariantResult) -> bool| -> Vec<String> {
        a.variants
            .iter()
            .filter(|v| f(v))
            .map(|v| format!("`{}`", v.name))
            .collect()
    };
    let (dv, du) = crate::analysis::ablation::J2_TOLERANCE;
    let within = names(&|v| v.reproduces_human_j2());
    if within.is_empty() {
        let _ = write!(s, "No variant gives it within {dv} and {du} updates.");
    } else {
        let _ = write!(
            s,
            "Variants within {dv} and {du} updates of it: {}.",
            within.join(", ")
        );
    }
    if let Some(v) = a.variants.iter().min_by(|x, y| {
        let d = |v: &crate::analysis::ablation::VariantResult| {
            (v.statistics[2] - 0.42).abs() / 0.42 + (v.statistics[3] - 18.0).abs() / 18.0
        };
        d(x).total_cmp(&d(y))
    }) {
        let _ = write!(
            s,
            " The closest: `{}`, {:.2} @ {} (90% intervals {:.2}-{:.2} @ {}-{}).",
            v.name,
            v.statistics[2],
            v.statistics[3],
            v.human_j2_interval.0[0],
            v.human_j2_interval.0[1],
            v.human_j2_interval.1[0],
            v.human_j2_interval.1[1]
        );
    }
    let inside = names(&|v| v.human_j2_interval_contains_published());
    if !inside.is_empty() {
        let _ = write!(
            s,
            " Variants whose 90% bootstrap intervals contain both 0.42 and update 18 (wide intervals, mostly \
             of variants without the code's eigenvalue bounds, whose few exploding sessions dominate the \
             means): {}.",
            inside.join(", ")
        );
    }
    let _ = writeln!(s, "\n");
    s
}

/// `+0.90 [+0.70, +1.00] (4 freed)`, or `undefined (1 freed)`: a freeing
/// index with its interval.
pub fn index_text(f: &FreeingColumns) -> String {
    let interval = f
        .interval
        .map_or(String::new(), |[a, b]| format!(" [{a:+.2}, {b:+.2}]"));
    if f.index.is_finite() {
        format!("{:+.2}{interval} ({} freed)", f.index, f.freed)
    } else {
        format!("undefined{interval} ({} freed)", f.freed)
    }
}

/// Each joint's freeing update, `never` when it is not freed, joined by
/// `separator` (`3, 14, 27, never` with `", "`).
pub fn freed_joined(f: &FreeingColumns, separator: &str) -> String {
    let at: Vec<String> = f
        .freed_at
        .iter()
        .map(|u| u.map_or("never".to_string(), |u| u.to_string()))
        .collect();
    at.join(separator)
}

/// The interval's ends as table fields (both empty without one).
pub fn interval_fields(f: &FreeingColumns) -> [String; 2] {
    f.interval.map_or([String::new(), String::new()], |[a, b]| {
        [a.to_string(), b.to_string()]
    })
}

/// `share above 1.5 x 1/n for 5 updates in a row`: a freeing rule in words.
pub fn rule_text(rule: FreeingRule) -> String {
    format!(
        "share above {} x 1/n for {} updates in a row",
        rule.margin, rule.hold
    )
}

/// `+0.83`, or `undefined` for NaN.
pub fn signed_or_undefined(v: f64) -> String {
    if v.is_finite() {
        format!("{v:+.2}")
    } else {
        "undefined".to_string()
    }
}

/// "Morphology sweep": the family's arms and the paper's, their index,
/// and the figure.
pub fn sweep_markdown(rows: &[SweepRow], about: &str, rule: &str, figure: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "## Morphology sweep: where does PDFF emerge?\n");
    let _ = writeln!(
        s,
        "Six-link arms with lengths proportional to r^i (shoulder first, total length 1): r < 1 puts the \
         long links proximally (the human arm is r = 0.58 in the geometric mean), r = 1 is the equidistant \
         arm, r > 1 the inverted ones (the inverted human arm: r = 1.72). {about} The proximodistal \
         index is Spearman's rank correlation of joint number and the update of its relative peak, over the \
         joints freed at all (peak after update 1): +1 when the joints are freed from the shoulder out, -1 \
         from the hand in.\n"
    );
    let _ = writeln!(
        s,
        "Beside it, the freeing measure ({rule}): the update at which each joint is freed, and the freeing \
         index, the same rank correlation over the joints it frees, with its 90 % bootstrap interval over \
         sessions; a bump of the share that stays under the threshold does not count. The last column is \
         Spearman's rank correlation of E2's sensitivity at the start posture and how early each joint is \
         freed (never-freed joints tie last): +1 when the joints that move the hand most are freed first.\n"
    );
    let _ = writeln!(
        s,
        "| arm | r | link lengths | peak index | freed by peak | shoulder peak | peak order | freed at (j1 ... j6) | freeing index | sensitivity vs freeing |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    for r in rows {
        let lengths: Vec<String> = r.lengths.iter().map(|l| format!("{l:.3}")).collect();
        let _ = writeln!(
            s,
            "| {}{} | {:.2} | {} | {:+.2} | {} | {:.2} | {} | {} | {} | {} |",
            r.arm,
            if r.paper_arm { " (paper)" } else { "" },
            r.ratio,
            lengths.join(", "),
            r.rank_correlation,
            r.freed,
            r.shoulder_peak,
            order_string(&r.order),
            freed_joined(&r.freeing, ", "),
            index_text(&r.freeing),
            signed_or_undefined(r.sensitivity_correlation),
        );
    }
    let _ = writeln!(s, "\n![sweep]({figure})\n");
    s
}
