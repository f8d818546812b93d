#!/usr/bin/env python3
"""Side-by-side benchmark of the repository catalog, `vakhum db` (bench/README.md).

1. builds, once, a synthetic VAKHUM tree laid out as the guide's DATA section
   (docs/database-layout.md): 100,000 small members in 1,000 deflated .zip
   archives, 100 members each, cached under bench/out/;
2. times a full `vakhum db index` (fresh catalog) against `unzip -tqq` over
   the same archives (CRC test of every member: the floor of "open every
   archive and inflate every member");
3. times an unchanged re-index;
4. times `vakhum db ls ROOT --subject subj007 --kind mesh` (and --json), the
   whole process, next to `vakhum --version` (process start);
5. times `vakhum mesh info --json` on a member in place (ARCHIVE.zip/MEMBER)
   against the same file loose: a small member of the tree, and an 8 MB
   binary STL in a stored and in a deflated archive.

Python standard library only.

    python3 bench/db_bench.py --vakhum build/vakhum
"""
import argparse
import concurrent.futures
import json
import math
import os
import random
import resource
import shutil
import statistics
import struct
import subprocess
import sys
import time
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
EXAMPLE_PGD = REPO / "data" / "example" / "vakhum_example-walking.pgd"
LARGE_STL = Path("/work/shared/reference/bones/vakhum_s6/femur_r.stl")
GENERATOR_VERSION = 1  # bump when the tree's content changes
ZIP_DATE = (2002, 6, 1, 12, 0, 0)  # every member's time stamp: the tree is the same bytes every run

# Half-axes (x, y, z) of the ellipsoid that stands for each bone, mm; the long axis is y.
BONES = {"femur": (24.0, 220.0, 26.0), "tibia": (22.0, 185.0, 24.0), "fibula": (8.0, 170.0, 9.0),
         "patella": (22.0, 9.0, 24.0)}
# Facets of each Table 2 resolution, as (longitude steps, latitude rings): 2 * nu * (nv - 1) facets.
RESOLUTIONS = {"full": (20, 12), "medium": (14, 10), "small": (9, 7)}
# The 8 bone archives of each subject: subjNNN_<bone>_<side>_<resolution>.zip.
STL_ARCHIVES = [("femur", "r", "full"), ("femur", "l", "full"), ("tibia", "r", "full"), ("tibia", "l", "full"),
                ("femur", "r", "medium"), ("tibia", "l", "medium"), ("patella", "r", "small"),
                ("fibula", "l", "small")]
TASKS = ["walking", "jump", "cycling", "stairs_up", "stairs_down", "sit_to_stand"]
# Landmarks of a right and a left table: (acronym without side, body number of the right side).
PELVIS = ["IS2", "IPY"]
SIDED = [("AS", 1), ("PS", 1), ("IT", 1), ("PI", 1), ("AC", 1), ("FH", 2), ("GT", 2), ("LE", 2), ("ME", 2),
         ("LC", 2), ("MC", 2), ("LP", 2), ("MP", 2), ("TT", 3), ("HF", 3), ("MR", 3), ("LR", 3), ("MM", 3),
         ("LM", 3), ("CA", 4), ("ST", 4), ("TN", 4), ("FM", 4), ("SM", 4), ("VM", 4), ("PA", 5), ("PM", 5)]
LEFT_BODY = {1: 1, 2: 6, 3: 7, 4: 8, 5: 9}


# ---- the synthetic tree ------------------------------------------------------

def archive_plan(archives):
    """-> [(relative path, kind, subject number, extra)], 10 archives per subject:
    one landmarks archive, one in-vivo PGD archive, 8 bone archives."""
    plan = []
    subject = 0
    while len(plan) < archives:
        subject += 1
        s = f"subj{subject:03d}"
        plan.append((f"DATA/vakhum_landmarks/{s}_landmarks1.zip", "landmarks", subject, None))
        plan.append((f"DATA/vakhum_pgd_invivo/{s}.zip", "pgd", subject, None))
        for bone, side, res in STL_ARCHIVES:
            plan.append((f"DATA/vakhum_stl/{s}_{bone}_{side}_{res}.zip", "stl", subject, (bone, side, res)))
    return plan[:archives]


