#!/usr/bin/env bash
# vakhum serve side by side with nginx (issue 11 §4), in one run, with wrk
# on loopback. Both get one worker (vakhum --threads 1, nginx
# worker_processes 1) and wrk one thread, so that the 2 cores of the
# machine are shared alike. Prints each figure and its ratio to the goal.
#   bench/serve_bench.sh BUILD/vakhum [SECONDS]
# Needs Debian wrk and nginx-light (scripts/setup.sh --bench).
set -euo pipefail
vakhum=$(realpath "$1")
seconds=${2:-10}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT

# The tree: a 100 MB loose file, a small text file; nginx serves the same
# bytes as static files, with the entry's JSON as a static file too.
root="$work/tree"
mkdir -p "$root/DOC" "$root/DATA" "$work/static"
head -c 100000000 /dev/urandom >"$root/DATA/vakhum_subj006_big.bin"
printf 'vakhum benchmark text\n%.0s' $(seq 40) >"$root/DOC/notes.txt"
"$vakhum" db index "$root" --quiet >/dev/null
"$vakhum" serve "$root" --port 0 --threads 1 --no-index --quiet >"$work/serve.out" 2>&1 &
for _ in $(seq 100); do grep -q http:// "$work/serve.out" && break; sleep 0.1; done
url=$(grep -o 'http://[^ ]*' "$work/serve.out" | sed 's,/$,,')
serve_pid=$(jobs -p | tail -1)
big_id=$(curl -s "$url/api/entries?q=big" | python3 -c "import json,sys; print(json.load(sys.stdin)[0]['id'])")
small_id=$(curl -s "$url/api/entries?q=notes" | python3 -c "import json,sys; print(json.load(sys.stdin)[0]['id'])")
curl -s "$url/api/entries/$small_id" >"$work/static/entry.json"
cp "$root/DATA/vakhum_subj006_big.bin" "$work/static/big.bin"
cp "$root/DOC/notes.txt" "$work/static/notes.txt"

cat >"$work/nginx.conf" <<CONF
worker_processes 1;
daemon off;
pid $work/nginx.pid;
error_log $work/nginx-error.log;
events { worker_connections 4096; }
http {
  access_log off;
  sendfile on;
  tcp_nopush on;
  keepalive_requests 1000000;
  types { application/json json; application/octet-stream bin; text/plain txt; }
  client_body_temp_path $work/ngx-body; proxy_temp_path $work/ngx-proxy; fastcgi_temp_path $work/ngx-fcgi;
  uwsgi_temp_path $work/ngx-uwsgi; scgi_temp_path $work/ngx-scgi;
  server { listen 127.0.0.1:18181; root $work/static; }
}
CONF
chmod -R a+rX "$work"  # nginx's workers run as nobody
nginx -c "$work/nginx.conf" &
for _ in $(seq 50); do curl -s -o /dev/null http://127.0.0.1:18181/entry.json && break; sleep 0.1; done
ngx=http://127.0.0.1:18181
for f in entry.json notes.txt big.bin; do  # both serve the same bytes
  cmp -s <(curl -s "$ngx/$f") "$work/static/$f" || { echo "nginx does not serve $f" >&2; exit 1; }
done
cmp -s <(curl -s "$url/api/entries/$big_id/file") "$work/static/big.bin" || { echo "vakhum: wrong bytes" >&2; exit 1; }

rps() { wrk -t1 -c"$1" -d"${seconds}s" "${@:2}" | awk '/Requests\/sec/ {print $2}'; }
rate() { wrk -t1 -c1 -d"${seconds}s" "$1" | awk '/Transfer\/sec/ {v=$2; u=substr(v,length(v)-1); n=v+0;
  if (u=="GB") n*=1024; if (u=="KB") n/=1024; print n}'; }
ratio() { python3 -c "import sys; a,b,g=map(float,sys.argv[1:]); print(f'{a/b:.2f} (goal >= {g:.2f}: {\"met\" if a/b>=g else \"MISSED\"})')" "$@"; }

