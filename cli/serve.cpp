#include "cli/serve.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <sys/socket.h>

#include "cli/resources.h"
#include "cli/serve_files.h"
#include "cli/serve_render.h"
#include "cli/serve_strokes.h"

namespace fs = std::filesystem;

namespace sinew::cli {

namespace {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string webFolder;                  // --web
  std::vector<std::string> strokeFolders;  // --strokes, the user's
  int jobs = 0;                           // -j: renders at once; 0: the number of cores
  int queue = 64;                         // --queue: requests waiting for a render slot
  size_t maxBodyBytes = 1 << 20;          // --max-body KB
  // Per request; safe for what a browser sends.
  Budgets budgets{256, 1'000'000'000, 10};
  int threads = 0;
  bool help = false;
};

void printServeUsage() {
  std::puts(
      "usage: sinew serve [options]   (the browser editor and its API; docs/serve.md)\n"
      "  --host H          address to listen on (default 127.0.0.1)\n"
      "  --port P          port (default 8080; 0 picks a free one)\n"
      "  --strokes DIR     also offer the strokes of DIR/*.ps (repeatable)\n"
      "  --web DIR         serve the editor from DIR (default: web/ of the build or installation)\n"
      "  -j N              renders at once (default: the number of cores)\n"
      "  --queue N         requests waiting for a render before 503 (default 64)\n"
      "  --max-body KB     largest program accepted (default 1024; beyond: 413)\n"
      "  --max-memory MB, --max-ops N, --timeout S\n"
      "                    budgets of each request (default 256 MB, 1e9 operations, 10 s)\n"
      "  --threads N       rendering threads of each page (default: all cores)\n"
      "Prints \"sinew serve: listening on http://HOST:PORT/\" on standard error once ready.");
}

// The whole of `text` as a number in [low, high].
bool parseValue(const std::string& text, double low, double high, double& value) {
  std::optional<double> number = parseFiniteNumber(text);
  if (!number || *number < low || *number > high) return false;
  value = *number;
  return true;
}

std::optional<ServeOptions> parseServeOptions(int argc, char** argv, std::string& error) {
  ServeOptions o;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    if (arg == "-h" || arg == "--help") { o.help = true; continue; }
    size_t equals = arg.find('=');
    bool inlineValue = arg.rfind("--", 0) == 0 && equals != std::string::npos;
    if (inlineValue) {
      value = arg.substr(equals + 1);
      arg = arg.substr(0, equals);
    } else if (arg.rfind("-j", 0) == 0 && arg.size() > 2) {
      value = arg.substr(2);
      arg = "-j";
      inlineValue = true;
    }
    static const char* withValue[] = {"--host", "--port", "--strokes", "--web", "-j", "--queue", "--max-body",
                                      "--max-memory", "--max-ops", "--timeout", "--threads"};
    if (std::find(std::begin(withValue), std::end(withValue), arg) == std::end(withValue)) {
      error = "unknown option " + arg;
      return std::nullopt;
    }
    if (!inlineValue) {
      if (i + 1 >= argc) { error = arg + " needs a value"; return std::nullopt; }
      value = argv[++i];
    }
    double n = 0;
    auto number = [&] {
      if (parseValue(value, 0, 1e15, n)) return true;
      error = arg + " needs a number that is not negative, not " + value;
      return false;
    };
    if (arg == "--host") o.host = value;
    else if (arg == "--web") o.webFolder = value;
    else if (arg == "--strokes") o.strokeFolders.push_back(value);
    else if (!number()) return std::nullopt;
    else if (arg == "--port" && n <= 65535) o.port = static_cast<int>(n);
    else if (arg == "-j" && n >= 1 && n <= 1024) o.jobs = static_cast<int>(n);
    else if (arg == "--queue" && n <= 100000) o.queue = static_cast<int>(n);
    else if (arg == "--max-body" && n >= 1 && n <= 1 << 20) o.maxBodyBytes = static_cast<size_t>(n * 1024);
    else if (arg == "--max-memory") o.budgets.maxMemoryMB = n;
    else if (arg == "--max-ops") o.budgets.maxOperations = static_cast<unsigned long long>(n);
    else if (arg == "--timeout") o.budgets.timeoutSeconds = n;
    else if (arg == "--threads" && n <= 1024) o.threads = static_cast<int>(n);
    else { error = arg + " " + value + " is out of range"; return std::nullopt; }
  }
  for (const std::string& folder : o.strokeFolders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) { error = "--strokes " + folder + ": not a folder"; return std::nullopt; }
  }
  if (!o.webFolder.empty() && findWebFolder(o.webFolder).empty()) {
    error = "--web " + o.webFolder + ": not a folder";
    return std::nullopt;
  }
  if (o.jobs == 0) o.jobs = std::max(1u, std::thread::hardware_concurrency());
  return o;
}

