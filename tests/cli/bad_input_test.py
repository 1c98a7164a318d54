#!/usr/bin/env python3
"""Bad input, end to end: tables of inputs that hstdyn must refuse, one table per category.

Usage: bad_input_test.py HSTDYN SOURCE_DIR CATEGORY   (CATEGORY: one of CATEGORIES, or `count`)

Each case is a command line and the files it reads, written into a directory of its own, and what
the command must do: its exit status (2 for bad input, 3 for a solver failure, 128 + n for a stop
signal), and for a refusal the file, line and key its message names and a phrase saying what was
expected. After every case the whole directory (names, types, contents, modes and modification
times of every entry) must be as it was before: nothing written, nothing removed, the target not
created. Directory modification times are left out of the comparison: claiming a target takes a lock
file beside it for a moment, which touches its parent's time and nothing else.

The expected numbers (the largest roller count that fits, bearing frequencies, circumferences, line
numbers) are computed here from the inputs, never copied from the command's output. A few cases are
accepted inputs at the edge of a refusal (code 0: `info`, `spectrum`, `track`), so that a refusal that is
too broad fails too. `count` prints the number of cases of each category and fails if there are
fewer than MIN_TOTAL.
"""

import atexit
import concurrent.futures
import hashlib
import io
import json
import math
import os
import re
import signal
import stat
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import fs_events
import unprivileged

HSTDYN = os.path.abspath(sys.argv[1])
SOURCE = os.path.abspath(sys.argv[2])
VEHICLE = os.path.join(SOURCE, "data", "vehicles", "paper_hst.yaml")
DEFAULT = os.path.join(SOURCE, "data", "scenarios", "default.yaml")
with open(VEHICLE) as _f:
    VEHICLE_TEXT = _f.read()
SHORT = ["--set", "duration_s=0.05", "--set", "track.runin_m=10"]
CMD = "<command line>"
MIN_TOTAL = 497
WORKERS = 2


class Fifo:
    """A named pipe at this path (a reader that opened it would block forever)."""


class Dir:
    def __init__(self, mode=0o755):
        self.mode = mode


class Link:
    def __init__(self, target):
        self.target = target


class Case:
    """One command and what it must do.

    args: the command line after `hstdyn`; every "{d}" is replaced by the case's directory.
    files: relative path -> text, bytes, Dir(), Fifo() or Link(target), made before the run.
    where: the file the message names (relative to the case's directory, absolute, or CMD).
    line, key: the 1-based line and dotted key the message names (None: not checked).
    expect: regexes the message must match: what was expected or refused.
    check: a function (directory, CompletedProcess) -> list of failures, for what else must hold.
    stop: (function(process, directory, signal) -> sent, signal), for a command to be stopped.
    prepare: a command run before the snapshot (an earlier output the case must leave as it was), or
        a function(directory) that makes what the case reads.
    writes: for an accepted case, the files it may write.
    as_unprivileged: a refusal root is exempt from (a permission): run as an unprivileged user.
    """

    def __init__(self, name, args, files=None, code=2, where=None, line=None, key=None, expect=(),
                 env=None, timeout=30, check=None, stop=None, as_unprivileged=False, prepare=None, writes=()):
        self.name, self.args, self.files, self.code = name, args, files or {}, code
        self.where, self.line, self.key, self.expect = where, line, key, list(expect)
        self.env, self.timeout, self.check, self.stop = env, timeout, check, stop
        self.as_unprivileged = as_unprivileged
        self.prepare, self.writes = prepare, list(writes)


# ------------------------------------------------------------------------------------------------
# Helpers: the files the cases read


def line_of(text, needle, nth=1):
    """1-based line of the nth occurrence of needle in text."""
    pos = -1
    for _ in range(nth):
        pos = text.index(needle, pos + 1)
    return text.count("\n", 0, pos) + 1


def scenario(body="", vehicle=VEHICLE):
    """A scenario file naming `vehicle`, then `body`."""
    return "vehicle:\n  file: %s\n" % vehicle + body


def run(*extra, out="out", short=True):
    return ["run", "{d}/s.yaml"] + (SHORT if short else []) + list(extra) + ["--out", "{d}/" + out]


def info(*extra):
    return ["info", "{d}/s.yaml"] + list(extra)


def vehicle_with(old, new):
    """The paper vehicle's text with one entry replaced; old must occur exactly once."""
    assert VEHICLE_TEXT.count(old) == 1, old
    return VEHICLE_TEXT.replace(old, new)


def vehicle_entry(group, key):
    """The line `  key: {...}` of group in the paper vehicle."""
    start = VEHICLE_TEXT.index("\n%s:" % group)
    m = re.compile(r"^  %s: .*$" % re.escape(key), re.M).search(VEHICLE_TEXT, start)
    return m.group(0)


def vehicle_value(group, key):
    m = re.search(r"value: ([^,}]+)", vehicle_entry(group, key))
    return float(m.group(1))


def set_vehicle(group, key, value, source="test"):
    """The paper vehicle with group.key's value replaced; also the line it is on."""
    old = vehicle_entry(group, key)
    new = "  %s: {value: %s, source: \"%s\"}" % (key, value, source)
    text = vehicle_with(old, new)
    return text, line_of(text, new)


BEARING = {k: vehicle_value("bearing", k) for k in
           ("pitch_diameter_mm", "roller_diameter_mm", "rollers_per_row", "kinematic_contact_angle_deg")}
WHEEL_RADIUS = vehicle_value("geometry", "wheel_radius_m")


def rollers_that_fit(d, D):
    """The most rollers of diameter d whose centres on a circle of diameter D are more than d apart:
    neighbours' centres are D sin(pi/Z) apart."""
    z = 3
    while D * math.sin(math.pi / (z + 1)) > d:
        z += 1
    return z


def bpfi(speed_kmh, b=BEARING, R=WHEEL_RADIUS):
    """The inner race's line, Z fs/2 (1 + d/D cos a), Hz, with fs = V/(2 pi R)."""
    fs = speed_kmh / 3.6 / (2 * math.pi * R)
    r = b["roller_diameter_mm"] / b["pitch_diameter_mm"] * math.cos(math.radians(b["kinematic_contact_angle_deg"]))
    return b["rollers_per_row"] * fs / 2 * (1 + r)


def csv_text(rows, header="time_s,a", eol="\n"):
    return header + eol + "".join(",".join(repr(x) for x in r) + eol for r in rows)


def series(n=64, fs=1000.0, f=50.0):
    """Rows (t, sin) sampled uniformly: t = k/fs."""
    return [(k / fs, math.sin(2 * math.pi * f * k / fs)) for k in range(n)]


def npy_bytes(rows, fields=("time_s", "a"), dtype="<f8"):
    """A .npy file written by NumPy itself."""
    arr = np.zeros(len(rows), dtype=[(f, dtype) for f in fields])
    for i, f in enumerate(fields):
        arr[f] = [r[i] for r in rows]
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def npy_header_span(data):
    """(start, end) of the header's dict text in a version 1.0 .npy file."""
    n = data[8] | data[9] << 8
    return 10, 10 + n


def spectrum(src, *extra, out="spec.csv"):
    return ["spectrum", "{d}/" + src] + list(extra) + ["--out", "{d}/" + out]


def profile_text(n=3000, spacing=0.0625, start=-64.0, eol="\n", header="distance_m,left_vertical_m,right_vertical_m"):
    """A measured profile; the distances are exact binary fractions, so exactly uniform."""
    rows = []
    for k in range(n):
        s = start + k * spacing
        rows.append("%r,%r,%r" % (s, 1e-4 * math.sin(s), 1e-4 * math.cos(s)))
    return header + eol + eol.join(rows) + eol


MEASURED = "track:\n  spectrum: measured\n  file: p.csv\n"


# ------------------------------------------------------------------------------------------------
# 1. YAML: the scenario file's syntax and the reader's limits


def yaml_cases():
    c = []
    t = scenario("speed_kmh: 300\nspead_kmh: 300\n")
    c.append(Case("unknown top-level key", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "spead"),
                  key="spead_kmh", expect=[r"unknown key 'spead_kmh'", r"allowed at the top level: .*speed_kmh"]))
    t = scenario("track:\n  sed: 3\n")
    c.append(Case("unknown nested key", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "sed"),
                  key="track.sed", expect=[r"allowed in 'track': .*seed"]))
    t = scenario("speed_kmh: 300\nduration_s: 1\nspeed_kmh: 200\n")
    c.append(Case("duplicate key", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "speed_kmh: 200"),
                  key="speed_kmh", expect=[r"duplicate key 'speed_kmh'"]))
    t = scenario("track:\n  seed: 1\n  seed: 2\n")
    c.append(Case("duplicate nested key", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "seed: 2"),
                  key="track.seed", expect=[r"duplicate key"]))
    t = scenario('"speed_kmh": 300\nspeed_kmh: 200\n')
    c.append(Case("duplicate key, once quoted", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "speed_kmh: 200"), key="speed_kmh", expect=[r"duplicate key"]))
    t = scenario("track: {seed: 1, seed: 2}\n")
    c.append(Case("duplicate key in a flow mapping", info(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "track:"), key="track.seed", expect=[r"duplicate key"]))
    t = scenario("speed_kmh: &s 300\n")
    c.append(Case("anchor", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "&s"), key="speed_kmh",
                  expect=[r"anchors and aliases are not allowed"]))
    t = scenario("track: {seed: 1}\nfault: *f\n")
    c.append(Case("alias to no anchor", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "*f"),
                  key="fault", expect=[r"anchors and aliases are not allowed"]))
    t = scenario("base: &b {seed: 1}\ntrack:\n  <<: *b\n")
    c.append(Case("merge key", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "&b"), key="base",
                  expect=[r"anchors and aliases"]))
    bomb = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
        "%s: &%s [%s]\n" % (n, n, ", ".join(["*" + p] * 9)) for p, n in zip("abcdefgh", "bcdefghi"))
    t = scenario(bomb)
    c.append(Case("alias bomb", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "a: &a"), key="a",
                  expect=[r"anchors and aliases"], timeout=10))
    t = scenario("speed_kmh: !!float 300\n")
    c.append(Case("standard tag", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "!!float"),
                  key="speed_kmh", expect=[r"tags \(.*\) are not allowed"]))
    t = scenario("track: !custom {seed: 1}\n")
    c.append(Case("local tag", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "!custom"), key="track",
                  expect=[r"tags \(!custom\) are not allowed"]))
    t = scenario("speed_kmh: 300\n---\nspeed_kmh: 200\n")
    c.append(Case("two documents", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "---"),
                  expect=[r"more than one YAML document"]))
    t = scenario("track: {seed: 1\nspeed_kmh: 3\n")
    c.append(Case("unclosed flow mapping", run(), {"s.yaml": t}, where="s.yaml", expect=[r"YAML syntax error"]))
    t = scenario("track: [1, 2\n")
    c.append(Case("unclosed flow sequence", run(), {"s.yaml": t}, where="s.yaml", expect=[r"YAML syntax error"]))
    t = scenario("speed_kmh: 300\n  duration_s: 2\n")
    c.append(Case("bad indentation", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "  duration_s"),
                  expect=[r"YAML syntax error"]))
    t = scenario("track:\n\tseed: 1\n")
    c.append(Case("tab indentation", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "\tseed"),
                  expect=[r"YAML syntax error|tab"]))
    t = scenario('output:\n  format: "csv\n')
    c.append(Case("unterminated quoted string", run(), {"s.yaml": t}, where="s.yaml",
                  expect=[r"YAML syntax error"]))
    t = scenario('output:\n  format: "c\\qsv"\n')
    c.append(Case("unknown escape", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "\\q"),
                  expect=[r"YAML syntax error"]))
    b = scenario("speed_kmh: 300 # caf\xe9\n").encode("latin-1")
    c.append(Case("Latin-1 byte in a comment", run(), {"s.yaml": b}, where="s.yaml", line=3,
                  expect=[r"not valid UTF-8 \(byte \\xe9\)"]))
    b = scenario("speed_kmh: 3\x0100\n").encode()
    c.append(Case("control character", run(), {"s.yaml": b}, where="s.yaml", line=3,
                  expect=[r"control character \(byte \\x01\)", r"escaped"]))
    b = scenario("speed_kmh: 3\x0000\n").encode()
    c.append(Case("NUL byte", run(), {"s.yaml": b}, where="s.yaml", line=3, expect=[r"byte \\x00"]))
    b = "\ufeffspeed_kmh: 300\n".encode("utf-16-le")
    c.append(Case("UTF-16 file", run(), {"s.yaml": b}, where="s.yaml", line=1,
                  expect=[r"not valid UTF-8|control character"]))
    t = scenario("speed_kmh: 300\nspeed: 300\n").replace("\n", "\r\n")
    c.append(Case("CRLF line ends, error on line 4", run(), {"s.yaml": t}, where="s.yaml", line=4, key="speed",
                  expect=[r"unknown key 'speed'"]))
    t = "\ufeff" + scenario("speed: 300\n")
    c.append(Case("UTF-8 byte order mark, error on line 3", run(), {"s.yaml": t}, where="s.yaml", line=3,
                  key="speed", expect=[r"unknown key 'speed'"]))
    c.append(Case("top level a sequence", run(), {"s.yaml": "- 1\n- 2\n"}, where="s.yaml", line=1,
                  expect=[r"top level must be a mapping"]))
    c.append(Case("top level a scalar", run(), {"s.yaml": "hello\n"}, where="s.yaml", line=1,
                  expect=[r"top level must be a mapping"]))
    t = scenario("? [a, b]\n: 1\n")
    c.append(Case("sequence as a mapping key", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "? ["),
                  expect=[r"mapping key must be a plain string"]))
    t = scenario("track: {a: {b: {c: {d: {e: {f: {g: {h: 1}}}}}}}}\n")
    c.append(Case("nesting deeper than 8", run(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "track:"),
                  key="track.a.b.c.d.e.f.g", expect=[r"nesting deeper than 8"]))
    t = scenario("output:\n  channels: " + "[" * 100000 + "]" * 100000 + "\n")
    c.append(Case("100 000 nested brackets", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "channels"), expect=[r"nesting deeper than 8"], timeout=10))
    t = scenario("#" * (1 << 20) + "\n")
    c.append(Case("file over 1 MiB", run(), {"s.yaml": t}, where="s.yaml", expect=[r"at most 1 MiB"]))
    c.append(Case("missing scenario file", run(), {}, where="s.yaml", expect=[r"does not exist"]))
    c.append(Case("scenario is a directory", run(), {"s.yaml": Dir()}, where="s.yaml",
                  expect=[r"not a regular file: it is a directory"]))
    c.append(Case("scenario is a FIFO", run(), {"s.yaml": Fifo()}, where="s.yaml",
                  expect=[r"not a regular file: it is a FIFO"], timeout=10))
    c.append(Case("scenario is a symlink loop", run(), {"s.yaml": Link("s.yaml")}, where="s.yaml",
                  expect=[r"too many levels of symbolic links"]))
    c.append(Case("scenario is a dangling symlink", run(), {"s.yaml": Link("gone.yaml")}, where="s.yaml",
                  expect=[r"does not exist"]))
    t = scenario("speed_kmh: 300\n")
    c.append(Case("scenario is not readable", run(), {"s.yaml": t, "chmod": "000"}, where="s.yaml",
                  expect=[r"cannot open: Permission denied"], as_unprivileged=True))
    c.append(Case("a .npy given as the scenario", run(), {"s.yaml": npy_bytes(series())}, where="s.yaml", line=1,
                  expect=[r"not valid UTF-8 \(byte \\x93\)"]))
    # Paths are recorded in summary.json and scenario.yaml, which are UTF-8.
    c.append(Case("scenario path not UTF-8", ["run", b"{d}/d\xe9/s.yaml"] + SHORT + ["--out", "{d}/out"],
                  {b"d\xe9/s.yaml": scenario()}, expect=[r"d\\xe9/s\.yaml", r"is not valid UTF-8"]))
    return c


# ------------------------------------------------------------------------------------------------
# 2. Semantics: well-formed YAML with values the schema or the physics refuses


