//! Parameters out of range, and how each door spells a parameter's name
//! (see the [module docs](crate::error)).

/// A parameter outside its allowed range (policy, task, optimizer, session).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid {} = {value}: {why}", parameter_name(.name))]
pub struct ParameterError {
    /// The parameter's name, snake_case (`updates`, `lambda_init`): the
    /// library's, which each door spells its own way (see the [module
    /// docs](crate::error)).
    pub name: &'static str,
    /// The offending value, formatted.
    pub value: String,
    /// What a valid value looks like.
    pub why: &'static str,
}

impl ParameterError {
    /// Builds the error for parameter `name` with value `value`.
    pub fn new(name: &'static str, value: impl std::fmt::Display, why: &'static str) -> Self {
        Self {
            name,
            value: value.to_string(),
            why,
        }
    }
}

/// The parameters the library's messages name, each in backticks (see the
/// [module docs](crate::error)): [`spell_parameters`] rewrites these and nothing
/// else, so that backticks in the text of another crate's error (serde's
/// `` missing field `name` ``) stay as they are.
pub const PARAMETERS: &[&str] = &[
    // Loading an arm.
    "urdf",
    "joints",
    "lock",
    "tip",
    "max_urdf_bytes",
    "max_mesh_bytes",
    "package_path",
    // A study's folder, its shards and the live stream.
    "out",
    "force",
    "resume",
    "shard",
    "threads",
    "rerun",
    "rerun_session",
    "rerun_timeout",
    // What a study runs.
    "arms",
    "preset",
    "seeds",
    "sessions",
    "targets",
    "target",
    "target_frame",
    "draws",
    "ablation",
    "sweep",
    "map",
    "timings",
    "ratios",
    "ratio",
    "margin",
    "lengths",
    // A session and its optimizer.
    "optimizer",
    "updates",
    "samples",
    "sigma",
    "lambda_init",
    "weighting",
    "covariance",
    "elites",
    "lambda_min",
    "lambda_max",
    "relative_floor",
    "resamples",
    "policy",
    "h",
    "n_basis",
    "width",
    "duration",
    "horizon",
    "centres",
    "length_scale",
    "dt",
    "hold",
    "release",
    "terminal",
    "switch",
    "joint_weights",
    "kinematics",
    "switches",
    // Dynamic mode.
    "mode",
    "controller",
    "kp",
    "kd",
    "ct_feedback",
    "feedback",
    "gravity",
    "gravity_compensation",
    "substeps",
    "solver_iterations",
    "obstacle_file",
    "obstacles",
    "collision_weight",
    "perturbation",
    "seconds",
    "torques",
];

/// `text` with every parameter it names (one of [`PARAMETERS`] in
/// backticks, see the [module docs](crate::error)) that `spelling` has a spelling
/// for written that way; other parameters, and any other text in
/// backticks, stay as they are. How a door (the command line, Python)
/// turns the library's messages into its own words:
///
/// ```
/// use pdff::error::spell_parameters;
///
/// let flag = |name: &str| (name != "max_urdf_bytes").then(|| format!("--{}", name.replace('_', "-")));
/// assert_eq!(
///     spell_parameters("choose the tip link with `tip`, or run `make all`", flag),
///     "choose the tip link with --tip, or run `make all`"
/// );
/// assert_eq!(spell_parameters("raise `max_urdf_bytes`", flag), "raise `max_urdf_bytes`");
/// assert_eq!(spell_parameters("missing field `name`", flag), "missing field `name`");
/// ```
pub fn spell_parameters(text: &str, spelling: impl Fn(&str) -> Option<String>) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('`') {
        out.push_str(&rest[..open]);
        let inside = &rest[open + 1..];
        let Some(close) = inside.find('`') else {
            out.push_str(&rest[open..]);
            return out;
        };
        let quoted = &inside[..close];
        let spelled = if PARAMETERS.contains(&quoted) {
            spelling(quoted)
        } else {
            None
        };
        match spelled {
            Some(spelled) => out.push_str(&spelled),
            None => out.push_str(&rest[open..open + close + 2]),
        }
        rest = &inside[close + 1..];
    }
    out.push_str(rest);
    out
}

/// A parameter's name as messages write it: in backticks when it is one of
/// [`PARAMETERS`] (so that a door spells it its own way), else as it is
/// (`joint angles`, `q`).
fn parameter_name(name: &str) -> String {
    if PARAMETERS.contains(&name) {
        format!("`{name}`")
    } else {
        name.to_string()
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ParameterError::new(name, value, "must be a finite number > 0"))
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ParameterError::new(name, value, "must be a finite number >= 0"))
    }
}

/// A slice of `got` values where the arm's `n` joints need one each.
pub(crate) fn one_per_joint(what: &'static str, got: usize, n: usize) -> Result<(), ParameterError> {
    if got == n {
        Ok(())
    } else {
        Err(ParameterError::new(
            what,
            format!("{got} values for {n} joints"),
            "give one per joint of the arm",
        ))
    }
}
