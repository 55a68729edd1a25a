#include "write_output.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "chassis/core/error.hpp"

namespace chassis::cli {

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
