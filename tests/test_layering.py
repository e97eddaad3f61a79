"""The house's layers (README, "The house"): no import runs back up, and no package reaches into another's nodes.

    ground  neuroface            paths, assets, ROS message conversion, stamps, node start/stop, registry
    peers   face_perception, face_sim, neck_controller, face_controller
    top     neuroface_system     the whole head composed (HeadSimulation, the simulator node) and the CLI

A package imports its own layer's modules and those below. Peers import each other's core modules only along
PEER_CORE (acyclic) and never each other's `nodes`; only the top composes nodes of other packages. Launch
files import the ground alone. Imports are read with ast from every file (function-level imports included,
and importlib.import_module('...') of a literal name), so a lazy import cannot hide a dependency.
"""
import ast
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYERS = {
    'neuroface': 0,
    'face_perception': 1, 'face_sim': 1, 'neck_controller': 1, 'face_controller': 1,
    'neuroface_system': 2,
}
ANY = None   # every core (non-node) module of that peer
# peer -> {peer it may import: which of its core modules}, and why
PEER_CORE = {
    # the network maps the extractor's AUs to the face's muscles; its training data is simulate-render-read
    'face_controller': {'face_perception': ANY, 'face_sim': ANY},
    # the renderer draws the neck posed by the neck's kinematics (face_sim/neck_pose.py), nothing of its dynamics
    'face_sim': {'neck_controller': {'skeleton', 'head_target', 'posture'}},
}


def imported_modules(source, filename='<source>'):
    """(line, absolute module name) of every import in `source`: import / from-import (level 0) and
    importlib.import_module / __import__ of a string literal."""
    found = []
    for node in ast.walk(ast.parse(source, filename)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            # `from pkg import nodes` names a submodule as much as `import pkg.nodes` does
            found += [(node.lineno, f'{node.module}.{alias.name}') for alias in node.names]
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) \
                and isinstance(node.args[0].value, str):
            func = node.func
            name = func.attr if isinstance(func, ast.Attribute) else getattr(func, 'id', '')
            if name in ('import_module', '__import__'):
                found.append((node.lineno, node.args[0].value))
    return found


def violations(package, source, filename='<source>'):
    """Why each project import of `source` (a module of `package`, or of 'launch') breaks the layering."""
    out = []
    for line, module in imported_modules(source, filename):
        parts = module.split('.')
        target = parts[0]
        if target not in LAYERS or target == package:
            continue
        where = f'{filename}:{line} imports {module}'
        if package == 'launch':
            if LAYERS[target] != 0:
                out.append(f'{where}: a launch file reads the registry (ground) only')
            continue
        if LAYERS[target] > LAYERS[package]:
            out.append(f'{where}: runs back up ({package} is layer {LAYERS[package]}, {target} layer {LAYERS[target]})')
        elif LAYERS[target] == LAYERS[package]:
            if len(parts) > 1 and parts[1] == 'nodes':
                out.append(f"{where}: a peer's node (only the top composes nodes)")
            elif target not in PEER_CORE.get(package, {}):
                out.append(f'{where}: sideways, not in PEER_CORE[{package!r}]')
            elif PEER_CORE[package][target] is not ANY and (len(parts) < 2 or parts[1] not in PEER_CORE[package][target]):
                out.append(f'{where}: sideways, {target} modules allowed: {sorted(PEER_CORE[package][target])}')
    return out


def package_dirs():
    return sorted(p for p in (ROOT / 'src').iterdir() if (p / p.name).is_dir())


def test_every_package_has_a_layer():
    assert [p.name for p in package_dirs()] == sorted(LAYERS)


def test_no_import_runs_back_up_or_into_a_peers_nodes():
    found = []
    for package_dir in package_dirs():
        for path in sorted((package_dir / package_dir.name).rglob('*.py')):
            found += violations(package_dir.name, path.read_text(), str(path.relative_to(ROOT)))
    for path in sorted((ROOT / 'launch').glob('*.py')):
        found += violations('launch', path.read_text(), str(path.relative_to(ROOT)))
    assert not found, '\n'.join(found)


def test_peer_core_imports_are_acyclic():
    edges = {peer: set(targets) for peer, targets in PEER_CORE.items()}
    done, path = set(), []

    def visit(node):
        assert node not in path, f'PEER_CORE cycle: {" -> ".join(path + [node])}'
        if node in done:
            return
        path.append(node)
        for target in edges.get(node, ()):
            assert LAYERS[target] == LAYERS[node] == 1, f'PEER_CORE names {node} -> {target}, not two peers'
            visit(target)
        path.pop()
        done.add(node)
    for peer in edges:
        visit(peer)


def test_every_package_is_ament_python_and_declares_what_it_imports():
    for package_dir in package_dirs():
        name = package_dir.name
        for needed in ('setup.py', 'setup.cfg', 'package.xml', f'resource/{name}'):
            assert (package_dir / needed).is_file(), f'{name}: {needed} missing'
        xml = ET.parse(package_dir / 'package.xml').getroot()
        assert xml.findtext('name') == name
        assert xml.findtext('export/build_type') == 'ament_python'
        declared = {e.text for e in xml.findall('exec_depend')}
        used = {module.split('.')[0] for path in (package_dir / name).rglob('*.py')
                for _, module in imported_modules(path.read_text())} & set(LAYERS) - {name}
        assert used <= declared, f'{name}/package.xml lacks <exec_depend> for {sorted(used - declared)}'


@pytest.mark.parametrize('package, source, why', [
    ('neuroface', 'from neuroface_system.cli import main', 'runs back up'),
    ('face_sim', 'def f():\n    from neck_controller.nodes.reflex_controller import ReflexControllerNode',
     "a peer's node"),
    ('face_sim', 'from neck_controller import nodes', "a peer's node"),
    ('neck_controller', 'import face_sim.tissue', 'sideways'),
    ('face_sim', 'from neck_controller.simulation import NeckSimulation', 'modules allowed'),
    ('face_perception', "import importlib\nimportlib.import_module('face_controller.network')", 'sideways'),
    ('face_controller', 'from neuroface_system.transfer import Transfer', 'runs back up'),
    ('launch', 'from face_perception.nodes import video_source', 'registry (ground) only'),
])
def test_the_checker_catches_each_kind_of_break(package, source, why):
    found = violations(package, source)
    assert len(found) == 1 and why in found[0], found


@pytest.mark.parametrize('package, source', [
    ('neuroface_system', 'from neck_controller.nodes.reflex_controller import ReflexControllerNode'),
    ('face_controller', 'from face_sim.muscles import ACTUATOR_NAMES'),
    ('face_sim', 'from neck_controller.skeleton import NeckSkeleton'),
    ('face_perception', 'from neuroface import ros_lifecycle\nfrom .nodes import au_extractor'),
    ('launch', 'from neuroface import node_registry'),
])
def test_the_checker_lets_the_layering_through(package, source):
    assert violations(package, source) == []
