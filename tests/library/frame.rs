//! The task frame: every arm gets the paper's task in its own frame (origin
//! at the first joint, x along the rest direction, lengths in units of the
//! reach), and the paper's own arms keep their targets bit for bit.

use pdff::learn::{TaskFrame, paper_targets};
use pdff::model::{Morphology, PaperArm, Selection, planar_arm_urdf};
use pdff::reproduce::plan::{ArmChoice, LearnPlan};
use pdff::study::{Experiment, SessionConfig, StudyConfig};

use crate::common::{guide_block_is, root};

fn robot(name: &str, selection: &Selection) -> Morphology {
    Morphology::loader()
        .selection(selection.clone())
        .file(root().join("urdf/robots").join(name))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn the_paper_arms_frame_is_the_plane_and_their_targets_are_unchanged_bit_for_bit() {
    let mut arms: Vec<Morphology> = PaperArm::ALL
        .iter()
        .map(|a| Morphology::from_file(root().join(format!("urdf/{}.urdf", a.name()))).unwrap())
        .collect();
    // A generated arm of the sweep's and the map's shape.
    arms.push(Morphology::from_urdf_str(&planar_arm_urdf("ratio", &[0.4, 0.3, 0.2, 0.1])).unwrap());
    for m in &arms {
        let frame = TaskFrame::of(m);
        assert_eq!(frame.x_axis, [1.0, 0.0], "{}", m.name());
        assert_eq!(frame.origin, [0.0, 0.0]);
        let reach = m.total_length();
        for (placed, unit) in frame.paper_targets().iter().zip(paper_targets()) {
            let scaled = [unit[0] * reach, unit[1] * reach];
            assert_eq!(placed.map(f64::to_bits), scaled.map(f64::to_bits), "{}", m.name());
        }
    }
    // `learn`'s default target of the human arm is the plane point (0, 0.85).
    let learning = LearnPlan::default().resolve().unwrap();
    assert_eq!(learning.target, [0.0, 0.85]);
    assert!(learning.notices().is_empty(), "{:?}", learning.notices());
}

/// The robots that do not rest along +x: two standing upright, two hanging.
fn upright_and_hanging() -> Vec<(&'static str, Morphology, [f64; 2])> {
    vec![
        ("rrbot", robot("rrbot.urdf", &Selection::all()), [0.0, 1.0]),
        (
            "iiwa_like",
            robot(
                "iiwa_like.urdf",
                &Selection::joints(["joint2", "joint4", "joint6"]),
            ),
            [0.0, 1.0],
        ),
        ("acrobot", robot("acrobot.urdf", &Selection::all()), [0.0, -1.0]),
        (
            "double_pendulum",
            robot("double_pendulum.urdf", &Selection::all()),
            [0.0, -1.0],
        ),
    ]
}

#[test]
fn upright_and_hanging_robots_rest_along_their_own_direction_and_every_target_is_off_the_rest_line() {
    for (name, m, rest) in upright_and_hanging() {
        let frame = TaskFrame::of(&m);
        assert_eq!(frame.x_axis, rest, "{name}");
        assert_eq!(frame.reach, m.total_length());
        for (unit, target) in paper_targets().into_iter().zip(frame.paper_targets()) {
            let degrees = frame.degrees_from_rest_line(target).unwrap();
            assert!(
                degrees >= 10.0,
                "{name}: target {target:?} is {degrees}° off the rest line"
            );
            let back = frame.locate(target);
            assert!(
                (back[0] - unit[0]).abs() < 1e-12 && (back[1] - unit[1]).abs() < 1e-12,
                "{name}"
            );
            let distance = target[0].hypot(target[1]);
            assert!(
                distance <= frame.reach * (1.0 + 1e-9),
                "{name}: {target:?} out of reach"
            );
        }
    }
}

#[test]
fn upright_and_hanging_robots_learn_to_reach_the_papers_targets() {
    // One session per target, seed 1, kinematic: the E1 study of each robot.
    // A target inside the disc no pose reaches (radius: the longest link
    // less the others, the acrobot's 0.34 of its reach) ends at best on
    // that disc's edge; of the others at least 95 % end within 5 % of the
    // reach.
    let study = StudyConfig::new(SessionConfig::default(), paper_targets(), 1, 1);
    for (name, m, _) in upright_and_hanging() {
        let arm = Experiment::new(&m, name, &study).run().unwrap();
        let reach = m.total_length();
        let longest = m.lengths().iter().cloned().fold(0.0, f64::max);
        let inner = (2.0 * longest - reach).max(0.0);
        let (mut reachable, mut reached, mut missed) = (0, 0, Vec::new());
        for s in &arm.sessions {
            let distance = s.target[0].hypot(s.target[1]);
            if distance < inner {
                // The best the arm can do is the disc's edge.
                let best = inner - distance;
                assert!(
                    s.final_error <= best + 0.05 * reach,
                    "{name}: target {:?} inside the disc of radius {inner}: error {} (best {best})",
                    s.target,
                    s.final_error
                );
                continue;
            }
            reachable += 1;
            if s.final_error <= 0.05 * reach {
                reached += 1;
            } else {
                missed.push((s.target, s.final_error / reach));
            }
        }
        println!(
            "{name}: {reached} of {reachable} reachable targets within 5 % of the reach; missed {missed:?}"
        );
        assert!(
            reachable >= 18,
            "{name}: only {reachable} of 20 targets reachable"
        );
        assert!(
            reached as f64 >= 0.95 * reachable as f64,
            "{name}: {reached} of {reachable} reached, missed {missed:?}"
        );
    }
}

#[test]
fn a_target_on_the_rest_line_is_warned_about_and_the_default_one_is_not() {
    let rrbot = robot("rrbot.urdf", &Selection::all());
    let mut plan = LearnPlan::default();
    plan.arm = ArmChoice::Given(Box::new(rrbot.clone()));
    let learning = plan.resolve().unwrap();
    // The default target: a quarter turn from the rest direction (+y).
    let reach = rrbot.total_length();
    assert!(
        (learning.target[0] + 0.85 * reach).abs() < 1e-12,
        "{:?}",
        learning.target
    );
    assert!(learning.target[1].abs() < 1e-12, "{:?}", learning.target);
    assert!(learning.notices().is_empty(), "{:?}", learning.notices());
    // What a request means: a given target is in the plane unless told,
    // the default one in the task frame unless told.
    use pdff::learn::{DEFAULT_TARGET, Target, TargetFrame};
    assert_eq!(
        Target::requested(None, None),
        Target::new(DEFAULT_TARGET, TargetFrame::Task)
    );
    assert_eq!(
        Target::requested(None, Some(TargetFrame::Plane)),
        Target::new(DEFAULT_TARGET, TargetFrame::Plane)
    );
    assert_eq!(
        Target::requested(Some([1.0, 2.0]), None),
        Target::new([1.0, 2.0], TargetFrame::Plane)
    );
    assert_eq!(
        Target::requested(Some([1.0, 2.0]), Some(TargetFrame::Task)),
        Target::new([1.0, 2.0], TargetFrame::Task)
    );
    // A plane target straight above the base: on the rest line.
    plan.target = pdff::learn::Target::new([0.0, 1.11], pdff::learn::TargetFrame::Plane);
    let notices = plan.resolve().unwrap().notices();
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert!(
        notices[0].contains("0.0° from the line of the arm's rest pose"),
        "{}",
        notices[0]
    );
    assert!(notices[0].contains("`target_frame` task"), "{}", notices[0]);
    // The same point given in the task frame is along the rest direction too.
    plan.target = pdff::learn::Target::new([0.6, 0.0], pdff::learn::TargetFrame::Task);
    let learning = plan.resolve().unwrap();
    assert!((learning.target[1] - 0.6 * reach).abs() < 1e-12);
    assert_eq!(learning.notices().len(), 1);
}

#[test]
fn a_small_and_a_large_arm_get_the_same_task() {
    let frames: Vec<(f64, TaskFrame)> = [0.2, 20.0]
        .into_iter()
        .map(|scale| {
            let lengths = [0.5 * scale, 0.3 * scale, 0.2 * scale];
            let mut m = Morphology::from_urdf_str(&planar_arm_urdf("three_link", &lengths)).unwrap();
            // Standing upright, so that the frame is not the plane's.
            m = m.with_link(0, |l| l.rest_angle = 1.0).unwrap();
            (scale, TaskFrame::of(&m))
        })
        .collect();
    let (small, large) = (&frames[0], &frames[1]);
    assert_eq!(small.1.x_axis, large.1.x_axis);
    for (a, b) in small.1.paper_targets().iter().zip(large.1.paper_targets()) {
        for k in 0..2 {
            assert!((a[k] / small.0 - b[k] / large.0).abs() < 1e-12, "{a:?} {b:?}");
        }
    }
}

/// The robots of the guide's table, with their sub-chains.
fn guide_robots() -> Vec<(&'static str, Morphology)> {
    vec![
        (
            "UR-like (shoulder lift, elbow, wrist 1)",
            robot(
                "ur_like.urdf",
                &Selection::joints(["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"]),
            ),
        ),
        (
            "Panda-like (joints 2, 4, 6)",
            robot(
                "panda_like.urdf",
                &Selection::joints(["panda_joint2", "panda_joint4", "panda_joint6"]),
            ),
        ),
        (
            "iiwa-like (joints 2, 4, 6)",
            robot(
                "iiwa_like.urdf",
                &Selection::joints(["joint2", "joint4", "joint6"]),
            ),
        ),
        ("acrobot", robot("acrobot.urdf", &Selection::all())),
        ("rrbot", robot("rrbot.urdf", &Selection::all())),
        (
            "double pendulum",
            robot("double_pendulum.urdf", &Selection::all()),
        ),
    ]
}

/// Final errors (share of the reach) of one kinematic session per target,
/// seed 1, the paper's preset.
fn shares(m: &Morphology, targets: &[[f64; 2]]) -> Vec<f64> {
    let reach = m.total_length();
    targets
        .iter()
        .map(|&t| {
            let record = pdff::study::Session::new(m, t, SessionConfig::default(), 1)
                .unwrap()
                .run(&mut [])
                .unwrap();
            record.final_error / reach
        })
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// The table of the guide's robots chapter ("The task in the robot's own
/// frame"): the paper's grid scaled by the reach in plane coordinates (what
/// pdff did before the task frame) against the grid in the task frame.
fn task_frame_table() -> String {
    let mut out = String::from(
        "| robot | rest direction | within 5 % of reach: plane grid | within 5 %: task frame | median error (% of reach): plane grid | task frame |\n|---|---|---|---|---|---|\n",
    );
    for (name, m) in guide_robots() {
        let frame = TaskFrame::of(&m);
        let reach = m.total_length();
        let plane: Vec<[f64; 2]> = paper_targets()
            .iter()
            .map(|u| [u[0] * reach, u[1] * reach])
            .collect();
        let (before, after) = (shares(&m, &plane), shares(&m, &frame.paper_targets()));
        let within = |v: &[f64]| v.iter().filter(|&&e| e <= 0.05).count();
        let r = |x: f64| pdff::output::rounded(x, 4);
        out.push_str(&format!(
            "| {name} | ({}, {}) | {} of 20 | {} of 20 | {} | {} |\n",
            r(frame.x_axis[0]),
            r(frame.x_axis[1]),
            within(&before),
            within(&after),
            pdff::output::rounded(100.0 * median(before), 2),
            pdff::output::rounded(100.0 * median(after), 2),
        ));
    }
    out
}

#[test]
fn the_guides_task_frame_table_is_what_the_code_computes() {
    guide_block_is(
        "robots",
        "<!-- task-frame table: tests/library/frame.rs -->\n",
        "<!-- end of task-frame table -->",
        &task_frame_table(),
        "task-frame table",
        "cargo test --test library frame::",
    );
}
