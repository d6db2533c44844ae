#!/usr/bin/env python3
"""Every file `cmake --install` puts under /usr lands in exactly one of debian/'s binary packages
(debian/*.install) or is declared not shipped (debian/not-installed), and every line of those
files matches something the install writes, so a new install() rule or a stale .install line
fails here before a package build's dh_missing does.

Usage: debian_install_files_cover_cmake_install.py SOURCE_DIR BUILD_DIR

The build folder is the project's own (the fork's prefix and "lib"), installed again with
--prefix /usr into a DESTDIR. Its library folder is "lib" where debhelper's is
"lib/<multiarch>", the one install location that differs between the two (CMakeLists.txt:
every library destination is under CMAKE_INSTALL_LIBDIR), so ${DEB_HOST_MULTIARCH}/ is taken
out of the .install lines before comparing.
"""
import fnmatch
import os
import re
import subprocess
import sys
import tempfile


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def control_packages(control):
    return re.findall(r"^Package:\s*(\S+)", open(control).read(), re.M)


def entries(path):
    """The source paths of a debhelper file list: first word of each line, comments dropped."""
    result = []
    for number, line in enumerate(open(path), 1):
        line = line.strip()
        if line and not line.startswith("#"):
            result.append((number, line.split()[0]))
    return result


def matches(pattern, installed_file):
    """dh_install's reading of a line: a file, a folder (everything under it) or a glob."""
    pattern = pattern.rstrip("/")
    if installed_file == pattern or installed_file.startswith(pattern + "/"):
        return True
    parts = installed_file.split("/")
    return any(fnmatch.fnmatchcase("/".join(parts[:n]), pattern) for n in range(1, len(parts) + 1))


def main():
    if len(sys.argv) != 3:
        fail("usage: debian_install_files_cover_cmake_install.py SOURCE_DIR BUILD_DIR")
    source, build = sys.argv[1:]
    debian = os.path.join(source, "debian")
    packages = control_packages(os.path.join(debian, "control"))
    if not packages:
        fail("debian/control names no binary package")

    lists = {}  # owner (package name or "not-installed") -> [(file, line, pattern)]
    for name in sorted(os.listdir(debian)):
        if name.endswith(".install"):
            package = name[: -len(".install")]
            if package not in packages:
                fail(f"debian/{name}: no binary package '{package}' in debian/control")
            owner = package
        elif name == "not-installed":
            owner = "not-installed"
        else:
            continue
        lists[owner] = [(name, number, pattern.replace("${DEB_HOST_MULTIARCH}/", ""))
                        for number, pattern in entries(os.path.join(debian, name))]
    for package in packages:
        if package not in lists:
            fail(f"binary package {package} has no debian/{package}.install")

    with tempfile.TemporaryDirectory() as destdir:
        run = subprocess.run(["cmake", "--install", build, "--prefix", "/usr"],
                             env=dict(os.environ, DESTDIR=destdir),
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if run.returncode != 0:
            print(run.stdout)
            fail(f"cmake --install {build} --prefix /usr (DESTDIR) failed")
        installed = sorted(os.path.relpath(os.path.join(folder, f), destdir)
                           for folder, _, files in os.walk(destdir) for f in files)
    if not installed:
        fail("cmake --install wrote no file")
    outside = [f for f in installed if not f.startswith("usr/")]
    if outside:
        fail("installed outside the prefix /usr: " + ", ".join(outside))

    problems = []
    for f in installed:
        owners = [f"debian/{name}:{number}" for owner, lines in lists.items()
                  for name, number, pattern in lines if matches(pattern, f)]
        if len(owners) != 1:
            problems.append(f"/{f}: in {len(owners)} lists ({', '.join(owners) or 'none'}); "
                            "it must be in exactly one debian/*.install or debian/not-installed")
    for owner, lines in lists.items():
        for name, number, pattern in lines:
            if not any(matches(pattern, f) for f in installed):
                problems.append(f"debian/{name}:{number}: '{pattern}' matches nothing "
                                "cmake --install writes")
    for problem in problems:
        print("FAIL: " + problem)
    if problems:
        sys.exit(1)
    for owner, lines in sorted(lists.items()):
        count = sum(1 for f in installed if any(matches(p, f) for _, _, p in lines))
        print(f"{owner}: {count} file(s)")
    print(f"ok: {len(installed)} installed files, each in exactly one list")


main()
