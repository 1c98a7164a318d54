#!/usr/bin/env python3
"""Run one set of cases with two hstdyn binaries and compare every output.

A refactoring of the engine must leave its outputs as they were: run ids without exception, time
series and summaries byte for byte apart from timings. This runs both binaries on the same data
(the scenarios and vehicles of DATA, by default this checkout's `data/`) in two scratch trees and
reports each file that differs, with the largest relative difference of its numbers.

    scripts/compare_builds.py OLD/apps/hstdyn NEW/apps/hstdyn [--data DIR] [--keep DIR] [--quick]

Exit 0 when every output is identical (timings excluded), 1 otherwise.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# The cases: a name, then the command's arguments after the binary. {data} is the data folder and
# {out} the case's own output path. Each runs once per binary; its stdout is compared as well.
V2D = "{data}/scenarios/default.yaml"
F3D = "{data}/scenarios/crh380a_full3d.yaml"
CASES = [
    ("v2d_outer", ["run", V2D, "--out", "{out}"]),
    ("v2d_healthy", ["run", V2D, "--set", "fault.type=none", "--out", "{out}"]),
    ("v2d_inner_hertz", ["run", V2D, "--set", "bearing.model=hertz-roller", "--set", "fault.type=inner",
                         "--set", "duration_s=1", "--out", "{out}"]),
    ("v2d_roller_npy", ["run", V2D, "--set", "bearing.model=hertz-roller", "--set", "fault.type=roller",
                        "--set", "bearing.jitter_percent=5", "--set", "output.format=npy",
                        "--set", "duration_s=1", "--out", "{out}"]),
    ("v2d_comfort", ["run", V2D, "--set", "fault.type=none", "--set", "duration_s=6",
                     "--set", "output.sample_rate_hz=2500", "--set", "output.channels=all",
                     "--set", "comfort.floor_height_m=1.2", "--out", "{out}"]),
    ("f3d_outer", ["run", F3D, "--set", "duration_s=1", "--out", "{out}"]),
    ("f3d_healthy_all", ["run", F3D, "--set", "fault.type=none", "--set", "duration_s=1",
                         "--set", "output.channels=all", "--out", "{out}"]),
    ("f3d_curve_hertz", ["run", F3D, "--set", "curve.radius_m=7000", "--set", "curve.cant_mm=150",
                         "--set", "bearing.model=hertz-roller", "--set", "fault.type=inner",
                         "--set", "duration_s=1", "--out", "{out}"]),
    ("f3d_comfort", ["run", F3D, "--set", "fault.type=none", "--set", "duration_s=6",
                     "--set", "output.sample_rate_hz=2500", "--set", "comfort.floor_height_m=1.2",
                     "--out", "{out}"]),
    ("info_v2d", ["info", V2D]),
    ("info_f3d", ["info", F3D]),
    ("keys", ["keys"]),
    ("stability", ["stability", F3D, "--speeds", "200:500:100"]),
    ("contact", ["contact", F3D, "--no-plots", "--out", "{out}"]),
    ("track", ["track", F3D, "--out", "{out}.csv"]),
]
QUICK = {"v2d_outer", "v2d_healthy", "f3d_outer", "info_v2d", "keys"}

# Wall-clock figures: summary.json's timing section and the contact tables' build time, the run's
# printed wall time, and the marker's byte count of a summary.json (its timings change its length).
TIMING = re.compile(r'"(wall_s|real_time_factor|comfort_s|build_s)": *[-0-9.e+]+')
PRINTED = re.compile(r"wall [0-9.]+ s, real-time factor [0-9.]+|built in [0-9.]+ s")
MARKER = re.compile(rb"^[0-9]+ summary.json$", re.M)


def sweep_cases(data):
    """Every sweep file of data/sweeps as `--list` (its run ids and parameters)."""
    for f in sorted((data / "sweeps").glob("*.yaml")):
        yield ("sweep_list_" + f.stem, ["sweep", str(f), "--list"])


def run_case(binary, args, out):
    argv = [str(binary)] + [a.format(data=DATA, out=out) for a in args]
    p = subprocess.run(argv, capture_output=True, text=True)
    text = p.stdout.replace(str(out), "{out}")
    return p.returncode, PRINTED.sub("T", TIMING.sub(r'"\1": T', text))


def files_of(path):
    p = Path(path)
    if p.is_dir():
        return {str(f.relative_to(p)): f for f in sorted(p.rglob("*")) if f.is_file()}
    for q in (p, Path(str(p) + ".csv")):
        if q.is_file():
            return {q.name: q}
    return {}


def normalised(f):
    b = f.read_bytes()
    if f.suffix == ".json":
        return TIMING.sub(r'"\1": T', b.decode()).encode()
    if f.name == ".hstdyn-output":
        return MARKER.sub(b"N summary.json", b)
    return b


NUM = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def largest_difference(a, b):
    xs, ys = NUM.findall(a), NUM.findall(b)
    if len(xs) != len(ys):
        return f"{len(xs)} numbers against {len(ys)}"
    worst = 0.0
    for x, y in zip(xs, ys):
        x, y = float(x), float(y)
        if x != y:
            worst = max(worst, abs(x - y) / max(abs(x), abs(y), 1e-300))
    return f"largest relative difference {worst:.3g}"


def main():
    global DATA
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--data", default=str(ROOT / "data"))
    ap.add_argument("--keep", help="keep the two output trees here")
    ap.add_argument("--quick", action="store_true", help="a few short cases only")
    a = ap.parse_args()
    DATA = Path(a.data).resolve()
    cases = [c for c in CASES if not a.quick or c[0] in QUICK]
    if not a.quick:
        cases += list(sweep_cases(DATA))
    base = Path(a.keep) if a.keep else Path(tempfile.mkdtemp(prefix="hstdyn-compare-"))
    differ = 0
    for name, args in cases:
        results = []
        for side, binary in (("old", a.old), ("new", a.new)):
            out = base / side / name
            out.parent.mkdir(parents=True, exist_ok=True)
            rc, stdout = run_case(Path(binary).resolve(), args, out)
            results.append((rc, stdout, files_of(out)))
        (rc0, so0, f0), (rc1, so1, f1) = results
        problems = []
        if rc0 != rc1:
            problems.append(f"exit {rc0} against {rc1}")
        if so0 != so1:
            problems.append("stdout: " + largest_difference(so0.encode(), so1.encode()))
        if set(f0) != set(f1):
            problems.append(f"files {sorted(set(f0) ^ set(f1))} on one side only")
        for k in sorted(set(f0) & set(f1)):
            x, y = normalised(f0[k]), normalised(f1[k])
            if x != y:
                problems.append(f"{k}: " + largest_difference(x, y))
        print(f"{'same' if not problems else 'DIFFERS'}  {name}" + "".join("\n    " + p for p in problems))
        differ += bool(problems)
    if not a.keep:
        shutil.rmtree(base)
    print(f"{len(cases) - differ} of {len(cases)} cases identical")
    return 1 if differ else 0


DATA = ROOT / "data"
if __name__ == "__main__":
    sys.exit(main())
