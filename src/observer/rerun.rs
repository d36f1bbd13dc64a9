//! Streaming a session to the rerun viewer.
//!
//! [`Stream::open`] turns a [`RerunSink`] into a recording stream (spawning
//! the viewer, connecting to one, or writing an `.rrd` file) and sends a
//! blueprint; [`RerunObserver`] plugs into [`Session::run`] and logs, for every
//! update, the mean movement of the arm, the exploratory rollouts, the
//! exploration magnitudes and the costs. Entity paths are relative to a
//! prefix so that several sessions (several arms, presets) share one
//! recording:
//!
//! | entity | what |
//! |---|---|
//! | `PREFIX/arm/target` | the target (static) |
//! | `PREFIX/arm/links`, `PREFIX/arm/joints` | the arm at each step of the mean movement (timelines `update` and `time`) |
//! | `PREFIX/arm/strobe` | stroboscopic poses of the mean movement (faded) |
//! | `PREFIX/arm/path` | the end-effector path of the mean movement |
//! | `PREFIX/arm/rollouts` | the end-effector paths of the K exploratory rollouts (thin, faded) |
//! | `PREFIX/exploration/lambda/joint_M` | `lambda_M` |
//! | `PREFIX/exploration/relative/joint_M` | `lambda_M / Σ lambda` |
//! | `PREFIX/exploration/total` | `Σ lambda` |
//! | `PREFIX/cost/{total,reach,comfort,acceleration}` | the cost of the mean and its parts (`collision` too in dynamic mode when it is not 0) |
//!
//! [`Session::run`]: crate::study::Session::run

use std::path::{Path, PathBuf};
use std::time::Duration;

use rerun::{
    Color, LineStrips2D, Points2D, Radius, RecordingStream, RecordingStreamBuilder, Scalars, SeriesLines,
};

use crate::error::{Error, ObserverError};
use crate::learn::{Cost, Policy, Trajectory};
use crate::observer::sink::{RerunSink, StreamError};
use crate::optim::{Flow, Observer, UpdateState};
use crate::output::palette::joint_colour;
use crate::sim::Arm;
use crate::study::{ArmSummary, Session};

/// The application id of every recording (no dots or slashes: rerun forbids them).
pub const APPLICATION_ID: &str = "pdff";

/// The timeline of updates (sequence, from 1; the learned movement after the
/// last update is logged at `updates + 1`).
pub const UPDATE_TIMELINE: &str = "update";

/// The timeline of time inside one movement (seconds from its start).
pub const TIME_TIMELINE: &str = "time";

/// The command that installs the viewer matching this SDK.
pub fn install_hint() -> String {
    let version = rerun::build_info().version;
    format!("cargo install rerun-cli --locked --version {version}  (or: pip install rerun-sdk=={version})")
}

/// An open recording stream and where it goes.
#[derive(Debug)]
pub struct Stream {
    rec: RecordingStream,
    file: Option<PathBuf>,
    remote: bool,
    notice: Option<String>,
}

