#!/usr/bin/env bash
# Configures and builds skillbridge (Release) into build/. Usage: scripts/build.sh [build-dir]
# When the Python module was built, Debian's /usr/bin/python3 is pointed at it with a .pth file
# in its site directory, so that `import skillbridge` works without PYTHONPATH (docs/python.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$root/build}")  # absolute: the .pth below names it
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
if [[ -d $build/python/skillbridge && -x /usr/bin/python3 ]]; then
  site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
  if mkdir -p "$site" 2>/dev/null && [[ -w $site ]]; then
    echo "$build/python" >"$site/skillbridge.pth.tmp" && mv "$site/skillbridge.pth.tmp" "$site/skillbridge.pth"
    echo "build: /usr/bin/python3 imports skillbridge from $build/python ($site/skillbridge.pth)"
  else
    echo "build: $site is not writable; use PYTHONPATH=$build/python" >&2
  fi
fi
