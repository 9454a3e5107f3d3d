// Worker processes for the refinement's NLP solves: results in order and the same as on the
// calling thread, failures reported rather than thrown, and a refinement whose result does not
// depend on how many processes ran it.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>
#include <stdexcept>

#include "ocp_group/problem/example_problems.hpp"
#include "ocp_group/refinement/geometric_starts.hpp"
#include "ocp_group/refinement/nlp_solver.hpp"
#include "ocp_group/refinement/refinement_stage.hpp"
#include "ocp_group/support/process_pool.hpp"
#include "ocp_group/support/task_runner.hpp"

using namespace ocp_group;

namespace {
std::string square_text(int i, bool) { return std::to_string(i * i); }

// A runner as one rank of two sees it (search/mpi_tasks.hpp): the tasks run in another order than
// the stage asked for, and a stop may be agreed by another rank while this one's is false.
class ReversedRunner final : public TaskRunner {
 public:
  explicit ReversedRunner(bool others_stop) : others_stop_(others_stop) {}
  std::vector<ProcessTaskResult> run(int count, const Task& task, const std::function<bool()>&,
                                     const TaskDone& done) override {
    std::vector<ProcessTaskResult> out(static_cast<std::size_t>(count));
    for (int t = count - 1; t >= 0; --t) {
      out[t].bytes = task(t, false);
      out[t].ok = true;
    }
    for (int t = 0; t < count; ++t)
      if (done) done(t, out[t]);
    return out;
  }
  bool agree_stop(bool local) override {
    ++agreements;
    return local || others_stop_;
  }
  std::string lead(const std::string& mine) override {
    ++leads;
    return mine;
  }
  int workers() const override { return 2; }
  int ranks() const override { return 2; }
  int agreements = 0, leads = 0;

 private:
  bool others_stop_;
};
}  // namespace

TEST_CASE("tasks in worker processes return what they return on the calling thread, in order", "[process]") {
  for (int processes : {1, 2, 5}) {
    std::vector<int> reported;
    const auto results = run_tasks(7, processes, square_text, {}, [&](int i, const ProcessTaskResult&) { reported.push_back(i); });
    REQUIRE(results.size() == 7);
    for (int i = 0; i < 7; ++i) {
      CHECK(results[i].ok);
      CHECK(results[i].bytes == std::to_string(i * i));
    }
    std::sort(reported.begin(), reported.end());
    CHECK(reported == std::vector<int>{0, 1, 2, 3, 4, 5, 6});
  }
}

TEST_CASE("a worker process reports the task that forked it", "[process]") {
  const auto results = run_tasks(3, 2, [](int i, bool forked) { return std::string(forked ? "child " : "parent ") + std::to_string(i); });
  for (int i = 0; i < 3; ++i) CHECK(results[i].bytes == "child " + std::to_string(i));
  const auto inline_results = run_tasks(2, 1, [](int i, bool forked) { return std::string(forked ? "child " : "parent ") + std::to_string(i); });
  CHECK(inline_results[1].bytes == "parent 1");
}

TEST_CASE("the process runner runs a single task on the calling thread, more in worker processes", "[process]") {
  ProcessTaskRunner runner(2);
  const auto where = [](int i, bool forked) { return std::string(forked ? "child " : "parent ") + std::to_string(i); };
  const auto one = runner.run(1, where, {}, {});
  REQUIRE(one.size() == 1);
  CHECK(one[0].bytes == "parent 0");
  const auto two = runner.run(2, where, {}, {});
  REQUIRE(two.size() == 2);
  CHECK(two[0].bytes == "child 0");
  CHECK(two[1].bytes == "child 1");
}

