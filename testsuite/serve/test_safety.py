"""What a browser cannot do to sinew serve: run without end, crowd it out, send what it cannot
parse, send too much, or reach files outside the served folders."""
import json
import os
import subprocess
import threading
import time

from conftest import SINEW, png_pixels, running_server


def test_a_looping_program_ends_with_timeout_while_others_are_served(server):
    answers = {}

    def loop():
        start = time.monotonic()
        answers["loop"] = server.render("{ 1 pop } loop")
        answers["loop seconds"] = time.monotonic() - start

    looping = threading.Thread(target=loop)
    looping.start()
    time.sleep(0.3)
    status, _, _ = server.render("showpage", "?dpi=9")
    assert status == 200 and looping.is_alive()  # answered while the loop runs, not after it
    looping.join(30)
    status, _, body = answers["loop"]
    assert status == 422 and json.loads(body)["error"] == "timeout"
    assert answers["loop seconds"] < 10  # the server's --timeout is 2 s (the default would be 10)


def test_endless_allocation_ends_with_vmerror(server):
    status, _, body = server.render("[ { 1000000 array } loop ]")
    assert status == 422 and json.loads(body)["error"] in ("VMerror", "limitcheck")


def peak_memory_kb(pid):
    with open("/proc/%d/status" % pid) as f:
        return int(next(line for line in f if line.startswith("VmHWM:")).split()[1])


def test_fifty_requests_at_once_are_all_answered_in_bounded_memory():
    with running_server(["-j", "2"]) as server:
        fifty_renders_at_once(server)


def fifty_renders_at_once(server):
    results = [None] * 50

    def render(i):
        colour = "%d 0 0" % (i % 2)
        program = "%s setrgbcolor 0 0 100 100 rectfill showpage" % colour
        results[i] = server.render(program, "?dpi=100", timeout=60)

    threads = [threading.Thread(target=render, args=(i,)) for i in range(50)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    for i, (status, _, body) in enumerate(results):
        assert status == 200, (i, status, body[:200])
        width, height, rows = png_pixels(body)
        assert rows[height - 5][5] == ((255, 0, 0) if i % 2 else (0, 0, 0))
    # Two renders at a time (-j 2) of a 100 dpi page peak at about 40 MB; 50 at once (-j 50)
    # reach 145 MB. (Sanitizers hold freed memory back: no bound there.)
    if not os.environ.get("SINEW_SANITIZE"):
        assert peak_memory_kb(server.process.pid) < 90 * 1024


def test_a_full_queue_turns_requests_away():
    # One render at a time and one waiting: of three looping programs at once, one is refused.
    with running_server(["-j", "1", "--queue", "1", "--timeout", "3"]) as server:
        answers = []
        threads = [threading.Thread(target=lambda: answers.append(server.render("{ } loop"))) for _ in range(3)]
        for t in threads:
            t.start()
            time.sleep(0.1)
        for t in threads:
            t.join(30)
        statuses = sorted(status for status, _, _ in answers)
        assert statuses == [422, 422, 503]
        busy = next(body for status, _, body in answers if status == 503)
        assert json.loads(busy)["error"] == "busy"


def test_body_size_limit(server):
    small = "%" + "x" * 1000 + "\nshowpage"
    assert server.render(small, "?dpi=9")[0] == 200
    big = "%" + "x" * (65 * 1024) + "\nshowpage"  # the server takes 64 KB
    status, _, body = server.render(big)
    assert status == 413 and json.loads(body)["error"] == "toolarge"


def test_malformed_requests_are_400(server):
    for query in ("?format=gif", "?format=", "?dpi=0", "?dpi=1201", "?dpi=abc", "?dpi=nan", "?dpi=1e999",
                  "?page=0", "?page=1.5", "?page=x", "?width=0", "?height=-5", "?draft=yes"):
        status, headers, body = server.render("showpage", query)
        assert status == 400, query
        assert json.loads(body)["error"] == "badrequest", query


def test_unknown_endpoints_and_methods(server):
    assert server.request("/api/nothing")[0] == 404
    assert server.request("/api/render")[0] in (404, 405)  # GET: nothing to render
    assert server.request("/api/strokes", b"x", "POST")[0] in (404, 405)
    assert server.request("/index.html", b"x", "PUT")[0] in (404, 405)


def test_static_files_with_their_types(server):
    status, headers, body = server.request("/")
    assert status == 200 and body.startswith(b"<!DOCTYPE html><title>editor")
    assert headers["Content-Type"].startswith("text/html")
    status, headers, body = server.request("/app.js")
    assert status == 200 and headers["Content-Type"].startswith("text/javascript")
    status, headers, _ = server.request("/sub/style.css")
    assert status == 200 and headers["Content-Type"].startswith("text/css")
    assert server.request("/missing.js")[0] == 404


def test_path_traversal_is_refused(server):
    for path in ("/../secret.txt", "/sub/../../secret.txt", "/%2e%2e/secret.txt", "/sub/%2E%2E/%2e%2e/secret.txt",
                 "/..%2fsecret.txt", "/leak.txt", "/outside/secret.txt",
                 "/%2Fetc%2Fpasswd", "//etc/passwd", "/sub/..%5c..%5csecret.txt", "/index.html%00.js"):
        status, _, body = server.request(path)
        assert status in (400, 404), path
        assert b"not to be served" not in body and b"root:" not in body, path


def test_editor_missing_page(tmp_path):
    # A --web folder without index.html: / says the editor is not built.
    with running_server(["--web", str(tmp_path)]) as server:
        status, _, body = server.request("/")
        assert status == 200 and b"editor is not built" in body


def test_bad_command_lines():
    for arguments in (["--port", "70000"], ["--port", "x"], ["--strokes", "/nonexistent"], ["--bogus"], ["-j", "0"]):
        result = subprocess.run([SINEW, "serve"] + arguments, capture_output=True, text=True, timeout=10)
        assert result.returncode == 2 and "sinew serve:" in result.stderr, arguments
    result = subprocess.run([SINEW, "serve", "--help"], capture_output=True, text=True, timeout=10)
    assert result.returncode == 0 and "--strokes DIR" in result.stdout


def test_requests_to_other_host_names_are_refused(server):
    # DNS rebinding: a page of evil.example resolving its own name to 127.0.0.1.
    for host in ("evil.example", "evil.example:%d" % server.port, "127.0.0.1.evil.example"):
        status, _, body = server.request("/api/strokes", headers={"Host": host})
        assert status == 403 and json.loads(body)["error"] == "forbidden", host
        status, _, _ = server.request("/api/render", b"showpage", "POST", headers={"Host": host})
        assert status == 403, host
    for host in ("127.0.0.1:%d" % server.port, "localhost:%d" % server.port, "localhost", "[::1]:%d" % server.port):
        status, _, _ = server.request("/api/strokes", headers={"Host": host})
        assert status == 200, host
