"""Messages of the graph's contract (uam_sim.topics): their rclpy classes, and the codec of their
CDR bytes the 1 kHz topics go through (uam_sim.cdr)."""

from __future__ import annotations

import functools
import importlib
from typing import Any

import numpy as np

from uam_sim.cdr import Codec, codec
from uam_sim.topics import Topic


@functools.cache
def message_class(topic: Topic) -> type:
    """The rclpy class of the topic's message type ('pkg/msg/Name' -> pkg.msg.Name)."""
    package, _, name = topic.msgtype.split('/')
    return getattr(importlib.import_module(f'{package}.msg'), name)


def topic_codec(topic: Topic) -> Codec:
    """The codec of the topic's message type."""
    return codec(message_class(topic))


def fill(message: Any, values: dict[str, Any]) -> Any:
    """Set the message's fields from `values` (uam_sim.topics.values); returns the message."""
    for name, value in values.items():
        setattr(message, name, value.tolist() if isinstance(value, np.ndarray) else value)
    return message