TEST_CASE("a task that throws or a worker that dies is a failed result, not an exception", "[process]") {
  const auto task = [](int i, bool forked) -> std::string {
    if (i == 1) throw std::runtime_error("task one fails");
    if (i == 2 && forked) std::raise(SIGKILL);
    if (i == 3 && forked) _exit(7);
    return "fine";
  };
  const auto results = run_tasks(5, 2, task);
  CHECK(results[0].ok);
  CHECK_FALSE(results[1].ok);
  CHECK(results[1].error == "task one fails");
  CHECK_FALSE(results[2].ok);
  CHECK(results[2].error == "worker process ended by signal 9");
  CHECK_FALSE(results[3].ok);
  CHECK(results[3].error == "worker process exited with status 7");
  CHECK(results[4].ok);
  CHECK(results[4].bytes == "fine");
  const auto inline_results = run_tasks(2, 1, task);
  CHECK_FALSE(inline_results[1].ok);
  CHECK(inline_results[1].error == "task one fails");
}

TEST_CASE("a stop request starts no further task", "[process]") {
  for (int processes : {1, 2}) {
    int done = 0;
    const auto results = run_tasks(6, processes, square_text, [&] { return done >= 2; },
                                   [&](int, const ProcessTaskResult&) { ++done; });
    int ran = 0;
    for (const auto& r : results) ran += r.ok;
    CHECK(ran >= 2);
    CHECK(ran <= 2 + processes);  // those running when the stop came finish
    CHECK(results[5].error == "not run: stopped");
  }
}

TEST_CASE("records of numbers, strings and vectors read back whole, and a short one is refused", "[process]") {
  ByteWriter w;
  w.put(1.5).put(-7LL).put(std::string("a\0b", 3)).put(std::vector<double>{1, 2, 3});
  const std::string bytes = w.take();
  ByteReader r(bytes);
  CHECK(r.real() == 1.5);
  CHECK(r.integer() == -7);
  CHECK(r.text() == std::string("a\0b", 3));
  CHECK(r.reals() == std::vector<double>{1, 2, 3});
  CHECK(r.done());
  const std::string cut = bytes.substr(0, bytes.size() - 4);
  ByteReader short_reader(cut);
  short_reader.real();
  short_reader.integer();
  short_reader.text();
  CHECK_THROWS_AS(short_reader.reals(), std::runtime_error);

  NlpSolution s;
  s.route = "keep_left";
  s.status = NlpStatus::kOptimal;
  s.iterations = 13;
  s.J = 1.74491377135;
  s.z = Eigen::VectorXd::LinSpaced(5, 0.0, 1.0);
  s.duals.constraints = Eigen::VectorXd::Constant(2, -3.0);
  s.duals.lower = Eigen::VectorXd::Constant(3, 0.5);
  s.duals.upper = Eigen::VectorXd::Constant(3, 0.25);
  s.point_constraints = {{0, 3}, {}, {7}};
  const NlpSolution back = nlp_solution_from_bytes(to_bytes(s));
  CHECK(back.point_constraints == s.point_constraints);
  CHECK(back.route == s.route);
  CHECK(back.converged());
  CHECK(back.iterations == 13);
  CHECK(back.J == s.J);
  CHECK(back.z == s.z);
  CHECK(back.duals.constraints == s.duals.constraints);
  CHECK(back.duals.lower == s.duals.lower);
  CHECK(back.duals.upper == s.duals.upper);
}

TEST_CASE("the refinement's result does not depend on how many processes ran it", "[process][refine]") {
  Problem p = paper_problem();
  p.refine.transcription.intervals = 40;
  const std::vector<StartGuess> starts = straight_line_candidates(p, 1.8, true);
  RefineSettings serial = p.refine, parallel = p.refine;
  serial.processes = 1;
  parallel.processes = 2;
  const RefinementReport a = refine_candidates(p, starts, serial);
  const RefinementReport b = refine_candidates(p, starts, parallel);
  REQUIRE(a.winner >= 0);
  CHECK(a.winner == b.winner);
  CHECK(a.screened == b.screened);
  CHECK(b.processes == 2);
  for (std::size_t i = 0; i < a.starts.size(); ++i) {
    CHECK(a.starts[i].finalist == b.starts[i].finalist);
    CHECK(a.starts[i].screen.J == b.starts[i].screen.J);
    CHECK(a.starts[i].nlp.J == b.starts[i].nlp.J);
  }
  CHECK(a.starts[a.winner].verification.J == b.starts[b.winner].verification.J);
  CHECK(a.starts[a.winner].verification.J < 1.762);
}

