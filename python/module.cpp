// The compiled part of the Python package ocp_group (python/ocp_group/__init__.py is the rest): the
// problem loader, solve() with the GIL released, Ctrl-C and a progress callback polled from the
// calling thread, and the result's summary and trajectory table, each from the library's own code
// (problem_loader.hpp, run_overrides.hpp, output.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "ocp_group/evaluation/shooting_evaluator.hpp"
#include "ocp_group/output/output.hpp"
#include "ocp_group/problem/problem_loader.hpp"
#include "ocp_group/problem/run_overrides.hpp"
#include "ocp_group/refinement/refinement_stage.hpp"
#include "ocp_group/refinement/transcription.hpp"
#include "ocp_group/solve.hpp"
#include "ocp_group/version.hpp"

namespace py = pybind11;
using namespace ocp_group;

namespace {

constexpr const char* kDictSource = "<dict>";
constexpr auto kPollInterval = std::chrono::milliseconds(100);  // signals and progress, at most this late

// A scalar of summary.yaml as Python reads it: bool, int, float (also .inf/.nan and 1e-06, which
// PyYAML would leave a string), null, or the string. Quoted scalars stay strings.
py::object scalar(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return py::str(s);
  if (s == "true" || s == "True") return py::bool_(true);
  if (s == "false" || s == "False") return py::bool_(false);
  if (s == "~" || s == "null" || s.empty()) return py::none();
  long long i = 0;
  if (auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), i); ec == std::errc() && end == s.data() + s.size())
    return py::int_(i);
  if (s == ".inf" || s == "+.inf") return py::float_(std::numeric_limits<double>::infinity());
  if (s == "-.inf") return py::float_(-std::numeric_limits<double>::infinity());
  if (s == ".nan") return py::float_(std::numeric_limits<double>::quiet_NaN());
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  if (end == s.c_str() + s.size() && s.find_first_of("0123456789") != std::string::npos) return py::float_(d);
  return py::str(s);
}

py::object to_python(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[py::str(kv.first.Scalar())] = to_python(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& item : node) l.append(to_python(item));
      return l;
    }
    case YAML::NodeType::Scalar: return scalar(node);
    default: return py::none();
  }
}

// A solve's outcome, with what its summary needs.
struct Result {
  Problem problem;
  Solution solution;
  RunInfo info;

  std::string summary_text() const { return summary_yaml(problem, solution, info); }
  py::object summary() const { return to_python(YAML::Load(summary_text())); }
  // (columns, kinds, values): trajectory.csv as an array, one row per output time.
  py::tuple table() const {
    const TrajectoryTable t = trajectory_table(problem, solution);
    const auto rows = static_cast<py::ssize_t>(t.rows.size()), cols = static_cast<py::ssize_t>(t.columns.size());
    py::array_t<double> values({rows, cols});
    auto v = values.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < rows; ++i)
      for (py::ssize_t j = 0; j < cols; ++j) v(i, j) = t.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return py::make_tuple(t.columns, t.kinds, values);
  }
};

// The problem's sizes, as `ocp_group --check` prints them.
py::dict sizes(const Problem& problem, const std::string& method_name) {
  const Method method = parse_method(method_name);
  py::dict d;
  d["robots"] = problem.group.robot_count();
  d["pairs"] = problem.group.pairs().size();
  d["obstacles"] = problem.group.obstacles().size();
  d["search_dimension"] = make_evaluator(problem, method)->search_space().dimension();
  auto grid = [&](int intervals) {
    TranscriptionSettings settings = problem.refine.transcription;
    settings.intervals = intervals;
    const ShootingTranscription t(problem, settings);
    py::dict g;
    g["intervals"] = intervals;
    g["variables"] = t.variable_count();
    g["constraints"] = t.constraint_count();
    return g;
  };
  d["nlp_full_grid"] = grid(problem.refine.transcription.intervals);
  d["nlp_screening_grid"] = grid(screening_intervals(problem, problem.refine));
  return d;
}