def semantics_cases():
    c = []

    def refused(name, body, needle, key, expect, args=None, files=None, nth=1):
        t = scenario(body)
        f = {"s.yaml": t}
        f.update(files or {})
        c.append(Case(name, args or run(), f, where="s.yaml", line=line_of(t, needle, nth) if needle else None,
                      key=key, expect=expect))

    refused("text for a number", "speed_kmh: 350km\n", "350km", "speed_kmh", [r"expected a number, got '350km'"])
    refused("quoted number", 'speed_kmh: "350"\n', '"350"', "speed_kmh",
            [r"expected a number, got the quoted string"])
    refused("mapping for a number", "speed_kmh: {a: 1}\n", "{a", "speed_kmh", [r"expected a number, got a mapping"])
    refused("sequence for a number", "duration_s: [1]\n", "[1]", "duration_s",
            [r"expected a number, got a sequence"], args=info())
    refused("empty value for a number", "duration_s:\n", "duration_s", "duration_s",
            [r"expected a number, got nothing"], args=info())
    refused("real for an integer", "track:\n  seed: 1.5\n", "1.5", "track.seed", [r"expected an integer"])
    refused("negative seed", "track:\n  seed: -1\n", "-1", "track.seed", [r"integer >= 0"])
    refused("seed of 2^64", "track:\n  seed: 18446744073709551616\n", "1844", "track.seed", [r"below 2\^64"])
    refused("yes for a bool", "track:\n  enabled: yes\n", "yes", "track.enabled", [r"expected true or false"])
    refused("speed 0", "speed_kmh: 0\n", "speed_kmh", "speed_kmh", [r"must be in \[1, 500\], got 0"])
    refused("speed 501", "speed_kmh: 501\n", "speed_kmh", "speed_kmh", [r"in \[1, 500\]"])
    refused("duration 0", "duration_s: 0\n", "duration_s", "duration_s", [r"in \(0, 600\]"], args=info())
    refused("duration 601", "duration_s: 601\n", "duration_s", "duration_s", [r"in \(0, 600\]"], args=info())
    refused(".nan", "speed_kmh: .nan\n", "speed_kmh", "speed_kmh", [r"expected a finite number"])
    refused("-.inf", "track:\n  lambda_max_m: -.inf\n", "lambda", "track.lambda_max_m", [r"finite"])
    refused("1e999", "speed_kmh: 1e999\n", "speed_kmh", "speed_kmh", [r"out of the range of a double"])
    refused("section not a mapping", "track: 5\n", "track", "track", [r"expected a mapping, got '5'"], args=info())
    refused("empty section", "fault:\n", "fault", "fault", [r"expected a mapping, got nothing"])
    refused("unknown spectrum", "track:\n  spectrum: nope\n", "nope", "track.spectrum",
            [r"'nope' is not one of: paper, "])
    refused("unknown model", "model: full4d\n", "full4d", "model", [r"is not one of: vertical2d, full3d"])
    refused("unknown fault type", "fault:\n  type: crack\n", "crack", "fault.type",
            [r"not one of: none, outer, inner, roller"])
    refused("unknown bearing model", "bearing:\n  model: fancy\n", "fancy", "bearing.model",
            [r"not one of: linear, paper, hertz-roller"])
    refused("per-bearing index 9", "bearing:\n  per_bearing: {9: paper}\n", "per_bearing",
            "bearing.per_bearing.9", [r"allowed in 'bearing.per_bearing': 1, 2"])
    refused("per-bearing unknown model", "bearing:\n  per_bearing: {3: fancy}\n", "per_bearing",
            "bearing.per_bearing.3", [r"'fancy' is not one of"])
    refused("fault on bearing 9", "fault:\n  bearing: 9\n", "bearing: 9", "fault.bearing",
            [r"integer in \[1, 8\], got 9"])
    refused("fault 51 mm wide", "fault:\n  width_mm: 51\n", "width", "fault.width_mm", [r"in \[0, 50\]"])
    refused("fault 11 mm deep", "fault:\n  depth_mm: 11\n", "depth", "fault.depth_mm", [r"in \[0, 10\]"])
    refused("fault position 400 deg", "fault:\n  position_deg: 400\n", "position", "fault.position_deg",
            [r"in \[-360, 360\]"])
    refused("unknown defect profile", "fault:\n  profile: square\n", "square", "fault.profile",
            [r"not one of: rectangular, half-sine"])
    refused("row phase 360 deg", "bearing:\n  row_phase_deg: 360\n", "row_phase", "bearing.row_phase_deg",
            [r"in \[0, 360\)"])
    refused("jitter 21 %", "bearing:\n  jitter_percent: 21\n", "jitter", "bearing.jitter_percent",
            [r"in \[0, 20\]"])
    refused("curve radius 0", "curve:\n  radius_m: 0\n", "radius", "curve.radius_m",
            [r"must be in \[150, 50000\], got 0"])
    refused("curve radius as text", "curve:\n  radius_m: tight\n", "tight", "curve.radius_m",
            [r"expected a number, got 'tight'"])
    refused("cant 201 mm", "curve:\n  radius_m: 3000\n  cant_mm: 201\n", "cant", "curve.cant_mm",
            [r"in \[0, 200\], got 201"])
    refused("unknown curve direction", "curve:\n  radius_m: 3000\n  direction: up\n", "up", "curve.direction",
            [r"not one of: left, right"])
    refused("transition 0 m", "curve:\n  radius_m: 3000\n  entry_m: 50\n  transition_m: 0\n", "transition",
            "curve.transition_m", [r"in \[1, 5000\], got 0"])
    refused("floor 6 m above the centre of mass", "comfort:\n  floor_height_m: 6\n", "floor", "comfort.floor_height_m",
            [r"in \[-5, 5\], got 6"])
    refused("unknown solver method", "solver:\n  method: rk4\n", "rk4", "solver.method", [r"adams, bdf"])
    refused("rtol 0.1", "solver:\n  rtol: 0.1\n", "rtol", "solver.rtol", [r"in \[1e-12, 0\.01\]"])
    refused("atol 0", "solver:\n  atol_position_m: 0\n", "atol", "solver.atol_position_m",
            [r"in \[1e-14, 0\.01\]"])
    refused("max step 2 s", "solver:\n  max_step_s: 2\n", "max_step", "solver.max_step_s", [r"in \[0, 1\]"])
    refused("band upside down", "track:\n  lambda_min_m: 50\n  lambda_max_m: 40\n", "lambda_max",
            "track.lambda_max_m", [r"lambda_min_m < lambda_max_m"])
    refused("spacing over lambda_min/8", "track:\n  spacing_m: 0.5\n", "spacing", "track.spacing_m",
            [r"at most lambda_min_m / 8 \(0\.375 m\)"])
    refused("band below the spectrum's", "track:\n  lambda_min_m: 0.001\n  spacing_m: 0.0001\n", "lambda_min",
            "track.lambda_min_m", [r"shortest wavelength 0\.001 m outside"])
    refused("measured spectrum without a file", "track:\n  spectrum: measured\n", "measured", "track.file",
            [r"needs track\.file"])
    rate = math.floor(2.5 * bpfi(350)) - 1
    refused("sample rate below 2.5 BPFI", "output:\n  sample_rate_hz: %d\n" % rate, "sample_rate", "output.sample_rate_hz",
            [r"at least 2\.5 x BPFI = %.1f Hz" % (2.5 * bpfi(350))])
    refused("sample rate too low for 500 km/h", "speed_kmh: 500\noutput:\n  sample_rate_hz: %d\n" %
            (math.floor(2.5 * bpfi(500)) - 1), "sample_rate", "output.sample_rate_hz",
            [r"at 500\.0 km/h .* BPFI is %.1f Hz" % bpfi(500)])
    # Found by the engine after loading: the line is the key's in the scenario.
    refused("unknown channel", "output:\n  channels: [axlebox1_az, nope]\n", "channels", "output.channels",
            [r"'nope'"])
    refused("channel listed twice", "output:\n  channels: [axlebox1_az, axlebox1_az]\n", "channels",
            "output.channels", [r"listed twice"])
    refused("no channels", "output:\n  channels: []\n", "channels", "output.channels",
            [r"at least one channel"])
    refused("unknown output format", "output:\n  format: hdf5\n", "hdf5", "output.format", [r"csv, npy"])
    refused("run longer than max_simulated_s", "duration_s: 20\nlimits:\n  max_simulated_s: 10\n",
            "max_simulated", "limits.max_simulated_s", [r"more than limits\.max_simulated_s = 10 s"],
            args=run(short=False))
    refused("steps over max_steps", "solver:\n  max_step_s: 1e-8\n", "max_step", "solver.max_step_s",
            [r"more than limits\.max_steps = 50000000"], args=run(short=False))
    refused("output over max_output_gb", "limits:\n  max_output_gb: 1e-6\n", "max_output", "limits.max_output_gb",
            [r"more than limits\.max_output_gb"])
    refused("fault on a linear bearing", "bearing:\n  model: linear\nfault:\n  type: outer\n  width_mm: 5\n  bearing: 3\n",
            "bearing: 3", "fault.bearing", [r"bearing 3 uses the 'linear' model, which has no fault"])
    # Several defects (a `faults:` list): each item's keys as the `fault` section's, named faults.N.KEY.
    paper = "bearing:\n  model: paper\n"
    refused("faults: a bearing past 8", paper + "faults:\n  - {type: outer, bearing: 1}\n  - {type: inner, bearing: 9}\n",
            "bearing: 9", "faults.2.bearing", [r"integer in \[1, 8\], got 9"])
    refused("faults: two at one spot", paper + "faults:\n  - {type: outer, bearing: 2}\n  - {type: outer, bearing: 2}\n",
            "bearing: 2}", "faults.2.bearing", [r"two defects at one spot of one surface"], nth=2)
    refused("faults: one bearing, two cage angles", paper + "faults:\n  - {type: outer, bearing: 2, phase_deg: 10}\n"
            "  - {type: roller, bearing: bearing2, width_mm: 1, phase_deg: 20}\n",
            "phase_deg: 20", "faults.2.phase_deg", [r"bearing 2 has one cage"])
    refused("faults: with a fault section", paper + "fault:\n  type: outer\nfaults:\n  - {type: inner}\n", "faults:", "faults",
            [r"not both"])
    refused("faults: on a linear bearing", "bearing:\n  model: paper\n  per_bearing: {6: linear}\n"
            "faults:\n  - {type: outer, bearing: 1}\n  - {type: inner, bearing: 6}\n", "bearing: 6}", "faults.2.bearing",
            [r"bearing 6 uses the 'linear' model, which has no fault"])
    # Out-of-round wheels (docs/wheels.md): each item's keys, named wheel_defects.N.KEY.
    refused("wheel defects: polygon of order 0", "wheel_defects:\n  - {kind: polygon, order: 0, amplitude_mm: 0.01}\n",
            "order: 0", "wheel_defects.1.order", [r"integer in \[1, 100000\], got 0"])
    refused("wheel defects: polygon above the record's Nyquist",
            "wheel_defects:\n  - {kind: polygon, order: 20, amplitude_mm: 0.01}\n"
            "  - {kind: polygon, order: 900, amplitude_mm: 0.01}\n", "order: 900", "wheel_defects.2.order",
            [r"at or above the record's Nyquist frequency 5000\.0 Hz"])
    refused("wheel defects: flat longer than the wheel's circumference",
            "wheel_defects:\n  - {kind: flat, shape: rounded, length_mm: 3000, depth_mm: 1}\n", "length_mm: 3000",
            "wheel_defects.1.length_mm", [r"below its circumference, 2890\.3 mm"])
    refused("wheel defects: fresh flat longer than the diameter", "wheel_defects:\n  - {kind: flat, length_mm: 1000}\n",
            "length_mm: 1000", "wheel_defects.1.length_mm", [r"below its diameter \(the longest chord\), 920\.0 mm"])
    refused("wheel defects: a fresh flat with a depth", "wheel_defects:\n  - {kind: flat, length_mm: 50, depth_mm: 1}\n",
            "depth_mm", "wheel_defects.1.depth_mm", [r"its depth follows from its chord"])
    c.append(Case("roughness: measured spectrum with a gap", run(),
                  {"s.yaml": scenario("roughness:\n  wheel: measured\n  wheel_file: r.csv\n"),
                   "r.csv": "wavelength_mm,level_db\n100,2\n80,1\n50,0\n"},
                  where="r.csv", line=4, key=None, expect=[r"without a gap"]))
    refused("roughness: rails on the rigid track", "roughness:\n  rail: iso-3095\n", "rail: iso", "roughness.rail",
            [r"needs a flexible track"])
    refused("wheel defects: not a list", "wheel_defects: {kind: flat}\n", "wheel_defects", "wheel_defects",
            [r"expected a list of wheel defects"])
    c.append(Case("vehicle file missing", run(), {"s.yaml": "vehicle:\n  file: nowhere.yaml\n"}, where="s.yaml",
                  line=2, key="vehicle.file", expect=[r"nowhere\.yaml' does not exist"]))
    c.append(Case("vehicle file a directory", run(), {"s.yaml": "vehicle:\n  file: vdir\n", "vdir": Dir()},
                  where="s.yaml", line=2, key="vehicle.file", expect=[r"is not a regular file"]))
    refused("layout digest differs", "  layout_sha256: \"%s\"\n" % ("0" * 64), "layout_sha256",
            "vehicle.layout_sha256", [r"not the one this scenario was written with"])
    refused("vehicle override of an unknown group", "  carbodyy: {mass_kg: 3}\n", "carbodyy",
            "vehicle.carbodyy", [r"unknown key 'carbodyy'"])
    refused("vehicle override of the layout", "  layout: {}\n", "layout", "vehicle.layout",
            [r"unknown key 'layout'"])
    refused("spacing that makes the profile over 2^24 samples", "track:\n  spacing_m: 1e-6\n", "spacing",
            "track.spacing_m", [r"2\^24|16777216"])
    refused("empty vehicle.file", "", None, "vehicle.file", [r"must name a vehicle file"],
            args=run("--set", "vehicle.file=\"\""))
    c[-1].where = CMD
    # Solver failures: exit 3, and nothing written either.
    refused("no step allowed", "limits:\n  max_steps: 0\n", None, None, [r"solver failure", r"limits\.max_steps = 0"])
    c[-1].code, c[-1].where = 3, None
    refused("contact stiffness that overflows", "", None, None, [r"solver failure", r"t = "],
            args=run("--set", "vehicle.contact.G_m_per_N2_3=1e-200"))
    c[-1].code, c[-1].where = 3, None
    # The same file is refused by every command that reads a scenario.
    t = scenario("nope: 1\n")
    c.append(Case("info: unknown key", info(), {"s.yaml": t}, where="s.yaml", line=3, key="nope",
                  expect=[r"unknown key"]))
    c.append(Case("track: unknown key", ["track", "{d}/s.yaml", "--out", "{d}/t.csv"], {"s.yaml": t},
                  where="s.yaml", line=3, key="nope", expect=[r"unknown key"]))
    c.append(Case("sweep: scenario with an unknown key", ["sweep", "{d}/sw.yaml", "--out", "{d}/out"],
                  {"s.yaml": t, "sw.yaml": "scenario: s.yaml\ngrid: {speed_kmh: [200, 300]}\n"},
                  where="s.yaml", line=3, key="nope", expect=[r"unknown key"]))
    # Accepted at the edge: the lowest sample rate allowed, and an empty file (all defaults).
    ok_rate = math.ceil(2.5 * bpfi(350))
    # full3d's keys and the stability command.
    refused("unknown normal law", "contact:\n  normal_law: rigid\n", "rigid", "contact.normal_law",
            [r"not one of: hertz, constant"])
    refused("unknown creep law", "contact:\n  creep_law: kalker-exact\n", "kalker-exact", "contact.creep_law",
            [r"not one of: shen-hedrick-elkins, fastsim, polach, linear, none"])
    refused("unknown lock", "lock: roll\n", "roll", "lock", [r"not one of: none, lateral"])
    refused("unknown contact points", "contact:\n  points: three\n", "three", "contact.points",
            [r"not one of: auto, two, multi"])
    refused("full3d on a gauge its flanges never reach", "model: full3d\ncontact:\n  gauge_mm: 1480\n", "gauge_mm",
            "contact.gauge_mm", [r"flanges never touch their rails"])
    refused("stability of the vertical model", "model: vertical2d\n", "model", "model",
            [r"expected model: full3d"], args=["stability", "{d}/s.yaml", "--speeds", "100:200:50"])
    for speeds, why in (("100:200", r"three numbers"), ("a:200:10", r"'a' is not a number"),
                        ("200:100:10", r"1 <= LO < HI <= 500"), ("100:600:10", r"1 <= LO < HI <= 500"),
                        ("100:200:0", r"STEP > 0"), ("1:500:0.1", r"at most 1000 speeds")):
        c.append(Case("stability --speeds " + speeds, ["stability", "{d}/s.yaml", "--speeds", speeds],
                      {"s.yaml": scenario("model: full3d\n")}, key="--speeds", expect=[why]))
    c.append(Case("accepted: sample rate just above 2.5 BPFI", info(),
                  {"s.yaml": scenario("output:\n  sample_rate_hz: %d\n" % ok_rate)}, code=0))

    # A train (docs/scenario.md, "Trains"): each car's sections in the items of `cars:`.
    crh = os.path.join(SOURCE, "data", "vehicles", "crh380a_like.yaml")
    manchester = os.path.join(SOURCE, "data", "vehicles", "manchester_vehicle1.yaml")
    two = "cars:\n  - vehicle: {file: %s}\n  - vehicle: {file: %s}\n" % (crh, crh)

    def train_refused(name, text, needle, key, expect, args=None):
        c.append(Case(name, args or run(), {"s.yaml": text}, where="s.yaml", line=line_of(text, needle) if needle else None,
                      key=key, expect=expect))

    train_refused("car without a vehicle file", "cars:\n  - vehicle: {file: %s}\n  - bearing: {model: paper}\n" % crh,
                  "- bearing", "cars.2.vehicle.file", [r"each car of a train names its vehicle file"])
    train_refused("coupler between non-neighbours",
                  "cars:\n" + "  - vehicle: {file: %s}\n" % crh * 3 + "couplers:\n  - {between: [1, 3]}\n", "[1, 3]",
                  "couplers.1.between", [r"cars 1 and 3 are not neighbours"])
    train_refused("coupler beyond the train", two + "couplers:\n  - {between: [2, 3]}\n", "[2, 3]", "couplers.1.between",
                  [r"the train has 2 cars"])
    train_refused("two couplers between two cars", two + "couplers:\n  - {between: [1, 2]}\n  - {between: [2, 1]}\n",
                  "[2, 1]", "couplers.2.between", [r"joined twice"])
    train_refused("fault on a bearing the car lacks", two + "    fault: {type: outer, width_mm: 1, bearing: 9}\n", "bearing: 9",
                  "cars.2.fault.bearing", [r"integer in \[1, 8\], got 9"])
    train_refused("car fault list on a bearing the car lacks",
                  two + "    faults:\n      - {type: inner, width_mm: 1, bearing: 12}\n", "bearing: 12",
                  "cars.2.faults.1.bearing", [r"integer in \[1, 8\], got 12"])
    train_refused("wheel defect on a wheel past 8", two + "    wheel_defects:\n      - {kind: flat, wheel: 9, length_mm: 20}\n",
                  "wheel: 9", "cars.2.wheel_defects.1.wheel", [r"integer in \[1, 8\], got 9"])
    train_refused("top-level vehicle beside cars", two + "vehicle:\n  file: %s\n" % crh, "vehicle:\n  file", "vehicle",
                  [r"each car gives its own"])
    train_refused("top-level fault beside cars", two + "fault:\n  type: none\n", "fault:", "fault", [r"each car gives its own"])
    train_refused("couplers without cars", scenario("couplers:\n  - {between: [1, 2]}\n"), "couplers", "couplers",
                  [r"expected a `cars:` list"])
    train_refused("car without its length",
                  "cars:\n  - vehicle: {file: %s}\n  - vehicle: {file: %s}\n" % (crh, manchester), manchester,
                  "cars.2.vehicle.file", [r"no `car_ends`"])
    train_refused("cars not a list", "cars: 2\n", "cars", "cars", [r"expected a list of cars"])
    train_refused("unknown key in a car", two + "    speed_kmh: 300\n", "speed_kmh", "cars.2.speed_kmh", [r"allowed"])
    train_refused("coupler of a vehicle without one",
                  "cars:\n  - vehicle: {file: %s}\n  - vehicle: {file: %s}\n" % (VEHICLE.replace("paper_hst", "manchester_vehicle1"), crh),
                  None, None, [r"car_ends|coupler"])
    c.append(Case("stability of a train", ["stability", "{d}/s.yaml"], {"s.yaml": two + "model: full3d\n"}, where="s.yaml",
                  line=1, key="cars", expect=[r"stability analyses one vehicle"]))

    return c