def ellipsoid(half_axes, nu, nv):
    """-> (unit vertices on the ellipsoid, triangles, outward unit normals): a closed UV ellipsoid."""
    ax, ay, az = half_axes
    vertices = [(0.0, ay, 0.0)]
    for j in range(1, nv):
        phi = math.pi * j / nv
        for i in range(nu):
            theta = 2 * math.pi * i / nu
            vertices.append((ax * math.sin(phi) * math.cos(theta), ay * math.cos(phi), az * math.sin(phi) * math.sin(theta)))
    vertices.append((0.0, -ay, 0.0))
    bottom = len(vertices) - 1
    ring = lambda j, i: 1 + (j - 1) * nu + i % nu
    triangles = []
    for i in range(nu):
        triangles.append((0, ring(1, i + 1), ring(1, i)))
        triangles.append((bottom, ring(nv - 1, i), ring(nv - 1, i + 1)))
    for j in range(1, nv - 1):
        for i in range(nu):
            a, b, c, d = ring(j, i), ring(j, i + 1), ring(j + 1, i), ring(j + 1, i + 1)
            triangles.append((a, b, d))
            triangles.append((a, d, c))
    normals = []
    for a, b, c in triangles:
        pa, pb, pc = vertices[a], vertices[b], vertices[c]
        u = [pb[k] - pa[k] for k in range(3)]
        v = [pc[k] - pa[k] for k in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        normals.append(tuple(x / length for x in n))
    return vertices, triangles, normals


_TEMPLATES = {}


def stl_member(bone, res, rng, ascii_form, name):
    """-> the bytes of one small STL: the bone's ellipsoid, scaled and moved at random."""
    nu, nv = RESOLUTIONS[res]
    nu += rng.choice((-2, 0, 2))
    key = (bone, nu, nv)
    if key not in _TEMPLATES:
        _TEMPLATES[key] = ellipsoid(BONES[bone], nu, nv)
    vertices, triangles, normals = _TEMPLATES[key]
    s = rng.uniform(0.85, 1.15)  # a uniform scale keeps the normals
    t = (rng.uniform(-200, 200), rng.uniform(-900, 100), rng.uniform(-200, 200))
    p = [(s * x + t[0], s * y + t[1], s * z + t[2]) for x, y, z in vertices]
    if ascii_form:
        facet = ("  facet normal %e %e %e\n    outer loop\n      vertex %e %e %e\n      vertex %e %e %e\n"
                 "      vertex %e %e %e\n    endloop\n  endfacet\n")
        parts = [f"solid {name}\n"]
        parts += [facet % (n + p[a] + p[b] + p[c]) for n, (a, b, c) in zip(normals, triangles)]
        parts.append(f"endsolid {name}\n")
        return "".join(parts).encode()
    flat = []
    for n, (a, b, c) in zip(normals, triangles):
        flat += (*n, *p[a], *p[b], *p[c], 0)
    header = f"vakhum db_bench synthetic {name}".encode()[:80].ljust(80, b" ")
    return header + struct.pack("<I", len(triangles)) + struct.pack("<" + "12fH" * len(triangles), *flat)


def landmark_member(rng, side):
    """-> a landmark table (docs/landmark-tables.md, canonical form, virtual-palpation bodies)."""
    rows = []
    n = 1
    for acronym in PELVIS:
        rows.append((n, acronym, 1))
        n += 1
    for acronym, body in SIDED:
        rows.append((n, side.upper() + acronym, body if side == "r" else LEFT_BODY[body]))
        n += 1
    lines = ["N\tName\tB\tX\tY\tZ"]
    for n, name, body in rows:
        x, y, z = (round(rng.uniform(-250, 250), 3) for _ in range(3))
        lines.append(f"{n}\t{name}\t{body}\t{x:g}\t{y:g}\t{z:g}")
    return ("\n".join(lines) + "\n").encode()


def alignment_member(rng, subject):
    """-> a C_low->up alignment (docs/alignment-format.md): a rotation about z and a translation."""
    a = rng.uniform(-0.2, 0.2)
    c, s = math.cos(a), math.sin(a)
    d = [rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(400, 600)]
    return (f"# C_low->up of subject{subject:03d}\nfrom subject{subject:03d}_low to subject{subject:03d}_up\n"
            f"{c!r} {-s!r} 0 {d[0]!r}\n{s!r} {c!r} 0 {d[1]!r}\n0 0 1 {d[2]!r}\n0 0 0 1\n").encode()


_PGD = None


def pgd_parts():
    """-> (the static records of the example trial: CAL and URP, [(DOF header fields, rows)])."""
    global _PGD
    if _PGD is None:
        static, dofs = [], []
        lines = EXAMPLE_PGD.read_text().splitlines()
        i = 0
        while i < len(lines):
            line = lines[i]
            if line.startswith("!DOF"):
                tag_fields, count, interval, start = line.split(";")
                count = int(count)
                dofs.append((tag_fields, interval.strip(), start.strip(), lines[i + 1:i + 1 + count]))
                i += 1 + count
            else:
                static.append(line)
                i += 1
        _PGD = ("\n".join(static) + "\n", dofs)
    return _PGD


def pgd_member(rng):
    """-> a short in-vivo trial: the example's CAL and URP records, its DOF records cut to a few frames."""
    static, dofs = pgd_parts()
    frames = rng.randint(4, 12)
    first = rng.randint(0, len(dofs[0][3]) - frames)
    parts = [static]
    for tag_fields, interval, start, rows in dofs:
        parts.append(f"{tag_fields};{frames}; {interval}; {start}\n")
        parts.append("\n".join(rows[first:first + frames]) + "\n")
    return "".join(parts).encode()


def write_archive(task):
    """Writes one archive of the plan (runs in a worker process); -> (path, members, bytes)."""
    root, index, (relative, kind, subject, extra), count = task
    rng = random.Random(1_000_003 * GENERATOR_VERSION + index)
    s = f"subj{subject:03d}"
    members = []
    for i in range(count):
        if kind == "landmarks":
            if i % 10 == 9:
                members.append((f"vakhum_{s}_alignment_{i // 10 + 1:02d}.txt", alignment_member(rng, subject)))
            else:
                side = "right" if i % 2 == 0 else "left"
                members.append((f"vakhum_{s}_landmarks_{side}_{i // 2 + 1:02d}.txt", landmark_member(rng, side[0])))
        elif kind == "pgd":
            task_name = TASKS[i % len(TASKS)]
            members.append((f"vakhum_{s}_{task_name}{i // len(TASKS) + 1}.pgd", pgd_member(rng)))
        else:
            bone, side, res = extra
            name = f"{bone}_{side}_{res}_{i:03d}.stl"
            members.append((name, stl_member(bone, res, rng, i % 4 == 3, f"{s}_{bone}_{side}_{res}_{i:03d}")))
    path = Path(root) / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in members:
            info = zipfile.ZipInfo(name, ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, data)
    os.replace(partial, path)
    return relative, count, sum(len(d) for _, d in members)


def make_tree(root, entries, archives, jobs):
    """Builds the tree under `root` unless a finished one with the same parameters is there.
    -> (archive paths, seconds spent building or None when cached)."""
    stamp = root / ".db_bench.json"
    wanted = {"version": GENERATOR_VERSION, "entries": entries, "archives": archives}
    plan = archive_plan(archives)
    paths = [root / p for p, *_ in plan]
    if stamp.exists() and json.loads(stamp.read_text()).get("tree") == wanted and all(p.exists() for p in paths):
        return paths, None
    if root.exists():
        shutil.rmtree(root)
    root.mkdir(parents=True)
    per, extra = divmod(entries, archives)
    tasks = [(str(root), i, item, per + (1 if i < extra else 0)) for i, item in enumerate(plan)]
    start = time.perf_counter()
    done = 0
    raw = 0
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs) as pool:
        for _, count, size in pool.map(write_archive, tasks, chunksize=8):
            done += 1
            raw += size
            if done % 50 == 0 or done == len(tasks):
                print(f"\r  writing the tree: {done}/{len(tasks)} archives, {raw / 1e6:.0f} MB of members",
                      end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    stamp.write_text(json.dumps({"tree": wanted, "member_bytes": raw}) + "\n")
    return paths, time.perf_counter() - start


# ---- timing ------------------------------------------------------------------

def timed(command, check=True, stdout=subprocess.DEVNULL):
    """-> (wall s, CPU s of the child (user + sys), completed process)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, stdout=stdout, stderr=subprocess.PIPE)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if check and done.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, command))}: exit {done.returncode}\n{done.stderr.decode(errors='replace')}")
    return wall, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime, done


def repeated(commands, repeat, before=None):
    """Runs each command list (a list of commands run back to back counts as one run) `repeat`
    times, interleaved; -> [(median wall, median CPU, all walls)] in the order given."""
    walls = [[] for _ in commands]
    cpus = [[] for _ in commands]
    for _ in range(repeat):
        for k, group in enumerate(commands):
            if before:
                before(k)
            w = c = 0.0
            for command in group:
                dw, dc, _ = timed(command)
                w += dw
                c += dc
            walls[k].append(w)
            cpus[k].append(c)
    return [(statistics.median(w), statistics.median(c), w) for w, c in zip(walls, cpus)]


def warm(paths):
    """Reads every file once, so that every timing starts from the page cache."""
    total = 0
    for path in paths:
        with open(path, "rb") as f:
            while chunk := f.read(1 << 22):
                total += len(chunk)
    return total


def fmt_s(t):
    return f"{t * 1000:.1f} ms" if t < 1 else f"{t:.2f} s"


def verdict(ok):
    return "met" if ok else "MISSED"


# ---- the benchmark -------------------------------------------------------------

def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vakhum", default=str(REPO / "build" / "vakhum"), help="vakhum CLI (default build/vakhum)")
    parser.add_argument("--entries", type=int, default=100_000, help="members in the tree (default 100000)")
    parser.add_argument("--archives", type=int, default=1_000, help="archives in the tree (default 1000)")
    parser.add_argument("--out", default=str(HERE / "out"), help="where the cached tree goes (default bench/out)")
    parser.add_argument("--index-repeat", type=int, default=3, help="runs of the full index and unzip -t (default 3)")
    parser.add_argument("--repeat", type=int, default=11, help="runs of each cheap command (default 11)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count(), help="processes that write the tree")
    parser.add_argument("--no-single-thread", action="store_true", help="skip the context run of the index with --threads 1")
    parser.add_argument("--keep", action="store_true",
                        help="keep the scratch files (bench/out/db_scratch: the loose copies, the large-STL archives); "
                             "the tree and its catalog are always kept, as the cache")
    args = parser.parse_args(argv)
    if args.archives < 1 or args.entries < args.archives:
        raise SystemExit("--entries must be at least --archives, and --archives at least 1")

    vakhum = str(Path(args.vakhum).resolve())
    if not Path(vakhum).exists():
        raise SystemExit(f"{vakhum}: no such file (cmake --build build --target vakhum_cli)")
    out = Path(args.out).resolve()
    root = out / f"db_tree_{args.entries}x{args.archives}"
    scratch = out / "db_scratch"
    cores = os.cpu_count()

    print(f"vakhum: {vakhum} ({subprocess.run([vakhum, '--version'], capture_output=True, text=True).stdout.strip()})")
    print(f"machine: {cores} cores; load average {' '.join(f'{x:.2f}' for x in os.getloadavg())} at the start")
    paths, built = make_tree(root, args.entries, args.archives, args.jobs)
    stamp = json.loads((root / ".db_bench.json").read_text())
    archive_bytes = sum(p.stat().st_size for p in paths)
    print(f"tree: {root} ({args.entries} members in {len(paths)} deflated archives, "
          f"{stamp['member_bytes'] / 1e6:.0f} MB of members, {archive_bytes / 1e6:.0f} MB of archives; "
          + (f"built in {built:.0f} s)" if built is not None else "cached)"))
    print(f"warming: every archive read once into the page cache ({warm(paths) / 1e6:.0f} MB); "
          f"every timing below starts warm")
    timed([vakhum, "--version"])

    catalog_folder = root / ".vakhum"
    fresh = lambda _k=None: shutil.rmtree(catalog_folder, ignore_errors=True)
    rows = []  # (what, vakhum, peer, ratio text, goal text, met)

    # 1. Full index against unzip -t.
    unzip = shutil.which("unzip")
    sections = sorted({p.parent for p in paths})
    if unzip:
        # One unzip process per section folder, the archive name a wildcard that unzip expands itself.
        peer_label = "unzip -tqq"
        peer_groups = [[[unzip, "-tqq", str(folder / "*.zip")] for folder in sections]]
    else:
        print("unzip: not installed (Debian package `unzip`); the peer is python zipfile.testzip() instead")
        peer_label = "python zipfile testzip (no unzip)"
        tester = ("import sys, zipfile\nfor p in sys.argv[1:]:\n    with zipfile.ZipFile(p) as z:\n"
                  "        assert z.testzip() is None, p\n")
        peer_groups = [[[sys.executable, "-c", tester, *map(str, paths)]]]
    index = [vakhum, "db", "index", str(root), "--quiet"]
    print(f"full index: {args.index_repeat} runs each of `vakhum db index --quiet` on a fresh catalog "
          f"and {peer_label}, interleaved ...", flush=True)
    (t_index, c_index, all_index), (t_peer, c_peer, all_peer) = repeated(
        [[index], *peer_groups], args.index_repeat, before=lambda k: fresh() if k == 0 else None)
    print(f"  vakhum db index: {', '.join(f'{t:.2f}' for t in all_index)} s (CPU median {c_index:.2f} s)")
    print(f"  {peer_label}: {', '.join(f'{t:.2f}' for t in all_peer)} s (CPU median {c_peer:.2f} s)")
    if not args.no_single_thread:
        fresh()
        t_one, c_one, _ = timed(index + ["--threads", "1"])
        print(f"  vakhum db index --threads 1 (once): {t_one:.2f} s (CPU {c_one:.2f} s)")

    # What the index found (the catalog the last fresh run built; this run reads nothing).
    _, _, done = timed(index + ["--json"], stdout=subprocess.PIPE)
    summary = json.loads(done.stdout)
    summary.pop("unchanged", None), summary.pop("read", None)
    print(f"  catalog: {json.dumps(summary)[:600]}")
    ratio = t_index / t_peer
    rows.append(("full index (fresh catalog) vs " + peer_label, fmt_s(t_index), fmt_s(t_peer),
                 f"{ratio:.2f}x time ({100 / ratio:.0f}% of the speed)", "time ratio <= 2.0", ratio <= 2.0))
    rows.append(("  same, CPU time (user + sys)", fmt_s(c_index), fmt_s(c_peer), f"{c_index / c_peer:.2f}x", "", None))
    if not args.no_single_thread:
        rows.append(("  vakhum --threads 1 (once, context)", fmt_s(t_one), fmt_s(t_peer), f"{t_one / t_peer:.2f}x", "", None))

    # 2. Unchanged re-index.
    (t_re, c_re, all_re), = repeated([[index]], max(5, args.repeat // 2))
    print(f"re-index, unchanged: {', '.join(f'{t:.3f}' for t in all_re)} s")
    rows.append(("re-index, nothing changed", fmt_s(t_re), "", f"CPU {fmt_s(c_re)}", "<= 1 s", t_re <= 1.0))

    # 3. Listing with two filters.
    ls = [vakhum, "db", "ls", str(root), "--subject", "subj007", "--kind", "mesh"]
    listed = len(subprocess.run(ls, capture_output=True, text=True, check=True).stdout.splitlines())
    listed_json = len(json.loads(subprocess.run(ls + ["--json"], capture_output=True, check=True).stdout))
    (t_ls, _, all_ls), (t_lsj, _, all_lsj), (t_ver, _, all_ver) = repeated(
        [[ls], [ls + ["--json"]], [[vakhum, "--version"]]], args.repeat)
    print(f"db ls: {', '.join(f'{t * 1000:.1f}' for t in all_ls)} ms ({listed} lines); "
          f"--json: {', '.join(f'{t * 1000:.1f}' for t in all_lsj)} ms ({listed_json} entries); "
          f"--version: {', '.join(f'{t * 1000:.1f}' for t in all_ver)} ms")
    rows.append((f"db ls --subject subj007 --kind mesh ({listed} lines)", fmt_s(t_ls), "",
                 f"start-up {fmt_s(t_ver)}", "<= 50 ms", t_ls <= 0.05))
    rows.append((f"db ls ... --json ({listed_json} entries)", fmt_s(t_lsj), "", "", "<= 50 ms", t_lsj <= 0.05))
    rows.append(("vakhum --version (process start, context)", fmt_s(t_ver), "", "", "", None))

    # 4. A member read in place against the same file loose.
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    small_archive = next((p for p in paths if p.parent.name == "vakhum_stl" and p.name.startswith("subj007_femur_r_full")),
                         next((p for p in paths if p.parent.name == "vakhum_stl"), None))
    cases = []
    if small_archive is not None:
        with zipfile.ZipFile(small_archive) as z:
            member = z.namelist()[0]
            (scratch / member).write_bytes(z.read(member))
            size = z.getinfo(member).file_size
        cases.append((f"small member, {size / 1e3:.0f} kB binary STL, deflated",
                      f"{small_archive}/{member}", scratch / member))
    if LARGE_STL.exists():
        loose = scratch / "large" / LARGE_STL.name
        loose.parent.mkdir()
        shutil.copyfile(LARGE_STL, loose)
        for label, method in (("stored", zipfile.ZIP_STORED), ("deflated", zipfile.ZIP_DEFLATED)):
            archive = scratch / f"femur_r_{label}.zip"
            with zipfile.ZipFile(archive, "w", method) as z:
                z.write(loose, LARGE_STL.name)
            cases.append((f"large member, {loose.stat().st_size / 1e6:.1f} MB binary STL, {label}",
                          f"{archive}/{LARGE_STL.name}", loose))
    else:
        print(f"{LARGE_STL}: not found; the large-member case is left out")
    for label, in_place, loose in cases:
        a = [vakhum, "mesh", "info", in_place, "--json"]
        b = [vakhum, "mesh", "info", str(loose), "--json"]
        info = [json.loads(subprocess.run(c, capture_output=True, check=True).stdout) for c in (a, b)]
        for i in info:
            i.pop("file", None)  # the path as given
        same = info[0] == info[1]
        (t_a, _, all_a), (t_b, _, all_b) = repeated([[a], [b]], max(5, args.repeat // 2 + 1))
        print(f"mesh info, {label}: in place {', '.join(f'{t * 1000:.1f}' for t in all_a)} ms; "
              f"loose {', '.join(f'{t * 1000:.1f}' for t in all_b)} ms; same JSON: {same}")
        rows.append((f"mesh info --json, {label}", fmt_s(t_a), fmt_s(t_b),
                     f"{t_a / t_b:.2f}x" + ("" if same else " (JSON DIFFERS)"), "<= 1.2x", t_a / t_b <= 1.2 and same))

    print()
    print(f"vakhum db, side by side ({args.entries} members in {len(paths)} archives; {cores} cores; "
          f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())} at the end; page cache warm; "
          f"medians: {args.index_repeat} runs of the full index, {max(5, args.repeat // 2)} of the re-index, "
          f"{args.repeat} of ls, {max(5, args.repeat // 2 + 1)} of mesh info)")
    widths = (60, 10, 10, 30, 17)
    header = ("measure", "vakhum", "peer", "ratio / note", "goal")
    print(" | ".join(h.ljust(w) for h, w in zip(header, widths)) + " | met")
    print("-+-".join("-" * w for w in widths) + "-+----")
    for what, mine, peer, note, goal, ok in rows:
        cells = (what, mine, peer, note, goal)
        print(" | ".join(c.ljust(w) for c, w in zip(cells, widths)) + " | " + ("" if ok is None else verdict(ok)))
    if not args.keep:
        shutil.rmtree(scratch, ignore_errors=True)
    else:
        print(f"(scratch files kept in {scratch})")
    return 0 if all(ok for *_, ok in rows if ok is not None) else 1


if __name__ == "__main__":
    sys.exit(main())
