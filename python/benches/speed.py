"""Speed of the pdff Python bindings, side by side with the alternatives.

This script measures, in one run on the machine it runs on:

Problem A -- the paper's 30-dimensional PI^BB problem (6 blocks of 5 weights,
K = 20 samples per update, 100 updates) on the quadratic cost
``f(x) = sum((x - t)**2)`` with ``t = arange(30) / 30``, starting at zeros.
It times one update (ask + K cost evaluations + tell) for

1. ``pdff.PiBB`` driven from Python (costs evaluated in one numpy call),
2. pycma's ``CMAEvolutionStrategy`` (costs evaluated one sample at a time,
   the way pycma is usually driven),
3. a plain numpy PI^BB written below in a few dozen lines
   (``numpy_pibb_update``, costs evaluated in one numpy call).

Each figure is the median of 5 timed 100-update runs, after one warm-up run,
divided by 100 (the fastest and slowest runs are printed too). Building the
optimiser is outside the timed region. The last column, f at the final mean,
is a sanity check, not a race: PI^BB's eigenvalue floor keeps it exploring,
so it settles near f ~ 0.8, while CMA-ES keeps shrinking its step size.

Problem B -- the paper's reaching session: ``pdff.Session(human arm, target
(0, 0.85)).run()``, 100 updates x 20 rollouts on a 6-joint arm. It reports
the median of 20 sessions after one warm-up, in milliseconds. The Rust
library's own figure (from ``cargo bench --bench rollout``, criterion group
"session") can be given with ``--rust-ms`` to print beside it.

Run it from the repository root with::

    python python/benches/speed.py
    python python/benches/speed.py --rust-ms X     # X: criterion ms/session

It needs numpy, pdff and pycma (``pip install cma``) and takes well under
a minute. It runs numpy's BLAS on one thread (see below; override with
``OPENBLAS_NUM_THREADS=2 python python/benches/speed.py``). Timings on a
shared or busy machine are slower and noisier; the printed load average and
the min-max columns show when that happened.
"""

import argparse
import datetime
import os
import platform
import statistics
import sys
import time

# One BLAS thread, set before numpy is imported. The matrices here are tiny
# (5x5 per block, 30x30 for pycma), so threads cannot help, and on a 2-core
# machine with anything else running, OpenBLAS's worker threads make pycma
# several times slower and its timings erratic (1 ms to 14 ms per update
# seen). setdefault: an explicit OPENBLAS_NUM_THREADS=... still wins.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import cma  # noqa: E402  (imported after the thread setting, on purpose)
import numpy as np  # noqa: E402

import pdff  # noqa: E402

# ---------------------------------------------------------------------------
# The problem
# ---------------------------------------------------------------------------

BLOCKS = [5] * 6  # 6 joints x 5 basis-function weights
DIM = sum(BLOCKS)  # 30
K = 20  # samples per update
UPDATES = 100  # updates per run
SIGMA2 = 0.05  # initial variance, also the eigenvalue floor (the paper's)
H = 10.0  # PI^BB eliteness

REPEATS_A = 5  # timed 100-update runs per optimiser
REPEATS_B = 20  # timed sessions

TARGET = np.arange(DIM) / DIM  # the optimum of the quadratic cost


def f(x):
    """The cost of one parameter vector: squared distance to TARGET."""
    return float(np.sum((x - TARGET) ** 2))


def f_batch(X):
    """The costs of K parameter vectors (rows of X) in one numpy call."""
    return ((X - TARGET) ** 2).sum(axis=1)


# ---------------------------------------------------------------------------
# 1. pdff from Python
# ---------------------------------------------------------------------------


def make_pdff():
    return pdff.PiBB(np.zeros(DIM), blocks=BLOCKS, seed=1)


def run_pdff(opt):
    """UPDATES updates of pdff's PI^BB; returns the final mean."""
    for _ in range(UPDATES):
        X = opt.ask()  # (K, DIM) numpy array
        opt.tell(f_batch(X))
    return opt.mean


# ---------------------------------------------------------------------------
# 2. pycma
# ---------------------------------------------------------------------------


def make_cma():
    # sigma0 = sqrt(0.05) = 0.2236, the same initial spread as PI^BB.
    return cma.CMAEvolutionStrategy(
        np.zeros(DIM), 0.2236, {"popsize": K, "verbose": -9, "seed": 1}
    )


def run_cma(es):
    """UPDATES updates of pycma; returns the final mean."""
    for _ in range(UPDATES):
        X = es.ask()  # a list of K numpy vectors
        es.tell(X, [f(x) for x in X])
    return es.mean


# ---------------------------------------------------------------------------
# 3. Plain numpy PI^BB
# ---------------------------------------------------------------------------


def make_numpy():
    """The state of a block-wise PI^BB: a mean and a covariance per block."""
    return {
        "rng": np.random.default_rng(1),
        "means": [np.zeros(n) for n in BLOCKS],
        "covs": [SIGMA2 * np.eye(n) for n in BLOCKS],
    }