# ------------------------------------------------------------------------------------------------
# 3. Vehicle files: entries, ranges, the layout, and parameter sets no bearing can have


def vehicle_cases():
    c = []
    S = scenario("", vehicle="v.yaml")

    def refused(name, vtext, line, key, expect, args=None, code=2, where="v.yaml", sets=()):
        extra = []
        for s in sets:
            extra += ["--set", s]
        c.append(Case(name, args or run(*extra), {"s.yaml": S, "v.yaml": vtext}, code=code, where=where,
                      line=line, key=key, expect=expect))

    mass = vehicle_entry("bogie", "mass_kg")

    def entry(new):
        t = vehicle_with(mass, new)
        return t, line_of(t, new)

    for new, key, exp in (
            ("  mass_kg: {value: 2400}", "bogie.mass_kg.source", r"missing 'source'"),
            ("  mass_kg: {value: 2400, source: \"\"}", "bogie.mass_kg.source", r"must not be empty"),
            ("  mass_kg: {source: here}", "bogie.mass_kg.value", r"missing 'value'"),
            ("  mass_kg: 2400", "bogie.mass_kg", r"expected \{value: \.\.\., source"),
            ("  mass_kg: {value: 2400, source: here, note: x}", "bogie.mass_kg.note", r"allowed in .*value, source"),
            ("  mass_kg: {value: 2.4t, source: here}", "bogie.mass_kg", r"expected a number, got '2\.4t'"),
            ("  mass_kgs: {value: 2400, source: here}", "bogie.mass_kgs", r"unknown key 'mass_kgs'"),
            ("  mass_kg: {value: [2400], source: here}", "bogie.mass_kg", r"expected a number, got a sequence")):
        t, ln = entry(new)
        refused("entry: " + new.strip(), t, ln, key, [exp])
    t = vehicle_with(mass + "\n", "")
    refused("entry left out", t, None, "bogie.mass_kg", [r"missing parameter"])

    # Every body's mass and inertias must be positive.
    for group, key, value in (("carbody", "mass_kg", 0), ("bogie", "mass_kg", -2400), ("wheelset", "mass_kg", -1e-9),
                              ("axlebox", "mass_kg", 0), ("carbody", "pitch_inertia_kg_m2", 0),
                              ("bogie", "pitch_inertia_kg_m2", -1815.7), ("wheelset", "pitch_inertia_kg_m2", 0),
                              ("axlebox", "roll_inertia_kg_m2", -1), ("carbody", "height_m", 0)):
        t, ln = set_vehicle(group, key, value)
        refused("%s %s = %s" % (group, key, value), t, ln, "%s.%s" % (group, key), [r"must be > 0, got %s" % value])
    for group, key, value, exp in (
            ("primary", "kz_N_per_m", 0, r"must be > 0"), ("secondary", "cz_N_s_per_m", -1, r"must be >= 0"),
            ("bearing", "stiffness_N_per_m", ".inf", r"finite"), ("bearing", "damping_N_s_per_m", -5, r">= 0"),
            ("geometry", "wheel_radius_m", 0, r"> 0"), ("gravity_m_per_s2", None, 0, r"> 0"),
            ("bearing", "contact_angle_outer_deg", 45, r"in \[0, 45\)"),
            ("bearing", "contact_angle_inner_deg", -1, r"in \[0, 45\)"),
            ("bearing", "kinematic_contact_angle_deg", 90, r"in \[0, 45\)"),
            ("bearing", "radial_clearance_mm", 2, r"in \[-1, 1\]"),
            ("bearing", "rollers_per_row", 2, r"integer in \[3, 1000\]"),
            ("bearing", "rollers_per_row", 21.5, r"expected an integer"),
            ("bearing", "rows", 5, r"integer in \[1, 4\]"),
            ("bearing", "roller_length_mm", 0, r"> 0")):
        if key is None:
            old = re.search(r"^gravity_m_per_s2: .*$", VEHICLE_TEXT, re.M).group(0)
            new = "gravity_m_per_s2: {value: %s, source: \"test\"}" % value
            t = vehicle_with(old, new)
            refused("gravity = 0", t, line_of(t, new), "gravity_m_per_s2", [exp])
            continue
        t, ln = set_vehicle(group, key, value)
        refused("%s %s = %s" % (group, key, value), t, ln, "%s.%s" % (group, key), [exp])

    # Rollers on the pitch circle: neighbours' centres are D sin(pi/Z) apart and must be more than a
    # roller's diameter apart.
    d, D = BEARING["roller_diameter_mm"], BEARING["pitch_diameter_mm"]
    most = rollers_that_fit(d, D)
    t, ln = set_vehicle("bearing", "rollers_per_row", most + 1)
    refused("%d rollers of %g mm on a %g mm pitch circle" % (most + 1, d, D), t, ln, "bearing.rollers_per_row",
            [r"do not fit on the pitch circle", r"at most %d" % most])
    t, ln = set_vehicle("bearing", "rollers_per_row", 1000)
    refused("1000 rollers", t, ln, "bearing.rollers_per_row", [r"do not fit", r"at most %d" % most])
    t, ln = set_vehicle("bearing", "rollers_per_row", most)
    c.append(Case("accepted: %d rollers, the most that fit" % most, ["info", "{d}/s.yaml"],
                  {"s.yaml": S, "v.yaml": t}, code=0))
    # A larger roller on the same circle: the count of the file no longer fits.
    big = D * math.sin(math.pi / BEARING["rollers_per_row"]) * 1.01
    t, _ = set_vehicle("bearing", "roller_diameter_mm", "%.3f" % big)
    # Both keys are the file's: the message names the count.
    refused("roller of %.3f mm, 21 of them" % big, t, line_of(t, "rollers_per_row"), "bearing.rollers_per_row",
            [r"do not fit", r"at most %d" % rollers_that_fit(float("%.3f" % big), D)])
    t, ln = set_vehicle("bearing", "roller_diameter_mm", D)
    refused("roller as large as the pitch circle", t, ln, "bearing.roller_diameter_mm",
            [r"smaller than the pitch diameter"])
    # The same in a scenario's override, and on the command line: the message names where it was said.
    body = "  bearing:\n    rollers_per_row: %d\n" % (most + 1)
    t = scenario(body)
    c.append(Case("rollers that do not fit, in a scenario's override", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "rollers_per_row"), key="vehicle.bearing.rollers_per_row",
                  expect=[r"do not fit", r"at most %d" % most]))
    c.append(Case("rollers that do not fit, on the command line",
                  run("--set", "vehicle.bearing.rollers_per_row=%d" % (most + 1)), {"s.yaml": scenario()},
                  where=CMD, key="vehicle.bearing.rollers_per_row", expect=[r"do not fit", r"at most %d" % most]))
    c.append(Case("pitch circle too small for the rollers, on the command line",
                  run("--set", "vehicle.bearing.pitch_diameter_mm=140"), {"s.yaml": scenario()},
                  where=CMD, key="vehicle.bearing.pitch_diameter_mm",
                  expect=[r"do not fit", r"at most %d" % rollers_that_fit(d, 140)]))

    # Wheels on one rail closer than a diameter overlap: in the paper's layout, wheelset k of a bogie
    # is at +-(bogie_semi_spacing +- semi_wheelbase).
    R, a, b = WHEEL_RADIUS, vehicle_value("geometry", "bogie_semi_spacing_m"), vehicle_value("geometry", "semi_wheelbase_m")
    w = 0.9 * R  # the wheels of a bogie 2w = 1.8 R apart
    c.append(Case("wheels of a bogie closer than a diameter", run("--set", "vehicle.geometry.semi_wheelbase_m=%r" % w),
                  {"s.yaml": scenario()}, where=CMD, key="vehicle.geometry.semi_wheelbase_m",
                  expect=[r"wheels wheel1 and wheel3 run on the same rail %.3f m apart" % (2 * w),
                          r"less than a wheel's diameter \(2 x geometry\.wheel_radius_m = %s m\)" % re.escape(repr(2 * R))]))
    t = scenario("  geometry:\n    semi_wheelbase_m: %r\n" % a)
    c.append(Case("two wheelsets at one place", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "semi_wheelbase_m"), key="vehicle.geometry.semi_wheelbase_m",
                  expect=[r"wheels wheel3 and wheel5 run on the same rail 0\.000 m apart"]))
    c.append(Case("wheels larger than the wheelbase", info("--set", "vehicle.geometry.wheel_radius_m=%r" % (1.01 * b)),
                  {"s.yaml": scenario()}, where=CMD, key="vehicle.geometry.wheel_radius_m",
                  expect=[r"run on the same rail %.3f m apart" % (2 * b)]))
    c.append(Case("accepted: the wheels of a bogie a diameter and a bit apart",
                  info("--set", "vehicle.geometry.semi_wheelbase_m=%r" % (1.01 * R)), {"s.yaml": scenario()}, code=0))
    t = re.sub(r"^    - \{name: wheel\d.*\n", "", VEHICLE_TEXT, flags=re.M)
    refused("no wheels on the rails", t, line_of(t, "  connections:"), "layout.connections",
            [r"no connection acts on the rails: expected at least one connection of law 'wheel-rail'"])
    wheel1 = "    - {name: wheel1, law: wheel-rail, params: contact, between: [wheelset1], at: [wheelset1.x,"
    t = vehicle_with(wheel1, "    - {name: wheel1, law: wheel-rail, params: contact, between: [wheelset1], at: [wheelset2.x,")
    refused("two wheels at one place in the layout", t, line_of(t, "name: wheel3,"), "layout.connections[23].at",
            [r"wheels wheel1 and wheel3 run on the same rail 0\.000 m apart"])

    # Every body held, through connections, by a wheel on the rails: else it falls freely.
    loose = "    - {name: loose, kind: axlebox, inertia: axlebox, x: 0, y: 0, z: 1}\n"
    t = VEHICLE_TEXT.replace("  connections:", loose + "  connections:", 1)
    n_bodies = len(re.findall(r"^    - \{name: \w+, kind:", VEHICLE_TEXT, re.M))
    refused("a body connected to nothing", t, line_of(t, "name: loose"), "layout.bodies[%d]" % (n_bodies + 1),
            [r"body 'loose' is held by nothing", r"would fall freely"])
    for name, pattern in (("no bearings: the axle boxes and all above them unheld", r"bearing\d"),
                          ("no secondary suspension: the car body unheld", r"secondary\d")):
        t = re.sub(r"^    - \{name: %s,.*\n" % pattern, "", VEHICLE_TEXT, flags=re.M)
        refused(name, t, line_of(t, "name: carbody,"), "layout.bodies[1]", [r"body 'carbody' is held by nothing"])

    # A defect wider than the surface it is on.
    cos_k = math.cos(math.radians(BEARING["kinematic_contact_angle_deg"]))
    small = 10.0
    circ = math.pi * small
    body = ("  bearing:\n    roller_diameter_mm: %g\nbearing:\n  model: paper\n"
            "fault:\n  type: roller\n  width_mm: 40\n" % small)
    t = scenario(body)
    c.append(Case("roller defect wider than the roller's circumference", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "width_mm"), key="fault.width_mm",
                  expect=[r"circumference", r"%.2f mm" % circ]))
    pd, rd = 12.0, 3.0
    inner = math.pi * (pd - rd * cos_k)
    body = ("  bearing:\n    pitch_diameter_mm: %g\n    roller_diameter_mm: %g\n    rollers_per_row: 6\n"
            "bearing:\n  model: hertz-roller\nfault:\n  type: inner\n  width_mm: %g\n" % (pd, rd, math.ceil(inner)))
    t = scenario(body)
    c.append(Case("inner race defect longer than the race", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "width_mm"), key="fault.width_mm", expect=[r"inner race", r"%.2f mm" % inner]))
    outer = math.pi * (pd + rd * cos_k)
    body = body.replace("type: inner", "type: outer").replace("width_mm: %g" % math.ceil(inner),
                                                              "width_mm: %g" % math.ceil(outer))
    t = scenario(body)
    c.append(Case("outer race defect longer than the race", info(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "width_mm"), key="fault.width_mm", expect=[r"outer race", r"%.2f mm" % outer]))
    c.append(Case("accepted: roller defect just narrower than the roller's circumference", info(),
                  {"s.yaml": scenario("  bearing:\n    roller_diameter_mm: %g\nbearing:\n  model: paper\n"
                                      "fault:\n  type: roller\n  width_mm: %g\n" % (small, math.floor(circ)))},
                  code=0))

    # Contact, layout and the file as a whole.
    old = vehicle_entry("contact", "profile")
    for new, key, exp in (("  profile: {value: flat, source: x}", "contact.profile", r"'flat' is not one of: worn, conical"),
                          ("  profile: {value: worn, source: x}\n  G_m_per_N2_3: {value: -1, source: x}",
                           "contact.G_m_per_N2_3", r"> 0")):
        t = vehicle_with(old, new)
        refused(new.strip().split("\n")[-1], t, line_of(t, new.split("\n")[-1]), key, [exp])
    t = vehicle_with(old, "  G_m_per_N2_3: {value: 4.0e-8, source: x}")
    refused("contact profile left out", t, None, "contact.profile", [r"missing parameter"])
    layout_at = VEHICLE_TEXT.index("\nlayout:")
    refused("no layout", VEHICLE_TEXT[:layout_at + 1], None, "layout", [r"missing: the vehicle's bodies"])
    b1 = "    - {name: bogie1, kind: bogie,"
    for old_s, new_s, key, exp in (
            (b1, "    - {name: bogie1, kind: tram,", "layout.bodies[2].kind", r"'tram' is not one of: carbody"),
            (b1, "    - {name: carbody, kind: bogie,", "layout.bodies[2].name", r"'carbody' is used twice"),
            ("x: geometry.bogie_semi_spacing_m, y: 0, z: bogie.height_m}",
             "x: geometry.bogie_spacing_m, y: 0, z: bogie.height_m}", "layout.bodies[2].x",
             r"'geometry\.bogie_spacing_m' is neither a vehicle parameter"),
            ("{name: secondary1, law: spring-damper,", "{name: secondary1, law: spring,",
             "layout.connections[1].law", r"'spring' is not one of"),
            ("between: [carbody, bogie1], at: [bogie1.x, geometry.secondary_semi_span_m",
             "between: [carbody, bogie9], at: [bogie1.x, geometry.secondary_semi_span_m",
             "layout.connections[1].between", r"no body 'bogie9'")):
        assert VEHICLE_TEXT.count(old_s) >= 1, old_s
        t = VEHICLE_TEXT.replace(old_s, new_s, 1)
        refused("layout: " + key, t, line_of(t, new_s), key, [exp])
    refused("empty vehicle file", "", None, None, [r"the vehicle file is empty"])
    c.append(Case("the scenario as its own vehicle file", run(), {"s.yaml": "vehicle:\n  file: s.yaml\n"},
                  where="s.yaml", line=1, key="vehicle", expect=[r"unknown key 'vehicle'; allowed at the top level: carbody"]))
    refused("vehicle file a sequence", "- 1\n", 1, None, [r"expected a mapping"])
    t = VEHICLE_TEXT.replace("carbody:\n  mass_kg:", "carbody:\n   mass_kg:", 1)
    refused("vehicle file with a syntax error", t, None, None, [r"YAML syntax error"])
    latin = VEHICLE_TEXT.encode("latin-1", "replace")
    first = next(i for i, b in enumerate(latin) if b >= 0x80)
    c.append(Case("vehicle file in Latin-1", run(), {"s.yaml": S, "v.yaml": latin}, where="v.yaml",
                  line=latin.count(b"\n", 0, first) + 1, expect=[r"not valid UTF-8 \(byte \\x%02x\)" % latin[first]]))
    t = scenario("  yaw_damper: {damping_N_s_per_m: 1000, series_stiffness_N_per_m: 1.0e+7}\n")
    c.append(Case("yaw damper for a layout without one", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "yaw_damper"), key="vehicle.yaw_damper",
                  expect=[r"unknown key 'yaw_damper'; allowed in 'vehicle': file, carbody"]))
    ends = VEHICLE_TEXT.index("\ncar_ends:")
    no_ends = VEHICLE_TEXT[:ends] + VEHICLE_TEXT[VEHICLE_TEXT.index("\ncoupler:"):]
    t = scenario("  car_ends: {length_m: 25}\n", vehicle="v.yaml")
    c.append(Case("car ends half given in the scenario", run(), {"s.yaml": t, "v.yaml": no_ends}, where="s.yaml",
                  line=line_of(t, "car_ends"), key="vehicle.car_ends.coupler_height_m",
                  expect=[r"the vehicle file has no 'car_ends'", r"length_m, coupler_height_m"]))
    with open(os.path.join(SOURCE, "data", "vehicles", "crh380a_like.yaml"), encoding="utf-8") as f:
        crh_text = f.read()
    curve = "force_N: {value: [0, 9810, 19600.2]"
    assert crh_text.count(curve) == 1
    for new, key, exp in (("force_N: {value: [0, 9810, 9810]", "yaw_damper.force_N", r"forces must increase strictly"),
                          ("force_N: {value: [0, 9810]", "yaw_damper.force_N", r"lists of one length"),
                          ("force_N: {value: 9810", "yaw_damper.force_N", r"expected a list of numbers"),
                          ("force_N: {value: [0, 9810, 2.0e+7]", "yaw_damper.force_N.3", r"\[-1e\+07, 1e\+07\]|-10000000")):
        t = crh_text.replace(curve, new)
        refused("yaw damper curve: " + key + " " + new, t, line_of(t, new), key, [exp])
    t = scenario("  yaw_damper: {velocity_m_per_s: [0, 0.2, 0.1]}\n", vehicle=os.path.join(SOURCE, "data", "vehicles",
                                                                                          "crh380a_like.yaml"))
    c.append(Case("yaw damper curve's velocities out of order", run(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "velocity_m_per_s"), key="vehicle.yaw_damper.velocity_m_per_s",
                  expect=[r"the velocities must increase strictly \(point 3\)"]))
    t = vehicle_with("\nsecondary:", "\nspare:\n  kx_N_per_m: {value: 1, source: here}\nsecondary:")
    refused("a group no connection reads", t, line_of(t, "spare:"), "spare",
            [r"no connection of the layout reads group 'spare'"])
    c.append(Case("vehicle file over 1 MiB", run(), {"s.yaml": S, "v.yaml": VEHICLE_TEXT + "#" * (1 << 20) + "\n"},
                  where="v.yaml", expect=[r"at most 1 MiB"]))
    return c


