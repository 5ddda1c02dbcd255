"""YAML as mixsph writes and reads it. PyYAML follows YAML 1.1, where `1e-05` (no dot)
is a string; mixsph's reader, as YAML 1.2, takes it for a number. The loader here does
the same, so a resolved config's every number is a float or an int."""
import re

import yaml


class _Loader(yaml.SafeLoader):
    pass


_FLOAT = "tag:yaml.org,2002:float"
_Loader.yaml_implicit_resolvers = {
    first: [r for r in resolvers if r[0] != _FLOAT]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_Loader.add_implicit_resolver(_FLOAT, re.compile(r"""^(?:
     [-+]?[0-9][0-9_]*\.[0-9_]*(?:[eE][-+]?[0-9]+)?
    |[-+]?[0-9][0-9_]*[eE][-+]?[0-9]+
    |[-+]?\.[0-9_]+(?:[eE][-+]?[0-9]+)?
    |[-+]?\.(?:inf|Inf|INF)
    |\.(?:nan|NaN|NAN))$""", re.X), list("-+0123456789."))


def load(text):
    """The YAML document `text` as Python values."""
    return yaml.load(text, Loader=_Loader)


def load_file(path):
    with open(path) as f:
        return load(f.read())
