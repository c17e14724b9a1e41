"""render_many and `bezraster render --dask` against a LocalCluster (2 worker
processes): the same pixels as --jobs, faults (a worker killed mid-task, a
bad input, Ctrl-C), an unreachable scheduler, fsspec URLs, lazy imports."""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from click.testing import CliRunner
from PIL import Image

distributed = pytest.importorskip("distributed")
psutil = pytest.importorskip("psutil")

import bezraster as br  # noqa: E402
from bezraster.tools import batch  # noqa: E402
from bezraster.tools.cli import main  # noqa: E402

REPO = Path(__file__).resolve().parents[1]

GOOD = {"width": 40, "height": 24, "background": "white",
        "shapes": [{"path": "M 2 2 C 30 0 40 20 20 22 Z", "fill": "#ff000080",
                    "stroke": "#000", "stroke_width": 1.5, "line_join": "round"}]}


def scene(i: int) -> dict:
    """Small scenes that differ (so that a mix-up of outputs shows)."""
    shapes = [{"path": f"M {2 + k} {2 + i} L {30 - k} {4 + k} L {8 + i} {20 - k} Z",
               "fill": ["#1f77b4", "#ff7f0ecc", "#2ca02c80"][k % 3]} for k in range(3)]
    return {"width": 36, "height": 24, "background": "white", "shapes": shapes}


def slow_scene(seed: int) -> dict:
    """About 0.3-0.5 s to render, long enough to kill a worker in the middle."""
    points = " ".join(f"L {(i * 7919 + seed) % 1200} {(i * 104729) % 1200}" for i in range(3000))
    return {"width": 1200, "height": 1200, "background": "white",
            "shapes": [{"path": f"M 0 0 {points} Z", "fill": "#1f77b480"}]}


def write_scenes(folder: Path, scenes: dict) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for name, content in scenes.items():
        (folder / name).write_text(content if isinstance(content, str) else json.dumps(content))
    return folder


def files(folder: Path) -> list[str]:
    """Every file under ``folder``, relative, hidden ones (temporaries) included."""
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())


def same_bytes(a: Path, b: Path) -> None:
    assert files(a) == files(b)
    for name in files(a):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=":0", silence_logs=40) as local, \
            distributed.Client(local) as client:
        yield local, client


@pytest.fixture
def client(cluster):
    local, client = cluster
    client.wait_for_workers(2, timeout=60)
    return client


# ------------------------------------------------------------ same pixels
def test_dask_writes_the_same_bytes_as_jobs_1(tmp_path, client):
    src = write_scenes(tmp_path / "in", {f"s{i}.json": scene(i) for i in range(6)})
    local = br.render_many([src], tmp_path / "local", jobs=1, scale=2)
    on_dask = br.render_many([src], tmp_path / "dask", client=client, scale=2)
    assert on_dask.exit_status == local.exit_status == 0
    assert sorted(on_dask.rendered) == sorted(str(tmp_path / "dask" / f"s{i}.png")
                                              for i in range(6))
    assert on_dask.failed == [] and on_dask.seconds > 0
    assert on_dask.line().startswith("6 rendered, 0 failed, ")
    same_bytes(tmp_path / "local", tmp_path / "dask")


def test_cli_dask_address_and_progress_bar(tmp_path, client):
    src = write_scenes(tmp_path / "in", {f"s{i}.json": scene(i) for i in range(3)})
    address = client.scheduler.address
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(tmp_path / "out"),
                                       "--dask", address])
    assert result.exit_code == 0, result.output
    assert "3 rendered, 0 failed" in result.output and result.output.count("wrote ") == 3

    class Terminal(io.StringIO):
        def isatty(self):
            return True
    tty = Terminal()
    report = br.render_many([src], tmp_path / "bar", client=client, err=tty)
    assert report.exit_status == 0
    assert "/3 [" in tty.getvalue() and "wrote" not in tty.getvalue()  # the tqdm bar


