#!/usr/bin/env bash
# Sets up whatever is missing, builds the release wasm and serves the page on
# 127.0.0.1. PORT=8080 by default; the next free port is taken if it is busy.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
PORT=$(python3 - "${PORT:-8080}" <<'PY'
import socket, sys
p = int(sys.argv[1])
for port in range(p, p + 100):
    s = socket.socket()
    try:
        s.bind(("127.0.0.1", port)); s.close(); print(port); break
    except OSError:
        s.close()
PY
)
echo
echo "wheel-polygon is served at http://127.0.0.1:$PORT/  (Ctrl-C stops it)"
exec python3 -m http.server "$PORT" --bind 127.0.0.1 --directory www
