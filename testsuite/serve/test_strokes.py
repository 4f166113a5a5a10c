"""GET /api/strokes: sinew's stroke library and the user's --strokes folder, with previews."""
import base64
import json

from conftest import png_pixels


def strokes(server):
    status, headers, body = server.request("/api/strokes")
    assert status == 200 and headers["Content-Type"] == "application/json"
    return {entry["name"]: entry for entry in json.loads(body)}


def test_library_lists_sinew_and_user_strokes(server):
    library = strokes(server)
    for name, file in (("tapered", "basic.ps"), ("stylish", "basic.ps"), ("arrow", "arrow.ps"),
                       ("fern", "fern.ps"), ("fish", "fish.ps"), ("zigzag", "zigzag.ps")):
        assert library[name]["file"] == file
    assert "/tapered <<" in library["tapered"]["source"]
    assert library["tapered"]["run"] == "(strokes/basic.ps) run"
    assert library["zigzag"]["run"] == "(%s/zigzag.ps) run" % (server.root / "strokes").resolve()
    assert "arrowpicture" not in library  # a procedure, not a stroke


def test_previews_are_small_pngs_of_the_stroke(server):
    for name, entry in strokes(server).items():
        prefix = "data:image/png;base64,"
        assert entry["preview"].startswith(prefix), name
        width, height, rows = png_pixels(base64.b64decode(entry["preview"][len(prefix):]))
        assert (width, height) == (96, 48), name
        inked = sum(1 for row in rows for pixel in row if sum(pixel) < 600)
        assert inked > 100, name  # the stroke is drawn


def test_programs_run_library_strokes(server):
    for run in (strokes(server)["tapered"]["run"], strokes(server)["zigzag"]["run"]):
        name = "tapered" if "basic" in run else "zigzag"
        program = "%s /%s setstroke 20 setstrokewidth 10 10 moveto 200 10 lineto stroke showpage" % (run, name)
        status, _, body = server.render(program, "?dpi=36")
        assert status == 200, body[:300]
        width, height, rows = png_pixels(body)
        assert any(sum(rows[y][x]) < 200 for y in range(height - 20, height) for x in range(100))
