#!/usr/bin/python3
"""sinew batch on good, failing, hanging, memory-hungry and killed files: the JSON-lines report,
outputs equal to single sinew runs, resumption (complete files skipped, failures retried, changed
files and changed options re-rendered), -j independence, manifests, name collisions and usage
errors.  Usage: batch_check.py SINEW"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

sinew = os.path.abspath(sys.argv[1])
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


def write(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def batch(*args, cwd):
    return subprocess.run([sinew, "batch", *args], cwd=cwd, capture_output=True, text=True, timeout=120)


def report(path):
    with open(path) as f:
        return {e["file"]: e for e in map(json.loads, f)}


def read(path):
    with open(path, "rb") as f:
        return f.read()


TWO_PAGES = "%!\n/Helvetica findfont 20 scalefont setfont 72 72 moveto (one) show showpage\n" \
            "72 72 moveto (two) show showpage\n"
RED = "%!\n1 0 0 setrgbcolor 0 0 100 100 rectfill showpage\n"
BAD = "%!\n1 1 add foo\n"
LOOP = "%!\n{} loop\n"
HUNGRY = "%!\n[ { 100000 string } loop ]\n"

with tempfile.TemporaryDirectory() as top:
    write(f"{top}/in/two.ps", TWO_PAGES)
    write(f"{top}/in/red.ps", RED)
    write(f"{top}/in/bad.ps", BAD)
    write(f"{top}/in/loop.ps", LOOP)
    write(f"{top}/in/hungry.ps", HUNGRY)
    write(f"{top}/in/100%.ps", RED)
    options = ["-r50", "--timeout", "2", "--max-memory", "64"]
    run = batch("-j2", "-o", "out/{stem}-{page}.png", *options, "in", cwd=top)
    check(run.returncode == 1, f"a batch with failures exits 1 (got {run.returncode}: {run.stderr})")
    entries = report(f"{top}/out/sinew-batch.jsonl")
    check(len(entries) == 6, f"one report line per file (got {sorted(entries)})")
    status = {os.path.basename(f): e["status"] for f, e in entries.items()}
    check(status == {"two.ps": "ok", "red.ps": "ok", "bad.ps": "error", "loop.ps": "timeout",
                     "hungry.ps": "error", "100%.ps": "ok"}, f"statuses {status}")
    two = entries["in/two.ps"]
    check(two["pages"] == 2 and two["outputs"] == ["out/two-1.png", "out/two-2.png"], f"two pages: {two}")
    check(two["peak_memory_kb"] > 1000 and two["seconds"] > 0, f"memory and time measured: {two}")
    check(entries["in/bad.ps"]["error"] == "/undefined in foo", f"error named: {entries['in/bad.ps']}")
    check(entries["in/hungry.ps"]["error"].startswith("/VMerror"), f"memory budget: {entries['in/hungry.ps']}")
    check(entries["in/100%.ps"]["outputs"] == ["out/100%-1.png"], f"a % in a name: {entries['in/100%.ps']}")
    single = subprocess.run([sinew, "-q", "-r50", "-o", f"{top}/single-%d.png", f"{top}/in/two.ps"])
    check(single.returncode == 0, "a single run of two.ps")
    for page in (1, 2):
        check(read(f"{top}/out/two-{page}.png") == read(f"{top}/single-{page}.png"),
              f"page {page} of the batch is the single run's")

    # Rerun: the complete files are skipped, the failures retried.
    before = os.stat(f"{top}/out/red-1.png").st_mtime_ns
    run = batch("-j2", "-o", "out/{stem}-{page}.png", *options, "in", cwd=top)
    entries = report(f"{top}/out/sinew-batch.jsonl")
    check(run.returncode == 1, "the rerun still has failures")
    check(entries["in/red.ps"]["status"] == "skipped" and entries["in/two.ps"]["status"] == "skipped",
          f"complete files skipped: {entries['in/red.ps']['status']}, {entries['in/two.ps']['status']}")
    check(os.stat(f"{top}/out/red-1.png").st_mtime_ns == before, "a skipped output is not rewritten")
    check(entries["in/bad.ps"]["status"] == "error", "a failure is retried (and fails again)")

    # Mended and changed files are rendered again; with nothing failing the batch exits 0.
    write(f"{top}/in/bad.ps", RED)
    os.remove(f"{top}/in/loop.ps")
    os.remove(f"{top}/in/hungry.ps")
    time.sleep(0.05)
    write(f"{top}/in/red.ps", RED.replace("1 0 0", "0 0 1"))
    run = batch("-o", "out/{stem}-{page}.png", *options, "in", cwd=top)
    entries = report(f"{top}/out/sinew-batch.jsonl")
    check(run.returncode == 0, f"an all-good batch exits 0 ({run.stderr})")
    check(entries["in/bad.ps"]["status"] == "ok" and entries["in/red.ps"]["status"] == "ok",
          "mended and changed files rendered again")
    check(entries["in/two.ps"]["status"] == "skipped", "the unchanged file skipped again")
    check(os.stat(f"{top}/out/red-1.png").st_mtime_ns != before, "the changed file's output rewritten")
    # Other options: every file again.
    run = batch("-o", "out/{stem}-{page}.png", "-r40", "in", cwd=top)
    check(all(e["status"] == "ok" for e in report(f"{top}/out/sinew-batch.jsonl").values()),
          "changed options render every file again")

    # The same bytes whatever -j, and --force renders complete files.
    write(f"{top}/many/list.txt", "# the files\n../in/two.ps\n\n../in/red.ps\n")
    outs = {}
    for jobs in ("1", "2"):
        run = batch("-j", jobs, "--force", "-o", f"j{jobs}/{{stem}}-%02d.png", "--manifest", "many/list.txt", cwd=top)
        check(run.returncode == 0, f"-j{jobs} batch from a manifest ({run.stderr})")
        outs[jobs] = sorted(os.listdir(f"{top}/j{jobs}"))
        check(outs[jobs] == ["red-01.png", "sinew-batch.jsonl", "two-01.png", "two-02.png"], f"-j{jobs}: {outs[jobs]}")
    for name in ("red-01.png", "two-01.png", "two-02.png"):
        check(read(f"{top}/j1/{name}") == read(f"{top}/j2/{name}"), f"{name} the same with -j1 and -j2")

    # A run killed from outside fails its own entry; the others finish.
    write(f"{top}/kill/sleeper.ps", LOOP)
    write(f"{top}/kill/fine.ps", RED)
    proc = subprocess.Popen([sinew, "batch", "-q", "-j2", "-o", "killed/{stem}.png", "kill"], cwd=top)
    for _ in range(200):
        found = subprocess.run(["pgrep", "-f", "kill/sleeper.ps"], capture_output=True, text=True).stdout.split()
        children = [p for p in found if int(p) != proc.pid]
        if children:
            break
        time.sleep(0.05)
    for pid in children:
        os.kill(int(pid), signal.SIGKILL)
    check(proc.wait(timeout=60) == 1, "a batch with a killed run exits 1")
    entries = report(f"{top}/killed/sinew-batch.jsonl")
    sleeper = entries.get("kill/sleeper.ps", {})
    check(sleeper.get("status") == "crashed" and "signal 9" in sleeper.get("error", ""), f"killed run: {sleeper}")
    check(entries.get("kill/fine.ps", {}).get("outputs") == ["killed/fine.png"], "the other file's output is there")

    # Usage errors: nothing is run.
    write(f"{top}/a/x.ps", RED)
    write(f"{top}/b/x.ps", RED)
    run = batch("-o", "col/{stem}.png", "a", "b", cwd=top)
    check(run.returncode == 2 and "would both write" in run.stderr and not os.path.exists(f"{top}/col"),
          f"two files, one output name: {run.returncode} {run.stderr}")
    for args in (["-c", "1", "in"], [], ["--frobnicate", "in"], ["-o", "-", "in"]):
        check(batch(*args, cwd=top).returncode == 2, f"usage error {args}")

print(f"{len(failures)} failures" if failures else "all batch checks passed")
sys.exit(1 if failures else 0)
