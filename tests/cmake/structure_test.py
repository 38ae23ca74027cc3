#!/usr/bin/env python3
"""The build's structure rules hold (cmake/Structure.cmake, docs/ARCHITECTURE.md "Enforced structure").

1. Includes, against the real build: each probe is one #include run through the compiler with the
   exact command build/compile_commands.json gives for a source file of the target under test, so
   its include path, stand-in (#error) directories and flags are that target's own; preprocessed
   only (-E), since the include path is what is probed. A forbidden include must fail for the
   rule's reason (no such file, or the rule's #error); an allowed one must go through.
2. No source reaches around the include roots with a relative ("../") or absolute include.
3. Links: a small CMake project using cmake/Structure.cmake is configured once per case; each
   forbidden link or include directory must stop the configure with the rule's message, and the
   allowed layout must configure.

Usage: structure_test.py --source REPO --build BUILD_DIR
"""

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

OK, FAIL = "ok", "fail"

# (the target, a source file of it, the include, ok|fail).
PROBES = [
    ("forehand_core (lib/)", "lib/geom/angles.cpp", '"geom/angles.hpp"', OK),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", '"vehicles/command_ack.hpp"', FAIL),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", '"shoreside/fleet_report.hpp"', FAIL),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", '"tools/launcher/proc.hpp"', FAIL),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", '"app/fleet_link.hpp"', FAIL),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", '"dds/dds_fleet_link.hpp"', FAIL),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", "<lcm/lcm-cpp.hpp>", FAIL),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", "<fhmsg/nav_t.hpp>", FAIL),
    ("forehand_core (lib/)", "lib/geom/angles.cpp", "<dds/dds.h>", FAIL),
    ("forehand_runtime (lib/)", "lib/app/bus.cpp", "<lcm/lcm-cpp.hpp>", OK),
    ("forehand_runtime (lib/)", "lib/app/bus.cpp", '"app/fleet_link.hpp"', OK),
    ("forehand_runtime (lib/)", "lib/app/bus.cpp", '"vehicles/command_ack.hpp"', FAIL),
    ("forehand_runtime (lib/)", "lib/app/bus.cpp", '"dds/dds_fleet_link.hpp"', FAIL),
    ("forehand_runtime (lib/)", "lib/app/bus.cpp", "<dds/dds.h>", FAIL),
    ("forehand_dds (lib/dds)", "lib/dds/dds_fleet_link.cpp", "<dds/dds.h>", OK),
    ("forehand_dds (lib/dds)", "lib/dds/dds_fleet_link.cpp", '"vehicles/command_ack.hpp"', FAIL),
    ("forehand_apps (vehicles/)", "vehicles/helm/helm_app.cpp", '"vehicles/command_ack.hpp"', OK),
    ("forehand_apps (vehicles/)", "vehicles/helm/helm_app.cpp", '"app/fleet_link.hpp"', OK),
    ("forehand_apps (vehicles/)", "vehicles/helm/helm_app.cpp", '"shoreside/fleet_report.hpp"', FAIL),
    ("forehand_apps (vehicles/)", "vehicles/helm/helm_app.cpp", '"tools/launcher/proc.hpp"', FAIL),
    ("forehand_apps (vehicles/)", "vehicles/helm/helm_app.cpp", '"dds/dds_fleet_link.hpp"', FAIL),
    ("forehand_apps (vehicles/)", "vehicles/helm/helm_app.cpp", "<dds/dds.h>", FAIL),
    ("forehand-bridge (vehicles/)", "vehicles/bridge/main.cpp", '"dds/dds_fleet_link.hpp"', OK),
    ("forehand-bridge (vehicles/)", "vehicles/bridge/main.cpp", "<dds/dds.h>", FAIL),
    ("forehand-bridge (vehicles/)", "vehicles/bridge/main.cpp", '"shoreside/fleet_report.hpp"', FAIL),
    ("forehand_shoreside (shoreside/)", "shoreside/comms/comms_app.cpp", '"shoreside/fleet_report.hpp"', OK),
    ("forehand_shoreside (shoreside/)", "shoreside/comms/comms_app.cpp", '"vehicles/command_ack.hpp"', FAIL),
    ("forehand_shoreside (shoreside/)", "shoreside/comms/comms_app.cpp", '"tools/launcher/proc.hpp"', FAIL),
    ("forehand_shoreside (shoreside/)", "shoreside/comms/comms_app.cpp", '"dds/dds_fleet_link.hpp"', FAIL),
    ("forehand_shoreside (shoreside/)", "shoreside/comms/comms_app.cpp", "<dds/dds.h>", FAIL),
    ("forehand-shore-bridge (shoreside/)", "shoreside/bridge/main.cpp", '"dds/dds_fleet_link.hpp"', OK),
    ("forehand-shore-bridge (shoreside/)", "shoreside/bridge/main.cpp", '"vehicles/command_ack.hpp"', FAIL),
    ("forehand_tools (tools/)", "tools/launcher/proc.cpp", '"vehicles/command_ack.hpp"', OK),
    ("forehand_tools (tools/)", "tools/launcher/proc.cpp", '"shoreside/fleet_report.hpp"', OK),
    ("forehand_tools (tools/)", "tools/launcher/proc.cpp", '"dds/dds_fleet_link.hpp"', FAIL),
    ("forehand_tools (tools/)", "tools/launcher/proc.cpp", "<dds/dds.h>", FAIL),
    ("forehand (tools/forehand)", "tools/forehand/launch_check.cpp", '"dds/dds_fleet_link.hpp"', OK),
    ("forehand (tools/forehand)", "tools/forehand/launch_check.cpp", "<dds/dds.h>", FAIL),
    ("unit_tests (tests/)", "tests/unit/geom/angles_test.cpp", "<dds/dds.h>", FAIL),
]


