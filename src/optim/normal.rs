//! Standard normal draws in batches: a 256-layer ziggurat (Marsaglia and
//! Tsang, 2000) fed by one 64-bit word per draw.
//!
//! An update draws `K x dim` normals at once (600 in the paper), so the
//! generator works on a whole slice: each draw takes one word from the
//! stream, its low 8 bits choose a layer and its top 53 bits a uniform in
//! `[-1, 1)`; about 99 % of the draws end there, with one multiplication
//! and one comparison. The rest (the wedges beside each layer and the
//! tail beyond `r = 3.654...`) take more words from the same stream. The
//! numbers depend only on the stream's words, so a seed fixes them on any
//! machine whose `exp` and `ln` round the tables alike (the tables are
//! built once, at first use, from `r` and the layers' common area).

use std::sync::LazyLock;

use rand::Rng;

/// The number of layers of the ziggurat.
const LAYERS: usize = 256;
/// Where the base layer's tail begins: the ziggurat of 256 layers of equal
/// area under `exp(-x^2 / 2)` has its widest rectangle end here.
const R: f64 = 3.654_152_885_361_009;
/// `2^-52`: turns 53 random bits into a uniform in `[0, 2)`.
const TWO_TO_MINUS_52: f64 = 1.0 / (1u64 << 52) as f64;
/// `2^-53`: turns 53 random bits into a uniform in `[0, 1)`.
const TWO_TO_MINUS_53: f64 = 1.0 / (1u64 << 53) as f64;

/// The layers: `x[i]` is the right edge of layer `i` (decreasing, `x[1] =
/// R`, `x[LAYERS] = 0`; `x[0]` is the base layer's width as if its tail
/// were a rectangle), `f[i] = exp(-x[i]^2 / 2)`.
struct Tables {
    x: [f64; LAYERS + 1],
    f: [f64; LAYERS + 1],
}

impl Tables {
    /// The layer and the point of one word: the low 8 bits choose the
    /// layer `i`, the top 53 a uniform `u` in `[-1, 1)`; the point is
    /// `u x[i]`.
    #[inline(always)]
    fn point(&self, bits: u64) -> (usize, f64) {
        let i = (bits & 0xff) as usize;
        (i, (((bits >> 11) as f64) * TWO_TO_MINUS_52 - 1.0) * self.x[i])
    }
}

/// `exp(-x^2 / 2)`, the unnormalised density.
fn density(x: f64) -> f64 {
    (-0.5 * x * x).exp()
}

/// `∫_r^∞ exp(-x^2 / 2) dx`, for `r` of about 3 or more: `exp(-r^2/2)`
/// times Mills' ratio, from its continued fraction
/// `1 / (r + 1 / (r + 2 / (r + 3 / (r + ...))))`, evaluated from the 200th
/// term back (far more than the 1e-17 it needs at `r = 3.65`).
fn tail_area(r: f64) -> f64 {
    let mut fraction = r;
    for k in (1..=200).rev() {
        fraction = r + f64::from(k) / fraction;
    }
    density(r) / fraction
}

static TABLES: LazyLock<Tables> = LazyLock::new(|| {
    // Every layer has the base layer's area: the rectangle up to R plus
    // the tail.
    let area = R * density(R) + tail_area(R);
    let mut x = [0.0; LAYERS + 1];
    let mut f = [0.0; LAYERS + 1];
    x[0] = area / density(R);
    x[1] = R;
    for i in 2..LAYERS {
        // The layer below ends at height f(x[i-1]); this one is area /
        // x[i-1] higher.
        x[i] = (-2.0 * (area / x[i - 1] + density(x[i - 1])).ln()).sqrt();
    }
    x[LAYERS] = 0.0;
    for (fi, &xi) in f.iter_mut().zip(&x) {
        *fi = density(xi);
    }
    f[0] = 0.0;
    Tables { x, f }
});

/// How many words [`fill_standard_normal`] takes from the stream at once.
const BATCH: usize = 64;

/// Fills `out` with independent standard normal draws from `rng`. The
/// words are taken `BATCH` (64) at a time, one per draw, in a loop that
/// keeps the generator's state in registers; the few draws that need more
/// (about 1 %) take them from the stream after their batch's words. The
/// same stream and the same length of `out` give the same numbers.
pub(crate) fn fill_standard_normal<R: Rng + ?Sized>(rng: &mut R, out: &mut [f64]) {
    let t = &*TABLES;
    let mut words = [0u64; BATCH];
    for chunk in out.chunks_mut(BATCH) {
        let words = &mut words[..chunk.len()];
        for w in words.iter_mut() {
            *w = rng.next_u64();
        }
        for (z, &bits) in chunk.iter_mut().zip(words.iter()) {
            let (i, x) = t.point(bits);
            *z = if x.abs() < t.x[i + 1] {
                x
            } else {
                beyond_the_rectangle(rng, t, i, x)
            };
        }
    }
}