def test_tiles_on_dask_are_the_files_of_a_local_run(tmp_path, client):
    big = {"width": 300, "height": 130, "background": "white",
           "shapes": [dict(scene(k)["shapes"][k % 3], transform=[4, 0, 0, 4, 10 * k, 0])
                      for k in range(5)]}
    src = write_scenes(tmp_path / "in", {"big.json": big}) / "big.json"
    local = br.render_many([src], tmp_path / "local", tile=64, jobs=1, err=io.StringIO())
    on_dask = br.render_many([src], tmp_path / "dask", tile=64, client=client,
                             err=io.StringIO())
    assert local.exit_status == on_dask.exit_status == 0
    assert len(on_dask.rendered) == 5 * 3
    same_bytes(tmp_path / "local", tmp_path / "dask")
    bad = write_scenes(tmp_path / "bad", {"bad.json": '{"width": 0}'}) / "bad.json"
    refused = br.render_many([bad], tmp_path / "t", tile=64, client=client, err=io.StringIO())
    assert refused.exit_status == 2 and refused.failed[0].input == str(bad)
    assert not (tmp_path / "t").exists()


# ------------------------------------------------------------------ faults
def test_a_bad_input_fails_only_its_own_task(tmp_path, client):
    src = write_scenes(tmp_path / "in", {"a.json": scene(1), "b.json": scene(2),
                                         "bad.json": '{"width": 8, "height": 8, "shapes": '
                                                     '[{"path": "M 0 0 L 4 4", "fill": 3}]}'})
    err = io.StringIO()
    report = br.render_many([src], tmp_path / "out", client=client, err=err)
    assert report.exit_status == 1
    assert [f.input for f in report.failed] == [str(src / "bad.json")]
    assert "shapes[0].fill" in report.failed[0].reason and report.failed[0].refused
    assert f"bezraster: {src / 'bad.json'}: shapes[0].fill" in err.getvalue()
    assert files(tmp_path / "out") == ["a.png", "b.png"]
    assert report.line().startswith("2 rendered, 1 failed")


def test_a_worker_killed_mid_task_loses_nothing(tmp_path, client):
    src = write_scenes(tmp_path / "in", {f"s{i:02}.json": slow_scene(i) for i in range(6)})
    expected = br.render_many([src], tmp_path / "expected", jobs=1)
    killed = []

    def kill_a_busy_worker():
        deadline = time.time() + 60
        while time.time() < deadline and not killed:
            busy = [w for w, keys in client.processing().items()
                    if any(str(k).startswith("bezraster-") for k in keys)]
            if busy:
                time.sleep(0.15)  # well into a render
                client.run(os._exit, 1, workers=busy[:1], on_error="ignore")
                killed.append(busy[0])
            time.sleep(0.02)
    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    report = br.render_many([src], tmp_path / "out", client=client, err=io.StringIO())
    killer.join()
    assert killed, "no worker was busy"
    assert report.exit_status == 0, report.failed
    same_bytes(tmp_path / "expected", tmp_path / "out")  # no partial file, no leftover
    assert expected.exit_status == 0


def test_ctrl_c_cancels_and_leaves_no_partial_files(tmp_path):
    """Ctrl-C (SIGINT to the process group) during a run on a local cluster."""
    src = write_scenes(tmp_path / "in", {f"s{i:02}.json": slow_scene(i) for i in range(16)})
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "bezraster", "render", str(src), "-o", str(out),
         "--dask", "local:2"], cwd=REPO, stderr=subprocess.PIPE, text=True,
        start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    children = set()
    deadline = time.time() + 90
    while time.time() < deadline and not (out.exists() and any(out.glob("*.png"))):
        children |= set(psutil.Process(proc.pid).children(recursive=True))
        time.sleep(0.05)
    interrupted = time.perf_counter()
    os.killpg(proc.pid, signal.SIGINT)
    _, stderr = proc.communicate(timeout=60)
    assert time.perf_counter() - interrupted < 10
    assert proc.returncode == 130, stderr
    assert "interrupted" in stderr and "Traceback" not in stderr
    written = files(out)
    assert 1 <= len(written) < 16
    for name in written:  # whole PNGs only, and no temporary file
        assert name.endswith(".png") and not name.startswith(".")
        with Image.open(out / name) as image:
            image.load()
    assert len(children) >= 2
    time.sleep(0.5)
    alive = [p for p in children if p.is_running() and p.status() != psutil.STATUS_ZOMBIE]
    assert alive == []


