"""Where the project's config, caches and outputs live, for source checkouts and installs alike."""
import os
from pathlib import Path


def repo_root():
    """The checkout holding `config/` and `src/`, found by walking up from this file; None if installed elsewhere."""
    for parent in Path(__file__).resolve().parents:
        if (parent / 'config').is_dir() and (parent / 'src' / 'neuroface').is_dir():
            return parent
    return None


def config_dir():
    """NEUROFACE_CONFIG, else the checkout's `config/`, else `share/neuroface/config` of the prefix."""
    explicit = os.environ.get('NEUROFACE_CONFIG')
    if explicit:
        return Path(explicit)
    root = repo_root()
    if root is not None:
        return root / 'config'
    import sys
    return Path(sys.prefix) / 'share' / 'neuroface' / 'config'


def cache_dir():
    """NEUROFACE_CACHE, else `<checkout>/.cache`, else ~/.cache/neuroface; created on demand."""
    explicit = os.environ.get('NEUROFACE_CACHE')
    if explicit:
        path = Path(explicit)
    else:
        root = repo_root()
        path = root / '.cache' if root is not None else Path.home() / '.cache' / 'neuroface'
    path.mkdir(parents=True, exist_ok=True)
    return path


def config_file(name):
    path = config_dir() / name
    if not path.is_file():
        raise FileNotFoundError(f'config file {path} not found (set NEUROFACE_CONFIG to the folder holding {name})')
    return path


def load_config(name):
    """Read one YAML file of `config/` into a dict (libyaml's parser where PyYAML has it: the pure-Python
    one took ~0.2 s a file, 1.5 s of a loaded simulator's start-up)."""
    import yaml
    with open(config_file(name)) as handle:
        return yaml.load(handle, Loader=getattr(yaml, 'CSafeLoader', yaml.SafeLoader))
