#!/usr/bin/python3
"""Files per second for a batch of corpus and producer files: one sinew process after another,
`sinew batch -j1`, `sinew batch` on all cores, and sinew.dask on a local cluster of two workers;
and the per-file overhead of the Python call (sinew.render) against spawning the program.
Prints a Markdown table (bench/README.md). Needs PYTHONPATH=build/python for the last two.

  bench/batch/run_batch.py SINEW PRODUCERS_DIR [COPIES] [DPI]

PRODUCERS_DIR is where testsuite/producers/generate.sh wrote its files (build/testsuite/producers/
corpus); the shared corpus is read from ../shared/corpus/ps ($SINEW_CORPUS). Each file is linked COPIES times
(default 8) under distinct names."""
import glob
import os
import resource
import signal
import socket
import subprocess
import sys
import tempfile
import time

program = os.path.abspath(sys.argv[1])
producers = sys.argv[2]
copies = int(sys.argv[3]) if len(sys.argv) > 3 else 8
dpi = sys.argv[4] if len(sys.argv) > 4 else "72"
here = os.path.dirname(os.path.abspath(__file__))
corpus = os.environ.get("SINEW_CORPUS") or os.path.normpath(os.path.join(here, "..", "..", "..", "shared", "corpus", "ps"))


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def measure(what, action):
    cpu, start = children_cpu(), time.monotonic()
    action()
    return what, time.monotonic() - start, children_cpu() - cpu


def main():
    sources = sorted(glob.glob(os.path.join(corpus, "*.ps")) + glob.glob(os.path.join(corpus, "*.eps")) +
                     glob.glob(os.path.join(producers, "*.ps")))
    top = tempfile.mkdtemp(prefix="sinew-batch-bench-")
    os.makedirs(f"{top}/in")
    files = []
    for k in range(copies):
        for s in sources:
            name = f"{top}/in/{k}-{os.path.basename(s)}"
            os.symlink(s, name)
            files.append(name)
    options = [f"-r{dpi}", "--timeout", "120"]
    rows = []

    def one_after_another():
        os.makedirs(f"{top}/seq", exist_ok=True)
        for f in files:
            stem = os.path.splitext(os.path.basename(f))[0]
            subprocess.run([program, "-q", *options, "-o", f"{top}/seq/{stem}-%d.png", f],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    rows.append(measure("one sinew process after another", one_after_another))
    rows.append(measure("`sinew batch -j1`", lambda: subprocess.run(
        [program, "batch", "-q", "-j1", "--force", *options, "-o", f"{top}/j1/{{stem}}-{{page}}.png", *files])))
    rows.append(measure(f"`sinew batch` ({os.cpu_count()} cores)", lambda: subprocess.run(
        [program, "batch", "-q", "--force", *options, "-o", f"{top}/all/{{stem}}-{{page}}.png", *files])))
    try:
        rows.append(dask_row(top, files, options))
    except ImportError as e:
        print(f"no Dask row: {e}", file=sys.stderr)
    print(f"{len(files)} files ({len(sources)} distinct x {copies}), {dpi} dpi, PNG; load average "
          f"{os.getloadavg()[0]:.1f} at the end\n")
    print("| how | wall s | files/s | CPU s (children) |\n|---|---|---|---|")
    for what, wall, cpu in rows:
        print(f"| {what} | {wall:.1f} | {len(files) / wall:.2f} | {cpu:.1f} |")
    overhead()


def dask_row(top, files, options):
    import distributed
    import sinew.dask

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "start_new_session": True}
    processes = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                   "--port", str(port), "--no-dashboard"], **quiet)]
    processes += [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                                    "--no-nanny", "--no-dashboard"], **quiet) for _ in range(2)]
    try:
        client = distributed.Client(address, timeout=60)
        client.wait_for_workers(2, timeout=60)
        row = measure("sinew.dask, local cluster of 2 workers", lambda: sinew.dask.render_many(
            files, client, f"{top}/dask/{{stem}}-{{page}}.png", options=options, executable=program))
        client.close()
        # The workers are not children of this process: their sinew runs count elsewhere.
        return row[0], row[1], float("nan")
    finally:
        for p in processes:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def overhead():
    try:
        import sinew as module
    except ImportError:
        return
    page = b"0 0 1 setrgbcolor 0 0 72 72 rectfill showpage"
    runs = 100
    start = time.monotonic()
    for _ in range(runs):
        module.render(page)
    python = (time.monotonic() - start) / runs
    with tempfile.NamedTemporaryFile(suffix=".ps") as f:
        f.write(page)
        f.flush()
        start = time.monotonic()
        for _ in range(runs):
            subprocess.run([program, "-q", "-o", "/dev/null", "-sDEVICE=png16m", f.name], stdout=subprocess.DEVNULL)
        spawn = (time.monotonic() - start) / runs
    print(f"\nPer file, a one-rectangle page at 72 dpi ({runs} runs): sinew.render {python * 1000:.1f} ms, "
          f"spawning sinew {spawn * 1000:.1f} ms ({spawn / python:.1f}x)")


main()