def test_an_unreachable_scheduler_is_exit_2_within_seconds(tmp_path):
    src = write_scenes(tmp_path, {"a.json": GOOD}) / "a.json"
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "bezraster", "render", str(src), "-o",
                           str(tmp_path / "a.png"), "--dask", "tcp://127.0.0.1:9"],
                          cwd=REPO, capture_output=True, text=True, timeout=60)
    elapsed = time.perf_counter() - start
    assert proc.returncode == 2, proc.stderr
    assert "cannot reach a Dask scheduler" in proc.stderr and "Traceback" not in proc.stderr
    assert elapsed < 8
    assert not (tmp_path / "a.png").exists()


@pytest.mark.parametrize("address,message", [
    ("local:0", "at least 1 worker"), ("locall", "expected local or local:N")])
def test_bad_local_addresses_are_usage_errors(tmp_path, address, message):
    src = write_scenes(tmp_path, {"a.json": GOOD}) / "a.json"
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(tmp_path / "a.png"),
                                       "--dask", address])
    assert result.exit_code == 2 and message in result.output


# ------------------------------------------------------------------ storage
def test_file_urls_are_read_and_written_on_the_workers(tmp_path, client):
    src = write_scenes(tmp_path / "in", {"a.json": scene(1), "b.json": scene(2)})
    report = br.render_many([f"file://{src}"], f"file://{tmp_path}/out", client=client)
    assert report.exit_status == 0, report.failed
    assert sorted(report.rendered) == [f"file://{tmp_path}/out/a.png",
                                       f"file://{tmp_path}/out/b.png"]
    br.render_many([src], tmp_path / "plain", jobs=1)
    same_bytes(tmp_path / "plain", tmp_path / "out")


def test_memory_store_in_process_and_its_failures(tmp_path):
    import fsspec
    fs = fsspec.filesystem("memory")
    fs.pipe("/br/in/a.json", json.dumps(scene(1)).encode())
    fs.pipe("/br/in/b.svg", b"<svg xmlns='http://www.w3.org/2000/svg' width='8' height='8'>"
                            b"<rect width='4' height='4' fill='red'/></svg>")
    fs.pipe("/br/in/bad.json", b"{")
    report = br.render_many(["memory://br/in"], "memory://br/out", jobs=1, err=io.StringIO())
    assert report.exit_status == 1
    assert [f.input for f in report.failed] == ["memory:///br/in/bad.json"]
    assert "invalid JSON at line 1" in report.failed[0].reason
    assert "/tmp" not in report.failed[0].reason  # named as the user named it
    assert sorted(fs.ls("/br/out", detail=False)) == ["/br/out/a.png", "/br/out/b.png"]
    local = br.render_many([str(write_scenes(tmp_path, {"a.json": scene(1)}) / "a.json")],
                           tmp_path / "a.png", jobs=1)
    assert local.exit_status == 0
    assert fs.cat("/br/out/a.png") == (tmp_path / "a.png").read_bytes()
    with pytest.raises(batch.UsageError, match="no such file or folder"):
        br.render_many(["memory://br/missing.json"], "memory://br/out")


