"""The Python bindings against the Rust library, the exceptions, the GIL,
Ctrl-C and resuming.

Run from the repository's root, after ``pip install ./python``:
``python -m pytest python/tests``.
"""

import functools
import os
import pathlib
import signal
import subprocess
import threading

import numpy as np
import pytest

import pdff

ROOT = pathlib.Path(__file__).resolve().parents[2]


def rust_session_numbers():
    """The numbers of examples/session_numbers.rs, from the Rust library."""
    out = subprocess.run(
        ["cargo", "run", "-q", "-p", "pdff-python", "--example", "session_numbers"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    lambdas, final_cost, tip = [], None, None
    for line in out.splitlines():
        key, *values = line.split()
        if key == "lambdas":
            lambdas.append([float(v) for v in values])
        elif key == "final_cost":
            final_cost = float(values[0])
        elif key == "tip":
            tip = [float(v) for v in values]
    return np.array(lambdas), final_cost, np.array(tip)


def test_a_session_from_python_gives_the_rust_librarys_numbers_bit_for_bit():
    lambdas, final_cost, tip = rust_session_numbers()
    record = pdff.Session(pdff.Morphology.paper("human"), (0, 0.85), seed=7).run()
    assert record.lambdas.shape == (100, 6)
    assert np.array_equal(record.lambdas, lambdas)
    assert record.final_cost == final_cost
    assert np.array_equal(record.tip, tip)
    # The same seed twice: the same numbers; another seed: others.
    again = pdff.Session(pdff.Morphology.paper("human"), (0, 0.85), seed=7).run()
    assert np.array_equal(again.lambdas, record.lambdas)
    other = pdff.Session(pdff.Morphology.paper("human"), (0, 0.85), seed=8).run()
    assert not np.array_equal(other.lambdas, record.lambdas)


def test_the_record_holds_the_curves_the_movements_and_the_final_posture():
    human = pdff.Morphology.paper("human")
    record = pdff.Session(human, (0, 0.85), preset="matlab2013", updates=30).run()
    assert record.updates == 30
    assert record.relative.shape == (30, 6)
    assert np.allclose(record.relative.sum(axis=1), 1.0)
    assert np.allclose(record.costs, record.reach_costs + record.comfort_costs + record.acceleration_costs)
    assert record.sample_costs.shape == (30, 20)
    assert np.array_equal(record.lambda_of(0), record.lambdas[:, 0])
    learned = record.movement(31)
    assert learned["angles"].shape[1] == 6 and learned["tip"].shape[1] == 2
    # The final posture is where the hand ends: the recorded tip.
    arm = pdff.Arm(human)
    assert np.allclose(arm.end_effector(record.final_angles), record.tip, atol=1e-9)
    assert abs(np.hypot(*(record.tip - np.array([0, 0.85]))) - record.final_error) < 1e-12
    with pytest.raises(pdff.ParameterError, match="from 1 to U"):
        record.movement(0)


def test_a_callback_sees_every_update_and_can_stop_the_run():
    seen = []

    def callback(info):
        seen.append(info["update"])
        assert info["lambdas"].shape == (6,)
        return info["update"] < 5

    record = pdff.Session(pdff.Morphology.paper("human"), (0, 0.85)).run(callback)
    assert seen == [1, 2, 3, 4, 5]
    assert record.updates == 5
    # An exception in the callback is raised from run().
    def failing(info):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        pdff.Session(pdff.Morphology.paper("human"), (0, 0.85)).run(failing)


def test_batch_end_effectors_equal_the_single_posture_ones():
    arm = pdff.Arm(pdff.Morphology.paper("inverted_human"))
    q = np.random.default_rng(3).uniform(-1, 1, size=(50, 6))
    batch = arm.end_effector(q)
    assert batch.shape == (50, 2)
    for row, tip in zip(q, batch):
        assert np.array_equal(arm.end_effector(row), tip)
    points = arm.joint_positions(q)
    assert points.shape == (50, 7, 2)
    assert np.array_equal(points[:, -1, :], batch)
    assert np.array_equal(arm.end_effector(list(q[0])), batch[0])
    with pytest.raises(pdff.ParameterError, match="shape"):
        arm.end_effector(np.zeros(5))


def test_pibb_asks_and_tells_on_a_python_cost():
    opt = pdff.PiBB(np.ones(30), blocks=[5] * 6, seed=2)
    assert opt.ask().shape == (20, 30)
    opt.tell(np.zeros(20))
    assert opt.updates == 1
    assert opt.lambdas.shape == (6,)
    assert opt.covariance.shape == (30, 30)
    # Block diagonal: nothing couples two joints' weights.
    assert np.all(opt.covariance[:5, 5:] == 0)
    one = pdff.PiBB(np.zeros(4), sigma=0.1, floor=1e-6)
    assert np.allclose(one.covariance, 0.01 * np.eye(4))
    assert one.lambdas.shape == (1,)
    # Below the eigenvalue floor the floor would win: refused, with the fix.
    with pytest.raises(pdff.ParameterError, match="give a smaller floor"):
        pdff.PiBB(np.zeros(4), sigma=0.1)


def test_minimize_solves_a_30_dimensional_quadratic():
    target = np.arange(30) / 30

    def cost(x):
        return float(((x - target) ** 2).sum())

    # A relative eigenvalue floor keeps each Gaussian from collapsing along
    # some directions before the others (the 2013 code's bound).
    result = pdff.minimize(cost, np.zeros(30), blocks=[5] * 6, updates=500, floor=1e-8, relative_floor=0.05)
    assert result.fun < 1e-4, result.fun
    assert np.allclose(result.x, target, atol=1e-2)
    assert result.means.shape == (501, 30)
    assert result.costs.shape == (501,)
    assert result.lambdas.shape == (501, 6)
    assert result.evaluations == 500 * 21 + 1


def test_errors_are_python_exceptions_with_the_librarys_messages(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r"><link name="a"/><joint name="j" type="revolute"><parent link="a"/>')
    with pytest.raises(pdff.UrdfError) as e:
        pdff.Morphology.from_urdf(bad)
    assert isinstance(e.value, ValueError) and isinstance(e.value, pdff.PdffError)
    with pytest.raises(pdff.UrdfError, match="cannot read URDF file"):
        pdff.Morphology.from_urdf(tmp_path / "missing.urdf")
    slider = tmp_path / "slider.urdf"
    slider.write_text(
        '<robot name="s"><link name="a"/><link name="b"/>'
        '<joint name="slider" type="prismatic"><parent link="a"/><child link="b"/>'
        '<axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>'
    )
    with pytest.raises(pdff.UrdfError, match="prismatic 'slider'"):
        pdff.Morphology.from_urdf(slider)
    opt = pdff.PiBB(np.zeros(3))
    opt.ask()
    with pytest.raises(pdff.OptimizerError, match="NaN or infinite"):
        opt.tell(np.full(20, np.nan))
    with pytest.raises(pdff.OptimizerError, match="20 samples"):
        opt.tell(np.zeros(3))
    with pytest.raises(pdff.ParameterError, match="samples"):
        pdff.PiBB(np.zeros(3), samples=1)
    with pytest.raises(pdff.ParameterError, match="blocks"):
        pdff.PiBB(np.zeros(5), blocks=[2, 3])
    with pytest.raises(pdff.ParameterError, match="unknown option 'updatez': the session options are"):
        pdff.Session(pdff.Morphology.paper("human"), (0, 0.85), updatez=3)
    with pytest.raises(pdff.ParameterError, match="gravity= applies to dynamic mode only"):
        pdff.Session(pdff.Morphology.paper("human"), (0, 0.85), gravity="world")
    with pytest.raises(pdff.ParameterError):
        pdff.Session(pdff.Morphology.paper("human"), (float("nan"), 0.85))
    with pytest.raises(pdff.ParameterError, match="'human', 'equidistant' or 'inverted_human'"):
        pdff.Morphology.paper("octopus")


def test_a_sub_chain_of_a_published_robot_loads_with_its_notes():
    ur = pdff.Morphology.from_urdf(
        ROOT / "urdf/robots/ur_like.urdf",
        joints=["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"],
    )
    assert ur.dofs == 3 and abs(ur.reach - 0.9119) < 1e-4
    assert ur.joint_names == ["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"]
    assert any("tool0" in n for n in ur.notes)
    panda = pdff.Morphology.from_urdf(
        ROOT / "urdf/robots/panda_like.urdf",
        joints=["panda_joint2", "panda_joint6"],
        lock={"panda_joint4": -1.5},
    )
    assert panda.dofs == 2


def test_targets_on_an_upright_robot_are_placed_in_its_task_frame():
    rrbot = pdff.Morphology.from_urdf(ROOT / "urdf/robots/rrbot.urdf")
    # Without a target: (0, 0.85) in the task frame, a quarter turn from
    # the rest direction (+y), at 0.85 of the reach.
    result = pdff.Session(rrbot, updates=20).run()
    assert result.final_error < 0.5
    # The same point given in the task frame, and in the plane.
    at = (-0.85 * rrbot.reach, 0.0)
    task = pdff.Session(rrbot, (0.0, 0.85), target_frame="task", updates=20).run()
    plane = pdff.Session(rrbot, at, updates=20).run()
    assert task.final_error == pytest.approx(plane.final_error, rel=1e-9)
    # A target on the rest line warns, naming the keyword to give.
    with pytest.warns(UserWarning, match=r"rest pose .*\(target_frame= task\)"):
        pdff.Session(rrbot, (0.0, 1.11))
    with pytest.raises(pdff.ParameterError, match="plane or task"):
        pdff.Session(rrbot, (0.0, 1.0), target_frame="world")


def test_errors_name_the_keyword_arguments_to_give():
    # The library names its parameters; Python spells them as keywords.
    ur = ROOT / "urdf/robots/ur_like.urdf"
    with pytest.raises(pdff.UrdfError, match="lock= names joint 'nope'") as lock:
        pdff.Morphology.from_urdf(ur, lock={"nope": 1.0})
    assert "--lock" not in str(lock.value) and "`lock`" not in str(lock.value)
    with pytest.raises(pdff.UrdfError, match=r"tip= names link 'nowhere'"):
        pdff.Morphology.from_urdf(
            ur, joints=["shoulder_lift_joint", "elbow_joint", "wrist_1_joint"], tip="nowhere"
        )
    with pytest.raises(pdff.UrdfError, match=r"with joints= \(Selection::joints\)"):
        pdff.Morphology.from_urdf(ur)


def test_the_gil_is_released_while_a_session_runs():
    # The session's callback is C code (dict.setdefault), so the session
    # runs no Python bytecode of its own: were the GIL held while it runs,
    # no other Python thread could run before it ended. The first update's
    # callback leaves a mark; a thread that sees it asks the session to stop
    # (its next callback returns False). The session stops long before its
    # last update only if that thread ran while the session computed.
    updates = 100_000
    controls = {}
    callback = functools.partial(controls.setdefault, "stop")
    returned = threading.Event()

    def stop_once_the_session_runs():
        while "stop" not in controls and not returned.is_set():
            returned.wait(0.001)
        if not returned.is_set():
            controls["stop"] = False

    # A generous timeout: were the GIL held, the session would compute all
    # its updates (many minutes in dynamic mode); the alarm's handler, run
    # by the session's check for Ctrl-C, turns that into a failure.
    def hang(signum, frame):
        raise TimeoutError("the session ran 120 s without the other thread running: the GIL is held")

    previous = signal.signal(signal.SIGALRM, hang)
    signal.alarm(120)
    thread = threading.Thread(target=stop_once_the_session_runs)
    thread.start()
    try:
        session = pdff.Session(pdff.Morphology.paper("human"), (0, 0.85), mode="dynamic", updates=updates)
        record = session.run(callback=callback)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)
        returned.set()
        thread.join()
    assert controls["stop"] is False, "the other thread saw the session run"
    assert 2 <= record.updates < updates, record.updates


def tree(folder):
    return {
        str(p.relative_to(folder)): p.read_bytes()
        for p in sorted(pathlib.Path(folder).rglob("*"))
        if p.is_file()
    }


def test_an_interrupted_reproduce_resumes_to_the_bytes_of_an_uninterrupted_one(tmp_path):
    small = dict(preset="matlab2013", targets=4, sessions=3, threads=2)
    whole = pdff.reproduce(out=tmp_path / "whole", **small)
    assert set(whole["runs"]) == {"matlab2013"}
    human = whole["runs"]["matlab2013"]["human"]
    assert human["relative"].shape == (100, 6)
    assert len(whole["peaks"]) == 18 and set(whole["peaks"][0]) == {"run", "arm", "joint", "update", "value"}
    assert pathlib.Path(whole["report"]).name == "REPORT.md"

    # Ctrl-C once the first sessions are stored: KeyboardInterrupt, the
    # sessions stored so far kept. Three seeds make the study long enough
    # to be interrupted on a fast machine too.
    # Without run times, which differ from run to run.
    bigger = dict(preset="matlab2013", targets=20, sessions=10, threads=2, seeds=[1, 2, 3], timings=False)
    cut = tmp_path / "cut"
    returned = threading.Event()

    # Waits for the first stored session, or for reproduce to return (then
    # it sends nothing, and the test fails on its missing interrupt).
    def interrupt_when_sessions_are_stored():
        while not any(cut.rglob("*.bin")) and not returned.is_set():
            returned.wait(0.002)
        if not returned.is_set():
            os.kill(os.getpid(), signal.SIGINT)

    watcher = threading.Thread(target=interrupt_when_sessions_are_stored)
    watcher.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            pdff.reproduce(out=cut, **bigger)
    finally:
        returned.set()
        watcher.join()
    stored = list(cut.rglob("*.bin"))
    assert 0 < len(stored) < 1800, len(stored)
    resumed = pdff.reproduce(out=cut, resume=True, **bigger)
    # The first seed's stored sessions are read back, not computed again.
    assert 0 < resumed["resumed"] <= len(stored)
    uninterrupted = pdff.reproduce(out=tmp_path / "straight", **bigger)
    assert uninterrupted["resumed"] == 0
    assert tree(cut) == tree(tmp_path / "straight")


def test_reproduce_without_a_folder_returns_the_numbers_and_leaves_nothing():
    result = pdff.reproduce(preset="paper", targets=2, sessions=1, arms=[pdff.Morphology.paper("human")])
    assert result["report"] is None
    assert "human" in result["runs"]["paper"]
    assert "# " in result["report_text"]
    # Over two seeds: every peak's mean and range, and the claims' verdicts.
    two = pdff.reproduce(preset="matlab2013", targets=2, sessions=1, seeds=[1, 2])
    replication = two["replication"]
    assert replication["seeds"] == [1, 2]
    assert len(replication["peaks"]) == 18
    first = replication["peaks"][0]
    assert first["value_min"] <= first["value_mean"] <= first["value_max"]
    assert replication["claims"] and all(c["seeds"] == 2 for c in replication["claims"])
    assert {c["verdict"] for c in replication["claims"]} <= {"robust", "seed-dependent", "fails"}


def test_live_viewing_saves_a_recording_or_says_how_to_get_it(tmp_path):
    human = pdff.Morphology.paper("human")
    rrd = tmp_path / "learn.rrd"
    if not pdff.HAS_RERUN:
        # The default wheel leaves rerun out: the error says how to get it.
        with pytest.raises(pdff.RerunUnavailable, match='--features rerun'):
            pdff.Session(human, (0, 0.85)).run(rerun=f"save={rrd}")
        with pytest.raises(pdff.RerunUnavailable):
            pdff.reproduce(targets=1, sessions=1, rerun="spawn")
        return
    record = pdff.Session(human, (0, 0.85), updates=5).run(rerun=f"save={rrd}")
    assert record.updates == 5 and record.rerun.startswith("wrote ")
    data = rrd.read_bytes()
    assert len(data) > 10_000 and data[:4] == b"RRF2", data[:8]
    study = pdff.reproduce(
        out=tmp_path / "study", preset="paper", targets=1, sessions=1, rerun=f"save={tmp_path / 's.rrd'}"
    )
    assert study["rerun"].startswith("wrote ") and (tmp_path / "s.rrd").stat().st_size > 10_000
    with pytest.raises(pdff.ParameterError, match="save=PATH.rrd"):
        pdff.Session(human, (0, 0.85)).run(rerun="save=")


def test_the_readmes_python_example_prints_what_the_readme_says():
    readme = (ROOT / "README.md").read_text()
    line = next(l for l in readme.splitlines() if l.startswith("print(record.lambdas.shape, record.final_error)"))
    shape, error = line.split("#", 1)[1].strip().rsplit(" ", 1)
    human = pdff.Morphology.paper("human")
    record = pdff.Session(human, (0, 0.85), seed=1).run()
    assert str(record.lambdas.shape) == shape
    assert str(record.final_error).startswith(error.rstrip(".")), (record.final_error, error)
