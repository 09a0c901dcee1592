#!/usr/bin/env bash
# The cross-engine browser tests (tests/engines/README.md): WebKitGTK's MiniBrowser through
# WebKitWebDriver and Firefox ESR through geckodriver, both on an Xvfb display, against the
# built app in dist/. Starts everything it needs itself (Xvfb, the drivers, a static server on
# 127.0.0.1, each on a free display or port) and stops what it started, by process group id,
# whether the tests pass or fail.
#
#   bash tests/engines/run.sh                  all three suites
#   ENGINES="firefox" bash tests/engines/run.sh   a subset of: webkit firefox webkit-c
#   ENGINES_DIST=path/to/dist bash tests/engines/run.sh   another build (default dist/)
#   ENGINES_GREP="grab|drag" bash tests/engines/run.sh    only the tests whose names match
set -euo pipefail
cd "$(dirname "$0")/../.."
export PATH="$HOME/.cargo/bin:$PATH"

ENGINES=${ENGINES:-webkit firefox webkit-c}
MINIBROWSER=${ENGINES_MINIBROWSER:-/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser}
FIREFOX=${ENGINES_FIREFOX:-/usr/bin/firefox-esr}
DIST=${ENGINES_DIST:-dist}
OUT=target/engines-tests

say() { printf 'engines: %s\n' "$*"; }
fail() { printf 'engines: error: %s\n' "$*" >&2; exit 1; }
need() { command -v "$1" >/dev/null || fail "$1 not found: run bash scripts/setup.sh"; }

[ -f "$DIST/index.html" ] || fail "no $DIST/index.html: build the app first (bash scripts/build-web.sh)"
[ -d node_modules/webdriverio ] || fail "webdriverio is not installed: run bash scripts/setup.sh (npm ci)"
need Xvfb
want_webkit=0 want_webkit_c=0 want_firefox=0
for engine in $ENGINES; do
  case $engine in
    webkit) want_webkit=1 ;;
    webkit-c) want_webkit_c=1 ;;
    firefox) want_firefox=1 ;;
    *) fail "unknown engine '$engine' in ENGINES (webkit, firefox, webkit-c)" ;;
  esac
done
if [ $((want_webkit + want_webkit_c)) -gt 0 ]; then
  need WebKitWebDriver
  [ -x "$MINIBROWSER" ] || fail "no MiniBrowser at $MINIBROWSER: run bash scripts/setup.sh (webkit2gtk-driver)"
fi
if [ $want_firefox -eq 1 ]; then
  need geckodriver
  [ -x "$FIREFOX" ] || fail "no Firefox at $FIREFOX: run bash scripts/setup.sh (firefox-esr)"
fi

logs=$(mktemp -d /tmp/twolinks-engines.XXXXXX)
groups=() # process group ids of what this script started (each leads its own group)

