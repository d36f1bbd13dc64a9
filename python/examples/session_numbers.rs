//! One learning session run by the Rust library itself, its numbers
//! printed exactly (`{:?}` of an `f64` reads back as the same bits): the
//! paper preset, the built-in human arm, target (0, 0.85), seed 7.
//!
//! ```sh
//! cargo run -p pdff-python --example session_numbers
//! ```
//!
//! `python/tests/test_pdff.py` runs it and checks that `pdff.Session`
//! gives the same numbers from Python.

use pdff::model::{Morphology, PaperArm};
use pdff::study::{Preset, Session};

fn main() -> Result<(), pdff::error::Error> {
    let human = Morphology::paper(PaperArm::Human)?;
    let record = Session::new(&human, [0.0, 0.85], Preset::Paper.config(), 7)?.run(&mut [])?;
    // One line per update: its lambdas; then the final cost and tip.
    for lambdas in &record.lambdas {
        let row: Vec<String> = lambdas.iter().map(|l| format!("{l:?}")).collect();
        println!("lambdas {}", row.join(" "));
    }
    println!("final_cost {:?}", record.final_cost.total());
    println!("tip {:?} {:?}", record.final_tip[0], record.final_tip[1]);
    Ok(())
}