echo "small JSON entry ($(wc -c <"$work/static/entry.json") bytes), 64 connections:"
v=$(rps 64 "$url/api/entries/$small_id"); n=$(rps 64 "$ngx/entry.json")
echo "  vakhum $v req/s, nginx $n req/s, ratio $(ratio "$v" "$n" 0.5)"

etag_v=$(curl -sI "$url/api/entries/$small_id/file" | awk -F': ' 'tolower($1)=="etag" {print $2}' | tr -d '\r')
etag_n=$(curl -sI "$ngx/notes.txt" | awk -F': ' 'tolower($1)=="etag" {print $2}' | tr -d '\r')
echo "304 revalidations, 64 connections:"
v=$(rps 64 -H "If-None-Match: $etag_v" "$url/api/entries/$small_id/file")
n=$(rps 64 -H "If-None-Match: $etag_n" "$ngx/notes.txt")
echo "  vakhum $v req/s, nginx $n req/s, ratio $(ratio "$v" "$n" 0.5)"

echo "100 MB download, 1 connection:"
v=$(rate "$url/api/entries/$big_id/file"); n=$(rate "$ngx/big.bin")
echo "  vakhum $v MB/s, nginx $n MB/s, ratio $(ratio "$v" "$n" 0.9)"

long=${LONG_SECONDS:-60}
echo "256 connections for ${long} s (errors, resident memory at 10 s and at the end):"
rss() { awk '/VmRSS/ {print $2}' "/proc/$serve_pid/status"; }
wrk -t1 -c256 -d"${long}s" "$url/api/entries/$small_id" >"$work/long.txt" &
sleep 10; r10=$(rss); wait $!; r60=$(rss)
errors=$(awk '/Socket errors|Non-2xx/ {print}' "$work/long.txt")
echo "  $(awk '/Requests\/sec/ {print $2}' "$work/long.txt") req/s; errors: ${errors:-none}"
echo "  RSS $r10 kB at 10 s, $r60 kB at ${long} s: growth $(python3 -c "import sys; a,b=map(float,sys.argv[1:]); g=(b-a)/a*100; print(f'{g:.1f} % (goal <= 10 %: {\"met\" if g<=10 else \"MISSED\"})')" "$r10" "$r60")"

# CT slice previews, uncached: every request a new `at` (and window), on the
# synthetic subject (written into the demo's cache first if missing), its
# dataset loaded once before timing; 16 connections, p99 from wrk --latency.
"$vakhum" serve --port 0 --threads 1 --quiet >"$work/serve-ct.out" 2>&1 &
for _ in $(seq 600); do grep -q http:// "$work/serve-ct.out" && break; sleep 0.1; done
ct_url=$(grep -o 'http://[^ ]*' "$work/serve-ct.out" | sed 's,/$,,')
ct_id=$(curl -s "$ct_url/api/entries?kind=ct&dataset=1&limit=1" | python3 -c "import json,sys; print(json.load(sys.stdin)[0]['id'])")
read -r zmin zmax < <(curl -s "$ct_url/api/ct/$ct_id/dataset.json" |
  python3 -c "import json,sys; p=json.load(sys.stdin)['planes']['axial']; print(p['min'], p['max'])")
curl -s -o /dev/null "$ct_url/api/ct/$ct_id/slice.png"  # loads the dataset
cat >"$work/slices.lua" <<LUA
counter = 0
request = function()
  counter = counter + 1
  local at = $zmin + (counter * 0.618034) % ($zmax - $zmin)
  return wrk.format("GET", string.format("/api/ct/$ct_id/slice.png?plane=axial&at=%.4f&window=400,%d", at, 1000 + counter))
end
LUA
wrk -t1 -c16 -d"${seconds}s" --latency -s "$work/slices.lua" "$ct_url" >"$work/slices.txt"
p99=$(awk '$1=="99%" {print $2}' "$work/slices.txt")
echo "CT slice previews, uncached, 16 connections: $(awk '/Requests\/sec/ {print $2}' "$work/slices.txt") slices/s, p99 $p99 (goal <= 100ms)"
awk '/Non-2xx|Socket errors/' "$work/slices.txt"
