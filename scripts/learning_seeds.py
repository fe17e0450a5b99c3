#!/usr/bin/env python3
"""The learned scorer over training seeds (docs/learning.md).

Trains the navigation weights once per seed, runs a suite with every seed's
weights beside the hand-tuned scorers, and prints each seed's success, the
mean +- sd over the seeds, the spread, and the paired comparison with `hand`
(exact McNemar). With --choose it also names the seed the shipping rule
picks: the median seed on the suite (ties to the lower seed).

  python3 scripts/learning_seeds.py --footfall build/ci/bindings/cli/footfall \\
      --suite data/suites/validation.json --seeds 1 2 3 4 5 6 7 --out out/seeds --choose

Weights already trained in OUT/weights are reused (the same command and seed
give the same weights bit for bit). Only generated terrain is supported: the
derived suite is written to OUT, so relative file paths would not resolve.
"""

import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys

COMPARED = ["hand", "hand-simple", "zero"]


def train(footfall, seed, out):
    path = os.path.join(out, "weights", f"seed-{seed}.json")
    if not os.path.exists(path):
        os.makedirs(os.path.dirname(path), exist_ok=True)
        subprocess.run([footfall, "train", "--preset", "navigation", "--seed", str(seed),
                        "--out", path, "--quiet"], check=True)
    return path


def derived_suite(suite_path, seeds, out):
    suite = json.load(open(suite_path))
    for t in suite["terrains"]:
        if "generate" not in t:
            sys.exit(f"{suite_path}: only generated terrain is supported")
    suite["name"] += "-seeds"
    suite["scorers"] = [{"name": f"learned-s{s}", "type": "learned",
                         "weights": f"weights/seed-{s}.json"} for s in seeds]
    suite["scorers"] += [{"name": n} for n in COMPARED]
    suite["compare"] = [f"learned-s{seeds[0]}", "hand"]
    path = os.path.join(out, os.path.basename(suite_path).replace(".json", "-seeds.json"))
    json.dump(suite, open(path, "w"), indent=1)
    return path


def mcnemar(b, c):
    """Exact two-sided McNemar p from the discordant pairs b and c."""
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--footfall", required=True)
    ap.add_argument("--suite", required=True)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--out", required=True)
    ap.add_argument("--threads", default="2")
    ap.add_argument("--choose", action="store_true", help="name the median seed")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for s in a.seeds:
        train(a.footfall, s, a.out)
    suite = derived_suite(a.suite, a.seeds, a.out)
    bench = os.path.join(a.out, "bench-" + os.path.basename(a.suite).replace(".json", ""))
    subprocess.run([a.footfall, "bench", "--suite", suite, "--out", bench, "--threads", a.threads,
                    "--no-pictures", "--quiet"], check=True, stdout=subprocess.DEVNULL)

    ok = {}  # (scorer, pair key) -> success
    kind_of = {}
    kinds = []
    for r in csv.DictReader(open(os.path.join(bench, "runs.csv"))):
        key = (r["terrain"], r["pair"], r["com_rule"], r["seed"])
        ok[(r["scorer"], key)] = r["status"] == "success"
        kind_of[key] = r["kind"]
        if r["kind"] not in kinds:
            kinds.append(r["kind"])
    keys = sorted({k for (_, k) in ok})

    def rate(scorer, kind=None):
        ks = [k for k in keys if kind is None or kind_of[k] == kind]
        return 100.0 * sum(ok[(scorer, k)] for k in ks) / len(ks)

    name = os.path.basename(a.suite)
    print(f"{name}: {len(keys)} runs per scorer\n")
    print("| scorer | " + " | ".join(kinds) + " | **all** | vs hand: won / lost | McNemar p |")
    print("|---|" + "---|" * (len(kinds) + 3))
    learned = [f"learned-s{s}" for s in a.seeds]
    for sc in learned + COMPARED:
        won = sum(ok[(sc, k)] and not ok[("hand", k)] for k in keys)
        lost = sum(ok[("hand", k)] and not ok[(sc, k)] for k in keys)
        cmp = "" if sc == "hand" else f"{won} / {lost} | {mcnemar(won, lost):.2g}"
        print(f"| {sc} | " + " | ".join(f"{rate(sc, k):.0f}" for k in kinds) +
              f" | **{rate(sc):.1f}** | {cmp or '|'} |")
    row = []
    for k in kinds + [None]:
        v = [rate(sc, k) for sc in learned]
        row.append(f"{statistics.mean(v):.0f} ± {statistics.stdev(v):.0f}" if k else
                   f"**{statistics.mean(v):.1f} ± {statistics.stdev(v):.1f}**")
    won = statistics.mean(sum(ok[(sc, k)] and not ok[("hand", k)] for k in keys) for sc in learned)
    lost = statistics.mean(sum(ok[("hand", k)] and not ok[(sc, k)] for k in keys) for sc in learned)
    print(f"| learned, mean ± sd over {len(learned)} seeds | " + " | ".join(row) +
          f" | {won:.1f} / {lost:.1f} | {mcnemar(round(won), round(lost)):.2g} |")
    overall = {s: rate(f"learned-s{s}") for s in a.seeds}
    print(f"\nspread (best - worst): {max(overall.values()) - min(overall.values()):.1f} points; "
          f"learned mean - hand: {statistics.mean(overall.values()) - rate('hand'):+.1f} points")
    if a.choose:
        ranked = sorted(a.seeds, key=lambda s: (overall[s], s))
        print(f"median seed (the shipping rule): {ranked[(len(ranked) - 1) // 2]}")


if __name__ == "__main__":
    main()
