//! The paper's analyses E2 (sensitivity) and E3 (interactions) on the
//! shipped arms.

mod common;

use common::root;
use pdff::analysis::{interactions, sensitivity};
use pdff::prelude::*;

fn arm(name: &str) -> Arm {
    Arm::new(&Morphology::from_file(root().join(format!("urdf/{name}.urdf"))).unwrap())
}

#[test]
fn sensitivity_decreases_from_proximal_to_distal_on_every_paper_arm() {
    for name in ["human", "equidistant", "inverted_human"] {
        let s = sensitivity(&arm(name), &paper_targets(), std::f64::consts::PI / 10.0);
        eprintln!("{name}: {s:?}");
        assert!(s.windows(2).all(|w| w[0] > w[1]), "{name}: {s:?}");
        assert!(
            s[5] > 0.0,
            "{name}: turning towards the targets always helps: {s:?}"
        );
    }
}

#[test]
fn interaction_medians_are_ordered_human_equidistant_inverted() {
    let medians: Vec<f64> = ["human", "equidistant", "inverted_human"]
        .iter()
        .map(|n| {
            let r = interactions(&arm(n), &paper_targets(), 100, std::f64::consts::PI / 10.0, 1);
            eprintln!(
                "{n}: median {:.3}, (1,3) {:.3}, (1,6) {:.3}",
                r.median, r.ratio[0][2], r.ratio[0][5]
            );
            r.median
        })
        .collect();
    assert!(medians[0] > medians[1] && medians[1] > medians[2], "{medians:?}");
}
