"""Where work items run: the local process pool behind ``gridnav reproduce`` (and the sweeps).

``run_items(work, jobs)`` runs ``(function, item)`` pairs and returns their results in input order, with a
progress bar (:class:`Progress`) that stays quiet when stderr is not a terminal.
"""

from __future__ import annotations

import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple


class Progress:
    """A minimal progress bar on stderr; silent when stderr is not a terminal."""

    def __init__(self, total: int, label: str, enabled: Optional[bool] = None):
        self.total, self.done, self.label = total, 0, label
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.t0 = time.perf_counter()

    def update(self, n: int = 1) -> None:
        self.done += n
        if not self.enabled:
            return
        frac = self.done / max(self.total, 1)
        bar = "#" * int(30 * frac)
        el = time.perf_counter() - self.t0
        sys.stderr.write(f"\r{self.label} [{bar:<30}] {self.done}/{self.total} {el:5.1f}s")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()


def _call(fn: Callable[[Any], Dict[str, Any]], item: Any) -> Dict[str, Any]:
    return fn(item)


def run_items(work: Sequence[Tuple[Callable[[Any], Dict[str, Any]], Any]], jobs: int,
              progress: Optional[bool] = None, label: str = "work") -> List[Dict[str, Any]]:
    """Runs (function, item) pairs; returns results in input order. jobs=1 runs in-process, otherwise a
    local process pool of `jobs` workers (functions and items must pickle)."""
    bar = Progress(len(work), label, progress)
    results: List[Optional[Dict[str, Any]]] = [None] * len(work)
    try:
        if jobs <= 1:
            for i, (fn, item) in enumerate(work):
                results[i] = fn(item)
                bar.update()
        else:
            with ProcessPoolExecutor(max_workers=jobs) as ex:
                futs = {ex.submit(_call, fn, item): i for i, (fn, item) in enumerate(work)}
                for f in as_completed(futs):
                    results[futs[f]] = f.result()
                    bar.update()
    finally:
        bar.close()
    return results  # type: ignore[return-value]
