"""`gridnav reproduce --out DIR [--quick] [--jobs N]`: every table of both papers, ours beside the paper's."""

from __future__ import annotations


def _run(args) -> int:
    from ..reproduce import run

    if args.jobs is not None and args.jobs < 1:
        raise ValueError(f"--jobs must be >= 1, got {args.jobs}")
    path = run(args.out, quick=args.quick, jobs=args.jobs, only=args.only)
    print(f"wrote {path}")
    return 0


def register(sub) -> None:
    p = sub.add_parser("reproduce", help="run the papers' experiments and write REPORT.md, CSVs and figures")
    p.add_argument("--out", default="results", help="output folder (default: results)")
    p.add_argument("--quick", action="store_true", help="reduced run (under a minute on 2 cores)")
    p.add_argument("--jobs", type=int, default=None, help="worker processes (default: all cores; 1 = in-process)")
    p.add_argument("--only", nargs="+", default=None, metavar="NAME", help="run only these experiments")
    p.set_defaults(func=_run)
