//! The colours every picture shares: the SVG figures (white background) and
//! the rerun viewer (its dark theme). One place, so that a joint has the
//! same colour in every figure and in the viewer.
//!
//! The six joint colours are Okabe & Ito's colour-blind-safe set without its
//! yellow (invisible on white) and black (invisible on the viewer): from the
//! shoulder, vermillion, orange, bluish green, sky blue, blue and reddish
//! purple. Every colour here has a contrast ratio (WCAG 2) of at least
//! [`MIN_CONTRAST`] against both white and the viewer's dark background
//! [`DARK_BACKGROUND`]; a unit test and the rerun read-back tests hold them
//! to it.

/// An sRGB colour.
pub type Rgb = (u8, u8, u8);

/// The joint colours, proximal (shoulder) first; arms with more joints
/// continue with [`EXTRA_JOINT_COLOURS`].
pub const JOINT_COLOURS: [Rgb; 6] = [
    (213, 94, 0),    // vermillion
    (230, 159, 0),   // orange
    (0, 158, 115),   // bluish green
    (86, 180, 233),  // sky blue
    (0, 114, 178),   // blue
    (204, 121, 167), // reddish purple
];

/// Joints 7 to 10 (Paul Tol's muted olive, teal and rose, and an ochre):
/// distinct from the six and from [`ROLLOUT`], but not designed for
/// colour-blind readers. Joint 11 takes joint 1's colour again.
pub const EXTRA_JOINT_COLOURS: [Rgb; 4] = [(153, 153, 51), (68, 170, 153), (204, 102, 119), (180, 130, 60)];

/// The light neutral of the totals: `Σ λ`, the total cost, the end
/// effector's path and the target.
pub const NEUTRAL: Rgb = (160, 160, 160);

/// The exploratory rollouts, a colour no joint uses (lavender).
pub const ROLLOUT: Rgb = (170, 140, 220);

/// The parts of the cost, in plots: reach, comfort, acceleration, collision
/// (the total is [`NEUTRAL`]).
pub const COST_PARTS: [Rgb; 4] = [(213, 94, 0), (86, 180, 233), (0, 158, 115), (204, 121, 167)];

/// The PI^BB illustration: the distribution before an update (blue), after
/// it (vermillion), and the samples (bluish green).
pub const PIBB_BEFORE: Rgb = JOINT_COLOURS[4];
/// See [`PIBB_BEFORE`].
pub const PIBB_AFTER: Rgb = JOINT_COLOURS[0];
/// See [`PIBB_BEFORE`].
pub const PIBB_SAMPLES: Rgb = JOINT_COLOURS[2];

/// The colour `f` of the way from `a` to `b` (0: `a`, 1: `b`).
pub fn blend(a: Rgb, b: Rgb, f: f64) -> Rgb {
    let f = f.clamp(0.0, 1.0);
    let mix = |x: u8, y: u8| (f64::from(x) + f * (f64::from(y) - f64::from(x))).round() as u8;
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Heat maps of a share (E3's interactions figure): white at no effect,
/// blended towards this blue at the full effect.
pub const HEAT_FULL: Rgb = (51, 102, 255);

/// Diverging scales (the ablation's effects, faded towards white by their
/// size) and the morphology sweep (the r^i family in [`DIVERGING_NEGATIVE`],
/// the paper's arms marked in [`DIVERGING_POSITIVE`]): the two ends of
/// ColorBrewer's colour-blind-safe RdBu scheme. The positive end.
pub const DIVERGING_POSITIVE: Rgb = (178, 24, 43);
/// See [`DIVERGING_POSITIVE`]; the negative end.
pub const DIVERGING_NEGATIVE: Rgb = (33, 102, 172);

/// The background of the rerun viewer's dark theme: black, measured on a
/// screenshot of rerun 0.36's plots and 2-D view (the arm's 3-D view is
/// given this background by the blueprint).
pub const DARK_BACKGROUND: Rgb = (0, 0, 0);

/// White, the SVG figures' background.
pub const WHITE: Rgb = (255, 255, 255);

/// The least contrast ratio every colour of the palette has against both
/// [`WHITE`] and [`DARK_BACKGROUND`].
pub const MIN_CONTRAST: f64 = 2.2;

/// The colour of joint `joint` (0-based).
pub fn joint_colour(joint: usize) -> Rgb {
    let n = JOINT_COLOURS.len() + EXTRA_JOINT_COLOURS.len();
    match joint % n {
        j if j < JOINT_COLOURS.len() => JOINT_COLOURS[j],
        j => EXTRA_JOINT_COLOURS[j - JOINT_COLOURS.len()],
    }
}

/// The relative luminance of an sRGB colour (WCAG 2).
pub fn luminance(c: Rgb) -> f64 {
    let channel = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * channel(c.0) + 0.7152 * channel(c.1) + 0.0722 * channel(c.2)
}

/// The contrast ratio of two colours (WCAG 2): 1 for equal colours, 21 for
/// black on white.
pub fn contrast(a: Rgb, b: Rgb) -> f64 {
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// Black.
pub const BLACK: Rgb = (0, 0, 0);

/// The colour for text on `fill`: black or white, whichever contrasts
/// more (every colour has at least 4.5:1 with one of them, WCAG's level
/// for body text).
pub fn text_on(fill: Rgb) -> Rgb {
    if contrast(fill, BLACK) >= contrast(fill, WHITE) {
        BLACK
    } else {
        WHITE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_on_any_fill_is_readable() {
        assert_eq!(text_on(WHITE), BLACK);
        assert_eq!(text_on(HEAT_FULL), WHITE);
        assert_eq!(text_on(DIVERGING_NEGATIVE), WHITE);
        for end in [HEAT_FULL, DIVERGING_POSITIVE, DIVERGING_NEGATIVE] {
            for k in 0..=20 {
                let fill = blend(WHITE, end, f64::from(k) / 20.0);
                let c = contrast(fill, text_on(fill));
                assert!(c >= 4.5, "{fill:?}: {c}");
            }
        }
    }

    fn all() -> Vec<Rgb> {
        let mut c: Vec<Rgb> = JOINT_COLOURS.into_iter().chain(EXTRA_JOINT_COLOURS).collect();
        c.extend([
            NEUTRAL,
            ROLLOUT,
            HEAT_FULL,
            DIVERGING_POSITIVE,
            DIVERGING_NEGATIVE,
        ]);
        c.extend(COST_PARTS);
        c
    }

    #[test]
    fn every_colour_shows_on_white_and_on_the_dark_theme() {
        for c in all() {
            assert!(
                contrast(c, WHITE) >= MIN_CONTRAST,
                "{c:?} on white: {}",
                contrast(c, WHITE)
            );
            assert!(
                contrast(c, DARK_BACKGROUND) >= MIN_CONTRAST,
                "{c:?} on dark: {}",
                contrast(c, DARK_BACKGROUND)
            );
        }
        assert!((contrast((0, 0, 0), WHITE) - 21.0).abs() < 1e-9);
    }

    #[test]
    fn joints_rollouts_and_totals_never_share_a_colour() {
        let joints: Vec<Rgb> = (0..10).map(joint_colour).collect();
        for (i, a) in joints.iter().enumerate() {
            for b in &joints[i + 1..] {
                assert_ne!(a, b);
            }
            assert_ne!(*a, ROLLOUT);
            assert_ne!(*a, NEUTRAL);
        }
        assert_eq!(joint_colour(10), joint_colour(0));
    }
}
