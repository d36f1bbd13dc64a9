//! Nothing but the home of pdff's benchmarks (`rollout.rs`, `dynamic.rs`).
