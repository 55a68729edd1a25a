#pragma once
// The report of `chassis suspension`: text tables, curves and the JSON contract (docs/cli.md).

#include "chassis/mechanics/vehicle.hpp"
#include "chassis/suspension/suspension_analysis.hpp"
#include "report/report.hpp"

namespace chassis::cli::suspension_report {

report::Report BuildReport(const mechanics::Vehicle& v, const suspension::SuspensionParameters& p,
                   const suspension::SuspensionResult& r, const suspension::SuspensionOptions& o);

}  // namespace chassis::cli::suspension_report
