"""The formula evaluator: the allowed language works, everything else is refused and nothing runs."""

import numpy as np
import pytest

from reportgen.inputs.expression import ExpressionError, parse_expression

T = np.linspace(0.0, 2.0, 21)


@pytest.mark.parametrize(
    ("source", "expected"),
    [
        ("3*cos(2*t)", lambda t: 3 * np.cos(2 * t)),
        ("-t**2 + 2*t - 1/4", lambda t: -(t**2) + 2 * t - 0.25),
        ("exp(-0.5*t)*sin(2*pi*t)", lambda t: np.exp(-0.5 * t) * np.sin(2 * np.pi * t)),
        ("heaviside(t - 1)", lambda t: (t >= 1).astype(float)),
        ("min(t, 1, 0.5*t + 0.2)", lambda t: np.minimum(np.minimum(t, 1), 0.5 * t + 0.2)),
        ("max(abs(sin(t)), sqrt(t)/10)", lambda t: np.maximum(np.abs(np.sin(t)), np.sqrt(t) / 10)),
        (
            "e**t - cosh(t) + sinh(t) + tanh(t) + tan(t/4) + log(1 + t)",
            lambda t: np.e**t - np.cosh(t) + np.sinh(t) + np.tanh(t) + np.tan(t / 4) + np.log(1 + t),
        ),
        ("5", lambda t: np.full_like(t, 5.0)),
    ],
)
def test_allowed_formulas_evaluate_like_numpy(source, expected):
    assert np.allclose(parse_expression(source)(T), expected(T), rtol=1e-15, atol=0)


HOSTILE = [
    ("__import__('os').system('echo hacked')", "unknown function"),
    ("().__class__.__bases__[0].__subclasses__()", "unknown function|not allowed"),
    ("t.__class__", "not allowed"),
    ("open('/etc/passwd')", "unknown function"),
    ("eval('1')", "unknown function"),
    ("exec('x=1')", "unknown function"),
    ("lambda: 1", "not allowed"),
    ("[x for x in (1, 2)]", "not allowed"),
    ("'abc'", "only numbers"),
    ("t if t > 1 else 0", "not allowed"),
    ("t > 1", "not allowed"),
    ("x + 1", "unknown name"),
    ("sin(t, 2)", "takes 1"),
    ("max(t)", "at least 2"),
    ("sin(x=t)", "keyword"),
    ("sin(*t)", "starred"),
    ("True + 1", "only numbers"),
    ("1j * t", "only numbers"),
    ("t % 2", "not allowed"),
    ("t // 2", "not allowed"),
    ("a[0]", "not allowed"),
    ("(t := 3)", "not allowed"),
    ("import os", "not valid syntax"),
    ("", "empty"),
    ("sin(" * 100 + "t" + ")" * 100, "nested"),
    ("-" * 1500 + "t", "nested"),
    ("t" + "+t" * 3000, "characters long"),
]


@pytest.mark.parametrize(("source", "reason"), HOSTILE)
def test_hostile_formulas_are_refused(source, reason, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ExpressionError, match=reason):
        parse_expression(source)(T)
    assert list(tmp_path.iterdir()) == []  # nothing ran


def test_message_quotes_the_offending_part():
    with pytest.raises(ExpressionError) as exc:
        parse_expression("3*cos(2*t) + os.getcwd()")
    assert "'os.getcwd'" in str(exc.value) or "'os.getcwd()'" in str(exc.value)


def test_huge_powers_give_inf_not_a_hang():
    # numbers are floats, so 9**9**9 overflows to inf instead of building a huge integer
    assert np.all(np.isinf(parse_expression("9**9**9 + t")(T)))
