"""Nothing lost: the atomic writer and what it may replace.

Every output of bezraster (Canvas.save, the batch renderer, figures) goes
through bezraster.atomic.write_atomically; these tests hold it to what a
user's file system needs: a symlink is written through (its target updated,
the link kept), what is not a regular file is never replaced (a FIFO or a
character device is written into, anything else refused), and an existing
file keeps its permissions.
"""

from __future__ import annotations

import os
import stat
import tempfile
import threading

import pytest

import bezraster as br
from bezraster.tools import batch
from bezraster.atomic import write_atomically

PAYLOAD = b"\x89PNG not really, but bytes"


def put(fh):
    fh.write(PAYLOAD)


def leftovers(*folders) -> list[str]:
    return sorted(p for f in folders for p in os.listdir(f) if p.startswith(".bezraster-"))


def remembering_temp_folders(monkeypatch) -> list[str]:
    """Record the folder of every temporary file the writer makes."""
    folders: list[str] = []
    real = tempfile.mkstemp

    def mkstemp(*args, **kwargs):
        folders.append(os.path.realpath(kwargs["dir"]))
        return real(*args, **kwargs)
    monkeypatch.setattr(tempfile, "mkstemp", mkstemp)
    return folders


# ------------------------------------------------------------------ symlinks
def test_a_symlink_is_written_through_with_the_temporary_file_beside_its_target(
        tmp_path, monkeypatch):
    (tmp_path / "real").mkdir()
    (tmp_path / "links").mkdir()
    target = tmp_path / "real" / "picture.png"
    target.write_bytes(b"old")
    link = tmp_path / "links" / "link.png"
    link.symlink_to(os.path.join("..", "real", "picture.png"))  # relative, as ln -s makes them
    folders = remembering_temp_folders(monkeypatch)
    write_atomically(link, put)
    assert link.is_symlink() and os.readlink(link) == os.path.join("..", "real", "picture.png")
    assert target.read_bytes() == PAYLOAD
    assert folders == [str((tmp_path / "real").resolve())]  # the rename stays on one file system
    assert leftovers(tmp_path / "real", tmp_path / "links") == []


def test_a_chain_of_symlinks_and_a_dangling_one(tmp_path):
    target = tmp_path / "t.png"
    (tmp_path / "one.png").symlink_to(target)
    (tmp_path / "two.png").symlink_to(tmp_path / "one.png")
    write_atomically(tmp_path / "two.png", put)  # dangling: the target is made, as open() would
    assert target.read_bytes() == PAYLOAD
    assert (tmp_path / "two.png").is_symlink() and (tmp_path / "one.png").is_symlink()


def test_a_symlink_loop_is_an_error_and_leaves_nothing(tmp_path):
    (tmp_path / "a.png").symlink_to(tmp_path / "b.png")
    (tmp_path / "b.png").symlink_to(tmp_path / "a.png")
    with pytest.raises(OSError):
        write_atomically(tmp_path / "a.png", put)
    assert (tmp_path / "a.png").is_symlink() and leftovers(tmp_path) == []


# ---------------------------------------------------------- not regular files
@pytest.mark.parametrize("through_link", [False, True])
def test_a_fifo_is_written_into_not_replaced(tmp_path, through_link):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    name = fifo
    if through_link:
        name = tmp_path / "pipe.png"
        name.symlink_to(fifo)
    # The reader is open before the write and stays open (a non-blocking open
    # for reading needs no writer), so the writer always finds it; the bytes
    # wait in the pipe's buffer.  (A reader thread, and a probe that opened
    # and closed the FIFO for writing to see it there, once raced: the probe's
    # close was the reader's end of file, and the write then found no reader.)
    reader = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    try:
        write_atomically(name, put)
        got = os.read(reader, 1 << 16)
    finally:
        os.close(reader)
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert got == PAYLOAD
    assert leftovers(tmp_path) == []


