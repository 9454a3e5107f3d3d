"""The Python module ocp_group: problems, solve(), results, interrupt, threads, progress."""
import copy
import os
import signal
import threading
import time

import numpy as np
import pytest
import yaml

import ocp_group

SOURCE = os.environ.get("OCP_GROUP_SOURCE_DIR") or ocp_group._ocp_group.SOURCE_DIR
PAPER = os.path.join(SOURCE, "data", "paper_two_robots.yaml")
SINGLE = os.path.join(SOURCE, "data", "single_robot.yaml")


def paper_dict():
    with open(PAPER) as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="module")
def paper_direct():
    return ocp_group.solve(PAPER, method="direct", seed=1, threads=2)


def test_paper_problem_solved_from_python(paper_direct):
    r = paper_direct
    assert r.status in ("locally_optimal", "solved")
    assert r.J <= 1.762
    assert r.summary["J"] == pytest.approx(r.J, rel=1e-9)
    assert r.summary["verified"]["J"] <= 1.762
    assert r.summary["method"] == "direct" and r.summary["seed"] == 1
    assert isinstance(r.summary["verified"]["terminal_error"], float)  # 1e-06 and such are numbers


def test_summary_is_summary_yaml(paper_direct):
    assert paper_direct.summary == {k: v for k, v in paper_direct.summary.items()}
    text = yaml.safe_load(paper_direct.summary_yaml())
    assert set(text) == set(paper_direct.summary)
    assert text["status"] == paper_direct.summary["status"]


def test_arrays_shapes_and_columns(paper_direct):
    r = paper_direct
    tr = r.trajectory
    rows = tr.shape[0]
    assert rows > 100 and tr.shape[1] == len(tr.columns) == 17
    assert tr.columns[:4] == ("t", "r1_x", "r1_y", "r1_theta")
    assert r.states.columns == ("t", "r1_x", "r1_y", "r1_theta", "r2_x", "r2_y", "r2_theta")
    assert r.controls.columns == ("t", "r1_u1", "r1_u2", "r2_u1", "r2_u2")
    assert r.clearances.columns == ("t", "r1_obstacle_clearance", "r2_obstacle_clearance", "r1_robot_distance",
                                    "r2_robot_distance")
    assert r.delta.columns == ("t", "r1_delta", "r2_delta")
    assert r.costates.shape == (rows, 1)  # the direct method has no costates: t alone
    for table in (r.states, r.controls, r.clearances, r.delta):
        assert table.shape == (rows, len(table.columns)) and table.dtype == np.float64
    assert np.all(np.diff(tr["t"]) >= 0) and tr["t"][-1] == pytest.approx(r.t_f, abs=1e-9)
    np.testing.assert_array_equal(r.controls["r2_u1"], tr["r2_u1"])
    # The closest approach of the arrays is the summary's (on the output grid, within the sampling).
    assert r.clearances["r1_robot_distance"].min() == pytest.approx(r.summary["verified"]["min_robot_distance"],
                                                                    abs=0.05)


def test_pmp_costates_and_switching():
    r = ocp_group.solve(PAPER, method="pmp", seed=3, threads=2, generations=4, refine="none")
    assert r.method == "pmp"
    names = ("t", "r1_psi_x", "r1_psi_y", "r1_psi_theta", "r2_psi_x", "r2_psi_y", "r2_psi_theta")
    assert r.costates.columns == names
    assert r.costates.shape == (r.trajectory.shape[0], 7)
    assert r.switching.columns[1:] == ("r1_sigma_u1", "r1_sigma_u2", "r2_sigma_u1", "r2_sigma_u2")
    assert r.summary["mode"] == "search" and r.summary["generations"] == 4


def test_problem_from_dict_equals_file():
    a = ocp_group.load_problem(PAPER)
    b = ocp_group.load_problem(paper_dict())
    assert a.to_yaml() == b.to_yaml()
    assert b.robot_names == ["r1", "r2"]
    assert b.sizes("direct")["search_dimension"] == 45