stop_all() {
  local rc=$?
  local i
  for ((i = ${#groups[@]} - 1; i >= 0; i--)); do kill -TERM -- "-${groups[i]}" 2>/dev/null || true; done
  for i in "${groups[@]}"; do
    for _ in $(seq 50); do kill -0 -- "-$i" 2>/dev/null || break; sleep 0.1; done
    kill -KILL -- "-$i" 2>/dev/null || true
  done
  if [ "$rc" -ne 0 ]; then
    for log in "$logs"/*.log; do
      [ -s "$log" ] || continue
      printf -- '--- %s (last lines)\n' "$(basename "$log")" >&2
      tail -n 15 "$log" >&2
    done
  fi
  rm -rf "$logs"
  exit "$rc"
}
trap stop_all EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# start NAME COMMAND...: runs COMMAND in a process group of its own, output in $logs/NAME.log.
# (A background job of a script is not a group leader, so setsid execs in place: $! is the
# command itself and the group's id.)
start() {
  local name=$1
  shift
  setsid "$@" >"$logs/$name.log" 2>&1 </dev/null &
  groups+=("$!")
}

# wait_http NAME URL: until URL answers 2xx (30 s).
wait_http() {
  local deadline=$((SECONDS + 30))
  while [ $SECONDS -lt $deadline ]; do
    node -e 'fetch(process.argv[1]).then((r) => process.exit(r.ok ? 0 : 1), () => process.exit(1))' "$2" && return 0
    sleep 0.2
  done
  fail "$1 did not answer at $2 within 30 s"
}

free_ports() { # free_ports N: N TCP ports free on 127.0.0.1 now
  node -e '
    const net = require("node:net");
    const n = Number(process.argv[1]);
    const servers = [];
    const next = () => {
      if (servers.length === n) {
        console.log(servers.map((s) => s.address().port).join(" "));
        servers.forEach((s) => s.close());
        return;
      }
      const s = net.createServer();
      s.listen(0, "127.0.0.1", () => { servers.push(s); next(); });
    };
    next();' "$1"
}

say "compiling the suite (tsc -p tests/engines/tsconfig.json)"
rm -rf "$OUT"
npx tsc -p tests/engines/tsconfig.json

read -r port_serve port_webkit port_webkit_c port_firefox < <(free_ports 4)

# One X display for every browser (headless Firefox has no WebGL2 here; on Xvfb it has).
start xvfb Xvfb -displayfd 3 -screen 0 1280x900x24 -nolisten tcp 3>"$logs/display"
for _ in $(seq 100); do [ -s "$logs/display" ] && break; sleep 0.1; done
[ -s "$logs/display" ] || fail "Xvfb did not start"
display=":$(tr -d '[:space:]' <"$logs/display")"
say "Xvfb on display $display"

start serve node "$OUT/engines/serve.js" "$DIST" "$port_serve"
wait_http "the static server" "http://127.0.0.1:$port_serve/"
export ENGINES_BASE_URL="http://127.0.0.1:$port_serve"
export ENGINES_MINIBROWSER="$MINIBROWSER" ENGINES_FIREFOX="$FIREFOX"

files=()
if [ $want_webkit -eq 1 ]; then
  start webkitwebdriver env -u LC_ALL -u LANGUAGE -u LC_MESSAGES DISPLAY="$display" LANG=en_US.UTF-8 \
    WebKitWebDriver --host=127.0.0.1 --port="$port_webkit"
  wait_http WebKitWebDriver "http://127.0.0.1:$port_webkit/status"
  export ENGINES_WEBKIT_URL="http://127.0.0.1:$port_webkit"
  files+=("$OUT/engines/webkit.test.js")
fi
if [ $want_firefox -eq 1 ]; then
  start geckodriver env -u MOZ_HEADLESS DISPLAY="$display" geckodriver --host 127.0.0.1 --port "$port_firefox"
  wait_http geckodriver "http://127.0.0.1:$port_firefox/status"
  export ENGINES_FIREFOX_URL="http://127.0.0.1:$port_firefox"
  files+=("$OUT/engines/firefox.test.js")
fi
if [ $want_webkit_c -eq 1 ]; then
  start webkitwebdriver-c env -u LC_ALL -u LANGUAGE -u LC_MESSAGES DISPLAY="$display" LANG=C.UTF-8 \
    WebKitWebDriver --host=127.0.0.1 --port="$port_webkit_c"
  wait_http "WebKitWebDriver (LANG=C.UTF-8)" "http://127.0.0.1:$port_webkit_c/status"
  export ENGINES_WEBKIT_C_URL="http://127.0.0.1:$port_webkit_c"
  files+=("$OUT/engines/webkit-c-locale.test.js")
fi

say "running ${ENGINES} against $ENGINES_BASE_URL"
started=$SECONDS
status=0
grep=()
[ -n "${ENGINES_GREP:-}" ] && grep=(--test-name-pattern="$ENGINES_GREP")
node --test --test-concurrency=1 --test-reporter=spec "${grep[@]}" "${files[@]}" || status=$?
say "done in $((SECONDS - started)) s"
exit "$status"
