"""ocp_group: minimum-time optimal controls for a group of mobile robots, from Python.

    import ocp_group
    problem = ocp_group.load_problem("data/paper_two_robots.yaml")   # or a dict in the file's form
    result = ocp_group.solve(problem, method="direct", seed=7, threads=2)
    result.J, result.status, result.summary["verified"]["J"]
    result.trajectory["r1_x"]          # a column by name; result.trajectory.columns names them all

A bad problem (file or dict) raises ProblemError, a ValueError whose message names the key path, as
the command's loader does; a bad option of solve() raises ValueError. Ctrl-C during solve() stops the
solve cleanly and raises SolveInterrupted (a KeyboardInterrupt) carrying the best result so far as
`.result`. See README.md, "Python".
"""
import os

import numpy as np
import yaml

from ._ocp_group import Problem, ProblemError, __version__  # noqa: F401
from ._ocp_group import _load_file, _load_text, _solve

__all__ = ["Problem", "ProblemError", "Result", "SolveInterrupted", "Table", "load_problem", "solve",
           "__version__"]

# solve()'s option words, as the command's options take them.
METHODS = ("pmp", "direct")


class SolveInterrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) stopped solve(); `.result` is the best result so far, complete and verified."""

    def __init__(self, result):
        super().__init__("solve interrupted; the best result so far is in .result")
        self.result = result


class Table(np.ndarray):
    """A 2-D float array whose columns have names: `table.columns`, `table["r1_x"]` (one column)."""

    def __new__(cls, values, columns):
        obj = np.asarray(values, dtype=float).view(cls)
        obj.columns = tuple(columns)
        return obj

    def __array_finalize__(self, obj):
        self.columns = getattr(obj, "columns", ())

    def __getitem__(self, key):
        if isinstance(key, str):
            return np.asarray(self)[:, self.columns.index(key)]
        return np.asarray(self)[key]

    def column(self, name):
        return self[name]

    def as_dict(self):
        return {name: np.asarray(self)[:, i] for i, name in enumerate(self.columns)}

    def __reduce__(self):
        return (Table, (np.asarray(self), self.columns))


def _plain(value):
    """A value in the form PyYAML writes: numpy scalars and arrays, tuples made plain."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    return value


def load_problem(source):
    """A Problem from a dict (the problem file's form), a YAML file's path, or a Problem (returned).

    A dict goes through the same loader as a file, so its checks and messages are the same; a message
    starts with the key path, e.g. "robots[1].control_lower: must be below control_upper ...".
    """
    if isinstance(source, Problem):
        return source
    if isinstance(source, dict):
        return _load_text(yaml.safe_dump(_plain(source), sort_keys=False), "<dict>")
    if isinstance(source, (str, os.PathLike)):
        return _load_file(os.fspath(source))
    raise TypeError(f"load_problem: a dict, a path or a Problem, not {type(source).__name__}")


class Result:
    """A solve's result: the summary (summary.yaml as a dict) and the trajectory as named arrays.

    trajectory   every column of trajectory.csv: t, states, controls, (PMP) costates, switching
                 functions and H_eps, each robot's delta, obstacle clearance and robot distance
    states, controls, costates, switching, delta, clearances
                 the same grouped; each starts with the column t
    """

    def __init__(self, core):
        self._core = core
        columns, kinds, values = core.table()
        self.trajectory = Table(values, columns)
        self.columns = tuple(columns)
        self.kinds = dict(zip(columns, kinds))

        def group(*wanted):
            idx = [0] + [i for i, k in enumerate(kinds) if k in wanted]
            return Table(np.asarray(values)[:, idx].reshape(len(values), len(idx)), [columns[i] for i in idx])

        self.states = group("state")
        self.controls = group("control")
        self.costates = group("costate")
        self.switching = group("switching", "hamiltonian")
        self.delta = group("delta")
        self.clearances = group("clearance")
        self._summary = None

    status = property(lambda self: self._core.status)
    message = property(lambda self: self._core.message)
    method = property(lambda self: self._core.method)
    J = property(lambda self: self._core.J)
    t_f = property(lambda self: self._core.t_f)
    F = property(lambda self: self._core.F)
    interrupted = property(lambda self: self._core.interrupted)
    wall_seconds = property(lambda self: self._core.wall_seconds)
    seed = property(lambda self: self._core.seed)
    threads = property(lambda self: self._core.threads)
    problem = property(lambda self: self._core.problem)

    @property
    def best_vector(self):
        return np.asarray(self._core.best_vector)

    @property
    def summary(self):
        """summary.yaml as a dict (numbers as numbers, also 1e-06)."""
        if self._summary is None:
            self._summary = self._core.summary()
        return self._summary

    def summary_yaml(self):
        return self._core.summary_yaml()

    def report(self):
        """The command's full report: status, J, t_f, F, verified clearances, statistics."""
        return self._core.report()

    def write(self, directory):
        """Writes trajectory.csv, log.csv and summary.yaml into directory, as the command does."""
        self._core.write(os.fspath(directory))

    def __repr__(self):
        return f"<ocp_group.Result {self.method} {self.status}: J = {self.J:.6g}, t_f = {self.t_f:.6g}>"


def solve(problem, method="direct", *, constraints=None, seed=None, threads=None, refine=None,
          generations=None, intervals=None, starts=None, screen_intervals=None, max_evaluations=None,
          restart_generations=None, integrator=None, objective=None, extremal=None, margin=None,
          processes=None, clearance_tolerance=None, progress=None):
    """Solves `problem` (a Problem, dict or path) by `method` ("direct" or "pmp") and returns a Result.

    The keyword arguments are the command's options of the same names (README, "The command"); None
    keeps the problem file's setting. `processes` > 1 lets the refinement's NLP solves run in that
    many forked worker processes (the default, 1, never forks). `progress(record)`, if given, is called on this thread with a
    dict (generation, evaluations, best, median, wall_seconds) for every generation of the search
    (at most 0.1 s late); returning False stops the search, an exception it raises stops the solve and
    is raised again. The GIL is released while solving. Ctrl-C raises SolveInterrupted with `.result`.
    """
    problem = load_problem(problem)
    if method not in METHODS:
        raise ValueError(f"method: must be one of {', '.join(METHODS)}, got {method!r}")
    if progress is not None and not callable(progress):
        raise ValueError("progress: must be callable or None")
    options = {k: v for k, v in dict(
        constraints=constraints, seed=seed, threads=threads, refine=refine, generations=generations,
        intervals=intervals, starts=starts, screen_intervals=screen_intervals, max_evaluations=max_evaluations,
        restart_generations=restart_generations, integrator=integrator, objective=objective,
        extremal=extremal, margin=margin, processes=processes,
        clearance_tolerance=clearance_tolerance).items() if v is not None}
    core, error = _solve(problem, method, options, progress)
    result = Result(core)
    if error is not None:
        if isinstance(error, KeyboardInterrupt):
            raise SolveInterrupted(result) from error
        error.result = result
        raise error
    return result
