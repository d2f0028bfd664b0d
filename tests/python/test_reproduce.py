import csv
import re
import subprocess
import sys

import pytest


def _tables(md):
    """Markdown tables of the report: list of (header, rows)."""
    out, cur = [], None
    for line in md.splitlines():
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if cur is None:
                cur = (cells, [])
            elif not set("".join(cells)) <= set("-"):
                cur[1].append(cells)
        elif cur is not None:
            out.append(cur)
            cur = None
    if cur is not None:
        out.append(cur)
    return out


def _num(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("rep")
    r = subprocess.run([sys.executable, "-m", "gridnav", "reproduce", "--out", str(out), "--quick", "--jobs", "2"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # no progress bar when stderr is not a terminal
    return out


def test_report_tables_numeric(quick_report):
    md = (quick_report / "REPORT.md").read_text()
    tables = _tables(md)
    assert len(tables) >= 2
    for header, rows in tables:
        ours = [r for r in rows if r[0] == "ours"]
        paper = [r for r in rows if r[0] == "paper"]
        assert ours
        if "scenario" not in header:  # the paper has no table for the dynamic scenes (only a figure)
            assert paper
        if "success_pct" not in header:  # the improved-A* table: every measured cell is a number
            text = {"source", "algorithm", "maps_set"}
            for r in ours:
                for h, c in zip(header, r):
                    if h not in text and not (h.startswith("opt_") and "Traditional" in r[header.index("algorithm")]):
                        assert _num(c), (h, r)
            continue
        succ = header.index("success_pct")
        for r in ours:
            assert _num(r[succ])
            numeric = [c for h, c in zip(header, r) if h not in ("source", "algorithm", "scenario")]
            if float(r[succ]) > 0:
                assert all(_num(c) for c in numeric), r
    for fig in re.findall(r"\]\(([^)]+\.png)\)", md):
        assert (quick_report / fig).stat().st_size > 1000


def test_csvs_parse(quick_report):
    files = sorted(quick_report.glob("*.csv"))
    assert {f.stem for f in files} >= {"dwa_static", "dwa_density", "dwa_dynamic", "improved_astar_table"}
    for f in files:
        rows = list(csv.DictReader(f.open()))
        assert {r["source"] for r in rows} == ({"ours"} if f.stem == "dwa_dynamic" else {"ours", "paper"})
        for r in rows:
            if r["source"] == "ours":
                if "success_pct" not in r:
                    float(r["searched_nodes"])
                    continue
                float(r["success_pct"])
                if "length_m" in r and float(r["success_pct"]) > 0:
                    assert float(r["length_m"]) > 25.0  # longer than the straight line (25.46 m)


def test_in_process_matches(tmp_path):
    from gridnav.reproduce import run

    p = run(tmp_path, quick=True, jobs=1, only=["dwa_static"], progress=False)
    rows = list(csv.DictReader((tmp_path / "dwa_static.csv").open()))
    hho = [r for r in rows if r["source"] == "ours" and r["algorithm"].startswith("HHO")][0]
    assert float(hho["success_pct"]) == 100.0 and p.exists()


def test_unknown_experiment(tmp_path):
    from gridnav.reproduce import run

    with pytest.raises(ValueError, match="nope"):
        run(tmp_path, quick=True, jobs=1, only=["nope"])


def test_density_map_has_path_and_density():
    import gridnav
    from gridnav.experiments.density_maps import density_map

    g, seed, draws = density_map(0.3, 0)
    g2, seed2, _ = density_map(0.3, 0)
    assert seed == seed2 and g == g2
    assert gridnav.AStar().plan(g, (1, 19), (19, 1)).found
    assert 0.15 < g.count(1) / 400 < 0.45


def test_progress_bar_when_enabled(capsys):
    from gridnav.runner import Progress

    bar = Progress(2, "work", enabled=True)
    bar.update()
    bar.update()
    bar.close()
    err = capsys.readouterr().err
    assert "2/2" in err and err.endswith("\n")
    quiet = Progress(2, "work", enabled=False)
    quiet.update()
    quiet.close()
    assert capsys.readouterr().err == ""
