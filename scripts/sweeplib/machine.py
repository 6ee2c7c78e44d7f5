"""What machine a result came from, as reached.json and the sweep cells record it (no paths)."""
import os
import platform


def cpu_model(default=None):
    """The CPU's model name from /proc/cpuinfo, else `default` (platform's guess if None)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return default if default is not None else (platform.processor() or platform.machine())


def memory_gib():
    """Total memory in GiB, rounded, or None where /proc/meminfo cannot be read."""
    try:
        with open("/proc/meminfo") as f:
            return round(int(f.readline().split()[1]) / 1024 / 1024)
    except (OSError, ValueError, IndexError):
        return None
