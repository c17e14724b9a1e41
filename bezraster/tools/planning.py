"""Planning the jobs of a run whose inputs and outputs may be URLs (fsspec stores).

``plan_jobs`` applies batch.plan_jobs's rules (folders expanded to their
.json and .svg files, one input to a file, several into a folder, clashes and
outputs that would overwrite an input refused) to names that may be URLs;
plain paths go to batch.plan_jobs itself.
"""

from __future__ import annotations

import os
import posixpath

from . import batch, storage


def plan_jobs(inputs, output: str, example: bool = False):
    """batch.plan_jobs, for inputs and outputs that may be URLs: the same
    rules (folders expanded to their .json and .svg files, one input to a
    file, several into a folder, clashes refused), the same UsageErrors."""
    if not any(storage.is_url(x) for x in (*inputs, output)):
        return batch.plan_jobs(inputs, output, example)
    named = [("example", "example")] if example else []
    any_folder = False
    for given in inputs:
        fs, path = _located(given)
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
    fs, path = _located(output)
    to_folder = len(named) > 1 or any_folder or output.endswith(("/", os.sep)) or fs.isdir(path)
    if to_folder and fs.isfile(path):
        raise batch.UsageError(f"-o {output}: several inputs need a folder, and this is a file")
    if to_folder and output.lower().endswith(".png"):
        raise batch.UsageError(f"-o {output}: several inputs need a folder, not a .png name")
    jobs = [batch.Job(name, kind, storage.join(output, _png_name(name)) if to_folder else output)
            for name, kind in named]
    batch._refuse_clashes(jobs)
    _refuse_overwriting_inputs(jobs)
    return jobs


def _located(name: str):
    """(filesystem, path) of a URL, or of a plain path through fsspec's local one."""
    return storage.filesystem(name if storage.is_url(name) else os.path.abspath(name))


def _identity(name: str):
    """What a name refers to: a local file's device and inode (so that a path
    and a file:// URL of one file, symlinks and ".." are one), a store's URL
    in normal form, or None for a local file that does not exist."""
    fs, path = storage.filesystem(name) if storage.is_url(name) else (None, name)
    if fs is None or storage.is_local_fs(fs):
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
    inputs = {_identity(job.name): job for job in jobs if job.kind != "example"}
    inputs.pop(None, None)
    for job in jobs:
        source = inputs.get(_identity(job.target))
        if source is not None:
            raise batch.UsageError(f"-o {job.target}: this is the input {source.name}; writing "
                                   "the PNG there would destroy it")


def _name_like(given: str, fs, path: str) -> str:
    """A file found in folder ``given``, named the way ``given`` was (URL or path)."""
    if storage.is_url(given):
        return fs.unstrip_protocol(path)
    return os.path.join(given, os.path.basename(path))


def _png_name(name: str) -> str:
    base = posixpath.basename(name) if storage.is_url(name) else os.path.basename(name)
    return os.path.splitext(base)[0] + ".png"
