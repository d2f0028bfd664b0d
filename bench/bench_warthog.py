#!/usr/bin/env python3
"""gridnav A* and ShortestPathLab's warthog A* on the same MovingAI queries, in one C++ process.

warthog is not a Python package and is never vendored into gridnav: bring your own checkout of
warthog-core (https://github.com/ShortestPathLab/warthog-core) and point --warthog-src at it. The script
builds warthog's core library into build/warthog (CMake, Release), compiles bench/warthog_compare.cpp
against it and gridnav's core sources (-O3, portable flags, like the Release wheel), runs it on the
same deterministic query sample as bench/bench_astar.py and writes the section
"Grid A* vs warthog (same problem)" of bench/RESULTS.md (use --no-write to only print).

    .venv/bin/python bench/bench_warthog.py --warthog-src ../warthog-core [--per-map 40] [--repeat 5]

Both planners solve the same problem: 8 neighbours, no corner cutting, straight 1, diagonal sqrt(2), octile
heuristic, ties on f to the larger g. Each query is timed with the same steady_clock around the planner's
query call (gridnav AStarPlanner::plan with a reused result; warthog unidirectional_search::get_path),
interleaved, order alternating between repetitions; per query the median, then the median over queries.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Dict, List, Optional

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
from _results import write_section  # noqa: E402

from bench_astar import MAPS as BENCH_ASTAR_MAPS, sample  # noqa: E402  (the same maps and query sample)
from gridnav.maps import load_scenarios  # noqa: E402

MAPS = BENCH_ASTAR_MAPS + ["dao/arena"]
SECTION = "Grid A* vs warthog (same problem)"


def run(cmd: List[str], **kw) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, check=True, text=True, **kw)


def build(src: Path, build_dir: Path, cxx: str) -> Path:
    """Builds warthog-core (its own CMake, Release) and the comparison driver; returns the driver's path."""
    if not (src / "include" / "warthog" / "search" / "unidirectional_search.h").is_file():
        raise SystemExit(f"--warthog-src {src}: not a warthog-core checkout (include/warthog/search/ missing)")
    wb = build_dir / "warthog"
    run(["cmake", "-S", str(src), "-B", str(wb), "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_CXX_COMPILER={cxx}"],
        stdout=subprocess.DEVNULL)
    run(["cmake", "--build", str(wb), "--target", "warthog_core", "-j", str(os.cpu_count() or 2)],
        stdout=subprocess.DEVNULL)
    lib = wb / "libwarthog_core.a"
    if not lib.is_file():
        raise SystemExit(f"warthog build did not produce {lib}")
    exe = build_dir / "warthog_compare"
    core = sorted(str(p) for p in (ROOT / "cpp" / "core").glob("*.cpp"))
    run([cxx, "-O3", "-DNDEBUG", "-std=c++20", f"-I{ROOT / 'include'}", f"-I{src / 'include'}",
         f"-I{wb / 'include'}", *core, str(ROOT / "bench" / "warthog_compare.cpp"), str(lib), "-o", str(exe)])
    return exe


def bench_map(exe: Path, name: str, per_map: int, repeat: int) -> Dict:
    scen = ROOT / "maps" / "movingai" / f"{name}.map.scen"
    tol = {}
    for i, s in enumerate(sample(load_scenarios(str(scen)), per_map)):
        tol[i] = s
    out = run([str(exe), str(scen), str(per_map), str(repeat)], stdout=subprocess.PIPE).stdout
    rows = [line.split("\t") for line in out.strip().splitlines()]
    if len(rows) != len(tol):
        raise SystemExit(f"{name}: driver returned {len(rows)} queries, expected {len(tol)}")
    mism_g = mism_w = 0
    eg: List[int] = []
    ew: List[int] = []
    tg: List[float] = []
    tw: List[float] = []
    max_err_w = 0.0
    for r in rows:
        i = int(r[0])
        s = tol[i]
        cg, cw = float(r[2]), float(r[3])
        if abs(float(r[1]) - s.optimal_length) > 1e-6:
            raise SystemExit(f"{name}: driver and gridnav.load_scenarios disagree on query {i}")
        mism_g += abs(cg - s.optimal_length) > s.tolerance
        # warthog's float sqrt(2) (1.41421354) makes its costs low by up to 2.4e-8 per diagonal: allowed.
        mism_w += abs(cw - s.optimal_length) > s.tolerance + 2.5e-8 * s.optimal_length
        max_err_w = max(max_err_w, abs(cw - s.optimal_length))
        eg.append(int(r[4]))
        ew.append(int(r[5]))
        tg.append(float(r[6]) * 1e-6)
        tw.append(float(r[7]) * 1e-6)
    return {
        "map": name.split("/")[-1], "queries": len(rows), "mism_g": mism_g, "mism_w": mism_w,
        "max_err_w": max_err_w, "exp_g": sum(eg), "exp_w": sum(ew),
        "same_exp": sum(a == b for a, b in zip(eg, ew)),
        "med_g": statistics.median(tg), "med_w": statistics.median(tw),
        "mexp_g": sum(eg) / sum(tg) / 1e3, "mexp_w": sum(ew) / sum(tw) / 1e3,
    }


