# SPDX-License-Identifier: MIT
# Sourced by the scripts (". scripts/python.sh"): sets PY, the Python they run, once.
# $PYTHON when set; else Debian's /usr/bin/python3, where scripts/install-deps.sh puts
# python3-matplotlib and python3-numpy (a python3 earlier on PATH, e.g. a pyenv one, often lacks
# them); else python3 on PATH. Refuses loudly when none has matplotlib and numpy.
if [ -n "${PYTHON:-}" ]; then
  PY=$PYTHON
elif [ -x /usr/bin/python3 ]; then
  PY=/usr/bin/python3
else
  PY=$(command -v python3 || true)
fi
if [ -z "$PY" ] || ! "$PY" -c "import matplotlib, numpy" 2>/dev/null; then
  echo "$(basename "$0"): no python3 with matplotlib and numpy (${PY:-none found}); run" \
    "scripts/install-deps.sh --plots or set PYTHON" >&2
  exit 1
fi
