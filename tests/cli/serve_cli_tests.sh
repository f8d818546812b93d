#!/usr/bin/env bash
# `vakhum serve` and its JSON API driven over HTTP as a client drives them
# (curl, Python's http.client, raw sockets), on a small VAKHUM tree built
# here (guide chapter I). Checks every rule of docs/api.md: ETag, 304,
# Range, gzip, HEAD, the subset zip, the limits, and path traversal.
# $VAKHUM is the binary. Prints "N passed, N failed".
set -u
: "${VAKHUM:?set VAKHUM to the vakhum binary}"
VAKHUM=$(realpath "$VAKHUM")
source "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"  # $work, check, contains, exits
source "$(dirname "${BASH_SOURCE[0]}")/small_tree.sh"   # make_small_tree
example="$(dirname "$0")/../../data/example/vakhum_example-walking.pgd"
root="$work/vakhum"
make_small_tree "$root" "$work/stage" "$example"
# A loose text file large enough for gzip, and a symbolic link out of the tree.
cp "$example" "$root/DATA/vakhum_subj006walking.pgd"
echo "secret outside the tree" >"$work/outside.txt"
mkdir -p "$root/DATA/linked"
ln -s "$work/outside.txt" "$root/DATA/linked/vakhum_subj006_notes.txt"

# VAKHUM_TEST_CATALOG=postgres: the same checks on a PostgreSQL catalog
# (CTest cli_serve_postgres; docs/deployment.md).
catalog_option=()
if [[ ${VAKHUM_TEST_CATALOG:-sqlite} == postgres ]]; then
  require_postgres
  catalog_option=(--catalog "$(postgres_database serve)")
fi

