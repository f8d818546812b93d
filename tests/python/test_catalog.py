"""Chapter I from Python: the catalog of the synthetic subject's tree (TREE)
against the CLI (`vakhum db index`, `db ls --json`, `db show --json`,
`db get`), against Python's own sqlite3 (an independent reader of the
catalog file), zipfile and hashlib; and the name grammar on the examples of
docs/database-layout.md, with the values the doc states typed in here."""
import collections
import hashlib
import json
import sqlite3
import zipfile

import pytest

import vakhum


@pytest.fixture(scope="module")
def indexed(tree, tmp_path_factory):
    """The tree indexed by the binding into a catalog of its own: (summary, catalog, its file)."""
    path = tmp_path_factory.mktemp("catalog") / "catalog.sqlite"
    summary = vakhum.index_repository(tree, catalog=path)
    return summary, vakhum.open_catalog(path), path


@pytest.fixture(scope="module")
def cli_catalog(tree, cli, tmp_path_factory):
    """The tree indexed by the CLI: (its --json summary, the catalog file)."""
    path = tmp_path_factory.mktemp("cli_catalog") / "catalog.sqlite"
    return json.loads(cli("db", "index", tree, "--catalog", path, "--json").stdout), path


def without_id(entry):
    return {k: v for k, v in entry.items() if k != "id"}


def test_index_summary_equals_the_clis(indexed, cli_catalog, tree):
    ours, theirs = indexed[0], cli_catalog[0]
    assert ours["entries"] == theirs["entries"] > 1000
    for key in ("read", "unchanged", "removed", "sections", "problems"):
        assert ours[key] == theirs[key], key
    assert ours["root"] == str(tree)


def test_entries_equal_db_ls_json(indexed, cli_catalog, cli, tree):
    catalog, path = indexed[1], indexed[2]
    listed = json.loads(cli("db", "ls", tree, "--catalog", path, "--json").stdout)
    assert [e.to_dict() for e in catalog.entries()] == listed
    # The CLI's own index gives the same entries.
    theirs = json.loads(cli("db", "ls", tree, "--catalog", cli_catalog[1], "--json").stdout)
    assert [without_id(e.to_dict()) for e in catalog.entries()] == [without_id(e) for e in theirs]


@pytest.mark.parametrize("options, kwargs", [
    (["--subject", "subj901", "--kind", "mesh", "--resolution", "full"],
     dict(subject="subj901", kind="mesh", resolution="full")),
    (["--bone", "femur_r", "--side", "r"], dict(bone="femur_r", side="r")),
    (["--kind", "fe", "--level", "2"], dict(kind="fe", level=2)),
    (["--dataset", "1", "--kind", "ct"], dict(dataset=1, kind="ct")),
    (["--task", "walk"], dict(task="walk")),
    (["--section", "vakhum_pgd_register"], dict(section="vakhum_pgd_register")),
    (["--query", "femur"], dict(query="femur")),
    (["--query", "femu* OR tibia"], dict(query="femu* OR tibia")),
    (["--query", "jump", "--kind", "pgd"], dict(query="jump", kind="pgd")),
])
def test_filters_and_search_equal_db_ls(indexed, cli, tree, options, kwargs):
    catalog, path = indexed[1], indexed[2]
    listed = json.loads(cli("db", "ls", tree, "--catalog", path, "--json", *options).stdout)
    found = catalog.entries(**kwargs)
    assert [e.to_dict() for e in found] == listed
    assert found or kwargs.get("query") == "jump", f"{kwargs} finds nothing in the tree"


