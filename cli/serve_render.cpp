#include "cli/serve_render.h"

#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "cli/serve_files.h"

namespace sinew::cli {

namespace {

constexpr double kMaxDpi = 1200;
constexpr double kMaxPagePoints = 14400;  // 200 inches, PDF's largest page
constexpr int kMaxPage = 100000;
constexpr size_t kMaxStdoutHeader = 4096;

// Parameter `name` into `value` if present: false (with `error`) when it is not a number in
// [low, high] (or not a whole one when `whole`).
bool readNumber(const std::function<std::optional<std::string>(const std::string&)>& parameter,
                const std::string& name, double low, double high, bool whole, double& value, std::string& error) {
  std::optional<std::string> text = parameter(name);
  if (!text) return true;
  std::optional<double> number = parseFiniteNumber(*text);
  if (!number || *number < low || *number > high || (whole && *number != std::floor(*number))) {
    error = name + " must be " + (whole ? "a whole number" : "a number") + " from " + std::to_string(static_cast<long>(low)) +
            " to " + std::to_string(static_cast<long>(high)) + ", not \"" + text->substr(0, 40) + "\"";
    return false;
  }
  value = *number;
  return true;
}

// Text for an HTTP header: bytes outside unreserved ASCII percent-encoded (what JavaScript's
// decodeURIComponent reads back), at most kMaxStdoutHeader bytes of the text.
std::string percentEncoded(std::string_view text) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text.substr(0, kMaxStdoutHeader)) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// The program's own output: the error report that ends it (RunResult::output holds it, as
// sinew prints it) is given apart in the JSON.
std::string programOutput(const RunResult& result) {
  std::string out = result.output;
  if (result.error && out.size() >= result.error->report.size() &&
      out.compare(out.size() - result.error->report.size(), std::string::npos, result.error->report) == 0)
    out.resize(out.size() - result.error->report.size());
  return out;
}

Reply errorReply(const Error& error, const std::string& output) {
  nlohmann::json body = {{"error", error.name},
                         {"command", error.command},
                         {"ostack", error.operandStack},
                         {"stdout", output},
                         {"line", error.line > 0 ? nlohmann::json(error.line) : nlohmann::json(nullptr)},
                         {"report", error.report}};
  // Output of a program is arbitrary bytes: invalid UTF-8 is replaced rather than refused.
  return {422, "application/json", body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), {}};
}

Options interpreterOptions(const RenderRequest& request, const RenderSettings& settings) {
  Options options;
  options.xResolution = options.yResolution = request.dpi;
  options.pageWidthPoints = request.widthPoints;
  options.pageHeightPoints = request.heightPoints;
  options.safer = true;
  options.budgets = settings.budgets;
  options.threads = settings.threads;
  options.resourceFolders = settings.resourceFolders;
  options.readablePaths = settings.readableFolders;
  options.draft = request.draft;
  options.firstPage = options.lastPage = request.page;
  return options;
}

}  // namespace

std::optional<double> parseFiniteNumber(const std::string& text) {
  double value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

Reply jsonError(int status, const std::string& what, const std::string& message) {
  nlohmann::json body = {{"error", what}, {"message", message}};
  return {status, "application/json", body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), {}};
}

std::optional<RenderRequest> parseRenderRequest(
    const std::function<std::optional<std::string>(const std::string&)>& parameter, std::string& error) {
  RenderRequest request;
  if (std::optional<std::string> format = parameter("format")) {
    if (*format != "png" && *format != "svg" && *format != "pdf") {
      error = "format must be png, svg or pdf, not \"" + format->substr(0, 40) + "\"";
      return std::nullopt;
    }
    request.format = *format;
  }
  double page = request.page;
  if (!readNumber(parameter, "dpi", 1, kMaxDpi, false, request.dpi, error) ||
      !readNumber(parameter, "page", 1, kMaxPage, true, page, error) ||
      !readNumber(parameter, "width", 1, kMaxPagePoints, false, request.widthPoints, error) ||
      !readNumber(parameter, "height", 1, kMaxPagePoints, false, request.heightPoints, error))
    return std::nullopt;
  request.page = static_cast<int>(page);
  if (std::optional<std::string> draft = parameter("draft")) {
    if (*draft != "0" && *draft != "1") {
      error = "draft must be 0 or 1";
      return std::nullopt;
    }
    request.draft = *draft == "1";
  }
  return request;
}

Reply renderProgram(const RenderRequest& request, const std::string& program, const RenderSettings& settings) {
  Interpreter interpreter(interpreterOptions(request, settings));
  std::string page;
  interpreter.encodePagesTo(request.format, [&](int, std::string bytes) { page = std::move(bytes); });
  RunResult result = interpreter.runString(program);
  std::string output = programOutput(result);
  if (result.ok() && result.pages == 0 && !result.quit) {
    // Work in progress: the page drawn so far, as showpage would show it.
    RunResult shown = interpreter.runString("showpage");
    result.pages = shown.pages;
    result.error = shown.error;
    result.outputError = shown.outputError;
    output += programOutput(shown);
  }
  if (result.error) return errorReply(*result.error, output);
  // Not PostScript errors, but answered in the same form, so that the editor shows them alike.
  if (!result.outputError.empty()) return errorReply(Error{"outputerror", "", {}, result.outputError}, output);
  if (result.pages < request.page) {
    std::string shown = std::to_string(result.pages) + (result.pages == 1 ? " page" : " pages");
    return errorReply(Error{"nopage", "", {}, "the program shows " + shown + ", not page " + std::to_string(request.page)}, output);
  }
  Reply reply{200, contentTypeFor("page." + request.format), std::move(page), {}};
  reply.headers.emplace_back("X-Sinew-Pages", std::to_string(result.pages));
  if (!output.empty()) reply.headers.emplace_back("X-Sinew-Stdout", percentEncoded(output));
  return reply;
}

bool RenderGate::enter() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (busy_ >= slots_ && waiting_ >= maxWaiting_) return false;
  ++waiting_;
  freed_.wait(lock, [&] { return busy_ < slots_; });
  --waiting_;
  ++busy_;
  return true;
}

void RenderGate::leave() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    --busy_;
  }
  freed_.notify_one();
}

}  // namespace sinew::cli
