#pragma once
// The command's options: their definition on a CLI11 app and the values they were given.
#include <CLI/CLI.hpp>

#include <string>

namespace ocp_group::app {

// What the command line said, before it is checked against the problem file. A number left at -1
// (an empty text) was not given: the file's setting stands.
struct CommandLine {
  std::string method_name = "pmp", problem_path, out_dir = "out";
  std::string integrator_name, objective_name, evaluate_text, refine_name, constraints_name, extremal_name;
  std::string seed_text, max_evaluations_text, margin_text;
  int intervals = -1, starts = -1, screen_intervals = -1;
  double clearance_tolerance = -1.0;
  int runs = 1, threads = -1, generations = -1, restart_generations = -1, processes = -1;
  bool quiet = false, check = false;
  std::string mpi_split = "islands", mpi_refine = "spread";
  // Set after parsing, from whether the option was there at all: an empty --evaluate vector is an
  // error, not a search.
  bool evaluating = false, margin_given = false;
};

// The bundled default problem: in the working directory, beside an installed binary, or in the
// source tree this binary was built from.
std::string default_problem();

// Defines every option of the command on `app`, each bound to its field of `line` (whose
// problem_path is set to default_problem() first).
void define_options(CLI::App& app, CommandLine& line);

}  // namespace ocp_group::app
