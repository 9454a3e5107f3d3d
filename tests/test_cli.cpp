// The ocp_group command end to end: outputs written whole and consistent, bad input refused with
// exit code 1 and nothing written, --evaluate replays, series, and Ctrl-C keeps the best so far.
#include <catch2/catch.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli_helpers.hpp"
#include "test_helpers.hpp"

namespace fs = std::filesystem;
using ocp_group::test::source_path;
using namespace ocp_group::test::cli;

namespace {

const std::string kPaperDirect =
    "15.0129,17.4687,17.6772,2.2532,12.5488,9.0041,0.3886,19.9999,19.3899,19.01849,-8.8472,-15.2669,10.5164,"
    "19.9044,16.5724,18.0328,17.5597,18.3563,16.8607,8.2100,-18.7127,4.3724,-8.9377,-0.7936,10.6309,18.9660,"
    "18.4597,18.9742,17.2781,14.6362,18.4152,-13.7367,-2.8521,17.0837,18.1753,17.5278,9.4618,19.5178,17.6007,"
    "11.3479,-0.6898,-5.4015,19.9215,9.6850,0.6628";

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("an end-to-end run writes every file and they agree", "[cli]") {
  for (const std::string method : {"pmp", "direct"}) {
    DYNAMIC_SECTION(method) {
      const fs::path dir = fresh_dir("e2e_" + method), out = dir / "out";
      const Run r = run("--method " + method + " " + source_path("data/paper_two_robots.yaml") +
                            " --generations 2 --seed 3 --threads 2 --quiet --starts 1 --intervals 30 --out " + out.string(),
                        dir);
      INFO(r.err);
      REQUIRE(r.code == 0);
      for (const char* f : {"summary.yaml", "trajectory.csv", "log.csv"}) REQUIRE(fs::exists(out / f));
      for (const auto& e : fs::directory_iterator(out)) REQUIRE(e.path().string().find(".tmp.") == std::string::npos);
      const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
      for (const char* key : {"method", "status", "t_f", "J", "F", "terminal_error", "P_phi", "P_chi", "evaluations",
                              "wall_seconds", "seed", "threads", "best_vector", "settings", "version", "verified"})
        REQUIRE(s[key].IsDefined());
      for (const char* key : {"terminal_error", "min_obstacle_clearance", "min_robot_distance", "J"})
        REQUIRE(s["verified"][key].IsDefined());
      REQUIRE(s["method"].as<std::string>() == method);
      // The result's integration is described by the stage that made it: a refined result comes
      // from the NLP's multiple shooting on the refinement's grid, not from a search integration.
      const std::string stage = s["result_stage"].as<std::string>();
      REQUIRE((stage == "nlp" || stage == "extremal" || stage == "search"));
      if (stage == "nlp") {
        CHECK(s["refinement"].IsDefined());
        CHECK_FALSE(s["integration_status"].IsDefined());
        CHECK(s["integration"]["intervals"].as<int>() == 30);
        CHECK(s["integration"]["integrator"].as<std::string>() == "rk4 multiple shooting");
      }
      if (stage == "search") CHECK(s["integration"]["steps"].as<long>() > 0);
      REQUIRE(s["seed"].as<int>() == 3);
      REQUIRE(s["threads"].as<int>() == 2);
      REQUIRE(s["evaluations"].as<long>() == 32 + 2 * 32 * 36);
      REQUIRE(s["best_vector"].size() == (method == "pmp" ? 11u : 45u));
      const double J = s["J"].as<double>(), t_f = s["t_f"].as<double>(), F = s["F"].as<double>();
      REQUIRE(J == Approx(t_f + F));
      REQUIRE(F == Approx(s["terminal_error"].as<double>() + s["P_phi"].as<double>() + s["P_chi"].as<double>()));
      // The settings block is a complete problem file.
      REQUIRE(s["settings"]["robots"].size() == 2);
      // log.csv: one row per generation, its last best is the search's J (objective 'time'); the
      // refinement starts from it and may only improve on it.
      const auto log = read_csv(out / "log.csv");
      REQUIRE(log[0][0] == "generation");
      REQUIRE(log.size() == 1 + 3);
      const YAML::Node refinement = s["refinement"];
      REQUIRE(refinement.IsDefined());
      REQUIRE(std::stod(log.back()[2]) == Approx(refinement["search_J"].as<double>()).epsilon(1e-9));
      const bool adopted = refinement["adopted"].as<bool>();
      REQUIRE(refinement["starts"].size() >= 2);  // at least the two straight-line starts
      if (adopted) {
        REQUIRE(s["status"].as<std::string>() == "locally_optimal");
        REQUIRE(J < refinement["search_J"].as<double>());
        REQUIRE(s["verified"]["J"].as<double>() == Approx(J).margin(1e-2));
      } else {
        REQUIRE(std::stod(log.back()[2]) == Approx(J).epsilon(1e-9));
      }
      // trajectory.csv: rectangular, ends at t_f (the verified one for a refined result: the
      // independent replay of the NLP's controls, whose early stop may come a little sooner).
      const auto tr = read_csv(out / "trajectory.csv");
      REQUIRE(tr.size() > 10);
      for (const auto& row : tr) REQUIRE(row.size() == tr[0].size());
      REQUIRE(std::stod(tr.back()[0]) == Approx(adopted ? s["verified"]["t_f"].as<double>() : t_f).margin(1e-9));
      const std::string header = [&] {
        std::string h;
        for (const auto& c : tr[0]) h += c + ",";
        return h;
      }();
      REQUIRE_THAT(header, Catch::Contains("r1_x,") && Catch::Contains("r2_u2,") && Catch::Contains("r1_delta,") &&
                               Catch::Contains("r2_obstacle_clearance,") && Catch::Contains("r1_robot_distance,"));
      if (method == "pmp" && !adopted) REQUIRE_THAT(header, Catch::Contains("r1_psi_theta,") && Catch::Contains("r2_sigma_u1,"));
      fs::remove_all(dir);
    }
  }
}

TEST_CASE("evaluating a given vector replays the paper's direct vector through the command", "[cli][direct]") {
  for (const std::string integrator : {"cvode", "rk4"}) {
    DYNAMIC_SECTION(integrator) {
      const fs::path dir = fresh_dir("evaluate_" + integrator), out = dir / "out";
      const Run r = run("--method direct --integrator " + integrator + " --evaluate " + kPaperDirect + " --out " +
                            out.string() + " " + source_path("data/paper_two_robots.yaml"),
                        dir);
      INFO(r.err);
      REQUIRE(r.code == 0);
      const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
      REQUIRE(s["mode"].as<std::string>() == "evaluate");
      REQUIRE(s["t_f"].as<double>() == Approx(2.040).margin(0.005));
      REQUIRE(s["terminal_error"].as<double>() < 0.01);
      REQUIRE(s["F"].as<double>() > 0.004);
      REQUIRE(s["F"].as<double>() < 0.012);
      // The independent check agrees, and sees robot 1 cut about 0.06 into the upper obstacle.
      REQUIRE(s["verified"]["agrees_with_search"].as<bool>());
      REQUIRE(s["verified"]["min_obstacle_clearance"].as<double>() == Approx(-0.06).margin(0.01));
      REQUIRE(s["verified"]["min_robot_distance"].as<double>() > 2.0);
      REQUIRE(s["status"].as<std::string>() == "solved");
      fs::remove_all(dir);
    }
  }
}

TEST_CASE("the clearance-tolerance option sets the verification's tolerance and the status names the cut", "[cli][direct]") {
  // The paper's direct vector cuts about 0.06 into an obstacle: within 5 % of its radius, not 1 %.
  const fs::path dir = fresh_dir("clearance_tolerance"), out = dir / "out";
  const Run r = run("--method direct --clearance-tolerance 0.01 --evaluate " + kPaperDirect + " --out " + out.string() +
                        " " + source_path("data/paper_two_robots.yaml"),
                    dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
  CHECK(s["status"].as<std::string>() == "constraints_violated");
  CHECK_THAT(r.err, Catch::Contains("inside obstacle") && Catch::Contains("at t = "));
  CHECK(run("--clearance-tolerance 1.5 --evaluate " + kPaperDirect, dir).code == 1);
  fs::remove_all(dir);
}

TEST_CASE("bad input exits 1 with the error on stderr and writes nothing", "[cli]") {
  const fs::path dir = fresh_dir("bad"), out = dir / "out";
  SECTION("bad problem file") {
    const Run r = run(source_path("tests/bad_problems/negative_radius.yaml") + " --out " + out.string(), dir);
    REQUIRE(r.code == 1);
    REQUIRE_THAT(r.err, Catch::Contains("obstacles[1].radius") && Catch::Contains("negative_radius.yaml:"));
  }
  SECTION("missing problem file") {
    const Run r = run("/nonexistent.yaml --out " + out.string(), dir);
    REQUIRE(r.code == 1);
    REQUIRE_THAT(r.err, Catch::Contains("/nonexistent.yaml"));
  }
  SECTION("a search vector of the wrong length") {
    const Run r = run("--method pmp --evaluate 1,2,3 --out " + out.string(), dir);
    REQUIRE(r.code == 1);
    REQUIRE_THAT(r.err, Catch::Contains("11 components"));
  }
  SECTION("a search vector that is not numbers") {
    const Run r = run("--method pmp --evaluate 1,x,3 --out " + out.string(), dir);
    REQUIRE(r.code == 1);
    REQUIRE_THAT(r.err, Catch::Contains("'x' is not a number"));
  }
  SECTION("unknown option and bad option values") {
    REQUIRE(run("--colour red --out " + out.string(), dir).code == 1);
    REQUIRE(run("--method newton --out " + out.string(), dir).code == 1);
    REQUIRE(run("--integrator euler --out " + out.string(), dir).code == 1);
    REQUIRE(run("--runs 0 --out " + out.string(), dir).code == 1);
  }
  REQUIRE_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("the check option validates the input and prints the resolved settings and sizes without writing", "[cli]") {
  const fs::path dir = fresh_dir("check"), out = dir / "out";
  const std::string paper = source_path("data/paper_two_robots.yaml");
  SECTION("the paper's problem, direct") {
    const Run r = run("--check --method direct " + paper + " --out " + out.string(), dir);
    REQUIRE(r.code == 0);
    const YAML::Node y = YAML::Load(r.out);
    REQUIRE(y["check"].as<std::string>() == "ok");
    REQUIRE(y["method"].as<std::string>() == "direct");
    const YAML::Node sizes = y["sizes"];
    CHECK(sizes["robots"].as<int>() == 2);
    CHECK(sizes["pairs"].as<int>() == 1);
    CHECK(sizes["obstacles"].as<int>() == 2);
    CHECK(sizes["search_dimension"].as<int>() == 45);  // 2 robots x 2 controls x 11 nodes + q_T
    // (N + 1) n + N m + 1 variables, N n + n constraints for n = 6 states, m = 4 controls.
    CHECK(sizes["nlp_full_grid"]["intervals"].as<int>() == 80);
    CHECK(sizes["nlp_full_grid"]["variables"].as<int>() == 81 * 6 + 80 * 4 + 1);
    CHECK(sizes["nlp_full_grid"]["constraints"].as<int>() == 80 * 6 + 6);
    CHECK(sizes["nlp_screening_grid"]["intervals"].as<int>() == 20);
    CHECK(sizes["nlp_screening_grid"]["variables"].as<int>() == 21 * 6 + 20 * 4 + 1);
    // The settings in problem-file form, defaults filled in: what load_problem reads back.
    CHECK(y["settings"]["direct"]["generations"].as<int>() == 1024);
    CHECK(y["settings"]["refine"].IsMap());
    CHECK(y["runs"].as<int>() == 1);
  }
  SECTION("options are resolved into the settings and the sizes") {
    const Run r = run("--check --method pmp --constraints hard --intervals 40 --screen-intervals 40 --generations 7 "
                      "--seed 11 --threads 1 --out " + out.string(), dir);
    REQUIRE(r.code == 0);
    const YAML::Node y = YAML::Load(r.out);
    CHECK(y["sizes"]["search_dimension"].as<int>() == 11);  // 6 costates + q_T + 4 special values
    CHECK(y["sizes"]["constraints"].as<std::string>() == "hard");
    CHECK(y["sizes"]["nlp_full_grid"]["variables"].as<int>() == 41 * 6 + 40 * 4 + 1);
    CHECK(y["sizes"]["nlp_full_grid"]["inequalities"].as<int>() == (2 * 40 - 1) * (2 * 2 + 1));
    CHECK(y["sizes"]["nlp_screening_grid"]["intervals"].as<int>() == 40);
    CHECK(y["settings"]["pmp"]["generations"].as<int>() == 7);
    CHECK(y["settings"]["optimizer"]["seed"].as<int>() == 11);
    CHECK(y["threads"].as<int>() == 1);
  }
  SECTION("a bad file exits 1 with the loader's message") {
    const Run r = run("--check " + source_path("tests/bad_problems/negative_radius.yaml") + " --out " + out.string(), dir);
    REQUIRE(r.code == 1);
    REQUIRE_THAT(r.err, Catch::Contains("obstacles[1].radius") && Catch::Contains("negative_radius.yaml:"));
    REQUIRE(r.out.empty());
  }
  SECTION("an output directory a run would refuse exits 1") {
    fs::create_directories(dir / "precious");
    std::ofstream(dir / "precious" / "notes.txt") << "not a run\n";
    const Run r = run("--check --out " + (dir / "precious").string(), dir);
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("precious"));
    CHECK(fs::exists(dir / "precious" / "notes.txt"));
    fs::remove_all(dir / "precious");
  }
  SECTION("a bad option exits 1") {
    CHECK(run("--check --intervals 1 --out " + out.string(), dir).code == 1);
    CHECK(run("--check --method newton --out " + out.string(), dir).code == 1);
    const Run r = run("--check --method direct --evaluate 1,2 --out " + out.string(), dir);
    CHECK(r.code == 1);
    CHECK_THAT(r.err, Catch::Contains("--evaluate"));
  }
  REQUIRE_FALSE(fs::exists(out));
  REQUIRE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);  // stdout.txt, stderr.txt
  fs::remove_all(dir);
}

TEST_CASE("the version and help options", "[cli]") {
  const fs::path dir = fresh_dir("version");
  Run r = run("--version", dir);
  REQUIRE(r.code == 0);
  REQUIRE_THAT(r.out, Catch::Contains("ocp_group 0."));
  r = run("--help", dir);
  REQUIRE(r.code == 0);
  REQUIRE_THAT(r.out, Catch::Contains("--evaluate") && Catch::Contains("--runs"));
  fs::remove_all(dir);
}

TEST_CASE("a series writes each run and series.yaml", "[cli]") {
  const fs::path dir = fresh_dir("series"), out = dir / "out";
  const Run r = run("--method pmp --runs 3 --seed 10 --generations 1 --quiet --integrator rk4 --refine none --out " +
                        out.string(), dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const YAML::Node s = YAML::LoadFile((out / "series.yaml").string());
  REQUIRE(s["runs"].as<int>() == 3);
  REQUIRE(s["seeds"][0].as<int>() == 10);
  REQUIRE(s["seeds"][2].as<int>() == 12);
  std::vector<double> J;
  for (const char* run_dir : {"run-01", "run-02", "run-03"}) {
    const YAML::Node rs = YAML::LoadFile((out / run_dir / "summary.yaml").string());
    J.push_back(rs["J"].as<double>());
  }
  REQUIRE(s["J"]["best"].as<double>() == Approx(*std::min_element(J.begin(), J.end())));
  REQUIRE(s["J"]["worst"].as<double>() == Approx(*std::max_element(J.begin(), J.end())));
  fs::remove_all(dir);
}

TEST_CASE("SIGINT stops the search and still writes the best result so far", "[cli]") {
  const fs::path dir = fresh_dir("sigint"), out = dir / "out";
  fs::create_directories(dir);
  const std::string out_s = out.string(), problem = source_path("data/paper_two_robots.yaml");
  const pid_t pid = spawn({"--method", "pmp", problem, "--generations", "100000", "--quiet", "--refine", "none", "--out", out_s});
  REQUIRE(pid > 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  REQUIRE(::kill(pid, SIGINT) == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 130);
  const YAML::Node s = YAML::LoadFile((out / "summary.yaml").string());
  REQUIRE(s["interrupted"].as<bool>());
  REQUIRE(s["result_stage"].as<std::string>() == "search");
  REQUIRE(s["integration_status"].IsDefined());
  REQUIRE(s["stop_reason"].as<std::string>() == "interrupted");
  REQUIRE(s["best_vector"].size() == 11u);
  REQUIRE(s["verified"]["simulated"].IsDefined());
  REQUIRE(s["evaluations"].as<long>() < 32 + 100000LL * 32 * 36);
  REQUIRE(fs::exists(out / "trajectory.csv"));
  REQUIRE(fs::exists(out / "log.csv"));
  fs::remove_all(dir);
}
