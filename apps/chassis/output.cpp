#include "output.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "html_report.hpp"
#include "report/explanation_json.hpp"
#include "report/render.hpp"

namespace chassis::cli {
namespace {

std::string Pad(const std::string& s, std::size_t width, bool right) {
  // Width counts bytes; the cells Chassis writes are ASCII.
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

void RenderTable(std::ostringstream& out, const TextTable& t) {
  out << "\n" << t.title << "\n";
  std::vector<std::size_t> width(t.header.size(), 0);
  for (std::size_t c = 0; c < t.header.size(); ++c) width[c] = t.header[c].size();
  for (const auto& row : t.rows)
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (std::size_t c = 0; c < t.header.size(); ++c) out << (c ? "  " : "  ") << Pad(t.header[c], width[c], c > 0);
  out << "\n";
  for (std::size_t c = 0; c < t.header.size(); ++c) out << "  " << std::string(width[c], '-');
  out << "\n";
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) out << "  " << Pad(row[c], width[c], c > 0);
    out << "\n";
  }
}

std::string RenderText(const Report& r) {
  std::ostringstream out;
  out << r.title << "\n";
  std::size_t label_width = 0;
  for (const auto& [label, value] : r.summary) label_width = std::max(label_width, label.size());
  for (const auto& [label, value] : r.summary) out << "  " << Pad(label, label_width, false) << "  " << value << "\n";
  for (const auto& t : r.tables) RenderTable(out, t);
  for (const auto& w : r.warnings) out << "\nwarning: " << w << "\n";
  return out.str();
}

// Every number in the JSON must be finite: a NaN here is a bug, never an output.
void CheckFinite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::logic_error("internal error: the result field " + path + " is not a finite number");
  if (j.is_object())
    for (const auto& [k, v] : j.items()) CheckFinite(v, path + "." + k);
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) CheckFinite(j[i], path + "[" + std::to_string(i) + "]");
}

std::string RenderCsv(const Report& r, const std::string& name) {
  if (r.curves.empty()) throw InputError("this analysis has no curves to write as CSV; use --json");
  const Curve* curve = &r.curves.front();
  if (!name.empty()) {
    curve = nullptr;
    std::vector<std::string> names;
    for (const auto& c : r.curves) {
      names.push_back(c.name);
      if (c.name == name) curve = &c;
    }
    if (!curve)
      throw InputError("--curve " + name + ": no such curve" + text::DidYouMean(name, names) + "; this analysis has " +
                       text::Join(names));
  }
  std::ostringstream out;
  out << text::Join(curve->columns, ",") << "\n";
  for (const auto& row : curve->rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out << ",";
      if (std::isfinite(row[c])) out << text::FormatNumber(row[c], 8);
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace

std::string RenderExplanation(const Explanation& e) { return report::ExplanationText(e); }

std::string Render(const Report& r, const OutputOptions& o) {
  switch (o.format) {
    case Format::kJson: {
      nlohmann::json j = r.json;
      if (!r.warnings.empty() || !j.contains("warnings")) j["warnings"] = r.warnings;
      if (o.explain) j["explanation"] = report::ExplanationJson(r.explanation);
      CheckFinite(j, "result");
      return j.dump(2) + "\n";
    }
    case Format::kCsv: return RenderCsv(r, o.curve);
    case Format::kHtml: return RenderHtml(r, o.explain ? RenderExplanation(r.explanation) : std::string());
    case Format::kText: break;
  }
  CheckFinite(r.json, "result");
  std::string text = RenderText(r);
  if (o.explain) text += RenderExplanation(r.explanation);
  return text;
}

void WriteOutput(const std::string& text, const std::string& path) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    return;
  }
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code is_dir;
  if (fs::is_directory(target, is_dir))
    throw InputError(path + ": is a folder; give the name of the output file, e.g. " +
                     (target / "report.html").string());
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path temp = dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write the output file (does the folder exist?)");
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(temp, ignored);
      throw InputError(path + ": writing the output file failed");
    }
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw InputError(path + ": cannot replace the output file: " + ec.message());
  }
}

}  // namespace chassis::cli
