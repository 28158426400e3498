"""Bad input: exit 1, one located message per problem, no traceback, nothing written."""

import pytest

from reportgen.cli import main

GOOD = """\
title: T
time: {end: 1, dt: 0.01}
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 100}
        initial: {u0: 1}
"""


def _run(capsys, argv):
    code = main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize(
    ("replace", "by", "message"),
    [
        ("k: 100", "k: -100", "study.yaml:8: chapters[0].cases[0].system.k: input should be greater than 0 (got -100)"),
        (
            "k: 100",
            "k: 100, zeat: 0.1",
            "study.yaml:8: chapters[0].cases[0].system.zeat: unknown key 'zeat' (did you mean 'zeta'?)",
        ),
        (
            "k: 100",
            "k: 100, c: 1, zeta: 0.1",
            "study.yaml:8: chapters[0].cases[0].system: give at most one of c or zeta",
        ),
        ("k: 100", "wn: 10, k: 100", "study.yaml:8: chapters[0].cases[0].system: give exactly one of k or wn"),
        ("dt: 0.01", "dt: 0", "study.yaml:2: time.dt: input should be greater than 0 (got 0)"),
        (
            "end: 1",
            "end: 1.0e+9",
            "samples ((end - start)/dt + 1) is 100,000,000,001, beyond the limit samples = 2,000,000",
        ),
        ("type: sdof", "type: sdfo", "study.yaml:8: chapters[0].cases[0].system: input tag 'sdfo'"),
        ("id: a", "id: Bad_Id", "study.yaml:6: chapters[0].cases[0].id: string should match pattern"),
        (
            "initial: {u0: 1}",
            "initial: {u0: 1}\n        sweep: {system.zetta: [0, 1]}",
            "study.yaml:10: chapters[0].cases[0].sweep.system.zetta: "
            "sweep path 'system.zetta' is not a key of this case",
        ),
        (
            "initial: {u0: 1}",
            "initial: {u0: 1}\n        sweep: {system.zeta: [0, -1]}",
            "study.yaml:10: chapters[0].cases[0].sweep.system.zeta[1]: "
            "input should be greater than or equal to 0 (got -1)",
        ),
        (
            "initial: {u0: 1}",
            "initial: {u0: 1}\n        sweep: {system.zeta: [0, 1], initial.u0: [1]}",
            "sweep lists must have equal length to be zipped",
        ),
        (
            "initial: {u0: 1}",
            "loading: {type: expression, expr: \"__import__('os')\"}",
            "study.yaml:9: chapters[0].cases[0].loading.expr: unknown function",
        ),
        ("title: T\n", "title: T\ntitle: U\n", "study.yaml:2: title: duplicate key"),
        ("title: T", "title: !!python/object/apply:os.system ['echo hi']", "study.yaml:1: title: YAML error: the tag"),
        (
            "      - id: a",
            "      - id: a\n        bogus: 1",
            "study.yaml:7: chapters[0].cases[0].bogus: unknown key 'bogus'",
        ),
    ],
)
def test_invalid_studies_exit_1_with_located_message(tmp_path, capsys, replace, by, message):
    path = tmp_path / "study.yaml"
    path.write_text(GOOD.replace(replace, by, 1))
    code, out, err = _run(capsys, ["validate", str(path)])
    assert code == 1
    assert message in err
    assert "Traceback" not in err and out == ""


def test_study_level_checks_are_located(tmp_path, capsys):
    path = tmp_path / "study.yaml"
    path.write_text(GOOD.replace("time: {end: 1, dt: 0.01}\n", "") + GOOD[GOOD.index("      - id: a") :])
    code, _, err = _run(capsys, ["validate", str(path)])
    assert code == 1
    assert "study.yaml:5: chapters[0].cases[0].time: needs end (in the case's time or in the study's time)" in err


def test_duplicate_case_ids_are_located(tmp_path, capsys):
    path = tmp_path / "study.yaml"
    path.write_text(GOOD + GOOD[GOOD.index("      - id: a") :])
    code, _, err = _run(capsys, ["validate", str(path)])
    assert code == 1
    assert "study.yaml:10: chapters[0].cases[1].id: case id 'a' at chapters[0].cases[1] is already used" in err


