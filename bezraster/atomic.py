"""Atomic file writes: a temporary file beside the target, renamed into place.

A failed or interrupted write (an exception, Ctrl-C) removes the temporary
file and leaves the target as it was: never a partial file, never a good
file replaced by garbage.  Used by Canvas.save, the batch renderer and the
figure writer.
"""

from __future__ import annotations

import os
import tempfile
from typing import BinaryIO, Callable


def write_atomically(filename, write: Callable[[BinaryIO], None], suffix: str = ".part") -> None:
    """Call ``write(fh)`` on a temporary binary file beside ``filename``, then
    rename the file into place."""
    filename = os.fspath(filename)
    folder = os.path.dirname(os.path.abspath(filename))
    fd, tmp = tempfile.mkstemp(prefix=".bezraster-", suffix=suffix, dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            write(fh)
        # mkstemp makes the file private (0600); give it the permissions an
        # ordinary open() would have (0666 less the umask).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, filename)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
