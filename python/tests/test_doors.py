"""One front door: the same request through the command line and through
Python gives the same files, byte for byte, because both only translate
their arguments into the library's plan.

Run from the repository's root, after ``pip install ./python``:
``python -m pytest python/tests``. The command line is run with
``cargo run`` (the debug build that ``cargo test`` made).
"""

import pathlib
import subprocess

import pytest

import pdff

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cli(*args):
    """Runs ``pdff ARGS...`` from the repository's root; its stdout."""
    done = subprocess.run(
        ["cargo", "run", "-q", "--bin", "pdff", "--", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


def tree(folder):
    """Every file under ``folder`` with its bytes."""
    folder = pathlib.Path(folder)
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def same(a, b):
    ta, tb = tree(a), tree(b)
    assert sorted(ta) == sorted(tb)
    assert ta, "no files written"
    for name in ta:
        assert ta[name] == tb[name], f"{name} differs"


def test_reproduce_with_a_subset_of_the_targets(tmp_path):
    cli("reproduce", "--preset", "paper", "--targets", "4", "--sessions", "2", "--updates", "20",
        "--no-timings", "-q", "--out", str(tmp_path / "cli"))
    pdff.reproduce(out=tmp_path / "py", preset="paper", targets=4, sessions=2, updates=20, timings=False)
    same(tmp_path / "cli", tmp_path / "py")


def test_reproduce_over_several_seeds(tmp_path):
    cli("reproduce", "--preset", "matlab2013", "--seeds", "3,5", "--targets", "2", "--sessions", "1",
        "--updates", "10", "--lambda-init", "0.08", "--no-timings", "-q", "--out", str(tmp_path / "cli"))
    pdff.reproduce(out=tmp_path / "py", preset="matlab2013", seeds=[3, 5], targets=2, sessions=1, updates=10,
                   lambda_init=0.08, timings=False)
    same(tmp_path / "cli", tmp_path / "py")
    assert (tmp_path / "py/replication/seed_5/REPORT.md").exists()


def test_reproduce_with_a_custom_urdf_arm(tmp_path):
    urdf = ROOT / "urdf/three_link.urdf"
    cli("reproduce", "--urdf", str(urdf), "--targets", "3", "--sessions", "2", "--updates", "15",
        "--no-timings", "-q", "--out", str(tmp_path / "cli"))
    pdff.reproduce(out=tmp_path / "files", urdf=[urdf], targets=3, sessions=2, updates=15, timings=False)
    same(tmp_path / "cli", tmp_path / "files")
    # A Morphology loaded from the same file is named as the file is.
    pdff.reproduce(out=tmp_path / "loaded", arms=[pdff.Morphology.from_urdf(urdf)], targets=3, sessions=2,
                   updates=15, timings=False)
    same(tmp_path / "cli", tmp_path / "loaded")


def test_a_sub_chain_of_a_published_robot_in_dynamic_mode(tmp_path):
    urdf = ROOT / "urdf/robots/ur_like.urdf"
    joints = "shoulder_lift_joint,elbow_joint,wrist_1_joint"
    cli("reproduce", "--urdf", str(urdf), "--joints", joints, "--mode", "dynamic", "--gravity", "off",
        "--targets", "2", "--sessions", "1", "--updates", "5", "--no-timings", "-q", "--out", str(tmp_path / "cli"))
    pdff.reproduce(out=tmp_path / "py", urdf=[urdf], joints=joints.split(","), mode="dynamic", gravity="off",
                   targets=2, sessions=1, updates=5, timings=False)
    same(tmp_path / "cli", tmp_path / "py")


def test_a_small_map(tmp_path):
    cli("map", "--steps", "2", "--min-joints", "3", "--max-joints", "4", "--targets", "2", "--sessions", "1",
        "--updates", "10", "-q", "--out", str(tmp_path / "cli"))
    result = pdff.map(out=tmp_path / "py", ratios=(0.5, 2.0, 2), joints=(3, 4), targets=2, sessions=1, updates=10)
    same(tmp_path / "cli", tmp_path / "py")
    assert [r["arm"] for r in result["rows"]] == ["r_0.50_j3", "r_2.00_j3", "r_0.50_j4", "r_2.00_j4"]


def test_a_small_sweep_and_a_small_ablation(tmp_path):
    cli("sweep", "--steps", "2", "--targets", "2", "--sessions", "1", "--updates", "10", "-q",
        "--out", str(tmp_path / "cli"))
    swept = pdff.sweep(out=tmp_path / "py", ratios=(0.5, 2.0, 2), targets=2, sessions=1, updates=10)
    assert len(swept["rows"]) == 2 + 3
    cli("ablate", "--targets", "1", "--sessions", "1", "--updates", "5", "-q", "--out", str(tmp_path / "cli"))
    ablated = pdff.ablate(out=tmp_path / "py", targets=1, sessions=1, updates=5)
    assert len(ablated["variants"]) == 128
    same(tmp_path / "cli", tmp_path / "py")


def test_a_small_mechanism_and_robots_study(tmp_path):
    cli("mechanism", "--preset", "paper", "--targets", "2", "--sessions", "1", "--updates", "20", "-q",
        "--out", str(tmp_path / "cli"))
    mech = pdff.mechanism(out=tmp_path / "py", preset="paper", targets=2, sessions=1, updates=20)
    assert len(mech["rows"]) == 17 * 3
    assert mech["conclusion"][0].startswith("paper: ")
    cli("robots", "--urdf", "--targets", "1", "--sessions", "1", "--updates", "10", "-q",
        "--out", str(tmp_path / "cli"))
    robots = pdff.robots(out=tmp_path / "py", urdf=[], targets=1, sessions=1, updates=10)
    assert [r["mode"] for r in robots["rows"][:2]] == ["kinematic", "dynamic"]
    same(tmp_path / "cli", tmp_path / "py")


def test_a_shard_through_each_door_then_the_other_door_resumes(tmp_path):
    shared = tmp_path / "shared"
    small = ["--preset", "paper", "--targets", "3", "--sessions", "2", "--updates", "10", "--no-timings", "-q"]
    cli("reproduce", *small, "--shard", "1/2", "--out", str(shared))
    part = pdff.reproduce(out=shared, preset="paper", targets=3, sessions=2, updates=10, timings=False, shard="2/2")
    assert part["shard"] == "2/2" and part["parts"][0]["pieces"] == "sessions"
    cli("reproduce", *small, "--resume", "--out", str(shared))
    cli("reproduce", *small, "--out", str(tmp_path / "whole"))
    same(shared, tmp_path / "whole")


def test_both_doors_refuse_the_same_request_each_in_its_own_spelling(tmp_path):
    done = subprocess.run(["cargo", "run", "-q", "--bin", "pdff", "--", "reproduce", "--gravity", "off",
                           "--out", str(tmp_path)], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 2
    assert "--gravity applies to dynamic mode only" in done.stderr and "--mode" in done.stderr
    with pytest.raises(pdff.ParameterError, match="gravity= applies to dynamic mode only") as e:
        pdff.reproduce(out=tmp_path, gravity="off")
    assert "mode=" in str(e.value) and "--" not in str(e.value)
