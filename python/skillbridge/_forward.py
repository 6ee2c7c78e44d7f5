"""Read-only properties that forward to the C++ core (self._core), the one form for the many
values the Python classes pass through unchanged."""


def core_value(name, doc=None):
    """A property that returns self._core.<name> (a core attribute)."""
    return property(lambda self: getattr(self._core, name), doc=doc)


def core_call(name, doc=None):
    """A property that returns self._core.<name>() (a core method that copies state out)."""
    return property(lambda self: getattr(self._core, name)(), doc=doc)
