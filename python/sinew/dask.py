"""Rendering many documents on a Dask cluster (docs/batch.md, "Beyond one machine: Dask").

    from distributed import Client
    import sinew.dask
    client = Client("tcp://scheduler:8786")
    entries = sinew.dask.render_many(paths, client, "/shared/out/{stem}-{page}.png", options=["-r150"])

Each task runs the sinew program on a worker, in its own process, as `sinew batch` runs each
file, so a hostile document fails its own entry and nothing else. A task is a file, or a page
range of one, `(path, first, last)` (rendered with -dFirstPage/-dLastPage). Outputs go to the
template's folder, which the workers must share (or come back as bytes with return_outputs=True):
a task writes its pages to a folder of its own beside them and renames each into place, so a
worker that dies mid-task leaves no partial page, and the task that Dask then runs again on
another worker clears that folder and writes the same bytes.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import socket
import subprocess
import time
from typing import Any, Iterable, Optional, Union

Item = Union[str, "os.PathLike[str]", tuple]


def _page_name(template: str, stem: str, page: Optional[int]) -> str:
    name = template.replace("{stem}", stem)
    if page is None:
        return name
    name = name.replace("{page}", str(page))
    # A printf-style %d, %03d, as sinew -o takes it; %% is a literal %.
    out, i = [], 0
    while i < len(name):
        if name.startswith("%%", i):
            out.append("%")
            i += 2
            continue
        if name[i] == "%":
            j = i + 1
            while j < len(name) and name[j].isdigit():
                j += 1
            if j < len(name) and name[j] == "d":
                width = name[i + 1:j]
                out.append(f"{page:0{width}d}" if width else str(page))
                i = j + 1
                continue
        out.append(name[i])
        i += 1
    return "".join(out)


def _names_pages(template: str) -> bool:
    return "{page}" in template or _page_name(template, "", 1) != _page_name(template, "", 2)


def _error_of(output: str) -> str:
    at = output.rfind("Error: ")
    if at >= 0:
        return output[at + 7:].split("\n", 1)[0]
    lines = [line for line in output.splitlines() if line.strip()]
    return lines[-1] if lines else ""


def render_task(path: str, first: Optional[int], last: Optional[int], output: str, options: list[str],
                executable: str, timeout: Optional[float], return_outputs: bool) -> dict[str, Any]:
    """One task: renders `path` (pages first..last, or all) and returns its report entry."""
    stem = os.path.splitext(os.path.basename(path))[0]
    folder = os.path.dirname(output) or "."
    os.makedirs(folder, exist_ok=True)
    numbered = _names_pages(output)
    extension = os.path.splitext(output)[1]
    entry: dict[str, Any] = {"file": path, "first_page": first, "last_page": last, "status": "ok",
                             "error": "", "pages": 0, "outputs": [], "worker": socket.gethostname()}
    command = [executable, "-q", *options]
    if first is not None:
        command.append(f"-dFirstPage={first}")
    if last is not None:
        command.append(f"-dLastPage={last}")
    # The task's own folder, named after it: when a worker died in the middle of it, the run
    # that Dask starts again on another worker clears what the dead one left.
    task = hashlib.sha256(repr((os.path.abspath(path), first, last, output)).encode()).hexdigest()[:16]
    private = os.path.join(folder, f".sinew-task-{task}")
    shutil.rmtree(private, ignore_errors=True)
    os.makedirs(private)
    try:
        command += ["-o", os.path.join(private, ("page-%d" if numbered else "all") + extension), path]
        started = time.monotonic()
        try:
            run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout,
                                 stdin=subprocess.DEVNULL)
            output_text = run.stdout.decode("utf-8", "replace")
            if run.returncode < 0:
                entry["status"], entry["error"] = "crashed", f"ended by signal {-run.returncode}"
            elif run.returncode:
                entry["error"] = _error_of(output_text)
                timed_out = entry["error"].startswith("/timeout ")
                entry["status"] = ("timeout" if timed_out else "error") if run.returncode == 1 else "failed"
        except subprocess.TimeoutExpired:
            entry["status"], entry["error"] = "timeout", f"killed after {timeout} s"
        entry["seconds"] = time.monotonic() - started
        written = sorted(os.listdir(private), key=lambda n: int(n[5:-len(extension) or None]) if numbered else 0)
        data = {}
        for k, name in enumerate(written, start=1):
            page = (first or 1) + k - 1 if numbered else None
            final = _page_name(output, stem, page)
            if return_outputs:
                with open(os.path.join(private, name), "rb") as f:
                    data[final] = f.read()
            os.replace(os.path.join(private, name), final)
            entry["outputs"].append(final)
        entry["pages"] = len(written) if numbered else (1 if written else 0)
        if return_outputs:
            entry["data"] = data
    finally:
        shutil.rmtree(private, ignore_errors=True)
    return entry


def _task_arguments(item: Item) -> tuple[str, Optional[int], Optional[int]]:
    if isinstance(item, tuple):
        path, first, last = item
        return os.fspath(path), int(first), int(last)
    return os.fspath(item), None, None


def render_many(items: Iterable[Item], client: Any, output: str = "{stem}-{page}.png", options: Iterable[str] = (),
                executable: str = "sinew", timeout: Optional[float] = None,
                return_outputs: bool = False) -> list[dict[str, Any]]:
    """Renders every item (a path, or (path, first_page, last_page)) on the cluster of `client`
    (a distributed.Client) and returns one report entry per item, in the order given, as
    `sinew batch` writes them (file, status, error, pages, outputs, seconds) with first_page,
    last_page, the worker's host name, and with return_outputs the outputs' bytes by name
    ("data"). `executable` is the sinew program as the workers find it; `output` a path the
    workers share. A task whose worker dies runs again on another: Dask's scheduler does that,
    up to its distributed.scheduler.allowed-failures deaths per task (3 by default), after which
    gathering raises distributed.KilledWorker."""
    tasks = [_task_arguments(item) for item in items]
    options = list(options)
    futures = [client.submit(render_task, path, first, last, output, options, executable, timeout,
                             return_outputs, pure=False) for path, first, last in tasks]
    return client.gather(futures)