# ------------------------------------------------------------------------------------------------
# 4. --set KEY=VALUE


def set_cases():
    c = []

    def refused(name, s, key, expect, args=None):
        c.append(Case(name, (args or run)("--set", s) if not isinstance(s, list) else run(*s),
                      {"s.yaml": scenario("speed_kmh: 300\n")}, where=CMD, key=key, expect=expect))

    refused("no '='", "speed_kmh", None, [r"expected KEY=VALUE with a dotted key"])
    refused("empty key", "=300", None, [r"KEY=VALUE"])
    refused("trailing dot", "track.=3", "track.", [r"KEY=VALUE"])
    refused("empty part", "track..seed=3", "track..seed", [r"KEY=VALUE"])
    refused("unknown key", "speed=300", "speed", [r"unknown key 'speed'"])
    refused("unknown nested key", "track.sed=3", "track.sed", [r"unknown key", r"seed"])
    refused("unknown vehicle group", "vehicle.carbodyy.mass_kg=1", "vehicle.carbodyy", [r"unknown key"])
    refused("unknown vehicle key", "vehicle.carbody.mas_kg=1", "vehicle.carbody.mas_kg", [r"unknown key"])
    refused("text for a number", "speed_kmh=fast", "speed_kmh", [r"expected a number, got 'fast'"])
    refused("empty value", "speed_kmh=", "speed_kmh", [r"expected a number, got nothing"])
    refused("quoted number", 'speed_kmh="350"', "speed_kmh", [r"quoted string"])
    refused("sequence for a number", "speed_kmh=[1]", "speed_kmh", [r"got a sequence"])
    refused("syntax error", "output.channels=[a, b", "output.channels", [r"YAML syntax error"])
    refused("anchor", "speed_kmh=&a 300", "speed_kmh", [r"anchors and aliases"])
    refused("alias", "speed_kmh=*a", "speed_kmh", [r"anchors and aliases"])
    refused("tag", "speed_kmh=!!float 300", "speed_kmh", [r"tags"])
    refused("two documents", "speed_kmh=1\n---\n2", "speed_kmh", [r"more than one YAML document"])
    refused("duplicate key in the value", "track={seed: 1, seed: 2}", "track.seed", [r"duplicate key"])
    refused("key below a number", "speed_kmh.x=1", "speed_kmh.x", [r"'speed_kmh' is not a mapping"])
    # A faults list's items by their number from 1: only the items it has.
    two = scenario("bearing:\n  model: paper\nfaults:\n  - {type: outer, bearing: 1}\n  - {type: inner, bearing: 6}\n")
    for n, what in (("3", "past the end"), ("0", "numbered from 0")):
        c.append(Case("list item " + what, run("--set", "faults.%s.width_mm=1" % n), {"s.yaml": two}, where=CMD,
                      key="faults.%s.width_mm" % n, expect=[r"'faults' is a list of 2 items, numbered from 1: expected "
                                                            r"1 to 2 after it, got '%s'" % n]))
    refused("section set to a number", "track=5", "track", [r"expected a mapping"])
    refused("control character", "speed_kmh=3\x010", "speed_kmh", [r"control character \(byte \\x01\)"])
    refused("nesting too deep", "output.channels=[[[[[[[[[a]]]]]]]]]", "output.channels", [r"nesting deeper than 8"])
    refused("out of range", "fault.bearing=9", "fault.bearing", [r"\[1, 8\]"])
    refused("negative mass", "vehicle.carbody.mass_kg=-5", "vehicle.carbody.mass_kg", [r"must be > 0"])
    refused("sample rate too low", "output.sample_rate_hz=%d" % (math.floor(2.5 * bpfi(300)) - 1),
            "output.sample_rate_hz", [r"%.1f Hz" % (2.5 * bpfi(300))])
    # Between the bounds at 300 and at 500 km/h: the file's rate is refused once --set raises the speed,
    # named at the key set last.
    rate = round(2.5 * (bpfi(300) + bpfi(500)) / 2)
    t = scenario("speed_kmh: 300\noutput:\n  sample_rate_hz: %d\n" % rate)
    c.append(Case("speed raises the sample rate's bound", run("--set", "speed_kmh=500"), {"s.yaml": t},
                  where=CMD, key="speed_kmh",
                  expect=[r"sample_rate_hz %d Hz is too low" % rate, r"%.1f Hz" % (2.5 * bpfi(500))]))
    c.append(Case("accepted: the same rate at 300 km/h", info(), {"s.yaml": t}, code=0))
    refused("missing vehicle file", "vehicle.file=nowhere.yaml", "vehicle.file", [r"nowhere\.yaml' does not exist"])
    refused("unknown channel", "output.channels=[nope]", "output.channels", [r"'nope'"])
    # Invalid UTF-8 on the command line: passed as bytes.
    c.append(Case("invalid UTF-8", ["run", "{d}/s.yaml", "--set", b"track.spectrum=caf\xe9", "--out", "{d}/out"],
                  {"s.yaml": scenario()}, where=CMD, key="track.spectrum", expect=[r"not valid UTF-8 \(byte \\xe9\)"]))
    c.append(Case("--set without a value", ["run", "{d}/s.yaml", "--out", "{d}/out", "--set"],
                  {"s.yaml": scenario()}, expect=[r"--set", r"hstdyn --help"]))
    # A later --set wins over an earlier one: the bad one is overridden, the run is accepted.
    c.append(Case("accepted: a bad --set overridden by a later one", info("--set", "speed_kmh=0", "--set", "speed_kmh=300"),
                  {"s.yaml": scenario()}, code=0))
    return c


# ------------------------------------------------------------------------------------------------
# 5. Output paths


def output_cases():
    c = []
    S = {"s.yaml": scenario()}
    home_env = {"HOME": "{d}/home"}
    track = lambda out, *x: ["track", "{d}/s.yaml"] + SHORT + list(x) + ["--out", out]
    spec = lambda out, *x: ["spectrum", "{d}/ts.csv", "--channel", "a"] + list(x) + ["--out", out]
    ts = {"ts.csv": csv_text(series())}

    def refused(name, args, expect, files=None, env=None):
        f = dict(S)
        f.update(files or {})
        c.append(Case(name, args, f, where=CMD, key="--out", expect=expect, env=env))

    refused("empty --out", ["run", "{d}/s.yaml", "--out", ""], [r"is empty: expected a path"])
    refused("--out the working directory", ["run", "{d}/s.yaml", "--out", "."], [r"is the working directory"])
    refused("--out the working directory, spelled with a slash", ["run", "{d}/s.yaml", "--out", "./"],
            [r"working directory"])
    refused("--out the parent of the working directory", ["run", "{d}/s.yaml", "--out", ".."],
            [r"is an ancestor of the working directory"])
    refused("--out /", ["run", "{d}/s.yaml", "--out", "/"], [r"is the root directory"])
    refused("--out through a symlink to the working directory", ["run", "{d}/s.yaml", "--out", "{d}/here"],
            [r"working directory"], files={"here": Link(".")})
    refused("--out in a missing directory", run(out="no/such/out"), [r"the directory '.*no/such' does not exist"])
    refused("--out below a regular file", run(out="f.txt/out"), [r"'.*f\.txt' is not a directory"],
            files={"f.txt": "mine\n"})
    refused("--out a regular file", run(out="f.txt"), [r"exists and is not a directory"], files={"f.txt": "mine\n"})
    refused("--out a directory of other files", run(out="mine"), [r"is not empty and is not hstdyn's output"],
            files={"mine": Dir(), "mine/notes.txt": "keep me\n"})
    refused("--out a directory of other files, with --force", run("--force", out="mine"),
            [r"not .*hstdyn|never"], files={"mine": Dir(), "mine/notes.txt": "keep me\n"})
    refused("--out a dangling symlink", run(out="link"), [r"symbolic link to a missing target"],
            files={"link": Link("gone")})
    refused("--out a name too long", run(out="n" * 300), [r"has a name of 300 bytes .*at most 255"])
    refused("--out below a directory name too long", run(out="n" * 256 + "/out"), [r"has a name of 256 bytes"])
    refused("--out a name too long for the files beside it", run(out="n" * 250),
            [r"has a name of 250 bytes; at most \d+ are allowed here"])
    refused("--out the home directory", ["run", "{d}/s.yaml", "--out", "{d}/home"], [r"is a home directory"],
            files={"home": Dir()}, env=home_env)
    refused("--out an ancestor of the home directory", ["run", "{d}/s.yaml", "--out", "{d}/h"],
            [r"contains the home directory"], files={"h": Dir(), "h/home": Dir()}, env={"HOME": "{d}/h/home"})
    refused("track --out a directory", track("{d}/tdir"), [r"is a directory; expected a file name"],
            files={"tdir": Dir()})
    refused("track --out a file it did not write", track("{d}/t.csv", "--force"),
            [r"is not a track profile written by hstdyn track", r"never replaces it"],
            files={"t.csv": "distance_m,mine\n1,2\n"})
    refused("track --out a FIFO", track("{d}/fifo"), [r"exists and is not a regular file"], files={"fifo": Fifo()})
    refused("track --out a profile without --force", track("{d}/t.csv"), [r"give --force to replace it"],
            files={"t.csv": "distance_m,left_vertical_m,right_vertical_m,left_lateral_m,right_lateral_m\n0,0,0,0,0\n"})
    refused("spectrum --out a file it did not write", spec("{d}/o.csv", "--force"),
            [r"is not a spectrum written by hstdyn spectrum"], files=dict(ts, **{"o.csv": "frequency_hz,mine\n"}))
    refused("spectrum --out the time series itself", spec("{d}/ts.csv", "--force"),
            [r"is not a spectrum written by hstdyn spectrum"], files=ts)
    c.append(Case("run --out an earlier run without --force", run(out="prev"), S, where=CMD, key="--out",
                  expect=[r"give --force to replace it"], prepare=run(out="prev")))
    refused("sweep --out a regular file", ["sweep", "{d}/sw.yaml", "--out", "{d}/f.txt"], [r"not a directory"],
            files={"sw.yaml": "scenario: s.yaml\ngrid: {speed_kmh: [200, 300]}\n", "f.txt": "mine\n"})
    c.append(Case("--out missing", ["run", "{d}/s.yaml"], S, expect=[r"--out is required"]))
    c.append(Case("track staging name taken by a directory", track("{d}/t.csv"),
                  dict(S, **{".t.csv.hstdyn-partial": Dir(), ".t.csv.hstdyn-partial/x": "mine\n"}), where=CMD,
                  key="--out", expect=[r"is not a file hstdyn wrote; move it away"]))
    c.append(Case("--out in a read-only directory", run(out="ro/out"), dict(S, ro=Dir(0o555)), where=CMD, key="--out",
                  expect=[r"no write access"], as_unprivileged=True))
    return c


# ------------------------------------------------------------------------------------------------
# 6. Stop signals: a run stopped by SIGINT, SIGTERM or SIGHUP leaves nothing, and an earlier output
# it was to replace stays as it was.


def stop_when_staging(name):
    """Sends `sig` once the command has claimed its target (its staging entry exists)."""
    def stop(proc, d, sig):
        staging = os.path.join(d, "." + name + ".hstdyn-partial")
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60 and proc.poll() is None:
            if os.path.exists(staging):
                time.sleep(0.05)
                proc.send_signal(sig)
                return True
            time.sleep(0.002)
        return False
    return stop


def signal_cases():
    c = []
    long_run = ["--set", "duration_s=5"]
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        n = signal.Signals(sig).name
        c.append(Case("run stopped by %s" % n, run(*long_run), {"s.yaml": scenario()}, code=128 + sig,
                      expect=[r"stopped by %s at t = " % n, r"nothing was written"],
                      stop=(stop_when_staging("out"), sig), timeout=120))
    prev = {"s.yaml": scenario()}
    c.append(Case("run --force over an earlier run, stopped by SIGTERM", run(*long_run, "--force", out="prev"),
                  prev, code=128 + signal.SIGTERM, expect=[r"stopped by SIGTERM", r"nothing was written"],
                  stop=(stop_when_staging("prev"), signal.SIGTERM), timeout=120))
    c[-1].prepare = run(out="prev")
    c.append(Case("npy run stopped by SIGINT", run(*long_run, "--set", "output.format=npy"), {"s.yaml": scenario()},
                  code=128 + signal.SIGINT, expect=[r"stopped by SIGINT"],
                  stop=(stop_when_staging("out"), signal.SIGINT), timeout=120))
    c.append(Case("hertz-roller run stopped by SIGHUP",
                  run("--set", "duration_s=2", "--set", "bearing.model=hertz-roller"), {"s.yaml": scenario()},
                  code=128 + signal.SIGHUP, expect=[r"stopped by SIGHUP"],
                  stop=(stop_when_staging("out"), signal.SIGHUP), timeout=120))
    # stability writes no file: stopped a while into its work, it prints nothing (run_case checks stdout).
    # 900 speeds take half a minute; on the paper's vehicle (critical near 116 km/h) the nonlinear
    # continuation's runs of 6 s and more take several seconds after the linear second.
    full3d = {"s.yaml": scenario("model: full3d\n")}
    for sig, extra in ((signal.SIGINT, ["--speeds", "50:500:0.5"]), (signal.SIGTERM, ["--speeds", "50:500:0.5"]),
                       (signal.SIGTERM, ["--nonlinear", "--speeds", "50:150:50"])):
        n = signal.Signals(sig).name
        c.append(Case("stability%s stopped by %s" % (" --nonlinear" if "--nonlinear" in extra else "", n),
                      ["stability", "{d}/s.yaml"] + extra, full3d, code=128 + sig,
                      expect=[r"stopped by %s; nothing was written" % n], stop=(stop_after(2.0), sig), timeout=120))
    return c


