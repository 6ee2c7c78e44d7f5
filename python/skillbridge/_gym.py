"""Whether Gymnasium is used: the envs subclass gymnasium.Env and use gymnasium.spaces.Box when
the package imports, and fall back to the look-alikes in _spaces.py when it does not (it is not
a Debian package). SKILLBRIDGE_NO_GYMNASIUM=1 forces the fallback, for testing it."""
import os

gymnasium = None
if os.environ.get("SKILLBRIDGE_NO_GYMNASIUM", "") in ("", "0"):
    try:
        import gymnasium  # noqa: F811
    except ImportError:
        gymnasium = None

HAVE_GYMNASIUM = gymnasium is not None