def test_an_entry_equals_db_show_and_its_properties(indexed, cli, tree):
    catalog, path = indexed[1], indexed[2]
    mesh = catalog.entries(bone="femur", side="right", resolution="full")[0]
    shown = json.loads(cli("db", "show", tree, mesh.path, "--catalog", path, "--json").stdout)
    assert mesh.to_dict() == shown
    assert catalog.entry(mesh.path).to_dict() == shown and catalog.entry(mesh.id).to_dict() == shown
    assert catalog.entry("DATA/none.stl") is None
    for key in ("path", "archive", "kind", "format", "subject", "bone", "side", "resolution", "level", "task",
                "section", "registered_to", "dataset", "sequence", "trial", "smoothed", "sha256", "bytes",
                "figures", "problem"):
        assert getattr(mesh, key) == shown[key], key
    assert mesh.facts["table2_bone"] == shown["table2_bone"]
    assert isinstance(mesh.figures, dict) and mesh.figures["facets"] > 0


def test_the_catalog_file_read_with_sqlite3_gives_the_same_rows(indexed):
    catalog, path = indexed[1], indexed[2]
    assert catalog.file == path and str(path) in catalog.location
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    db.row_factory = sqlite3.Row
    rows = db.execute("SELECT * FROM entries ORDER BY path").fetchall()
    entries = catalog.entries()
    assert len(rows) == len(entries)
    for row, e in zip(rows, entries):
        assert (row["id"], row["path"], row["kind"], row["bytes"], row["sha256"], row["mtime_ns"], row["crc"]) == \
            (e.id, e.path, e.kind, e.bytes, e.sha256, e.mtime_ns, e.crc)
        assert (row["archive"] or None, row["format"] or None, row["problem"] or None) == (e.archive, e.format, e.problem)
        for fact in ("section", "subject", "registered_to", "bone", "side", "resolution", "level", "dataset",
                     "sequence", "task", "trial", "smoothed"):
            value = row[fact]
            assert (bool(value) if fact == "smoothed" and value is not None else value) == getattr(e, fact), fact
        assert json.loads(row["figures"]) == e.figures
        assert {k: v for k, v in json.loads(row["facts"]).items()} == \
            {k: v for k, v in e.facts.items() if v is not None and v != []}
    counts = collections.Counter(r["subject"] for r in rows if r["subject"] is not None)
    assert catalog.subjects() == dict(counts)
    kinds = collections.Counter((r["section"], r["kind"]) for r in rows)
    assert {(k["section"], k["kind"]): k["entries"] for k in catalog.kind_counts()} == dict(kinds)
    # The full-text index: FTS5 through sqlite3 finds the same entries.
    for query in ("femur", "jump", "femu* OR tibia", "subj901 walking"):
        fts = db.execute("SELECT e.path FROM entries_text t JOIN entries e ON e.id = t.rowid "
                         "WHERE entries_text MATCH ? ORDER BY e.path", (query,)).fetchall()
        assert [r[0] for r in fts] == [e.path for e in catalog.entries(query=query)], query
    assert catalog.problems() == [f"{r['path']}: {r['problem']}" for r in rows if r["problem"]]


def test_an_entrys_bytes_are_its_members_and_the_readers_take_its_path(indexed, cli, tree, tmp_path):
    catalog, path = indexed[1], indexed[2]
    for e in catalog.entries(kind="pgd") + catalog.entries(kind="landmarks")[:1] + catalog.entries(format="stl")[:2]:
        data = vakhum.read_entry(tree, e)
        assert hashlib.sha256(data).hexdigest() == e.sha256 and len(data) == e.bytes
        with zipfile.ZipFile(tree / e.archive) as archive:
            assert archive.read(e.path[len(e.archive) + 1:]) == data
        got = tmp_path / f"got{e.id}"
        cli("db", "get", tree, e.path, "--catalog", path, "-o", got)
        assert got.read_bytes() == data
        assert vakhum.entry_input(tree, e) == tree / e.path
    trial = catalog.entries(kind="pgd")[0]
    pgd = vakhum.read_pgd(vakhum.entry_input(tree, trial))
    frames = pgd.frame_count(pgd.segments[0])
    assert frames == trial.figures["frames"]
    landmarks = catalog.entries(kind="landmarks")[0]
    assert len(vakhum.read_landmark_table(vakhum.entry_input(tree, landmarks))) == landmarks.figures["landmarks"]


