"""Writing a finished matplotlib figure: one place for every plot of the package."""

from __future__ import annotations

from pathlib import Path

from sumo_platoon.atomic import atomic_path


def save_png(fig, path: Path, dpi: int = 110, tight: bool = True) -> Path:
    """Lay out, write atomically (an unwritable ``path`` is named, not its temporary) and
    close ``fig``, even when writing fails. The saved box is the drawn one
    (``bbox_inches="tight"``), so a legend placed outside the axes is kept, not cut.
    ``tight=False`` for a figure with its own layout (a colour bar beside two panels)."""
    import matplotlib.pyplot as plt

    if tight:
        fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format="png", dpi=dpi, bbox_inches="tight")
    finally:
        plt.close(fig)
    return path