TEST_CASE("a worker process is told to stop through its pipe, not by a signal", "[process]") {
  CHECK_FALSE(worker_told_to_stop());  // on the calling thread: never
  const auto task = [](int i, bool) -> std::string {
    if (i == 0) return "first";
    const auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(20))
      if (worker_told_to_stop()) return "told";
    return "not told";
  };
  int done = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto results = run_tasks(3, 2, task, [&] { return done >= 1; }, [&](int, const ProcessTaskResult&) { ++done; });
  CHECK(results[0].bytes == "first");
  CHECK(results[1].ok);
  CHECK(results[1].bytes == "told");
  CHECK(results[2].error == "not run: stopped");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
}

TEST_CASE("the refinement through another task runner gives the process pool's result", "[process][refine]") {
  Problem p = paper_problem();
  p.refine.transcription.intervals = 40;
  const std::vector<StartGuess> starts = straight_line_candidates(p, 1.8, true);
  RefineSettings serial = p.refine;
  serial.processes = 1;
  const RefinementReport a = refine_candidates(p, starts, serial);
  ReversedRunner runner(false);
  const RefinementReport b = refine_candidates(p, starts, serial, {}, {}, &runner);
  REQUIRE(a.winner >= 0);
  CHECK(a.ranks == 1);
  CHECK(b.ranks == 2);
  CHECK(b.processes == 1);
  CHECK(runner.agreements > 0);  // every decision on a stop went through the runner
  CHECK(runner.leads > 0);       // and every decision on the finalists
  CHECK(a.winner == b.winner);
  CHECK(a.screened == b.screened);
  for (std::size_t i = 0; i < a.starts.size(); ++i) {
    CHECK(a.starts[i].finalist == b.starts[i].finalist);
    CHECK(a.starts[i].screen.J == b.starts[i].screen.J);
    CHECK(a.starts[i].nlp.J == b.starts[i].nlp.J);
  }
  CHECK(a.starts[a.winner].verification.J == b.starts[b.winner].verification.J);
}

TEST_CASE("a stop agreed by the other ranks ends the refinement on this one", "[process][refine]") {
  Problem p = paper_problem();
  p.refine.transcription.intervals = 40;
  p.refine.processes = 1;
  ReversedRunner runner(true);
  const RefinementReport r = refine_candidates(p, straight_line_candidates(p, 1.8, true), p.refine, {}, {}, &runner);
  CHECK(r.screening_stop == "interrupted");
  CHECK(r.screened == 0);
  CHECK(r.winner == -1);
  for (const StartResult& s : r.starts) CHECK_FALSE(s.finalist);
}

TEST_CASE("the refinement's starts read back from their bytes bit for bit", "[process][refine]") {
  const Problem p = paper_problem();
  std::vector<StartGuess> starts = straight_line_candidates(p, 1.8, true);
  REQUIRE(!starts.empty());
  starts[0].search_value = 1.0 / 3.0;
  starts.push_back({"empty", std::numeric_limits<double>::quiet_NaN(), {}});
  const std::vector<StartGuess> back = start_guesses_from_bytes(start_guesses_to_bytes(starts));
  REQUIRE(back.size() == starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    CHECK(back[i].route == starts[i].route);
    CHECK((back[i].search_value == starts[i].search_value || std::isnan(starts[i].search_value)));
    CHECK(back[i].trajectory.state_size == starts[i].trajectory.state_size);
    CHECK(back[i].trajectory.control_size == starts[i].trajectory.control_size);
    CHECK(back[i].trajectory.has_costates == starts[i].trajectory.has_costates);
    CHECK(back[i].trajectory.rows == starts[i].trajectory.rows);
  }
  CHECK_THROWS_AS(start_guesses_from_bytes(start_guesses_to_bytes(starts).substr(0, 20)), std::runtime_error);
}
