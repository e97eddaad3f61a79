"""`import mediapipe` without the price of what we never use: mediapipe/__init__.py imports mp.solutions, whose
drawing helpers import matplotlib.pyplot, 1.3 of the 2.0 s `import mediapipe` took in a loaded au_extractor
(0.75 s of CPU). Those two modules are made here and run on first use of one of their names instead."""
import importlib.util
import sys

DEFERRED = ('drawing_utils', 'drawing_styles')   # mediapipe.python.solutions.*; nothing else imports them


def _defer(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)

    def load(attribute):   # PEP 562: called for a name the module does not have yet
        del module.__getattr__
        spec.loader.exec_module(module)
        return getattr(module, attribute)
    module.__getattr__ = load
    sys.modules[name] = module
    return module


def import_mediapipe():
    """The mediapipe package (mp.solutions.drawing_utils and drawing_styles load when first used)."""
    if 'mediapipe' in sys.modules:
        return sys.modules['mediapipe']
    root = importlib.util.find_spec('mediapipe').submodule_search_locations[0]
    deferred = {name: _defer(f'mediapipe.python.solutions.{name}', f'{root}/python/solutions/{name}.py')
                for name in DEFERRED}
    import mediapipe
    for name, module in deferred.items():   # an import that finds a module in sys.modules binds no attribute
        setattr(mediapipe.solutions, name, module)
    return mediapipe
