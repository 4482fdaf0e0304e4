"""Looking up an implementation by name: in a registry of the project's own, or, for one that lives
outside the tree (a research model, a test double), by its import path `package.module:Name`, as
gymnasium's entry points name theirs. The registries of plant models, base controllers and wind
models resolve their scenario keys through `resolve`, so a value is spelled the same way for all."""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from typing import TypeVar

from uam_sim.params import ParameterError, quoted

T = TypeVar('T')


def resolve(key: str, registry: Mapping[str, T], name: str) -> T:
    """registry[name], or the object a `package.module:Name` path names; a ParameterError naming
    `key` (e.g. 'plant.model') and what it allows otherwise."""
    if name in registry:
        return registry[name]
    allowed = f"one of {', '.join(registry)}, or an import path package.module:Name"
    module, _, attribute = name.partition(':')
    if not module or not attribute:
        raise ParameterError(f'{key}: {quoted(name)} is not {allowed}')
    try:
        found = getattr(importlib.import_module(module), attribute)
    except ImportError as error:
        raise ParameterError(f'{key}: {quoted(name)}: module {module} cannot be imported ({error})') from None
    except AttributeError:
        raise ParameterError(f'{key}: {quoted(name)}: module {module} has no {attribute}') from None
    return found
