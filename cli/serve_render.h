// The render endpoint of sinew serve (docs/serve.md): a request's parameters checked, the
// program run in a fresh interpreter of the public API under SAFER and the request's budgets,
// and the answer (the page, or the error as JSON) as plain values, so that it is tested and
// reasoned about apart from the HTTP library.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sinew/sinew.h"

namespace sinew::cli {

// An HTTP answer: status, content type, body and extra headers.
struct Reply {
  int status = 200;
  std::string contentType = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

// The whole of `text` as a finite number (a query parameter, an option's value), or nullopt.
std::optional<double> parseFiniteNumber(const std::string& text);

// A JSON error answer {"error": what, "message": message} for a malformed request and the like.
Reply jsonError(int status, const std::string& what, const std::string& message);

// What the server gives every render: its budgets, its resource folders (sinew's, where
// (strokes/basic.ps) run looks) and the folders a program may read (the user's strokes).
struct RenderSettings {
  Budgets budgets;
  int threads = 0;  // rendering threads of each page (0: all cores)
  std::vector<std::string> resourceFolders;
  std::vector<std::string> readableFolders;  // ending in '/'
};

// POST /api/render's query: format=png|svg|pdf, dpi=N (1..1200), page=K (from 1),
// width=W&height=H (points, the page size until the program sets one), draft=1.
struct RenderRequest {
  std::string format = "png";
  double dpi = 72;
  int page = 1;
  double widthPoints = 595, heightPoints = 842;
  bool draft = false;
};

// The request from its query parameters (a lookup that gives nullopt for a missing one); on a
// malformed one nullopt with `error` saying why.
std::optional<RenderRequest> parseRenderRequest(
    const std::function<std::optional<std::string>(const std::string&)>& parameter, std::string& error);

// Runs `program` and answers with page `request.page` (200), or the PostScript error (422).
// A program that shows no page is answered with the page it was drawing, as if it had ended
// with showpage: an editor shows work in progress.
Reply renderProgram(const RenderRequest& request, const std::string& program, const RenderSettings& settings);

// At most `slots` renders at once; up to `waiting` more wait for a slot; beyond that a request
// is turned away (503), so that memory stays bounded however many requests come.
class RenderGate {
 public:
  RenderGate(int slots, int waiting) : slots_(slots), maxWaiting_(waiting) {}
  // True once a slot is held (release it with leave()); false at once when the queue is full.
  bool enter();
  void leave();

 private:
  std::mutex mutex_;
  std::condition_variable freed_;
  int slots_, maxWaiting_;
  int busy_ = 0, waiting_ = 0;
};

}  // namespace sinew::cli
