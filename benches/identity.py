"""Statistical identity of two samplers' studies (issue #25).

    python3 benches/identity.py OLD NEW                 # the two tables
    python3 benches/identity.py OLD,OLD2 NEW,NEW2       # and the two-sample test

OLD and NEW are folders of `pdff reproduce --seeds 1..10 --no-timings`
(both presets), made by the two pdff binaries; OLD2 and NEW2 the same with
`--seeds 11..20`. Prints each peak's mean over the new seeds against the
old [min-max] over the old seeds (from replication.json), each claim's
verdict (robust: holds in >= 90 % of the seeds, fails: <= 10 %, else
seed-dependent), and, given two folders a side, a Mann-Whitney U test of
every peak (value and update, per preset, arm and joint) over the 20
per-seed values of each sampler (summary.json of every seed).
"""
import glob
import json
import math
import sys


def verdict(holds, seeds):
    f = holds / seeds
    return "robust" if f >= 0.9 else "fails" if f <= 0.1 else "seed-dependent"


def tables(old_folder, new_folder):
    old = json.load(open(f"{old_folder}/replication.json"))
    new = json.load(open(f"{new_folder}/replication.json"))
    print("| preset | arm | joint | peak value: old mean [min-max], new mean | peak update: old mean [min-max], new mean | inside |")
    print("|---|---|---|---|---|---|")
    outside = 0
    for a, b in zip(old["arms"], new["arms"]):
        assert (a["preset"], a["arm"]) == (b["preset"], b["arm"])
        for j, (va, vb, ua, ub) in enumerate(zip(a["peak_values"], b["peak_values"], a["peak_updates"], b["peak_updates"])):
            inside_v = va["min"] <= vb["mean"] <= va["max"]
            inside_u = ua["min"] <= ub["mean"] <= ua["max"]
            outside += (not inside_v) + (not inside_u)
            print(f"| {a['preset']} | {a['arm']} | j{j + 1} | {va['mean']:.3f} [{va['min']:.3f}-{va['max']:.3f}], {vb['mean']:.3f} | "
                  f"{ua['mean']:.1f} [{ua['min']:.0f}-{ua['max']:.0f}], {ub['mean']:.1f} | {'yes' if inside_v and inside_u else 'NO'} |")
    print()
    print("| claim | preset | old holds | old verdict | new holds | new verdict | same |")
    print("|---|---|---|---|---|---|---|")
    changed = 0
    for a, b in zip(old["claims"], new["claims"]):
        assert (a["claim"], a["preset"]) == (b["claim"], b["preset"])
        va, vb = verdict(a["holds"], a["seeds"]), verdict(b["holds"], b["seeds"])
        changed += va != vb
        print(f"| {a['claim']} | {a['preset'] or '-'} | {a['holds']}/{a['seeds']} | {va} | {b['holds']}/{b['seeds']} | {vb} | {'yes' if va == vb else 'NO'} |")
    print()
    print(f"{outside} peak means outside the old range; {changed} verdicts changed")


def per_seed(folders):
    out = {}
    for f in folders:
        for p in [f"{f}/summary.json"] + sorted(glob.glob(f"{f}/replication/seed_*/summary.json")):
            for preset in json.load(open(p)):
                for arm in preset["arms"]:
                    for pk in arm["peaks"]:
                        for what in ("value", "update"):
                            out.setdefault((preset["preset"], arm["arm"], pk["joint"], what), []).append(pk[what])
    return out


def mann_whitney(a, b):
    """Two-sided p of the U test, normal approximation with ties."""
    values = sorted([(x, 0) for x in a] + [(x, 1) for x in b])
    ranks, ties, i = [0.0] * len(values), 0.0, 0
    while i < len(values):
        j = i
        while j + 1 < len(values) and values[j + 1][0] == values[i][0]:
            j += 1
        for k in range(i, j + 1):
            ranks[k] = (i + j) / 2 + 1
        ties += (j - i + 1) ** 3 - (j - i + 1)
        i = j + 1
    n1, n2 = len(a), len(b)
    u = sum(r for r, (_, g) in zip(ranks, values) if g == 0) - n1 * (n1 + 1) / 2
    n = n1 + n2
    var = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1)))
    if var == 0:
        return 1.0
    return math.erfc(abs(u - n1 * n2 / 2) / math.sqrt(var) / math.sqrt(2))


def two_sample(old_folders, new_folders):
    old, new = per_seed(old_folders), per_seed(new_folders)
    ps = sorted((mann_whitney(old[k], new[k]), k) for k in old)
    m = len(ps)
    print(f"\n{m} peak statistics, {len(old[ps[0][1]])} seeds of the old sampler against {len(new[ps[0][1]])} of the new")
    for p, key in ps[:5]:
        print(f"  p = {p:.4f}  {key}")
    print(f"below 0.05: {sum(p < 0.05 for p, _ in ps)} (by chance alone {0.05 * m:.1f}); "
          f"below 0.05 / {m} (Bonferroni): {sum(p < 0.05 / m for p, _ in ps)}")


if __name__ == "__main__":
    olds, news = sys.argv[1].split(","), sys.argv[2].split(",")
    tables(olds[0], news[0])
    if len(olds) > 1 and len(news) > 1:
        two_sample(olds, news)
