//! Streaming learning to the rerun viewer.
//!
//! [`Stream::open`] turns a [`RerunSink`](crate::observer::RerunSink) into a
//! recording stream (spawning the viewer, connecting to one, or writing an
//! `.rrd` file), [`Stream::finish`] delivers it without ever waiting longer
//! than its timeout (a viewer that does not take it gets it as a file
//! instead); [`RerunObserver`] plugs into
//! [`Session::run`](crate::study::Session::run) and logs, for every update,
//! the arm's mean movement, the exploratory rollouts, the exploration
//! magnitudes and the costs; [`log_summary`] logs a study's curves; the
//! layouts ([`session_layout`], and those of studies) arrange the
//! viewer; [`Readback`] decodes a recording for tests and scripts.
//!
//! * `stream.rs`: [`Stream`]; `relay.rs`: the sink that relays to a viewer
//!   without ever blocking; `viewer.rs`: finding and starting a viewer;
//! * `session.rs`: [`RerunObserver`] and its static styles, the timelines;
//!   `poses.rs`: the arm's movement of every update (stick figure, links,
//!   strobe, path, rollouts, ghost); `shapes.rs`: the URDF shapes and the
//!   obstacles, [`shape_notes`]; `curves.rs`: the exploration and cost
//!   series; `study.rs`: [`log_summary`];
//! * `blueprint.rs`: the layout written as blueprint archetypes;
//!   `layout.rs`: pdff's layouts;
//! * `readback.rs`: [`Readback`].

mod blueprint;
mod curves;
mod layout;
mod motion;
mod poses;
mod readback;
mod relay;
mod session;
mod shapes;
mod stream;
mod study;
mod viewer;

pub use blueprint::Layout;
pub use layout::session_layout;
pub(crate) use layout::{StudyTab, session_part, study_part, tabs_layout};
pub use motion::{TIME_TIMELINE, log_motion};
pub use readback::Readback;
pub use session::{MOVEMENT_TIMELINE, RerunObserver, UPDATE_TIMELINE, movement_period};
pub use shapes::shape_notes;
pub use stream::{APPLICATION_ID, DEFAULT_TIMEOUT, Stream};
pub use study::log_summary;
