#include "sphereguard/sim/trace.h"

#include <cmath>
#include <sstream>

#include "sphereguard/config/control_model.h"

namespace sg::sim {
namespace {
void number(std::ostringstream& out, double value) {
  if (std::isnan(value))
    out << "nan";
  else if (std::isinf(value))
    out << (value > 0 ? "inf" : "-inf");
  else
    out << value;
}
}  // namespace

std::string traceCsv(const Trace& trace) {
  std::ostringstream out;
  out.precision(9);
  out << "t";
  const size_t dof0 = trace.samples.empty() ? 0 : static_cast<size_t>(trace.samples.front().q[0].size());
  const size_t dof1 = trace.samples.empty() ? 0 : static_cast<size_t>(trace.samples.front().q[1].size());
  // A one-arm robot's second arm is the simulation's placeholder: no columns of its own.
  const int arms = trace.arm_names[1] == config::kPlaceholderArmName ? 1 : 2;
  for (int a = 0; a < arms; ++a) {
    const std::string& arm = trace.arm_names[a];
    for (size_t k = 0; k < (a == 0 ? dof0 : dof1); ++k) out << "," << arm << "_q" << k + 1;
    out << "," << arm << "_ee_x," << arm << "_ee_y," << arm << "_ee_z";
    out << "," << arm << "_target_error," << arm << "_planned_speed," << arm << "_commanded_speed," << arm << "_s";
  }
  out << ",beta_min,repulsive_speed,gamma,true_distance,sphere_gap,status\n";
  for (const auto& s : trace.samples) {
    number(out, s.t);
    for (int a = 0; a < arms; ++a) {
      for (int k = 0; k < s.q[a].size(); ++k) {
        out << ",";
        number(out, s.q[a][k]);
      }
      for (int i = 0; i < 3; ++i) {
        out << ",";
        number(out, s.ee[a][i]);
      }
      for (double v : {s.target_error[a], s.planned_speed[a], s.commanded_speed[a], s.scale[a]}) {
        out << ",";
        number(out, v);
      }
    }
    for (double v : {s.beta_min, s.repulsive_speed, s.gamma, s.true_distance, s.sphere_gap}) {
      out << ",";
      number(out, v);
    }
    out << "," << (s.final_state ? "end" : runtime::statusName(s.status)) << "\n";
  }
  return out.str();
}

}  // namespace sg::sim