@pytest.mark.parametrize("edit, key_path, words", [
    (lambda d: d["robots"][1].__setitem__("control_lower", [50, 50]), "robots[1].control_lower", "lower bound"),
    (lambda d: d["robots"][0].pop("target"), "robots[0].target", "missing required key 'target'"),
    (lambda d: d.__setitem__("min_distanse", 1.0), "min_distanse", "unknown key"),
    (lambda d: d["obstacles"][0].__setitem__("radius", -1), "obstacles[0].radius", ""),
    (lambda d: d["robots"][0].__setitem__("model", "hovercraft"), "robots[0].model", "hovercraft"),
])
def test_bad_dict_refused_with_key_path(edit, key_path, words):
    d = paper_dict()
    edit(d)
    with pytest.raises(ValueError) as info:
        ocp_group.load_problem(d)
    assert isinstance(info.value, ocp_group.ProblemError)
    assert info.value.key_path == key_path
    assert str(info.value).startswith(key_path + ": ")
    assert words in str(info.value)
    with pytest.raises(ocp_group.ProblemError):  # solve() takes the dict through the same loader
        ocp_group.solve(d)


def test_bad_dict_message_equals_file_message(tmp_path):
    d = paper_dict()
    d["robots"][1]["control_lower"] = [50, 50]
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(d, sort_keys=False))
    with pytest.raises(ocp_group.ProblemError) as from_file:
        ocp_group.load_problem(path)
    with pytest.raises(ocp_group.ProblemError) as from_dict:
        ocp_group.load_problem(d)
    assert str(from_file.value).startswith(f"{path}:")
    assert str(from_file.value).endswith(str(from_dict.value))  # file:line: then the same message
    assert from_file.value.line > 1


def test_missing_file_refused():
    with pytest.raises(ValueError, match="no_such_problem.yaml"):
        ocp_group.load_problem("no_such_problem.yaml")


@pytest.mark.parametrize("kwargs, words", [
    (dict(method="indirect"), "method: must be one of pmp, direct"),
    (dict(constraints="maybe"), "constraints: must be one of soft, hard, got 'maybe'"),
    (dict(refine="ipopt"), "refine: must be one of nlp, none"),
    (dict(threads=-1), "threads: must be in [0, 1024]"),
    (dict(threads="2"), "threads: must be an integer"),
    (dict(seed=-5), "seed: must be in"),
    (dict(intervals=1), "intervals: must be in [2, 5000]"),
    (dict(generations=2.5), "generations: must be an integer"),
    (dict(progress=3), "progress: must be callable"),
    (dict(margin=float("nan")), "margin: must be in [0"),
    (dict(processes=0), "processes: must be in [1, 256]"),
])
def test_bad_options_refused(kwargs, words):
    with pytest.raises(ValueError) as info:
        ocp_group.solve(PAPER, **kwargs)
    assert words in str(info.value)


def test_interrupt_stops_cleanly_with_best_result():
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt) as info:
            ocp_group.solve(PAPER, method="direct", seed=2, threads=2, generations=1000000, refine="none")
    finally:
        timer.cancel()
    elapsed = time.monotonic() - start
    assert isinstance(info.value, ocp_group.SolveInterrupted)
    r = info.value.result
    assert r.interrupted and r.summary["interrupted"] is True
    assert r.summary["signal"] == "SIGINT stopped the search"
    assert r.summary["stop_reason"] == "interrupted"
    assert 0 < r.summary["generations"] < 1000000
    assert np.isfinite(r.J) and r.trajectory.shape[0] > 10
    assert elapsed < 30.0


