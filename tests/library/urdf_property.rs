//! The URDF loader under attack: thousands of seeded mutations of the
//! shipped arms (byte flips, deletions, duplications, attribute values
//! swapped for NaN, infinities, huge, tiny and negative numbers, removed
//! elements, changed joint types and link references) and random strings.
//! The loader must never panic; it returns a typed error or a morphology
//! that obeys every invariant and becomes an arm.

use std::panic::{AssertUnwindSafe, catch_unwind};

use pdff::model::Morphology;
use pdff::sim::Arm;
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};

const INPUTS: usize = 6000;

const VALUES: [&str; 24] = [
    "NaN",
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e300 1e300 1e300",
    "1e-320",
    "-1",
    "0",
    "-0",
    "",
    "abc",
    "0 0",
    "1 2 3 4",
    "nan nan nan",
    "inf 0 0",
    "-0.5 0 0",
    "0 0 0",
    "0 0 -1",
    "1 0 0",
    "3.4e38",
    "1e999",
    "0x10",
];

const TYPES: [&str; 9] = [
    "revolute",
    "continuous",
    "fixed",
    "prismatic",
    "floating",
    "planar",
    "spherical",
    "",
    "hinge",
];

const TOKENS: [&str; 16] = [
    "<robot name=\"r\">",
    "</robot>",
    "<link name=\"a\">",
    "</link>",
    "<link name=\"b\"/>",
    "<joint name=\"j\" type=\"revolute\">",
    "</joint>",
    "<parent link=\"a\"/>",
    "<child link=\"b\"/>",
    "<origin xyz=\"0.3 0 0\"/>",
    "<axis xyz=\"0 0 1\"/>",
    "<limit lower=\"-1\" upper=\"1\"/>",
    "<inertial><mass value=\"1\"/></inertial>",
    "\"",
    "<",
    ">",
];

/// Byte offsets where attribute values start and end (`="` ... `"`).
fn attribute_values(s: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(i) = s[from..].find("=\"") {
        let start = from + i + 2;
        match s[start..].find('"') {
            Some(j) => {
                out.push((start, start + j));
                from = start + j + 1;
            }
            None => break,
        }
    }
    out
}

/// Start and end of a random element (from `<name` to its `/>` or `</name>`).
fn random_element(s: &str, rng: &mut Xoshiro256PlusPlus) -> Option<(usize, usize)> {
    let starts: Vec<usize> = s
        .match_indices('<')
        .map(|(i, _)| i)
        .filter(|&i| s[i + 1..].starts_with(|c: char| c.is_ascii_alphabetic()))
        .collect();
    if starts.is_empty() {
        return None;
    }
    let start = starts[rng.random_range(0..starts.len())];
    let name: String = s[start + 1..]
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    let open_end = start + s[start..].find('>')?;
    if s[..open_end].ends_with('/') {
        return Some((start, open_end + 1));
    }
    let close = format!("</{name}>");
    let end = open_end + s[open_end..].find(&close)? + close.len();
    Some((start, end))
}

