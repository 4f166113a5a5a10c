"""sinew: a PostScript interpreter with skeletal strokes, from Python (docs/python.md).

    import sinew
    pages = sinew.render("tiger.ps", dpi=150)      # a list of NumPy arrays (h, w, 4), uint8
    text = sinew.run("1 2 add =")                  # "3\\n"
    entries = sinew.batch(paths, "out/{stem}-{page}.png", options=["-r150"])  # many files at once
    with_options = sinew.Interpreter(dpi=300, timeout=30)
    with_options.render(open("doc.ps", "rb").read(), pages=range(2, 5))

Rendering releases the GIL: several threads may render at once, each with its own Interpreter.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import threading
from typing import Any, Iterable, Optional, Union

from . import _sinew

__version__ = _sinew.__version__
__all__ = ["Interpreter", "PostScriptError", "batch", "render", "run", "__version__"]

Source = Union[str, bytes, bytearray, memoryview, "os.PathLike[str]"]


class PostScriptError(Exception):
    """An error that ended a PostScript job (or a budget it ran out of).

    name: the error name ("undefined", "typecheck", "timeout", ...)
    command: the offending command as Ghostscript's report writes it
    stack: the operand stack at the error, bottom first, each entry as the report writes it
    report: the whole report; output: what the program printed before it
    """

    def __init__(self, name: str, command: str, stack: list[str], report: str, output: str = ""):
        super().__init__(f"/{name} in {command}")
        self.name = name
        self.command = command
        self.stack = stack
        self.report = report
        self.output = output


_OPTION_NAMES = {
    "safer", "readable_paths", "font_path", "max_memory_mb", "max_operations", "timeout",
    "threads", "antialias", "linear_blend", "transparent", "draft", "quiet",
    "page_width_points", "page_height_points",
}


def _options(dpi: Union[float, tuple[float, float]] = 72, size: Optional[tuple[int, int]] = None,
             defines: Optional[dict[str, Any]] = None, **settings: Any) -> "_sinew.Options":
    o = _sinew.Options()
    o.x_resolution, o.y_resolution = dpi if isinstance(dpi, tuple) else (dpi, dpi)
    if size is not None:
        o.width_pixels, o.height_pixels = size
    for key, value in settings.items():
        if key not in _OPTION_NAMES:
            raise TypeError(f"unknown option {key!r}")
        if key in ("readable_paths", "font_path"):
            value = [os.fspath(p) for p in value]
        setattr(o, key, value)
    for name, value in (defines or {}).items():
        if isinstance(value, str):
            o.define(name, value, True)  # -sNAME=string
        else:
            o.define(name, "true" if value is True else "false" if value is False else str(value), False)
    return o


def _page_set(pages: Union[None, int, Iterable[int]]) -> Optional[set[int]]:
    if pages is None:
        return None
    return {pages} if isinstance(pages, int) else set(pages)


class Interpreter:
    """A PostScript session with its options; runs share it as one command line's files do.

    An uncaught error ends the session (as in Ghostscript): the next run starts a fresh one.
    One thread at a time uses an Interpreter (others wait); use one per thread to run in parallel.
    Options: dpi (a number or (x, y)), size (width, height in pixels), safer, readable_paths,
    font_path, max_memory_mb, max_operations, timeout, threads, antialias, linear_blend,
    transparent, draft, quiet, page_width_points, page_height_points, defines (-d/-s switches).
    """

    def __init__(self, **options: Any):
        self._options = _options(**options)
        self._native = _sinew.Interpreter(self._options)
        self._lock = threading.Lock()

    def _run(self, source: Source, pixel_format: str = "", pages: Any = None,
             output: Optional[tuple[str, str]] = None) -> dict:
        if isinstance(source, (bytes, bytearray, memoryview)):
            kind, source = "stream", bytes(source)
        else:
            kind, source = "file", os.fspath(source)
        wanted = _page_set(pages)
        with self._lock:
            if wanted:  # only the pages from the first to the last asked for are rendered
                self._native.set_page_range(min(wanted), max(wanted))
            if output:
                self._native.write_pages_to(*output)
            try:
                result = self._native.run(kind, source, pixel_format)
            finally:
                self._native.set_page_range(self._options.first_page, self._options.last_page)
                self._native.discard_pages()
        return self._check(result)

    @staticmethod
    def _check(result: dict) -> dict:
        output = result["output"].decode("latin-1")
        error = result["error"]
        if error is not None:
            raise PostScriptError(error["name"], error["command"], error["stack"], error["report"], output)
        if result["output_error"]:
            raise OSError(result["output_error"])
        result["output"] = output
        result["messages"] = result["messages"].decode("latin-1")
        return result

    def run(self, code: Union[str, bytes]) -> str:
        """Runs PostScript code; returns what it printed. Raises PostScriptError."""
        with self._lock:
            return self._check(self._native.run("string", code))["output"]

    def run_file(self, path: Union[str, "os.PathLike[str]"]) -> str:
        """Runs a PostScript or EPS file (readable to itself under SAFER); returns what it printed."""
        return self._run(path)["output"]

    def render(self, source: Source, pages: Union[None, int, Iterable[int]] = None,
               pixel_format: str = "rgba8") -> list:
        """Renders a file (a path) or a document (bytes): one NumPy array (height, width, 4) per page.

        pixel_format: "rgba8" (uint8, sRGB), "rgba16" (uint16, sRGB) or "float32" (linear light).
        pages: a page number or numbers (from 1) to return; by default every page.
        """
        wanted = _page_set(pages)
        images = self._run(source, pixel_format, wanted)["images"]
        return [i["array"] for i in images if wanted is None or i["page"] in wanted]

    def write(self, source: Source, output_path: Union[str, "os.PathLike[str]"],
              device: str = "") -> int:
        """Writes the pages as the command line's -o does (PNG, TIFF, JPEG, EXR, GIF, PDF, SVG, EPS;
        %d in the name numbers pages). Returns the number of pages shown."""
        return self._run(source, output=(os.fspath(output_path), device))["pages"]

    def reset(self) -> None:
        """Starts a fresh session."""
        with self._lock:
            self._native.reset()


def render(source: Source, dpi: Union[float, tuple[float, float]] = 72,
           pages: Union[None, int, Iterable[int]] = None, pixel_format: str = "rgba8", **options: Any) -> list:
    """Renders a PostScript file (path) or document (bytes) to a list of NumPy arrays, one a page."""
    return Interpreter(dpi=dpi, **options).render(source, pages=pages, pixel_format=pixel_format)


def run(code: Union[str, bytes], **options: Any) -> str:
    """Runs PostScript code in a fresh interpreter; returns what it printed."""
    return Interpreter(**options).run(code)


def _sinew_executable(executable: Optional[str]) -> str:
    found = executable or os.environ.get("SINEW_EXECUTABLE") or shutil.which("sinew")
    if not found:
        raise FileNotFoundError("sinew.batch runs the sinew program: give executable=, set "
                                "SINEW_EXECUTABLE, or put sinew on PATH")
    return found


def batch(files: Iterable[Union[str, "os.PathLike[str]"]], output: str = "{stem}-{page}.png",
          jobs: Optional[int] = None, report: Optional[str] = None, options: Iterable[str] = (),
          force: bool = False, executable: Optional[str] = None) -> list[dict[str, Any]]:
    """Renders many files as `sinew batch` does (docs/batch.md): each in its own process, `jobs` at
    once (default: one per processor), outputs named by the template `output` ({stem}, {page}),
    files complete from an earlier batch with the same report skipped. `options` are sinew
    options given to every run (["-r150", "--timeout", "60"]). Returns the report's entries, one
    dict per file (file, status, error, pages, outputs, seconds, peak_memory_kb, arguments): a
    failed file is an entry whose status is not "ok" or "skipped", never an exception. Raises
    ValueError for a bad command line (an unknown option, two files writing the same outputs)."""
    files = [os.fspath(f) for f in files]
    if not files:
        return []
    command = [_sinew_executable(executable), "batch", "-q", "-o", output]
    if jobs is not None:
        command += ["-j", str(jobs)]
    if force:
        command.append("--force")
    report = report or os.path.join(os.path.dirname(output), "sinew-batch.jsonl")
    command += ["--report", report, *options, "--", *files]
    finished = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if finished.returncode not in (0, 1):
        raise ValueError(finished.stderr.strip() or f"sinew batch exited {finished.returncode}")
    with open(report, encoding="utf-8") as lines:
        return [json.loads(line) for line in lines if line.strip()]
