"""The node graph's one registry (config/node_graph.yaml): which package and executable run each node,
which config/ros file holds its parameters and which class composes it; read by launch/*.launch.py and
`neuroface graph`, so that adding or renaming a node is one edit.  No rclpy import."""
import importlib
from dataclasses import dataclass
from pathlib import Path

REGISTRY_FILE = 'node_graph.yaml'


@dataclass(frozen=True)
class NodeEntry:
    package: str
    executable: str           # also the node's name
    parameters: str           # file name in config/ros
    node_class: str           # 'module:Class', what `neuroface graph --one-process` builds
    composes: tuple = ()      # nodes living in this node's process (the simulator's reflex_controller)
    replaces: tuple = ()      # graph nodes a source stands in for (openface_replay: au_extractor)
    starts_after: tuple = ()  # `neuroface graph` starts it once these nodes are built (off the first face's path)
    first_frame_after: tuple = ()  # a source: `neuroface graph` holds its first frame until these nodes are built

    @property
    def name(self):
        return self.executable

    def load_class(self):
        module, cls = self.node_class.split(':')
        return getattr(importlib.import_module(module), cls)


@dataclass(frozen=True)
class Registry:
    sources: dict             # kind of input ('video', 'camera', 'bag', 'openface') -> NodeEntry
    nodes: tuple              # the processing graph, in start order

    def graph_for(self, source):
        """The processing nodes that run beside `source` (a NodeEntry of `sources`)."""
        return [n for n in self.nodes if n.executable not in source.replaces]

    def node(self, executable):
        for entry in (*self.nodes, *self.sources.values()):
            if entry.executable == executable:
                return entry
        raise KeyError(f'no node {executable!r} in the registry; known: {" ".join(self.names())}')

    def names(self):
        return [n.executable for n in self.nodes]


def _entry(data):
    return NodeEntry(package=data['package'], executable=data['executable'], parameters=data['parameters'],
                     node_class=data['class'], composes=tuple(data.get('composes', ())),
                     replaces=tuple(data.get('replaces', ())), starts_after=tuple(data.get('starts_after', ())),
                     first_frame_after=tuple(data.get('first_frame_after', ())))


def load(path=None):
    """The registry in `path` (default: config/node_graph.yaml of this checkout or install)."""
    import yaml
    if path is None:
        from neuroface.paths import config_file
        path = config_file(REGISTRY_FILE)
    data = yaml.safe_load(Path(path).read_text())
    return Registry(sources={kind: _entry(entry) for kind, entry in data['sources'].items()},
                    nodes=tuple(_entry(entry) for entry in data['nodes']))
