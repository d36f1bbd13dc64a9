//! `pdff simulate`: a free motion written as CSV, and the gravity options.

use crate::helpers::*;

#[test]
fn simulate_writes_the_motion_and_its_energy_as_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("swing.csv");
    // The guide's pendulum run: released horizontal, 20 s at the default step.
    let o = pdff(&[
        "simulate",
        "--urdf",
        "urdf/robots/pendulum.urdf",
        "--angles",
        "1.5707963267948966",
        "--seconds",
        "20",
        "--out",
        csv.to_str().unwrap(),
    ]);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{out}\n{err}");
    assert!(
        out.contains("gravity (world) [0.0, -9.81] m/s² in the plane"),
        "{out}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("time,angle_pivot,velocity_pivot,tip_x,tip_y,kinetic,potential,energy")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 1001, "the release and 1000 steps of 0.02 s");
    // Released horizontal: the tip at the pivot's height, 1 m out; nothing moving.
    assert!(rows[0][3].abs() > 0.999 && rows[0][4].abs() < 1e-6 && rows[0][5] == 0.0);
    // energy = kinetic + potential, on every row.
    assert!(rows.iter().all(|r| (r[7] - (r[5] + r[6])).abs() < 1e-12));
    // The period from the CSV: 4 √(I / (m g d)) K(sin 45°) = 1.9333 s.
    let crossings: Vec<f64> = rows
        .windows(2)
        .filter(|w| w[0][1] < 0.0 && w[1][1] >= 0.0)
        .map(|w| w[0][0] + (w[1][0] - w[0][0]) * -w[0][1] / (w[1][1] - w[0][1]))
        .collect();
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    assert!((period / 1.93330 - 1.0).abs() < 0.005, "period {period}");
}

#[test]
fn gravity_is_world_by_default_and_a_bare_gravity_flag_is_the_plane_rule() {
    for (args, expected) in [
        (vec![], "[0.0, -9.81]"),
        (vec!["--gravity", "off"], "[0.0, 0.0]"),
        (vec!["--gravity", "world"], "[0.0, -9.81]"),
        (vec!["--gravity"], "[0.0, -9.81]"),
    ] {
        let mut a = vec![
            "simulate",
            "--urdf",
            "urdf/robots/acrobot.urdf",
            "--seconds",
            "0.1",
        ];
        a.extend(args.iter().copied());
        let (out, err) = text(&pdff(&a));
        assert!(
            out.contains(&format!("{expected} m/s² in the plane")),
            "{args:?}: {out}\n{err}"
        );
    }
    // The paper's arm lies on a table: the world's gravity is none in its plane,
    // `--gravity` alone (the plane rule) stands it up.
    let (out, _) = text(&pdff(&["simulate", "--seconds", "0.1"]));
    assert!(out.contains("gravity (world) [0.0, 0.0] m/s²"), "{out}");
    let (out, _) = text(&pdff(&["simulate", "--seconds", "0.1", "--gravity"]));
    assert!(out.contains("gravity (plane) [0.0, -9.81] m/s²"), "{out}");
    // Bad input: one angle per joint, a finite duration.
    fails_with(
        &pdff(&["simulate", "--angles", "0.1,0.2", "--seconds", "1"]),
        2,
        &["angles", "one per joint"],
    );
    fails_with(&pdff(&["simulate", "--seconds", "0"]), 2, &["seconds"]);
    fails_with(&pdff(&["simulate", "--gravity", "sideways"]), 2, &["sideways"]);
}

/// One row of the dynamic chapter's table of rapier against closed-form
/// mechanics: the command, what it measures, the closed form and rapier's
/// value, as `pdff simulate` prints them.
fn mechanics_row(args: &str, what: &str, closed: f64, unit: &str) -> String {
    let argv: Vec<&str> = args.split(' ').collect();
    let o = pdff(&argv);
    let (out, err) = text(&o);
    assert!(o.status.success(), "pdff {args}: {err}");
    // The number after `what`'s label in the output, e.g. "period 1.93333 s".
    let (label, pattern) = match what {
        "period" => ("period ", " s"),
        "amplitude rate" => ("amplitude rate ", " /s"),
        _ => ("= ", " % of the largest kinetic energy"),
    };
    let at = out.find(label).unwrap_or_else(|| panic!("{label} in: {out}"));
    let rest = &out[at + label.len()..];
    let value_text = &rest[..rest
        .find(pattern)
        .unwrap_or_else(|| panic!("{pattern} in: {out}"))];
    let value: f64 = value_text.parse().unwrap();
    if what == "energy drift" {
        format!(
            "| `pdff {args}` | largest change of the energy | 0 | {value_text} % of the largest kinetic energy |"
        )
    } else {
        format!(
            "| `pdff {args}` | {what} | {closed:.5} {unit} | {value:.5} {unit} ({:+.3} %) |",
            100.0 * (value / closed - 1.0)
        )
    }
}

#[test]
// 1.5708 is what the guide's command types, not π/2.
#[allow(clippy::approx_constant)]
fn the_guides_mechanics_table_is_what_pdff_simulate_measures() {
    use pdff::sim::{STANDARD_GRAVITY, pendulum_period};
    // The test pendulum: a 1 kg, 1 m rod, I = 1/3 kg m² about its pivot,
    // its centre of mass d = 0.5 m below it; the damped one has c = 0.05 N m s.
    let (inertia, mgd) = (1.0 / 3.0, 0.5 * STANDARD_GRAVITY);
    let guide = std::fs::read_to_string("src/guide/dynamic.md").unwrap();
    let single = "simulate --urdf urdf/robots/pendulum.urdf --seconds 20 --angles";
    let double = "simulate --urdf urdf/robots/double_pendulum.urdf --seconds 20 --angles 0.5,0.25";
    let mut rows = vec![
        mechanics_row(
            &format!("{single} 0.0873"),
            "period",
            pendulum_period(inertia, mgd, 0.0873),
            "s",
        ),
        mechanics_row(
            &format!("{single} 1.5708"),
            "period",
            pendulum_period(inertia, mgd, 1.5708),
            "s",
        ),
        mechanics_row(
            "simulate --urdf urdf/robots/damped_pendulum.urdf --seconds 20 --angles 0.0524",
            "amplitude rate",
            -0.05 / (2.0 * inertia),
            "/s",
        ),
    ];
    for steps in [
        "1 --solver-iterations 1",
        "4 --solver-iterations 4",
        "10 --solver-iterations 10",
        "50 --solver-iterations 10",
    ] {
        rows.push(mechanics_row(
            &format!("{single} 1.5708 --substeps {steps}"),
            "energy drift",
            0.0,
            "",
        ));
    }
    for steps in [
        "1 --solver-iterations 1",
        "10 --solver-iterations 10",
        "50 --solver-iterations 10",
        "50 --solver-iterations 50",
    ] {
        rows.push(mechanics_row(
            &format!("{double} --substeps {steps}"),
            "energy drift",
            0.0,
            "",
        ));
    }
    let missing: Vec<&String> = rows.iter().filter(|r| !guide.contains(r.as_str())).collect();
    assert!(
        missing.is_empty(),
        "src/guide/dynamic.md should have these rows, as measured now:\n{}",
        rows.join("\n")
    );
}
