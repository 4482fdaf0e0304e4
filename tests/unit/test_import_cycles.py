"""No import cycles among the project's modules: every import counts, at module level, under
TYPE_CHECKING or inside a function, since a cycle for typing only is still two modules that
each need the other (a type belongs to the module that owns it)."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / 'src'


def module_files() -> dict[str, Path]:
    """Each module of src/*/uam_* by its dotted name (a package by its __init__.py)."""
    modules = {}
    for path in sorted(SRC.glob('*/uam_*/**/*.py')):
        parts = path.relative_to(SRC).with_suffix('').parts[1:]   # src/<package>/<its modules>
        modules['.'.join(parts[:-1] if parts[-1] == '__init__' else parts)] = path
    return modules


def imported(path: Path, name: str, modules: dict[str, Path]) -> set[str]:
    """The project's modules that the module `name` at `path` imports: `import a.b`, `from a
    import b` (the module a.b where it is one, else a), relative imports resolved."""
    package = name if path.name == '__init__.py' else name.rpartition('.')[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ''
            if node.level:
                anchor = package.split('.')[:len(package.split('.')) - node.level + 1]
                base = '.'.join(anchor + ([base] if base else []))
            found.update(f'{base}.{alias.name}' if f'{base}.{alias.name}' in modules else base
                         for alias in node.names)
    return {module for module in found if module in modules and module != name}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of the graph as the modules along it (the first repeated at the end), or None."""
    state: dict[str, str] = {}
    stack: list[str] = []

    def visit(module: str) -> list[str] | None:
        state[module] = 'open'
        stack.append(module)
        for target in sorted(graph[module]):
            if state.get(target) == 'open':
                return stack[stack.index(target):] + [target]
            if target not in state and (cycle := visit(target)):
                return cycle
        state[module] = 'done'
        stack.pop()
        return None

    for module in sorted(graph):
        if module not in state and (cycle := visit(module)):
            return cycle
    return None


def test_the_module_graph_has_no_cycle():
    modules = module_files()
    assert {'uam_sim.graph', 'uam_clik.params', 'uam_bringup.configuration.scenario'} <= modules.keys()
    graph = {name: imported(path, name, modules) for name, path in modules.items()}
    cycle = find_cycle(graph)
    assert cycle is None, 'import cycle: ' + ' -> '.join(cycle or [])


def test_a_cycle_is_named():
    assert find_cycle({'a': {'b'}, 'b': {'c'}, 'c': {'a'}, 'd': set()}) == ['a', 'b', 'c', 'a']
    assert find_cycle({'a': {'b'}, 'b': set()}) is None
