#pragma once
// Models by name, as the problem file names them. Built-in models are registered in
// src/models/model_registry.cpp (one line each); a program can add its own with register_model<M>().
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ocp_group/models/model_adapter.hpp"

namespace ocp_group {

class ModelRegistry {
 public:
  static ModelRegistry& instance();

  template <class M>
  void add() {
    add(M::kName, std::make_shared<const ModelAdapter<M>>());
  }
  void add(const std::string& name, std::shared_ptr<const RobotModel> model);
  // nullptr when the name is unknown.
  std::shared_ptr<const RobotModel> find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  ModelRegistry();
  std::map<std::string, std::shared_ptr<const RobotModel>> models_;
};

template <class M>
void register_model() {
  ModelRegistry::instance().add<M>();
}

}  // namespace ocp_group
