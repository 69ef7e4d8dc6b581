"""YAML for scenes, studies, scales and reference data: like ``yaml.safe_load``
but a key given twice in one mapping is an error (PyYAML keeps the last, and
the solver refuses it: the two would otherwise read one file differently).
A second document is an error too (``yaml.load`` refuses it already)."""

from pathlib import Path

import yaml

_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class DuplicateKeyError(yaml.constructor.ConstructorError):
    """A mapping repeats a key; the message names the key and both lines."""


class StrictLoader(_Base):
    """SafeLoader (the C parser where PyYAML has it) refusing duplicate keys."""


def _construct_mapping(loader, node, deep=False):
    first = {}
    for key_node, _ in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":
            continue  # `<<: *base` merges are overridden by design
        key = loader.construct_object(key_node, deep=True)
        try:
            hash(key)
        except TypeError:
            continue  # the constructor reports an unhashable key itself
        if key in first:
            raise DuplicateKeyError(
                "while constructing a mapping",
                node.start_mark,
                f"duplicate key {key!r} (first given at line {first[key] + 1})",
                key_node.start_mark,
            )
        first[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def load(text):
    """Parse YAML text (or an open stream) like ``yaml.safe_load``, refusing duplicate keys."""
    return yaml.load(text, Loader=StrictLoader)


def load_file(path):
    """Parse a YAML file; errors name the file, line and key."""
    with open(Path(path), encoding="utf-8") as f:
        return yaml.load(f, Loader=StrictLoader)
