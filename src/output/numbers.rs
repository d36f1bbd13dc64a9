//! Numbers as people read them.

/// `x` rounded to `decimals` places for showing, a rounding error around
/// zero shown as 0, not -0 (`+ 0.0` turns -0 into 0): "0.0" and
/// "+0.0000", not "-0.0" and "-0.0000".
pub fn rounded(x: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    (x * scale).round() / scale + 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rounding_error_below_zero_is_shown_as_zero() {
        assert_eq!(format!("{:+.4}", rounded(-1e-17, 4)), "+0.0000");
        assert_eq!(format!("{:.1}", rounded(-0.04, 1)), "0.0");
        assert_eq!(format!("{}", rounded(0.19999999999999998, 6)), "0.2");
        assert_eq!(rounded(-0.1153, 4), -0.1153);
        assert!(rounded(f64::NAN, 2).is_nan());
    }
}
