"""Paper Figs. 4-8 from the files `graindrag fields RUN_DIR` wrote (every number from a CSV of the
C++ side): 4 the conformal map, 5 streamlines (simulation, perfect fluid, Stokes), 6 stresses on
the intruder's surface, 7 their Fourier components, 8 |sigma_xy| around the intruder, measured and
from the Airy-stress fit."""
import argparse
import json
import os

import numpy as np
from plotstyle import plt, read_csv


def save(fig, path):
    fig.savefig(path)
    fig.savefig(path.rsplit(".", 1)[0] + ".pdf")
    plt.close(fig)


def ellipse(ax, r1, r2, **kw):
    t = np.linspace(0, 2 * np.pi, 400)
    ax.fill(r2 * np.cos(t), r1 * np.sin(t), **kw)


def fig_mapping(fields, out):
    m = read_csv(os.path.join(fields, "mapping.csv"))
    fig, (a, b) = plt.subplots(1, 2, figsize=(7.0, 3.4))
    for curve in np.unique(m["curve"]):
        sel = m["curve"] == curve
        style = ":" if m["kind"][sel][0] == 1 else "-"
        lw = 1.6 if m["kind"][sel][0] == 2 else 0.7
        a.plot(m["zeta_re"][sel], m["zeta_im"][sel], style, color="C0" if lw < 1 else "k", lw=lw)
        b.plot(m["z_re"][sel], m["z_im"][sel], style, color="C0" if lw < 1 else "k", lw=lw)
    for ax, title in ((a, r"$\zeta$ plane"), (b, r"$z = \zeta - a^2/\zeta$")):
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
    a.set_xlabel(r"Re $\zeta$ [$d$]"); a.set_ylabel(r"Im $\zeta$ [$d$]")
    b.set_xlabel(r"Re $z$ [$d$]"); b.set_ylabel(r"Im $z$ [$d$]")
    fig.tight_layout()
    save(fig, os.path.join(out, "fig04_mapping.png"))


def fig_streamlines(fields, meta, out):
    s = np.genfromtxt(os.path.join(fields, "streamlines.csv"), delimiter=",", names=True, dtype=None, encoding="utf-8")
    fig, ax = plt.subplots(figsize=(5.0, 5.0))
    styles = {"simulation": ("-", "k", 1.0, "simulation"), "perfect_fluid": ("--", "C0", 1.0, "perfect fluid"),
              "stokes_exact": (":", "C3", 1.2, "Stokes (exact, ERRATA)"),
              "stokes_raynor_table": ("-.", "C2", 0.7, "Stokes (paper's table, corrected)")}
    for source, (ls, color, lw, label) in styles.items():
        sel = s["source"] == source
        first = True
        for line in np.unique(s["line"][sel]):
            k = sel & (s["line"] == line)
            ax.plot(s["x"][k], s["y"][k], ls, color=color, lw=lw, label=label if first else None)
            first = False
    ellipse(ax, meta["semi_major"], meta["semi_minor"], color="0.6")
    ax.set_aspect("equal")
    ax.set_xlabel(r"$x$ [$d$] (intruder frame; it moves to $+x$)")
    ax.set_ylabel(r"$y$ [$d$]")
    ax.legend(fontsize=6, loc="upper left")
    save(fig, os.path.join(out, "fig05_streamlines.png"))