def render(rows: List[Dict], args, info: str, src: Path) -> str:
    commit = ""
    try:
        commit = run(["git", "-C", str(src), "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                     stderr=subprocess.DEVNULL).stdout.strip()
    except (subprocess.CalledProcessError, FileNotFoundError):
        pass
    lines = [
        info,
        "",
        f"Command: `.venv/bin/python bench/bench_warthog.py --warthog-src WARTHOG_CORE --per-map {args.per_map} "
        f"--repeat {args.repeat}` (warthog-core {commit or 'checkout'}, built beside the project in build/warthog "
        "by its own CMake in Release; never committed). One C++ process (bench/warthog_compare.cpp) runs both on "
        "the same sample of queries as the section above, interleaved, the order alternating between "
        "repetitions; each query is timed with the same steady_clock around the planner's call; per query the "
        "median over repetitions, then the median over queries. Mexp/s = total expansions / total time.",
        "",
        "The same problem for both: 8 neighbours, no corner cutting, octile heuristic, ties on f to the larger g. "
        "warthog's sqrt(2) is the float 0x1.6a09e6p0 = 1.41421354 (its costs are exact sums, so its ties are "
        "exact, but its path costs are low by 2.4e-8 per diagonal: `w max err` is its largest |cost - file|, "
        "and `warthog mism` allows 2.5e-8 per unit of length on top of the file's tolerance); gridnav's search uses sqrt(2) rounded up to a multiple of 2^-k (exact ties "
        "too, docs/performance.md) and reports the cost with the exact sqrt(2). `same exp` = queries where both "
        "expanded exactly as many nodes. ratio = warthog median / gridnav median (> 1: gridnav faster).",
        "",
        "| map | queries | gridnav mism | warthog mism | w max err | gridnav exp | warthog exp | same exp | "
        "gridnav ms | warthog ms | ratio | gridnav Mexp/s | warthog Mexp/s |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['map']} | {r['queries']} | {r['mism_g']} | {r['mism_w']} | {r['max_err_w']:.1e} | {r['exp_g']} | "
            f"{r['exp_w']} | {r['same_exp']} | {r['med_g']:.3f} | {r['med_w']:.3f} | "
            f"{r['med_w'] / r['med_g']:.2f} | {r['mexp_g']:.2f} | {r['mexp_w']:.2f} |")
    return "\n".join(lines)


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--warthog-src", type=Path, required=True, help="a warthog-core checkout")
    ap.add_argument("--per-map", type=int, default=40, help="scenarios sampled per map")
    ap.add_argument("--repeat", type=int, default=5, help="interleaved repetitions per query")
    ap.add_argument("--maps", nargs="*", default=MAPS, help="maps under maps/movingai (without .map)")
    ap.add_argument("--build-dir", type=Path, default=ROOT / "build", help="where warthog and the driver go")
    ap.add_argument("--cxx", default=os.environ.get("CXX", "g++"), help="C++ compiler (C++20)")
    ap.add_argument("--no-write", action="store_true", help="print only, do not write bench/RESULTS.md")
    args = ap.parse_args(argv)
    if args.per_map <= 0 or args.repeat <= 0:
        ap.error(f"--per-map and --repeat must be positive, got {args.per_map} and {args.repeat}")
    if shutil.which(args.cxx) is None:
        ap.error(f"--cxx {args.cxx!r}: compiler not found")
    exe = build(args.warthog_src.resolve(), args.build_dir.resolve(), args.cxx)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    info = (f"Machine: nproc {os.cpu_count()}, CPU {cpu}, {args.cxx}, load average at start {load:.2f} "
            "(shared machine: absolute times are noisy, ratios less so).")
    rows = []
    for name in args.maps:
        rows.append(bench_map(exe, name, args.per_map, args.repeat))
        print(f"{rows[-1]['map']}: gridnav {rows[-1]['med_g']:.3f} ms, warthog {rows[-1]['med_w']:.3f} ms", flush=True)
    text = render(rows, args, info, args.warthog_src.resolve())
    print(text)
    if not args.no_write:
        write_section(SECTION, text)
    bad = sum(r["mism_g"] for r in rows)
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
