#include "cli/batch_report.h"

#include <fstream>
#include <nlohmann/json.hpp>

namespace sinew::cli {

using nlohmann::json;

std::string reportLine(const BatchEntry& e) {
  json line = {{"file", e.file},       {"status", e.status},   {"pages", e.pages},
               {"outputs", e.outputs}, {"seconds", e.seconds}, {"peak_memory_kb", e.peakMemoryKB},
               {"error", e.error},     {"arguments", e.arguments}};
  // Invalid UTF-8 in a file name or an error message is replaced, not fatal.
  return line.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::map<std::string, BatchEntry> readReport(const std::string& path) {
  std::map<std::string, BatchEntry> entries;
  std::ifstream in(path);
  std::string text;
  while (std::getline(in, text)) {
    json line = json::parse(text, nullptr, false);
    if (!line.is_object()) continue;
    try {
      BatchEntry e;
      e.file = line.at("file").get<std::string>();
      e.status = line.at("status").get<std::string>();
      e.error = line.value("error", "");
      e.pages = line.value("pages", 0);
      e.outputs = line.value("outputs", std::vector<std::string>{});
      e.seconds = line.value("seconds", 0.0);
      e.peakMemoryKB = line.value("peak_memory_kb", 0L);
      e.arguments = line.value("arguments", std::vector<std::string>{});
      entries[e.file] = std::move(e);
    } catch (const json::exception&) {
      // A line of another shape is not ours to resume from.
    }
  }
  return entries;
}

ReportWriter::~ReportWriter() {
  if (file_) std::fclose(file_);
}

bool ReportWriter::open(const std::string& path) {
  file_ = std::fopen(path.c_str(), "w");
  return file_ != nullptr;
}

bool ReportWriter::write(const BatchEntry& entry) {
  std::string line = reportLine(entry) + "\n";
  return file_ && std::fwrite(line.data(), 1, line.size(), file_) == line.size() && std::fflush(file_) == 0;
}

}  // namespace sinew::cli