def test_a_reindex_reads_nothing_and_check_finds_no_problem(indexed, tree):
    summary = vakhum.index_repository(tree, catalog=indexed[2], threads=2)
    assert summary["read"] == 0 and summary["unchanged"] == summary["entries"] == indexed[0]["entries"]
    assert vakhum.check_repository(tree, catalog=str(indexed[2])) == []


def test_errors(indexed, tree, tmp_path):
    with pytest.raises(vakhum.InputError, match="side"):
        indexed[1].entries(side="up")
    (tmp_path / "not.sqlite").write_text("not a catalog\n")
    with pytest.raises(vakhum.InputError):
        vakhum.open_catalog(tmp_path / "not.sqlite")
    with pytest.raises(vakhum.InputError):
        vakhum.index_repository(tmp_path / "no_such_tree", catalog=tmp_path / "c.sqlite")
    assert vakhum.default_catalog_path(tree) == tree / ".vakhum" / "catalog.sqlite"


# docs/database-layout.md: each example with the facts the doc states for it (kind, path, facts).
NAMES = [
    ("", "vakhum_subj006-025jump.pgd",
     dict(subject="subject006", registered_to="subject025", task="jump")),
    ("", "VAKHUM_subject006-025_walking3",
     dict(subject="subject006", registered_to="subject025", task="walking", trial=3)),
    ("", "DATA/vakhum_pgd_register/x.zip/smoothed/vakhum_subj006-025jump.pgd",
     dict(section="vakhum_pgd_register", subject="subject006", registered_to="subject025", task="jump", smoothed=True)),
    ("", "DATA/vakhum_pgd_register/x.zip/raw/vakhum_subj006-025jump.pgd", dict(smoothed=False)),
    ("", "DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl",
     dict(section="vakhum_stl", subject="subject006", bone="femur", table2_bone="Femur", side="right",
          resolution="full")),
    ("", "subj6", dict(subject="subject006")),
    ("", "subject_006", dict(subject="subject006")),
    ("", "Subject006", dict(subject="subject006")),
    ("", "subj006_025", dict(subject="subject006", registered_to=None, unknown_words=["025"])),
    ("", "subj006_walking.zip/subj025_jump.pgd", dict(subject="subject025", task="jump")),
    ("", "dataset1sequence2", dict(dataset=1, sequence=2)),
    ("", "dataset3", dict(dataset=None)),
    ("", "level7", dict(level=None)),
    ("", "DATA/vakhum_fem/L4.neu", dict(bone="L4", level=None)),
    ("", "DATA/vakhum_fem/femur_l4.neu", dict(bone="femur", level=4, side=None)),
    ("", "DATA/vakhum_fem/femur_l3.neu", dict(bone="femur", level=3, side=None)),
    ("", "femur_l3", dict(bone="femur", level=None, unknown_words=["l3"])),
    ("", "femur_r_3.stl", dict(bone="femur", side="right", level=None, unknown_words=["3"])),
    ("fe", "femur_l_l3", dict(bone="femur", side="left", level=3)),
    ("fe", "femur_left_level3", dict(bone="femur", side="left", level=3)),
    ("", "medium_phalanx_r_full", dict(table2_bone="Medium phalanx", resolution="full", side="right")),
    ("", "cuneiform2_r", dict(table2_bone="Cuneiforms (1 to 3)", side="right")),
    ("", "femur_tibia_r", dict(bone=None, side=None, table2_bone=None)),
    ("", "femur_r_l", dict(bone=None, side=None)),
    ("", "tibia_fibula_r", dict(bone="tibia", side="right")),
    ("", "RightFemur", dict(bone="femur", side="right")),
    ("", "prosthetic_femoral_component_l", dict(bone="femur", side="left")),
    ("", "DATA/vakhum_landmarks/subj006.zip/vakhum_subj006_landmarks_left.txt",
     dict(section="vakhum_landmarks", subject="subject006", side="left", role="landmarks")),
    ("", "DATA/vakhum_landmarks/subj006.zip/vakhum_subj006alignment.txt", dict(role="alignment")),
    ("", "trial_landmarks.csv", dict(role=None)),
    ("", "vakhum_subj006walking_bon_sm.wrl",
     dict(subject="subject006", task="walking", simulation="bon", smoothed=True)),
    ("", "vakhum_subj006walking_seg.wrl", dict(subject="subject006", task="walking", simulation="seg", smoothed=False)),
    ("", "DATA/vakhum_pgd_invivo/subj006.zip/vakhum_subj006_up.pgd",
     dict(section="vakhum_pgd_invivo", task="stair_climbing", direction="up", smoothed=False)),
    ("", "DATA/vakhum_pgd_invivo/subj006.zip/vakhum_subj006-025running.pgd", dict(task="running")),
    ("pgd", "VAKHUM_subject006-025_Kicking2", dict(task="kicking", trial=2)),
    ("", "vakhum_subj006-025running", dict(task=None)),
    ("", "jump_up", dict(task="jump", direction=None, unknown_words=["up"])),
    ("", "walk_2", dict(task="walking", trial=2)),
    ("", "sit_to_stand3", dict(task="sit_to_stand", trial=3)),
    ("", "Stairs Up 2", dict(task="stair_climbing", direction="up", trial=2)),
    ("", "DATA/vakhum_dicom/subj006_up.zip", dict(section="vakhum_dicom", dataset=1)),
    ("ct", "subj006_lower", dict(dataset=2)),
    ("", "subj006_up", dict(dataset=None, direction=None)),
    ("", "DOC/VAKHUM-2-Landmarks_Palpation.pdf", dict(section="doc", document=2)),
    ("", "DATA/vakhum_dicom/x.zip/1.2.840.113619.2.55.3.2831164355.31.1052736362.1",
     dict(section="vakhum_dicom", unknown_words=[])),
]


