"""matplotlib's PostScript backend with ps.fonttype 3 or 42: a plot with a title, axis labels,
mathtext and non-ASCII labels.

Usage: /usr/bin/python3 matplotlib_plot.py FONTTYPE OUTPUT.ps
"""
import sys

import matplotlib

matplotlib.use("ps")
import matplotlib.pyplot as plt  # noqa: E402 (the backend is chosen first)


def main(fonttype, path):
    matplotlib.rcParams["ps.fonttype"] = int(fonttype)
    matplotlib.rcParams["svg.hashsalt"] = "sinew"
    figure, axes = plt.subplots(figsize=(6, 4))
    xs = [i / 10 for i in range(63)]
    axes.plot(xs, [x * x / 40 for x in xs], label="parabole, café")
    axes.plot(xs, [1 - x / 6.3 for x in xs], "--", label=r"$\alpha x + \beta$")
    axes.set_title("Température (°C) — αβγ")
    axes.set_xlabel(r"time $t$ in seconds, $\sum_{i=1}^{n} x_i^2$")
    axes.set_ylabel("Größe")
    axes.legend()
    figure.savefig(path, metadata={"CreationDate": None})


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
