"""Make a prefix (the venv) look like an ament install of our packages for `ros2 run` / launch_ros.

For each package: the resource-index marker, per-file links under share/<pkg> (ros2 launch does
not follow directory links) and lib/<pkg>/<exe> links to the venv's console scripts. Idempotent.
"""
import argparse
import os
import re
import sys
from pathlib import Path


def console_scripts(package_dir):
    """Executable names declared in setup.py's console_scripts."""
    text = (package_dir / 'setup.py').read_text()
    return re.findall(r"'([A-Za-z0-9_]+)\s*=\s*[A-Za-z0-9_.]+:[A-Za-z0-9_]+'", text)


def link(target, link_path):
    link_path.parent.mkdir(parents=True, exist_ok=True)
    if link_path.is_symlink() and os.readlink(link_path) == str(target):
        return False
    if link_path.exists() or link_path.is_symlink():
        link_path.unlink()
    link_path.symlink_to(target)
    return True


def register(prefix, package_dir):
    name = package_dir.name
    changed = 0
    marker = prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / name
    marker.parent.mkdir(parents=True, exist_ok=True)
    if not marker.exists():
        marker.write_text('')
        changed += 1
    changed += link(package_dir / 'package.xml', prefix / 'share' / name / 'package.xml')
    executables = console_scripts(package_dir)
    for exe in executables:
        script = prefix / 'bin' / exe
        if not script.exists():
            sys.exit(f'ament_register: {script} missing; is {name} pip-installed into {prefix}?')
        changed += link(script, prefix / 'lib' / name / exe)
    # an executable the package no longer declares (moved to another package) must not stay findable here
    lib = prefix / 'lib' / name
    for stale in sorted(lib.iterdir()) if lib.is_dir() else ():
        if stale.is_symlink() and stale.name not in executables:
            stale.unlink()
            changed += 1
    return changed


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--prefix', required=True, type=Path)
    parser.add_argument('packages', nargs='+', type=Path)
    args = parser.parse_args()
    total = sum(register(args.prefix.resolve(), p.resolve()) for p in args.packages)
    print(f'ament_register: {len(args.packages)} packages in {args.prefix}, {total} entries changed')


if __name__ == '__main__':
    main()