def stop_after(seconds):
    """Sends `sig` once the command has run for `seconds` (it has installed its handlers and is at work)."""
    def stop(proc, d, sig):
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            if proc.poll() is not None:
                return False
            time.sleep(0.01)
        proc.send_signal(sig)
        return True
    return stop


# ------------------------------------------------------------------------------------------------
# 7. spectrum: time series that are not what hstdyn run writes, and bad options


def spectrum_cases():
    c = []
    good = csv_text(series())

    def refused(name, files, key, expect, args=None, line=None):
        src = next(iter(files)) if files else "ts.csv"
        c.append(Case(name, args or spectrum(src, "--channel", "a"), files, where=src, line=line, key=key,
                      expect=expect))

    refused("empty CSV", {"ts.csv": ""}, None, [r"empty file: expected a header row"], line=1)
    refused("first column not time_s", {"ts.csv": csv_text(series(), header="t,a")}, None,
            [r"expected the first column to be time_s"], line=1)
    refused("channel not in the header", {"ts.csv": good}, "b", [r"no such channel in the header; expected one of: a$"],
            args=spectrum("ts.csv", "--channel", "b"), line=1)
    refused("empty channel name", {"ts.csv": good}, "", [r"no such channel in the header; expected one of: a"],
            args=spectrum("ts.csv", "--channel", ""), line=1)
    c[-1].key = None
    refused("time_s as the channel", {"ts.csv": good}, "time_s", [r"no such channel"],
            args=spectrum("ts.csv", "--channel", "time_s"), line=1)
    refused("15 samples", {"ts.csv": csv_text(series(15))}, None, [r"fewer than 16 samples"])
    refused("header only", {"ts.csv": "time_s,a\n"}, None, [r"fewer than 16 samples"])
    c.append(Case("accepted: 16 samples", spectrum("ts.csv", "--channel", "a"), {"ts.csv": csv_text(series(16))},
                  code=0, writes=["spec.csv"]))
    refused("a channel named twice", {"ts.csv": csv_text([(t, v, v) for t, v in series()], header="time_s,a,a")},
            "a", [r"the header names this channel twice \(columns 2 and 3\)"], line=1)
    bad = good.splitlines()
    bad[10] = bad[10].split(",")[0] + ",abc"
    refused("a value that is not a number", {"ts.csv": "\n".join(bad) + "\n"}, "a",
            [r"column 2: 'abc' is not a number"], line=11)
    bad = good.splitlines()
    bad[5] += ",7"
    refused("a row with a column too many", {"ts.csv": "\n".join(bad) + "\n"}, None,
            [r"expected 2 columns, found more"], line=6)
    bad = good.splitlines()
    bad[7] = bad[7].split(",")[0]
    refused("a row with a column too few", {"ts.csv": "\n".join(bad) + "\n"}, None,
            [r"expected 2 or more columns, found 1"], line=8)
    bad = good.splitlines()
    bad[9] = bad[9].split(",")[0] + ",nan"
    refused("NaN value", {"ts.csv": "\n".join(bad) + "\n"}, "a", [r"column 2 is not finite"], line=10)
    bad = good.splitlines()
    bad[12] = bad[12].split(",")[0] + ",1e999"
    refused("value beyond a double", {"ts.csv": "\n".join(bad) + "\n"}, "a", [r"is not a number|not finite|range"],
            line=13)
    rows = series()
    refused("time going backwards", {"ts.csv": csv_text(list(reversed(rows)))}, "time_s",
            [r"the time column does not increase"], line=3)
    rows = series()
    rows[20] = (rows[20][0] + 0.0004, rows[20][1])
    refused("non-uniform sampling", {"ts.csv": csv_text(rows)}, "time_s", [r"the sampling is not uniform"],
            line=22)
    text = csv_text(rows)
    lines = text.split("\n")
    text = "\n".join(lines[:5] + ["", ""] + lines[5:])
    refused("non-uniform sampling after blank lines", {"ts.csv": text}, "time_s", [r"not uniform"], line=24)
    refused("time step of a subnormal", {"ts.csv": csv_text([(k * 5e-324, 0.0) for k in range(20)])}, "time_s",
            [r"gives no finite sample rate"])
    crlf_bad = csv_text(rows, eol="\r\n")
    refused("CRLF series, non-uniform", {"ts.csv": crlf_bad}, "time_s", [r"not uniform"], line=22)
    refused("CR line ends", {"ts.csv": good.replace("\n", "\r")}, None, [r"CR line ends|carriage return"])
    b = good.encode()
    b = b[:200] + b"\x00\x01" + b[200:]
    refused("NUL bytes", {"ts.csv": b}, None, [r"\\x00"])
    refused("binary file", {"ts.csv": bytes(range(256)) * 8}, None, [r"expected the first column to be time_s"],
            line=1)
    refused("a line over the longest accepted", {"ts.csv": "time_s,a\n" + "1" * (1 << 21) + "\n"}, None,
            [r"the line is longer than"], line=2)
    refused("missing file", {}, None, [r"does not exist"], args=spectrum("ts.csv", "--channel", "a"))
    refused("a directory", {"ts.csv": Dir()}, None, [r"not a regular file: it is a directory"])
    refused("a FIFO", {"ts.csv": Fifo()}, None, [r"not a regular file: it is a FIFO"])
    refused("UTF-16 CSV", {"ts.csv": ("\ufeff" + good).encode("utf-16-le")}, None,
            [r"the file is UTF-16 text", r"expected a CSV file in ASCII or UTF-8"], line=1)

    def accepted_like(name, text):
        """The spectrum of `text` is the spectrum of the plain LF file, byte for byte."""
        def same(d, r):
            ref = os.path.join(d, "ref.csv")
            p = subprocess.run([HSTDYN, "spectrum", os.path.join(d, "lf.csv"), "--channel", "a", "--out", ref],
                               capture_output=True, text=True, timeout=30)
            if p.returncode != 0:
                return ["the plain file was refused: " + p.stderr]
            with open(ref, "rb") as f1, open(os.path.join(d, "spec.csv"), "rb") as f2:
                return [] if f1.read() == f2.read() else ["the spectrum differs from the plain file's"]
        c.append(Case(name, spectrum("ts.csv", "--channel", "a"), {"ts.csv": text, "lf.csv": good}, code=0,
                      check=same))
        c[-1].writes = ["spec.csv"]

    accepted_like("accepted: CRLF series", good.replace("\n", "\r\n"))
    accepted_like("accepted: series with a UTF-8 byte order mark", "\ufeff" + good)

    # .npy files: written by NumPy, then damaged.
    npy = npy_bytes(series())
    h0, h1 = npy_header_span(npy)
    refused(".npy with a damaged magic", {"ts.npy": b"\x93NUMPZ" + npy[6:]}, None,
            [r"damaged \.npy|not a \.npy"])
    refused(".npy whose magic lost its first byte", {"ts.npy": b"?" + npy[1:]}, None, [r"\.npy"])
    broken = npy[:h0] + npy[h0:h1].replace(b"'descr':", b"'descr' ") + npy[h1:]
    refused(".npy with a damaged header dict", {"ts.npy": broken}, "descr", [r"damaged \.npy header", r"expected ':'"])
    broken = npy[:h0] + npy[h0:h1].replace(b"'shape': (64,)", b"'shape': (6x,)") + npy[h1:]
    refused(".npy with a damaged shape", {"ts.npy": broken}, "shape", [r"damaged \.npy header"])
    broken = npy[:h0] + npy[h0:h1].replace(b"}", b" ") + npy[h1:]
    refused(".npy header without its closing brace", {"ts.npy": broken}, None, [r"damaged \.npy header"])
    refused(".npy, damaged, named .csv", {"ts.csv": npy[:h0] + b"\xff" * (h1 - h0) + npy[h1:]}, None,
            [r"damaged \.npy header"])
    refused(".npy header length past the end", {"ts.npy": npy[:8] + b"\xff\xff" + npy[10:]}, None,
            [r"truncated in its header"])
    refused(".npy cut in its preamble", {"ts.npy": npy[:7]}, None, [r"truncated in its preamble"])
    refused(".npy version 3.0", {"ts.npy": npy[:6] + b"\x03\x00" + npy[8:]}, None,
            [r"version 3\.0 is not supported"])
    refused(".npy with its last row cut", {"ts.npy": npy[:-8]}, None, [r"expected 64 rows of 2 float64 values"])
    refused(".npy of float32", {"ts.npy": npy_bytes(series(), dtype="<f4")}, None, [r"'<f4', expected '<f8'"])
    refused(".npy big-endian", {"ts.npy": npy_bytes(series(), dtype=">f8")}, None, [r"'>f8', expected '<f8'"])
    buf = io.BytesIO()
    np.save(buf, np.array(series()))
    refused(".npy plain 2-D array", {"ts.npy": buf.getvalue()}, "descr", [r"not a list of fields"])
    refused(".npy of 0 rows", {"ts.npy": npy_bytes([])}, None, [r"fewer than 16 samples"])
    broken = npy[:h0] + npy[h0:h1].replace(b"'fortran_order'", b"'fortran_orden'") + npy[h1:]
    refused(".npy header with an unknown key", {"ts.npy": broken}, "fortran_orden", [r"unexpected key 'fortran_orden'"])
    broken = npy[:h0] + npy[h0:h1].replace(b"('a', '<f8')", b"('time_s', '<f8')") + npy[h1:]
    refused(".npy with a field twice", {"ts.npy": broken}, "descr", [r"field 'time_s' is given twice"])
    broken = npy[:h0] + npy[h0:h1].replace(b"(64,)", b"(8,8)") + npy[h1:]
    refused(".npy of two dimensions", {"ts.npy": broken}, "shape", [r"more than one dimension"])
    refused(".npy of text renamed", {"ts.npy": good}, None, [r"not a \.npy file, or a damaged one"])
    refused(".npy with data after its rows", {"ts.npy": npy + b"\0" * 8}, None, [r"expected 64 rows"])
    refused(".npy of a subnormal time step", {"ts.npy": npy_bytes([(k * 5e-324, 0.0) for k in range(20)])},
            "time_s", [r"gives no finite sample rate"])
    refused(".npy without time_s", {"ts.npy": npy_bytes(series(), fields=("t", "a"))}, None,
            [r"no time_s field"])
    refused(".npy channel not a field", {"ts.npy": npy_bytes(series())}, "b",
            [r"no such channel among the \.npy array's fields; expected one of: a$"],
            args=spectrum("ts.npy", "--channel", "b"))
    rows = series()
    rows[30] = (rows[30][0], float("nan"))
    refused(".npy with a NaN", {"ts.npy": npy_bytes(rows)}, "a", [r"row 30: expected a finite number"])
    rows = series()
    rows[40] = (rows[40][0] + 0.0003, rows[40][1])
    refused(".npy non-uniform", {"ts.npy": npy_bytes(rows)}, "time_s", [r"row 40: the sampling is not uniform"])

    # Options.
    ts = {"ts.csv": csv_text(series(256))}
    opt = lambda *x: spectrum("ts.csv", "--channel", "a", *x)

    def option(name, args, key, expect, where=CMD):
        c.append(Case(name, args, ts, where=where, key=key, expect=expect))

    option("--envelope without --band", opt("--envelope"), "--band", [r"--envelope needs --band LO:HI"])
    option("--band not LO:HI", opt("--envelope", "--band", "abc"), "--band", [r"expected LO:HI in Hz"])
    option("--band upside down", opt("--envelope", "--band", "400:100"), "--band", [r"need 0 < LO < HI < 500"])
    option("--band above Nyquist", opt("--envelope", "--band", "100:600"), "--band", [r"half the sample rate"])
    option("--band from 0", opt("--envelope", "--band", "0:100"), "--band", [r"need 0 < LO"])
    option("--welch --nperseg longer than the series", opt("--welch", "--nperseg", "1000"), "--nperseg",
           [r"longer than the series \(256\)"])
    option("--segment-s longer than the series", opt("--segment-s", "1"), "--segment-s", [r"need 16 to the series' 256"])
    option("--segment-s under 16 samples", opt("--segment-s", "0.01"), "--segment-s", [r"is 10 samples; need 16"])
    c.append(Case("--nperseg 0", opt("--welch", "--nperseg", "0"), ts, expect=[r"--nperseg", r"a number > 0"]))
    c.append(Case("--segment-s negative", opt("--segment-s", "-1"), ts, expect=[r"--segment-s"]))
    c.append(Case("--segment-s infinite", opt("--segment-s", "inf"), ts, expect=[r"--segment-s", r"a number > 0"]))
    c.append(Case("--segment-s NaN", opt("--segment-s", "nan"), ts, expect=[r"--segment-s", r"a number > 0"]))
    c.append(Case("--nperseg not a number", opt("--welch", "--nperseg", "many"), ts, expect=[r"--nperseg"]))
    c.append(Case("--channel missing", ["spectrum", "{d}/ts.csv", "--out", "{d}/spec.csv"], ts,
                  expect=[r"--channel is required"]))
    return c


# ------------------------------------------------------------------------------------------------
# 8. track: measured profiles and the track command


def track_cases():
    c = []
    S = scenario(MEASURED)
    good = profile_text()
    tr = lambda *x: ["track", "{d}/s.yaml"] + SHORT + list(x) + ["--out", "{d}/t.csv"]

    def refused(name, ptext, line, expect, args=None, key=None):
        c.append(Case(name, args or tr(), {"s.yaml": S, "p.csv": ptext}, where="p.csv", line=line, key=key,
                      expect=expect))

    lines = good.split("\n")

    def edit(i, text):
        L = list(lines)
        L[i] = text
        return "\n".join(L)

    refused("empty profile", "", None, [r"measured profile is empty"])
    refused("wrong header", good.replace("left_vertical_m", "left_m", 1), 1, [r"header must be 'distance_m,"])
    refused("one row", "\n".join(lines[:2]) + "\n", None, [r"at least 2 rows"])
    refused("distance going back", edit(100, lines[98]), 101, [r"distance_m must increase strictly"])
    s = float(lines[200].split(",")[0]) + 0.01
    refused("uneven spacing", edit(200, "%r,0,0" % s), 201, [r"not uniformly spaced"])
    refused("spacing below 1e-6 m", "distance_m,left_vertical_m,right_vertical_m\n0,0,0\n1e-8,0,0\n2e-8,0,0\n", 3,
            [r"at least 1e-06 m is accepted"])
    refused("distance beyond 1e7 m", edit(1, "-2e7,0,0"), 2, [r"beyond the \+-1e\+07 m"])
    refused("irregularity of 5 m", edit(50, lines[50].split(",")[0] + ",5,0"), 51,
            [r"5 m is beyond the \+-1 m", r"in metres"])
    refused("value not a number", edit(60, lines[60].split(",")[0] + ",x,0"), 61, [r"'x' is not a number"],
            key="left_vertical_m")
    refused("row with two columns", edit(70, lines[70].split(",")[0] + ",0"), 71, [r"expected 3 columns, found 2"])
    refused("row with four columns", edit(70, lines[70] + ",0"), 71, [r"expected 3 columns, found more"])
    refused("NaN irregularity", edit(80, lines[80].split(",")[0] + ",nan,0"), 81, [r"not finite"],
            key="left_vertical_m")
    short = "\n".join(lines[:200]) + "\n"
    c.append(Case("profile too short for the run", tr(), {"s.yaml": S, "p.csv": short}, where="s.yaml",
                  line=line_of(S, "file: p.csv"), key="track.file", expect=[r"the measured profile covers .* but this run needs"]))
    refused("CR line ends", good.replace("\n", "\r"), None, [r"CR line ends|carriage return"])
    c.append(Case("measured file missing", tr(), {"s.yaml": S}, where="s.yaml", line=line_of(S, "file: p.csv"),
                  key="track.file", expect=[r"measured profile '.*/p\.csv' does not exist"]))
    c.append(Case("measured file a directory", tr(), {"s.yaml": S, "p.csv": Dir()}, where="s.yaml",
                  line=line_of(S, "file: p.csv"), key="track.file", expect=[r"is not a regular file"]))
    c.append(Case("measured file missing, given by --set", tr("--set", "track.file=q.csv"), {"s.yaml": S},
                  where=CMD, key="track.file", expect=[r"q\.csv' does not exist"]))
    c.append(Case("accepted: a missing measured file on a disabled track", info("--set", "track.enabled=false"),
                  {"s.yaml": S}, code=0))
    c.append(Case("measured file over 64 MiB", tr(), {"s.yaml": S, "p.csv": "x" * ((64 << 20) + 1)}, where="p.csv",
                  expect=[r"at most 64 MiB"]))
    c.append(Case("run with a measured profile that is too short", run(), {"s.yaml": S, "p.csv": short},
                  where="s.yaml", line=line_of(S, "file: p.csv"), key="track.file", expect=[r"covers"]))
    t = scenario("track:\n  enabled: false\n")
    c.append(Case("track of a disabled track", tr(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "enabled"),
                  key="track.enabled", expect=[r"the track is disabled"]))
    # A path that is not UTF-8 cannot be written in YAML, which is; it comes from the scenario's
    # directory.
    c.append(Case("track.file in a directory whose name is not UTF-8",
                  ["track", b"{d}/d\xe9/s.yaml"] + SHORT + ["--out", "{d}/t.csv"],
                  {b"d\xe9/s.yaml": S, b"d\xe9/p.csv": good}, expect=[r"d\\xe9", r"is not valid UTF-8"]))
    c.append(Case("track with a bad --set", tr("--set", "track.seed=x"), {"s.yaml": scenario()}, where=CMD,
                  key="track.seed", expect=[r"expected an integer"]))
    t = scenario("track:\n  lambda_min_m: 0.001\n  spacing_m: 0.0001\n")
    c.append(Case("track: band below the spectrum's", tr(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "lambda_min"), key="track.lambda_min_m", expect=[r"outside \["]))

    def same_as_lf(d, r):
        ref = os.path.join(d, "ref.csv")
        s2 = os.path.join(d, "lf.yaml")
        p = subprocess.run([HSTDYN, "track", s2] + SHORT + ["--out", ref], capture_output=True, text=True,
                           timeout=60)
        if p.returncode != 0:
            return ["the LF profile was refused: " + p.stderr]
        with open(ref, "rb") as f1, open(os.path.join(d, "t.csv"), "rb") as f2:
            return [] if f1.read() == f2.read() else ["the profile read differs from the LF file's"]

    for name, text in (("accepted: CRLF profile", good.replace("\n", "\r\n")),
                       ("accepted: profile with a UTF-8 byte order mark", "\ufeff" + good)):
        c.append(Case(name, tr(), {"s.yaml": S, "p.csv": text, "lf.yaml": scenario(MEASURED.replace("p.csv", "lf.csv")),
                                   "lf.csv": good}, code=0, check=same_as_lf))
        c[-1].writes = ["t.csv"]
    return c


