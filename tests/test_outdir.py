"""`-o` never replaces a folder that is not an earlier reportgen output, and replaces one all or nothing."""

import json
import os
import shutil
from pathlib import Path

import pytest

from reportgen.cli import main
from reportgen.output.outdir import MANIFEST, clean_leftovers

SMALL = Path(__file__).resolve().parent / "golden" / "small.yaml"


@pytest.fixture
def study(tmp_path):
    """The golden study copied into its own folder, beside a user's file."""
    folder = tmp_path / "project"
    folder.mkdir()
    (folder / "notes.txt").write_text("mine")
    path = folder / "study.yaml"
    shutil.copy(SMALL, path)
    return path


def _refused(capsys, args, *fragments):
    assert main(["build", *args, "--quiet"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    for fragment in fragments:
        assert fragment in err, err
    return err


def test_a_folder_without_a_manifest_is_refused_and_kept(study, tmp_path, capsys):
    precious = tmp_path / "precious"
    precious.mkdir()
    (precious / "precious.txt").write_text("keep me")
    _refused(capsys, [str(study), "-o", str(precious)], "is not a reportgen output", MANIFEST)
    assert (precious / "precious.txt").read_text() == "keep me"


@pytest.mark.parametrize("target", [".", "..", "project", "~"])
def test_current_home_and_study_folders_are_refused(study, tmp_path, monkeypatch, capsys, target):
    monkeypatch.chdir(study.parent)
    monkeypatch.setenv("HOME", str(tmp_path / "project"))
    out = {".": ".", "..": "..", "project": str(study.parent), "~": str(tmp_path / "project")}[target]
    _refused(capsys, [str(study), "-o", out], "refusing to write the report here")
    assert (study.parent / "notes.txt").read_text() == "mine" and study.is_file()


def test_a_folder_holding_a_data_file_is_refused(tmp_path, capsys):
    data = tmp_path / "loads"
    data.mkdir()
    (data / "f.csv").write_text("t,p\n0,0\n1,1\n")
    study = tmp_path / "s.yaml"
    study.write_text(
        "title: T\nchapters:\n  - title: C\n    cases:\n      - id: a\n        title: A\n"
        "        system: {type: sdof, m: 1, k: 1}\n        loading: {type: table, file: loads/f.csv}\n"
        "        time: {end: 1, dt: 0.5}\n"
    )
    _refused(capsys, [str(study), "-o", str(data)], "holds", "f.csv")
    assert (data / "f.csv").is_file()


def test_a_file_is_refused(study, tmp_path, capsys):
    target = tmp_path / "report.html"
    target.write_text("x")
    _refused(capsys, [str(study), "-o", str(target)], "is not a folder")
    assert target.read_text() == "x"


def test_an_earlier_output_is_replaced_but_not_one_holding_a_users_file(study, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    listed = json.loads((out / MANIFEST).read_text())["files"]
    assert "index.html" in listed and "data/free-1.csv" in listed and len(listed["index.html"]) == 64
    (out / "index.html").write_text("stale")  # a file the build wrote may be replaced
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    assert (out / "index.html").read_text() != "stale"
    (out / "figures" / "my-sketch.png").write_bytes(b"user")
    _refused(capsys, [str(study), "-o", str(out)], "did not write", "figures/my-sketch.png")
    assert (out / "figures" / "my-sketch.png").read_bytes() == b"user"


def test_an_empty_folder_is_used(study, tmp_path):
    out = tmp_path / "empty"
    out.mkdir()
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    assert (out / "index.html").is_file()


def test_leftovers_of_a_killed_build_are_cleaned_and_a_cut_swap_repaired(study, tmp_path):
    out = tmp_path / "out"
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    dead = 2**22 + 12345  # above the default pid_max: no such process
    os.rename(out, tmp_path / f".out.old-{dead}")  # killed between the two renames: no OUT
    (tmp_path / f".out.tmp-{dead}").mkdir()
    clean_leftovers(out)
    assert (out / "index.html").is_file()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".out")] == []


def test_an_output_of_the_release_before_manifests_is_replaced(study, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    (out / MANIFEST).unlink()  # what 0.1 wrote: no manifest, and no fonts folder
    shutil.rmtree(out / "fonts")
    assert main(["build", str(study), "-o", str(out), "--quiet"]) == 0
    (out / MANIFEST).unlink()
    shutil.rmtree(out / "fonts")
    (out / "todo.txt").write_text("mine")
    _refused(capsys, [str(study), "-o", str(out)], "is not a reportgen output")
