//! Watching learning from outside the core: where a live stream goes, and
//! (with the `rerun` cargo feature, on by default) the observer that draws
//! a session in the [rerun](https://rerun.io) viewer.
//!
//! The optimizer and the session only know the [`Observer`] trait; this
//! module is the one place that knows about rerun. The sink description,
//! [`RerunSink`], exists in every build so that command lines parse the same
//! way with or without the feature.
//!
//! ```
//! use pdff::observer::RerunSink;
//!
//! let sink: RerunSink = "save=learning.rrd".parse()?;
//! assert_eq!(sink, RerunSink::Save("learning.rrd".into()));
//! assert_eq!("off".parse::<RerunSink>()?, RerunSink::Off);
//! # Ok::<(), pdff::error::ParameterError>(())
//! ```
//!
//! [`Observer`]: crate::optim::Observer

mod live;
#[cfg(feature = "rerun")]
#[cfg_attr(docsrs, doc(cfg(feature = "rerun")))]
pub mod rerun;
mod sink;

pub use live::Live;
pub use sink::{Delivery, RerunSink, StreamError};