def test_all_problems_of_a_file_are_reported_at_once(tmp_path, capsys):
    path = tmp_path / "study.yaml"
    path.write_text(GOOD.replace("m: 1, k: 100", "m: 0, k: -1, zeat: 1"))
    code, _, err = _run(capsys, ["validate", str(path)])
    assert code == 1
    assert err.startswith("error: 3 problems:")
    assert "system.k" in err and "system.m" in err and "system.zeat" in err


def test_case_that_cannot_be_computed_names_its_key(tmp_path, capsys):
    path = tmp_path / "study.yaml"
    text = GOOD.replace(
        "system: {type: sdof, m: 1, k: 100}",
        "system: {type: sdof, m: 1, k: 100}\n        loading: {type: table, file: missing.xlsx}",
    )
    path.write_text(text)
    out_dir = tmp_path / "out"
    code, _, err = _run(capsys, ["build", str(path), "-o", str(out_dir), "--quiet"])
    assert code == 1
    assert "study.yaml:9: chapters[0].cases[0].loading.file: file not found" in err
    assert not out_dir.exists()


def test_central_difference_instability_is_an_error_not_a_fallback(tmp_path, capsys):
    path = tmp_path / "study.yaml"
    path.write_text(
        GOOD.replace(
            "initial: {u0: 1}", "initial: {u0: 1}\n        method: central_difference\n        time: {dt: 0.5}"
        )
    )
    code, _, err = _run(capsys, ["build", str(path), "-o", str(tmp_path / "o"), "--quiet"])
    assert code == 1
    assert "chapters[0].cases[0].method: central difference is unstable for dt = 0.5 s" in err


def test_missing_study_file_and_usage_errors(tmp_path, capsys):
    code, _, err = _run(capsys, ["validate", str(tmp_path / "nope.yaml")])
    assert code == 1 and "nope.yaml: no such file" in err
    with pytest.raises(SystemExit) as exc:
        main(["build"])
    assert exc.value.code == 2
    with pytest.raises(SystemExit) as exc:
        main(["frobnicate"])
    assert exc.value.code == 2


def test_many_dof_errors(tmp_path, capsys):
    text = GOOD.replace(
        "system: {type: sdof, m: 1, k: 100}", "system: {type: mdof, M: [1, 0], K: [[2, -1], [-1, 2]]}"
    ).replace("u0: 1", "u0: [1, 1]")
    path = tmp_path / "study.yaml"
    path.write_text(text)
    code, _, err = _run(capsys, ["build", str(path), "-o", str(tmp_path / "o"), "--quiet"])
    assert code == 1 and "chapters[0].cases[0].system.M: M must be positive definite (DoF 2 has no mass)" in err
    path.write_text(text.replace("M: [1, 0]", "M: [1, 1]").replace("[-1, 2]]", "[-1.5, 2]]"))
    code, _, err = _run(capsys, ["build", str(path), "-o", str(tmp_path / "o"), "--quiet"])
    assert code == 1 and "system.K: K must be symmetric: K[1,2] = -1 but K[2,1] = -1.5" in err


def test_validate_reads_the_data_files(tmp_path, capsys):
    # a missing file and a bad cell are found by `validate`, without computing
    path = tmp_path / "study.yaml"
    (tmp_path / "bad.csv").write_text("t,F\n0,0\n1,x\n")
    path.write_text(
        GOOD.replace(
            "system: {type: sdof, m: 1, k: 100}",
            "system: {type: sdof, m: 1, k: 100}\n        loading: {type: table, file: bad.csv}",
        )
        + GOOD[GOOD.index("      - id: a") :]
        .replace("id: a", "id: b")
        .replace("initial: {u0: 1}", "loading: {type: ground, record: none.AT2}")
    )
    code, _, err = _run(capsys, ["validate", str(path)])
    assert code == 1
    assert "study.yaml:9: chapters[0].cases[0].loading.file: bad.csv, line 3, column 2: 'x' is not a number" in err
    assert "chapters[0].cases[1].loading.record: file not found" in err
