"""The one YAML loader of what a user hands in: scenario files (and the claims in them),
campaign specs, `--set KEY=VALUE` values, plant config files and a campaign folder's records.

It is bounded, because everything after the parser walks the data whole: a document above
MAX_BYTES is refused unread, and one whose aliases would expand it beyond MAX_NODES nodes or
MAX_BYTES of scalar text is refused before a value is built. The parser itself shares an
aliased node instead of copying it, so an alias bomb (nine levels of nine-element aliases,
387 million nodes written out) parses in microseconds; it is the `repr` in an error message,
`json.dumps` or a deep copy afterwards that would expand it and hang.

Numbers are read as YAML 1.2 reads them: `1e-4` is a float (YAML 1.1, PyYAML's default,
wants a dot and reads `1e-4` as text, which is not what a user means).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from uam_sim.params import ParameterError

MAX_BYTES = 1 << 20       # a scenario is ~3 kB, a campaign spec well under 1 kB
MAX_NODES = 100_000       # a scenario has ~200 nodes; a grid of 12 keys x 1000 values has 12,000


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML's safe loader with YAML 1.2's floats, measuring each document before building it."""

    where = 'the YAML document'

    def get_single_node(self) -> Node | None:
        node = super().get_single_node()
        if node is not None:
            check_expansion(node, self.where)
        return node


Yaml12Loader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(r'''^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$''', re.X),
    list('-+0123456789.'))


def check_expansion(root: Node, where: str) -> None:
    """Refuse a node graph that, with every alias written out, has more than MAX_NODES nodes
    or MAX_BYTES of scalar text, or that contains itself. Each distinct node is visited once
    (its expanded size memoized), so the check costs the size of the text, not of the expansion."""
    sizes: dict[int, tuple[int, int]] = {}
    open_nodes: set[int] = set()

    def size(node: Node) -> tuple[int, int]:
        key = id(node)
        if key in sizes:
            return sizes[key]
        if key in open_nodes:
            raise ParameterError(f'{where}: an alias refers to a node that contains it (a recursive alias)')
        open_nodes.add(key)
        if isinstance(node, ScalarNode):
            nodes, text = 1, len(node.value)
        else:
            children: list[Node] = (list(node.value) if isinstance(node, SequenceNode) else
                                    [part for pair in node.value for part in pair] if isinstance(node, MappingNode)
                                    else [])
            nodes, text = 1, 0
            for child in children:
                child_nodes, child_text = size(child)
                nodes, text = nodes + child_nodes, text + child_text
                if nodes > MAX_NODES or text > MAX_BYTES:
                    raise ParameterError(f'{where}: its aliases expand it to more than {MAX_NODES} nodes or '
                                         f'{MAX_BYTES} characters (an alias bomb?); write the values out')
        open_nodes.discard(key)
        sizes[key] = nodes, text
        return nodes, text

    size(root)


def load_yaml(source: str | Path, where: str | None = None) -> Any:
    """The value of one YAML document: a text, or the file at a Path (read as UTF-8, at most
    MAX_BYTES). `where` names it in an error (default: the path). Bounds give a ParameterError;
    a syntax error is yaml.YAMLError, an unreadable file OSError or UnicodeDecodeError, for the
    caller to name as it knows the document."""
    if isinstance(source, Path):
        where = where or str(source)
        with open(source, 'rb') as handle:
            data = handle.read(MAX_BYTES + 1)   # a FIFO or /dev/zero stops here too
        if len(data) > MAX_BYTES:
            raise ParameterError(f'{where}: more than {MAX_BYTES} bytes, more than a YAML document here may have')
        text = data.decode('utf-8')
    else:
        where = where or 'the YAML value'
        if len(source) > MAX_BYTES:
            raise ParameterError(f'{where}: {len(source)} characters, more than the {MAX_BYTES} a YAML value '
                                 'may have')
        text = source
    loader = Yaml12Loader(text)
    loader.where = where
    try:
        return loader.get_single_data()
    except RecursionError:
        raise ParameterError(f'{where}: nested too deeply to be read') from None
    finally:
        loader.dispose()


def dump_yaml(data: Any) -> str:
    """`data` as YAML that load_yaml reads back, keys in their order."""
    return yaml.safe_dump(data, sort_keys=False)
