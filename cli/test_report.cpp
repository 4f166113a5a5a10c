#include "cli/test_report.h"

#include <cstdio>
#include <fstream>

namespace sinew::cli {

namespace {

// A test's place, as compilers give it: file:line (file alone when the line is unknown).
std::string placeOf(const FileResult& file, const TestCase& t) {
  return t.line > 0 ? file.path + ":" + std::to_string(t.line) : file.path;
}

// TAP reads " # " in a description as the start of a directive.
std::string tapEscaped(const std::string& s) {
  std::string e;
  for (char c : s) {
    if (c == '#' || c == '\\') e += '\\';
    e += c == '\n' ? ' ' : c;
  }
  return e;
}

bool failing(const TestCase& t) { return t.status == TestStatus::Fail || t.status == TestStatus::Disagree; }

// A TAP YAML block's scalar: quoted, with what YAML escapes escaped.
std::string yamlQuoted(const std::string& s) {
  std::string q = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') q += '\\', q += static_cast<char>(c);
    else if (c == '\n') q += "\\n";
    else if (c < 32) q += ' ';
    else q += static_cast<char>(c);
  }
  return q + "\"";
}

// XML text or attribute content; characters XML 1.0 cannot hold become spaces.
std::string xmlEscaped(const std::string& s) {
  std::string e;
  for (unsigned char c : s) {
    switch (c) {
      case '&': e += "&amp;"; break;
      case '<': e += "&lt;"; break;
      case '>': e += "&gt;"; break;
      case '"': e += "&quot;"; break;
      default: e += (c < 32 && c != '\n' && c != '\t') ? ' ' : static_cast<char>(c);
    }
  }
  return e;
}

std::string failureMessage(const TestCase& t) {
  std::string m = "expected " + t.expected + ", actual " + t.actual;
  if (!t.note.empty()) m += "; " + t.note;
  return m;
}

void writeJunitSuite(std::ofstream& out, const FileResult& file) {
  int failures = 0, skipped = 0;
  for (const auto& t : file.tests) failures += failing(t), skipped += t.status == TestStatus::Todo;
  out << "  <testsuite name=\"" << xmlEscaped(file.path) << "\" tests=\"" << file.tests.size() + !file.error.empty()
      << "\" failures=\"" << failures << "\" errors=\"" << !file.error.empty() << "\" skipped=\"" << skipped
      << "\" time=\"" << file.seconds << "\">\n";
  for (const auto& t : file.tests) {
    out << "    <testcase classname=\"" << xmlEscaped(file.path) << "\" name=\"" << xmlEscaped(t.name)
        << "\" file=\"" << xmlEscaped(file.path) << "\" line=\"" << t.line << "\"";
    if (failing(t)) {
      out << ">\n      <failure message=\"" << xmlEscaped(failureMessage(t)) << "\">" << xmlEscaped(placeOf(file, t))
          << ": " << xmlEscaped(failureMessage(t)) << "</failure>\n    </testcase>\n";
    } else if (t.status == TestStatus::Todo) {
      out << ">\n      <skipped message=\"expected failure (harness-todo)\"/>\n    </testcase>\n";
    } else {
      out << "/>\n";
    }
  }
  if (!file.error.empty())
    out << "    <testcase classname=\"" << xmlEscaped(file.path) << "\" name=\"(file)\" file=\""
        << xmlEscaped(file.path) << "\">\n      <error message=\"" << xmlEscaped(file.error.substr(0, file.error.find('\n')))
        << "\">" << xmlEscaped(file.error) << "</error>\n    </testcase>\n";
  out << "  </testsuite>\n";
}

}  // namespace

void writeTap(std::FILE* out, const FileResult& file, int& number) {
  for (const auto& t : file.tests) {
    bool ok = !failing(t);
    std::fprintf(out, "%s %d - %s: %s%s\n", ok && t.status != TestStatus::Todo ? "ok" : "not ok", ++number,
                 tapEscaped(placeOf(file, t)).c_str(), tapEscaped(t.name).c_str(), t.status == TestStatus::Todo ? " # TODO expected failure" : "");
    if (ok) continue;
    std::fprintf(out, "  ---\n  file: %s\n  line: %d\n  expected: %s\n  actual: %s\n", yamlQuoted(file.path).c_str(),
                 t.line, yamlQuoted(t.expected).c_str(), yamlQuoted(t.actual).c_str());
    if (!t.note.empty()) std::fprintf(out, "  note: %s\n", yamlQuoted(t.note).c_str());
    std::fprintf(out, "  ...\n");
  }
  if (file.error.empty()) return;
  std::fprintf(out, "not ok %d - %s (did not finish)\n  ---\n  file: %s\n  message: %s\n  ...\n", ++number,
               tapEscaped(file.path).c_str(),
               yamlQuoted(file.path).c_str(), yamlQuoted(file.error).c_str());
}

void writeTapPlan(std::FILE* out, int count) { std::fprintf(out, "1..%d\n", count); }

TestTotals totalsOf(const std::vector<FileResult>& files) {
  TestTotals totals;
  for (const auto& f : files) {
    totals.erroredFiles += !f.error.empty();
    for (const auto& t : f.tests) {
      if (failing(t)) ++totals.failed;
      else if (t.status == TestStatus::Todo) ++totals.todo;
      else ++totals.passed;
    }
  }
  return totals;
}

bool writeJunit(const std::string& path, const std::vector<FileResult>& files) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return false;
  TestTotals totals = totalsOf(files);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"sinew test\" tests=\""
      << totals.passed + totals.failed + totals.todo + totals.erroredFiles << "\" failures=\"" << totals.failed
      << "\" errors=\"" << totals.erroredFiles << "\">\n";
  for (const auto& f : files) writeJunitSuite(out, f);
  out << "</testsuites>\n";
  out.close();
  return static_cast<bool>(out);
}

}  // namespace sinew::cli
