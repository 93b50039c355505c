"""Error convergence of one case over its resolution levels: observed order and log-log plot.

The observed order is the least-squares slope of log(error) against log(dx) over all
levels, with the pairwise slopes beside it, so that a level where the error stops falling
shows as a spread of the pairwise values rather than hiding in one number. `metric` is one
metric name or a list; the first is the one `min_order` judges."""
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
    names = conv["metric"] if isinstance(conv["metric"], list) else [conv["metric"]]
    label = conv.get("resolution", "dx")
    levels = []
    for j in sorted(jobs, key=lambda j: j.level):
        r = j.result
        values = {m: r["metrics"].get(m) for m in names}
        levels.append({"dx": conv["levels"][j.level]["dx"], "value": values[names[0]], "values": values,
                       "particles": r["particles"], "status": r["status"], "reason": r["reason"],
                       "run_s": r["run_s"]})
    per_metric = {}
    for m in names:
        o, pair = orders([l["dx"] for l in levels], [l["values"][m] for l in levels])
        per_metric[m] = {"order": o, "pairwise_orders": pair}
    res = {"metric": names[0], "metrics": names, "resolution": label, "levels": levels,
           "order": per_metric[names[0]]["order"], "pairwise_orders": per_metric[names[0]]["pairwise_orders"],
           "orders": per_metric, "min_order": conv.get("min_order"), "plots": []}
    if any(l["value"] is None for l in levels):
        res["passed"] = False
        res["reason"] = "a level gave no %s" % names[0]
    elif "min_order" in conv:
        res["passed"] = res["order"] is not None and res["order"] >= conv["min_order"]
    plot = os.path.join(out_dir, name, name + "_convergence.png")
    if _plot(plot, name, names, label, levels, per_metric):
        res["plots"].append(os.path.relpath(plot, out_dir))
    return res


def _plot(path, name, names, label, levels, per_metric):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    drawn = False
    for m in names:
        pts = [(l["dx"], l["values"][m]) for l in levels
               if l["values"][m] is not None and math.isfinite(l["values"][m]) and l["values"][m] > 0]
        if len(pts) < 2:
            continue
        o = per_metric[m]["order"]
        line, = ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-",
                          label="%s%s" % (m, ", order %.2f" % o if o is not None else ""))
        # Reference slopes 1 and 2 through the finest level of the first metric.
        if not drawn:
            d0, e0 = min(pts)
            for p, style in ((1, "k--"), (2, "k:")):
                ax.loglog([q[0] for q in pts], [e0 * (q[0] / d0) ** p for q in pts], style, lw=0.8,
                          label="order %d" % p)
            drawn = True
    if not drawn:
        plt.close(fig)
        return False
    ax.set_xlabel(label)
    ax.set_ylabel("error")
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