impl Stream {
    /// Opens `sink` for a recording named `name`; `None` for [`RerunSink::Off`].
    ///
    /// With [`RerunSink::Spawn`] and no viewer of this SDK's version on
    /// `PATH`, the stream is saved to `fallback` instead and
    /// [`Stream::notice`] says how to view it.
    pub fn open(sink: &RerunSink, name: &str, fallback: &Path) -> Result<Option<Stream>, StreamError> {
        let builder = || RecordingStreamBuilder::new(APPLICATION_ID).recording_name(name);
        let err = |e: &dyn std::fmt::Display| StreamError::Open {
            sink: sink.to_string(),
            message: e.to_string(),
        };
        let save = |path: &Path, notice: Option<String>| -> Result<Stream, StreamError> {
            refuse_directory(path).map_err(|m| err(&m))?;
            let rec = builder().save(path).map_err(|e| err(&e))?;
            Ok(Stream {
                rec,
                file: Some(path.to_path_buf()),
                remote: false,
                notice,
            })
        };
        let stream = match sink {
            RerunSink::Off => return Ok(None),
            RerunSink::Save(path) => save(path, None)?,
            RerunSink::Connect(url) => {
                let rec = match url {
                    Some(url) => builder().connect_grpc_opts(url.as_str()),
                    None => builder().connect_grpc(),
                }
                .map_err(|e| err(&e))?;
                Stream {
                    rec,
                    file: None,
                    remote: true,
                    notice: None,
                }
            }
            RerunSink::Spawn => {
                let why = match viewer_on_path() {
                    ViewerCheck::Matching => None,
                    ViewerCheck::Missing => Some(format!("no `{}` viewer on PATH", viewer_executable())),
                    ViewerCheck::Other(v) => Some(format!(
                        "the `{}` on PATH is {v}, not {}",
                        viewer_executable(),
                        sdk_version()
                    )),
                };
                match why {
                    None => Stream {
                        rec: builder()
                            .spawn_opts(&rerun::SpawnOptions {
                                executable_name: viewer_executable(),
                                ..Default::default()
                            })
                            .map_err(|e| err(&e))?,
                        file: None,
                        remote: true,
                        notice: None,
                    },
                    Some(why) => {
                        let notice = format!(
                            "{why}: saved the stream to {} instead.\n  view it: rerun {}\n  install the viewer: {}",
                            fallback.display(),
                            fallback.display(),
                            install_hint()
                        );
                        if let Some(dir) = fallback.parent().filter(|d| !d.as_os_str().is_empty()) {
                            std::fs::create_dir_all(dir).map_err(|e| err(&e))?;
                        }
                        save(fallback, Some(notice))?
                    }
                }
            }
        };
        Ok(Some(stream))
    }

    /// The recording stream, to log more or to attach observers.
    pub fn recording(&self) -> &RecordingStream {
        &self.rec
    }

    /// The `.rrd` file written, if the stream goes to a file.
    pub fn file(&self) -> Option<&Path> {
        self.file.as_deref()
    }

    /// A message for the user when the stream did not go where asked
    /// (spawn fell back to a file).
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// Sends `blueprint` as the layout the viewer opens with.
    pub fn send_blueprint(&self, blueprint: rerun::blueprint::Blueprint) -> Result<(), StreamError> {
        blueprint
            .send(&self.rec, rerun::blueprint::BlueprintActivation::default())
            .map_err(|e| StreamError::Deliver(e.to_string()))
    }

    /// Delivers everything logged (a file is complete afterwards). A remote
    /// viewer gets ten seconds.
    pub fn finish(self) -> Result<(), StreamError> {
        let flushed = if self.remote {
            self.rec.flush_with_timeout(Duration::from_secs(10))
        } else {
            self.rec.flush_blocking()
        };
        flushed.map_err(|e| StreamError::Deliver(e.to_string()))?;
        self.rec.disconnect();
        Ok(())
    }
}

/// rerun writes files through a background thread and only reports a bad
/// path later; catch the common mistake here.
fn refuse_directory(path: &Path) -> Result<(), String> {
    if path.is_dir() {
        return Err(format!(
            "{} is a directory; give a file name such as run.rrd",
            path.display()
        ));
    }
    match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => {
            Err(format!("the folder {} does not exist", dir.display()))
        }
        _ => Ok(()),
    }
}

fn sdk_version() -> String {
    rerun::build_info().version.to_string()
}

enum ViewerCheck {
    Matching,
    Missing,
    Other(String),
}

/// The environment variable naming the viewer executable (default `rerun`).
pub const VIEWER_VARIABLE: &str = "PDFF_RERUN_VIEWER";

/// The viewer executable: `$PDFF_RERUN_VIEWER`, or `rerun`.
fn viewer_executable() -> String {
    std::env::var(VIEWER_VARIABLE)
        .ok()
        .filter(|v| !v.is_empty())
        .unwrap_or_else(|| "rerun".to_string())
}

/// Is a viewer of this SDK's major.minor version on `PATH`?
fn viewer_on_path() -> ViewerCheck {
    let output = match std::process::Command::new(viewer_executable())
        .arg("--version")
        .output()
    {
        Ok(o) if o.status.success() => o,
        _ => return ViewerCheck::Missing,
    };
    let text = String::from_utf8_lossy(&output.stdout);
    let sdk = rerun::build_info().version;
    let wanted = format!("{}.{}.", sdk.major, sdk.minor);
    match text.split_whitespace().nth(1) {
        Some(v) if v.starts_with(&wanted) => ViewerCheck::Matching,
        Some(v) => ViewerCheck::Other(v.to_string()),
        None => ViewerCheck::Other(text.trim().to_string()),
    }
}

