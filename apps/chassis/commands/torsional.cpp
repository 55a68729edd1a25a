// chassis torsional --inertias J1,J2,... --stiffnesses k1,...: torsional vibration of a crankshaft and driveline
// (book sections 5.9.4, 5.10) as a chain of inertias and shafts: natural frequencies and mode shapes by eigenvalues,
// Holzer's method as a check, the critical speeds of engine orders and the Campbell diagram.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/nvh/torsional_chain.hpp"
#include "command_registry.hpp"
#include "common.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;

struct TorsionalArgs {
  CommonArgs common;
  std::string inertias, stiffnesses, orders = "0.5,1,1.5,2,3,4,6", max_speed = "7000 rpm";
};

// A comma-separated list of quantities in one dimension ("0.05,0.02" in SI, or with units "0.05 kg m^2,...").
std::vector<double> List(const std::string& option, const std::string& text, D d) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.find_first_not_of(' ') == std::string::npos) continue;
    const bool bare = item.find_first_not_of("0123456789.eE+- ") == std::string::npos;
    out.push_back(bare ? ParseOption(option, item, D::kDimensionless) : ParseOption(option, item, d));
    if (out.size() > 500) throw InputError(option + ": more than 500 values");
  }
  if (out.empty()) throw InputError(option + ": give a comma-separated list, e.g. 0.05,0.02,0.25");
  return out;
}

report::Report TorsionalReport(const TorsionalArgs& a) {
  nvh::TorsionalChain c;
  c.inertias = List("--inertias", a.inertias, D::kMomentOfInertia);
  c.stiffnesses = List("--stiffnesses", a.stiffnesses, D::kAngularStiffness);
  const std::vector<double> orders = List("--orders", a.orders, D::kDimensionless);
  const double n_max = ParseOption("--max-speed", a.max_speed, D::kAngularSpeed);
  if (!(n_max > 0.0 && n_max <= 2100.0))
    throw InputError("--max-speed " + a.max_speed + " is outside the allowed range (0, 20000] rpm");
  const auto modes = nvh::TorsionalModes(c);
  const auto holzer = nvh::HolzerFrequencies(c, 1.05 * modes.back().frequency + 1.0);

  report::Report rep;
  rep.title = "Torsional chain of " + std::to_string(c.inertias.size()) + " inertias";
  auto& j = rep.data;
  auto& rows = j.Rows("modes");
  for (std::size_t m = 0; m < modes.size(); ++m) {
    auto& r = rows.Row();
    r.Integer("mode", static_cast<std::int64_t>(m)).Add("frequency", modes[m].frequency, D::kFrequency, "Hz");
    r.Add("holzer_frequency", m < holzer.size() ? std::optional<double>(holzer[m]) : std::nullopt, D::kFrequency,
          "Hz");
    r.Integer("nodes", modes[m].nodes).List("shape", modes[m].shape, D::kDimensionless, "");
  }
  if (modes.size() > 1) {
    j.Add("first_frequency", modes[1].frequency, D::kFrequency, "Hz");
    rep.AddHeadline("First torsional mode", {"first_frequency"}, "(eigenvalues; Holzer's roots in the table)");
  }
  if (holzer.size() != modes.size())
    rep.warnings.push_back("Holzer's scan found " + std::to_string(holzer.size()) + " of the " +
                           std::to_string(modes.size()) + " frequencies (close roots in one scan step)");
  auto& crit = j.Rows("critical_speeds");
  for (std::size_t m = 1; m < modes.size(); ++m)
    for (double q : orders) {
      const double n = nvh::CriticalSpeed(modes[m].frequency, q);
      if (n <= n_max)
        crit.Row().Integer("mode", static_cast<std::int64_t>(m)).Number("order", q).Add("speed", n, D::kAngularSpeed,
                                                                                         "rpm");
    }
  rep.tables.push_back({"Modes", "modes", {{"mode", ""}, {"frequency", ""}, {"holzer_frequency", ""}, {"nodes", ""}}});
  rep.tables.push_back({"Critical speeds below the maximum speed", "critical_speeds",
                        {{"mode", ""}, {"order", ""}, {"speed", ""}}});
  // The Campbell diagram: each order's frequency q n against the speed, and the natural frequencies as lines.
  auto& campbell = j.Rows("campbell");
  for (int i = 0; i <= 100; ++i) {
    const double n = n_max * i / 100.0;
    auto& r = campbell.Row();
    r.Add("speed", n, D::kAngularSpeed, "rpm");
    for (double q : orders) r.Add("order_" + text::FormatNumber(q, 3), q * n / (2.0 * kPi), D::kFrequency, "Hz");
    for (std::size_t m = 1; m < modes.size() && m <= 3; ++m)
      r.Add("mode_" + std::to_string(m), modes[m].frequency, D::kFrequency, "Hz");
  }
  std::vector<std::string> ys;
  for (double q : orders) ys.push_back("order_" + text::FormatNumber(q, 3));
  for (std::size_t m = 1; m < modes.size() && m <= 3; ++m) ys.push_back("mode_" + std::to_string(m));
  rep.curves.push_back({"campbell", "Campbell diagram: engine orders and the first natural frequencies against speed",
                        "campbell", "speed", ys, "frequency (Hz)", {}, {}});
  rep.assumptions.push_back("a free-free chain, undamped; Holzer's residual torque scanned in 20000 steps and "
                            "bisected (book section 5.10)");
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand("torsional",
                               "Torsional vibration of a chain of inertias and shafts (book 5.9.4, 5.10): modes by "
                               "eigenvalues and Holzer, critical speeds, Campbell diagram");
  auto a = std::make_shared<TorsionalArgs>();
  c->add_option("--inertias", a->inertias, "Inertias J1,J2,... in kg m^2")->required();
  c->add_option("--stiffnesses", a->stiffnesses, "Shaft stiffnesses k1,... in N m/rad (one fewer)")->required();
  c->add_option("--orders", a->orders, "Engine orders for the critical speeds")->capture_default_str();
  c->add_option("--max-speed", a->max_speed, "Highest engine speed")->capture_default_str();
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(TorsionalReport(*a), a->common); });
}

const CommandRegistration kRegistration(98, Register);

}  // namespace
}  // namespace chassis::cli
