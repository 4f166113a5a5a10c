"""POST /api/render: the page in each format, page selection, work in progress, and errors."""
import json
import urllib.parse

from conftest import png_pixels

FILL = "%s setrgbcolor 0 0 100 100 rectfill\n"  # a square at the page's lower left corner


def corner_pixel(body):
    width, height, rows = png_pixels(body)
    return rows[height - 5][5]  # inside the square


def test_png_pixels_follow_the_program(server):
    status, headers, red = server.render(FILL % "1 0 0" + "showpage", "?format=png&dpi=36")
    assert status == 200 and headers["Content-Type"] == "image/png"
    width, height, rows = png_pixels(red)
    assert (width, height) == (298, 421)  # A4 at 36 dpi
    assert corner_pixel(red) == (255, 0, 0)
    assert rows[10][width - 10] == (255, 255, 255)  # the rest of the page is blank
    status, _, blue = server.render(FILL % "0 0 1" + "showpage", "?dpi=36")  # png is the default
    assert status == 200 and corner_pixel(blue) == (0, 0, 255)


def test_dpi_and_page_size(server):
    status, _, body = server.render(FILL % "0 1 0" + "showpage", "?dpi=144&width=100&height=50")
    width, height, _ = png_pixels(body)
    assert status == 200 and (width, height) == (200, 100)


def test_svg_and_pdf(server):
    status, headers, svg = server.render(FILL % "1 0 0" + "showpage", "?format=svg")
    assert status == 200 and headers["Content-Type"] == "image/svg+xml"
    assert b"<svg" in svg
    status, headers, pdf = server.render(FILL % "1 0 0" + "showpage", "?format=pdf")
    assert status == 200 and headers["Content-Type"] == "application/pdf"
    assert pdf.startswith(b"%PDF-") and pdf.count(b"/Type /Page\n") + pdf.count(b"/Type/Page\n") <= 1


def test_page_selection(server):
    program = "".join(FILL % c + "showpage\n" for c in ("1 0 0", "0 1 0", "0 0 1"))
    for page, colour in ((1, (255, 0, 0)), (2, (0, 255, 0)), (3, (0, 0, 255))):
        status, headers, body = server.render(program, "?dpi=18&page=%d" % page)
        assert status == 200 and corner_pixel(body) == colour
        assert headers["X-Sinew-Pages"] == "3"
    status, _, body = server.render(program, "?dpi=18&page=4")
    answer = json.loads(body)
    assert status == 422 and answer["error"] == "nopage" and answer["line"] is None


def test_work_in_progress_is_shown_as_if_showpage_ended_it(server):
    status, headers, body = server.render(FILL % "1 0 0", "?dpi=18")
    assert status == 200 and corner_pixel(body) == (255, 0, 0)
    assert headers["X-Sinew-Pages"] == "1"


def test_program_output_comes_in_a_header(server):
    status, headers, _ = server.render("(hello, world\\n) print showpage", "?dpi=9")
    assert status == 200
    assert urllib.parse.unquote(headers["X-Sinew-Stdout"]) == "hello, world\n"


def test_error_json_names_the_error_and_its_line(server):
    program = "%!PS\n(before) print\n1 2 add /x\n  foo\n(after) print\n"
    status, headers, body = server.render(program)
    assert status == 422 and headers["Content-Type"] == "application/json"
    answer = json.loads(body)
    assert answer["error"] == "undefined"
    assert answer["command"] == "foo"
    assert answer["ostack"] == ["3", "x"]  # as the report writes them
    assert answer["stdout"] == "before"
    assert answer["line"] == 4
    assert answer["report"].startswith("Error: /undefined in foo")


def test_error_inside_a_procedure_names_the_line_that_called_it(server):
    program = "/p {\n  1 0 div\n} def\n\n\np\n"
    answer = json.loads(server.render(program)[2])
    assert answer["error"] == "undefinedresult" and answer["command"] == "--div--" and answer["line"] == 6


def test_scanner_error_line(server):
    status, _, body = server.render("1 2\n3 4\n(never closed\n5\n")
    answer = json.loads(body)
    assert status == 422 and answer["error"] == "syntaxerror" and answer["line"] == 4


def test_reading_files_is_refused(server):
    for path in ("/etc/passwd", str(server.root / "secret.txt")):
        status, _, body = server.render("(%s) (r) file 100 string readstring" % path)
        assert status == 422 and json.loads(body)["error"] == "invalidfileaccess"


def test_writing_files_is_refused(server):
    target = server.root / "written.txt"
    status, _, body = server.render("(%s) (w) file (x) writestring" % target)
    assert status == 422 and json.loads(body)["error"] == "invalidfileaccess"
    assert not target.exists()
