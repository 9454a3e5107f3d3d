#pragma once
#include <cstdlib>
#include <string>
#include <vector>

#include "ocp_group/optimizer/search_space.hpp"

namespace ocp_group::test {

// The paper's printed direct vector (Sec. 7, "8,2100" read as 8.2100; SPEC §4).
inline const std::vector<double> kPaperDirect = {
    15.0129, 17.4687, 17.6772, 2.2532,   12.5488,  9.0041,  0.3886,  19.9999, 19.3899, 19.01849, -8.8472,
    -15.2669, 10.5164, 19.9044, 16.5724, 18.0328,  17.5597, 18.3563, 16.8607, 8.2100,  -18.7127, 4.3724,
    -8.9377, -0.7936, 10.6309,  18.9660, 18.4597,  18.9742, 17.2781, 14.6362, 18.4152, -13.7367, -2.8521,
    17.0837, 18.1753, 17.5278,  9.4618,  19.5178,  17.6007, 11.3479, -0.6898, -5.4015, 19.9215,  9.6850,
    0.6628};

inline std::string source_path(const std::string& relative) { return std::string(OCP_GROUP_SOURCE_DIR) + "/" + relative; }

inline std::vector<std::vector<double>> random_points(const SearchSpace& space, int count, unsigned seed) {
  return sample_uniform(space, count, seed);
}

// A problem file: one differential-drive robot driving from (0, 0) to (6, 0) past one obstacle.
inline std::string one_robot_past_obstacle(const std::string& center, double radius) {
  return "robots:\n"
         "  - name: r1\n"
         "    model: differential_drive\n"
         "    initial: [0, 0, 0]\n"
         "    target: [6, 0, 0]\n"
         "    control_lower: [-10, -10]\n"
         "    control_upper: [10, 10]\n"
         "obstacles:\n"
         "  - {center: " + center + ", radius: " + std::to_string(radius) + "}\n"
         "min_distance: 0\n"
         "epsilon: 0.01\n"
         "epsilon0: 0.1\n"
         "weights: {a: 2, b: 2, c: 1}\n"
         "objective: time\n";
}

// True when the tests run under the sanitizers (slower): long statistical tests use fewer trials.
inline bool sanitized() { return std::getenv("OCP_GROUP_SANITIZED") != nullptr; }

}  // namespace ocp_group::test
