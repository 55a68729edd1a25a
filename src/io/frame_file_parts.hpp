#pragma once
// Private to the io domain: the pieces of the frame-file reader (frame_file.hpp) shared by its files.

#include <map>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "chassis/structures/frame_model.hpp"
#include "io/toml_reader.hpp"

namespace chassis::io::frame_detail {

/// "frame.toml:12" for a node of the document.
std::string At(const TomlDocument& doc, const toml::node& node);

/// Throws for the first key of `table` not in `allowed`, with a did-you-mean and the list.
void OnlyKeys(const TomlDocument& doc, const toml::table& table, const std::string& path,
              const std::vector<std::string>& allowed);

/// The elements of an array of tables ([[material]] ...), or none when the key is absent.
std::vector<const toml::table*> TablesOf(const TomlDocument& doc, const toml::table& parent, const std::string& key,
                                         const std::string& path);

/// An identifier written as a string or a whole number.
std::string Id(const TomlDocument& doc, const toml::node& node, const std::string& what);

/// The conversion factor of a table's `key` unit (e.g. unit = "mm"), `fallback` when absent.
double UnitFactor(const TomlDocument& doc, const toml::table& table, const std::string& path, const char* key,
                  const char* fallback, units::Dimension dimension, std::string* unit_out = nullptr);

/// The rows of a `rows`/`points` array: each an array, with at least `min_size` and at most `max_size` elements.
std::vector<const toml::array*> Rows(const TomlDocument& doc, const toml::table& table, const std::string& path,
                                     const char* key, std::size_t min_size, std::size_t max_size);

/// Element `i` of a row as a number.
double RowNumber(const TomlDocument& doc, const toml::array& row, std::size_t i, const std::string& what);

/// Throws "<file:line>: <what>: <message>" at a node.
[[noreturn]] void FailAt(const TomlDocument& doc, const toml::node& node, const std::string& what,
                         const std::string& message);

/// Named lookups with "unknown ... (did you mean ...)" errors.
std::size_t Find(const std::map<std::string, std::size_t>& names, const std::string& name, const std::string& kind,
                 const TomlDocument& doc, const toml::node& where, const std::string& what);

std::vector<structures::Material> ReadMaterials(const TomlDocument& doc, std::map<std::string, std::size_t>& names);
std::vector<structures::FrameSection> ReadSections(const TomlDocument& doc,
                                                   std::map<std::string, std::size_t>& names);

/// [[load_case]] tables.
std::vector<structures::FrameLoadCase> ReadLoadCases(const TomlDocument& doc,
                                                     const std::map<std::string, std::size_t>& nodes,
                                                     const std::map<std::string, std::size_t>& members);

}  // namespace chassis::io::frame_detail
