#!/usr/bin/env python3
"""junit-append.py INTO.xml FROM.xml PREFIX: appends every test case of FROM (CTest's JUnit XML)
to INTO, each renamed PREFIX + its name, and adds FROM's counts to INTO's testsuite attributes,
so that one stage of tools/test.sh can run CTest twice (stage 1 runs the raytrace label again
with OSGRT_BACKEND=egl) and tools/test-summary.py still reads one file per stage. A FROM that
does not exist or holds no test case leaves INTO as it is."""
import os
import sys
import xml.etree.ElementTree as ElementTree


def main(argv):
    if len(argv) != 4:
        sys.stderr.write("usage: junit-append.py INTO.xml FROM.xml PREFIX\n")
        return 2
    into_path, from_path, prefix = argv[1:]
    if not os.path.exists(from_path):
        return 0
    try:
        into = ElementTree.parse(into_path)
        extra = ElementTree.parse(from_path).getroot()
    except (OSError, ElementTree.ParseError) as error:
        sys.stderr.write("junit-append.py: %s\n" % error)
        return 1
    root = into.getroot()
    cases = extra.findall("testcase")
    for case in cases:
        for attribute in ("name", "classname"):
            if attribute in case.attrib:
                case.set(attribute, prefix + case.get(attribute))
        root.append(case)
    for count in ("tests", "failures", "disabled", "skipped"):
        total = int(root.get(count, "0")) + int(extra.get(count, "0"))
        root.set(count, str(total))
    if cases:
        into.write(into_path, encoding="UTF-8", xml_declaration=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
