#!/usr/bin/env python3
"""The library's layers hold: no file includes a header of a layer above its own.

    physics  src/{core,solver,track,contact,forces,bearing,model,sim,analysis}, include/hstdyn/ same,
             include/hstdyn/util: the engine; Eigen and SUNDIALS, no file format library
    io       src/io, include/hstdyn/io: physics, and yaml-cpp, nlohmann-json, OpenSSL
    sweep    src/sweep, include/hstdyn/sweep: physics and io, and nlohmann-json, HDF5
    command  apps/: any of them, and CLI11

docs/architecture.md draws them; src/CMakeLists.txt builds each as its own target. Every source
and header must lie in a layer, so that a new folder is placed before it is used. The checker is
first run on a small tree of made-up violations, each of which it must report.

    layers_test.py SOURCE_DIR
"""
import re
import sys
from pathlib import Path

PHYSICS = ["core", "util", "solver", "track", "contact", "forces", "bearing", "model", "sim", "analysis"]
ORDER = ["physics", "io", "sweep", "command"]
# Which layers each may include, and which outside libraries (by the include's first component).
MAY_INCLUDE = {
    "physics": {"physics"},
    "io": {"physics", "io"},
    "sweep": {"physics", "io", "sweep"},
    "command": set(ORDER),
}
FORMAT_LIBRARIES = {"yaml-cpp": "yaml-cpp", "nlohmann": "nlohmann-json", "openssl": "OpenSSL",
                    "hdf5.h": "HDF5", "H5Cpp.h": "HDF5", "CLI": "CLI11"}
MAY_USE = {
    "physics": set(),
    "io": {"yaml-cpp", "nlohmann-json", "OpenSSL"},
    "sweep": {"nlohmann-json", "HDF5"},
    "command": set(FORMAT_LIBRARIES.values()),
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def layer_of(rel):
    """The layer of a file, by its path from the source directory; None outside every layer."""
    parts = Path(rel).parts
    if len(parts) >= 2 and parts[0] == "src":
        folder = parts[1]
    elif len(parts) >= 3 and parts[:2] == ("include", "hstdyn"):
        folder = parts[2]
    elif parts and parts[0] == "apps":
        return "command"
    else:
        return None
    if folder in PHYSICS:
        return "physics"
    return folder if folder in ("io", "sweep") else None


def included_layer(name, quote):
    """The layer of an included project header ("hstdyn/io/x.hpp" or a private "io/x.hpp")."""
    parts = Path(name).parts
    if parts and parts[0] == "hstdyn" and len(parts) >= 2:
        return layer_of(str(Path("include", *parts)))
    if quote == '"' and len(parts) >= 2:
        return layer_of(str(Path("src", *parts)))
    return None


def violations(files):
    """`files`: {path relative to the source directory: text}. Yields one message per violation."""
    for rel, text in sorted(files.items()):
        own = layer_of(rel)
        if own is None:
            yield f"{rel}: in no layer (place its folder in tests/layers_test.py and src/CMakeLists.txt)"
            continue
        for m in INCLUDE.finditer(text):
            quote, name = m.group(1), m.group(2)
            line = text.count("\n", 0, m.start()) + 1
            library = FORMAT_LIBRARIES.get(Path(name).parts[0])
            if library is not None and library not in MAY_USE[own]:
                yield f"{rel}:{line}: the {own} layer includes <{name}> ({library})"
            target = included_layer(name, quote)
            if target is not None and target not in MAY_INCLUDE[own]:
                yield f"{rel}:{line}: the {own} layer includes {name}, of the {target} layer above it"


def self_check():
    """Made-up violations of each kind, which must all be reported; and a clean file, which must not."""
    bad = {
        "src/model/a.cpp": '#include "hstdyn/io/contact_io.hpp"\n',
        "src/sim/b.cpp": '#include "io/csv_reader.hpp"\n',
        "src/track/c.cpp": "#include <yaml-cpp/yaml.h>\n",
        "include/hstdyn/analysis/d.hpp": "#include <nlohmann/json.hpp>\n",
        "src/io/e.cpp": '#include "hstdyn/sweep/output_dir.hpp"\n',
        "src/io/f.cpp": "#include <hdf5.h>\n",
        "src/sweep/g.cpp": "#include <CLI/CLI.hpp>\n",
        "src/newfolder/h.cpp": "\n",
    }
    good = {"src/sweep/ok.cpp": '#include "hstdyn/io/sweep.hpp"\n#include "io/scenario_json.hpp"\n#include <hdf5.h>\n',
            "apps/ok.cpp": '#include "hstdyn/sweep/sweep_plan.hpp"\n#include <CLI/CLI.hpp>\n'}
    found = list(violations(bad))
    missed = [f for f in bad if not any(v.startswith(f) for v in found)]
    wrong = list(violations(good))
    if missed or wrong or len(found) != len(bad):
        print("FAIL: the checker itself: missed " + ", ".join(missed) + "; reported " + "; ".join(wrong + found))
        return False
    return True


def main():
    root = Path(sys.argv[1]).resolve()
    if not self_check():
        return 1
    files = {}
    for top in ("src", "include", "apps"):
        for p in (root / top).rglob("*"):
            if p.suffix in (".cpp", ".hpp", ".h") and p.is_file():
                files[str(p.relative_to(root))] = p.read_text(encoding="utf-8", errors="replace")
    if len(files) < 100:
        print(f"FAIL: only {len(files)} sources found under {root}")
        return 1
    found = list(violations(files))
    for v in found:
        print("FAIL: " + v)
    counts = {layer: sum(1 for f in files if layer_of(f) == layer) for layer in ORDER}
    print(f"{len(files)} files in layers " + ", ".join(f"{k} {v}" for k, v in counts.items()) +
          f": {len(found)} violations")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
