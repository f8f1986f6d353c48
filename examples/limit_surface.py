"""Figures 2.5, 2.6 and 2.8 of the thesis from the reference LS, plus the fast-table error.

    .venv/bin/python examples/limit_surface.py --out DIR

Writes DIR/fig_2_5_normalized_ls.png, fig_2_6_ls_functions.png, fig_2_8_sigma.png and
DIR/metrics.json (max |fast - reference| of f~* and tau~* over c~ in [-1e3, 1e3]).
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from runner import strict_json  # noqa: E402
from skills.contact import LimitSurface  # noqa: E402

SHAPES = {"Hertzian (k = 2)": 2.0, "uniform (k -> inf)": math.inf}
GAMMA = 0.2545  # table 3.1


def figure_2_5(surfaces: dict[str, LimitSurface], out: Path) -> None:
    """The normalized LS in (f~_t, tau~_n), all four quadrants (2.39)-(2.40)."""
    c = np.concatenate([-np.logspace(3, -4, 400), [0.0], np.logspace(-4, 3, 400)])
    fig, ax = plt.subplots(figsize=(5, 5))
    for (label, ls), style in zip(surfaces.items(), ("-", "--")):
        f, tau = ls.ft_star_reference(c), ls.tau_star_reference(c)
        for s in (-1.0, 1.0):  # s = -sign(omega)
            ax.plot(
                s * f,
                s * tau,
                style,
                color="C0" if style == "-" else "C1",
                label=label if s > 0 else None,
            )
    ax.set(
        xlabel=r"$\tilde f_t$",
        ylabel=r"$\tilde\tau_n$",
        title="Fig. 2.5: normalized LS",
        aspect="equal",
    )
    ax.grid(True)
    ax.legend()
    fig.savefig(out / "fig_2_5_normalized_ls.png", dpi=120)
    plt.close(fig)


def figure_2_6(surfaces: dict[str, LimitSurface], out: Path) -> None:
    """f~*_tLS(c~) and tau~*_nLS(c~), eqs. (2.35)-(2.36)."""
    c = np.linspace(-5.0, 5.0, 801)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for label, ls in surfaces.items():
        top.plot(c, ls.ft_star_reference(c), label=label)
        bottom.plot(c, ls.tau_star_reference(c), label=label)
    top.set(ylabel=r"$\tilde f^*_{tLS}$", title="Fig. 2.6: LS functions")
    bottom.set(xlabel=r"$\tilde c$", ylabel=r"$\tilde\tau^*_{nLS}$")
    for ax in (top, bottom):
        ax.grid(True)
        ax.legend()
    fig.savefig(out / "fig_2_6_ls_functions.png", dpi=120)
    plt.close(fig)


def figure_2_8(surfaces: dict[str, LimitSurface], out: Path) -> None:
    """|sigma|(c~) = |f~*|^(gamma+1)/tau~*, eq. (2.53)."""
    c = np.linspace(-5.0, 5.0, 801)
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, ls in surfaces.items():
        f, tau = ls.ft_star_reference(c), ls.tau_star_reference(c)
        ax.plot(c, np.abs(f) ** (GAMMA + 1.0) / tau, label=label)
    ax.set(
        xlabel=r"$\tilde c$",
        ylabel=r"$|\sigma|$",
        title=rf"Fig. 2.8: $|\sigma|$, $\gamma$ = {GAMMA}",
    )
    ax.grid(True)
    ax.legend()
    fig.savefig(out / "fig_2_8_sigma.png", dpi=120)
    plt.close(fig)


def fast_error(ls: LimitSurface) -> dict[str, float]:
    """Max |fast - reference| on a uniform grid and a log grid of c~ in [-1e3, 1e3]."""
    uniform = np.linspace(-1e3, 1e3, 20001)
    logs = np.logspace(-6, 3, 4001)
    c = np.concatenate([uniform, logs, -logs, np.linspace(-3, 3, 6001)])
    return {
        "ft_star_max_abs_error": float(np.max(np.abs(ls.ft_star(c) - ls.ft_star_reference(c)))),
        "tau_star_max_abs_error": float(np.max(np.abs(ls.tau_star(c) - ls.tau_star_reference(c)))),
        "points": int(c.size),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="output directory")
    out = parser.parse_args().out
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    surfaces = {label: LimitSurface(k) for label, k in SHAPES.items()}
    figure_2_5(surfaces, out)
    figure_2_6(surfaces, out)
    figure_2_8(surfaces, out)
    metrics = {
        "c_tilde_range": [-1e3, 1e3],
        "requirement_abs_error": 1e-3,
        "fast_vs_reference": {str(k): fast_error(LimitSurface(k)) for k in (2.0, 4.0, math.inf)},
    }
    metrics["all_within_requirement"] = all(
        max(v["ft_star_max_abs_error"], v["tau_star_max_abs_error"]) < 1e-3
        for v in metrics["fast_vs_reference"].values()
    )
    metrics["seconds"] = round(time.perf_counter() - started, 2)
    (out / "metrics.json").write_text(strict_json.dumps(metrics, indent=2))
    print(strict_json.dumps(metrics, indent=2))


if __name__ == "__main__":
    main()