"$VAKHUM" serve "$root" "${catalog_option[@]}" --port 0 --quiet --request-timeout 2 --max-connections 40 >"$work/serve.out" 2>"$work/serve.err" &
server=$!
trap 'kill $server 2>/dev/null; cleanup_work' EXIT
for _ in $(seq 100); do grep -q "http://" "$work/serve.out" && break; sleep 0.1; done
url=$(grep -o 'http://[^ ]*' "$work/serve.out" | sed 's,/$,,')
check "serve prints its URL on loopback" contains "$url" "http://127.0.0.1:"
if [[ ${#catalog_option[@]} -gt 0 ]]; then
  check "serve --catalog postgresql://: indexed there, nothing written into the tree" test ! -e "$root/.vakhum"
fi
port=${url##*:}

# The API, checked by Python's http.client and json (an independent client).
py() { /usr/bin/python3 - "$port" "$root" "$@"; }
check "/api/subjects, /api/entries and its filters, q, an entry, its file" py <<'PY'
import hashlib, http.client, json, sys
port, root = int(sys.argv[1]), sys.argv[2]
def get(path, headers={}):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    c.request("GET", path, headers=headers)
    r = c.getresponse()
    return r.status, dict((k.lower(), v) for k, v in r.getheaders()), r.read()
s, h, b = get("/api/subjects")
subjects = json.loads(b)
assert s == 200 and h["content-type"] == "application/json", (s, h)
assert [x["subject"] for x in subjects] == ["subject006"], subjects
s, h, b = get("/api/entries")
entries = json.loads(b)
assert s == 200 and h["x-total-count"] == str(len(entries)), h
paths = [e["path"] for e in entries]
assert "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl" in paths, paths
s, h, b = get("/api/entries?q=jump")
found = json.loads(b)
assert len(found) == 1 and found[0]["path"].endswith("vakhum_subj006-025jump.pgd"), found
s, h, b = get("/api/entries?subject=subj006&kind=mesh&side=r")
assert [e["bone"] for e in json.loads(b)] == ["femur"], b
s, h, b = get("/api/entries?side=up")
assert s == 400 and "expected" in json.loads(b)["error"], (s, b)
s, h, b = get("/api/entries?sid=r")
assert s == 400 and "unknown parameter" in json.loads(b)["error"], (s, b)
s, h, b = get("/api/entries?limit=1&offset=1")
assert len(json.loads(b)) == 1 and json.loads(b)[0]["path"] == paths[1], b
pgd = found[0]
s, h, b = get("/api/entries/%d" % pgd["id"])
assert s == 200 and json.loads(b)["sha256"] == pgd["sha256"], b
s, h, b = get("/api/entries/%d/file" % pgd["id"])
assert s == 200 and hashlib.sha256(b).hexdigest() == pgd["sha256"], (s, len(b))
assert h["etag"] == '"%s"' % pgd["sha256"], h
assert h["content-disposition"] == 'attachment; filename="vakhum_subj006-025jump.pgd"', h
assert h["content-type"].startswith("text/plain"), h
s, h, b = get("/api/entries/999999")
assert s == 404 and "entry 999999" in json.loads(b)["error"], b
PY

femur_id=$(curl -s "$url/api/entries?bone=femur" | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)[0]['id'])")
femur_sha=$(curl -s "$url/api/entries/$femur_id" | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['sha256'])")
loose_id=$(curl -s "$url/api/entries?q=walking" | /usr/bin/python3 -c "import json,sys; print([e['id'] for e in json.load(sys.stdin) if e['archive'] is None][0])")
file="$url/api/entries/$femur_id/file"

# ETag and 304, Range and 206/416, HEAD, gzip (curl: a second client).
code=$(curl -s -o /dev/null -w '%{http_code}' -H "If-None-Match: \"$femur_sha\"" "$file")
check "If-None-Match with the sha256: 304" test "$code" = 304
code=$(curl -s -o /dev/null -w '%{http_code}' -H 'If-None-Match: "other"' "$file")
check "If-None-Match with another tag: 200" test "$code" = 200
got=$(curl -s -H 'If-None-Match: "other"' "$file" | sha256sum | cut -d' ' -f1)
check "If-None-Match with another tag: the member's bytes" test "$got" = "$femur_sha"
curl -s -D "$work/h" -o "$work/part" -H 'Range: bytes=6-10' "$file"
check "Range bytes=6-10: 206" grep -q "^HTTP/1.1 206" "$work/h"
check "Range: Content-Range bytes 6-10/N" grep -qiE "^content-range: bytes 6-10/[0-9]+" "$work/h"
check "Range: the five bytes of the file" test "$(cat "$work/part")" = "tetra"
code=$(curl -s -o /dev/null -w '%{http_code}' -H 'Range: bytes=99999999-' "$file")
check "Range past the end: 416" test "$code" = 416
curl -s -I "$file" >"$work/h"
length=$(curl -s "$file" | wc -c)
check "HEAD: 200 with the GET's Content-Length" grep -qi "^content-length: $length" "$work/h"
curl -s -D "$work/h" -o "$work/gz" -H 'Accept-Encoding: gzip' "$url/api/entries/$loose_id/file"
check "a text file is sent gzip to a client that accepts it" grep -qi "^content-encoding: gzip" "$work/h"
check "the gzip body inflates to the file" cmp -s <(gzip -dc "$work/gz") "$root/DATA/vakhum_subj006walking.pgd"
check "without Accept-Encoding: identity" cmp -s <(curl -s "$url/api/entries/$loose_id/file") \
  "$root/DATA/vakhum_subj006walking.pgd"

# The subset zip: read back by Python's zipfile, each member's sha256 the catalog's.
curl -s -o "$work/subset.zip" "$url/api/download.zip?ids=$femur_id,$loose_id"
check "download.zip: zipfile reads it and the members' sha256 are the catalog's" /usr/bin/python3 - "$work/subset.zip" "$url" <<'PY'
import hashlib, json, sys, urllib.request, zipfile
z = zipfile.ZipFile(sys.argv[1])
assert z.testzip() is None
names = z.namelist()
assert len(names) == 2, names
for name in names:
    e = [x for x in json.load(urllib.request.urlopen(sys.argv[2] + "/api/entries")) if x["path"] == name][0]
    assert hashlib.sha256(z.read(name)).hexdigest() == e["sha256"], name
PY
code=$(curl -s -o /dev/null -w '%{http_code}' "$url/api/download.zip?ids=1,abc")
check "download.zip with a bad id: 400" test "$code" = 400

# Traversal: no URL reaches a file by its path.
for target in "/api/entries/../../../etc/passwd" "/static/%2e%2e%2f%2e%2e%2fCMakeLists.txt" \
  "/static/%252e%252e%252fCMakeLists.txt" "/static/..%5c..%5cCMakeLists.txt" "/static//etc/passwd" \
  "/vendor/../../README.md" "/etc/passwd" "//etc/passwd" "/api/entries/1%00/file" "/static/%00" \
  "/api/entries/-1/file" "/api/entries/1e3/file"; do
  code=$(curl -s --path-as-is -o "$work/body" -w '%{http_code}' "$url$target")
  check "traversal $target: 400 or 404" test "$code" = 400 -o "$code" = 404
  check "traversal $target: nothing leaked" bash -c "! grep -qE 'root:|cmake_minimum|secret' '$work/body'"
done
link_id=$(curl -s "$url/api/entries?q=notes" | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)[0]['id'])")
code=$(curl -s -o "$work/body" -w '%{http_code}' "$url/api/entries/$link_id/file")
check "a symbolic link out of ROOT: 404" test "$code" = 404
check "a symbolic link out of ROOT: nothing leaked" bash -c "! grep -q secret '$work/body'"

# Methods, malformed requests, oversized headers, slow clients.
code=$(curl -s -o /dev/null -w '%{http_code}' -X POST "$url/api/subjects")
check "POST: 405" test "$code" = 405
code=$(curl -s -o /dev/null -w '%{http_code}' -X DELETE "$file")
check "DELETE: 405" test "$code" = 405
check "raw: malformed, oversized, slow, too many connections" py <<'PY'
import socket, sys, time
port = int(sys.argv[1])
def exchange(data, wait=5):
    s = socket.create_connection(("127.0.0.1", port), timeout=wait)
    s.sendall(data)
    out = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk: break
            out += chunk
    except socket.timeout:
        pass
    s.close()
    return out
assert exchange(b"GARBAGE\r\n\r\n").startswith(b"HTTP/1.1 400"), "malformed request line"
assert exchange(b"GET / HTTP/1.1\r\nHost: x\r\nContent-Length: zz\r\n\r\n").startswith(b"HTTP/1.1 400")
big = b"GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + b"a" * 20000 + b"\r\n\r\n"
assert exchange(big).startswith(b"HTTP/1.1 431"), "oversized header"
assert exchange(b"GET /" + b"a" * 5000 + b" HTTP/1.1\r\nHost: x\r\n\r\n").startswith(b"HTTP/1.1 414")
assert exchange(b"GET / HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\n\r\nhello").startswith(b"HTTP/1.1 413")
# Slow loris: a header trickled in is cut off at --request-timeout (2 s).
s = socket.create_connection(("127.0.0.1", port), timeout=10)
start = time.time()
s.sendall(b"GET /api/subjects HTTP/1.1\r\n")
closed = False
for _ in range(20):
    try:
        s.sendall(b"X-Slow: 1\r\n")
        if s.recv(1, socket.MSG_DONTWAIT) == b"":
            closed = True; break
    except BlockingIOError:
        pass
    except (BrokenPipeError, ConnectionResetError):
        closed = True; break
    time.sleep(0.5)
assert closed and time.time() - start < 4, "slow client not cut off"
# --max-connections 40: the 41st connection (plus slack) gets 503.
held = [socket.create_connection(("127.0.0.1", port)) for _ in range(45)]
time.sleep(0.3)
answers = []
for c in held[40:]:
    c.settimeout(2)
    try: answers.append(c.recv(100))
    except socket.timeout: answers.append(b"")
assert any(a.startswith(b"HTTP/1.1 503") for a in answers), answers
for c in held: c.close()
PY
code=$(curl -s -o /dev/null -w '%{http_code}' "$url/api/subjects")
check "the server still answers afterwards" test "$code" = 200

kill $server; wait $server 2>/dev/null
check "serve stops on SIGTERM" bash -c "! kill -0 $server 2>/dev/null"
exits 2 "$VAKHUM" serve "$work/missing"
check "serve MISSING: exit 2" test $? -eq 0
out=$("$VAKHUM" serve --help)
check "serve --help has an example" contains "$out" "Example: vakhum serve"
echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
