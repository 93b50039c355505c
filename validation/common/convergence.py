"""Error convergence of one case over its resolution levels: observed order and log-log plot.

The observed order is the least-squares slope of log(error) against log(dx) over all
levels (with the pairwise slopes beside it), so that one noisy level shows as a spread of
the pairwise values rather than hiding in a two-point estimate."""
import math
import os


def orders(dx, err):
    """(least-squares slope, [pairwise slopes]) of log err against log dx; None if undefined."""
    pts = [(math.log(d), math.log(e)) for d, e in zip(dx, err)
           if d and d > 0 and e is not None and math.isfinite(e) and e > 0]
    pair = []
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        pair.append((y1 - y0) / (x1 - x0) if x1 != x0 else None)
    if len(pts) < 2:
        return None, pair
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None, pair
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx, pair


def study(name, conv, jobs, out_dir):
    metric = conv["metric"]
    label = conv.get("resolution", "dx")
    levels = []
    for j in sorted(jobs, key=lambda j: j.level):
        r = j.result
        value = r["metrics"].get(metric)
        levels.append({"dx": conv["levels"][j.level]["dx"], "value": value, "particles": r["particles"],
                       "status": r["status"], "reason": r["reason"], "run_s": r["run_s"]})
    ok_levels = [l for l in levels if l["value"] is not None]
    order, pair = orders([l["dx"] for l in ok_levels], [l["value"] for l in ok_levels])
    res = {"metric": metric, "resolution": label, "levels": levels, "order": order,
           "pairwise_orders": pair, "min_order": conv.get("min_order"), "plots": []}
    if len(ok_levels) < len(levels):
        res["passed"] = False
        res["reason"] = "a level gave no %s" % metric
    elif "min_order" in conv:
        res["passed"] = order is not None and order >= conv["min_order"]
    plot = os.path.join(out_dir, name, name + "_convergence.png")
    if len(ok_levels) >= 2 and _plot(plot, name, metric, label, ok_levels, order):
        res["plots"].append(os.path.relpath(plot, out_dir))
    return res


def _plot(path, name, metric, label, levels, order):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dx = [l["dx"] for l in levels]
    err = [l["value"] for l in levels]
    if not all(e > 0 for e in err):
        return False
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    ax.loglog(dx, err, "o-", label="armando%s" % (", observed order %.2f" % order if order is not None else ""))
    # Reference slopes through the finest level.
    f = dx.index(min(dx))
    for p, style in ((1, "k--"), (2, "k:")):
        ax.loglog(dx, [err[f] * (d / dx[f]) ** p for d in dx], style, lw=0.8, label="order %d" % p)
    ax.set_xlabel(label)
    ax.set_ylabel(metric)
    ax.set_title("%s: convergence" % name)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, path)
    return True