/// The layout for sessions under `prefixes`: for each, the arm beside the
/// exploration (relative and absolute) and cost plots; several prefixes
/// become tabs.
pub fn session_blueprint(prefixes: &[String]) -> rerun::blueprint::Blueprint {
    tabs(prefixes.iter().map(|p| tab(p, None)).collect())
}

/// The layout of a study: one tab per `(study prefix, session prefix)`,
/// with the study's aggregated curves (see [`log_curves`]) above those of
/// the session shown beside them.
pub fn study_blueprint(pairs: &[(String, String)]) -> rerun::blueprint::Blueprint {
    tabs(
        pairs
            .iter()
            .map(|(study, session)| tab(session, Some(study)))
            .collect(),
    )
}

fn tabs(mut tabs: Vec<rerun::blueprint::ContainerLike>) -> rerun::blueprint::Blueprint {
    use rerun::blueprint::{Blueprint, Tabs};
    if tabs.len() == 1 {
        Blueprint::new(tabs.remove(0))
    } else {
        Blueprint::new(Tabs::new(tabs))
    }
}

fn join(prefix: &str, path: &str) -> String {
    if prefix.is_empty() {
        path.to_string()
    } else {
        format!("{prefix}/{path}")
    }
}

fn tab(prefix: &str, study: Option<&str>) -> rerun::blueprint::ContainerLike {
    use rerun::blueprint::{Horizontal, Spatial2DView, TimeSeriesView, Vertical};
    let mut plots = Vec::new();
    if let Some(study) = study {
        plots.push(
            TimeSeriesView::new("study: mean relative exploration")
                .with_origin(join(study, "exploration/relative"))
                .into(),
        );
    }
    plots.push(
        TimeSeriesView::new("relative exploration λ_m / Σλ")
            .with_origin(join(prefix, "exploration/relative"))
            .into(),
    );
    plots.push(
        TimeSeriesView::new("exploration λ_m and Σλ")
            .with_contents([
                join(prefix, "exploration/lambda/**"),
                join(prefix, "exploration/total"),
            ])
            .into(),
    );
    plots.push(
        TimeSeriesView::new("cost of the mean")
            .with_origin(join(prefix, "cost"))
            .into(),
    );
    let name = if prefix.is_empty() {
        "arm".to_string()
    } else {
        prefix.to_string()
    };
    Horizontal::new([
        Spatial2DView::new(name.as_str())
            .with_origin(join(prefix, "arm"))
            .into(),
        Vertical::new(plots).into(),
    ])
    .with_name(name)
    .with_column_shares([0.55, 0.45])
    .into()
}

/// Logs a session to rerun: plug into [`Session::run`].
///
/// The stroboscopic poses (`arm/strobe`) show about ten postures of each
/// mean movement, evenly spaced in time, plus the last.
pub struct RerunObserver<'a> {
    rec: RecordingStream,
    arm: Arm,
    policy: &'a Policy,
    target: [f64; 2],
    prefix: String,
    strobe_every: usize,
    rollouts: bool,
    trajectory: Trajectory,
}

impl<'a> RerunObserver<'a> {
    /// An observer logging `session` under `prefix` (`""` for the root) to
    /// `rec`; it poses its own copy of the session's arm.
    pub fn new(rec: &RecordingStream, session: &'a Session<'_>, prefix: &str) -> Result<Self, Error> {
        let policy = session.policy();
        Ok(Self {
            rec: rec.clone(),
            arm: Arm::new(session.morphology())?,
            policy,
            target: session.task().target,
            prefix: prefix.trim_end_matches('/').to_string(),
            strobe_every: (policy.n_steps() / 10).max(1),
            rollouts: true,
            trajectory: Trajectory::default(),
        })
    }

    /// Whether to draw the K exploratory rollouts (default: yes).
    pub fn with_rollouts(mut self, rollouts: bool) -> Self {
        self.rollouts = rollouts;
        self
    }

    fn path(&self, rest: &str) -> String {
        join(&self.prefix, rest)
    }

