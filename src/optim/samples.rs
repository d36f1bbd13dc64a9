//! The samples of one update: `K` parameter vectors in one contiguous buffer.

use crate::error::OptimizerError;

/// `K` parameter vectors of `dim` numbers each, row after row in one
/// contiguous buffer: what [`PiBB::ask_into`](crate::optim::PiBB::ask_into)
/// fills and [`PiBB::tell_samples`](crate::optim::PiBB::tell_samples)
/// reads. A buffer reused across updates is allocated once.
///
/// ```
/// use pdff::optim::Samples;
///
/// let s = Samples::from_rows(&[vec![1.0, 2.0], vec![3.0, 4.0]]).unwrap();
/// assert_eq!((s.len(), s.dim()), (2, 2));
/// assert_eq!(s.row(1), Some(&[3.0, 4.0][..]));
/// for theta in &s {
///     assert_eq!(theta.len(), 2);
/// }
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Samples {
    dim: usize,
    data: Vec<f64>,
}

impl Samples {
    /// `count` zero vectors of `dim` numbers.
    pub fn zeros(count: usize, dim: usize) -> Self {
        Self {
            dim,
            data: vec![0.0; count * dim],
        }
    }

    /// The samples `rows` (all of the same length), copied into one buffer.
    pub fn from_rows(rows: &[Vec<f64>]) -> Result<Self, OptimizerError> {
        let dim = rows.first().map_or(0, Vec::len);
        if let Some(index) = rows.iter().position(|r| r.len() != dim) {
            return Err(OptimizerError::DimensionMismatch {
                index,
                got: rows[index].len(),
                expected: dim,
            });
        }
        Ok(Self {
            dim,
            data: rows.concat(),
        })
    }

    /// The number of samples, `K`.
    pub fn len(&self) -> usize {
        self.data.len().checked_div(self.dim).unwrap_or(0)
    }

    /// Whether there is no sample.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The length of each sample.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Sample `k`, if there is one.
    pub fn row(&self, k: usize) -> Option<&[f64]> {
        let start = k.checked_mul(self.dim)?;
        self.data.get(start..start.checked_add(self.dim)?)
    }

    /// Every sample, in order.
    pub fn rows(&self) -> std::slice::ChunksExact<'_, f64> {
        self.data.chunks_exact(self.dim.max(1))
    }

    /// All samples, row after row.
    pub fn as_slice(&self) -> &[f64] {
        &self.data
    }

    /// A copy as one `Vec` per sample.
    pub fn to_rows(&self) -> Vec<Vec<f64>> {
        self.rows().map(<[f64]>::to_vec).collect()
    }

    /// Makes room for `count` samples of `dim` numbers (allocating only
    /// when the buffer grows); the contents are unspecified.
    pub(crate) fn resize(&mut self, count: usize, dim: usize) {
        self.dim = dim;
        self.data.resize(count * dim, 0.0);
    }

    /// Every sample, mutably.
    pub(crate) fn rows_mut(&mut self) -> std::slice::ChunksExactMut<'_, f64> {
        self.data.chunks_exact_mut(self.dim.max(1))
    }
}

impl<'a> IntoIterator for &'a Samples {
    type Item = &'a [f64];
    type IntoIter = std::slice::ChunksExact<'a, f64>;
    fn into_iter(self) -> Self::IntoIter {
        self.rows()
    }
}
