// The text rendering: the title, the headline values aligned in a column, each table with its headings, the
// warnings and assumptions, and (with --explain) the calculation note.

#include <algorithm>
#include <sstream>

#include "report/render.hpp"

namespace chassis::cli::report {
namespace {

std::string Pad(const std::string& s, std::size_t width, bool right) {
  // Width counts bytes; the cells Chassis writes are ASCII.
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

std::vector<std::vector<std::string>> PivotCells(const Array& rows, const Pivot& p) {
  std::vector<std::vector<std::string>> cells{{p.name_heading}};
  std::vector<std::string> names;
  for (const auto& row : rows.rows()) {
    const auto heading = row->Get(p.heading);
    cells[0].push_back(heading ? CellText(*heading, false) : "");
    const auto inner = row->Get(p.inner);
    if (!inner || !std::holds_alternative<std::shared_ptr<Array>>(*inner)) continue;
    for (const auto& r : std::get<std::shared_ptr<Array>>(*inner)->rows()) {
      const auto name = r->Get(p.name);
      const std::string text = name ? CellText(*name, false) : "";
      if (std::find(names.begin(), names.end(), text) == names.end()) names.push_back(text);
    }
  }
  for (const auto& name : names) {
    std::vector<std::string> line{name};
    for (const auto& row : rows.rows()) {
      std::string cell = "-";
      const auto inner = row->Get(p.inner);
      if (inner && std::holds_alternative<std::shared_ptr<Array>>(*inner))
        for (const auto& r : std::get<std::shared_ptr<Array>>(*inner)->rows()) {
          const auto n = r->Get(p.name);
          if (!n || CellText(*n, false) != name) continue;
          for (const auto& field : p.values)
            if (const auto v = r->Get(field)) {
              cell = CellText(*v, false);
              break;
            }
        }
      line.push_back(cell);
    }
    cells.push_back(std::move(line));
  }
  return cells;
}

}  // namespace

std::string HeadlineText(const Report& report, const Headline& h) {
  std::string out;
  bool absent = false;
  std::vector<std::string> texts;
  for (std::size_t k = 0; k < h.values.size(); ++k) {
    const auto v = Resolve(report.data, h.values[k]);
    if (const auto* q = std::get_if<Quantity>(&*v); q && !q->si) absent = true;
    texts.push_back(CellText(*v, true));
    out += (k ? ", " : "") + texts.back();
  }
  if (absent && h.values.size() == 1) return "not reached";
  if (h.note.find("{0}") != std::string::npos) {  // a sentence with the values in their places
    std::string s = h.note;
    for (std::size_t k = 0; k < texts.size(); ++k) {
      const std::string mark = "{" + std::to_string(k) + "}";
      for (auto at = s.find(mark); at != std::string::npos; at = s.find(mark, at + texts[k].size()))
        s.replace(at, mark.size(), texts[k]);
    }
    return s;
  }
  return h.note.empty() ? out : out + " " + h.note;
}

std::vector<std::vector<std::string>> TableCells(const Report& report, const Table& t) {
  if (!t.entries.empty()) {
    std::vector<std::vector<std::string>> cells{{"quantity", "value"}};
    for (const auto& e : t.entries) {
      const bool absent = std::any_of(e.values.begin(), e.values.end(), [&](const Ref& r) {
        const auto v = Resolve(report.data, r);
        const auto* q = v ? std::get_if<Quantity>(&*v) : nullptr;
        return !v || (q && !q->si);
      });
      if (!absent) cells.push_back({e.label, HeadlineText(report, e)});
    }
    return cells;
  }
  if (t.pivot) return PivotCells(RowsAt(report, t.rows), *t.pivot);
  // The rows: those of an array, or the child objects of an object (each named by its key, the column "@key").
  std::vector<std::pair<std::string, const Object*>> rows;
  const auto at = FindPath(report.data, t.rows);
  if (const auto* object = at ? std::get_if<std::shared_ptr<Object>>(&*at) : nullptr) {
    for (const auto& f : (*object)->fields())
      if (const auto* child = std::get_if<std::shared_ptr<Object>>(&f.value)) rows.emplace_back(f.stem, child->get());
  } else {
    for (const auto& row : RowsAt(report, t.rows).rows()) rows.emplace_back("", row.get());
  }
  const Object* first = rows.empty() ? nullptr : rows.front().second;
  std::vector<std::vector<std::string>> cells(1);
  for (const auto& c : t.columns) cells[0].push_back(c.field == "@key" ? c.heading : ColumnHeading(c, first));
  const std::size_t n = rows.size(), stride = std::max<std::size_t>(t.stride, 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i % stride != 0 && i + 1 != n) continue;
    std::vector<std::string> line;
    for (const auto& c : t.columns) {
      if (c.field == "@key") {
        line.push_back(rows[i].first);
        continue;
      }
      const auto v = rows[i].second->Get(c.field);
      line.push_back(v ? CellText(*v, false) : "");
    }
    cells.push_back(std::move(line));
  }
  return cells;
}

std::string RenderText(const Report& report, bool explain) {
  std::ostringstream out;
  out << report.title << "\n";
  std::size_t label_width = 0;
  for (const auto& h : report.headlines) label_width = std::max(label_width, h.label.size());
  for (const auto& h : report.headlines)
    out << "  " << Pad(h.label, label_width, false) << "  " << HeadlineText(report, h) << "\n";
  for (const auto& t : report.tables) {
    const auto cells = TableCells(report, t);
    std::vector<std::size_t> width(cells[0].size(), 0);
    for (const auto& row : cells)
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    out << "\n" << t.title << "\n";
    for (std::size_t r = 0; r < cells.size(); ++r) {
      for (std::size_t c = 0; c < cells[r].size(); ++c) out << "  " << Pad(cells[r][c], width[c], c > 0);
      out << "\n";
      if (r == 0) {
        for (std::size_t c = 0; c < width.size(); ++c) out << "  " << std::string(width[c], '-');
        out << "\n";
      }
    }
  }
  for (const auto& w : report.warnings) out << "\nwarning: " << w << "\n";
  if (!report.assumptions.empty()) {
    out << "\nAssumptions\n";
    for (const auto& a : report.assumptions) out << "  - " << a << "\n";
  }
  std::string text = out.str();
  if (explain) text += ExplanationText(report.explanation);
  return text;
}

}  // namespace chassis::cli::report
