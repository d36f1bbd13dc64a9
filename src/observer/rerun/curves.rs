//! The exploration and cost series of every update: `lambda` per joint,
//! relative and in log10, their sum, and the cost of the mean and its parts.

use rerun::Scalars;

use crate::learn::Cost;
use crate::observer::rerun::session::RerunObserver;
use crate::optim::UpdateState;

impl RerunObserver<'_> {
    pub(super) fn log_scalars(&self, state: &UpdateState<'_, Cost>) {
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
            if l > 0.0 {
                self.log(
                    &format!("exploration/log10/joint_{}", m + 1),
                    &Scalars::single(l.log10()),
                );
            }
        }
        self.log("exploration/total", &Scalars::single(total));
        let c = state.mean_evaluation;
        for (name, value) in [
            ("total", c.total()),
            ("reach", c.reach),
            ("comfort", c.comfort),
            ("acceleration", c.acceleration),
            // Dynamic mode with obstacles and a collision cost only.
            ("collision", c.collision),
        ] {
            if name == "collision" && value == 0.0 {
                continue;
            }
            self.log(&format!("cost/{name}"), &Scalars::single(value));
            if value > 0.0 {
                self.log(&format!("cost/log10/{name}"), &Scalars::single(value.log10()));
            }
        }
    }
}