def test_a_fifo_nobody_reads_is_refused_at_once_not_waited_on(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(OSError, match="no reader"):
        write_atomically(fifo, put)
    assert stat.S_ISFIFO(os.stat(fifo).st_mode) and leftovers(tmp_path) == []


def test_a_character_device_is_written_into_not_replaced(tmp_path):
    """As root, -o /dev/null once replaced the system's /dev/null by a PNG.
    Tested on a private node of the null device (1, 3) under tmp, never on
    /dev/null itself."""
    node = tmp_path / "null"
    try:
        os.mknod(node, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    except (PermissionError, OSError) as exc:
        pytest.skip(f"cannot make a device node here: {exc}")
    link = tmp_path / "out.png"
    link.symlink_to(node)
    for name in (node, link):
        write_atomically(name, put)
        assert stat.S_ISCHR(os.stat(node).st_mode)
        assert os.stat(node).st_rdev == os.makedev(1, 3)
    assert link.is_symlink() and leftovers(tmp_path) == []


def test_a_folder_or_a_socket_is_refused(tmp_path):
    import socket
    (tmp_path / "folder.png").mkdir()
    with pytest.raises(OSError):
        write_atomically(tmp_path / "folder.png", put)
    assert (tmp_path / "folder.png").is_dir()
    path = str(tmp_path / "s.png")
    with socket.socket(socket.AF_UNIX) as sock:
        sock.bind(path)
        with pytest.raises(OSError, match="not a regular file"):
            write_atomically(path, put)
        assert stat.S_ISSOCK(os.stat(path).st_mode)
    assert leftovers(tmp_path) == []


# ------------------------------------------------------------------ permissions
@pytest.mark.parametrize("mode", [0o400, 0o640, 0o600, 0o755])
def test_an_existing_file_keeps_its_mode(tmp_path, mode):
    target = tmp_path / "a.png"
    target.write_bytes(b"old")
    os.chmod(target, mode)
    write_atomically(target, put)
    assert stat.S_IMODE(os.stat(target).st_mode) == mode
    assert target.read_bytes() == PAYLOAD


def test_a_new_file_gets_the_umask_mode(tmp_path):
    old = os.umask(0o027)
    try:
        write_atomically(tmp_path / "new.png", put)
    finally:
        os.umask(old)
    assert stat.S_IMODE(os.stat(tmp_path / "new.png").st_mode) == 0o640


# ------------------------------------------------- the three writers share it
def _canvas_save(name):
    br.Canvas(4, 4, background="red").save(name)


def _batch_write(name):
    batch.write_atomic(str(name), PAYLOAD)


def _figure_write(name):  # an animation: the figure writer's own call of the atomic writer
    from bezraster.figures.output import save
    save([br.Canvas(4, 4, background=c) for c in ("red", "blue")], name, duration=0.1)


@pytest.mark.parametrize("writer", [_canvas_save, _batch_write, _figure_write])
def test_every_writer_goes_through_links_and_keeps_modes(tmp_path, writer):
    target = tmp_path / "real.png"
    target.write_bytes(b"old")
    os.chmod(target, 0o444)
    link = tmp_path / "link.png"
    link.symlink_to(target)
    writer(link)
    assert link.is_symlink() and target.read_bytes() != b"old"
    assert stat.S_IMODE(os.stat(target).st_mode) == 0o444
    assert leftovers(tmp_path) == []


def test_render_through_a_link_and_into_a_fifo_nobody_reads(tmp_path):
    from click.testing import CliRunner
    from bezraster.tools.cli import main
    src = tmp_path / "a.json"
    src.write_text('{"width": 8, "height": 8, "shapes": []}')
    (tmp_path / "real.png").write_bytes(b"old")
    (tmp_path / "link.png").symlink_to(tmp_path / "real.png")
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(tmp_path / "link.png")])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "link.png").is_symlink()
    assert (tmp_path / "real.png").read_bytes().startswith(b"\x89PNG")
    os.mkfifo(tmp_path / "pipe.png")
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(tmp_path / "pipe.png")])
    assert result.exit_code == 1 and "no reader" in result.output, result.output
    assert stat.S_ISFIFO(os.stat(tmp_path / "pipe.png").st_mode)


# ------------------------------------------------- signals and worker processes
import json  # noqa: E402
import signal  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from PIL import Image  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
#: About 0.4 s a render on this machine: a batch of 12 takes a few seconds on 2 workers.
SLOW = {"width": 2000, "height": 2000, "background": "white", "shapes": [
    {"path": "M 0 0 " + " ".join(f"L {(i * 7919) % 2000} {(i * 104729) % 2000}"
                                 for i in range(3000)) + " Z", "fill": "#1f77b480"}]}


def session_processes(session: int) -> dict[int, int]:
    """{pid: parent pid} of the live (not zombie) processes of a session, from /proc."""
    found = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue  # gone meanwhile
        state, ppid, _, sid = fields[0], int(fields[1]), fields[2], int(fields[3])
        if sid == session and state != "Z":
            found[int(entry)] = ppid
    return found


def wait_until(condition, timeout: float, step: float = 0.02) -> bool:
    deadline = time.time() + timeout
    while time.time() < deadline:
        if condition():
            return True
        time.sleep(step)
    return condition()