// solve()'s keyword arguments (None already left out by the Python side) onto RunOverrides.
RunOverrides overrides_from(const py::dict& options) {
  RunOverrides o;
  auto integer = [](const std::string& key, const py::handle& v) -> long long {
    if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v))
      throw std::invalid_argument(key + ": must be an integer, got " + py::repr(v).cast<std::string>());
    try {
      return v.cast<long long>();
    } catch (const py::cast_error&) {
      throw std::invalid_argument(key + ": " + py::repr(v).cast<std::string>() + " is out of range");
    }
  };
  auto small = [&](const std::string& key, const py::handle& v) {
    const long long i = integer(key, v);
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
      throw std::invalid_argument(key + ": " + std::to_string(i) + " is out of range");
    return static_cast<int>(i);
  };
  auto word = [](const std::string& key, const py::handle& v) {
    if (!py::isinstance<py::str>(v))
      throw std::invalid_argument(key + ": must be a string, got " + py::repr(v).cast<std::string>());
    return v.cast<std::string>();
  };
  for (const auto& [k, v] : options) {
    const std::string key = k.cast<std::string>();
    if (key == "seed") {
      const long long s = integer(key, v);
      if (s < 0) throw std::invalid_argument("seed: must be in [0, 2^63 - 1], got " + std::to_string(s));
      o.seed = static_cast<std::uint64_t>(s);
    } else if (key == "max_evaluations") o.max_evaluations = integer(key, v);
    else if (key == "threads") o.threads = small(key, v);
    else if (key == "restart_generations") o.restart_generations = small(key, v);
    else if (key == "generations") o.generations = small(key, v);
    else if (key == "intervals") o.intervals = small(key, v);
    else if (key == "starts") o.starts = small(key, v);
    else if (key == "screen_intervals") o.screen_intervals = small(key, v);
    else if (key == "processes") o.processes = small(key, v);  // forks only when asked
    else if (key == "clearance_tolerance") {
      if (!py::isinstance<py::float_>(v) && !(py::isinstance<py::int_>(v) && !py::isinstance<py::bool_>(v)))
        throw std::invalid_argument("clearance_tolerance: must be a number, got " + py::repr(v).cast<std::string>());
      o.clearance_tolerance = v.cast<double>();
    }
    else if (key == "margin") {
      if (!py::isinstance<py::float_>(v) && !(py::isinstance<py::int_>(v) && !py::isinstance<py::bool_>(v)))
        throw std::invalid_argument("margin: must be a number, got " + py::repr(v).cast<std::string>());
      o.margin = v.cast<double>();
    } else if (key == "integrator") o.integrator = word(key, v);
    else if (key == "objective") o.objective = word(key, v);
    else if (key == "refine") o.refine = word(key, v);
    else if (key == "constraints") o.constraints = word(key, v);
    else if (key == "extremal") o.extremal = word(key, v);
    else throw std::invalid_argument("unknown option '" + key + "'");
  }
  return o;
}

// The pending Python exception as an object (normalised, with its traceback), clearing it.
py::object fetch_error() {
  PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;
  PyErr_Fetch(&type, &value, &traceback);
  PyErr_NormalizeException(&type, &value, &traceback);
  if (traceback && value) PyException_SetTraceback(value, traceback);
  Py_XDECREF(type);
  Py_XDECREF(traceback);
  return value ? py::reinterpret_steal<py::object>(value) : py::none();
}

// One solve on a thread of its own, watched from the calling (Python) thread: what the two share.
struct WatchedSolve {
  std::mutex mutex;
  std::condition_variable wake;
  bool done = false;
  std::deque<GenerationRecord> records;  // the generations not yet handed to `progress`
  std::atomic<bool> stop{false};
  Solution solution;
  std::exception_ptr failure, poll_failure;
  py::object error = py::none();  // the Python exception that stopped the solve
  bool interrupted_by_signal = false;

