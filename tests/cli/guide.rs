//! The guide's command-line transcripts (` ```console ` blocks of
//! `src/guide/*.md`) are what the real binary prints: trycmd runs every
//! `$ pdff ...` line and compares its output (`[..]` matches run times,
//! `...` whole lines). A chapter with a `CHAPTER.out/` folder runs in an
//! empty temporary folder (its transcripts write files); the others run in
//! the crate's root, where the test robots' files are.
//!
//! After a change of what pdff prints: `TRYCMD=overwrite cargo test --test
//! cli guide` rewrites the transcripts (then read the diff).

#[test]
fn the_guides_transcripts_are_what_pdff_prints() {
    trycmd::TestCases::new()
        .register_bin("pdff", std::path::Path::new(env!("CARGO_BIN_EXE_pdff")))
        .case("src/guide/*.md");
}
