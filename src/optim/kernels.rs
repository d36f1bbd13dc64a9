//! The inner loops of PI^BB's ask and update, per joint: drawing samples
//! from each joint's Gaussian, accumulating each joint's new mean and
//! covariance from weighted samples, and re-centring the covariances on the
//! new means. Each loop has a twin unrolled for `B` basis functions (2 to
//! 8, what [`PiBB`](crate::optim::PiBB) dispatches to) and one for any
//! number of them; the twins give the same numbers bit for bit.

use crate::optim::distribution::JointDistribution;
use crate::optim::samples::Samples;

/// One joint's scratch vectors, each of the joint's size: a sample's
/// deviation from the old mean, that deviation times the sample's weight,
/// and the new mean while it is accumulated.
pub(super) type JointScratch<'a> = (&'a mut [f64], &'a mut [f64], &'a mut [f64]);

/// Fills `samples` with the mean plus, per sample and joint, `F z` for the
/// joint's `B` standard normal draws `z` (the next `B` of `normals`) and
/// its factor `F` (the first sample is the mean itself when
/// `first_is_mean`, and takes no draws), for `B` basis functions with
/// every loop unrolled; a diagonal factor adds `F(i, i) z_i`.
pub(super) fn draw<const B: usize>(
    joints: &[JointDistribution],
    mean: &[f64],
    first_is_mean: bool,
    normals: &[f64],
    samples: &mut Samples,
) {
    let mut normals = normals.as_chunks::<B>().0.iter();
    for (k, sample) in samples.rows_mut().enumerate() {
        if k == 0 && first_is_mean {
            sample.copy_from_slice(mean);
            continue;
        }
        let blocks = sample.chunks_exact_mut(B).zip(mean.chunks_exact(B));
        for ((joint, (block, centre)), z) in joints.iter().zip(blocks).zip(normals.by_ref()) {
            let (columns, _) = joint.factor.as_chunks::<B>();
            if joint.diagonal_factor {
                for (i, ((s, &c), column)) in block.iter_mut().zip(centre).zip(columns).enumerate() {
                    *s = c + column[i] * z[i];
                }
            } else {
                let mut acc = [0.0f64; B];
                for (column, &zj) in columns.iter().zip(z) {
                    for (a, &f) in acc.iter_mut().zip(column) {
                        *a += f * zj;
                    }
                }
                for ((s, &c), a) in block.iter_mut().zip(centre).zip(acc) {
                    *s = c + a;
                }
            }
        }
    }
}

/// [`draw`] for any number of basis functions.
pub(super) fn draw_any_size(
    joints: &[JointDistribution],
    mean: &[f64],
    first_is_mean: bool,
    normals: &[f64],
    samples: &mut Samples,
) {
    let b = joints.first().map_or(1, |j| j.mean.len());
    let mut normals = normals.chunks_exact(b);
    for (k, sample) in samples.rows_mut().enumerate() {
        sample.copy_from_slice(mean);
        if k == 0 && first_is_mean {
            continue;
        }
        for ((joint, block), z) in joints
            .iter()
            .zip(sample.chunks_exact_mut(b))
            .zip(normals.by_ref())
        {
            let f = &joint.factor;
            for (i, s) in block.iter_mut().enumerate() {
                *s += if joint.diagonal_factor {
                    f[i + i * b] * z[i]
                } else {
                    (0..b).map(|j| f[i + j * b] * z[j]).sum::<f64>()
                };
            }
        }
    }
}

