"""Long calls release the GIL (issue 12): while one thread is inside the
library, another thread keeps running Python code.

The check does not time the library. The main thread loops while a worker
thread makes the call, and records the longest stretch in which it could not
run. A call that held the GIL would stop the main thread for the whole call;
one that releases it lets it run, with gaps of a scheduler time slice. Each
workload is grown until the call lasts at least 0.5 s, so that the two are
far apart. The time of two such calls in two threads against one is printed
(pytest -s), not asserted."""
import itertools
import shutil
import subprocess
import sys
import threading
import time
import zipfile

import numpy as np
import pytest

import vakhum
from conftest import SOURCE_DIR


def longest_stall(call):
    """(seconds the call took in a worker thread, longest stall of this thread meanwhile)."""
    done = threading.Event()
    errors = []

    def worker():
        try:
            call()
        except BaseException as error:  # reported below, in the test's thread
            errors.append(error)
        done.set()

    thread = threading.Thread(target=worker)
    start = last = time.perf_counter()
    stall = 0.0
    thread.start()
    while not done.is_set():
        now = time.perf_counter()
        stall, last = max(stall, now - last), now
    thread.join()
    if errors:
        raise errors[0]
    return time.perf_counter() - start, stall


def grown(make_call, size):
    """A call of make_call(size), with size doubled until it takes at least 0.5 s."""
    while True:
        call = make_call(size)
        start = time.perf_counter()
        call()
        if time.perf_counter() - start >= 0.5:
            return call
        size *= 2


def rotations(size):
    theta = np.random.default_rng(1).uniform(-90, 90, size=(size, 3))
    return lambda: vakhum.rotation_matrix(theta)


@pytest.fixture(scope="module")
def big_trial(tmp_path_factory):
    path = tmp_path_factory.mktemp("gil") / "big.pgd"
    subprocess.run([sys.executable, SOURCE_DIR / "bench" / "make_synthetic_pgd.py", "--frames", "20000", "-o", path],
                   check=True, cwd=SOURCE_DIR / "bench")
    return path


def ct_sequence(fixtures):
    """One CT sequence of the synthetic subject (a zip of DICOM files), and its volume, loaded once."""
    if "ct_sequence" not in fixtures:
        path = fixtures["tree"]() / "DATA" / "vakhum_dicom" / "subj901_dataset1_sequence1.zip"
        fixtures["ct_sequence"], fixtures["ct_volume"] = path, vakhum.read_ct(path)
    return fixtures["ct_sequence"]


def ct_volume(fixtures):
    ct_sequence(fixtures)
    return fixtures["ct_volume"]


def femur(fixtures):
    """The synthetic subject's right femur, full resolution (79,000 facets), as a plain binary STL."""
    path = fixtures["scratch"] / "femur_r.stl"
    if not path.exists():
        with zipfile.ZipFile(fixtures["tree"]() / "DATA" / "vakhum_stl" / "subj901_femur_r_full.zip") as z:
            path.write_bytes(z.read("femur_r.stl"))
    return path


@pytest.fixture(scope="module")
def small_tree(tree, tmp_path_factory):
    """Part of the synthetic subject's tree (its PGD, landmarks and STL archives), for index runs."""
    root = tmp_path_factory.mktemp("gil_tree") / "tree"
    for section in ("vakhum_pgd_register", "vakhum_pgd_invivo", "vakhum_landmarks", "vakhum_stl"):
        shutil.copytree(tree / "DATA" / section, root / "DATA" / section)
    return root


def indexes(fixtures, n):
    """n index runs of the small tree, each into a fresh catalog (so that each reads every file)."""
    root, folder, count = fixtures["small_tree"](), fixtures["catalogs"], fixtures["count"]
    return lambda: [vakhum.index_repository(root, catalog=folder / f"{next(count)}.sqlite") for _ in range(n)]


def searches(fixtures, n):
    root = fixtures["small_tree"]()
    catalog = vakhum.open_catalog(vakhum.index_repository(root, catalog=fixtures["catalogs"] / "search.sqlite")["catalog"])
    return lambda: [catalog.entries(query="femu* OR tibia", side="r") for _ in range(n)]


WORKLOADS = {
    "index_repository": lambda fixtures: grown(lambda n: indexes(fixtures, n), 1),
    "Catalog.entries": lambda fixtures: grown(lambda n: searches(fixtures, n), 16),
    "rotation_matrix": lambda fixtures: grown(rotations, 1 << 20),
    "read_pgd": lambda fixtures: grown(lambda n: lambda: [vakhum.read_pgd(fixtures["big_trial"]) for _ in range(n)], 1),
    "Trial.poses": lambda fixtures: grown(lambda n: (lambda t: lambda: [t.poses(s) for s in t.segments * n])(
        fixtures["trial"]), 1),
    "read_ct": lambda fixtures: grown(lambda n: (lambda path: lambda: [vakhum.read_ct(path, threads=1) for _ in range(n)])(
        ct_sequence(fixtures)), 1),
    "reslice": lambda fixtures: grown(lambda n: (lambda v: lambda: [vakhum.reslice(v, "frontal", pixel=0.5)
                                                                    for _ in range(n)])(ct_volume(fixtures)), 1),
    "read_mesh": lambda fixtures: grown(lambda n: (lambda path: lambda: [vakhum.read_mesh(path) for _ in range(n)])(
        femur(fixtures)), 1),
    "mesh_distance": lambda fixtures: grown(lambda n: (lambda m: lambda: vakhum.mesh_distance(m, m, samples=n))(
        vakhum.read_mesh(femur(fixtures))), 1 << 16),
    "decimate": lambda fixtures: grown(lambda n: (lambda m: lambda: [vakhum.decimate(m, facets=2000)
                                                                    for _ in range(n)])(
        vakhum.read_mesh(femur(fixtures))), 1),
    "fe_mesh": lambda fixtures: grown(lambda n: (lambda m: lambda: [vakhum.fe_mesh(m, 2) for _ in range(n)])(
        vakhum.read_mesh(SOURCE_DIR / "data" / "example" / "vakhum_example-sphere.stl")), 1),
}


@pytest.fixture(scope="module")
def fixtures(big_trial, tmp_path_factory):
    return {"big_trial": big_trial, "trial": vakhum.read_pgd(big_trial), "scratch": tmp_path_factory.mktemp("gil"),
            "catalogs": tmp_path_factory.mktemp("gil_catalogs"), "count": itertools.count()}


@pytest.mark.parametrize("name", sorted(WORKLOADS))
def test_long_calls_let_other_threads_run(name, fixtures, request):
    # The tree is asked for only by the workloads that need it (a skip without it, a failure under CI).
    call = WORKLOADS[name](dict(fixtures, tree=lambda: request.getfixturevalue("tree"),
                                small_tree=lambda: request.getfixturevalue("small_tree")))
    seconds, stall = longest_stall(call)
    assert seconds >= 0.2, f"{name}: the workload is too short to tell ({seconds:.3f} s)"
    assert stall < seconds / 3, f"{name}: the other thread stalled {stall:.3f} s of a {seconds:.3f} s call"
    one = time.perf_counter()
    call()
    one = time.perf_counter() - one
    both = time.perf_counter()
    threads = [threading.Thread(target=call) for _ in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    print(f"{name}: one call {one:.3f} s, two calls in two threads {time.perf_counter() - both:.3f} s")