# ------------------------------------------------------------------------------------------------
# 9. sweep files: what export, merge and --resume read back from a sweep's directory, damaged or
# wrong-typed (each JSON file named at its line and key), and their options; stopped by signals


SWEEP_TEXT = ("scenario: %s\nset: {duration_s: 0.6, track.runin_m: 10, bearing.model: paper, "
              "output.channels: [axlebox1_az, bogie1_az]}\nsummary: {channels: [axlebox1_az, bogie1_az]}\n"
              "grid: {speed_kmh: [250, 350], fault.type: [outer, inner]}\n" % DEFAULT)
SWEEP_S = 0.6  # every run's recorded length, from duration_s above
MANY_TEXT = ("scenario: %s\nset: {duration_s: 0.05, track.runin_m: 10, bearing.model: paper, "
             "output.channels: [axlebox1_az]}\nsummary: {channels: [axlebox1_az]}\n"
             "grid: {speed_kmh: [200, 210, 220, 230, 240, 250, 260, 270, 280, 290], fault.width_mm: [1, 2, 3, 4]}\n"
             % DEFAULT)
# name -> (sweep text, extra arguments): the finished sweep directories the cases copy.
TEMPLATES = {"sw": (SWEEP_TEXT, []), "s0": (SWEEP_TEXT, ["--shard", "0/2"]), "s1": (SWEEP_TEXT, ["--shard", "1/2"]),
             "k0": (MANY_TEXT, ["--shard", "0/2"]), "k1": (MANY_TEXT, ["--shard", "1/2"])}
_templates = {}
_templates_lock = threading.Lock()


def template(name):
    """A finished sweep directory, made once per process (and removed at its exit)."""
    with _templates_lock:
        if name not in _templates:
            if "root" not in _templates:
                _templates["root"] = tempfile.mkdtemp(prefix="hstdyn_bad_input_sweeps_")
                atexit.register(shutil.rmtree, _templates["root"], True)
            root = _templates["root"]
            text, extra = TEMPLATES[name]
            src = os.path.join(root, name + ".yaml")
            with open(src, "w") as f:
                f.write(text)
            r = subprocess.run([HSTDYN, "sweep", src, "--out", os.path.join(root, name), "-j", "2"] + extra,
                               capture_output=True, timeout=300)
            if r.returncode != 0:
                raise RuntimeError("making the sweep %s: exit %d: %s" % (name, r.returncode, r.stderr.decode()))
            _templates[name] = os.path.join(root, name)
        return _templates[name]


def with_sweeps(names, *damages, then=None):
    """A `prepare` for a case: copies of the finished sweeps `names` and sw.yaml in its directory,
    then each damage(d) applied, then the command `then` (an earlier output to leave alone)."""
    def prepare(d):
        for n in names:
            shutil.copytree(template(n), os.path.join(d, n), symlinks=True)
        with open(os.path.join(d, "sw.yaml"), "w") as f:
            f.write(SWEEP_TEXT)
        for damage in damages:
            damage(d)
        if then:
            r = subprocess.run([HSTDYN] + [subst(a, d) for a in then], cwd=d, capture_output=True, timeout=120)
            if r.returncode != 0:
                raise RuntimeError("preparing: exit %d: %s" % (r.returncode, r.stderr.decode()))
    return prepare


def run_id_of(d, sweep, k):
    """The id of run k, from the sweep's plan (line k + 2)."""
    with open(os.path.join(d, sweep, "plan.jsonl")) as f:
        return json.loads(f.read().split("\n")[k + 1])["id"]


def rewrite(rel, fn, same_size=False):
    """A damage: the file at rel (a function of d and the sweep's run ids allowed: rel(d)) replaced by
    fn(bytes); same_size pads or cuts it to its old length (so that a marker's size still holds)."""
    def damage(d):
        p = os.path.join(d, rel(d) if callable(rel) else rel)
        with open(p, "rb") as f:
            old = f.read()
        new = fn(old)
        if same_size:
            new = (new.rstrip(b"\n") + b" " * len(old))[:len(old) - 1] + b"\n"
        with open(p, "wb") as f:
            f.write(new)
    return damage


def line(k, fn):
    """fn applied to line k (1-based) of a JSON Lines text."""
    def edit(b):
        lines = b.split(b"\n")
        lines[k - 1] = fn(lines[k - 1])
        return b"\n".join(lines)
    return edit


def setting(key, value):
    """A JSON text with the dotted key set to value (removed when value is DROP)."""
    def edit(b):
        j = json.loads(b)
        cur = j
        parts = key.split(".")
        for p in parts[:-1]:
            cur = cur[p]
        if value is DROP:
            del cur[parts[-1]]
        else:
            cur[parts[-1]] = value
        return json.dumps(j, separators=(",", ":")).encode()
    return edit


DROP = object()


def run_file(sweep, k, name):
    return lambda d: os.path.join(sweep, "runs", run_id_of(d, sweep, k), name)


def remove(rel):
    def damage(d):
        p = os.path.join(d, rel(d) if callable(rel) else rel)
        shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
    return damage


def stop_when_exists(rel):
    """Sends the signal as soon as rel (relative to the case's directory) exists."""
    def stop(proc, d, sig):
        p = os.path.join(d, rel)
        t0 = time.monotonic()
        while time.monotonic() - t0 < 60 and proc.poll() is None:
            if os.path.exists(p):
                proc.send_signal(sig)
                return True
            time.sleep(0.002)
        return False
    return stop


def export_windows(n_runs, n_channels, samples):
    """A check: ds.h5 holds a window per run of `samples` samples (read with h5py)."""
    def check(d, r):
        import h5py
        with h5py.File(os.path.join(d, "ds.h5"), "r") as h:
            shape = h["X"].shape
        return [] if shape == (n_runs, n_channels, samples) else ["X is %s, expected %s" %
                                                                  (shape, (n_runs, n_channels, samples))]
    return check


def sweep_file_cases():
    c = []
    export = ["sweep", "export", "{d}/sw", "--out", "{d}/ds.h5", "--window-s", "0.25", "--hop-s", "0.1"]
    manifest = "sw/manifest.jsonl"
    plan = "sw/plan.jsonl"
    damaged = r"the file is damaged"

    def refused(name, damages, where=None, ln=None, key=None, expect=(), args=export, sweeps=("sw",)):
        c.append(Case(name, args, prepare=with_sweeps(sweeps, *damages), where=where, line=ln, key=key,
                      expect=list(expect)))

    # manifest.jsonl, read by export: the line and the key at fault.
    m = lambda k, fn: rewrite(manifest, line(k, fn))
    refused("export: a {} line in the manifest", [m(2, lambda b: b"{}")], manifest, 2, "index", [r"missing", damaged])
    refused("export: an empty line in the manifest", [m(3, lambda b: b"")], manifest, 3, None, [r"empty"])
    refused("export: a manifest line cut short", [m(1, lambda b: b[:40])], manifest, 1, None,
            [r"not valid JSON at column"])
    refused("export: a manifest line that is an array", [m(2, lambda b: b"[1, 2]")], manifest, 2, None,
            [r"expected a JSON object, got an array"])
    refused("export: a label of the wrong type", [m(3, setting("labels.speed_kmh", "fast"))], manifest, 3,
            "labels.speed_kmh", [r"expected a number, got the string"])
    refused("export: a label missing", [m(4, setting("labels.lines_hz.bpfo", DROP))], manifest, 4,
            "labels.lines_hz.bpfo", [r"missing: expected a number"])
    refused("export: an unknown status", [m(1, setting("status", "fine"))], manifest, 1, "status",
            [r"one of ok, failed"])
    refused("export: a negative index", [m(2, setting("index", -1))], manifest, 2, "index", [r"integer >= 0"])
    refused("export: a fractional index", [m(2, setting("index", 1.5))], manifest, 2, "index", [r"integer >= 0"])
    refused("export: an index past the plan", [m(2, setting("index", 4))], manifest, 2, "index",
            [r"the plan has 4 runs"])
    refused("export: an id not the plan's", [m(2, setting("id", "0123456789abcdef"))], manifest, 2, "id",
            [r"the id of run 1 in the plan"])
    refused("export: an id that is no run id", [m(2, setting("id", "../../etc"))], manifest, 2, "id",
            [r"16 hexadecimal digits"])
    refused("export: manifest lines out of order",
            [rewrite(manifest, lambda b: b"\n".join([b.split(b"\n")[1], b.split(b"\n")[0]] + b.split(b"\n")[2:]))],
            manifest, 2, "index", [r"increasing index"])
    refused("export: a time series outside the sweep", [m(1, setting("outputs.timeseries", "../../x.npy"))], manifest,
            1, "outputs.timeseries", [r"relative path inside the sweep"])
    refused("export: an absolute summary path", [m(1, setting("outputs.summary", "/etc/passwd"))], manifest, 1,
            "outputs.summary", [r"relative path inside the sweep"])
    refused("export: outputs missing", [m(3, setting("outputs", DROP))], manifest, 3, "outputs",
            [r"missing: expected an object"])
    refused("export: an unknown fault type", [m(2, setting("labels.fault_type", "cracked"))], manifest, 2,
            "labels.fault_type", [r"one of none, outer, inner, roller"])
    refused("export: a bearing number past 32 bits", [m(2, setting("labels.fault_bearing", 1 << 40))], manifest, 2,
            "labels.fault_bearing", [r"expected an integer"])
    refused("export: a number too large for a double",
            [m(2, lambda b: b.replace(b'"speed_kmh":350', b'"speed_kmh":1e999', 1).replace(
                b'"speed_kmh":250', b'"speed_kmh":1e999', 1))], manifest, 2, None, [r"not valid JSON"])
    refused("export: a byte that is not UTF-8 in the manifest", [m(1, lambda b: b.replace(b'"ok"', b'"o\xff"'))],
            manifest, 1, None, [r"not valid JSON"])

    # plan.jsonl, read by export and merge.
    p = lambda k, fn: rewrite(plan, line(k, fn))
    refused("export: a {} settings line", [p(1, lambda b: b"{}")], plan, 1, "sweep", [r"missing: expected an object"])
    refused("export: summary channels of the wrong type", [p(1, setting("sweep.summary.channels", "axlebox1_az"))],
            plan, 1, "sweep.summary.channels", [r"an array of strings"])
    refused("export: a run count not the plan's", [p(1, setting("sweep.runs", 5))], plan, 1, "sweep.runs",
            [r"says 5 runs, the plan lists 4"])
    refused("export: a plan's run out of place", [p(3, setting("index", 7))], plan, 3, "index",
            [r"expected 1: the plan lists its runs in order"])
    def twice(b):  # run 0 listed again in run 1's place
        lines = b.split(b"\n")
        lines[2] = lines[1].replace(b'"index":0', b'"index":1', 1)
        return b"\n".join(lines)
    refused("export: a plan's run twice", [rewrite(plan, twice)], plan, 3, "id", [r"listed twice"])

    # A run's summary.json, read by export (a document of several lines: the key, or the line of a
    # syntax error).
    s = lambda fn: rewrite(run_file("sw", 0, "summary.json"), fn)
    at_summary = r"sw/runs/[0-9a-f]{16}/summary\.json"
    refused("export: a {} summary.json", [s(lambda b: b"{}\n")], None, None, "samples", [at_summary, r"missing"])
    refused("export: a unit of the wrong type", [s(setting("channels.axlebox1_az.unit", 3))], None, None,
            "channels.axlebox1_az.unit", [at_summary, r"expected a string, got the number 3"])
    refused("export: a summary channel missing", [s(setting("channels.bogie1_az", DROP))], None, None,
            "channels.bogie1_az", [at_summary, r"missing"])
    refused("export: a rate of zero", [s(setting("sample_rate_hz", 0))], None, None, "sample_rate_hz",
            [at_summary, r"a rate > 0"])
    refused("export: summary.json cut at its third line",
            [s(lambda b: b"\n".join(b.split(b"\n")[:2]) + b"\n  \"x\": ]")], None, None, None,
            [at_summary + r":3: not valid JSON"])
    refused("export: a channel no run has", [], CMD, None, "--channels", [r"'nope' is not a channel"],
            args=export + ["--channels", "nope"])

    # --window-s and --hop-s against the runs' length and rate, before anything is written.
    refused("export: --window-s longer than every run", [], CMD, None, "--window-s",
            [r"longer than every run", r"the data set would be empty",
             r"run \d \([0-9a-f]{16}\), holds %d samples \(%g s\)" % (round(SWEEP_S * 1e4), SWEEP_S)],
            args=export[:5] + ["--window-s", "%g" % (SWEEP_S + 1e-4)])
    refused("export: --window-s under one sample", [], CMD, None, "--window-s", [r"under one sample at 10000 Hz"],
            args=export[:5] + ["--window-s", "0.00001"])
    refused("export: --hop-s under one sample", [], CMD, None, "--hop-s", [r"under one sample at 10000 Hz"],
            args=export[:5] + ["--hop-s", "0.00001"])
    c.append(Case("accepted: --window-s as long as the runs", export[:5] + ["--window-s", "%g" % SWEEP_S],
                  prepare=with_sweeps(["sw"]), code=0, writes=["ds.h5"],
                  check=export_windows(4, 2, round(SWEEP_S * 1e4))))

    # run.json, read by --resume (the marker's sizes kept, so that only the record is at fault).
    resume = ["sweep", "{d}/sw.yaml", "--out", "{d}/sw", "--resume"]
    r0 = lambda fn: rewrite(run_file("sw", 0, "run.json"), fn, same_size=True)
    at_run = r"sw/runs/[0-9a-f]{16}/run\.json:%d: "
    refused("--resume: a {} run.json", [r0(lambda b: b"{}")], None, None, "index", [at_run % 1, r"missing"],
            args=resume)
    refused("--resume: a run.json of another run", [r0(setting("index", 3))], None, None, "index",
            [at_run % 1, r"is 3, not 0"], args=resume)
    refused("--resume: a run.json cut short", [r0(lambda b: b[:-60])], None, None, None,
            [at_run % 1 + r"not valid JSON"], args=resume)
    refused("--resume: a run.json of two lines", [r0(lambda b: b.rstrip(b"\n")[:-10] + b"\n{}")], None, None, None,
            [at_run % 2, r"on one line"], args=resume)

    # merge: the shards' records and plan, checked before the merged directory is begun; the shards
    # given in another order than their indices.
    merge = ["sweep", "merge", "{d}/s1", "{d}/s0", "--out", "{d}/m"]
    refused("merge: a shard's run.json of the wrong type", [rewrite(run_file("s1", 1, "run.json"), setting("status", 1))],
            None, None, "status", [r"s1/runs/[0-9a-f]{16}/run\.json:1: ", r"expected a string, got the number 1"],
            args=merge, sweeps=("s0", "s1"))
    refused("merge: a shard's run missing", [remove(lambda d: os.path.join("s1", "runs", run_id_of(d, "s1", 3)))],
            None, None, None, [r"s1/runs/[0-9a-f]{16}: is missing or incomplete: run 3"], args=merge,
            sweeps=("s0", "s1"))
    refused("merge: a run's time series missing", [remove(run_file("s0", 2, "timeseries.npy"))], None, None, None,
            [r"'timeseries.npy', which its marker lists, is missing"], args=merge, sweeps=("s0", "s1"))
    refused("merge: a plan naming a run outside the sweep",
            [rewrite(os.path.join(s, "plan.jsonl"), line(3, setting("id", "../../../outside/x"))) for s in ("s0", "s1")],
            "s1/plan.jsonl", 3, "id", [r"16 hexadecimal digits"], args=merge, sweeps=("s0", "s1"))
    no_resume = r"^(?![\s\S]*--resume)"
    refused("merge: a shard not finished", [remove("s0/manifest.jsonl")], None, None, None,
            [r"s0: is a shard that has not finished", no_resume], args=merge, sweeps=("s0", "s1"))
    c.append(Case("merge over a merged sweep without --force", merge, where=CMD, key="--out",
                  prepare=with_sweeps(("s0", "s1"), then=merge), expect=[r"holds a sweep already", r"--force",
                                                                         no_resume]))

    # Stopped: nothing published, an earlier data set left as it was.
    slow = export[:5] + ["--window-s", "0.01", "--hop-s", "0.0001"]  # some twenty thousand windows
    for sig in (signal.SIGINT, signal.SIGTERM):
        n = signal.Signals(sig).name
        c.append(Case("export stopped by %s" % n, slow, prepare=with_sweeps(["sw"]), code=128 + sig,
                      expect=[r"stopped by %s" % n, r"nothing was written"], stop=(stop_when_staging("ds.h5"), sig),
                      timeout=120))
    c.append(Case("export --force over a data set, stopped by SIGTERM", slow + ["--force"],
                  prepare=with_sweeps(["sw"], then=export), code=128 + signal.SIGTERM,
                  expect=[r"stopped by SIGTERM"], stop=(stop_when_staging("ds.h5"), signal.SIGTERM), timeout=120))
    c.append(Case("merge stopped by SIGTERM", ["sweep", "merge", "{d}/k1", "{d}/k0", "--out", "{d}/m"],
                  prepare=with_sweeps(["k0", "k1"]), code=128 + signal.SIGTERM,
                  expect=[r"stopped by SIGTERM", r"nothing was written"],
                  stop=(stop_when_exists(".m.hstdyn-partial/runs"), signal.SIGTERM), timeout=120))
    c.append(Case("merge stopped by SIGINT", ["sweep", "merge", "{d}/k0", "{d}/k1", "--out", "{d}/m"],
                  prepare=with_sweeps(["k0", "k1"]), code=128 + signal.SIGINT,
                  expect=[r"stopped by SIGINT", r"nothing was written"],
                  stop=(stop_when_exists(".m.hstdyn-partial/runs"), signal.SIGINT), timeout=120))
    merged = ["sweep", "merge", "{d}/k0", "{d}/k1", "--out", "{d}/m"]
    c.append(Case("merge --force over an earlier merge, stopped by SIGTERM: the earlier one stays", merged + ["--force"],
                  prepare=with_sweeps(["k0", "k1"], then=merged), code=128 + signal.SIGTERM,
                  expect=[r"stopped by SIGTERM", r"nothing was written"],
                  stop=(stop_when_exists(".m.hstdyn-partial/runs"), signal.SIGTERM), timeout=120))
    return c


