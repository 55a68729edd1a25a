// chassis engine balance FILE.toml: the balance of a reciprocating engine (book sections 5.10.1-5.10.2): the
// resultant force and couple of each order, split into the parts turning with and against the crank, with the
// counterweight and balance-shaft unbalance that would cancel them.

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "analysis_options.hpp"
#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/io/engine_file.hpp"
#include "chassis/nvh/engine_balance.hpp"
#include "command_registry.hpp"
#include "common.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;

struct BalanceArgs {
  CommonArgs common;
  std::string file;
  std::vector<std::string> sets;
  std::string speed;
  int orders = 12;
};

// "balanced", "a free force", ... of one order, for the headline notes and the table.
std::string Verdict(const nvh::OrderBalance& o) {
  if (o.force_max == 0.0 && o.moment_max == 0.0) return "balanced";
  std::vector<std::string> parts;
  if (o.force_max > 0.0)
    parts.push_back(o.order == 1 && o.force_backward == 0.0 ? "force turning with the crank (counterweights)"
                                                             : "free force");
  if (o.moment_max > 0.0)
    parts.push_back(o.order == 1 && o.moment_backward == 0.0 ? "couple turning with the crank (counterweights)"
                                                             : "free couple");
  return text::Join(parts, ", ");
}

report::Report BalanceReport(const BalanceArgs& a) {
  const io::EngineFile f = io::LoadEngineFile(a.file, a.sets);
  double w = f.speed.value_or(6000.0 * 2.0 * kPi / 60.0);
  if (!a.speed.empty()) w = ParseBoundedOption("--speed", a.speed, D::kAngularSpeed, Range::Positive(1e4), "rpm");
  if (a.orders < 1 || a.orders > 24)
    throw InputError("--orders " + std::to_string(a.orders) + " is outside the allowed range [1, 24]");
  const nvh::EngineBalance b = nvh::AnalyseBalance(f.engine, w, a.orders);

  report::Report rep;
  rep.title = "Engine balance of " + f.engine.name + " at " + FormatQuantity(w, D::kAngularSpeed, "rpm", 5);
  rep.sources.push_back(report::SourceFile("engine", a.file));
  auto& j = rep.data;
  j.Text("engine", f.engine.name)
      .Integer("cylinders", static_cast<std::int64_t>(f.engine.cylinders.size()))
      .Add("speed", w, D::kAngularSpeed, "rpm")
      .Add("stroke", 2.0 * f.engine.crank.crank_radius, D::kLength, "mm")
      .Add("rod_length", f.engine.crank.rod_length, D::kLength, "mm")
      .Number("rod_ratio", b.rod_ratio)
      .Add("reciprocating_mass", f.engine.reciprocating_mass, D::kMass, "kg")
      .Add("unit_force", f.engine.reciprocating_mass * f.engine.crank.crank_radius * w * w, D::kForce, "N");
  if (!b.firing_angles.empty()) {
    std::vector<double> sorted = b.firing_angles;
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> intervals;
    for (std::size_t i = 0; i < sorted.size(); ++i)
      intervals.push_back((i + 1 < sorted.size() ? sorted[i + 1] : sorted.front() + 4.0 * kPi) - sorted[i]);
    j.List("firing_angles", b.firing_angles, D::kAngle, "deg").List("firing_intervals", intervals, D::kAngle, "deg");
    rep.AddHeadline("Firing intervals", {"firing_intervals"}, "of crank, in firing sequence");
  }
  auto& rows = j.Rows("orders");
  for (const nvh::OrderBalance& o : b.orders) {
    if (o.order > 1 && o.order % 2 == 1 && o.force_max == 0.0 && o.moment_max == 0.0) continue;  // no odd orders
    rows.Row()
        .Integer("order", o.order)
        .Number("harmonic_coefficient", o.harmonic_coefficient)
        .Add("force_max", o.force_max, D::kForce, "N")
        .Add("force_forward", o.force_forward, D::kForce, "N")
        .Add("force_backward", o.force_backward, D::kForce, "N")
        .Add("moment_max", o.moment_max, D::kTorque, "N m")
        .Add("moment_forward", o.moment_forward, D::kTorque, "N m")
        .Add("moment_backward", o.moment_backward, D::kTorque, "N m")
        .Number("forward_unbalance_kg_m", o.forward_unbalance)
        .Number("backward_unbalance_kg_m", o.backward_unbalance)
        .Text("verdict", Verdict(o));
  }
  auto headline = [&](int k, const char* label) {
    if (k > a.orders) return;
    const auto& o = b.orders[k - 1];
    const std::string stem = "order_" + std::to_string(k);
    j.Child(stem).Add("force", o.force_max, D::kForce, "N").Add("moment", o.moment_max, D::kTorque, "N m");
    rep.AddHeadline(label, {stem + ".force", stem + ".moment"}, Verdict(o));
  };
  headline(1, "Primary force, couple");
  headline(2, "Secondary force, couple");
  headline(4, "Fourth-order force, couple");
  headline(6, "Sixth-order force, couple");
  rep.tables.push_back({"Resultant force and couple of each order (largest over a revolution; the parts turning "
                        "with and against the crank)",
                        "orders",
                        {{"order", ""},
                         {"force_max", ""},
                         {"force_forward", ""},
                         {"force_backward", ""},
                         {"moment_max", ""},
                         {"moment_forward", ""},
                         {"moment_backward", ""},
                         {"verdict", ""}}});
  rep.curves.push_back({"orders", "The largest resultant force and couple of each order", "orders", "order",
                        {"force_max", "moment_max"}, "N, N m", {}, {}});
  rep.assumptions.push_back("constant crank speed; the reciprocating force of each cylinder m a along its axis, "
                            "a from the exact slider crank as its harmonic series; couples about the centroid of "
                            "the cylinders (book section 5.10.2)");
  if (f.engine.rotating_mass > 0.0)
    rep.assumptions.push_back("rotating masses at the crank radius, " +
                              text::FormatNumber(100.0 * f.engine.rotating_balance, 3) +
                              " % counterweighted, in the primary (order 1, turning with the crank)");
  return rep;
}

void AddBalance(CLI::App& engine) {
  auto* c = engine.add_subcommand("balance",
                                  "Engine balance (book 5.10.1-5.10.2): resultant forces and couples of each order "
                                  "of any crank layout, counterweights and balance shafts");
  auto a = std::make_shared<BalanceArgs>();
  c->add_option("file", a->file, "Engine file (TOML; examples/nvh/*.toml)")->required();
  c->add_option("--set", a->sets, "Override a key of the file: --set stroke=\"90 mm\"");
  c->add_option("--speed", a->speed, "Crank speed, e.g. \"6000 rpm\" (default: the file's speed, else 6000 rpm)");
  c->add_option("--orders", a->orders, "Highest order, [1, 24]")->capture_default_str();
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(BalanceReport(*a), a->common); });
}

void Register(CLI::App& app) {
  auto* e = app.add_subcommand("engine",
                               "Engine-induced vibration (book section 5.10): balance of any crank layout. "
                               "Calculators: balance");
  e->require_subcommand(1, 1);
  AddBalance(*e);
}

const CommandRegistration kRegistration(96, Register);

}  // namespace
}  // namespace chassis::cli