/// The slow path of a draw whose point `x` of layer `i` lies outside the
/// part of the layer that is wholly under the curve: the tail for the
/// base layer, the wedge test otherwise, and a fresh draw when rejected.
#[cold]
fn beyond_the_rectangle<R: Rng + ?Sized>(rng: &mut R, t: &Tables, mut i: usize, mut x: f64) -> f64 {
    loop {
        if i == 0 {
            // Marsaglia's tail method beyond R.
            loop {
                let a = -uniform_open(rng).ln() / R;
                let b = -uniform_open(rng).ln();
                if 2.0 * b >= a * a {
                    return if x < 0.0 { -(R + a) } else { R + a };
                }
            }
        }
        let height = t.f[i] + (t.f[i + 1] - t.f[i]) * uniform_open(rng);
        if height < density(x) {
            return x;
        }
        (i, x) = t.point(rng.next_u64());
        if x.abs() < t.x[i + 1] {
            return x;
        }
    }
}

/// A uniform in `(0, 1]` from one word's top 53 bits.
fn uniform_open<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    ((rng.next_u64() >> 11) as f64 + 1.0) * TWO_TO_MINUS_53
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;

    /// `P(Z <= z)` for a standard normal, by Simpson's rule on the density
    /// from 0 (fine enough for a chi-square test's bins).
    fn cdf(z: f64) -> f64 {
        let n = 2000;
        let h = z.abs() / n as f64;
        let mut s = density(0.0) + density(z.abs());
        for k in 1..n {
            s += density(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        let half = s * h / 3.0 / (2.0 * std::f64::consts::PI).sqrt();
        if z < 0.0 { 0.5 - half } else { 0.5 + half }
    }

    #[test]
    fn the_layers_have_equal_areas_and_end_at_the_peak() {
        let t = &*TABLES;
        let area = R * density(R) + tail_area(R);
        // The common area, against Marsaglia and Tsang's published value
        // (given to 12 digits, from an R of their own rounding).
        assert!((area - 4.928_673_233_99e-3).abs() < 1e-13, "{area}");
        for i in 1..LAYERS - 1 {
            let a = t.x[i] * (t.f[i + 1] - t.f[i]);
            assert!((a - area).abs() < 1e-9 * area, "layer {i}: {a} against {area}");
            assert!(t.x[i + 1] < t.x[i]);
        }
        // The top layer's cap reaches the peak with about the same area.
        let cap = t.x[LAYERS - 1] * (1.0 - t.f[LAYERS - 1]);
        assert!((cap - area).abs() < 1e-6 * area, "{cap} against {area}");
        assert_eq!(t.f[LAYERS], 1.0);
    }

    #[test]
    fn draws_follow_the_standard_normal() {
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(11);
        let n = 2_000_000;
        let mut z = vec![0.0; n];
        fill_standard_normal(&mut rng, &mut z);
        let mean = z.iter().sum::<f64>() / n as f64;
        let var = z.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        let kurtosis = z.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / n as f64 / (var * var);
        // Standard errors: 0.0007, 0.001 and 0.0035 at this n.
        assert!(mean.abs() < 0.004, "mean {mean}");
        assert!((var - 1.0).abs() < 0.006, "variance {var}");
        assert!((kurtosis - 3.0).abs() < 0.02, "kurtosis {kurtosis}");
        // Chi-square over 60 bins of width 0.1 from -3 to 3 plus the two
        // tails: 61 degrees of freedom, so 100 is beyond its 99.8th
        // percentile.
        let edges: Vec<f64> = (0..=60).map(|k| -3.0 + 0.1 * k as f64).collect();
        let mut counts = vec![0usize; edges.len() + 1];
        for &x in &z {
            counts[edges.partition_point(|&e| e <= x)] += 1;
        }
        let mut chi2 = 0.0;
        for (b, &observed) in counts.iter().enumerate() {
            let lo = if b == 0 { 0.0 } else { cdf(edges[b - 1]) };
            let hi = if b == edges.len() { 1.0 } else { cdf(edges[b]) };
            let expected = (hi - lo) * n as f64;
            chi2 += (observed as f64 - expected).powi(2) / expected;
        }
        assert!(chi2 < 100.0, "chi-square {chi2}");
        // The tail method: P(|Z| > R) = 2.58e-4, 516 of 2e6 (sd 23).
        let beyond = z.iter().filter(|x| x.abs() > R).count();
        assert!((420..620).contains(&beyond), "{beyond} beyond R");
        assert!(z.iter().all(|x| x.is_finite()));
        // Both signs beyond R, and farther than R.
        assert!(z.iter().any(|&x| x > R + 0.5) && z.iter().any(|&x| x < -R - 0.5));
    }

    #[test]
    fn the_same_stream_gives_the_same_draws() {
        let mut a = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(5);
        let mut b = a.clone();
        let (mut x, mut y) = ([0.0; 1000], [0.0; 1000]);
        fill_standard_normal(&mut a, &mut x);
        fill_standard_normal(&mut b, &mut y);
        assert_eq!(x.map(f64::to_bits), y.map(f64::to_bits));
        // The generator moved on by at least one word per draw.
        fill_standard_normal(&mut a, &mut y);
        assert_ne!(x.map(f64::to_bits), y.map(f64::to_bits));
    }

    #[test]
    fn successive_draws_are_uncorrelated() {
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(3);
        let mut z = vec![0.0; 400_000];
        fill_standard_normal(&mut rng, &mut z);
        let lag1 = z.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / (z.len() - 1) as f64;
        // Standard error 0.0016.
        assert!(lag1.abs() < 0.008, "lag-1 correlation {lag1}");
    }
}
