"""make()'s config={...} as the text overrides the C++ tasks parse (env/config.h): each value
must be a bool, an int, a float or a str; unknown keys fail in C++, naming the valid ones."""
import math
import numbers

import numpy as np

from ._core import InputError


def config_items(config):
    if config is None:
        return []
    if not hasattr(config, "items"):
        raise TypeError(f"config: {type(config).__name__}: expected a dict of key: value")
    items = []
    for key, value in config.items():
        if not isinstance(key, str):
            raise TypeError(f"config key {key!r}: expected a str")
        if isinstance(value, (bool, np.bool_)):
            text = "true" if value else "false"
        elif isinstance(value, numbers.Integral):
            text = str(int(value))
        elif isinstance(value, numbers.Real):
            if not math.isfinite(value):
                raise InputError(f"config: key '{key}': value {value}: must be finite")
            text = repr(float(value))  # shortest round-trip form, as the C++ side writes
        elif isinstance(value, str):
            text = value
        else:
            raise TypeError(
                f"config: key '{key}': {type(value).__name__}: expected bool, int, float or str"
            )
        items.append((key, text))
    return items


def check_seed(seed, what="seed"):
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"{what}: {type(seed).__name__}: expected an int or None")
    if not 0 <= int(seed) < 2**64:
        raise InputError(f"{what}: value {seed}: must be in [0, 2**64)")
    return int(seed)
