#include "report/document.hpp"

#include <stdexcept>
#include <tuple>
#include <vector>

#include "chassis/core/text.hpp"

namespace chassis::cli::report {

namespace {

// The factor of a display unit, looked up in the units table once per unit and dimension: a curve of a time history
// shows hundreds of thousands of values in a handful of units.
double DisplayFactor(const std::string& unit, units::Dimension d) {
  thread_local std::vector<std::tuple<std::string, units::Dimension, double>> cache;
  for (const auto& [u, dimension, factor] : cache)
    if (dimension == d && u == unit) return factor;
  const double factor = units::ToSiFactor(unit, d);
  if (cache.size() < 64) cache.emplace_back(unit, d, factor);
  return factor;
}

}  // namespace

double Quantity::Display() const { return si.value() / DisplayFactor(unit, dimension); }

std::string Quantity::Text() const {
  if (!si) return "-";
  return text::FormatNumber(Display(), digits) + (unit.empty() ? "" : " " + unit);
}

std::string Field::Key() const {
  if (!legacy_key.empty()) return legacy_key;
  std::string suffix;
  if (const auto* q = std::get_if<Quantity>(&value)) suffix = units::KeySuffix(q->unit);
  if (const auto* l = std::get_if<QuantityList>(&value)) suffix = units::KeySuffix(l->unit);
  return suffix.empty() ? stem : stem + "_" + suffix;
}

std::vector<std::pair<std::string, std::string>> Field::Keys() const {
  std::vector<std::pair<std::string, std::string>> keys;
  const auto* q = std::get_if<Quantity>(&value);
  keys.emplace_back(Key(), q ? q->unit : std::string());
  for (const auto& unit : also_in) {
    const std::string suffix = units::KeySuffix(unit);
    keys.emplace_back(suffix.empty() ? stem : stem + "_" + suffix, unit);
  }
  return keys;
}

Value InUnit(const Value& value, const std::string& unit) {
  Value out = value;
  if (auto* q = std::get_if<Quantity>(&out)) {
    units::ToSiFactor(unit, q->dimension);  // a unit of the quantity's dimension, or a defect of the view
    q->unit = unit;
  }
  return out;
}

Object& Object::Put(const std::string& stem, Value v) {
  fields_.push_back(Field{stem, std::move(v), {}, {}});
  return *this;
}

Object& Object::Add(const std::string& stem, double si, units::Dimension d, const std::string& unit, int digits) {
  return Put(stem, Quantity{si, d, unit, digits});
}

Object& Object::Add(const std::string& stem, std::optional<double> si, units::Dimension d, const std::string& unit,
                    int digits) {
  return Put(stem, Quantity{si, d, unit, digits});
}

Object& Object::Number(const std::string& stem, double value, int digits) {
  return Put(stem, Quantity{value, units::Dimension::kDimensionless, "", digits});
}

Object& Object::Integer(const std::string& stem, std::int64_t value) { return Put(stem, value); }
Object& Object::Flag(const std::string& stem, bool value) { return Put(stem, value); }
Object& Object::Text(const std::string& stem, const std::string& value) { return Put(stem, value); }
Object& Object::Texts(const std::string& stem, std::vector<std::string> values) { return Put(stem, std::move(values)); }
Object& Object::Null(const std::string& stem) { return Put(stem, std::monostate{}); }

Object& Object::List(const std::string& stem, std::vector<double> si, units::Dimension d, const std::string& unit) {
  return Put(stem, QuantityList{std::move(si), d, unit, 4});
}

Object& Object::LegacyKey(const std::string& key) {
  if (fields_.empty()) throw std::logic_error("LegacyKey before any field");
  fields_.back().legacy_key = key;
  return *this;
}

Object& Object::AlsoIn(const std::string& unit) {
  if (fields_.empty() || !std::holds_alternative<Quantity>(fields_.back().value))
    throw std::logic_error("AlsoIn after a field that is not a quantity");
  units::ToSiFactor(unit, std::get<Quantity>(fields_.back().value).dimension);
  fields_.back().also_in.push_back(unit);
  return *this;
}

Object& Object::Child(const std::string& stem) {
  for (auto& f : fields_)
    if (f.stem == stem)
      if (auto* existing = std::get_if<std::shared_ptr<Object>>(&f.value)) return **existing;
  auto child = std::make_shared<Object>();
  Object& ref = *child;
  Put(stem, std::move(child));
  return ref;
}

Array& Object::Rows(const std::string& stem) {
  auto rows = std::make_shared<Array>();
  Array& ref = *rows;
  Put(stem, std::move(rows));
  return ref;
}

const Field* Object::Find(const std::string& stem_or_key) const {
  for (const auto& f : fields_)
    if (f.stem == stem_or_key) return &f;
  for (const auto& f : fields_)
    for (const auto& [key, unit] : f.Keys())
      if (key == stem_or_key) return &f;
  return nullptr;
}

std::optional<Value> Object::Get(const std::string& stem_or_key) const {
  const Field* f = Find(stem_or_key);
  if (!f) return std::nullopt;
  if (f->stem == stem_or_key) return f->value;
  for (const auto& [key, unit] : f->Keys())
    if (key == stem_or_key && std::holds_alternative<Quantity>(f->value)) return InUnit(f->value, unit);
  return f->value;
}

Object& Array::Row() {
  rows_.push_back(std::make_shared<Object>());
  return *rows_.back();
}

std::optional<Value> FindPath(const Object& root, const std::string& path) {
  const Object* object = &root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    auto value = object->Get(part);
    if (!value || dot == std::string::npos) return value;
    const auto* child = std::get_if<std::shared_ptr<Object>>(&*value);
    if (!child) return std::nullopt;
    object = child->get();
    start = dot + 1;
  }
}

}  // namespace chassis::cli::report
