//! The live stream of a front end: one type in every build, so that a
//! program has one code path with or without the `rerun` feature.

use std::path::Path;

use crate::error::{Error, ObserverError};
use crate::learn::Cost;
use crate::model::Morphology;
#[cfg(feature = "rerun")]
use crate::observer::rerun;
use crate::observer::sink::{RerunSink, StreamError};
use crate::optim::Observer;
use crate::study::{ArmSummary, Job, PresetRun, Session, job_session};

/// A live stream, whatever the build: with the `rerun` feature it wraps a
/// [`rerun::Stream`]; without it, it cannot exist and [`Live::open`] refuses
/// every sink but [`RerunSink::Off`].
///
/// ```no_run
/// use std::path::Path;
/// use pdff::observer::{Live, RerunSink};
/// use pdff::prelude::*;
///
/// let morphology = Morphology::from_file("urdf/human.urdf")?;
/// let session = Session::new(&morphology, [0.0, 0.85], SessionConfig::default(), 1)?;
/// let live = Live::open(&RerunSink::Spawn, "human", Path::new("human.rrd"))?;
/// let mut observers = Vec::new();
/// if let Some(live) = &live {
///     live.show_sessions(&[String::new()])?;
///     observers.push(live.session_observer(&session, "")?);
/// }
/// let mut refs: Vec<&mut dyn Observer<Cost>> = observers.iter_mut().map(|o| &mut **o as _).collect();
/// session.run(&mut refs)?;
/// if let Some(live) = live {
///     live.finish()?;
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct Live {
    #[cfg(feature = "rerun")]
    stream: rerun::Stream,
    #[cfg(not(feature = "rerun"))]
    never: std::convert::Infallible,
}

impl Live {
    /// Opens `sink` for a recording called `name` (`None` for off). With
    /// [`RerunSink::Spawn`] and no matching viewer, the stream goes to
    /// `fallback` and [`Live::notice`] says how to view it.
    pub fn open(sink: &RerunSink, name: &str, fallback: &Path) -> Result<Option<Live>, StreamError> {
        #[cfg(feature = "rerun")]
        {
            Ok(rerun::Stream::open(sink, name, fallback)?.map(|stream| Live { stream }))
        }
        #[cfg(not(feature = "rerun"))]
        {
            let _ = (name, fallback);
            match sink {
                RerunSink::Off => Ok(None),
                other => Err(StreamError::NotBuilt(other.to_string())),
            }
        }
    }

    /// What the user should know about where the stream went, if anything.
    pub fn notice(&self) -> Option<&str> {
        #[cfg(feature = "rerun")]
        return self.stream.notice();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }

    /// The `.rrd` file being written, if the stream goes to a file.
    pub fn file(&self) -> Option<&Path> {
        #[cfg(feature = "rerun")]
        return self.stream.file();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }

    /// Lays the viewer out for sessions logged under `prefixes`.
    pub fn show_sessions(&self, prefixes: &[String]) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return self.stream.send_blueprint(rerun::session_blueprint(prefixes));
        #[cfg(not(feature = "rerun"))]
        match (self.never, prefixes).0 {}
    }

    /// Lays the viewer out for a study: one tab per `(study prefix, session prefix)`.
    pub fn show_study(&self, pairs: &[(String, String)]) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return self.stream.send_blueprint(rerun::study_blueprint(pairs));
        #[cfg(not(feature = "rerun"))]
        match (self.never, pairs).0 {}
    }

    /// An observer that logs `session` under `prefix`.
    pub fn session_observer<'a>(
        &self,
        session: &'a Session<'_>,
        prefix: &str,
    ) -> Result<Box<dyn Observer<Cost> + 'a>, Error> {
        #[cfg(feature = "rerun")]
        return Ok(Box::new(rerun::RerunObserver::new(
            self.stream.recording(),
            session,
            prefix,
        )?));
        #[cfg(not(feature = "rerun"))]
        match (self.never, session, prefix).0 {}
    }

    /// Streams a finished study: per preset and arm, the aggregated curves
    /// and one session (`pick` = `[target, session]`, 1-based) learning
    /// live, one tab each. `arms` are the study's arms, in its order.
    pub fn stream_study(
        &self,
        runs: &[PresetRun],
        arms: &[(String, Morphology)],
        pick: [usize; 2],
    ) -> Result<(), Error> {
        let mut tabs = Vec::new();
        let [t, s] = pick;
        for run in runs {
            for ((name, morphology), study) in arms.iter().zip(&run.studies) {
                let prefix = format!("{}/{name}", run.label);
                let study_prefix = format!("{prefix}/study");
                let session_prefix = format!("{prefix}/session");
                self.log_summary(&study_prefix, &study.summary)
                    .map_err(ObserverError::new)?;
                let job = Job {
                    target_index: t.saturating_sub(1),
                    session: s.saturating_sub(1),
                };
                let session = job_session(morphology, name, &run.config, job)?;
                let mut observer = self.session_observer(&session, &session_prefix)?;
                session.run(&mut [&mut *observer])?;
                tabs.push((study_prefix, session_prefix));
            }
        }
        self.show_study(&tabs).map_err(ObserverError::new)?;
        Ok(())
    }

    /// Logs a study's aggregated exploration curves under `prefix`.
    pub fn log_summary(&self, prefix: &str, summary: &ArmSummary) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return rerun::log_summary(self.stream.recording(), prefix, summary);
        #[cfg(not(feature = "rerun"))]
        match (self.never, prefix, summary).0 {}
    }

    /// Delivers everything (a file is complete afterwards).
    pub fn finish(self) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return self.stream.finish();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }
}
