#include "ocp_group/problem/example_problems.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ocp_group/models/model_registry.hpp"

namespace ocp_group {

namespace {
std::shared_ptr<const RobotModel> model_named(const std::string& name) {
  auto m = ModelRegistry::instance().find(name);
  if (!m) throw std::invalid_argument("unknown model '" + name + "'");
  return m;
}
Robot robot(const std::string& name, std::shared_ptr<const RobotModel> model, Eigen::VectorXd x0, Eigen::VectorXd xf,
            double u_max) {
  const int m = model->control_size();
  return {name, std::move(model), std::move(x0), std::move(xf), Eigen::VectorXd::Constant(m, -u_max),
          Eigen::VectorXd::Constant(m, u_max)};
}
const std::vector<CircularObstacle> kPaperObstacles{{5.0, 8.0, 2.0}, {5.0, 2.0, 2.0}};
}  // namespace

Problem paper_problem() {
  Problem p;
  p.source = "paper_problem()";
  auto dd = model_named("differential_drive");
  Eigen::Vector3d a(0, 0, 0), b(10, 10, 0);
  p.group = Group({robot("r1", dd, a, b, 10.0), robot("r2", dd, b, a, 10.0)}, kPaperObstacles, 2.0);
  return p;  // every other setting's default is the paper's
}

Problem circle_swap_problem(int robots, const std::string& model_name) {
  if (robots < 1) throw std::invalid_argument("circle_swap_problem: need at least one robot");
  Problem p;
  p.source = std::string("circle_swap_problem(").append(std::to_string(robots)).append(")");
  auto model = model_named(model_name);
  std::vector<Robot> list;
  for (int j = 0; j < robots; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / robots + 0.1;
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(model->state_size()), xf = x0;
    x0[model->position_x_index()] = 5.0 + 8.0 * std::cos(angle);
    x0[model->position_y_index()] = 5.0 + 8.0 * std::sin(angle);
    xf[model->position_x_index()] = 5.0 - 8.0 * std::cos(angle);
    xf[model->position_y_index()] = 5.0 - 8.0 * std::sin(angle);
    list.push_back(robot(std::string("r").append(std::to_string(j + 1)), model, x0, xf, 10.0));
  }
  p.group = Group(std::move(list), kPaperObstacles, 2.0);
  return p;
}

Problem double_integrator_problem(double x0, double v0) {
  Problem p;
  p.source = "double_integrator_problem";
  auto di = model_named("double_integrator");
  Eigen::Vector4d start(x0, 0.0, v0, 0.0);
  Robot r = robot("r1", di, start, Eigen::Vector4d::Zero(), 1.0);
  // Keep the motion on the x axis, where T* is known: the y acceleration is all but switched off.
  r.control_lower[1] = -1e-3;
  r.control_upper[1] = 1e-3;
  p.group = Group({r}, {}, 0.0);
  // With c = 1, stopping short and paying the terminal error can beat arriving: near the end δ falls at
  // about the rate time passes. A heavier terminal weight makes J's minimum the minimum-time arrival.
  p.cost.c = 10.0;
  p.pmp.t_plus = 2.5;
  p.pmp.shift_lower = -1.0;
  p.pmp.shift_upper = 1.0;
  return p;
}

}  // namespace ocp_group
