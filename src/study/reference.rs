//! The authors' own code's results, as data: the mean exploration curves of
//! Stulp & Oudeyer's 2013 Matlab code run in GNU Octave 7.3 (200 sessions
//! per arm; how they were made: `reference/authors-code-octave/README.md`).
//! Like the published numbers, these are facts to compare with, never to
//! tune to.

/// One arm's mean curves from the authors' code.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct AuthorsCurves {
    /// The arm's short name (`human`, `equidistant`, `inverted_human`).
    pub arm: &'static str,
    /// Sessions averaged (20 targets x 10).
    pub sessions: usize,
    /// `mean_lambda[u][m]`: `lambda_m` averaged over the sessions, before
    /// update `u + 1`, joint 1 (proximal) first.
    pub mean_lambda: Vec<Vec<f64>>,
}

/// The files, as shipped in `reference/authors-code-octave/`.
const FILES: [(&str, &str); 3] = [
    (
        "human",
        include_str!("../../reference/authors-code-octave/human.mean"),
    ),
    (
        "equidistant",
        include_str!("../../reference/authors-code-octave/equidistant.mean"),
    ),
    (
        "inverted_human",
        include_str!("../../reference/authors-code-octave/inverted.mean"),
    ),
];

/// The authors' code's mean curves of a paper arm, by short name; `None`
/// for an arm the authors' run did not include.
pub fn authors_code(arm: &str) -> Option<AuthorsCurves> {
    let (name, text) = FILES.iter().find(|(n, _)| *n == arm)?;
    let mean_lambda: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(str::parse)
                .collect::<Result<Vec<f64>, _>>()
        })
        .collect::<Result<_, _>>()
        .ok()?;
    Some(AuthorsCurves {
        arm: name,
        sessions: 200,
        mean_lambda,
    })
}

/// How the authors' run was made, in one line for reports.
pub const PROVENANCE: &str = "Stulp & Oudeyer's 2013 Matlab code (branch proximodistalmaturation of \
dmp_bbo_matlab_deprecated, head 080a357) run unchanged in GNU Octave 7.3, 20 targets x 10 sessions \
x 100 updates per arm, one seed per arm";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_paper_arm_has_100_updates_of_6_joints_starting_at_lambda_init() {
        for arm in ["human", "equidistant", "inverted_human"] {
            let c = authors_code(arm).unwrap();
            assert_eq!(c.mean_lambda.len(), 100, "{arm}");
            assert!(c.mean_lambda.iter().all(|l| l.len() == 6), "{arm}");
            assert!(c.mean_lambda[0].iter().all(|&l| l == 0.05), "{arm}");
        }
        assert!(authors_code("three_link").is_none());
    }
}