/// The previous char boundary at or before `i`.
fn boundary(s: &str, mut i: usize) -> usize {
    i = i.min(s.len());
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// One mutation of `s`.
fn mutate(s: &mut String, rng: &mut Xoshiro256PlusPlus, links: &[String]) {
    if s.is_empty() {
        s.push_str(TOKENS[rng.random_range(0..TOKENS.len())]);
        return;
    }
    match rng.random_range(0..8u32) {
        0 => {
            // Flip one byte (the result is read back as UTF-8, lossily).
            let mut bytes = std::mem::take(s).into_bytes();
            let i = rng.random_range(0..bytes.len());
            bytes[i] ^= 1 << rng.random_range(0..8u32);
            *s = String::from_utf8_lossy(&bytes).into_owned();
        }
        1 => {
            let a = boundary(s, rng.random_range(0..s.len()));
            let b = boundary(s, a + rng.random_range(1..80));
            s.replace_range(a..b, "");
        }
        2 => {
            let a = boundary(s, rng.random_range(0..s.len()));
            let b = boundary(s, a + rng.random_range(1..400));
            let copy = s[a..b].to_string();
            let at = boundary(s, rng.random_range(0..=s.len()));
            s.insert_str(at, &copy);
        }
        3 | 4 => {
            let values = attribute_values(s);
            if let Some(&(a, b)) = values.get(rng.random_range(0..values.len().max(1))) {
                let v = if rng.random_bool(0.8) {
                    VALUES[rng.random_range(0..VALUES.len())].to_string()
                } else {
                    let x: f64 = rng.random_range(-1.0..1.0);
                    format!("{} {} {}", x * 10f64.powi(rng.random_range(-320..310)), x, -x)
                };
                s.replace_range(a..b, &v);
            }
        }
        5 => {
            if let Some((a, b)) = random_element(s, rng) {
                if rng.random_bool(0.7) {
                    s.replace_range(a..b, "");
                } else {
                    let copy = s[a..b].to_string();
                    s.insert_str(b, &copy);
                }
            }
        }
        6 => {
            let types: Vec<usize> = s.match_indices("type=\"").map(|(i, _)| i + 6).collect();
            if let Some(&a) = types.get(rng.random_range(0..types.len().max(1)))
                && let Some(len) = s[a..].find('"')
            {
                s.replace_range(a..a + len, TYPES[rng.random_range(0..TYPES.len())]);
            }
        }
        _ => {
            let refs: Vec<usize> = s.match_indices("link=\"").map(|(i, _)| i + 6).collect();
            if let Some(&a) = refs.get(rng.random_range(0..refs.len().max(1)))
                && let Some(len) = s[a..].find('"')
            {
                let name = if rng.random_bool(0.8) && !links.is_empty() {
                    links[rng.random_range(0..links.len())].clone()
                } else {
                    "nowhere".to_string()
                };
                s.replace_range(a..a + len, &name);
            }
        }
    }
}

fn random_text(rng: &mut Xoshiro256PlusPlus) -> String {
    let mut s = String::new();
    let n = rng.random_range(0..40);
    for _ in 0..n {
        match rng.random_range(0..3u32) {
            0 => s.push_str(TOKENS[rng.random_range(0..TOKENS.len())]),
            1 => s.push_str(VALUES[rng.random_range(0..VALUES.len())]),
            _ => s.push(char::from_u32(rng.random_range(0..0x800)).unwrap_or('?')),
        }
    }
    s
}

/// Every invariant of an accepted morphology, checked independently of
/// `Morphology::validate`, and that it becomes an arm with a finite hand.
fn check_accepted(m: &Morphology) -> Result<(), String> {
    let fin = |v: f64| v.is_finite();
    if m.dofs() == 0 || m.links().len() != m.dofs() {
        return Err(format!("{} joints, {} links", m.dofs(), m.links().len()));
    }
    for l in m.links() {
        if !(fin(l.length) && l.length > 0.0) {
            return Err(format!("link {} length {}", l.name, l.length));
        }
        if !(fin(l.mass) && l.mass >= 0.0 && fin(l.inertia) && l.inertia >= 0.0) {
            return Err(format!("link {} mass {} inertia {}", l.name, l.mass, l.inertia));
        }
        if !(fin(l.rest_angle) && l.com.iter().all(|&c| fin(c))) {
            return Err(format!(
                "link {} rest angle {} com {:?}",
                l.name, l.rest_angle, l.com
            ));
        }
        if l.collision_radius.is_some_and(|r| !(fin(r) && r > 0.0)) {
            return Err(format!("link {} radius {:?}", l.name, l.collision_radius));
        }
    }
    if !fin(m.total_length()) {
        return Err(format!("total length {}", m.total_length()));
    }
    for j in m.joints() {
        let limits = if j.continuous {
            j.lower == f64::NEG_INFINITY && j.upper == f64::INFINITY
        } else {
            fin(j.lower) && fin(j.upper) && j.lower < j.upper
        };
        let rest = [j.effort, j.velocity, j.damping, j.friction];
        if !limits || !rest.iter().all(|&v| fin(v) && v >= 0.0) || j.sign.abs() != 1.0 {
            return Err(format!("joint {j:?}"));
        }
    }
    let n = m.normal();
    if ((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() - 1.0).abs() > 1e-9 {
        return Err(format!("normal {n:?}"));
    }
    // Editing nothing re-checks every invariant of the loaded arm.
    m.with_joint(0, |_| ()).map_err(|e| format!("validate: {e}"))?;
    let arm = Arm::new(m).map_err(|e| format!("Arm::new: {e}"))?;
    let q: Vec<f64> = (0..m.dofs()).map(|i| 0.1 * i as f64).collect();
    let tip = arm.end_effector(&q).map_err(|e| format!("end effector: {e}"))?;
    let analytic = m
        .end_effector(&q)
        .map_err(|e| format!("analytic end effector: {e}"))?;
    if !tip.iter().chain(&analytic).all(|&x| fin(x)) {
        return Err(format!("end effector {tip:?} / {analytic:?}"));
    }
    Ok(())
}

#[test]
fn mutated_and_random_urdfs_never_panic_and_accepted_ones_are_valid() {
    let bases: Vec<String> = crate::common::shipped_urdfs()
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .chain([crate::common::robot(&crate::common::two_link_elements())])
        .collect();
    let names: Vec<Vec<String>> = bases
        .iter()
        .map(|b| {
            b.match_indices("<link name=\"")
                .filter_map(|(i, _)| b[i + 12..].split('"').next().map(String::from))
                .collect()
        })
        .collect();
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
    let (mut accepted, mut refused) = (0usize, 0usize);
    let mut kinds = std::collections::BTreeMap::<String, usize>::new();
    // Panics are caught to name the input; keep their messages off stderr.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let mut failures = Vec::new();
    for case in 0..INPUTS {
        let text = if case % 10 == 9 {
            random_text(&mut rng)
        } else {
            let b = rng.random_range(0..bases.len());
            let mut s = bases[b].clone();
            for _ in 0..rng.random_range(1..5) {
                mutate(&mut s, &mut rng, &names[b]);
            }
            s
        };
        match catch_unwind(AssertUnwindSafe(|| {
            Morphology::from_urdf_str(&text).map(|m| check_accepted(&m))
        })) {
            Ok(Ok(Ok(()))) => accepted += 1,
            Ok(Ok(Err(why))) => failures.push(format!("case {case}: accepted but invalid: {why}\n{text}")),
            Ok(Err(e)) => {
                refused += 1;
                let kind = format!("{e:?}");
                *kinds
                    .entry(kind.split([' ', '{', '(']).next().unwrap_or("").into())
                    .or_default() += 1;
            }
            Err(_) => failures.push(format!("case {case}: panicked on\n{text}")),
        }
    }
    std::panic::set_hook(hook);
    assert!(
        failures.is_empty(),
        "{} failures, the first: {}",
        failures.len(),
        failures[0]
    );
    assert_eq!(accepted + refused, INPUTS);
    // The mutations reach both sides and many kinds of error.
    assert!(accepted > INPUTS / 20, "{accepted} accepted, {kinds:?}");
    assert!(kinds.len() >= 8, "{kinds:?}");
    eprintln!("{accepted} accepted, {refused} refused: {kinds:?}");
}

#[test]
fn deeply_nested_documents_are_refused_quickly() {
    let text = format!(
        "<robot name=\"r\"><link name=\"a\">{}{}</link></robot>",
        "<foo>".repeat(100_000),
        "</foo>".repeat(100_000)
    );
    let e = Morphology::from_urdf_str(&text).unwrap_err();
    assert!(e.to_string().contains("levels deep"), "{e}");
}
