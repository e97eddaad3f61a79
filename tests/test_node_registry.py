"""config/node_graph.yaml is the one node list: every entry names a real executable of its package, a
parameter file of config/ros holding its section, and a class that exists; the launch files and
`neuroface graph` take their nodes from it and write none themselves."""
import importlib.util
import re
from pathlib import Path

import yaml

from neuroface import node_registry

REPO = Path(__file__).resolve().parents[1]


def entries():
    registry = node_registry.load()
    return [*registry.nodes, *registry.sources.values()]


def test_every_entry_is_a_console_script_with_a_parameter_section_and_a_class():
    for entry in entries():
        setup = (REPO / 'src' / entry.package / 'setup.py').read_text()
        assert re.search(rf"['\"]{entry.executable} *= *{entry.package}\.nodes\.", setup), \
            f'{entry.executable} is not a console script of {entry.package}'
        params = yaml.safe_load((REPO / 'config' / 'ros' / entry.parameters).read_text())
        assert entry.executable in params, f'{entry.parameters} has no section {entry.executable}'
        for composed in entry.composes:
            assert composed in params, f'{entry.parameters} has no section for the composed {composed}'
        module, cls = entry.node_class.split(':')
        assert importlib.util.find_spec(module) is not None, module
        assert re.search(rf'^class {cls}\(', Path(importlib.util.find_spec(module).origin).read_text(), re.M), \
            f'{module} defines no class {cls}'


def test_graph_command_and_launch_files_read_the_registry():
    from neuroface_system.commands import graph
    registry = node_registry.load()
    assert [n[1] for n in graph.NODES] == registry.names()
    openface = graph.graph_nodes(graph._row(registry.sources['openface']) + ({},))
    assert 'au_extractor' not in [n[1] for n in openface]
    for launch_file in sorted((REPO / 'launch').glob('*.launch.py')):
        text = launch_file.read_text()
        assert 'node_registry' in text, f'{launch_file.name} does not read the registry'
        for name in registry.names() + [s.executable for s in registry.sources.values()]:
            assert f"'{name}'" not in text, f'{launch_file.name} writes the node name {name} itself'


def test_parameters_declared_from_config_have_a_default_there():
    from neuroface.ros_lifecycle import parameter_defaults
    for node, names in {'simulator': ['frame_rate_hz', 'chunk_s', 'real_time_factor', 'render_size', 'mesh_rate_hz',
                                      'frame_id', 'max_sim_time'],
                        'reflex_controller': ['diagnostics_rate_hz'],
                        'au_extractor': ['face_selection', 'max_faces', 'neutral_image'],
                        'expression_controller': ['weights', 'hold_time', 'relax_time']}.items():
        path, defaults = parameter_defaults(node)
        assert set(names) <= set(defaults), f'{path} lacks {set(names) - set(defaults)}'
    # the reflex gains are the model's own, written once
    _, reflex = parameter_defaults('reflex_controller')
    assert 'kp' not in reflex and 'kd' not in reflex


def test_no_node_writes_a_default_in_code():
    """Every node file under src/*/*/nodes declares its parameters from config/ros (declare_defaults), each
    named there; `declare_parameter(name, <literal>)` would be a second copy of a default."""
    import ast
    from neuroface.ros_lifecycle import parameter_defaults
    node_files = sorted(p for p in (REPO / 'src').glob('*/*/nodes/*.py') if p.name != '__init__.py')
    assert len(node_files) >= 8
    for path in node_files:
        declared = []
        for call in ast.walk(ast.parse(path.read_text())):
            if not isinstance(call, ast.Call) or not isinstance(call.func, ast.Attribute):
                continue
            if call.func.attr == 'declare_parameter' and len(call.args) > 1:
                assert not isinstance(call.args[1], ast.Constant), \
                    f'{path.name}:{call.lineno} writes the default of {ast.unparse(call.args[0])} in code'
            if call.func.attr == 'declare_defaults':
                declared += [a.value for a in call.args[1:] if isinstance(a, ast.Constant)]
        if declared:
            file, defaults = parameter_defaults(path.stem)
            assert set(declared) <= set(defaults), f'{path.stem}: {file} lacks {set(declared) - set(defaults)}'