    /// Logging failures (a full disk, a closed viewer) must not stop
    /// learning: rerun itself reports them on stderr once.
    fn log(&self, path: &str, what: &impl rerun::AsComponents) {
        let _ = self.rec.log(self.path(path), what);
    }

    fn log_static(&self, path: &str, what: &impl rerun::AsComponents) {
        let _ = self.rec.log_static(self.path(path), what);
    }

    fn styles(&self) {
        let dofs = self.arm.dofs();
        for m in 0..dofs {
            let style = SeriesLines::new()
                .with_colors([colour(m, 255)])
                .with_names([format!("joint {}", m + 1)])
                .with_widths([2.0]);
            self.log_static(&format!("exploration/lambda/joint_{}", m + 1), &style);
            self.log_static(&format!("exploration/relative/joint_{}", m + 1), &style);
        }
        let black = SeriesLines::new()
            .with_colors([Color::from_rgb(0, 0, 0)])
            .with_names(["Σ λ"])
            .with_widths([3.0]);
        self.log_static("exploration/total", &black);
        let parts = [
            ("total", (0, 0, 0)),
            ("reach", (200, 40, 40)),
            ("comfort", (40, 120, 200)),
            ("acceleration", (90, 160, 60)),
            ("collision", (150, 80, 160)),
        ];
        for (name, (r, g, b)) in parts {
            let style = SeriesLines::new()
                .with_colors([Color::from_rgb(r, g, b)])
                .with_names([name]);
            self.log_static(&format!("cost/{name}"), &style);
        }
        let target = Points2D::new([to32(self.target)])
            .with_colors([Color::from_rgb(220, 30, 30)])
            .with_radii([Radius::new_ui_points(7.0)])
            .with_labels(["target"]);
        self.log_static("arm/target", &target);
    }

    fn log_state(&mut self, update: usize, state: &UpdateState<'_, Cost>) {
        self.rec.set_time_sequence(UPDATE_TIMELINE, update as i64);
        let dofs = self.arm.dofs();
        let total: f64 = state.lambdas.iter().sum();
        for (m, &l) in state.lambdas.iter().enumerate() {
            self.log(
                &format!("exploration/lambda/joint_{}", m + 1),
                &Scalars::single(l),
            );
            self.log(
                &format!("exploration/relative/joint_{}", m + 1),
                &Scalars::single(l / total),
            );
        }
        self.log("exploration/total", &Scalars::single(total));
        let c = state.mean_evaluation;
        self.log("cost/total", &Scalars::single(c.total()));
        self.log("cost/reach", &Scalars::single(c.reach));
        self.log("cost/comfort", &Scalars::single(c.comfort));
        self.log("cost/acceleration", &Scalars::single(c.acceleration));
        if c.collision != 0.0 {
            // Dynamic mode with obstacles and a collision cost only.
            self.log("cost/collision", &Scalars::single(c.collision));
        }

        // The mean movement, step by step, on both timelines.
        let mut trajectory = std::mem::take(&mut self.trajectory);
        self.policy.rollout_into_unchecked(state.mean, &mut trajectory);
        let steps = trajectory.n_steps();
        let mut path = Vec::with_capacity(steps);
        let mut strobe = Vec::new();
        let link_colours: Vec<Color> = (0..dofs).map(|m| colour(m, 255)).collect();
        for step in 0..steps {
            let points: Vec<[f32; 2]> = self
                .arm
                .joint_positions(trajectory.angles(step))
                .unwrap_or_default()
                .into_iter()
                .map(to32)
                .collect();
            let Some(&tip) = points.last() else {
                continue;
            };
            path.push(tip);
            if step % self.strobe_every == 0 || step + 1 == steps {
                strobe.push(points.clone());
            }
            self.rec.set_duration_secs(TIME_TIMELINE, self.policy.time(step));
            let links: Vec<Vec<[f32; 2]>> = points.windows(2).map(|w| w.to_vec()).collect();
            self.log(
                "arm/links",
                &LineStrips2D::new(links)
                    .with_colors(link_colours.clone())
                    .with_radii([Radius::new_ui_points(3.0)]),
            );
            let mut joint_colours = link_colours.clone();
            joint_colours.push(Color::from_rgb(30, 30, 30));
            self.log(
                "arm/joints",
                &Points2D::new(points)
                    .with_colors(joint_colours)
                    .with_radii([Radius::new_ui_points(4.5)]),
            );
        }
        self.rec.disable_timeline(TIME_TIMELINE);
        let n = strobe.len();
        let strobe_colours: Vec<Color> = (0..n)
            .map(|i| Color::from_unmultiplied_rgba(90, 90, 90, (40 + 160 * (i + 1) / n) as u8))
            .collect();
        self.log(
            "arm/strobe",
            &LineStrips2D::new(strobe)
                .with_colors(strobe_colours)
                .with_radii([Radius::new_ui_points(1.5)]),
        );
        self.log(
            "arm/path",
            &LineStrips2D::new([path])
                .with_colors([Color::from_rgb(20, 20, 20)])
                .with_radii([Radius::new_ui_points(1.5)]),
        );
        if self.rollouts && !state.samples.is_empty() {
            let mut strips = Vec::with_capacity(state.samples.len());
            for theta in state.samples {
                self.policy.rollout_into_unchecked(theta, &mut trajectory);
                let tip: Vec<[f32; 2]> = (0..steps)
                    .map(|s| to32(self.arm.morphology().end_effector(trajectory.angles(s))))
                    .collect();
                strips.push(tip);
            }
            self.log(
                "arm/rollouts",
                &LineStrips2D::new(strips)
                    .with_colors([Color::from_unmultiplied_rgba(60, 110, 200, 70)])
                    .with_radii([Radius::new_ui_points(0.75)]),
            );
        }
        self.trajectory = trajectory;
    }
}

