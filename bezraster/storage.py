"""Where inputs and outputs live: local paths, or fsspec URLs (``s3://``,
``gs://``, ``file://``, ...) for workers on other machines.

Plain paths go through the ordinary file functions (and batch.plan_jobs);
anything written ``protocol://...`` goes through fsspec, imported only then.

Writes are atomic where the store allows:

- local files (plain paths and ``file://``): a temporary file beside the
  target, renamed into place (bezraster.atomic);
- object stores (S3, GCS, Azure, memory): one PUT of the whole object, which
  these stores make visible only when complete;
- any other filesystem: a temporary object beside the target, moved into
  place.

Temporary names carry the run's id (``run_id``) so that what a killed worker
left behind can be found and removed by ``sweep`` after the run, without
touching another run's files.
"""

from __future__ import annotations

import os
import posixpath
import re
import tempfile
import uuid

from .atomic import write_atomically
from .checks import MAX_INPUT_BYTES, read_limited

#: Stores whose single PUT is atomic (an object appears whole or not at all).
OBJECT_STORES = frozenset({"s3", "s3a", "gs", "gcs", "az", "abfs", "abfss", "adl", "memory"})

_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.\-]*://")


def is_url(name: str) -> bool:
    return bool(_URL.match(os.fspath(name)))


def new_run_id() -> str:
    return uuid.uuid4().hex[:12]


def _fs(url: str):
    try:
        from fsspec.core import url_to_fs
    except ImportError:
        from .batch import UsageError
        raise UsageError(f"{url}: URLs need fsspec: pip install 'bezraster[dask]'") from None
    return url_to_fs(url)


def _is_local(fs) -> bool:
    from fsspec.implementations.local import LocalFileSystem
    return isinstance(fs, LocalFileSystem)


def join(folder: str, *names: str) -> str:
    """``folder/name/...``: os.path.join for paths, "/" for URLs."""
    if is_url(folder):
        return posixpath.join(folder.rstrip("/"), *names)
    return os.path.join(folder, *names)


def parent(name: str) -> str:
    return posixpath.dirname(name) if is_url(name) else os.path.dirname(os.path.abspath(name))


# ------------------------------------------------------------------ reading
def read_bytes(name: str) -> bytes:
    """The bytes of an input, local or URL: OSError when it cannot be read,
    ValueError when it is over checks.MAX_INPUT_BYTES (as checks.read_limited,
    which reads local files)."""
    if not is_url(name):
        return read_limited(name)
    fs, path = _fs(name)
    size = fs.size(path)
    if size is not None and size > MAX_INPUT_BYTES:
        raise ValueError(f"{name}: the file is {size / (1 << 20):.1f} MiB, over the limit "
                         f"of {MAX_INPUT_BYTES >> 20} MiB")
    with fs.open(path, "rb") as fh:
        data = fh.read(MAX_INPUT_BYTES + 1)
    if len(data) > MAX_INPUT_BYTES:
        raise ValueError(f"{name}: over the limit of {MAX_INPUT_BYTES >> 20} MiB")
    return data


def local_copy(name: str, folder: str) -> str:
    """A copy of input ``name`` in ``folder`` under its own base name (so that
    messages and PNG metadata name it as the user did), or ``name`` itself
    when it is a local path already."""
    if not is_url(name):
        return name
    copy = os.path.join(folder, posixpath.basename(name.rstrip("/")))
    with open(copy, "wb") as fh:
        fh.write(read_bytes(name))
    return copy


# ------------------------------------------------------------------ writing
def write_atomic(target: str, data: bytes, run_id: str) -> None:
    """Write ``data`` to ``target`` (path or URL) as atomically as its store allows."""
    suffix = f".{run_id}.part"
    if not is_url(target):
        os.makedirs(parent(target), exist_ok=True)
        write_atomically(target, lambda fh: fh.write(data), suffix=suffix)
        return
    fs, path = _fs(target)
    if _is_local(fs):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        write_atomically(path, lambda fh: fh.write(data), suffix=suffix)
        return
    protocols = {fs.protocol} if isinstance(fs.protocol, str) else set(fs.protocol)
    if protocols & OBJECT_STORES:
        fs.pipe_file(path, data)
        return
    temp = posixpath.join(posixpath.dirname(path), f".bezraster-{uuid.uuid4().hex[:8]}{suffix}")
    try:
        fs.pipe_file(temp, data)
        fs.mv(temp, path)
    except BaseException:
        try:
            fs.rm(temp)
        except Exception:  # noqa: BLE001 (nothing was written, or the store is gone)
            pass
        raise


