#!/usr/bin/python3
"""Every #include points down a layer (docs/architecture.md, "Layers").

A source file in a top folder may include headers of its own folder and of any folder
in a lower layer; never of a higher layer, nor of another folder in its own layer.
Exit 0 when the tree keeps to LAYERS; otherwise 1, with every include that does not.

    /usr/bin/python3 tools/check_layers.py [SOURCE_DIR]
    /usr/bin/python3 tools/check_layers.py --self-test
"""

import os
import re
import sys
import tempfile

# Lowest first. Folders in one layer know nothing of each other.
LAYERS = [
    ("core", "os", "mixsph"),  # the physics; the process and machine; build provenance
    ("io",),  # files and their schemas
    ("runtime",),  # one run of one case: the run loop, its directory, restart
    ("jobs",),  # campaigns of runs as a queue; runs `mixsph run` processes
    ("extract",),  # numbers and pictures from runs and campaigns
    ("app",),  # the mixsph binary: its entry and each subcommand's options
    ("bench", "tests"),  # programs over the libraries: nothing includes them
]
# "mixsph" is build/generated/mixsph/ (build_info.hpp), generated from runtime/.

SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".cc", ".hpp.in")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def layer_of(folder):
    for rank, folders in enumerate(LAYERS):
        if folder in folders:
            return rank
    return None


def sources(root):
    """(path relative to root, its top folder) of every source file in a layer's folder."""
    for folders in LAYERS:
        for folder in folders:
            top = os.path.join(root, folder)
            for dirpath, dirnames, filenames in os.walk(top):
                dirnames[:] = sorted(d for d in dirnames if not d.startswith("build"))
                for name in sorted(filenames):
                    if name.endswith(SOURCE_SUFFIXES):
                        path = os.path.join(dirpath, name)
                        yield os.path.relpath(path, root), folder


def unplaced_folders(root):
    """Top folders holding C++ sources that the layer table does not place."""
    placed = {f for folders in LAYERS for f in folders}
    for name in sorted(os.listdir(root)):
        top = os.path.join(root, name)
        if name in placed or name.startswith((".", "build")) or not os.path.isdir(top):
            continue
        for _, _, filenames in os.walk(top):
            if any(n.endswith(SOURCE_SUFFIXES) for n in filenames):
                yield name
                break


def violations(root):
    """One line per include that points up a layer or sideways, and per top folder of
    C++ sources the table does not place (its includes would go unchecked)."""
    found = [f"{name}/: C++ sources in a folder with no layer" for name in unplaced_folders(root)]
    for rel, folder in sources(root):
        rank = layer_of(folder)
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = os.path.normpath(
                    os.path.join(os.path.dirname(rel), m.group(1))
                    if m.group(1).startswith(".")
                    else m.group(1)
                )
                included = target.split(os.sep)[0] if os.sep in target else None
                if included is None or included == folder:
                    continue
                other = layer_of(included)
                if other is None:
                    continue  # a library's header (<CLI/CLI.hpp>, <Eigen/Core>)
                if other < rank:
                    continue
                how = "up a layer" if other > rank else f"sideways, both in layer {rank}"
                found.append(
                    f"{rel}:{number}: includes {m.group(1)}: {folder} may not include "
                    f"{included} ({how})"
                )
    return found


def layer_table():
    return "\n".join(
        f"  {rank}: {', '.join(folders)}" for rank, folders in enumerate(LAYERS)
    )


def self_test():
    """The check finds an upward, a sideways and a relative upward include, and passes
    downward ones: a test that cannot fail proves nothing."""
    with tempfile.TemporaryDirectory() as root:
        files = {
            "core/a.hpp": '#include "core/b.hpp"\n#include <Eigen/Core>\n',
            "io/b.hpp": '#include "core/a.hpp"\n#include "os/c.hpp"\n',
            "os/c.hpp": '#include "core/a.hpp"\n',  # sideways
            "runtime/d.cpp": '#include "io/b.hpp"\n#include "jobs/e.hpp"\n',  # up
            "jobs/e.hpp": '#include "runtime/d.hpp"\n',
            "extract/f.cpp": '#include "../app/g.hpp"\n',  # up, written relative
            "app/g.hpp": '#include "extract/f.hpp"\n#include "jobs/e.hpp"\n',
            "tests/t.cpp": '#include "../tests/s.hpp"\n#include "app/g.hpp"\n',
            "sph/h.cpp": '#include "core/a.hpp"\n',  # a folder with no layer
        }
        for rel, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)
        got = [":".join(v.split(":")[:2]) for v in violations(root)]
        want = ["os/c.hpp:1", "runtime/d.cpp:2", "extract/f.cpp:1"]
        want.append("sph/: C++ sources in a folder with no layer")
        if sorted(got) != sorted(want):
            print(f"self-test failed: found {got}, expected {want}")
            return 1
        print("self-test passed: the check finds upward and sideways includes")
        return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    here = os.path.dirname(os.path.abspath(__file__))
    root = argv[1] if len(argv) > 1 else os.path.dirname(here)
    found = violations(root)
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} include(s) against the layers (lowest first):\n{layer_table()}")
        return 1
    count = sum(1 for _ in sources(root))
    print(f"layers kept: {count} files, every include points down")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
