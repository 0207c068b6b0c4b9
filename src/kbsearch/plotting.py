"""matplotlib for kbsearch's pictures: the Agg backend (no display), figures written
atomically. The one place matplotlib is set up; mission pictures and report figures
both draw through it.
"""

import io

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from kbsearch.files import write_atomically  # noqa: E402

__all__ = ["plt", "png_bytes", "save_figure"]


def png_bytes(fig) -> bytes:
    """Return the figure as PNG bytes, and close it."""
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return buffer.getvalue()


def save_figure(fig, path) -> None:
    """Write the figure to a PNG, atomically, and close it."""
    data = png_bytes(fig)
    write_atomically(path, lambda tmp: tmp.write_bytes(data))