void send(httplib::Response& res, const Reply& reply) {
  res.status = reply.status;
  for (const auto& [name, value] : reply.headers) res.set_header(name, value);
  res.set_header("Cache-Control", "no-store");
  res.set_content(reply.body, reply.contentType.c_str());
}

// What every render may read and spend; the stroke folders offered.
struct Library {
  RenderSettings render;
  std::vector<StrokeFolder> strokes;
};

Library libraryFor(const ServeOptions& o) {
  Library library;
  library.render.budgets = o.budgets;
  library.render.threads = o.threads;
  library.render.resourceFolders = resourceDirectories();
  for (const std::string& folder : library.render.resourceFolders) {
    std::error_code ec;
    if (fs::is_directory(fs::path(folder) / "strokes", ec)) {
      library.strokes.push_back({(fs::path(folder) / "strokes").string(), "strokes/"});
      break;  // the first holds the library the programs run ((strokes/basic.ps) run)
    }
  }
  for (const std::string& folder : o.strokeFolders) {
    std::error_code ec;
    std::string path = fs::canonical(folder, ec).string();
    library.render.readableFolders.push_back(path + "/");
    library.strokes.push_back({path, path + "/"});
  }
  return library;
}

void serveStatic(const std::string& webFolder, const httplib::Request& req, httplib::Response& res) {
  std::string file = staticFilePath(webFolder, req.path);
  if (file.empty()) {
    if (req.path == "/" || req.path == "/index.html") {
      res.set_content(kEditorMissingPage, "text/html; charset=utf-8");
      return;
    }
    send(res, jsonError(404, "notfound", "no such file"));
    return;
  }
  std::ifstream in(file, std::ios::binary);
  std::string body{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  res.set_header("Cache-Control", "no-cache");  // a rebuilt editor is seen at the next reload
  res.set_content(body, contentTypeFor(file));
}

bool isLoopbackName(const std::string& name) {
  return name == "127.0.0.1" || name == "localhost" || name == "::1";
}

// The host name of a Host header ("localhost:8080", "[::1]:8080", "127.0.0.1").
std::string hostNameOf(const std::string& header) {
  if (!header.empty() && header[0] == '[') return header.substr(1, header.find(']') - 1);
  return header.substr(0, header.find(':'));
}

// A page of another site can make the browser send requests to a name of its own that it then
// resolves to 127.0.0.1 (DNS rebinding), and read the answers as its own: the Host header
// gives such requests away. A server listening on loopback answers only its loopback names.
void refuseForeignHosts(httplib::Server& server, const ServeOptions& o) {
  if (!isLoopbackName(o.host)) return;
  server.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (isLoopbackName(hostNameOf(req.get_header_value("Host")))) return httplib::Server::HandlerResponse::Unhandled;
    send(res, jsonError(403, "forbidden", "this server answers requests to 127.0.0.1 and localhost only"));
    return httplib::Server::HandlerResponse::Handled;
  });
}