# ------------------------------------------------------------------ imports
def test_dask_is_imported_only_when_asked_for(tmp_path):
    src = write_scenes(tmp_path, {"a.json": GOOD}) / "a.json"
    code = ("import sys, bezraster as br; br.render(sys.argv[1]); "
            "br.render_many([sys.argv[1]], sys.argv[2], jobs=1, err=open('/dev/null', 'w')); "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('dask', 'distributed', 'fsspec')))")
    proc = subprocess.run([sys.executable, "-c", code, str(src), str(tmp_path / "a.png")],
                          cwd=REPO, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


def test_sweep_removes_only_this_runs_temporaries(tmp_path):
    from bezraster.tools import storage
    mine, theirs = storage.new_run_id(), storage.new_run_id()
    for name in (f".bezraster-abc.{mine}.part", f".bezraster-def.{theirs}.part", "a.png"):
        (tmp_path / name).write_bytes(b"x")
    removed = storage.sweep([str(tmp_path / "a.png")], mine)
    assert removed == [str(tmp_path / f".bezraster-abc.{mine}.part")]
    assert files(tmp_path) == [f".bezraster-def.{theirs}.part", "a.png"]


def test_bench_batch_reports_its_figures(client):
    from bezraster.tools import bench_batch
    out = io.StringIO()
    row = bench_batch.run_batch(count=4, workers=2, repeats=1, out=out, client=client)
    assert row["scenes"] == 4 and row["jobs1_s"] > 0 and row["dask_s"] > 0
    assert row["ratio"] == pytest.approx(row["dask_s"] / row["jobs1_s"])
    assert row["empty_task_round_trip_ms"] > 0
    assert "overhead per task" in out.getvalue()
    tiles = bench_batch.run_tiles(side=1100, tile=1024, shapes=20, out=out, baseline=False)
    assert tiles["tiles"] == 4 and tiles["peak_rss_mib"] > tiles["tile_rgba_mib"]


def test_an_input_over_64_mib_is_refused_unread(tmp_path):
    import fsspec
    fs = fsspec.filesystem("memory")
    fs.pipe("/br/huge/a.json", b" " * ((64 << 20) + 1))
    report = br.render_many(["memory://br/huge/a.json"], "memory://br/huge/a.png", jobs=1,
                            err=io.StringIO())
    assert report.exit_status == 2  # refused, as a local file that size is
    assert report.failed[0].reason == "the file is 64.0 MiB, over the limit of 64 MiB"
    assert not fs.exists("/br/huge/a.png")


class _PoisonPlugin(distributed.WorkerPlugin):
    """On every worker, present and future: a job whose input is named
    poison.json kills the worker process (as a crash in native code would)."""

    def setup(self, worker):
        from bezraster.tools import batch
        original = batch.render_and_store
        if getattr(original, "poisoned", False):
            return

        def render_and_store(job, options, run_id):
            if job.name.endswith("poison.json"):
                os._exit(1)
            return original(job, options, run_id)
        render_and_store.poisoned = True
        batch.render_and_store = render_and_store


def test_a_job_that_kills_every_worker_fails_alone_not_its_batch(tmp_path):
    """Jobs go several to a task; a task that keeps killing its workers is run
    again a job a task, so only the killing job fails (as with --jobs)."""
    import cloudpickle
    from bezraster.tools import dask_backend
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    names = {f"s{i:02}.json": scene(i) for i in range(11)} | {"poison.json": scene(11)}
    src = write_scenes(tmp_path / "in", names)
    import dask
    # One task at a time on the one worker, so that a death is charged to the
    # task that caused it only (dask charges every task processing there).
    with dask.config.set({"distributed.scheduler.allowed-failures": 0,
                          "distributed.scheduler.worker-saturation": 1.0}), \
            distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                     dashboard_address=":0", silence_logs=50) as cluster, \
            distributed.Client(cluster) as client:
        client.register_plugin(_PoisonPlugin())
        assert dask_backend.batch_size(12, 1) == 3  # poison.json shares a task
        report = br.render_many([src], tmp_path / "out", client=client, err=io.StringIO())
    assert [f.input for f in report.failed] == [str(src / "poison.json")]
    assert batch.DIED in report.failed[0].reason
    assert len(report.rendered) == 11
    assert files(tmp_path / "out") == sorted(n.replace(".json", ".png") for n in names
                                             if n != "poison.json")


def test_small_scenes_go_several_to_a_task():
    from bezraster.tools import dask_backend
    assert dask_backend.batch_size(240, 2) == 16
    assert dask_backend.batch_size(40, 2) == 5
    assert dask_backend.batch_size(3, 2) == 1
    assert dask_backend.batch_size(10**6, 200) == 16


@pytest.mark.parametrize("how", ["file URL to itself", "path in, file URL out",
                                 "file URL in, path out", "memory store"])
def test_an_output_that_is_an_input_is_refused_for_urls_too(tmp_path, how):
    """The rule of plain paths (tests/test_render_cli.py) holds for URLs:
    `-o` naming the input, however it is written, is exit status 2."""
    import fsspec
    src = write_scenes(tmp_path, {"a.json": GOOD}) / "a.json"
    before = src.read_bytes()
    given, out = {"file URL to itself": (f"file://{src}", f"file://{src}"),
                  "path in, file URL out": (str(src), f"file://{tmp_path}/sub/../a.json"),
                  "file URL in, path out": (f"file://{src}", str(src)),
                  "memory store": ("memory://same/a.json", "memory://same/./a.json")}[how]
    if how == "memory store":
        fsspec.filesystem("memory").pipe("/same/a.json", before)
    (tmp_path / "sub").mkdir()
    with pytest.raises(batch.UsageError, match="is the input"):
        br.render_many([given], out, jobs=1, err=io.StringIO())
    assert src.read_bytes() == before
    if how == "memory store":
        assert fsspec.filesystem("memory").cat("/same/a.json") == before
