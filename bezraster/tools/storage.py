"""Where inputs and outputs live: local paths, or fsspec URLs (``s3://``,
``gs://``, ``file://``, ...) for workers on other machines.

Plain paths go through the ordinary file functions;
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

from ..atomic import write_atomically
from ..checks import MAX_INPUT_BYTES, read_limited
from .errors import UsageError

#: Stores whose single PUT is atomic (an object appears whole or not at all).
OBJECT_STORES = frozenset({"s3", "s3a", "gs", "gcs", "az", "abfs", "abfss", "adl", "memory"})

_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.\-]*://")


def is_url(name: str) -> bool:
    return bool(_URL.match(os.fspath(name)))


def new_run_id() -> str:
    return uuid.uuid4().hex[:12]


def filesystem(url: str):
    """The fsspec filesystem of a URL, and the path in it."""
    try:
        from fsspec.core import url_to_fs
    except ImportError:
        raise UsageError(f"{url}: URLs need fsspec: pip install 'bezraster[dask]'") from None
    return url_to_fs(url)


def is_local_fs(fs) -> bool:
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
    fs, path = filesystem(name)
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
    fs, path = filesystem(target)
    if is_local_fs(fs):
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
            fs, path = filesystem(folder)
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
