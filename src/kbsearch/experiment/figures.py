"""The report's figures of a mission sweep: the paper's Fig. 6 and compute against size."""

import numpy as np

from kbsearch.plotting import plt, save_figure

STRATEGY_COLOURS = {"planned": "#1f77b4", "reactive": "#ff7f0e", "frontier": "#2ca02c"}


def save_fig6(path, cells) -> None:
    """The paper's Fig. 6: successes, mean replans and mean time of successes, per
    scenario (object count in brackets), one bar per strategy."""
    scenarios = list(dict.fromkeys(c.scenario for c in cells))
    strategies = list(dict.fromkeys(c.strategy for c in cells))
    by = {(c.scenario, c.strategy): c for c in cells}
    objects = {c.scenario: c.objects for c in cells}
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), dpi=100)
    width = 0.8 / max(1, len(strategies))
    x = np.arange(len(scenarios))
    panels = [
        ("successes", lambda c: c.found),
        ("mean replans", lambda c: c.mean_replans),
        ("mean time of successes (s)", lambda c: c.mean_time_s or 0.0),
    ]
    for ax, (title, value) in zip(axes, panels, strict=True):
        for k, s in enumerate(strategies):
            heights = [value(by[n, s]) if (n, s) in by else 0.0 for n in scenarios]
            ax.bar(
                x + (k - (len(strategies) - 1) / 2) * width,
                heights,
                width,
                label=s,
                color=STRATEGY_COLOURS.get(s),
            )
        ax.set_xticks(x, [f"{n} ({objects[n]})" for n in scenarios], rotation=45)
        ax.set_title(title)
    axes[0].legend()
    fig.tight_layout()
    save_figure(fig, path)


def save_growth(path, cells) -> None:
    """Mean compute time (planning, perception, KB) and the most scenes, against the
    number of objects, per strategy."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), dpi=100)
    for s in dict.fromkeys(c.strategy for c in cells):
        mine = sorted(
            (c for c in cells if c.strategy == s and c.objects is not None), key=lambda c: c.objects
        )
        n = [c.objects for c in mine]
        colour = STRATEGY_COLOURS.get(s)
        axes[0].plot(
            n, [c.planning_s + c.perception_kb_s for c in mine], "o-", label=s, color=colour
        )
        axes[1].plot(n, [c.scenes_max for c in mine], "o-", label=s, color=colour)
    axes[0].set(xlabel="objects", ylabel="compute per mission (s)", title="compute time")
    axes[1].set(xlabel="objects", ylabel="scenes (most in a mission)", title="scenes", yscale="log")
    axes[0].legend()
    fig.tight_layout()
    save_figure(fig, path)
