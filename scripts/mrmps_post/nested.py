"""Dotted keys ("particles.spacing", "geometry.fluid.0.max.1") of nested dicts and lists."""


def lookup(node, dotted):
    """The value at a dotted key: dict entries by name, list entries by index. KeyError,
    IndexError or TypeError when the key is not there."""
    for part in dotted.split("."):
        node = node[int(part)] if isinstance(node, list) else node[part]
    return node
