//! Real physics on real robots (`pdff robots`): each robot's E1 study
//! kinematically and in dynamic mode under its world's gravity, the same
//! targets and session seeds in both, judged by the freeing measure.
//! Gravity loads the proximal joints most; does it strengthen the
//! proximodistal order or break it? [`robots_conclusion`] reads the rows.

use crate::analysis::freeing::FreeingColumns;
use crate::study::first_seen;

/// How a robot was simulated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[non_exhaustive]
pub enum RobotMode {
    /// The paper's kinematic arm.
    Kinematic,
    /// rapier's multibody under the world's gravity, the default
    /// controller.
    Dynamic,
}

impl RobotMode {
    /// Both, kinematic first.
    pub const BOTH: [RobotMode; 2] = [Self::Kinematic, Self::Dynamic];

    /// `kinematic`, `dynamic`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Kinematic => "kinematic",
            Self::Dynamic => "dynamic",
        }
    }
}

/// One robot's study in one mode.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct RobotRow {
    /// The robot's name (files, seeds).
    pub robot: String,
    /// Its name in tables.
    pub title: String,
    /// The mode.
    pub mode: RobotMode,
    /// The gravity its joints felt in the arm's plane (m/s², 0 when
    /// kinematic or when the plane is horizontal).
    pub gravity: f64,
    /// When each joint is freed, the index and its 90 % interval.
    pub freeing: FreeingColumns,
    /// E2's sensitivity against how early each joint is freed (Spearman;
    /// NaN when undefined).
    pub sensitivity_correlation: f64,
    /// The fraction of sessions that reach the target.
    pub reached: f64,
    /// The median final error as a share of the reach.
    pub median_error: f64,
}

impl RobotRow {
    /// A row of these values.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        robot: &str,
        title: &str,
        mode: RobotMode,
        gravity: f64,
        freeing: FreeingColumns,
        sensitivity_correlation: f64,
        reached: f64,
        median_error: f64,
    ) -> Self {
        Self {
            robot: robot.to_string(),
            title: title.to_string(),
            mode,
            gravity,
            freeing,
            sensitivity_correlation,
            reached,
            median_error,
        }
    }

    /// The freed joints in the order they are freed (ties by number).
    pub fn freeing_order(&self) -> Vec<usize> {
        let mut freed: Vec<(usize, usize)> = self
            .freeing
            .freed_at
            .iter()
            .enumerate()
            .filter_map(|(m, u)| u.map(|u| (u, m + 1)))
            .collect();
        freed.sort_unstable();
        freed.into_iter().map(|(_, j)| j).collect()
    }

    /// Robustly shoulder first: the index's 90 % interval above 0.
    pub fn shoulder_first(&self) -> bool {
        self.freeing.shoulder_first()
    }

    /// The shoulder is the first joint freed.
    pub fn shoulder_leads(&self) -> bool {
        self.freeing_order().first() == Some(&1)
    }
}

/// What the rows say about gravity: per robot that feels it, whether its
/// shoulder leads the freeing and whether the order is robustly shoulder
/// first, kinematically and in dynamic mode; and which robots feel none.
pub fn robots_conclusion(rows: &[RobotRow]) -> String {
    let robots = first_seen(rows.iter().map(|r| r.robot.as_str()));
    let pair = |robot: &str| {
        let of = |mode| rows.iter().find(|r| r.robot == robot && r.mode == mode);
        of(RobotMode::Kinematic).zip(of(RobotMode::Dynamic))
    };
    let pairs: Vec<(&RobotRow, &RobotRow)> = robots.iter().filter_map(|r| pair(r)).collect();
    let (loaded, flat): (Vec<_>, Vec<_>) = pairs.into_iter().partition(|(_, d)| d.gravity > 0.0);
    let count = |f: &dyn Fn(&RobotRow) -> bool, dynamic: bool| {
        loaded
            .iter()
            .filter(|(k, d)| f(if dynamic { d } else { k }))
            .count()
    };
    let leads = |r: &RobotRow| r.shoulder_leads();
    let first = |r: &RobotRow| r.shoulder_first();
    let stronger = loaded
        .iter()
        .filter(|(k, d)| {
            d.freeing.index.is_finite() && (!k.freeing.index.is_finite() || d.freeing.index > k.freeing.index)
        })
        .count();
    let weaker = loaded
        .iter()
        .filter(|(k, d)| {
            k.freeing.index.is_finite() && (!d.freeing.index.is_finite() || d.freeing.index < k.freeing.index)
        })
        .count();
    let names = |v: &[(&RobotRow, &RobotRow)]| -> String {
        v.iter()
            .map(|(k, _)| k.title.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut s = format!(
        "Of the {} robots that feel gravity in their plane, the shoulder is the first joint freed on {} kinematically and on {} in dynamic mode; the order is robustly shoulder first (the index's interval above 0) on {} and {}. Gravity raises the freeing index on {} of them and lowers it on {} (an undefined index counts as the lowest).",
        loaded.len(),
        count(&leads, false),
        count(&leads, true),
        count(&first, false),
        count(&first, true),
        stronger,
        weaker,
    );
    if !flat.is_empty() {
        s.push_str(&format!(
            " {} {} in a horizontal plane, where world gravity does not act on the joints: their dynamic rows differ from the kinematic ones by the simulated arm's inertia and controller alone.",
            names(&flat),
            if flat.len() == 1 { "lies" } else { "lie" }
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(
        robot: &str,
        mode: RobotMode,
        gravity: f64,
        freed_at: Vec<Option<usize>>,
        index: f64,
        lo: f64,
    ) -> RobotRow {
        let freed = freed_at.iter().flatten().count();
        let freeing = FreeingColumns {
            freed_at,
            index,
            freed,
            interval: Some([lo, 1.0]),
        };
        RobotRow::new(robot, robot, mode, gravity, freeing, f64::NAN, 1.0, 0.01)
    }

    #[test]
    fn the_conclusion_counts_what_gravity_changes() {
        let rows = vec![
            row("a", RobotMode::Kinematic, 0.0, vec![Some(3), Some(9)], 1.0, 0.5),
            row("a", RobotMode::Dynamic, 9.8, vec![Some(12), Some(5)], -1.0, -1.0),
            row("b", RobotMode::Kinematic, 0.0, vec![Some(3), None], f64::NAN, 0.0),
            row("b", RobotMode::Dynamic, 9.8, vec![Some(2), Some(8)], 1.0, 0.2),
            row("flat", RobotMode::Kinematic, 0.0, vec![None, None], f64::NAN, 0.0),
            row("flat", RobotMode::Dynamic, 0.0, vec![None, None], f64::NAN, 0.0),
        ];
        assert_eq!(rows[1].freeing_order(), vec![2, 1]);
        let text = robots_conclusion(&rows);
        assert!(text.starts_with("Of the 2 robots that feel gravity in their plane, the shoulder is the first joint freed on 2 kinematically and on 1 in dynamic mode; the order is robustly shoulder first (the index's interval above 0) on 1 and 1. Gravity raises the freeing index on 1 of them and lowers it on 1"), "{text}");
        assert!(text.contains("flat lies in a horizontal plane"), "{text}");
    }
}