  // On the calling thread, the GIL held: Python's signal handlers, then the generations done so far.
  void poll(const std::deque<GenerationRecord>& batch, const py::object& progress) {
    if (PyErr_CheckSignals() != 0) {  // a handler raised (KeyboardInterrupt): stop; a second is dropped
      py::object e = fetch_error();
      if (error.is_none()) {
        error = e;
        interrupted_by_signal = PyErr_GivenExceptionMatches(e.ptr(), PyExc_KeyboardInterrupt);
      }
      stop = true;
    }
    for (const GenerationRecord& r : batch) {
      if (!error.is_none()) break;
      py::dict rec;
      rec["generation"] = r.generation;
      rec["evaluations"] = r.evaluations;
      rec["best"] = r.best;
      rec["median"] = r.median;
      rec["wall_seconds"] = r.wall_seconds;
      try {
        const py::object answer = progress(rec);
        if (!answer.is_none() && !py::bool_(answer)) stop = true;
      } catch (py::error_already_set& e) {
        error = e.value();
        stop = true;
      }
    }
  }

  // The worker thread's part: the solve, whose generations are queued for the calling thread.
  void solve_on_worker(const Problem& problem, Method method, bool has_progress) {
    try {
      solution = solve(
          problem, method,
          [&](const GenerationRecord& r, const Eigen::VectorXd&) {
            if (has_progress) {
              std::lock_guard lock(mutex);
              records.push_back(r);
            }
            return !stop.load();
          },
          [&] { return stop.load(); });
    } catch (...) {
      failure = std::current_exception();
    }
    std::lock_guard lock(mutex);
    done = true;
    wake.notify_all();
  }

  // Runs the solve while the calling thread, the GIL released, wakes every kPollInterval to poll;
  // rethrows the solve's exception, or the poll's.
  void run(const Problem& problem, Method method, const py::object& progress) {
    const bool has_progress = !progress.is_none();
    {
      py::gil_scoped_release release;
      std::thread worker([&] { solve_on_worker(problem, method, has_progress); });
      for (bool finished = false; !finished;) {
        std::deque<GenerationRecord> batch;
        {
          std::unique_lock lock(mutex);
          wake.wait_for(lock, kPollInterval, [&] { return done; });
          finished = done;
          batch.swap(records);
        }
        py::gil_scoped_acquire gil;
        try {  // nothing may leave this loop while the worker runs
          poll(batch, progress);
        } catch (...) {
          if (!poll_failure) poll_failure = std::current_exception();
          stop = true;
        }
      }
      worker.join();
    }
    if (failure) std::rethrow_exception(failure);
    if (poll_failure) std::rethrow_exception(poll_failure);
  }
};

// Runs the solve on a thread of its own while the calling (Python) thread, the GIL released, wakes
// every kPollInterval to run Python's signal handlers (PyErr_CheckSignals: Ctrl-C) and to hand the
// generations done so far to `progress`. A KeyboardInterrupt, an exception of `progress` or its False
// sets the stop flag the library polls; the solve then ends cleanly with the best so far. Returns
// (Result, the exception that stopped it or None).
py::tuple solve_py(const Problem& base, const std::string& method_name, const py::dict& options,
                   const py::object& progress) {
  const Method method = parse_method(method_name);
  Problem problem = base;
  apply_overrides(problem, method, overrides_from(options), "solve()");
  WatchedSolve watched;
  watched.run(problem, method, progress);
  Solution& solution = watched.solution;
  auto result = std::make_shared<Result>();
  result->info.seed = problem.optimizer.seed;
  result->info.threads = solution.search.threads;
  // The library stops the refinement and the extremal stage at the same flag: a solve stopped after
  // its search is interrupted too (its result the search's best, or the best refined so far).
  if (watched.interrupted_by_signal)
    result->info.signal = solution.interrupted ? "SIGINT stopped the " + solution.interrupted_stage
                                               : "SIGINT stopped the solve after the search (refinement cut short)";
  if (watched.stop.load()) solution.interrupted = solution.interrupted || solution.searched;
  result->problem = std::move(problem);
  result->solution = std::move(solution);
  return py::make_tuple(result, watched.error);
}

}  // namespace

