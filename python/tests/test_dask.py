"""sinew.dask on a real local cluster (a scheduler and two workers on 127.0.0.1, started here):
a batch with page ranges and a bad file, one worker killed mid-batch; every output must exist and
equal the local run's. Run by ctest as python.dask; skipped without python3-distributed."""

import os
import signal
import socket
import subprocess
import sys
import threading
import time

import pytest

distributed = pytest.importorskip("distributed")
import sinew  # noqa: E402
import sinew.dask  # noqa: E402

SINEW = os.environ.get("SINEW_EXECUTABLE", "sinew")


def slow_page(index):
    # About half a second of interpretation, then a page that tells the files apart.
    return (f"%!\n0 0 1 1500000 {{ add }} for pop\n{index * 0.09} 0 0.5 setrgbcolor\n"
            f"{index * 20} 0 100 100 rectfill showpage\n").encode()


def six_pages():
    return b"%!\n1 1 6 { /Helvetica findfont 30 scalefont setfont 100 100 moveto 3 string cvs show showpage } for\n"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start(*command):
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)


@pytest.fixture
def cluster():
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    processes = [start(*dask, "--host", "127.0.0.1", "--port", str(port), "--no-dashboard")]
    for name in ("one", "two"):
        processes.append(start(sys.executable, "-m", "distributed.cli.dask_worker", address, "--name", name,
                               "--nthreads", "1", "--no-nanny", "--no-dashboard"))
    client = None
    try:
        client = distributed.Client(address, timeout=60)
        client.wait_for_workers(2, timeout=60)
        yield client, processes[1]
    finally:
        if client is not None:
            client.close()
        for p in processes:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def read(path):
    with open(path, "rb") as f:
        return f.read()


def test_render_many_survives_a_killed_worker(cluster, tmp_path):
    client, first_worker = cluster
    files = []
    for i in range(8):
        files.append(tmp_path / "in" / f"slow{i}.ps")
        files[-1].parent.mkdir(exist_ok=True)
        files[-1].write_bytes(slow_page(i))
    (tmp_path / "in" / "six.ps").write_bytes(six_pages())
    (tmp_path / "in" / "bad.ps").write_bytes(b"1 (a) nosuchname")
    items = [str(f) for f in files] + [(str(tmp_path / "in" / "six.ps"), 1, 3),
                                       (str(tmp_path / "in" / "six.ps"), 4, 6), str(tmp_path / "in" / "bad.ps")]
    out = tmp_path / "cluster"

    def kill_when_started():
        for _ in range(600):
            if out.exists() and any(n.endswith(".png") for n in os.listdir(out)):
                break
            time.sleep(0.02)
        os.killpg(first_worker.pid, signal.SIGKILL)

    killer = threading.Thread(target=kill_when_started)
    killer.start()
    entries = sinew.dask.render_many(items, client, str(out / "{stem}-{page}.png"), options=["-r36"],
                                     executable=SINEW)
    killer.join()
    assert first_worker.poll() is not None, "the worker was killed mid-batch"
    assert [e["status"] for e in entries] == ["ok"] * 10 + ["error"]
    assert entries[-1]["error"] == "/undefined in nosuchname"
    assert entries[8]["outputs"] == [str(out / f"six-{p}.png") for p in (1, 2, 3)]
    assert entries[9]["outputs"] == [str(out / f"six-{p}.png") for p in (4, 5, 6)]

    local = sinew.batch([str(f) for f in files] + [str(tmp_path / "in" / "six.ps")],
                        str(tmp_path / "local" / "{stem}-{page}.png"), options=["-r36"], executable=SINEW)
    assert all(e["status"] == "ok" for e in local)
    local_names = sorted(n for n in os.listdir(tmp_path / "local") if n.endswith(".png"))
    assert local_names == sorted(n for n in os.listdir(out) if n.endswith(".png"))
    assert len(local_names) == 8 + 6
    for name in local_names:
        assert read(out / name) == read(tmp_path / "local" / name), name
    assert not [n for n in os.listdir(out) if n.startswith(".sinew-task-")], "no private folder left behind"


def test_render_many_returns_outputs(cluster, tmp_path):
    client, _ = cluster
    path = tmp_path / "one.ps"
    path.write_bytes(slow_page(3))
    [entry] = sinew.dask.render_many([str(path)], client, str(tmp_path / "o" / "{stem}.png"), options=["-r36"],
                                     executable=SINEW, return_outputs=True)
    assert entry["status"] == "ok" and entry["pages"] == 1
    assert entry["data"][str(tmp_path / "o" / "one.png")] == read(tmp_path / "o" / "one.png")
