"""The Python bindings (docs/python.md), run by ctest as python.bindings."""

import os
import threading
import time

import numpy as np
import pytest

import sinew

SOURCE = os.environ.get("SINEW_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TEXT_PS = os.path.join(SOURCE, "testsuite", "render", "golden", "text.ps")
BLUE_PAGE = b"<< /PageSize [144 72] >> setpagedevice 0 0 1 setrgbcolor 0 0 72 72 rectfill showpage"


def test_run_returns_what_was_printed():
    assert sinew.run("(hello) print 1 2 add =") == "hello3\n"


def test_errors_raise_with_name_and_stack():
    with pytest.raises(sinew.PostScriptError) as caught:
        sinew.run("(before) print 1 (a) nosuchname")
    e = caught.value
    assert e.name == "undefined"
    assert e.command == "nosuchname"
    assert e.stack == ["1", "(a)"]
    assert e.report.startswith("Error: /undefined in nosuchname")
    assert e.output.startswith("before")


def test_render_bytes_gives_arrays_in_each_format():
    (page,) = sinew.render(BLUE_PAGE, dpi=36)
    assert page.shape == (36, 72, 4) and page.dtype == np.uint8
    assert list(page[10, 10]) == [0, 0, 255, 255]
    assert list(page[10, 60]) == [255, 255, 255, 255]
    (deep,) = sinew.render(BLUE_PAGE, dpi=36, pixel_format="rgba16")
    assert deep.dtype == np.uint16 and deep[10, 10, 2] == 65535
    (linear,) = sinew.render(BLUE_PAGE, dpi=36, pixel_format="float32")
    assert linear.dtype == np.float32 and linear[10, 10].tolist() == [0.0, 0.0, 1.0, 1.0]
    with pytest.raises(ValueError):
        sinew.render(BLUE_PAGE, pixel_format="cmyk")


def test_render_chooses_pages():
    three = b"1 1 3 { 10 mul 255 div setgray clippath fill showpage } for"
    pages = sinew.render(three, dpi=10, pages=[1, 3])
    assert len(pages) == 2
    assert pages[0][0, 0, 0] != pages[1][0, 0, 0]
    assert len(sinew.render(three, dpi=10, pages=2)) == 1
    assert len(sinew.render(three, dpi=10)) == 3


def test_render_a_file_matches_rendering_its_bytes():
    from_path = sinew.render(TEXT_PS, dpi=30)
    with open(TEXT_PS, "rb") as f:
        from_bytes = sinew.render(f.read(), dpi=30)
    assert len(from_path) == len(from_bytes) >= 1
    assert all(np.array_equal(a, b) for a, b in zip(from_path, from_bytes))
    assert (from_path[0] != 255).any()  # the text is drawn


def test_interpreter_keeps_a_session_and_options():
    interpreter = sinew.Interpreter(dpi=20, max_operations=100000)
    interpreter.run("/x 42 def")
    assert interpreter.run("x =") == "42\n"
    with pytest.raises(sinew.PostScriptError) as caught:
        interpreter.run("{ } loop")
    assert caught.value.name == "limitcheck"
    assert interpreter.run("/x where { pop (kept) } { (fresh) } ifelse print") == "fresh"
    with pytest.raises(TypeError):
        sinew.Interpreter(no_such_option=1)


def test_defines_and_safer():
    assert sinew.run("Name print Flag =", defines={"Name": "doc", "Flag": True}) == "doctrue\n"
    with pytest.raises(sinew.PostScriptError) as caught:
        sinew.run("(/etc/hostname) (r) file")
    assert caught.value.name == "invalidfileaccess"


def test_write_files(tmp_path):
    interpreter = sinew.Interpreter(dpi=20)
    assert interpreter.write(BLUE_PAGE + b" showpage", tmp_path / "page-%d.png") == 2
    assert (tmp_path / "page-1.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "page-2.png").exists()
    interpreter.write(BLUE_PAGE, tmp_path / "doc.pdf")
    assert (tmp_path / "doc.pdf").read_bytes()[:5] == b"%PDF-"
    with pytest.raises(ValueError):
        interpreter.write(BLUE_PAGE, tmp_path / "doc.unknown")


def test_rendering_releases_the_gil():
    # A job that runs for a while on another thread lets this one go on meanwhile.
    done = threading.Event()
    ticks = []

    def busy():
        sinew.run("0 1 3000000 { pop } for", max_operations=0)
        done.set()

    worker = threading.Thread(target=busy)
    start = time.monotonic()
    worker.start()
    while not done.is_set() and time.monotonic() - start < 60:
        ticks.append(time.monotonic())
        time.sleep(0.001)
    worker.join()
    assert len(ticks) > 20


def test_threads_render_what_one_renders():
    alone = sinew.render(TEXT_PS, dpi=25)
    results = [None, None]

    def work(i):
        results[i] = sinew.render(TEXT_PS, dpi=25)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert all(np.array_equal(a, b) for a, b in zip(alone, r))


def test_batch_renders_each_file_and_resumes(tmp_path):
    (tmp_path / "blue.ps").write_bytes(BLUE_PAGE)
    (tmp_path / "bad.ps").write_bytes(b"1 (a) nosuchname")
    files = [tmp_path / "blue.ps", tmp_path / "bad.ps"]
    out = str(tmp_path / "out" / "{stem}-{page}.png")
    entries = {os.path.basename(e["file"]): e for e in sinew.batch(files, out, jobs=2, options=["-r72"])}
    assert entries["blue.ps"]["status"] == "ok" and entries["blue.ps"]["pages"] == 1
    assert entries["bad.ps"]["status"] == "error" and entries["bad.ps"]["error"] == "/undefined in nosuchname"
    page = sinew.render(str(tmp_path / "blue.ps"))[0]
    assert page.shape == (72, 144, 4)
    again = {os.path.basename(e["file"]): e["status"] for e in sinew.batch(files, out, options=["-r72"])}
    assert again == {"blue.ps": "skipped", "bad.ps": "error"}
    with pytest.raises(ValueError):
        sinew.batch(files, out, options=["--no-such-option"])