@pytest.mark.parametrize("kind, path, expected", NAMES, ids=[n[1] for n in NAMES])
def test_name_facts_of_the_doc_examples(kind, path, expected):
    facts = vakhum.name_facts(path, kind)
    assert set(facts) == {"section", "subject", "registered_to", "task", "direction", "trial", "bone", "table2_bone",
                          "side", "resolution", "level", "dataset", "sequence", "smoothed", "simulation", "role",
                          "document", "unknown_words"}
    assert {key: facts[key] for key in expected} == expected


def test_read_entry_refuses_a_member_changed_since_the_index(tree, tmp_path):
    # A tree of one archive, rewritten by Python's zipfile with one member changed after the index.
    source = tree / "DATA" / "vakhum_landmarks" / "subj901_landmarks.zip"
    root = tmp_path / "tree"
    (root / "DATA" / "vakhum_landmarks").mkdir(parents=True)
    archive = root / "DATA" / "vakhum_landmarks" / source.name
    archive.write_bytes(source.read_bytes())
    vakhum.index_repository(root)
    catalog = vakhum.open_catalog(vakhum.default_catalog_path(root))
    entry = catalog.entries(kind="alignment")[0]
    original = vakhum.read_entry(root, entry)
    with zipfile.ZipFile(source) as old, zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as new:
        for info in old.infolist():
            data = old.read(info)
            new.writestr(info, data.replace(b"1", b"2") if info.filename == entry.path[len(entry.archive) + 1:] else data)
    with pytest.raises(vakhum.InputError, match="changed since the index"):
        vakhum.read_entry(root, entry)
    assert vakhum.check_repository(root) != []
    assert original != vakhum.read_entry(root, vakhum.open_catalog(
        vakhum.index_repository(root)["catalog"]).entry(entry.path))