def failed_for_the_rule(include, stderr):
    """A forbidden include must fail because the file itself is not on the target's path, or is
    the rule's stand-in; any other error (a typo in a probe, a broken header) fails this test."""
    return f"{include[1:-1]}: No such file or directory" in stderr or "Enforced structure" in stderr



def probe_command(entry, probe_path):
    """The target's compile command for `entry`, preprocessing `probe_path` instead (includes are what is probed)."""
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    if os.path.basename(args[0]) == "ccache":
        args = args[1:]
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ", "-c"):
            skip = True
            continue
        if a in ("-MD", "-MMD") or a == entry["file"]:
            continue
        out.append(a)
    return out + ["-E", "-o", os.devnull, probe_path]


def run_probe(commands, tmp, index, probe):
    target, source, include, expect = probe
    entry = commands.get(source)
    if entry is None:
        return f"{target}: {source} is not in compile_commands.json (moved? update PROBES)"
    path = os.path.join(tmp, f"probe_{index}.cpp")
    with open(path, "w") as f:
        f.write(f"#include {include}\n")
    r = subprocess.run(probe_command(entry, path), cwd=entry["directory"], capture_output=True, text=True)
    what = f"{target}: #include {include}"
    if expect == OK and r.returncode != 0:
        return f"{what} must be allowed, but:\n{r.stderr.strip()[:1500]}"
    if expect == FAIL:
        if r.returncode == 0:
            return f"{what} is allowed, and the structure forbids it"
        if not failed_for_the_rule(include, r.stderr):
            return f"{what} failed, but not for the rule's reason:\n{r.stderr.strip()[:1500]}"
    return None


def check_includes(source_dir, build_dir):
    with open(os.path.join(build_dir, "compile_commands.json")) as f:
        entries = json.load(f)
    commands = {os.path.relpath(e["file"], source_dir): e for e in entries}
    with tempfile.TemporaryDirectory(prefix="forehand_structure_") as tmp:
        with ThreadPoolExecutor(max_workers=2) as pool:
            results = list(pool.map(lambda ip: run_probe(commands, tmp, *ip), enumerate(PROBES)))
    errors = [r for r in results if r]
    print(f"include probes: {len(PROBES) - len(errors)} of {len(PROBES)} as the rules say "
          f"({sum(p[3] == FAIL for p in PROBES)} forbidden, {sum(p[3] == OK for p in PROBES)} allowed)")
    return errors


INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def check_relative_includes(source_dir):
    errors = []
    for folder in ("lib", "vehicles", "shoreside", "tools", "tests", "bench"):
        for root, _, files in os.walk(os.path.join(source_dir, folder)):
            for name in files:
                if not name.endswith((".cpp", ".hpp", ".h", ".cc", ".c")):
                    continue
                path = os.path.join(root, name)
                with open(path, errors="replace") as f:
                    for n, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if m and (".." in m.group(1).split("/") or m.group(1).startswith("/")):
                            errors.append(f"{os.path.relpath(path, source_dir)}:{n}: #include {m.group(1)} "
                                          "reaches around the include roots; include from a root (e.g. \"geom/angles.hpp\")")
    print(f"relative includes: {len(errors)}")
    return errors


# The link cases: (name, CMake lines appended to the fake project, expected message or None).
LINK_CASES = [
    ("allowed layout", "", None),
    ("vehicles links shoreside", "target_link_libraries(fake_vehicle PRIVATE fake_shoreside)",
     "fake_vehicle (vehicles/) links fake_shoreside (shoreside/)"),
    ("shoreside links vehicles", "target_link_libraries(fake_shoreside PRIVATE fake_vehicle)",
     "fake_shoreside (shoreside/) links fake_vehicle (vehicles/)"),
    ("lib links tools", "target_link_libraries(forehand_core PRIVATE fake_tool)",
     "forehand_core (lib/) links fake_tool (tools/)"),
    ("an app links Cyclone DDS", "target_link_libraries(fake_shoreside PRIVATE CycloneDDS::ddsc)",
     "fake_shoreside (shoreside/) links Cyclone DDS"),
    ("an app links forehand_dds by hand", "target_link_libraries(fake_vehicle PRIVATE forehand_dds)",
     "fake_vehicle (vehicles/) links forehand_dds without forehand_uses_dds()"),
    ("the core links LCM", "target_link_libraries(forehand_core PRIVATE lcm::lcm)",
     "forehand_core (lib/) is transport-free (FOREHAND_TRANSPORT_FREE) but links lcm::lcm"),
    ("the repository root as an include directory",
     "target_include_directories(fake_shoreside PRIVATE ${PROJECT_SOURCE_DIR})",
     "fake_shoreside: include directory"),
]