def fig_surface(fields, out):
    s = read_csv(os.path.join(fields, "surface.csv"))
    fig, ax = plt.subplots()
    for key, ls, label in (("rr", "-", r"$\tilde\sigma_{\varrho\varrho}$"), ("tt", ":", r"$\tilde\sigma_{\vartheta\vartheta}$"),
                           ("rt", "--", r"$\tilde\sigma_{\varrho\vartheta}$")):
        ax.plot(s["theta_prime"], s["sigma_" + key], ls, color="k", lw=1.2, label=label)
        if "airy_" + key in s:
            ax.plot(s["theta_prime"], s["airy_" + key], ls, color="C3", lw=0.8)
        if "ls_" + key in s:
            ax.plot(s["theta_prime"], s["ls_" + key], ls, color="C0", lw=0.8)
    # The paper's fit can swing far beyond the data where J is small; keep the data readable.
    shown = np.concatenate([s["sigma_" + k] for k in ("rr", "tt", "rt")] +
                           ([s["ls_" + k] for k in ("rr", "tt", "rt")] if "ls_rr" in s else []))
    lo, hi = np.nanmin(shown), np.nanmax(shown)
    pad = 0.6 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_xlabel(r"$\vartheta' = \vartheta + \pi/2$ (0: front)")
    ax.set_ylabel(r"$\sigma / (F_{\rm drag}/\pi d)$")
    ax.set_xticks([-np.pi, -np.pi / 2, 0, np.pi / 2, np.pi])
    ax.set_xticklabels([r"$-\pi$", r"$-\pi/2$", "0", r"$\pi/2$", r"$\pi$"])
    ax.legend(fontsize=7, title="black: measured, red: Airy fit (paper, clipped), blue: least squares", title_fontsize=6)
    save(fig, os.path.join(out, "fig06_surface_stress.png"))


def fig_fourier(fields, out):
    f = read_csv(os.path.join(fields, "fourier.csv"))
    fig, ax = plt.subplots()
    ax.plot(f["n"], f["a_rr"], "o", mfc="none", color="k", label=r"$a_n^{\varrho\varrho}$")
    ax.plot(f["n"], f["b_rt"], "s", mfc="none", color="C0", label=r"$b_n^{\varrho\vartheta}$")
    ax.plot(f["n"], f["a_tt"], "^", mfc="none", color="C3", label=r"$a_n^{\vartheta\vartheta}$")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel(r"$n$")
    ax.set_ylabel("Fourier component")
    ax.legend(fontsize=7)
    save(fig, os.path.join(out, "fig07_fourier.png"))


def fig_shear(fields, meta, out):
    a = read_csv(os.path.join(fields, "airy_field.csv"))
    xs, ys = np.unique(a["x"]), np.unique(a["y"])
    shape = (len(ys), len(xs))
    fig, axes = plt.subplots(1, 3, figsize=(11.0, 3.8), sharey=True)
    vmax = np.nanpercentile(np.abs(a["measured_xy"]), 99)
    for ax, key, title in ((axes[0], "measured_xy", "simulation"), (axes[1], "airy_xy", "Airy fit (paper: $\\Sigma_{\\rm surf}$)"),
                           (axes[2], "ls_xy", "Airy fit (least squares)")):
        ax.grid(False)
        v = np.abs(a[key]).reshape(shape)
        im = ax.pcolormesh(xs, ys, v, shading="auto", vmin=0, vmax=vmax, cmap="viridis")
        ax.contour(xs, ys, v, levels=[1e-2], colors="w", linestyles="--", linewidths=0.7)
        ax.contour(xs, ys, v, levels=[5e-2], colors="w", linestyles="-", linewidths=0.9)
        ellipse(ax, meta["semi_major"], meta["semi_minor"], color="w")
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(r"$x$ [$d$]")
    axes[0].set_ylabel(r"$y$ [$d$]")
    fig.colorbar(im, ax=axes, label=r"$|\sigma_{xy}|/(F_{\rm drag}/\pi d)$", shrink=0.8)
    save(fig, os.path.join(out, "fig08_shear_stress.png"))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--flow", help="run directory of the moving case (Fig. 5)")
    ap.add_argument("--stress", help="run directory of the stuck case (Figs. 6-8)")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.flow:
        fields = os.path.join(args.flow, "fields")
        meta = json.load(open(os.path.join(fields, "fields.json")))
        fig_mapping(fields, args.out)
        fig_streamlines(fields, meta, args.out)
    if args.stress:
        fields = os.path.join(args.stress, "fields")
        meta = json.load(open(os.path.join(fields, "fields.json")))
        fig_surface(fields, args.out)
        fig_fourier(fields, args.out)
        fig_shear(fields, meta, args.out)


if __name__ == "__main__":
    main()
