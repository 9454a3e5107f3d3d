#include "ocp_group/models/model_registry.hpp"

#include <mutex>

#include "ocp_group/models/differential_drive.hpp"
#include "ocp_group/models/double_integrator.hpp"
#include "ocp_group/models/unicycle.hpp"

namespace ocp_group {

namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

ModelRegistry::ModelRegistry() {
  // Built-in models: one line each.
  add<models::DifferentialDrive>();
  add<models::Unicycle>();
  add<models::DoubleIntegrator>();
}

ModelRegistry& ModelRegistry::instance() {
  static ModelRegistry registry;
  return registry;
}

void ModelRegistry::add(const std::string& name, std::shared_ptr<const RobotModel> model) {
  std::lock_guard lock(registry_mutex());
  models_[name] = std::move(model);
}

std::shared_ptr<const RobotModel> ModelRegistry::find(const std::string& name) const {
  std::lock_guard lock(registry_mutex());
  auto it = models_.find(name);
  return it == models_.end() ? nullptr : it->second;
}

std::vector<std::string> ModelRegistry::names() const {
  std::lock_guard lock(registry_mutex());
  std::vector<std::string> out;
  for (const auto& [name, model] : models_) out.push_back(name);
  return out;
}

}  // namespace ocp_group