# ------------------------------------------------------------------------------------------------
# 10. The analysis commands (stability, contact, comfort, spectrum) and what their messages echo


def benchmark_points(name):
    """The (y, z) points of a tabulated benchmark profile in tests/data/contact (metres)."""
    rows = []
    with open(os.path.join(SOURCE, "tests", "data", "contact", name)) as f:
        for line in f:
            if line.startswith("#") or line.startswith("y_m"):
                continue
            y, z = line.split(",")
            rows.append((float(y), float(z)))
    return rows


def points_csv(rows):
    """A profile CSV: the header on line 1, point i on line i + 2."""
    return "y_m,z_m\n" + "".join("%r,%r\n" % r for r in rows)


def floor_series(columns, n=1200, fs=200.0, amplitude=1.0):
    """A CSV of car-body accelerations: a 2 Hz sine in every column, n samples at fs."""
    rows = [(k / fs,) + tuple(amplitude * math.sin(2 * math.pi * 2.0 * k / fs + i) for i in range(len(columns)))
            for k in range(n)]
    return csv_text(rows, header="time_s," + ",".join(columns))


def analyses_cases():
    c = []
    full3d = scenario("model: full3d\n")
    stab = lambda *extra: ["stability", "{d}/s.yaml", "--speeds", "100:300:100"] + list(extra)
    contact = lambda *extra: ["contact", "{d}/s.yaml", "--no-plots"] + list(extra) + ["--out", "{d}/out"]

    # stability on a model that holds every wheelset's lateral motion: nothing there can hunt.
    t = scenario("model: full3d\nlock: lateral\n")
    c.append(Case("stability with lock: lateral", stab(), {"s.yaml": t}, where="s.yaml", line=line_of(t, "lock"),
                  key="lock", expect=[r"nothing there can hunt", r"expected lock: none"]))
    c.append(Case("stability at the equivalent conicity of an amplitude below 0.5 mm",
                  stab("--conicity-amplitude-mm", "0.2"), {"s.yaml": full3d}, where=CMD,
                  key="--conicity-amplitude-mm", expect=[r"between 0\.5 mm and the tables' lateral range, 12 mm"]))
    c.append(Case("stability with --set lock=lateral", stab("--set", "lock=lateral"), {"s.yaml": full3d}, where=CMD,
                  key="lock", expect=[r"nothing there can hunt"]))
    c.append(Case("stability --nonlinear with lock: lateral", stab("--nonlinear"), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "lock"), key="lock", expect=[r"nothing there can hunt"]))
    c.append(Case("stability --nonlinear with a step of 0 km/h", stab("--nonlinear", "--nonlinear-step-kmh", "0"),
                  {"s.yaml": full3d}, where=CMD, key="--nonlinear-step-kmh", expect=[r"\(0, 100\] km/h, not 0"]))
    c.append(Case("stability --nonlinear with a negative settling time",
                  stab("--nonlinear", "--nonlinear-settle-s", "-1"), {"s.yaml": full3d}, where=CMD,
                  key="--nonlinear-settle-s", expect=[r"\[0, 60\] s, not -1"]))

    # A cross-key check names the key the user gave, where it was given.
    c.append(Case("back-to-back out of the rails on the command line", contact("--set", "contact.back_to_back_mm=1500"),
                  {"s.yaml": full3d}, where=CMD, key="contact.back_to_back_mm", expect=[r"does not lie over the rail"]))
    t = scenario("contact:\n  gauge_mm: 1435\n")
    c.append(Case("back-to-back on the command line, the gauge in the file",
                  contact("--set", "contact.back_to_back_mm=1000"), {"s.yaml": t}, where=CMD,
                  key="contact.back_to_back_mm", expect=[r"back-to-back 1000\.00 mm"]))
    t = scenario("contact:\n  back_to_back_mm: 1500\n")
    c.append(Case("back-to-back in the file, the gauge a default", contact(), {"s.yaml": t}, where="s.yaml",
                  line=line_of(t, "back_to_back_mm"), key="contact.back_to_back_mm", expect=[r"does not lie over"]))
    t = scenario("contact:\n  normal_law: constant\n")
    c.append(Case("multi-point contact on the command line, the constant normal law in the file",
                  info("--set", "contact.points=multi"), {"s.yaml": t}, where=CMD, key="contact.points",
                  expect=[r"one point per wheel"]))
    t = scenario("contact:\n  lateral_step_mm: 0.9\n")
    c.append(Case("table range on the command line, its step in the file",
                  info("--set", "contact.lateral_range_mm=0.4"), {"s.yaml": t}, where=CMD,
                  key="contact.lateral_range_mm", expect=[r"2 x lateral_range_mm"]))
    t = scenario("track:\n  lambda_max_m: 50\n")
    c.append(Case("track band: lambda_min_m on the command line above the file's lambda_max_m",
                  info("--set", "track.lambda_min_m=60"), {"s.yaml": t}, where=CMD, key="track.lambda_min_m",
                  expect=[r"lambda_min_m < lambda_max_m"]))

    # contact reports the creep law the scenario's runs use.
    def creep_law_is(law):
        def check(d, r):
            import json
            with open(os.path.join(d, "out", "summary.json")) as f:
                got = json.load(f)["static_load"]["creep_law"]
            return [] if got == law else ["summary.json says creep_law %r, the scenario %r" % (got, law)]
        return check
    outputs = ["out"] + ["out/" + f for f in (
        ".hstdyn-output", "contact_table_left.csv", "contact_table_right.csv", "wheelset.csv", "equivalent_conicity.csv",
        "creep_curves.csv", "wheel_profile.csv", "rail_profile.csv", "summary.json", "scenario.yaml")]
    for law in ("linear", "none", "fastsim", "shen-hedrick-elkins", "polach"):
        c.append(Case("accepted: contact with creep_law %s reports it" % law,
                      contact("--set", "contact.lateral_step_mm=1", "--set", "contact.creep_law=" + law),
                      {"s.yaml": full3d}, code=0, writes=outputs, check=creep_law_is(law), timeout=120))

    # Measured profiles that cannot be a wheel's or a rail's (docs/contact.md's ranges).
    wheel, rail = benchmark_points("mbench_s1002_v3_wheel.csv"), benchmark_points("mbench_uic60_v3_rail.csv")
    pair = "contact:\n  wheel_profile: measured\n  wheel_file: w.csv\n  rail_profile: measured\n  rail_file: r.csv\n" \
           "  rail_inclination: 0\n"
    tip = min(range(len(wheel)), key=lambda i: wheel[i][1])
    top = max(range(len(rail)), key=lambda i: rail[i][1])

    def profiles(w=wheel, r=rail):
        return {"s.yaml": scenario(pair), "w.csv": points_csv(w), "r.csv": points_csv(r)}
    c.append(Case("accepted: the benchmark's measured wheel and rail", info("--set", "model=full3d"), profiles(),
                  code=0, timeout=120))
    c.append(Case("measured wheel 1000 times too small", contact(), profiles(w=[(y / 1000, z / 1000) for y, z in wheel]),
                  where="w.csv", line=tip + 2, key="z_m",
                  expect=[r"the flange is 0\.03 mm high", r"expected 20 mm to 45 mm"]))
    c.append(Case("measured wheel in mm taken for m", contact(), profiles(w=[(y * 1000, z * 1000) for y, z in wheel]),
                  where="w.csv", expect=[r"not a profile in metres"]))
    # The flange moved 20 mm toward the field side: 12.5 mm thick at 10 mm below the tape circle.
    thin = [(y + 0.020 if y < -0.035 else y, z) for y, z in wheel if y < -0.035 or y > -0.015]
    c.append(Case("measured wheel, flange too thin", contact(), profiles(w=thin), where="w.csv", key="y_m",
                  expect=[r"the flange is [0-9.]+ mm thick", r"expected 15 mm to 40 mm"]))
    c.append(Case("measured rail head half as wide", contact(), profiles(r=[(y / 2, z) for y, z in rail]),
                  where="r.csv", line=top + 2, key="y_m",
                  expect=[r"the rail head is 3[0-9]\.[0-9]+ mm wide 14 mm below its top", r"expected 40 mm to 100 mm"]))
    c.append(Case("measured rail without its field side", contact(),
                  profiles(r=[(y, z) for y, z in rail if y < 0.010]), where="r.csv",
                  expect=[r"not measured down to 14 mm below its top on the field side"]))
    c.append(Case("nominal wheel radius of 0.8 m on rail profiles", contact("--set", "vehicle.geometry.wheel_radius_m=0.8"),
                  {"s.yaml": full3d}, where=CMD, key="vehicle.geometry.wheel_radius_m",
                  expect=[r"expected 0\.15 to 0\.75 m"]))

    # comfort: overflowing values, and a point the series does not have.
    cf = lambda *extra: ["comfort", "{d}/ts.csv"] + list(extra) + ["--out", "{d}/c.json"]
    c.append(Case("comfort of accelerations that overflow", cf(),
                  {"ts.csv": floor_series(["carbody_az", "carbody_ay"], amplitude=1e308)}, where="ts.csv",
                  key="carbody_az", expect=[r"overflows a double", r"reach [0-9.e+]+ m/s\^2"]))
    c.append(Case("comfort of lateral accelerations that overflow", cf(),
                  {"ts.csv": csv_text([(k / 200.0, math.sin(k / 7.0), 1e308 * math.sin(k / 5.0)) for k in range(1200)],
                                      header="time_s,carbody_az,carbody_ay")},
                  where="ts.csv", key="carbody_ay", expect=[r"overflows a double"]))
    c.append(Case("accepted: comfort of the same record at 1 m/s^2", cf(),
                  {"ts.csv": floor_series(["carbody_az", "carbody_ay"])}, code=0, writes=["c.json"]))
    floors = floor_series(["carbody_az", "floor_centre_az", "floor_bogie1_az"])
    c.append(Case("comfort --point not in the series", cf("--point", "roof"), {"ts.csv": floors}, where=CMD,
                  key="--point", expect=[r"'roof' is not a point of this series",
                                         r"expected one of: carbody, centre, bogie1$"]))
    c.append(Case("comfort --point of a series without floor channels", cf("--point", "centre"),
                  {"ts.csv": floor_series(["carbody_az"])}, where=CMD, key="--point",
                  expect=[r"expected one of: carbody \(the series has no floor channels"]))

    # spectrum: an option of one spectrum given for another is refused, not dropped.
    ts = {"ts.csv": csv_text(series(256))}
    opt = lambda *x: spectrum("ts.csv", "--channel", "a", *x)
    for name, args, key, why in (
            ("--band without --envelope", opt("--band", "100:200"), "--band", r"add --envelope"),
            ("--band without --envelope, with --welch", opt("--welch", "--band", "100:200"), "--band", r"add --envelope"),
            ("--welch with --envelope", opt("--welch", "--envelope", "--band", "100:200"), "--welch", r"choose one"),
            ("--nperseg without --welch", opt("--nperseg", "64"), "--nperseg", r"add --welch"),
            ("--segment-s with --welch", opt("--welch", "--segment-s", "0.1"), "--segment-s", r"--nperseg")):
        c.append(Case("spectrum " + name, args, ts, where=CMD, key=key, expect=[why]))

    # An echoed value is shortened, however long the input.
    long_value = "7" * 100000
    short = r"\A.{0,500}\n?\Z"
    c.append(Case("100 kB --set value", info("--set", "speed_kmh=x" + long_value), {"s.yaml": scenario()}, where=CMD,
                  key="speed_kmh", expect=[r"expected a number, got 'x7{59}\u2026\(100001 bytes\)'", short]))
    c.append(Case("100 kB --set key", info("--set", "k" + long_value + "=1"), {"s.yaml": scenario()}, where=CMD,
                  expect=[r"unknown key 'k7{59}\u2026\(100001 bytes\)'", short]))
    c.append(Case("100 kB --set without '='", info("--set", long_value), {"s.yaml": scenario()}, where=CMD,
                  expect=[r"--set '7{60}\u2026\(100000 bytes\)': expected KEY=VALUE", short]))
    c.append(Case("100 kB value in the file", info(), {"s.yaml": scenario("model: " + long_value + "\n")},
                  where="s.yaml", line=3, key="model", expect=[r"\u2026\(100000 bytes\)' is not one of", short]))
    c.append(Case("100 kB --band", opt("--envelope", "--band", long_value), ts, where=CMD, key="--band",
                  expect=[r"\u2026\(100000 bytes\)", short]))
    # A path is shown up to PATH_MAX: whole for any path that could exist.
    c.append(Case("100 kB --set vehicle.file", info("--set", "vehicle.file=" + long_value), {"s.yaml": scenario()},
                  where=CMD, key="vehicle.file", expect=[r"\u2026\(1000[0-9]{2} bytes\)' cannot be read",
                                                         r"\A.{0,4400}\n?\Z"]))

    # .npy: every channel of full3d opens with a plain numpy.load (its header under max_header_size).
    def loads(d, r):
        path = os.path.join(d, "out", "timeseries.npy")
        try:
            a = np.load(path)
        except ValueError as e:
            return ["np.load(path) refused it: %s" % e]
        fails = [] if "axlebox1_az" in a.dtype.names and len(a["axlebox1_az"]) == len(a) else ["no axlebox1_az"]
        with open(path, "rb") as f:
            head = f.read(10)
        n = head[8] | head[9] << 8
        return fails + ([] if n <= 10000 else ["header of %d bytes" % n])
    npy_out = ["out", "out/.hstdyn-output", "out/timeseries.npy", "out/summary.json", "out/scenario.yaml"]
    for name, body in (("full3d", "model: full3d\n"), ("vertical2d", "")):
        c.append(Case("accepted: %s with every channel as .npy opens with np.load" % name,
                      run("--set", "output.channels=all", "--set", "output.format=npy", "--set", "duration_s=0.01",
                          out="out"), {"s.yaml": scenario(body)}, code=0, writes=npy_out, check=loads, timeout=120))
    return c


# ------------------------------------------------------------------------------------------------
# 11. Sweep planning: what `hstdyn sweep` refuses before it writes anything (the run count from the
# parts' sizes, the summary's band against each run's Nyquist frequency, its channels, the shard), and
# stop signals while it plans. The run count's maximum is the one docs/sweeps.md states.

