//! What a study runs: the sessions' configuration, the targets, how many
//! sessions per target, the master seed.

use crate::error::ParameterError;
use crate::learn::paper_targets;
use crate::study::session::SessionConfig;

/// What a study runs, for every arm.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[non_exhaustive]
pub struct StudyConfig {
    /// The configuration of every session.
    pub session: SessionConfig,
    /// Targets in units of the reach, placed in each arm's task frame
    /// ([`TaskFrame`](crate::learn::TaskFrame)).
    /// Default: the paper's 20.
    pub targets: Vec<[f64; 2]>,
    /// Sessions per target (paper: 10).
    pub sessions_per_target: usize,
    /// The master seed.
    pub seed: u64,
}

impl Default for StudyConfig {
    fn default() -> Self {
        Self {
            session: SessionConfig::default(),
            targets: paper_targets(),
            sessions_per_target: DEFAULT_SESSIONS_PER_TARGET,
            seed: 1,
        }
    }
}

impl StudyConfig {
    /// A study of `session` over `targets` (in units of the reach, in each
    /// arm's task frame: [`TaskFrame`](crate::learn::TaskFrame)), `sessions_per_target`
    /// sessions each, seeded by `seed`.
    pub fn new(
        session: SessionConfig,
        targets: Vec<[f64; 2]>,
        sessions_per_target: usize,
        seed: u64,
    ) -> Self {
        Self {
            session,
            targets,
            sessions_per_target,
            seed,
        }
    }

    /// Checks the session configuration, that the targets are finite, that
    /// there is at least one target and one session per target, and that the
    /// study holds at most 10 million session-updates (targets x sessions x
    /// updates, per arm: the study keeps every lambda curve in memory).
    pub fn validate(&self) -> Result<(), ParameterError> {
        if self.targets.is_empty() || self.sessions_per_target == 0 {
            return Err(ParameterError::new(
                "sessions",
                format!(
                    "{} targets x {} sessions",
                    self.targets.len(),
                    self.sessions_per_target
                ),
                "a study needs at least one target and one session per target",
            ));
        }
        let size = self
            .targets
            .len()
            .saturating_mul(self.sessions_per_target)
            .saturating_mul(self.session.updates);
        if size > MAX_SESSION_UPDATES {
            return Err(ParameterError::new(
                "sessions",
                format!(
                    "{} targets x {} sessions x {} updates",
                    self.targets.len(),
                    self.sessions_per_target,
                    self.session.updates
                ),
                "a study may hold at most 10 million session-updates per arm (targets x sessions x updates): it keeps every lambda curve in memory",
            ));
        }
        if let Some(t) = self.targets.iter().find(|t| !t.iter().all(|v| v.is_finite())) {
            return Err(ParameterError::new(
                "target",
                format!("{t:?}"),
                "both coordinates must be finite numbers",
            ));
        }
        self.session.validate()
    }
}

/// Sessions per target in the paper.
pub const DEFAULT_SESSIONS_PER_TARGET: usize = 10;

/// The most session-updates (targets x sessions x updates) one arm's study may hold.
pub(crate) const MAX_SESSION_UPDATES: usize = 10_000_000;
