//! The colours every picture shares: the SVG figures and the rerun viewer.

/// The colour of joint `joint` (0-based): shoulder dark red through the
/// spectrum to the distal joints in blue and purple, cycling after ten.
pub fn joint_colour(joint: usize) -> (u8, u8, u8) {
    const COLOURS: [(u8, u8, u8); 10] = [
        (178, 24, 43),
        (239, 138, 98),
        (240, 200, 60),
        (102, 189, 99),
        (67, 147, 195),
        (33, 102, 172),
        (118, 42, 131),
        (194, 165, 207),
        (140, 81, 10),
        (128, 128, 128),
    ];
    COLOURS[joint % COLOURS.len()]
}