impl Observer<Cost> for RerunObserver<'_> {
    fn observe_init(&mut self, _state: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        self.styles();
        Ok(Flow::Continue)
    }

    fn observe_update(&mut self, state: &UpdateState<'_, Cost>) -> Result<Flow, ObserverError> {
        self.log_state(state.update, state);
        Ok(Flow::Continue)
    }

    fn observe_final(&mut self, state: &UpdateState<'_, Cost>) -> Result<(), ObserverError> {
        self.log_state(state.update, state);
        Ok(())
    }
}

/// Logs a study's aggregated curves (means over sessions, one value per
/// update) under `prefix/exploration/...`, styled like a session's.
pub fn log_summary(rec: &RecordingStream, prefix: &str, summary: &ArmSummary) -> Result<(), StreamError> {
    let e = |e: rerun::RecordingStreamError| StreamError::Deliver(e.to_string());
    let updates: Vec<i64> = (1..=summary.total.len() as i64).collect();
    let send = |path: String, values: Vec<f64>, style: SeriesLines| -> Result<(), StreamError> {
        rec.log_static(path.as_str(), &style).map_err(e)?;
        let time = rerun::TimeColumn::new_sequence(UPDATE_TIMELINE, updates.clone());
        let columns = Scalars::new(values)
            .columns_of_unit_batches()
            .map_err(|err| StreamError::Deliver(err.to_string()))?;
        rec.send_columns(path.as_str(), [time], columns).map_err(e)
    };
    let dofs = summary.total.first().map_or(0, |_| summary.relative[0].len());
    for m in 0..dofs {
        let style = || {
            SeriesLines::new()
                .with_colors([colour(m, 255)])
                .with_names([format!("joint {}", m + 1)])
        };
        let relative = summary.relative.iter().map(|r| r[m]).collect();
        let absolute = summary.mean_lambda.iter().map(|r| r[m]).collect();
        send(
            join(prefix, &format!("exploration/relative/joint_{}", m + 1)),
            relative,
            style(),
        )?;
        send(
            join(prefix, &format!("exploration/lambda/joint_{}", m + 1)),
            absolute,
            style(),
        )?;
    }
    let black = SeriesLines::new()
        .with_colors([Color::from_rgb(0, 0, 0)])
        .with_names(["Σ λ"]);
    send(join(prefix, "exploration/total"), summary.total.clone(), black)
}

fn colour(joint: usize, alpha: u8) -> Color {
    let (r, g, b) = joint_colour(joint);
    Color::from_unmultiplied_rgba(r, g, b, alpha)
}

fn to32(p: [f64; 2]) -> [f32; 2] {
    [p[0] as f32, p[1] as f32]
}