PYBIND11_MODULE(_ocp_group, m) {
  m.doc() = "ocp_group's compiled core; use the package ocp_group";
  m.attr("__version__") = kVersion;
  m.attr("SOURCE_DIR") = OCP_GROUP_SOURCE_DIR;
  static py::exception<ProblemError> problem_error(m, "ProblemError", PyExc_ValueError);
  problem_error.attr("__module__") = "ocp_group";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ProblemError& e) {
      // A dict has no lines to point at: its message starts at the key path.
      std::string text = e.what();
      const std::string dict_prefix = std::string(kDictSource) + ":" + std::to_string(e.line()) + ": ";
      if (text.rfind(dict_prefix, 0) == 0) text.erase(0, dict_prefix.size());
      py::object error = py::reinterpret_borrow<py::object>(problem_error.ptr())(py::str(text));
      error.attr("key_path") = e.key_path();
      error.attr("line") = e.line();
      PyErr_SetObject(problem_error.ptr(), error.ptr());
    }
  });

  py::class_<Problem>(m, "Problem", "A validated problem (docs/problem-format.md)")
      .def_property_readonly("source", [](const Problem& p) { return p.source; })
      .def_property_readonly("robot_names",
                             [](const Problem& p) {
                               std::vector<std::string> names;
                               for (const Robot& r : p.group.robots()) names.push_back(r.name);
                               return names;
                             })
      .def_property_readonly("min_distance", [](const Problem& p) { return p.group.min_distance(); })
      .def("to_yaml", &problem_yaml, "the problem in problem-file form, every default filled in")
      .def("sizes", &sizes, py::arg("method") = "direct",
           "robots, pairs, obstacles, search dimension and the refinement NLP's sizes (as ocp_group --check)")
      .def("__repr__", [](const Problem& p) {
        return "<ocp_group.Problem " + (p.source.empty() ? std::string("(unnamed)") : p.source) + ": " +
               std::to_string(p.group.robot_count()) + " robots, " + std::to_string(p.group.obstacles().size()) +
               " obstacles>";
      });

  py::class_<Result, std::shared_ptr<Result>>(m, "Result")
      .def_property_readonly("status", [](const Result& r) { return std::string(to_string(r.solution.status)); })
      .def_property_readonly("message", [](const Result& r) { return r.solution.message; })
      .def_property_readonly("method", [](const Result& r) { return std::string(to_string(r.solution.method)); })
      .def_property_readonly("J", [](const Result& r) { return r.solution.evaluation.J; })
      .def_property_readonly("t_f", [](const Result& r) { return r.solution.evaluation.t_f; })
      .def_property_readonly("F", [](const Result& r) { return r.solution.evaluation.F; })
      .def_property_readonly("interrupted", [](const Result& r) { return r.solution.interrupted; })
      .def_property_readonly("wall_seconds", [](const Result& r) { return r.solution.wall_seconds; })
      .def_property_readonly("seed", [](const Result& r) { return r.info.seed; })
      .def_property_readonly("threads", [](const Result& r) { return r.info.threads; })
      .def_property_readonly("best_vector", [](const Result& r) {
        return std::vector<double>(r.solution.q.data(), r.solution.q.data() + r.solution.q.size());
      })
      .def_property_readonly("problem", [](const Result& r) { return r.problem; })
      .def("summary_yaml", &Result::summary_text, "summary.yaml's text")
      .def("summary", &Result::summary, "summary.yaml as a dict")
      .def("table", &Result::table, "(columns, kinds, values): trajectory.csv as an array")
      .def("report", [](const Result& r) { return r.solution.FullReport(); })
      .def(
          "write",
          [](const Result& r, const std::string& dir) {
            py::gil_scoped_release release;
            write_run(dir, r.problem, r.solution, r.info);
          },
          py::arg("dir"), "write trajectory.csv, log.csv and summary.yaml into dir, as the command does");

  m.def("_load_file", &load_problem, py::arg("path"));
  m.def("_load_text", &load_problem_from_string, py::arg("text"), py::arg("source") = kDictSource);
  m.def("_solve", &solve_py, py::arg("problem"), py::arg("method"), py::arg("options"), py::arg("progress"));
}