def test_interrupt_during_the_refinement():
    timer = threading.Timer(1.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(ocp_group.SolveInterrupted) as info:  # a short search, a long NLP
            ocp_group.solve(PAPER, method="direct", seed=4, threads=2, generations=2, intervals=1000,
                            screen_intervals=1000)
    finally:
        timer.cancel()
    r = info.value.result
    assert r.interrupted and r.summary["signal"] == "SIGINT stopped the refinement"
    assert r.summary["interrupted_stage"] == "refinement"
    assert np.isfinite(r.J) and r.trajectory.shape[0] > 10
    assert time.monotonic() - start < 60.0


def test_progress_callback_and_stop():
    seen = []
    r = ocp_group.solve(PAPER, method="direct", seed=4, threads=2, generations=6, refine="none",
                        progress=seen.append)
    assert [g["generation"] for g in seen] == list(range(0, 7))  # the initial population, then each generation
    assert all(b["evaluations"] > a["evaluations"] for a, b in zip(seen, seen[1:]))
    assert all(set(g) == {"generation", "evaluations", "best", "median", "wall_seconds"} for g in seen)
    assert r.summary["generations"] == 6

    def stop_at_two(record):
        return record["generation"] < 2

    r = ocp_group.solve(PAPER, method="direct", seed=4, threads=2, generations=1000, refine="none",
                        progress=stop_at_two)
    assert r.interrupted and r.summary["generations"] < 1000


def test_progress_exception_is_raised_again():
    def fail(record):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback") as info:
        ocp_group.solve(PAPER, method="direct", seed=4, threads=2, generations=1000, refine="none", progress=fail)
    assert info.value.result.summary["generations"] < 1000


def test_threads_do_not_change_the_result():
    runs = [ocp_group.solve(PAPER, method="direct", seed=5, threads=t, generations=5, refine="none") for t in (1, 2)]
    assert [r.threads for r in runs] == [1, 2]
    assert runs[0].J == runs[1].J
    np.testing.assert_array_equal(runs[0].best_vector, runs[1].best_vector)


def test_gil_released_while_solving():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.01)

    t = threading.Thread(target=count)
    t.start()
    try:
        start = time.monotonic()
        ocp_group.solve(PAPER, method="direct", seed=6, threads=1, generations=30, refine="none")
        elapsed = time.monotonic() - start
    finally:
        stop.set()
        t.join()
    assert elapsed > 0.2  # long enough to tell
    assert len(ticks) >= 0.3 * elapsed / 0.01  # the other Python thread ran meanwhile


def test_write_run_directory(tmp_path, paper_direct):
    paper_direct.write(tmp_path / "run")
    assert {p.name for p in (tmp_path / "run").iterdir()} >= {"summary.yaml", "trajectory.csv", "log.csv"}
    header = (tmp_path / "run" / "trajectory.csv").read_text().splitlines()[0].split(",")
    assert tuple(header) == paper_direct.columns


def test_single_robot_dict_built_in_code():
    d = {
        "robots": [{"name": "a", "model": "differential_drive", "initial": np.array([0.0, 0.0, 0.0]),
                    "target": (6, 3, 0.5), "control_lower": [-10, -10], "control_upper": [10, 10]}],
        "obstacles": [],
        "min_distance": 0,
        "epsilon": 0.01,
        "epsilon0": 0.1,
        "weights": {"a": 2, "b": 2, "c": 1},
        "objective": "time",
    }
    r = ocp_group.solve(d, method="direct", seed=1, threads=2)
    assert r.t_f == pytest.approx(0.72082, abs=0.01)
    assert r.states.columns == ("t", "a_x", "a_y", "a_theta")


def test_the_package_under_test():
    """Under ctest, the package of this build (not an installed one); its compiled part beside it."""
    built = os.environ.get("OCP_GROUP_PYTHON_DIR")
    if built:
        assert os.path.realpath(ocp_group.__file__).startswith(os.path.realpath(built) + os.sep)
    assert os.path.dirname(ocp_group._ocp_group.__file__) == os.path.dirname(ocp_group.__file__)
    assert ocp_group.__version__ and isinstance(ocp_group.ProblemError("x"), ValueError)