MAX_SWEEP_RUNS = 30000


def stop_after(seconds):
    """Sends `sig` once the command has run this long (planning a large sweep: nothing to see on disk)."""
    def stop(proc, d, sig):
        time.sleep(seconds)
        if proc.poll() is not None:
            return False
        proc.send_signal(sig)
        return True
    return stop


def sweep_plan_cases():
    c = []
    S = {"s.yaml": scenario()}
    short = "set: {duration_s: 0.05, track.runin_m: 10}\n"

    def sweep_case(name, body, needle=None, key=None, expect=(), args=None, files=None, where="sw.yaml", nth=1,
                   **kw):
        text = "scenario: s.yaml\n" + body
        line = line_of(text, needle, nth) if needle else None
        c.append(Case(name, args or ["sweep", "{d}/sw.yaml", "--out", "{d}/out"], dict(files or S, **{"sw.yaml": text}),
                      where=where, line=line, key=key, expect=expect, **kw))
        return text

    def values(n, start=100, step=1):
        return "[" + ", ".join(str(start + step * i) for i in range(n)) + "]"

    # The run count: the parts' sizes alone say it, before a value is drawn or a run made.
    ten = "parts:\n" + "".join("  - random: {count: 1000000, axes: {fault.width_mm: {uniform: [1, 5]}}}\n"
                                for _ in range(10))
    sweep_case("ten random parts of 10^6 draws", ten, "count: 1000000", "random.count",
               [r"would have %d runs" % (10 * 10 ** 6), r"at most %d" % MAX_SWEEP_RUNS], timeout=20)
    two = ("parts:\n  - random: {count: %d, axes: {fault.width_mm: {uniform: [1, 5]}}}\n"
           "  - random: {count: 1, axes: {fault.width_mm: {uniform: [1, 5]}}}\n" % MAX_SWEEP_RUNS)
    sweep_case("parts that add up to one run too many", two, "  - random: {count: 1,", "parts",
               [r"would have %d runs" % (MAX_SWEEP_RUNS + 1)])
    keys = ["speed_kmh", "fault.width_mm", "fault.position_deg", "fault.depth_mm", "fault.phase_deg",
            "track.seed", "track.runin_m", "duration_s", "bearing.jitter_percent", "solver.rtol"]
    over = next(k for k in range(1, 10) if 100 ** k > MAX_SWEEP_RUNS)  # the axis that takes it over
    grid = "grid:\n" + "".join("  %s: %s\n" % (k, values(100)) for k in keys[:over])
    sweep_case("a grid over the maximum", grid, "  %s:" % keys[over - 1], keys[over - 1],
               [r"would have %d runs" % 100 ** over])
    grid = "grid:\n" + "".join("  %s: %s\n" % (k, values(100)) for k in keys)
    assert 100 ** len(keys) > 2 ** 64
    sweep_case("a grid of more than 2^64 runs", grid, "  %s:" % keys[over - 1], keys[over - 1], [r"over 2\^64 runs"])
    n_grid = MAX_SWEEP_RUNS // 100 + 1
    body = "grid: {speed_kmh: %s}\nzip: {fault.width_mm: %s, fault.position_deg: %s}\n" % (
        values(n_grid, 100, 0.01), values(100, 1, 0.01), values(100))
    sweep_case("a zip group that takes a grid over the maximum", body, "zip:", "zip",
               [r"would have %d runs" % (100 * n_grid)])

    # The summary's envelope band lies below every run's Nyquist frequency, or nothing runs.
    rate = 8000
    sweep_case("summary band at the Nyquist frequency", "set: {duration_s: 0.05, output.sample_rate_hz: %d}\n"
               "summary:\n  envelope_band_hz: [400, %d]\ngrid: {speed_kmh: [200, 300]}\n" % (rate, rate // 2),
               "envelope_band_hz", "summary.envelope_band_hz",
               [r"run 0 samples at %d Hz" % rate, r"Nyquist frequency, %d Hz" % (rate // 2)])
    text = sweep_case("accepted: summary band just below the Nyquist frequency",
                      "set: {duration_s: 0.05, output.sample_rate_hz: %d}\nsummary:\n  envelope_band_hz: [400, %g]\n"
                      "grid: {speed_kmh: [200, 300]}\n" % (rate, rate / 2 - 0.5),
                      args=["sweep", "{d}/sw.yaml", "--list"], code=0, where=None,
                      check=lambda d, r: [] if len(r.stdout.splitlines()) == 2 else ["listed %r" % r.stdout])
    low = 3000  # above 2.5 BPFI at 110 km/h, the lowest rate a run takes there; its Nyquist below the band
    assert 2.5 * bpfi(110) < low and low / 2 < 2000
    sweep_case("a sample-rate axis below the default band", short + "zip:\n  speed_kmh: [100, 110]\n"
               "  output.sample_rate_hz:\n    - 10000\n    - %d\n" % low, "- %d" % low, "output.sample_rate_hz",
               [r"run 1 samples at %d Hz" % low, r"Nyquist frequency, %g Hz" % (low / 2), r"\[400, 2000\]"])
    base = scenario("speed_kmh: 100\noutput:\n  sample_rate_hz: %d\n" % low)
    c.append(Case("the base scenario's sample rate below the default band", ["sweep", "{d}/sw.yaml", "--out", "{d}/out"],
                  {"s.yaml": base, "sw.yaml": "scenario: s.yaml\n" + short}, where="s.yaml",
                  line=line_of(base, "sample_rate_hz"), key="output.sample_rate_hz",
                  expect=[r"run 0 samples at %d Hz" % low]))

    # summary.channels: the names output.channels takes, each once.
    sweep_case("summary channel listed twice", short + "summary:\n  channels:\n    - axlebox1_az\n    - bogie1_az\n"
               "    - axlebox1_az\n", "- axlebox1_az", "summary.channels", [r"channel 'axlebox1_az' is listed twice"],
               nth=2)
    sweep_case("summary channels empty", short + "summary:\n  channels: []\n", "channels", "summary.channels",
               [r"expected at least one channel name"])
    sweep_case("summary channel not a name", short + "summary:\n  channels:\n    - axlebox1_az\n    - {a: 1}\n",
               "{a: 1}", "summary.channels", [r"item 2: expected a channel name"])
    sweep_case("summary channels a scalar", short + "summary:\n  channels: axlebox1_az\n", "channels",
               "summary.channels", [r"expected a sequence of channel names"])

    # --shard: I/N with 0 <= I < N, nothing else; refused before the sweep file is read.
    good = short + "grid: {speed_kmh: [200, 300]}\n"
    for shard in ("", "0/0", "3/2", "a/b", " 1/2", "1/2 ", "/2", "1/", "1", "-1/2", "+1/2", "1/2/3"):
        sweep_case("--shard %r" % shard, good, key="--shard", where=CMD, expect=[r"I/N"],
                   args=["sweep", "{d}/sw.yaml", "--out", "{d}/out", "--shard", shard])
    sweep_case("--list --shard ''", good, key="--shard", where=CMD, expect=[r"I/N"],
               args=["sweep", "{d}/sw.yaml", "--list", "--shard", ""])

    # Stopped while planning (a sweep of many runs, each made and checked before the first starts):
    # out at once, nothing created.
    big = short + "grid:\n  speed_kmh: %s\n  fault.width_mm: %s\n" % (values(200), values(100, 1, 0.01))
    assert 200 * 100 <= MAX_SWEEP_RUNS
    for sig, args in ((signal.SIGTERM, ["--out", "{d}/out"]), (signal.SIGINT, ["--list"]),
                      (signal.SIGHUP, ["--out", "{d}/out", "--resume"])):
        n = signal.Signals(sig).name
        sweep_case("planning %s stopped by %s" % (args[0], n), big, code=128 + sig, where=None,
                   expect=[r"stopped by %s" % n, r"nothing was written"], args=["sweep", "{d}/sw.yaml"] + args,
                   stop=(stop_after(0.5), sig), timeout=15)
    return c


CATEGORIES = {
    "yaml": yaml_cases,
    "semantics": semantics_cases,
    "vehicle": vehicle_cases,
    "set": set_cases,
    "output": output_cases,
    "signals": signal_cases,
    "spectrum": spectrum_cases,
    "track": track_cases,
    "sweep_files": sweep_file_cases,
    "analyses": analyses_cases,
    "sweep_plan": sweep_plan_cases,
}
# The fewest cases each category must have: a table that shrinks by accident fails.
MIN_CASES = {"yaml": 39, "semantics": 93, "vehicle": 69, "set": 34, "output": 28, "signals": 9, "spectrum": 67,
             "track": 26, "sweep_files": 51, "analyses": 37, "sweep_plan": 29}


# ------------------------------------------------------------------------------------------------
# Running a case


def subst(a, d):
    if isinstance(a, bytes):
        return a.replace(b"{d}", os.fsencode(d))
    return a.replace("{d}", d)


def make_files(d, files):
    for rel, content in files.items():
        if rel == "chmod":
            continue
        p = os.path.join(os.fsencode(d), rel if isinstance(rel, bytes) else os.fsencode(rel))
        parent = os.path.dirname(p)
        os.makedirs(parent, exist_ok=True)
        if isinstance(content, Dir):
            os.mkdir(p)
            os.chmod(p, content.mode)
        elif isinstance(content, Fifo):
            os.mkfifo(p)
        elif isinstance(content, Link):
            os.symlink(content.target, p)
        else:
            with open(p, "wb") as f:
                f.write(content.encode() if isinstance(content, str) else content)
    if "chmod" in files:
        for rel in files:
            if rel != "chmod" and not isinstance(files[rel], (Dir, Fifo, Link)):
                os.chmod(os.path.join(d, rel), int(files["chmod"], 8))


def snapshot(d):
    """Every entry below d: its type, and for a file its mode, size, modification time and digest."""
    out = {}
    for root, dirs, files in os.walk(os.fsencode(d)):
        for n in dirs + files:
            p = os.path.join(root, n)
            st = os.lstat(p)
            rel = os.path.relpath(p, os.fsencode(d))
            if stat.S_ISDIR(st.st_mode):
                out[rel] = ("dir", stat.S_IMODE(st.st_mode))
            elif stat.S_ISLNK(st.st_mode):
                out[rel] = ("link", os.readlink(p))
            elif stat.S_ISREG(st.st_mode):
                digest = ""
                if st.st_mode & stat.S_IRUSR or os.geteuid() == 0:
                    with open(p, "rb") as f:
                        digest = hashlib.sha256(f.read()).hexdigest()
                out[rel] = ("file", stat.S_IMODE(st.st_mode), st.st_size, st.st_mtime_ns, digest)
            else:
                out[rel] = ("other", stat.S_IFMT(st.st_mode))
    return out


def describe_diff(before, after):
    added = sorted(k for k in after if k not in before)
    gone = sorted(k for k in before if k not in after)
    changed = sorted(k for k in before if k in after and before[k] != after[k])
    return "added %s, removed %s, changed %s" % ([os.fsdecode(k) for k in added], [os.fsdecode(k) for k in gone],
                                                 [os.fsdecode(k) for k in changed])


def run_case(case, d):
    """Runs one case in directory d; returns a list of failures."""
    fails = []
    os.makedirs(d)
    make_files(d, case.files)
    env = dict(os.environ)
    for k, v in (case.env or {}).items():
        env[k] = subst(v, d)
    args = [subst(a, d) for a in case.args]
    prep = case.prepare
    if callable(prep):
        prep(d)
    elif prep:
        p = subprocess.run([HSTDYN] + [subst(a, d) for a in prep], cwd=d, capture_output=True, timeout=120)
        if p.returncode != 0:
            return ["preparing: exit %d: %s" % (p.returncode, p.stderr.decode(errors="replace"))]
    command = [HSTDYN]
    if case.as_unprivileged:
        unprivileged.let_in(os.path.dirname(d))
        unprivileged.hand_over(d)
        why = unprivileged.cannot_run(HSTDYN, readable=[VEHICLE], searchable=[d])
        if why:
            return ["cannot be posed: " + why]
        command = unprivileged.prefix() + command
    before = snapshot(d)
    watch = fs_events.Creations(d)
    proc = None
    try:
        if case.stop:
            stop, sig = case.stop
            proc = subprocess.Popen(command + args, cwd=d, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            sent = stop(proc, d, sig)
            out, err = proc.communicate(timeout=case.timeout)
            if not sent:
                fails.append("the command ended before it could be stopped (exit %d)" % proc.returncode)
            r = subprocess.CompletedProcess(args, proc.returncode, out, err)
        else:
            r = subprocess.run(command + args, cwd=d, env=env, capture_output=True, timeout=case.timeout)
    except subprocess.TimeoutExpired:
        if proc is not None:  # a command that did not stop is not left running
            proc.kill()
            proc.communicate()
        return ["timed out after %g s (a hang)" % case.timeout]
    finally:
        watch.close()
    err = r.stderr.decode("utf-8", errors="replace")
    out = r.stdout.decode("utf-8", errors="replace")
    if r.returncode != case.code:
        fails.append("exit %d, expected %d; stderr: %s" % (r.returncode, case.code, err[-700:]))
        return fails
    after = snapshot(d)
    writes = case.writes
    if case.code != 0 or not writes:
        if after != before:
            fails.append("files changed: " + describe_diff(before, after))
    else:
        kept = {k: v for k, v in after.items() if os.fsdecode(k) not in writes}
        if kept != before:
            fails.append("files other than %s changed: %s" % (writes, describe_diff(before, kept)))
    if case.code == 0:
        if case.check:
            fails += case.check(d, r)
        return fails
    # A refusal: one message, naming where, what and what was expected.
    if not err.startswith("hstdyn: "):
        fails.append("the message lacks the 'hstdyn: ' prefix: %r" % err[:300])
    if len(err.splitlines()) > 2:
        fails.append("the message is %d lines: %r" % (len(err.splitlines()), err[:600]))
    for bad in ("terminate called", "what():", "Aborted", "Sanitizer", "internal"):
        if bad in err:
            fails.append("the message says %r: %s" % (bad, err))
    if (case.code == 2 or case.code >= 128) and out:
        fails.append("a refused or stopped command printed to stdout: %r" % out[:300])
    if case.where is not None:
        where = case.where if case.where == CMD or os.path.isabs(case.where) else os.path.join(d, case.where)
        if case.line:
            if "%s:%d:" % (where, case.line) not in err:
                fails.append("the message does not name %s:%d: %s" % (where, case.line, err))
        elif where + ":" not in err:
            fails.append("the message does not name %s: %s" % (where, err))
    if case.key is not None and "key '%s'" % case.key not in err:
        fails.append("the message does not name key '%s': %s" % (case.key, err))
    for e in case.expect:
        if re.search(e, err) is None:
            fails.append("the message does not say /%s/: %s" % (e, err))
    # Bad input is found before any work: the command never staged its target.
    if case.code == 2 and watch.staged():
        fails.append("refused after staging %s: bad input is found before any work" % watch.staged())
    return fails


def label(case):
    return "%s [hstdyn %s]" % (case.name, " ".join(
        (a.decode(errors="replace") if isinstance(a, bytes) else a)[:80] for a in case.args))


def main():
    what = sys.argv[3]
    if what == "count":
        total = 0
        bad = []
        for name, make in CATEGORIES.items():
            n = len(make())
            total += n
            print("%-10s %3d cases" % (name, n))
            if n < MIN_CASES[name]:
                bad.append("%s has %d cases, fewer than %d" % (name, n, MIN_CASES[name]))
        print("total      %3d cases" % total)
        if total < MIN_TOTAL:
            bad.append("%d cases in all, fewer than %d" % (total, MIN_TOTAL))
        for b in bad:
            print("FAIL: " + b)
        return 1 if bad else 0
    cases = CATEGORIES[what]()
    names = [c.name for c in cases]
    dup = sorted({n for n in names if names.count(n) > 1})
    problems = ["case names used twice: %s" % dup] if dup else []
    if len(cases) < MIN_CASES[what]:
        problems.append("%d cases, fewer than %d" % (len(cases), MIN_CASES[what]))
    tmp = os.path.realpath(tempfile.mkdtemp(prefix="hstdyn_bad_input_%s_" % what))
    t0 = time.monotonic()
    failed = 0
    try:
        with concurrent.futures.ThreadPoolExecutor(WORKERS) as pool:
            futures = [pool.submit(run_case, c, os.path.join(tmp, "c%03d" % i)) for i, c in enumerate(cases)]
            for c, f in zip(cases, futures):
                try:
                    fails = f.result()
                except Exception as e:  # a broken case is a failure, not a crash of the suite
                    fails = ["the case raised %r" % e]
                if fails:
                    failed += 1
                    for x in fails:
                        print("FAIL: %s: %s" % (label(c), x), flush=True)
    finally:
        subprocess.run(["chmod", "-R", "u+rwx", tmp], capture_output=True)
        subprocess.run(["rm", "-rf", tmp], capture_output=True)
    for p in problems:
        print("FAIL: " + p)
    print("%s: %d cases, %d passed, %d failed (%.1f s)" % (what, len(cases), len(cases) - failed, failed,
                                                           time.monotonic() - t0))
    return 1 if failed or problems else 0


if __name__ == "__main__":
    sys.exit(main())
