// The record of a batch (sinew batch --report FILE): one JSON object per line, one line per
// input file, appended as each file finishes so that a batch stopped half-way keeps what it
// finished. A rerun reads it to skip the files whose outputs are complete.
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace sinew::cli {

struct BatchEntry {
  std::string file;
  // ok, skipped (complete from an earlier run), error (a PostScript error, the memory and
  // operation budgets' VMerror and limitcheck included), timeout (the time budget, or killed
  // at the batch's time limit), crashed (ended by a signal), failed (could not run: bad command
  // line, unwritable output, no such file).
  std::string status;
  std::string error;  // "/undefined in foo", or what went wrong; empty when ok
  int pages = 0;
  std::vector<std::string> outputs;
  double seconds = 0;
  long peakMemoryKB = 0;           // the process's peak resident memory
  std::vector<std::string> arguments;  // the options the file was rendered with

  bool complete() const { return status == "ok" || status == "skipped"; }
};

// One line of the report, without its newline.
std::string reportLine(const BatchEntry& entry);

// The entries of an earlier report, by file; lines that do not parse are ignored (a line cut
// short when the batch was killed).
std::map<std::string, BatchEntry> readReport(const std::string& path);

// Appends entries to a report file, each line flushed as it is written.
class ReportWriter {
 public:
  ReportWriter() = default;
  ReportWriter(const ReportWriter&) = delete;
  ReportWriter& operator=(const ReportWriter&) = delete;
  ~ReportWriter();
  bool open(const std::string& path);  // truncates; false (errno set) when it cannot
  bool write(const BatchEntry& entry);

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace sinew::cli
