"""Atomic file writes: a temporary file beside the target, renamed into place.

A failed or interrupted write (an exception, Ctrl-C) removes the temporary
file and leaves the target as it was: never a partial file, never a good
file replaced by garbage.  Used by Canvas.save, the batch renderer and the
figure writer.

What sits at the target is respected:

- a symlink is followed (a chain too): the file it names is replaced, with
  the temporary file beside *that* file (a rename works within one file
  system only), and the link stays a link.  A dangling link makes its
  target, as ``open()`` would;
- an existing file keeps its permission bits (and, where we may, its owner
  and group), as writing into it would;
- what is not a regular file is never replaced: a FIFO or a character
  device (``-o /dev/null``, ``-o /dev/stdout``) is written into, as a shell
  redirection would (so an interrupted write there may be partial: a stream
  cannot be rolled back); a FIFO that nobody reads is refused at once
  instead of waiting forever.  Anything else (a folder, a socket, a block
  device, where a PNG would wreck a disk) is refused.

What the target is gets decided when the write starts: a file that appears
or changes kind meanwhile is not looked at again.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from typing import BinaryIO, Callable


def write_atomically(filename, write: Callable[[BinaryIO], None], suffix: str = ".part") -> None:
    """Call ``write(fh)`` on a temporary binary file beside ``filename`` (or
    beside the file a symlink there names), then rename it into place; write
    straight into a FIFO or a character device; refuse other non-files."""
    name = os.fspath(filename)
    target = os.path.realpath(name)
    try:
        existing = os.stat(target)
    except FileNotFoundError:
        existing = None
    if existing is not None and not stat.S_ISREG(existing.st_mode):
        _write_into_stream(name, target, existing.st_mode, write)
        return
    fd, tmp = tempfile.mkstemp(prefix=".bezraster-", suffix=suffix,
                               dir=os.path.dirname(target))
    try:
        with os.fdopen(fd, "wb") as fh:
            write(fh)
        _copy_permissions(tmp, existing)
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def _copy_permissions(tmp: str, existing: os.stat_result | None) -> None:
    """The existing file's mode (and owner, where allowed), else what an
    ordinary open() would give: 0666 less the umask (mkstemp makes 0600)."""
    if existing is None:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        return
    if hasattr(os, "chown"):
        try:
            os.chown(tmp, existing.st_uid, existing.st_gid)  # before chmod: chown clears setuid
        except OSError:
            pass  # not ours to give away: the new file is the writer's, as after any rename
    os.chmod(tmp, stat.S_IMODE(existing.st_mode))


def _write_into_stream(name: str, target: str, mode: int, write) -> None:
    if stat.S_ISFIFO(mode):
        try:  # non-blocking: fails at once with ENXIO when nobody reads
            fd = os.open(target, os.O_WRONLY | os.O_NONBLOCK)
        except OSError as exc:
            if exc.errno == errno.ENXIO:
                raise OSError(errno.ENXIO, "a FIFO with no reader (nothing would read the "
                                           "image)", name) from None
            raise
        os.set_blocking(fd, True)
    elif stat.S_ISCHR(mode):
        fd = os.open(target, os.O_WRONLY)
    else:
        kind = ("a folder" if stat.S_ISDIR(mode) else "a socket" if stat.S_ISSOCK(mode)
                else "a block device" if stat.S_ISBLK(mode) else "a special file")
        raise OSError(errno.EISDIR if stat.S_ISDIR(mode) else errno.EINVAL,
                      f"not a regular file ({kind}); refusing to replace it", name)
    with os.fdopen(fd, "wb") as fh:
        write(fh)
