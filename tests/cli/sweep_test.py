#!/usr/bin/env python3
"""End-to-end tests of `hstdyn sweep`, checked independently of the engine.

Usage: sweep_test.py HSTDYN SOURCE_DIR CASE

Run lists are rebuilt here from the sweep file's definition (product order, zip pairing, Latin
hypercube strata, SplitMix64 seeds), run ids from hashlib's SHA-256 of the canonical JSON of each run's
scenario.yaml, each run's labels and bearing lines from the sweep file's grid and the vehicle's bearing
geometry, and summary.csv's features from the run's own time series with NumPy.
"""

import hashlib
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np
import yaml

import cli_test as base
from sweep_compare import strip_timing
from cli_test import DEFAULT, HSTDYN, MARKER, check, listing, snapshot

M64 = (1 << 64) - 1


def splitmix64(x):
    x = (x + 0x9E3779B97F4A7C15) & M64
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & M64
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & M64
    return x ^ (x >> 31)


def hstdyn(args, cwd, timeout=300):
    try:
        return subprocess.run([HSTDYN] + args, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        check(False, "timed out: hstdyn %s" % " ".join(args))
        return subprocess.CompletedProcess(args, -1, "", "")


def ok(args, cwd, what, codes=(0,)):
    r = hstdyn(args, cwd)
    check(r.returncode in codes, "%s: exit %d (%s): %s" % (what, r.returncode, " ".join(args), r.stderr[-1500:]))
    return r


def sweep_file(tmp, name, body):
    p = os.path.join(tmp, name)
    with open(p, "w") as f:
        f.write("scenario: %s\n" % DEFAULT + body)
    return p


def expected_labels(params):
    """A run's labels from its parameters in the sweep file, over default.yaml and its vehicle file: the
    bearing's lines from the bearing's geometry, the speed and the wheel radius
    (cli_test.bearing_frequencies), the axle load from the bodies' masses; nothing read from what the
    engine wrote."""
    with open(DEFAULT) as f:
        sc = yaml.safe_load(f)
    v = base.vehicle_values()
    speed = params.get("speed_kmh", sc["speed_kmh"])
    fault = params.get("fault.type", sc["fault"]["type"])
    healthy = fault == "none"
    lines = base.bearing_frequencies(v, speed)
    lines["two_bsf"] = 2 * lines["bsf"]
    masses = [v[b]["mass_kg"] for b in ("carbody", "bogie", "wheelset", "axlebox")]
    return {"fault_type": fault, "fault_width_mm": 0 if healthy else sc["fault"]["width_mm"],
            "fault_bearing": 0 if healthy else sc["fault"]["bearing"],
            "fault_angle_deg": {"outer": sc["fault"]["position_deg"], "inner": sc["fault"]["phase_deg"]}.get(fault),
            "speed_kmh": speed, "axle_load_kg": (masses[0] + 2 * masses[1] + 4 * masses[2] + 8 * masses[3]) / 4,
            "lines_hz": lines}


def check_labels(got, want, what):
    """The manifest's labels against expected_labels(): the lines to rounding, the rest exactly."""
    lines_ok = sorted(got["lines_hz"]) == sorted(want["lines_hz"]) and all(
        base.rel_close(got["lines_hz"][k], x, 1e-12) for k, x in want["lines_hz"].items())
    rest = {k: x for k, x in got.items() if k != "lines_hz"}
    check(lines_ok and rest == {k: x for k, x in want.items() if k != "lines_hz"},
          "%s: labels %s, expected %s" % (what, got, want))


SHORT = "set: {duration_s: 0.2, track.runin_m: 10, bearing.model: paper}\n"


def listed(path, cwd, extra=()):
    r = ok(["sweep", path, "--list"] + list(extra), cwd, "--list")
    runs = []
    for line in r.stdout.splitlines():
        parts = line.split(" ")
        params = {}
        for p in parts[2:]:
            k, _, v = p.partition("=")
            params[k] = json.loads(v)
        runs.append((int(parts[0]), parts[1], params))
    return runs


def canonical_id(scenario_yaml):
    """The run id from a run's scenario.yaml: sorted keys, output.*, limits.* and paths left out, and
    curve.* on straight track, roughness.* without roughness, track.model and track_structure.* on
    a rigid track."""
    with open(scenario_yaml) as f:
        s = yaml.safe_load(f)
    s.pop("output")
    s.pop("limits")
    if s["curve"]["radius_m"] == "none":
        s.pop("curve")
    if s["roughness"]["rail"] == "none" and s["roughness"]["wheel"] == "none":  # smooth rails and wheels
        s.pop("roughness")
    if s["track"]["model"] == "rigid":  # the track's structure says nothing on a rigid track
        s["track"].pop("model")
        s.pop("track_structure")
    s["vehicle"].pop("file")
    s["track"].pop("file")
    if s["model"] == "vertical2d":  # not read by the vertical model
        s.pop("contact")
        s.pop("lock")
    text = json.dumps(s, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


# ------------------------------------------------------------------------------------------------


def case_run_list(tmp):
    p = sweep_file(tmp, "list.yaml", SHORT + """seed: 7
parts:
  - grid: {speed_kmh: [200, 300], fault.type: [outer, inner, roller]}
  - zip: {fault.width_mm: [1, 2, 3], fault.position_deg: [0, 5, 10]}
    set: {fault.type: outer}
  - random:
      count: 10
      axes:
        fault.width_mm: {uniform: [1, 5]}
        speed_kmh: {log-uniform: [100, 400]}
        fault.type: {choice: [outer, inner]}
""")
    runs = listed(p, tmp)
    check(len(runs) == 6 + 3 + 10, "run list: %d runs, expected 19" % len(runs))
    check([r[0] for r in runs] == list(range(len(runs))), "run list: indices are not 0..n-1")
    grid = [(r[2]["speed_kmh"], r[2]["fault.type"]) for r in runs[:6]]
    check(grid == [(200, "outer"), (200, "inner"), (200, "roller"), (300, "outer"), (300, "inner"), (300, "roller")],
          "grid: not the product with the first axis slowest: %s" % grid)
    zipped = [(r[2]["fault.width_mm"], r[2]["fault.position_deg"]) for r in runs[6:9]]
    check(zipped == [(1, 0), (2, 5), (3, 10)], "zip: values not varied together: %s" % zipped)
    draws = runs[9:]
    w = sorted(r[2]["fault.width_mm"] for r in draws)
    v = sorted(r[2]["speed_kmh"] for r in draws)
    # Latin hypercube: each of the 10 equal strata holds exactly one draw (in log space for speed).
    check(sorted(int((x - 1) / 0.4) for x in w) == list(range(10)), "LHS uniform: strata not filled once: %s" % w)
    q = [(math.log(x) - math.log(100)) / (math.log(400) - math.log(100)) for x in v]
    check(sorted(min(9, int(10 * x)) for x in q) == list(range(10)), "LHS log-uniform: strata not filled once: %s" % v)
    types = [r[2]["fault.type"] for r in draws]
    check(sorted(types) == ["inner"] * 5 + ["outer"] * 5, "LHS choice: not 5 of each: %s" % types)
    check(listed(p, tmp) == runs, "the run list is not the same twice")
    # The runs are made on -j threads and listed in index order: the same list.
    check(listed(p, tmp, ["-j", "3"]) == runs, "the run list made on 3 threads differs")
    ids = [r[1] for r in runs]
    check(len(set(ids)) == len(ids) and all(re.fullmatch("[0-9a-f]{16}", i) for i in ids),
          "run ids are not 16 distinct hex digits")
    # Shards partition the list: run i is in shard i mod N.
    for n in (1, 3, 4):
        got = sorted(r for k in range(n) for r in listed(p, tmp, ["--shard", "%d/%d" % (k, n)]))
        check(got == runs, "--shard ?/%d does not partition the run list" % n)
        k = n - 1
        check([r[0] for r in listed(p, tmp, ["--shard", "%d/%d" % (k, n)])] ==
              [i for i in range(len(runs)) if i % n == k], "--shard %d/%d: not the runs i mod %d" % (k, n, n))

    # Seeds: the sweep's seed for every run by default; per run, SplitMix64 of seed + index + 1;
    # a track.seed axis wins.
    p2 = sweep_file(tmp, "seeds.yaml", SHORT + "seed: 11\ntrack_seeds: per-run\ngrid: {speed_kmh: [200, 250, 300]}\n")
    seeds = [r[2]["track.seed"] for r in listed(p2, tmp)]
    check(seeds == [splitmix64(11 + i + 1) for i in range(3)], "per-run seeds: %s" % seeds)
    p3 = sweep_file(tmp, "axis_seed.yaml", SHORT + "seed: 11\ntrack_seeds: per-run\ngrid: {track.seed: [5, 6]}\n")
    check([r[2]["track.seed"] for r in listed(p3, tmp)] == [5, 6], "a track.seed axis does not win")


def case_run_id(tmp):
    """Ids from hashlib over each run's own scenario.yaml; the same from another directory."""
    body = SHORT + "grid: {speed_kmh: [250, 300.5], fault.type: [outer, inner]}\n"
    p = sweep_file(tmp, "ids.yaml", body)
    out = os.path.join(tmp, "out")
    ok(["sweep", p, "--out", out, "-j", "2"], tmp, "sweep")
    runs = listed(p, tmp)
    for i, rid, _ in runs:
        d = os.path.join(out, "runs", rid)
        if check(os.path.isdir(d), "run %d: no directory runs/%s" % (i, rid)):
            check(canonical_id(os.path.join(d, "scenario.yaml")) == rid,
                  "run %d: id %s is not the SHA-256 of its canonical scenario" % (i, rid))
    # Output keys do not enter the id; any other key does.
    p2 = sweep_file(tmp, "ids2.yaml", body.replace("set: {", "set: {output.sample_rate_hz: 5000, "))
    check([r[1] for r in listed(p2, tmp)] == [r[1] for r in runs], "output.* changed the run ids")
    p3 = sweep_file(tmp, "ids3.yaml", body.replace("set: {", "set: {vehicle.carbody.mass_kg: 40001, "))
    check(not set(r[1] for r in listed(p3, tmp)) & set(r[1] for r in runs), "a vehicle value did not change the ids")
    # The contact section, which no model reads yet, leaves the ids as they were (docs/contact.md).
    p5 = sweep_file(tmp, "ids5.yaml", body.replace("set: {", "set: {contact.friction: 0.4, contact.gauge_mm: 1437, "))
    check([r[1] for r in listed(p5, tmp)] == [r[1] for r in runs], "a contact key changed the run ids")
    # Another directory, other absolute paths: the same ids.
    other = os.path.join(tmp, "elsewhere")
    shutil.copytree(os.path.join(base.SOURCE, "data"), os.path.join(other, "data"))
    p4 = os.path.join(other, "ids.yaml")
    with open(p4, "w") as f:
        f.write("scenario: data/scenarios/default.yaml\n" + body)
    check([r[1] for r in listed(p4, other)] == [r[1] for r in runs], "the ids depend on where the files are")


def case_curves(tmp):
    """Runs on different curves get their own tracks: in a canted curve the vertical model's wheels
    carry the weight's share normal to the rails plus the centripetal acceleration's,
    g cos(phi) + V^2/R sin(phi), against g on straight track (docs/track.md)."""
    body = ("set: {duration_s: 0.5, track.runin_m: 10, bearing.model: linear, fault.type: none, speed_kmh: 300, "
            "curve.cant_mm: 200}\ngrid: {curve.radius_m: [none, 3000]}\n")
    p = sweep_file(tmp, "curves.yaml", body)
    out = os.path.join(tmp, "out")
    ok(["sweep", p, "--out", out, "-j", "2"], tmp, "sweep")
    runs = listed(p, tmp)
    means = []
    for _, rid, _ in runs:
        with open(os.path.join(out, "runs", rid, "summary.json")) as f:
            means.append(json.load(f)["channels"]["wheel1_fn"]["mean"])
    V, R, g, phi = 300 / 3.6, 3000.0, 9.81, math.asin(0.2 / 1.5)
    want = math.cos(phi) + V * V / (g * R) * math.sin(phi)
    if check(len(means) == 2, "two runs expected, got %d" % len(means)):
        check(abs(means[1] / means[0] / want - 1) < 0.005,
              "curve/straight wheel load %.5f, expected %.5f" % (means[1] / means[0], want))


def envelope_avg(x, fs, lo, hi, seg):
    parts = [base.envelope(x[i:i + seg], fs, lo, hi) for i in range(0, len(x) - seg + 1, seg // 2)]
    spec = np.mean(parts, axis=0)
    return np.arange(len(spec)) * fs / seg, spec


def case_outputs(tmp):
    p = sweep_file(tmp, "out.yaml", """set: {duration_s: 0.5, track.runin_m: 10}
summary: {channels: [axlebox1_az, bearing1_fz], envelope_band_hz: [400, 2000], segment_s: 0.2, search_percent: 2}
parts:
  - grid: {fault.type: [outer, roller]}
    set: {bearing.model: paper}
  - set: {fault.type: inner, bearing.model: linear}
""")  # the last part is refused by the engine: a fault on a linear bearing
    out = os.path.join(tmp, "out")
    r = hstdyn(["sweep", p, "--out", out, "-j", "2"], tmp)
    check(r.returncode == 3, "a sweep with a failing run: exit %d, expected 3: %s" % (r.returncode, r.stderr))
    check(listing(out) == [MARKER, "manifest.jsonl", "plan.jsonl", "runs", "summary.csv", "sweep.yaml"],
          "sweep directory holds %s" % listing(out))
    with open(os.path.join(out, "manifest.jsonl")) as f:
        manifest = [json.loads(line) for line in f]
    check([m["index"] for m in manifest] == [0, 1, 2], "manifest: not one line per run in order")
    check([m["status"] for m in manifest] == ["ok", "ok", "failed"], "manifest statuses %s" %
          [m["status"] for m in manifest])
    check("linear" in manifest[2]["message"], "the failed run's message: %r" % manifest[2]["message"])
    # The sweep file's runs in order: the grid's two, then the part's one.
    wanted = [expected_labels({"fault.type": t}) for t in ("outer", "roller", "inner")]
    for m, want in zip(manifest[:2], wanted):
        check_labels(m["labels"], want, "run %d" % m["index"])
    with open(os.path.join(out, "summary.csv")) as f:
        rows = list(base.csv.DictReader(f))
    check(len(rows) == 3 and [r["status"] for r in rows] == ["ok", "ok", "failed"], "summary.csv rows")
    for m, row, lab in zip(manifest[:2], rows, wanted):
        d = os.path.join(out, m["outputs"]["dir"])
        check(listing(d) == [MARKER, "run.json", "scenario.yaml", "summary.json", "timeseries.npy"],
              "run %d holds %s" % (m["index"], listing(d)))
        a = np.load(os.path.join(out, m["outputs"]["timeseries"]))
        fs = 10000.0
        for ch in ("axlebox1_az", "bearing1_fz"):
            x = np.asarray(a[ch], dtype=float)
            rms = math.sqrt(np.mean(x * x))
            dev = x - x.mean()
            kurt = np.mean(dev ** 4) / np.mean(dev ** 2) ** 2
            want = {"max_abs": np.abs(x).max(), "rms": rms, "kurtosis": kurt, "crest_factor": np.abs(x).max() / rms}
            f, e = envelope_avg(x, fs, 400, 2000, 2000)
            for line, col in (("bpfo", "env_bpfo"), ("bpfi", "env_bpfi"), ("two_bsf", "env_2bsf")):
                f0 = lab["lines_hz"][line]
                sel = (f >= f0 * 0.98) & (f <= f0 * 1.02)
                want[col] = e[sel].max() if sel.any() else 0.0
            for k, v in want.items():
                got = float(row["%s_%s" % (ch, k)])
                check(base.rel_close(got, v, 1e-9, scale=max(abs(v), 1e-12)),
                      "run %d %s_%s: summary.csv %r, from the time series %r" % (m["index"], ch, k, got, v))
        # The labels follow the scenario.
        with open(os.path.join(d, "scenario.yaml")) as f:
            s = yaml.safe_load(f)
        check(row["label_fault_type"] == s["fault"]["type"] and float(row["label_speed_kmh"]) == s["speed_kmh"],
              "run %d: labels disagree with its scenario" % m["index"])
    # An outer race fault shows at BPFO far above the roller fault's BPFO.
    check(float(rows[0]["axlebox1_az_env_bpfo"]) > 10 * float(rows[1]["axlebox1_az_env_bpfo"]),
          "the outer race fault's BPFO line does not stand out")
    # The failed run has its record and scenario only; nothing else in runs/.
    check(listing(os.path.join(out, "runs")) == sorted(m["id"] for m in manifest),
          "runs/ holds %s" % listing(os.path.join(out, "runs")))


def case_determinism(tmp):
    p = sweep_file(tmp, "det.yaml", """set: {duration_s: 1, track.runin_m: 20, bearing.model: paper}
grid: {speed_kmh: [150, 250, 350], fault.type: [outer, inner, roller], fault.width_mm: [2, 4]}
""")
    ref = os.path.join(tmp, "ref")
    ok(["sweep", p, "--out", ref, "-j", "1"], tmp, "sweep -j 1")
    want = strip_timing(ref)
    j2 = os.path.join(tmp, "j2")
    ok(["sweep", p, "--out", j2, "-j", "2"], tmp, "sweep -j 2")
    check(strip_timing(j2) == want, "-j 2 differs from -j 1")

    # Killed at any moment, resumed: the same.
    for delay in (0.3, 1.0):
        k = os.path.join(tmp, "killed%g" % delay)
        proc = subprocess.Popen([HSTDYN, "sweep", p, "--out", k, "-j", "2"], cwd=tmp, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        time.sleep(delay)
        proc.kill()
        proc.wait()
        check(not os.path.exists(os.path.join(k, "manifest.jsonl")) or delay > 0.9,
              "a killed sweep wrote its manifest")
        ok(["sweep", p, "--out", k, "-j", "2", "--resume"], tmp, "resume")
        check(strip_timing(k) == want, "killed after %g s and resumed: differs from the uninterrupted sweep" % delay)
        check(base.staging_dirs(tmp, os.path.basename(k)) == [], "a resumed sweep left its lock beside")

    # SIGINT: exit 130, only complete runs.
    s = os.path.join(tmp, "sigint")
    proc = subprocess.Popen([HSTDYN, "sweep", p, "--out", s, "-j", "2"], cwd=tmp, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    check(proc.returncode == 130, "SIGINT: exit %d: %s" % (proc.returncode, err))
    check(re.search(r"kept in .*--resume", err) is not None, "SIGINT: the message does not say what is kept: %s" % err)
    runs = os.path.join(s, "runs")
    left = [e for e in os.listdir(runs) if e.startswith(".")] if os.path.isdir(runs) else []
    check(left == [], "SIGINT left %s in runs/" % left)
    ok(["sweep", p, "--out", s, "-j", "2", "--resume"], tmp, "resume after SIGINT")
    check(strip_timing(s) == want, "interrupted by SIGINT and resumed: differs")

    # Shards, merged: the same as the whole sweep.
    shards = [os.path.join(tmp, "shard%d" % i) for i in range(3)]
    for i, d in enumerate(shards):
        ok(["sweep", p, "--out", d, "--shard", "%d/3" % i, "-j", "1"], tmp, "shard %d" % i)
    merged = os.path.join(tmp, "merged")
    ok(["sweep", "merge"] + shards + ["--out", merged], tmp, "merge")
    check(strip_timing(merged) == want, "the merged shards differ from the whole sweep")
    # In any order: run i is shard i mod 3's whatever the order of the arguments.
    for order in ((2, 1, 0), (1, 2, 0)):
        m = os.path.join(tmp, "merged_%d%d%d" % order)
        ok(["sweep", "merge"] + [shards[i] for i in order] + ["--out", m], tmp, "merge in the order %s" % (order,))
        check(strip_timing(m) == want, "the shards merged in the order %s differ from the whole sweep" % (order,))


def case_bad_input(tmp):
    work = os.path.join(tmp, "work")
    os.mkdir(work)
    good = sweep_file(tmp, "good.yaml", SHORT + "grid: {speed_kmh: [200, 300]}\n")
    out = os.path.join(work, "out")

    def refused(args, expect, what):
        before = snapshot(tmp)
        r = hstdyn(args, work)
        check(r.returncode == 2, "%s: exit %d, expected 2: %s" % (what, r.returncode, r.stderr))
        for e in expect:
            check(re.search(e, r.stderr) is not None, "%s: the message does not say /%s/: %s" % (what, e, r.stderr))
        check(snapshot(tmp) == before, "%s: files changed" % what)

    cases = [
        ("unknown key", SHORT + "grdi: {speed_kmh: [1]}\n", [r"bad00\.yaml:3:", r"unknown key 'grdi'"]),
        ("empty axis", SHORT + "grid:\n  speed_kmh: []\n", [r"bad01\.yaml:4:", r"speed_kmh", r"at least 1"]),
        ("axis not a list", SHORT + "grid: {speed_kmh: 300}\n", [r"bad02\.yaml:3:", r"expected a sequence"]),
        ("value refused", SHORT + "grid:\n  speed_kmh: [300,\n    600]\n", [r"bad03\.yaml:5:", r"key 'speed_kmh'", r"\[1, 500\]"]),
        ("unknown scenario key", SHORT + "grid: {speed: [300]}\n", [r"bad04\.yaml:3:", r"key 'speed'", r"unknown key"]),
        ("zip lengths", SHORT + "zip: {speed_kmh: [1, 2], fault.width_mm: [1]}\n", [r"bad05\.yaml:3:", r"as many values"]),
        ("same scenario twice", SHORT + "grid: {speed_kmh: [300, 300.0]}\n", [r"same scenario"]),
        ("random bounds", SHORT + "random: {count: 3, axes: {speed_kmh: {uniform: [300, 200]}}}\n", [r"low < high"]),
        ("no scenario", "seed: 1\n", []),
    ]
    for i, (what, body, expect) in enumerate(cases):
        p = os.path.join(tmp, "bad%02d.yaml" % i)
        with open(p, "w") as f:
            f.write(("scenario: %s\n" % DEFAULT if what != "no scenario" else "") + body)
        refused(["sweep", p, "--out", out], expect, "sweep file: " + what)
    for shard in ("0/0", "3/2", "1", "a/b", "-1/2"):
        refused(["sweep", good, "--out", out, "--shard", shard], [r"--shard"], "--shard " + shard)

    # A sweep killed while its directory was being prepared leaves only its staging directory beside
    # the target: one holding a file hstdyn did not write is refused and left alone ...
    staging = os.path.join(work, ".out.hstdyn-partial")
    os.mkdir(staging)
    with open(os.path.join(staging, "notes.txt"), "w") as f:
        f.write("mine\n")
    refused(["sweep", good, "--out", out, "--resume"], [r"hstdyn-partial", r"did not write"],
            "--resume beside a staging directory holding a foreign file")
    os.remove(os.path.join(staging, "notes.txt"))
    # ... one of hstdyn's is cleared, and --resume of a sweep that never started starts it.
    with open(os.path.join(staging, ".hstdyn-output"), "w") as f:
        f.write("hstdyn-output 1\ncommand sweep\n- sweep.yaml\n- plan.jsonl\nd runs\n")
    with open(os.path.join(staging, "sweep.yaml"), "w") as f:
        f.write("half a sweep fi")
    os.mkdir(os.path.join(staging, "runs"))
    ok(["sweep", good, "--out", out, "--resume"], work, "--resume of a sweep killed before it was published")
    check(not os.path.exists(staging), "the killed sweep's staging directory was left")
    check(os.path.isfile(os.path.join(out, "manifest.jsonl")), "--resume on nothing did not run the sweep")
    started = os.path.join(tmp, "started")
    ok(["sweep", good, "--out", started], work, "the same sweep without --resume")
    check(strip_timing(started) == strip_timing(out), "--resume on nothing differs from a fresh sweep")
    shutil.rmtree(started)
    shutil.rmtree(out)

    # --resume: a run's directory; a sweep of another file; a damaged plan.
    run = os.path.join(work, "run")
    ok(["run", DEFAULT] + base.SHORT + ["--out", run], work, "a run")
    refused(["sweep", good, "--out", run, "--resume"], [r"not a sweep"], "--resume on a run's output")
    ok(["sweep", good, "--out", out], work, "a sweep")
    # A run killed between its publication and the release of its claim leaves its lock file: the
    # resumption clears it, and the sweep is as it was.
    finished = strip_timing(out)
    rid = sorted(d for d in os.listdir(os.path.join(out, "runs")) if not d.startswith("."))[0]
    stale = os.path.join(out, "runs", ".%s.hstdyn-lock" % rid)
    open(stale, "w").close()
    ok(["sweep", good, "--out", out, "--resume"], work, "--resume past a run's stale lock")
    check(not os.path.exists(stale), "a published run's stale lock was left")
    check(strip_timing(out) == finished, "--resume past a stale lock changed the sweep")
    # A run killed between creating its staging directory and marking it leaves that directory empty,
    # or holding only the marker it was writing: the resumption runs it again and clears it.
    for i, inside in enumerate(([], [".hstdyn-output.partial"])):
        rid = sorted(d for d in os.listdir(os.path.join(out, "runs")) if not d.startswith("."))[i]
        shutil.rmtree(os.path.join(out, "runs", rid))
        staging = os.path.join(out, "runs", ".%s.hstdyn-partial" % rid)
        os.mkdir(staging)
        for name in inside:
            with open(os.path.join(staging, name), "w") as f:
                f.write("hstdyn-output 1\ncomm")
        ok(["sweep", good, "--out", out, "--resume"], work, "--resume past an unmarked staging directory")
        check(not os.path.exists(staging), "a killed run's unmarked staging directory was left")
        check(strip_timing(out) == finished, "--resume past an unmarked staging directory changed the sweep")
    other = sweep_file(tmp, "other.yaml", SHORT + "grid: {speed_kmh: [250]}\n")
    refused(["sweep", other, "--out", out, "--resume"], [r"another file"], "--resume with another sweep file")
    refused(["sweep", good, "--out", out], [r"--resume", r"--force"], "a sweep over a sweep")
    damaged = os.path.join(work, "damaged")
    shutil.copytree(out, damaged)
    with open(os.path.join(damaged, "plan.jsonl"), "a") as f:
        f.write("x")
    refused(["sweep", good, "--out", damaged, "--resume"], [r"changed since hstdyn wrote it|another plan"],
            "--resume on a damaged plan")
    # merge: shards of different sweeps, a missing shard, twice the same shard.
    s0, s1, t1 = (os.path.join(work, n) for n in ("s0", "s1", "t1"))
    ok(["sweep", good, "--out", s0, "--shard", "0/2"], work, "shard 0/2")
    ok(["sweep", good, "--out", s1, "--shard", "1/2"], work, "shard 1/2")
    ok(["sweep", other, "--out", t1, "--shard", "1/2"], work, "shard 1/2 of another sweep")
    m = os.path.join(work, "merged")
    refused(["sweep", "merge", s0, t1, "--out", m], [r"another sweep"], "merge of different sweeps")
    refused(["sweep", "merge", s0, "--out", m], [r"every shard"], "merge of one shard of two")
    refused(["sweep", "merge", s0, s0, "--out", m], [r"same shard"], "merge of the same shard twice")
    refused(["sweep", "merge", s0, run, "--out", m], [r"not a sweep"], "merge of a run's output")


def case_export(tmp):
    """The HDF5 data set read with h5py against the runs' own .npy files and manifest."""
    import h5py

    p = sweep_file(tmp, "ds.yaml", """set: {duration_s: 0.6, track.runin_m: 10, bearing.model: paper}
summary: {channels: [axlebox1_az, bogie1_az]}
parts:
  - grid: {speed_kmh: [250, 350], fault.type: [outer, inner, roller]}
  - set: {fault.type: none, bearing.model: linear}
    grid: {speed_kmh: [250, 350]}
  - set: {fault.type: inner, bearing.model: linear}
""")  # the last run fails: it has no windows
    sweep = os.path.join(tmp, "sweep")
    ok(["sweep", p, "--out", sweep, "-j", "2"], tmp, "sweep", codes=(3,))
    out = os.path.join(tmp, "ds.h5")
    ok(["sweep", "export", sweep, "--out", out, "--window-s", "0.25", "--hop-s", "0.1"], tmp, "export")
    with open(os.path.join(sweep, "manifest.jsonl")) as f:
        manifest = [json.loads(line) for line in f]
    with h5py.File(out, "r") as h:
        check(h.attrs["hstdyn_layout"] == 1 and h.attrs["sample_rate_hz"] == 10000.0 and
              abs(h.attrs["window_s"] - 0.25) < 1e-12 and abs(h.attrs["hop_s"] - 0.1) < 1e-12,
              "export: attributes %s" % dict(h.attrs))
        channels = [c.decode() for c in h["channels"][:]]
        check(channels == ["axlebox1_az", "bogie1_az"] and [u.decode() for u in h["units"][:]] == ["m/s^2"] * 2,
              "export: channels %s, units %s" % (channels, h["units"][:]))
        X, y, group, starts, runs = h["X"][:], h["y"][:], h["group"][:], h["window_start_s"][:], h["runs"][:]
        # 6000 samples, windows of 2500 every 1000: starts 0..3000, 4 windows per successful run.
        ok_runs = [m for m in manifest if m["status"] == "ok"]
        check(X.dtype == np.float32 and X.shape == (4 * len(ok_runs), 2, 2500), "export: X is %s %s" % (X.dtype, X.shape))
        check(len(runs) == len(manifest) and runs["ok"].tolist() == [int(m["status"] == "ok") for m in manifest],
              "export: the runs table")
        types = [t.decode() for t in h["fault_types"][:]]
        # The sweep file's runs in order: the grid (speed slowest), the healthy part's two, the failing one.
        params = [{"speed_kmh": v, "fault.type": t} for v in (250, 350) for t in ("outer", "inner", "roller")]
        params += [{"speed_kmh": v, "fault.type": "none"} for v in (250, 350)] + [{"fault.type": "inner"}]
        check(len(manifest) == len(params), "export: %d runs, the sweep file has %d" % (len(manifest), len(params)))
        w = 0
        for m, par in zip(manifest, params):
            lab = expected_labels(par)
            check_labels(m["labels"], lab, "export: run %d" % m["index"])
            rid = m["id"].encode()
            r = runs[runs["id"] == rid][0]
            check(r["windows"] == (4 if m["status"] == "ok" else 0) and
                  base.rel_close(r["bpfo_hz"], lab["lines_hz"]["bpfo"], 1e-12),
                  "export: run %s in the runs table: bpfo %r, expected %r" % (m["id"], r["bpfo_hz"],
                                                                             lab["lines_hz"]["bpfo"]))
            if m["status"] != "ok":
                continue
            a = np.load(os.path.join(sweep, m["outputs"]["timeseries"]))
            for k in range(4):
                s0 = 1000 * k
                for c, name in enumerate(channels):
                    want = np.asarray(a[name][s0:s0 + 2500], dtype=np.float32)
                    check(np.array_equal(X[w, c], want), "export: window %d of run %s, %s differs" % (k, m["id"], name))
                check(group[w] == rid and starts[w] == a["time_s"][s0], "export: group or start of window %d" % w)
                check(types[y["fault_type"][w]] == lab["fault_type"] and y["fault_width_mm"][w] == lab["fault_width_mm"]
                      and y["speed_kmh"][w] == lab["speed_kmh"] and y["axle_load_kg"][w] == lab["axle_load_kg"] and
                      (np.isnan(y["fault_angle_deg"][w]) if lab["fault_angle_deg"] is None
                       else y["fault_angle_deg"][w] == lab["fault_angle_deg"]),
                      "export: labels of window %d: %s, manifest %s" % (w, y[w], lab))
                w += 1
        # Windows of one run share a group: a split by group never puts one run on both sides.
        check(len(set(group.tolist())) == len(ok_runs), "export: groups are not one per run")
    # The same bytes again; an existing file only with --force; bad input refused.
    again = os.path.join(tmp, "again.h5")
    ok(["sweep", "export", sweep, "--out", again, "--window-s", "0.25", "--hop-s", "0.1"], tmp, "export again")
    check(base.read_bytes(out) == base.read_bytes(again), "export: two exports of one sweep differ")
    r = hstdyn(["sweep", "export", sweep, "--out", out, "--window-s", "0.25"], tmp)
    check(r.returncode == 2 and "--force" in r.stderr, "export over a data set without --force: %d" % r.returncode)
    r = hstdyn(["sweep", "export", sweep, "--out", os.path.join(tmp, "x.h5"), "--channels", "nope"], tmp)
    check(r.returncode == 2 and "nope" in r.stderr and not os.path.exists(os.path.join(tmp, "x.h5")),
          "export of an unknown channel: exit %d: %s" % (r.returncode, r.stderr))
    r = hstdyn(["sweep", "export", p, "--out", os.path.join(tmp, "y.h5")], tmp)
    check(r.returncode == 2, "export of a file that is not a sweep: exit %d" % r.returncode)


def case_several_faults(tmp):
    """A sweep of runs with two defects: each run's labels list both; its export is refused, nothing written."""
    with open(DEFAULT) as f:
        text = f.read()
    base_text = []
    skip = False
    for line in text.splitlines():
        if line.startswith("fault:"):
            skip = True
        elif line and not line.startswith((" ", "#")):
            skip = False
        if not skip:
            base_text.append(line.replace("../vehicles/", os.path.join(base.SOURCE, "data", "vehicles") + "/"))
    scen = os.path.join(tmp, "two.yaml")
    with open(scen, "w") as f:
        f.write("\n".join(base_text) + "\nfaults:\n  - {type: outer, width_mm: 5, bearing: 1}\n"
                "  - {type: inner, width_mm: 3, bearing: bearing6}\n")
    p = os.path.join(tmp, "two_sweep.yaml")
    with open(p, "w") as f:
        f.write("scenario: %s\nset: {duration_s: 0.3, track.runin_m: 10}\ngrid: {speed_kmh: [300, 350]}\n" % scen)
    sweep = os.path.join(tmp, "sweep")
    ok(["sweep", p, "--out", sweep, "-j", "2"], tmp, "sweep of two-defect runs")
    with open(os.path.join(sweep, "manifest.jsonl")) as f:
        manifest = [json.loads(line) for line in f]
    check(len(manifest) == 2, "two runs, got %d" % len(manifest))
    for m in manifest:
        lab = m["labels"]
        check(lab["fault_type"] == "several" and lab["fault_bearing"] == 0 and
              [(d["type"], d["width_mm"], d["bearing"]) for d in lab["faults"]] == [("outer", 5, 1), ("inner", 3, 6)],
              "labels of a two-defect run: %s" % lab)
    out = os.path.join(tmp, "ds.h5")
    r = hstdyn(["sweep", "export", sweep, "--out", out], tmp)
    check(r.returncode == 2 and "several defects" in r.stderr and not os.path.exists(out),
          "export of a two-defect sweep: exit %d, %s" % (r.returncode, r.stderr))


CASES = {
    "several_faults": case_several_faults,
    "export": case_export,
    "run_list": case_run_list,
    "run_id": case_run_id,
    "curves": case_curves,
    "outputs": case_outputs,
    "determinism": case_determinism,
    "bad_input": case_bad_input,
}


if __name__ == "__main__":
    sys.exit(base.run_case(CASES, "hstdyn_sweep"))