/// A recording read back: the data messages of its recording store (not
/// its blueprint), decoded into chunks, for tests and scripts.
#[derive(Debug, Default)]
pub struct Readback {
    chunks: Vec<rerun::log::Chunk>,
}

impl Readback {
    /// Decodes the messages of a memory sink or a file.
    pub fn from_messages(messages: &[rerun::log::LogMsg]) -> Result<Self, StreamError> {
        let mut chunks = Vec::new();
        for message in messages {
            if let rerun::log::LogMsg::ArrowMsg(store, arrow) = message {
                if store.kind() != rerun::StoreKind::Recording {
                    continue;
                }
                let chunk = rerun::log::Chunk::from_arrow_msg(arrow)
                    .map_err(|e| StreamError::Deliver(e.to_string()))?;
                chunks.push(chunk);
            }
        }
        Ok(Self { chunks })
    }

    /// Reads an `.rrd` file with rerun's decoder.
    pub fn from_file(path: &Path) -> Result<Self, StreamError> {
        let bad = |e: &dyn std::fmt::Display| StreamError::Open {
            sink: format!("read {}", path.display()),
            message: e.to_string(),
        };
        let file = std::fs::File::open(path).map_err(|e| bad(&e))?;
        let decoder =
            re_log_encoding::DecoderApp::decode_eager(std::io::BufReader::new(file)).map_err(|e| bad(&e))?;
        let messages = decoder.collect::<Result<Vec<_>, _>>().map_err(|e| bad(&e))?;
        Self::from_messages(&messages)
    }

    /// Every entity path that holds data, sorted (without rerun's own
    /// bookkeeping entities such as `/__properties`).
    pub fn entity_paths(&self) -> Vec<String> {
        let mut paths: Vec<String> = self
            .chunks
            .iter()
            .map(|c| c.entity_path().to_string())
            .filter(|p| !p.starts_with("/__"))
            .collect();
        paths.sort();
        paths.dedup();
        paths
    }

    /// The scalars logged at `entity` (written without the leading `/`),
    /// as `(update, value)` sorted by update.
    pub fn scalars(&self, entity: &str) -> Vec<(i64, f64)> {
        let component = Scalars::descriptor_scalars().component;
        let timeline = rerun::TimelineName::from_static_str(UPDATE_TIMELINE);
        let mut out = Vec::new();
        for chunk in self.chunks.iter().filter(|c| same_entity(c, entity)) {
            let times = chunk.iter_component_indices(timeline, component);
            for ((time, _), values) in times.zip(chunk.iter_slices::<f64>(component)) {
                out.extend(values.iter().map(|&v| (time.as_i64(), v)));
            }
        }
        out.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
        out
    }

    /// The updates at which `entity` got a row of data (on the `update` timeline).
    pub fn updates(&self, entity: &str) -> Vec<i64> {
        let timeline = rerun::TimelineName::from_static_str(UPDATE_TIMELINE);
        let mut out: Vec<i64> = self
            .chunks
            .iter()
            .filter(|c| same_entity(c, entity))
            .flat_map(|c| {
                c.iter_indices(&timeline)
                    .map(|(t, _)| t.as_i64())
                    .collect::<Vec<_>>()
            })
            .collect();
        out.sort_unstable();
        out
    }

    /// The line strips logged at `entity` on `update`, points as `[x, y]`.
    pub fn strips_at(&self, entity: &str, update: i64) -> Vec<Vec<[f32; 2]>> {
        let component = LineStrips2D::descriptor_strips().component;
        let timeline = rerun::TimelineName::from_static_str(UPDATE_TIMELINE);
        let mut out = Vec::new();
        for chunk in self.chunks.iter().filter(|c| same_entity(c, entity)) {
            let times = chunk.iter_component_indices(timeline, component);
            for ((time, _), strips) in times.zip(chunk.iter_slices::<&[[f32; 2]]>(component)) {
                if time.as_i64() == update {
                    out.extend(strips.iter().map(|s| s.to_vec()));
                }
            }
        }
        out
    }
}

fn same_entity(chunk: &rerun::log::Chunk, entity: &str) -> bool {
    chunk.entity_path().to_string().trim_start_matches('/') == entity.trim_start_matches('/')
}