def numpy_pibb_update(state, cost_batch):
    """One PI^BB update: sample, evaluate, reweight, refit each block."""
    rng, means, covs = state["rng"], state["means"], state["covs"]

    # Sample K perturbations per block, x = mean + L z with L L^T = cov.
    # (rng.multivariate_normal gives the same distribution, but it runs an
    # SVD on every call and would dominate this function's time.)
    samples = [
        m + rng.standard_normal((K, len(m))) @ np.linalg.cholesky(c).T
        for m, c in zip(means, covs)
    ]
    X = np.hstack(samples)  # (K, DIM): each row a full parameter vector

    # Evaluate all K samples in one call.
    costs = cost_batch(X)

    # PI^BB weights: exponentiated, range-normalised costs, summing to 1.
    cmin, cmax = costs.min(), costs.max()
    span = cmax - cmin if cmax > cmin else 1.0
    w = np.exp(-H * (costs - cmin) / span)
    w /= w.sum()

    # Per block: reward-weighted mean, and covariance around the *old* mean,
    # with its eigenvalues floored at SIGMA2 so exploration never dies out.
    for b, x in enumerate(samples):
        d = x - means[b]  # (K, n) deviations from the old mean
        means[b] = w @ x
        cov = (w[:, None] * d).T @ d  # sum_k w_k d_k d_k^T
        vals, vecs = np.linalg.eigh(cov)
        covs[b] = (vecs * np.maximum(vals, SIGMA2)) @ vecs.T
    return costs


def run_numpy(state):
    """UPDATES updates of the numpy PI^BB; returns the final mean."""
    for _ in range(UPDATES):
        numpy_pibb_update(state, f_batch)
    return np.concatenate(state["means"])


# ---------------------------------------------------------------------------
# Timing
# ---------------------------------------------------------------------------


def time_runs(make, run, repeats):
    """Median wall time (s) of `repeats` runs, after one untimed warm-up.

    Each run gets a fresh optimiser from `make()`, built outside the timed
    region, so only the updates themselves are measured. Returns the median
    time, the fastest and slowest run, and the final mean of the last run
    (to check it did converge).
    """
    run(make())  # warm-up: imports, caches, first-call costs
    times = []
    for _ in range(repeats):
        opt = make()
        t0 = time.perf_counter()
        mean = run(opt)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), max(times), mean


def time_session(repeats):
    """Median wall time (s) of the paper's human-arm session, after a warm-up."""
    human = pdff.Morphology.paper("human")

    def one():
        return pdff.Session(human, (0, 0.85)).run()

    result = one()  # warm-up
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = one()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), max(times), result


# ---------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--rust-ms",
        type=float,
        default=None,
        metavar="X",
        help="the Rust library's ms per session (from criterion), "
        "printed beside the Python figure",
    )
    args = parser.parse_args()

    print("## Environment\n")
    print(f"- date: {datetime.datetime.now().isoformat(timespec='seconds')}")
    print(f"- Python: {platform.python_version()} ({sys.executable})")
    print(f"- platform: {platform.platform()}")
    print(f"- os.cpu_count(): {os.cpu_count()}")
    # A busy machine slows every column; the load average says how busy.
    print(f"- load average (1, 5, 15 min): {os.getloadavg()}")
    print(f"- numpy: {np.__version__}")
    print(f"- OPENBLAS_NUM_THREADS: {os.environ['OPENBLAS_NUM_THREADS']}")
    print(f"- cma: {cma.__version__}")
    print(f"- pdff: {pdff.__version__}")
    print()

    # Problem A ------------------------------------------------------------
    contenders = [
        ("pdff.PiBB (from Python)", make_pdff, run_pdff),
        ("pycma CMAEvolutionStrategy", make_cma, run_cma),
        ("numpy PI^BB (numpy_pibb_update)", make_numpy, run_numpy),
    ]
    rows = []
    for name, make, run in contenders:
        median, fastest, slowest, mean = time_runs(make, run, REPEATS_A)
        us = 1e6 / UPDATES  # seconds per run -> µs per update
        spread = f"{fastest * us:.1f}–{slowest * us:.1f}"
        rows.append((name, median * us, spread, f(np.asarray(mean))))
    pdff_us = rows[0][1]

    print(
        f"## Problem A: {DIM}-D PI^BB problem, {len(BLOCKS)} blocks x "
        f"{BLOCKS[0]}, K = {K}, {UPDATES} updates\n"
    )
    print(
        f"Median of {REPEATS_A} runs after one warm-up; "
        "one update = ask + K cost evaluations + tell.\n"
    )
    print(
        "| Implementation | µs per update | min–max | pdff speed-up "
        "| f(mean) after 100 updates |"
    )
    print("|---|---:|---:|---:|---:|")
    for i, (name, us, spread, final) in enumerate(rows):
        speedup = "—" if i == 0 else f"{us / pdff_us:.1f}x"
        print(f"| {name} | {us:.1f} | {spread} | {speedup} | {final:.2e} |")
    print()

    # Problem B ------------------------------------------------------------
    median, fastest, slowest, result = time_session(REPEATS_B)
    py_ms = median * 1e3
    spread = f"{fastest * 1e3:.2f}–{slowest * 1e3:.2f}"
    if args.rust_ms is None:
        rust, ratio = "n/a", "n/a"
    else:
        rust, ratio = f"{args.rust_ms:.2f}", f"{py_ms / args.rust_ms:.2f}x"

    print(
        "## Problem B: the paper's reaching session "
        "(human arm, target (0, 0.85), 100 updates x 20 rollouts, 6 joints)\n"
    )
    print(f"Median of {REPEATS_B} sessions after one warm-up.\n")
    print(
        "| Session | Python (ms) | min–max | Rust (ms) | Python / Rust "
        "| final error |"
    )
    print("|---|---:|---:|---:|---:|---:|")
    print(
        f"| pdff.Session(Morphology.paper('human'), (0, 0.85)).run() "
        f"| {py_ms:.2f} | {spread} | {rust} | {ratio} | {result.final_error:.4f} |"
    )


if __name__ == "__main__":
    main()
