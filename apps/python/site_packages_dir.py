"""Prints where this interpreter finds packages under PREFIX, relative to it (CMake's install
folder of the Python package): the site-packages folder on sys.path under PREFIX nearest to it
(Debian: lib/python3.X/dist-packages for /usr/local, lib/python3/dist-packages for /usr), else
the posix_prefix scheme's (lib/python3.X/site-packages: on PYTHONPATH, or a venv's).

Usage: python3 site_packages_dir.py PREFIX
"""
import os
import sys
import sysconfig

prefix = os.path.realpath(sys.argv[1])
found = []
for path in [sysconfig.get_path("platlib"), sysconfig.get_path("purelib"), *sys.path]:
    real = os.path.realpath(path) if path else ""
    if os.path.basename(real) in ("site-packages", "dist-packages") and \
            real.startswith(prefix + os.sep):
        found.append(os.path.relpath(real, prefix))
if found:
    print(min(found, key=lambda p: len(p.split(os.sep))))  # the first of the nearest
else:
    print(os.path.relpath(sysconfig.get_path("platlib", "posix_prefix",
                                             vars={"base": prefix, "platbase": prefix}), prefix))
