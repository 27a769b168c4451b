"""Plans the paper's Experiments 1-4 with every strategy, prints the comparison table and saves a
figure of the chosen branch along each path.

    pip install ./python -r python/examples/requirements.txt
    python python/examples/compare_strategies.py [--points 1000] [--limits survey] [--out strategies.png]

The table has one row per (experiment, strategy): coverage, label switches, reconfigurations
(switches plus joint jumps the velocity limits cannot make in one step) and joint travel, with a
star where the strategy is among the best for that experiment. Its witness: the exact planner's
certified optimum, which no strategy's reconfiguration count may beat (checked below).
"""

import argparse

import ikpath

STRATEGIES = ["paper", "exact", "fixed", "nearest"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1000, help="points per experiment (the paper: 1000)")
    ap.add_argument("--limits", default="survey", choices=["none", "survey", "table1"])
    ap.add_argument("--candidates", type=int, default=8, choices=[4, 8])
    ap.add_argument("--out", default="compare_strategies.png", help="the figure (PNG, SVG, PDF by extension)")
    ap.add_argument("--no-figure", action="store_true", help="print the table only (no matplotlib needed)")
    args = ap.parse_args()

    robot = ikpath.Robot("akb-irv1")
    rows, plans = [], {}
    for number in [1, 2, 3, 4]:
        poses = ikpath.experiment(number, args.points)
        table = ikpath.compare(robot, poses, STRATEGIES, limits=args.limits, candidates=args.candidates)
        for strategy in STRATEGIES:
            plans[number, strategy] = ikpath.plan(robot, poses, strategy, limits=args.limits,
                                                  candidates=args.candidates)
        certified = plans[number, "exact"].certificate
        for r in table:
            if certified["status"] == "optimal" and r["feasible"]:
                assert r["reconfigurations"] >= certified["cost"]["primary"], "the exact optimum was beaten"
            rows.append({"experiment": number, **r})

    def cell(r, key, fmt="{}"):
        value = "-" if r[key] is None else fmt.format(r[key])
        return value + ("*" if key in r["best"] else " ")

    print(f"robot {robot.name}, {args.points} points per experiment, limits {args.limits}, "
          f"{args.candidates} candidates")
    print(f"{'exp':>3}  {'strategy':<8}  {'feasible':<8}  {'uncovered':>10}  {'label switches':>15}  "
          f"{'reconfigurations':>17}  {'joint travel rad':>17}")
    for r in rows:
        print(f"{r['experiment']:>3}  {r['strategy']:<8}  {'yes' if r['feasible'] else 'no':<8}  "
              f"{cell(r, 'uncovered_points'):>10}  {cell(r, 'label_switches'):>15}  "
              f"{cell(r, 'reconfigurations'):>17}  {cell(r, 'joint_travel', '{:.4f}'):>17}")
    print("* best for that experiment (among the plans covering the most points)")
    for number in [1, 2, 3, 4]:
        c = plans[number, "exact"].certificate
        print(f"experiment {number}: exact planner {c['status']}, certified reconfigurations "
              f"{c['cost']['primary']:.0f}, joint travel {c['cost']['secondary']:.4f} rad")

    if args.no_figure:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(4, 1, figsize=(13, 11), sharex=True)
    for ax, number in zip(axes, [1, 2, 3, 4]):
        for k, strategy in enumerate(STRATEGIES):
            p = plans[number, strategy]
            y = [ikpath.BRANCHES.index(l) + 0.12 * (k - 1.5) if l is not None else float("nan") for l in p.labels]
            m = p.metrics
            ax.step(range(1, len(y) + 1), y, where="post", linewidth=1.4,
                    label=f"{strategy}: {m['reconfigurations']} reconf., {m['label_switches']} switches")
        ax.set_yticks(range(8), ikpath.BRANCHES)
        ax.set_ylabel("branch")
        ax.set_title(f"Experiment {number}", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("path point")
    fig.suptitle(f"Chosen IK branch along the path per strategy ({robot.name}, limits {args.limits})")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"figure: {args.out}")


if __name__ == "__main__":
    main()
