//! A sink that never blocks the program: it keeps every message and relays
//! them to a gRPC viewer from a thread of its own.
//!
//! rerun's own gRPC sink blocks its caller once 100 messages are queued
//! and no viewer has answered, and its `Drop` waits for a flush without a
//! time limit: a `--rerun connect` with no viewer listening hung pdff
//! forever. [`Relay`] sits between the recording stream and that sink:
//!
//! * [`Relay::send`] stores the message and returns at once;
//! * a relay thread waits for rerun's client to connect, then forwards every
//!   stored message, from the first (a viewer that connects late gets the
//!   whole recording), and keeps forwarding new ones;
//! * [`Relay::finish`] waits at most a given time for the viewer to have
//!   received everything; whatever happens, it returns, and the caller can
//!   write the stored messages to a file instead ([`Relay::messages`]).
//!
//! The relay thread gives up on a viewer that does not answer once the
//! finish deadline has passed; a viewer that stalls mid-stream can leave it
//! blocked inside rerun's client, where the program's exit ends it.

use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use rerun::log::LogMsg;
use rerun::sink::{GrpcSink, GrpcSinkConnectionState, LogSink, SinkFlushError};

/// How often the relay thread looks at the connection while it waits.
const POLL: Duration = Duration::from_millis(50);

/// Where the relay stands.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Outcome {
    /// Still trying (connecting, forwarding or flushing).
    Pending,
    /// The viewer has every message logged before the finish.
    Delivered,
    /// The viewer did not get everything, and why.
    Failed(String),
}

#[derive(Debug)]
struct State {
    messages: Vec<LogMsg>,
    /// When set, the relay must be done by then.
    deadline: Option<Instant>,
    /// Whether the viewer ever connected.
    connected: bool,
    outcome: Outcome,
}

