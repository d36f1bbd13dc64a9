//! The live stream of a front end: one type in every build, so that a
//! program has one code path with or without the `rerun` feature.

use std::path::Path;
use std::time::Duration;

use crate::error::Error;
use crate::learn::Cost;
use crate::model::Morphology;
#[cfg(feature = "rerun")]
use crate::observer::rerun;
use crate::observer::sink::{Delivery, RerunSink, StreamError};
use crate::optim::Observer;
#[cfg(feature = "rerun")]
use crate::study::Job;
use crate::study::{PresetRun, Session};

/// A live stream, whatever the build: with the `rerun` feature it wraps a
/// [`rerun::Stream`]; without it, it cannot exist and [`Live::open`] refuses
/// every sink but [`RerunSink::Off`].
///
/// ```no_run
/// use std::path::Path;
/// use pdff::observer::{Delivery, Live, RerunSink};
/// use pdff::prelude::*;
///
/// let morphology = Morphology::from_file("urdf/human.urdf")?;
/// let session = Session::new(&morphology, [0.0, 0.85], SessionConfig::default(), 1)?;
/// let live = Live::open(&RerunSink::Spawn, "human", Path::new("human.rrd"))?;
/// let mut observers = Vec::new();
/// if let Some(live) = &live {
///     live.show_session(&session, "", "human")?;
///     observers.push(live.session_observer(&session, "")?);
/// }
/// let mut refs: Vec<&mut dyn Observer<Cost>> = observers.iter_mut().map(|o| &mut **o as _).collect();
/// let record = session.run(&mut refs)?;
/// drop(refs);
/// drop(observers);
/// println!("reach error {:.4}", record.final_error); // results first, then the stream
/// if let Some(live) = live {
///     if let Delivery::Fallback { file, why } = live.finish()? {
///         eprintln!("{why}: the recording is in {}", file.display());
///     }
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
    /// Opens `sink` for a recording called `name` (`None` for off). A
    /// recording that cannot go to a viewer goes to `fallback`: at once for
    /// [`RerunSink::Spawn`] without a viewer or a display ([`Live::notice`]
    /// says so), at [`Live::finish`] for a viewer that did not take it.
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

    /// How long [`Live::finish`] waits for a viewer to connect and take the
    /// recording (default 5 s).
    pub fn with_timeout(self, timeout: Duration) -> Self {
        #[cfg(feature = "rerun")]
        return Live {
            stream: self.stream.with_timeout(timeout),
        };
        #[cfg(not(feature = "rerun"))]
        match (self.never, timeout).0 {}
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

    /// The viewer's URL, if the stream goes to a viewer.
    pub fn url(&self) -> Option<&str> {
        #[cfg(feature = "rerun")]
        return self.stream.url();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }

    /// The file the recording goes to if a viewer does not take it.
    pub fn fallback(&self) -> &Path {
        #[cfg(feature = "rerun")]
        return self.stream.fallback();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }

    /// How long [`Live::finish`] waits for a viewer.
    pub fn timeout(&self) -> Duration {
        #[cfg(feature = "rerun")]
        return self.stream.timeout();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }

    /// What of `morphology`'s URDF shapes the viewer cannot draw (meshes
    /// not found or of a kind rerun cannot read), one line each.
    pub fn shape_notes(&self, morphology: &Morphology) -> Vec<String> {
        #[cfg(feature = "rerun")]
        return rerun::shape_notes(morphology);
        #[cfg(not(feature = "rerun"))]
        match (self.never, morphology).0 {}
    }

    /// Logs a free motion of `morphology` that felt `gravity` (plane frame,
    /// m/s²), with its layout, in a tab called `title` ([`crate::sim::simulate`]).
    pub fn show_motion(
        &self,
        title: &str,
        morphology: &Morphology,
        motion: &crate::sim::Motion,
        gravity: [f64; 2],
    ) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return rerun::log_motion(self.stream.recording(), title, morphology, motion, gravity);
        #[cfg(not(feature = "rerun"))]
        match (self.never, title, morphology, motion, gravity).0 {}
    }

    /// Lays the viewer out for `session`, logged under `prefix`, in a tab called `title`.
    pub fn show_session(&self, session: &Session<'_>, prefix: &str, title: &str) -> Result<(), StreamError> {
        #[cfg(feature = "rerun")]
        return self
            .stream
            .send_layout(&rerun::session_layout(title, prefix, view_radius(session)));
        #[cfg(not(feature = "rerun"))]
        match (self.never, session, prefix, title).0 {}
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

    /// Streams a finished study: per preset and arm, a tab of the study's
    /// aggregated curves (`PRESET/ARM/study/...`) and a tab of one session
    /// (`pick` = `[target, session]`, 1-based) learning
    /// (`PRESET/ARM/session/...`). `arms` are the study's arms, in its order.
    pub fn stream_study(
        &self,
        runs: &[PresetRun],
        arms: &[(String, Morphology)],
        pick: [usize; 2],
    ) -> Result<(), Error> {
        #[cfg(feature = "rerun")]
        {
            let [t, s] = pick;
            let job = Job {
                target_index: t.saturating_sub(1),
                session: s.saturating_sub(1),
            };
            // The layout first, so that a viewer arranges the data as it comes.
            let mut tabs = Vec::new();
            let mut work = Vec::new();
            for run in runs {
                for ((name, morphology), study) in arms.iter().zip(&run.studies) {
                    let prefix = format!("{}/{name}", run.label);
                    let session = run.config.session(morphology, name, job)?;
                    let [x, y] = session.task().target;
                    tabs.push(rerun::study_part(&rerun::StudyTab {
                        title: format!(
                            "{} {name}: study of {} sessions",
                            run.label, study.summary.sessions
                        ),
                        prefix: format!("{prefix}/study"),
                        joints: morphology.joints.iter().map(|j| j.name.clone()).collect(),
                    }));
                    tabs.push(rerun::session_part(
                        &format!(
                            "{} {name}: session {t},{s}, target ({}, {})",
                            run.label,
                            short(x),
                            short(y)
                        ),
                        &format!("{prefix}/session"),
                        view_radius(&session),
                    ));
                    work.push((prefix, morphology, study, session));
                }
            }
            self.stream.send_layout(&rerun::tabs_layout(tabs))?;
            for (prefix, morphology, study, session) in &work {
                let policy = session.policy();
                let period = rerun::movement_period(policy.time(policy.n_steps().saturating_sub(1)));
                rerun::log_summary(
                    self.stream.recording(),
                    &format!("{prefix}/study"),
                    &study.summary,
                    morphology,
                    period,
                )?;
                let mut observer = self.session_observer(session, &format!("{prefix}/session"))?;
                session.run(&mut [&mut *observer])?;
            }
            Ok(())
        }
        #[cfg(not(feature = "rerun"))]
        match (self.never, runs, arms, pick).0 {}
    }

    /// Delivers everything, waiting at most [`Live::timeout`] for a viewer;
    /// where it went. A viewer that did not take the whole recording gets
    /// it as the fallback file instead ([`Delivery::Fallback`]); an error
    /// only when even that file cannot be written.
    pub fn finish(self) -> Result<Delivery, StreamError> {
        #[cfg(feature = "rerun")]
        return self.stream.finish();
        #[cfg(not(feature = "rerun"))]
        match self.never {}
    }
}

/// A coordinate for a title: at most six decimals (0.2, not 0.19999999999999998).
#[cfg(feature = "rerun")]
fn short(x: f64) -> String {
    format!("{}", crate::output::rounded(x, 6))
}

/// The radius the arm's view must show: the reach, or the target if it is
/// farther.
#[cfg(feature = "rerun")]
fn view_radius(session: &Session<'_>) -> f64 {
    let [x, y] = session.task().target;
    session.morphology().total_length().max(x.hypot(y))
}
