"""Writing files so that nothing half-written is ever left behind."""

import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def write_atomically(path: Path, write: Callable[[Path], object]) -> None:
    """Call ``write`` on a temporary file beside ``path``, then rename it into place.

    Raises:
        OSError: the folder cannot be written or the disk is full, naming ``path``; no
            file is left behind.
    """
    path = Path(path)
    tmp = _temporary_beside(path)
    try:
        write(Path(tmp))
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except OSError as error:  # a full disk, most often: name the file meant, not the temporary
        raise OSError(error.errno, error.strerror, str(path)) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def check_writable(path: Path) -> None:
    """Raise the OSError that :func:`write_atomically` would for a folder that takes no
    file, before the work that makes the file's contents."""
    os.unlink(_temporary_beside(Path(path)))


def _temporary_beside(path: Path) -> str:
    """A new empty temporary file in ``path``'s folder; OSError naming ``path``."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as error:
        raise OSError(error.errno, error.strerror, str(path)) from None
    os.close(fd)
    return tmp


def write_text_atomically(path: Path, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    write_atomically(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
