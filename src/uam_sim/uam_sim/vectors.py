"""The types of the numeric signatures: what a function takes as a vector of floats."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Union

import numpy as np

# A vector of floats: a tuple or list (parameters, messages) or a 1-D numpy array (states).
Vector = Union[Sequence[float], np.ndarray]
