"""A `sinew serve --port 0` for the tests of this folder, and small HTTP and PNG helpers (urllib and
zlib only). The server runs with a 2 s time budget, 64 MB of memory, 64 KB bodies, a --web folder
holding a file, a subfolder and a symlink leading out, and a --strokes folder with one stroke of
its own."""
import contextlib
import os
import re
import struct
import subprocess
import urllib.error
import urllib.request
import zlib

import pytest

SINEW = os.environ.get("SINEW", "sinew")

USER_STROKE = """%!PS
/zigzag <<
  /Picture { 0 -10 moveto 50 10 lineto 100 -10 lineto 100 10 lineto 50 -6 lineto 0 10 lineto closepath fill }
  /Backbone [0 0 100 0] /Thickness 20 /Colorize true
>> defstroke
"""


class Server:
    def __init__(self, process, port, root):
        self.process, self.port, self.root = process, port, root
        self.base = "http://127.0.0.1:%d" % port

    def request(self, path, body=None, method=None, timeout=30, headers=None):
        """(status, headers, body bytes) of a request; HTTP errors are answers, not exceptions."""
        req = urllib.request.Request(self.base + path, data=body, method=method, headers=headers or {})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return r.status, r.headers, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.headers, e.read()

    def render(self, program, query="", timeout=30):
        return self.request("/api/render" + query, program.encode(), "POST", timeout)


@contextlib.contextmanager
def running_server(arguments, root=None):
    """A `sinew serve --port 0` with `arguments`, stopped at the end."""
    process = subprocess.Popen([SINEW, "serve", "--port", "0"] + arguments, stderr=subprocess.PIPE, text=True)
    try:
        line = process.stderr.readline()
        match = re.match(r"sinew serve: listening on http://127\.0\.0\.1:(\d+)/$", line.strip())
        assert match, "unexpected first line: %r" % line
        yield Server(process, int(match[1]), root)
    finally:
        process.terminate()
        process.wait(timeout=10)


@pytest.fixture(scope="session")
def server(tmp_path_factory):
    root = tmp_path_factory.mktemp("serve")
    web = root / "web"
    (web / "sub").mkdir(parents=True)
    (web / "index.html").write_text("<!DOCTYPE html><title>editor</title>")
    (web / "app.js").write_text("console.log('editor');\n")
    (web / "sub" / "style.css").write_text("body { margin: 0 }\n")
    (root / "secret.txt").write_text("not to be served\n")
    (web / "leak.txt").symlink_to(root / "secret.txt")
    (web / "outside").symlink_to(root)
    strokes = root / "strokes"
    strokes.mkdir()
    (strokes / "zigzag.ps").write_text(USER_STROKE)
    arguments = ["--web", str(web), "--strokes", str(strokes), "-j", "2", "--timeout", "2", "--max-body", "64",
                 "--max-memory", "64"]
    with running_server(arguments, root) as s:
        yield s


class Pixels:
    """An image's pixels: image[y][x] is (r, g, b), rows from the top."""

    def __init__(self, width, channels, rows):
        self.width, self.channels, self.rows = width, channels, rows

    def __len__(self):
        return len(self.rows)

    def __getitem__(self, y):
        row, c = self.rows[y], self.channels
        return [tuple(row[x * c:x * c + 3]) for x in range(self.width)]


def unfilter(kind, row, previous, channels):
    """Undoes a PNG row filter (sinew writes rows unfiltered: kind 0, nothing to do)."""
    for i in range(len(row) if kind else 0):
        left = row[i - channels] if i >= channels else 0
        up, corner = previous[i], previous[i - channels] if i >= channels else 0
        if kind == 1:
            row[i] = (row[i] + left) & 255
        elif kind == 2:
            row[i] = (row[i] + up) & 255
        elif kind == 3:
            row[i] = (row[i] + (left + up) // 2) & 255
        elif kind == 4:
            p = left + up - corner
            pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
            row[i] = (row[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
    return row


def png_pixels(data):
    """(width, height, pixels) of an 8-bit RGB or RGBA PNG: pixels[y][x] is (r, g, b)."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", chunk[:10])
            assert depth == 8 and colour in (2, 6), (depth, colour)
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        line = raw[y * (stride + 1):(y + 1) * (stride + 1)]
        previous = unfilter(line[0], bytearray(line[1:]), previous, channels)
        rows.append(previous)
    return width, height, Pixels(width, channels, rows)
