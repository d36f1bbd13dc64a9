//! Any bytes into the URDF loader: it must return a morphology that obeys
//! its invariants, and that becomes an arm, or a typed error; never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pdff::model::Morphology;
use pdff::sim::Arm;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(m) = Morphology::from_urdf_str(text) {
        // Editing nothing re-checks every invariant of the loaded arm.
        if let Err(e) = m.with_joint(0, |_| ()) {
            panic!("the loader accepted an invalid morphology: {e}");
        }
        let arm = Arm::new(&m).expect("a valid morphology builds");
        let tip = arm.end_effector(&vec![0.1; m.dofs()]).expect("one angle per joint");
        assert!(tip.iter().all(|x| x.is_finite()), "end effector {tip:?}");
    }
});