/// Every joint's new mean `Σ_k w_k x_k` and covariance
/// `Σ_k w_k (x_k - old)(x_k - old)'` around its old mean (the diagonal only
/// for a diagonal covariance), samples of weight 0 left out, written into
/// the joints (and the means into `means`): for `B` basis functions, with
/// every loop unrolled. Each entry is accumulated over the samples in order
/// as `+= (w_k d_i) d_j`, `d = x_k - old`, the upper triangle only (then
/// mirrored), as [`accumulate_any_size`] does.
pub(super) fn accumulate<'s, const B: usize, I: Iterator<Item = &'s [f64]> + Clone>(
    joints: &mut [JointDistribution],
    means: &mut [f64],
    samples: I,
    weights: &[f64],
    diagonal: bool,
) {
    for (m, (joint, new_mean)) in joints.iter_mut().zip(means.chunks_exact_mut(B)).enumerate() {
        let mut old = [0.0f64; B];
        old.copy_from_slice(joint.mean.as_slice());
        let mut mean = [0.0f64; B];
        // cov[j][i]: entry (i, j), column-major as the joint's matrix.
        let mut cov = [[0.0f64; B]; B];
        for (s, &wk) in samples.clone().zip(weights) {
            let Some(x) = s
                .get(m * B..(m + 1) * B)
                .and_then(|x| <&[f64; B]>::try_from(x).ok())
            else {
                continue;
            };
            if wk == 0.0 {
                continue;
            }
            let (mut d, mut wd) = ([0.0f64; B], [0.0f64; B]);
            for i in 0..B {
                d[i] = x[i] - old[i];
                wd[i] = wk * d[i];
                mean[i] += wk * x[i];
            }
            if diagonal {
                for j in 0..B {
                    cov[j][j] += wd[j] * d[j];
                }
            } else {
                // The upper triangle (rows 0..=j of column j); mirrored below.
                for (j, (column, &dj)) in cov.iter_mut().zip(&d).enumerate() {
                    for (c, &w) in column[..=j].iter_mut().zip(&wd[..=j]) {
                        *c += w * dj;
                    }
                }
            }
        }
        if !diagonal {
            #[allow(clippy::needless_range_loop)] // rows and columns of `cov` swap
            for j in 0..B {
                for i in 0..j {
                    cov[i][j] = cov[j][i];
                }
            }
        }
        for (target, column) in joint.covariance.as_mut_slice().chunks_exact_mut(B).zip(&cov) {
            target.copy_from_slice(column);
        }
        joint.mean.copy_from_slice(&mean);
        new_mean.copy_from_slice(&mean);
    }
}

/// Moves every joint's covariance, accumulated around its old mean (the
/// joints' means are already the new ones), to the new mean: with weights
/// summing to `s`, `Σ P_k (x_k - new)(x_k - new)' = Σ P_k (x_k - old)(x_k - old)' - s d d'`
/// for `d = new - old` (only the diagonal when `diagonal`).
/// `d` (one joint's size) is scratch, so that the update allocates nothing.
pub(super) fn recentre_covariances(
    joints: &mut [JointDistribution],
    old_mean: &[f64],
    weights: &[f64],
    diagonal: bool,
    d: &mut [f64],
) {
    let s: f64 = weights.iter().sum();
    let b = d.len();
    for (joint, old) in joints.iter_mut().zip(old_mean.chunks_exact(b.max(1))) {
        for ((di, n), o) in d.iter_mut().zip(joint.mean.iter()).zip(old) {
            *di = n - o;
        }
        for j in 0..b {
            for i in 0..b {
                if diagonal && i != j {
                    continue;
                }
                joint.covariance[(i, j)] -= s * d[i] * d[j];
            }
        }
    }
}

/// [`accumulate`] for any number of basis functions, in the caller's
/// buffers.
pub(super) fn accumulate_any_size<'s>(
    joints: &mut [JointDistribution],
    means: &mut [f64],
    samples: impl Iterator<Item = &'s [f64]> + Clone,
    weights: &[f64],
    diagonal: bool,
    (d, wd, mean): JointScratch<'_>,
) {
    let b = mean.len();
    for (m, (joint, new_mean)) in joints.iter_mut().zip(means.chunks_exact_mut(b)).enumerate() {
        mean.fill(0.0);
        let cov = joint.covariance.as_mut_slice();
        cov.fill(0.0);
        for (s, &wk) in samples.clone().zip(weights) {
            if wk == 0.0 {
                continue;
            }
            let x = &s[m * b..(m + 1) * b];
            for i in 0..b {
                d[i] = x[i] - joint.mean[i];
                wd[i] = wk * d[i];
                mean[i] += wk * x[i];
            }
            if diagonal {
                for j in 0..b {
                    cov[j + j * b] += wd[j] * d[j];
                }
            } else {
                for (j, (column, &dj)) in cov.chunks_exact_mut(b).zip(d.iter()).enumerate() {
                    for (c, &w) in column[..=j].iter_mut().zip(wd[..=j].iter()) {
                        *c += w * dj;
                    }
                }
            }
        }
        if !diagonal {
            for j in 0..b {
                for i in 0..j {
                    cov[j + i * b] = cov[i + j * b];
                }
            }
        }
        joint.mean.copy_from_slice(mean);
        new_mean.copy_from_slice(mean);
    }
}
