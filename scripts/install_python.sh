#!/usr/bin/env bash
# Installs the built Python package (BUILD_DIR/python/ocp_group, default build/) into the system
# python3's site directory (Debian: /usr/local/lib/python3.11/dist-packages), so that
# `python3 -c "import ocp_group"` works from any directory. Skips quietly when the module was not built
# (no pybind11) or the place is not writable (not root).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
python=/usr/bin/python3
package="$build_dir/python/ocp_group"
if ! ls "$package"/_ocp_group.*.so >/dev/null 2>&1; then
  echo "install_python: no Python module in $package (pybind11 not found?); skipped"
  exit 0
fi
site=$("$python" -c 'import site; print(site.getsitepackages()[0])')
if ! mkdir -p "$site" 2>/dev/null || [[ ! -w "$site" ]]; then
  echo "install_python: $site is not writable; use PYTHONPATH=$build_dir/python instead"
  exit 0
fi
# Whole or not at all: a staging copy, then exchanged for the installed one.
stage="$site/.ocp_group.staging.$$"
rm -rf "$stage" && mkdir -p "$stage"
cp "$package"/__init__.py "$package"/_ocp_group.*.so "$stage"/
rm -rf "$site/ocp_group.old" && { [[ -e "$site/ocp_group" ]] && mv "$site/ocp_group" "$site/ocp_group.old" || true; }
mv "$stage" "$site/ocp_group" && rm -rf "$site/ocp_group.old"
(cd / && "$python" -c "import ocp_group") && echo "install_python: ocp_group installed in $site"