#[derive(Debug)]
struct Shared {
    state: Mutex<State>,
    changed: Condvar,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, State> {
        // A poisoned lock only means another thread panicked mid-update of
        // plain data; the data is still usable.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// The sink: stores every message and relays it to the viewer at `url`.
#[derive(Debug, Clone)]
pub(crate) struct Relay {
    shared: Arc<Shared>,
    url: String,
}

impl Relay {
    /// A relay to the gRPC proxy `uri` (already parsed); starts the thread.
    pub(crate) fn start(uri: rerun::external::re_uri::ProxyUri) -> Relay {
        let url = uri.to_string();
        let shared = Arc::new(Shared {
            state: Mutex::new(State {
                messages: Vec::new(),
                deadline: None,
                connected: false,
                outcome: Outcome::Pending,
            }),
            changed: Condvar::new(),
        });
        let relay = Relay { shared, url };
        let worker = relay.clone();
        let spawned = std::thread::Builder::new()
            .name("pdff_rerun_relay".into())
            .spawn(move || worker.run(GrpcSink::new(uri)));
        if let Err(e) = spawned {
            relay.fail(format!("cannot start the thread that streams to the viewer: {e}"));
        }
        relay
    }

    /// The viewer's URL.
    pub(crate) fn url(&self) -> &str {
        &self.url
    }

    fn fail(&self, why: String) {
        let mut state = self.shared.lock();
        if state.outcome == Outcome::Pending {
            state.outcome = Outcome::Failed(why);
        }
        self.shared.changed.notify_all();
    }

    /// The relay thread: connect, forward, and at the finish flush.
    fn run(&self, sink: GrpcSink) {
        let mut sent = 0;
        loop {
            let status = sink.status();
            let (batch, finishing, deadline) = {
                let mut state = self.shared.lock();
                if state.outcome != Outcome::Pending {
                    break;
                }
                let timed_out = state.deadline.is_some_and(|d| Instant::now() >= d);
                match status {
                    GrpcSinkConnectionState::Connected => state.connected = true,
                    GrpcSinkConnectionState::Connecting { .. } if timed_out => {
                        state.outcome = Outcome::Failed(format!("no viewer answered at {}", self.url));
                        self.shared.changed.notify_all();
                        break;
                    }
                    GrpcSinkConnectionState::Connecting { .. } => {}
                    GrpcSinkConnectionState::Disconnected(why) => {
                        state.outcome = Outcome::Failed(match why {
                            Ok(()) => format!("the viewer at {} closed the connection", self.url),
                            Err(e) => format!("the connection to the viewer at {} failed: {e}", self.url),
                        });
                        self.shared.changed.notify_all();
                        break;
                    }
                }
                if timed_out {
                    state.outcome = Outcome::Failed(format!(
                        "the viewer at {} did not take the whole recording in time",
                        self.url
                    ));
                    self.shared.changed.notify_all();
                    break;
                }
                let batch = if state.connected {
                    state.messages[sent..].to_vec()
                } else {
                    Vec::new()
                };
                (batch, state.deadline.is_some(), state.deadline)
            };
            if !batch.is_empty() {
                sent += batch.len();
                for message in batch {
                    sink.send(message);
                }
                continue;
            }
            let all_sent = self.shared.lock().messages.len() == sent;
            if let (true, true, Some(deadline)) = (finishing && all_sent, status_connected(&sink), deadline) {
                let left = deadline.saturating_duration_since(Instant::now());
                let flushed = sink.flush_blocking(left);
                let complete = {
                    let mut state = self.shared.lock();
                    match flushed {
                        Ok(()) => state.messages.len() == sent,
                        Err(e) => {
                            if state.outcome == Outcome::Pending {
                                state.outcome = Outcome::Failed(format!(
                                    "the viewer at {} did not confirm: {e}",
                                    self.url
                                ));
                            }
                            self.shared.changed.notify_all();
                            break;
                        }
                    }
                };
                if !complete {
                    // More was logged during the flush: keep relaying.
                    continue;
                }
                // rerun's flush only hands the messages to the gRPC stream;
                // the viewer has them once it answers the stream, which the
                // client waits for when it shuts down: dropping the sink
                // (the viewer's answer can take longer than the deadline, and
                // then `finish` reports the failure without waiting for it).
                drop(sink);
                let mut state = self.shared.lock();
                if state.outcome == Outcome::Pending {
                    state.outcome = if state.messages.len() == sent {
                        Outcome::Delivered
                    } else {
                        Outcome::Failed(format!(
                            "more was logged after the viewer at {} took the recording",
                            self.url
                        ))
                    };
                }
                self.shared.changed.notify_all();
                return;
            }
            let state = self.shared.lock();
            if state.outcome == Outcome::Pending && state.messages.len() == sent {
                let _ = self.shared.changed.wait_timeout(state, POLL);
            }
        }
        // rerun's client waits in its `Drop` only while it can make progress
        // (it gives up connecting after 5 s): this thread may take that long
        // to end, the program never waits for it.
        drop(sink);
    }

    /// Waits until the viewer has every message stored so far, at most
    /// `timeout` (counted from now, connecting included); the outcome.
    pub(crate) fn finish(&self, timeout: Duration) -> Outcome {
        let deadline = Instant::now() + timeout;
        let mut state = self.shared.lock();
        state.deadline = Some(deadline);
        self.shared.changed.notify_all();
        // A little grace after the deadline for the relay thread to notice.
        let end = deadline + POLL * 4;
        while state.outcome == Outcome::Pending {
            let now = Instant::now();
            if now >= end {
                state.outcome = Outcome::Failed(if state.connected {
                    format!(
                        "the viewer at {} did not take the whole recording in time",
                        self.url
                    )
                } else {
                    format!("no viewer answered at {}", self.url)
                });
                break;
            }
            state = self
                .shared
                .changed
                .wait_timeout(state, end - now)
                .unwrap_or_else(|e| e.into_inner())
                .0;
        }
        state.outcome.clone()
    }

    /// Every message stored (the whole recording, blueprint included).
    pub(crate) fn messages(&self) -> Vec<LogMsg> {
        self.shared.lock().messages.clone()
    }
}

fn status_connected(sink: &GrpcSink) -> bool {
    matches!(sink.status(), GrpcSinkConnectionState::Connected)
}

impl LogSink for Relay {
    fn send(&self, msg: LogMsg) {
        let mut state = self.shared.lock();
        state.messages.push(msg);
        self.shared.changed.notify_all();
    }

    /// Never blocks: delivery is [`Relay::finish`]'s business.
    fn flush_blocking(&self, _timeout: Duration) -> Result<(), SinkFlushError> {
        Ok(())
    }

    fn default_batcher_config(&self) -> rerun::log::ChunkBatcherConfig {
        rerun::log::ChunkBatcherConfig::LOW_LATENCY
    }
}