FAKE_TOP = """cmake_minimum_required(VERSION 3.20)
project(structure_fake LANGUAGES CXX)
add_library(CycloneDDS::ddsc INTERFACE IMPORTED)
set_target_properties(CycloneDDS::ddsc PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${CMAKE_SOURCE_DIR}/fake_usr_include)
set(LCM_INCLUDE_DIR ${CMAKE_SOURCE_DIR}/fake_usr_include)
add_library(lcm::lcm INTERFACE IMPORTED)
include(%(structure)s)
add_subdirectory(lib)
add_subdirectory(vehicles)
add_subdirectory(shoreside)
add_subdirectory(tools)
include(${CMAKE_SOURCE_DIR}/case.cmake)
forehand_check_structure()
"""
FAKE_DIRS = {
    "lib": "add_library(forehand_core STATIC geom/a.cpp)\n"
           "forehand_include_root(forehand_core core ${CMAKE_CURRENT_SOURCE_DIR} geom)\n"
           "set_target_properties(forehand_core PROPERTIES FOREHAND_TRANSPORT_FREE ON)\n"
           "add_subdirectory(dds)\n",
    "lib/dds": "add_library(forehand_dds STATIC d.cpp)\n"
               "target_link_libraries(forehand_dds PRIVATE CycloneDDS::ddsc PUBLIC forehand_core)\n",
    "vehicles": "add_library(fake_vehicle STATIC v.cpp)\ntarget_link_libraries(fake_vehicle PUBLIC forehand_core)\n"
                "add_executable(fake-bridge b.cpp)\ntarget_link_libraries(fake-bridge PRIVATE fake_vehicle)\n"
                "forehand_uses_dds(fake-bridge)\n",
    "shoreside": "add_library(fake_shoreside STATIC s.cpp)\ntarget_link_libraries(fake_shoreside PUBLIC forehand_core)\n",
    "tools": "add_library(fake_tool STATIC t.cpp)\ntarget_link_libraries(fake_tool PUBLIC fake_vehicle fake_shoreside)\n",
}
FAKE_SOURCES = ["lib/geom/a.cpp", "lib/dds/d.cpp", "vehicles/v.cpp", "vehicles/b.cpp", "shoreside/s.cpp", "tools/t.cpp",
                "fake_usr_include/dds/dds.h", "fake_usr_include/lcm/lcm-cpp.hpp"]


def check_links(source_dir):
    errors = []
    with tempfile.TemporaryDirectory(prefix="forehand_structure_links_") as tmp:
        src = os.path.join(tmp, "src")
        for rel in FAKE_SOURCES:
            os.makedirs(os.path.dirname(os.path.join(src, rel)), exist_ok=True)
            with open(os.path.join(src, rel), "w") as f:
                f.write("int main() { return 0; }\n" if rel.endswith("b.cpp") else "\n")
        with open(os.path.join(src, "CMakeLists.txt"), "w") as f:
            f.write(FAKE_TOP % {"structure": os.path.join(source_dir, "cmake", "Structure.cmake")})
        for d, text in FAKE_DIRS.items():
            with open(os.path.join(src, d, "CMakeLists.txt"), "w") as f:
                f.write(text)
        build = os.path.join(tmp, "build")
        for name, lines, expected in LINK_CASES:
            with open(os.path.join(src, "case.cmake"), "w") as f:
                f.write(lines + "\n")
            r = subprocess.run(["cmake", "-S", src, "-B", build], capture_output=True, text=True)
            out = " ".join((r.stdout + r.stderr).split())
            if expected is None and r.returncode != 0:
                errors.append(f"link case '{name}' must configure, but:\n{r.stderr.strip()[:1500]}")
            elif expected is not None and r.returncode == 0:
                errors.append(f"link case '{name}' configured, and the structure forbids it")
            elif expected is not None and expected not in out:
                errors.append(f"link case '{name}' failed without the rule's message '{expected}':\n{r.stderr.strip()[:1500]}")
    print(f"link cases: {len(LINK_CASES) - len(errors)} of {len(LINK_CASES)} as the rules say")
    return errors


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--source", required=True, help="the repository (its cmake/Structure.cmake and sources)")
    p.add_argument("--build", required=True, help="a configured build folder with compile_commands.json")
    a = p.parse_args()
    errors = check_includes(a.source, a.build) + check_relative_includes(a.source) + check_links(a.source)
    for e in errors:
        print("FAIL: " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
