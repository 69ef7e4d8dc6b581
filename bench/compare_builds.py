"""Two builds' step benchmarks, run alternately in one sitting, with ratios.

    .venv/bin/python bench/compare_builds.py OLD/triax_bench NEW/triax_bench \
        [--filter '^DenseStep/5000/[12]/'] [--rounds 5] [--workdir bench_run]

Each round runs OLD then NEW (the order swaps every round, so a drift of the
machine's speed over the sitting does not favour either) with the same filter
in the same working directory, where both read the same cached packings
(bench_packing_*.h5: prepare them once before, e.g. by a first run of either
binary). Printed per benchmark: each round's time per step of both and their
ratio OLD / NEW (above 1: NEW is faster), then the median ratio over the
rounds. Only ratios within a round count on a machine whose speed varies
(another job, the host's memory bandwidth): compare the rounds' spread
before trusting the median. Wall-clock: run it on a quiet machine."""

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path


def run_bench(binary, bench_filter, workdir, min_time):
    cmd = [str(Path(binary).resolve()), f"--benchmark_filter={bench_filter}", "--benchmark_format=json"]
    if min_time is not None:
        cmd.append(f"--benchmark_min_time={min_time}")
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"compare_builds: {binary} failed:\n{r.stderr}")
    out = json.loads(r.stdout)
    # Per benchmark name: microseconds per step (real time; the benches use it).
    return {b["name"]: b["real_time"] for b in out["benchmarks"] if b.get("run_type", "iteration") == "iteration"}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("old", help="the build before: its triax_bench")
    p.add_argument("new", help="the build after: its triax_bench")
    p.add_argument("--filter", default="^DenseStep/5000/[12]/", help="Google Benchmark filter (both binaries)")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--workdir", default=".", help="where the cached packings are (and get written)")
    p.add_argument("--min-time", default=None, help="passed as --benchmark_min_time (a bench's own MinTime wins)")
    a = p.parse_args(argv)
    Path(a.workdir).mkdir(parents=True, exist_ok=True)

    ratios = {}
    for k in range(a.rounds):
        order = [("old", a.old), ("new", a.new)]
        if k % 2:
            order.reverse()
        times = {label: run_bench(binary, a.filter, a.workdir, a.min_time) for label, binary in order}
        for name, t_old in times["old"].items():
            t_new = times["new"].get(name)
            if t_new is None:
                continue
            ratios.setdefault(name, []).append(t_old / t_new)
            print(f"round {k + 1} {name}: old {t_old:.1f} us, new {t_new:.1f} us, old/new {t_old / t_new:.3f}")
        sys.stdout.flush()
    print()
    for name, r in ratios.items():
        print(f"{name}: median old/new {statistics.median(r):.3f} (rounds: {', '.join(f'{x:.3f}' for x in r)})")


if __name__ == "__main__":
    main()