@pytest.fixture
def slow_batch(tmp_path):
    """Start ``render FOLDER -o OUT --jobs 2`` on 12 slow scenes in a session of
    its own; yields (process, output folder) once the first PNG is written and
    both workers are up; kills whatever of the session is left afterwards."""
    if not os.path.isdir("/proc/self"):
        pytest.skip("needs /proc to list a session's processes")
    folder = tmp_path / "slow"
    folder.mkdir()
    for i in range(12):
        (folder / f"s{i:02}.json").write_text(json.dumps(SLOW))
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "bezraster", "render", str(folder), "-o", str(out), "--jobs", "2"],
        cwd=REPO, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        assert wait_until(lambda: out.exists() and any(p.suffix == ".png" for p in out.iterdir()),
                          120), "the batch wrote nothing"
        assert wait_until(lambda: len(workers_of(proc.pid)) == 2, 10)
        yield proc, out
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        if proc.poll() is None:
            proc.kill()
        proc.communicate()


def workers_of(parent: int) -> list[int]:
    return sorted(pid for pid, ppid in session_processes(parent).items() if ppid == parent)


def complete_pngs(out: Path) -> list[str]:
    """The PNGs in ``out``, each checked whole (a truncated file fails to load)."""
    names = sorted(p.name for p in out.iterdir() if p.suffix == ".png")
    for name in names:
        with Image.open(out / name) as image:
            image.load()
            assert image.size == (2000, 2000)
    assert not [p for p in os.listdir(out) if p.startswith(".bezraster-")]
    return names


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP])
def test_sigterm_and_sighup_stop_the_batch_and_leave_no_process(slow_batch, signum):
    """timeout, docker stop and CI cancellation send SIGTERM to the command,
    closing a terminal SIGHUP: once, the workers were left orphaned for good."""
    proc, out = slow_batch
    os.kill(proc.pid, signum)  # the command only, as docker stop does: not its group
    _, stderr = proc.communicate(timeout=30)
    assert proc.returncode == 128 + signum, stderr
    assert f"interrupted by {signal.Signals(signum).name}" in stderr, stderr
    assert "Traceback" not in stderr
    written = complete_pngs(out)
    assert 1 <= len(written) < 12
    assert f"{len(written)} rendered, 0 failed, {12 - len(written)} not rendered" in stderr, stderr
    assert wait_until(lambda: not session_processes(proc.pid), 5), session_processes(proc.pid)


def test_workers_exit_on_their_own_when_the_parent_is_killed(slow_batch):
    proc, _ = slow_batch
    assert len(workers_of(proc.pid)) == 2
    os.kill(proc.pid, signal.SIGKILL)  # no handler runs: the workers must notice by themselves
    proc.wait(10)
    assert wait_until(lambda: not session_processes(proc.pid), 5), session_processes(proc.pid)


def test_a_killed_worker_is_replaced_and_the_batch_keeps_two_workers(slow_batch):
    proc, out = slow_batch
    first = workers_of(proc.pid)
    os.kill(first[0], signal.SIGKILL)  # the OOM killer, say
    assert wait_until(lambda: first[0] not in workers_of(proc.pid)
                      and len(workers_of(proc.pid)) == 2, 5), workers_of(proc.pid)
    assert first[1] in workers_of(proc.pid)  # the other one carried on
    _, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 1, stderr
    assert stderr.count("the worker process died") == 1, stderr
    assert len(complete_pngs(out)) == 11 and "11 rendered, 1 failed" in stderr, stderr


def test_after_a_worker_dies_the_rest_of_the_batch_still_runs_in_parallel(tmp_path, monkeypatch):
    """Each job notes the pid that rendered it; the jobs after the one that
    kills its worker must not all land in one process."""
    from click.testing import CliRunner
    from bezraster.tools.cli import main
    folder, pids = tmp_path / "scenes", tmp_path / "pids"
    folder.mkdir()
    pids.mkdir()
    names = ["a", "b_dies"] + [f"c{i}" for i in range(8)]
    for name in names:
        (folder / f"{name}.json").write_text('{"width": 8, "height": 8, "shapes": []}')
    real = batch._render

    def render(job, options):  # workers are forked: they run this
        if "b_dies" in job.name:
            os._exit(3)
        (pids / Path(job.name).stem).write_text(str(os.getpid()))
        time.sleep(0.3)
        return real(job, options)
    monkeypatch.setattr(batch, "_render", render)
    result = CliRunner().invoke(main, ["render", str(folder), "-o", str(tmp_path / "out"),
                                       "--jobs", "2"])
    assert result.exit_code == 1, result.output
    assert "b_dies.json: the worker process died" in result.output
    assert "9 rendered, 1 failed" in result.output
    after = {(pids / f"c{i}").read_text() for i in range(8)}
    assert len(after) >= 2, f"the 8 jobs after the death all ran in {after}"