def sweep(targets, run_id: str) -> list[str]:
    """Remove this run's temporary files beside ``targets`` (a worker that died
    mid-write leaves one); returns what was removed."""
    removed = []
    for folder in sorted({parent(t) for t in targets}):
        pattern = f".bezraster-*.{run_id}.part"
        if is_url(folder):
            fs, path = _fs(folder)
            found = fs.glob(posixpath.join(path, pattern))
            remove = fs.rm
        else:
            import glob
            found = glob.glob(os.path.join(glob.escape(folder), pattern))
            remove = os.unlink
        for name in found:
            try:
                remove(name)
                removed.append(name)
            except (OSError, FileNotFoundError):
                pass
    return removed


def scratch_folder():
    """A private temporary folder (a context manager) for local copies."""
    return tempfile.TemporaryDirectory(prefix="bezraster-")


# ----------------------------------------------------------------- planning
def plan_jobs(inputs, output: str, example: bool = False):
    """batch.plan_jobs, for inputs and outputs that may be URLs: the same
    rules (folders expanded to their .json and .svg files, one input to a
    file, several into a folder, clashes refused), the same UsageErrors."""
    from . import batch
    if not any(is_url(x) for x in (*inputs, output)):
        return batch.plan_jobs(inputs, output, example)
    named = [("example", "example")] if example else []
    any_folder = False
    for given in inputs:
        fs, path = _fs(given) if is_url(given) else _fs(os.path.abspath(given))
        if fs.isdir(path):
            any_folder = True
            found = sorted(p for p in fs.ls(path, detail=False)
                           if batch._input_kind(p) is not None and fs.isfile(p))
            if not found:
                raise batch.UsageError(f"{given}: no .json or .svg files in this folder")
            named.extend((_name_like(given, fs, p), batch._input_kind(p)) for p in found)
        elif not fs.exists(path):
            raise batch.UsageError(f"{given}: no such file or folder")
        elif batch._input_kind(given) is None:
            raise batch.UsageError(f"{given}: not a .json scene or an .svg file")
        else:
            named.append((given, batch._input_kind(given)))
    if not named:
        raise batch.UsageError("give one or more .json or .svg files (or folders of them), "
                               "or --example")
    fs, path = _fs(output) if is_url(output) else _fs(os.path.abspath(output))
    to_folder = len(named) > 1 or any_folder or output.endswith(("/", os.sep)) or fs.isdir(path)
    if to_folder and fs.isfile(path):
        raise batch.UsageError(f"-o {output}: several inputs need a folder, and this is a file")
    if to_folder and output.lower().endswith(".png"):
        raise batch.UsageError(f"-o {output}: several inputs need a folder, not a .png name")
    jobs = [batch.Job(name, kind, join(output, _png_name(name)) if to_folder else output)
            for name, kind in named]
    batch._refuse_clashes(jobs)
    _refuse_overwriting_inputs(jobs)
    return jobs


def _identity(name: str):
    """What a name refers to: a local file's device and inode (so that a path
    and a file:// URL of one file, symlinks and ".." are one), a store's URL
    in normal form, or None for a local file that does not exist."""
    fs, path = _fs(name) if is_url(name) else (None, name)
    if fs is None or _is_local(fs):
        try:
            st = os.stat(path)
        except OSError:
            return None
        return ("file", st.st_dev, st.st_ino)
    protocol = fs.protocol if isinstance(fs.protocol, str) else fs.protocol[0]
    return (protocol, posixpath.normpath("/" + path.lstrip("/")))


def _refuse_overwriting_inputs(jobs) -> None:
    """batch's rule for URLs: an output that is one of the inputs would
    destroy it (exit status 2 before anything is written)."""
    from . import batch
    inputs = {_identity(job.name): job for job in jobs if job.kind != "example"}
    inputs.pop(None, None)
    for job in jobs:
        source = inputs.get(_identity(job.target))
        if source is not None:
            raise batch.UsageError(f"-o {job.target}: this is the input {source.name}; writing "
                                   "the PNG there would destroy it")


def _name_like(given: str, fs, path: str) -> str:
    """A file found in folder ``given``, named the way ``given`` was (URL or path)."""
    if is_url(given):
        return fs.unstrip_protocol(path)
    return os.path.join(given, os.path.basename(path))


def _png_name(name: str) -> str:
    base = posixpath.basename(name) if is_url(name) else os.path.basename(name)
    return os.path.splitext(base)[0] + ".png"