void installRoutes(httplib::Server& server, const ServeOptions& o, const Library& library,
                   RenderGate& gate, StrokeLibrary& strokes, const std::string& webFolder) {
  server.Post("/api/render", [&](const httplib::Request& req, httplib::Response& res) {
    std::string error;
    auto parameter = [&](const std::string& name) -> std::optional<std::string> {
      if (!req.has_param(name.c_str())) return std::nullopt;
      return req.get_param_value(name.c_str());
    };
    std::optional<RenderRequest> request = parseRenderRequest(parameter, error);
    if (!request) return send(res, jsonError(400, "badrequest", error));
    if (!gate.enter()) return send(res, jsonError(503, "busy", "too many renders waiting; try again"));
    struct Slot {
      RenderGate& gate;
      ~Slot() { gate.leave(); }
    } slot{gate};
    send(res, renderProgram(*request, req.body, library.render));
  });
  server.Get("/api/strokes", [&](const httplib::Request&, httplib::Response& res) {
    send(res, {200, "application/json", strokes.json(), {}});
  });
  server.Get(R"(/api/.*)", [](const httplib::Request&, httplib::Response& res) {
    send(res, jsonError(404, "notfound", "no such endpoint"));
  });
  server.Get(R"(/.*)", [&](const httplib::Request& req, httplib::Response& res) { serveStatic(webFolder, req, res); });
  server.set_payload_max_length(o.maxBodyBytes);
  // Errors httplib answers itself (413, 404 for another method, 400) get a JSON body too.
  server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 413) send(res, jsonError(413, "toolarge", "the program is larger than the server accepts (--max-body)"));
    else send(res, jsonError(res.status, "httperror", "HTTP status " + std::to_string(res.status)));
  });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    send(res, jsonError(500, "internal", "the server failed on this request"));
  });
  server.set_post_routing_handler([](const httplib::Request&, httplib::Response& res) {
    res.set_header("X-Content-Type-Options", "nosniff");
  });
}

}  // namespace

int runServeCommand(int argc, char** argv) {
  std::string error;
  std::optional<ServeOptions> parsed = parseServeOptions(argc, argv, error);
  if (!parsed) {
    std::fprintf(stderr, "sinew serve: %s (sinew serve --help lists the options)\n", error.c_str());
    return 2;
  }
  const ServeOptions& o = *parsed;
  if (o.help) { printServeUsage(); return 0; }
  std::signal(SIGPIPE, SIG_IGN);

  Library library = libraryFor(o);
  RenderGate gate(o.jobs, o.queue);
  StrokeLibrary strokes(library.strokes, library.render);
  std::string webFolder = findWebFolder(o.webFolder);

  httplib::Server server;
  // Threads for the renders, those waiting for one, and a few for files and listings.
  size_t workers = static_cast<size_t>(o.jobs + o.queue + 8);
  server.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  installRoutes(server, o, library, gate, strokes, webFolder);
  refuseForeignHosts(server, o);

  int listening = -1;
  server.set_socket_options([&listening](socket_t socket) {
    int yes = 1;
    setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    listening = socket;
  });
  int port = o.port == 0 ? server.bind_to_any_port(o.host) : (server.bind_to_port(o.host, o.port) ? o.port : -1);
  if (port < 0) {
    std::fprintf(stderr, "sinew serve: cannot listen on %s:%d\n", o.host.c_str(), o.port);
    return 2;
  }
  // Debian's httplib listens with a backlog of 5: connections arriving at once beyond that wait
  // for the client's SYN retry (a second or more). Listening again only enlarges the queue.
  if (listening >= 0) ::listen(listening, 256);
  std::fprintf(stderr, "sinew serve: listening on http://%s:%d/\n", o.host.c_str(), port);
  std::fflush(stderr);
  return server.listen_after_bind() ? 0 : 2;
}

}  // namespace sinew::cli
