"""Jinja2 rendering of the report.

HTML templates are autoescaped (anything a study puts into the page shows as text);
the Markdown environment escapes plain text for Markdown. The view model's fragments
already rendered from the study's Markdown (``*_html``, ``*_md``) go through the ``safe_html``
and ``raw`` filters the templates apply to them.
"""

from __future__ import annotations

from pathlib import Path

import jinja2
from markupsafe import Markup as SafeHtml

from reportgen.report.markup import escape_markdown, resolve_equations
from reportgen.report.view import ReportView


def default_templates_dir() -> Path:
    """The templates shipped with reportgen (inside the wheel, or the source tree's ``templates/``)."""
    package = Path(__file__).resolve().parents[1]
    packaged = package / "_templates"
    return packaged if packaged.is_dir() else package.parent / "templates"


def template_dirs(override: Path | None) -> list[Path]:
    """Search path: a user's ``--templates DIR`` first, then the shipped templates."""
    return ([override] if override is not None else []) + [default_templates_dir()]


MATH_FONT = "fonts/STIXTwoMath-Regular.woff2"
"""The math font the HTML report uses (STIX Two Math, SIL Open Font License), as OUT holds it."""
MATH_FONT_FILES = (MATH_FONT, "fonts/OFL.txt")
"""The font and its licence, copied beside index.html."""


def math_font_files(dirs: list[Path]) -> dict[str, bytes]:
    """The math font and its licence from the first template folder that has them ``html/<file>``.

    STIX Two Math carries an OpenType MATH table, so a browser with no math font installed still
    stretches radicals, brackets and fraction bars; it is subset to Latin, Greek, the mathematical
    operators, arrows, delimiters and alphanumerics (245 kB).
    """
    files = {}
    for rel in MATH_FONT_FILES:
        found = next((d / "html" / rel for d in dirs if (d / "html" / rel).is_file()), None)
        if found is not None:
            files[rel] = found.read_bytes()
    return files


def _environment(dirs: list[Path], **options: object) -> jinja2.Environment:
    """The Jinja environment both reports share: strict undefined names, tidy whitespace."""
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader([str(d) for d in dirs]),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        **options,  # type: ignore[arg-type]
    )


def theory_dir(dirs: list[Path]) -> list[Path]:
    """The folders of theory texts, in search order: a topic's text is the first one found."""
    return [d / "theory" for d in dirs]


def _md_finalize(value: object) -> object:
    if isinstance(value, SafeHtml):
        return str(value)
    if value is None:
        return ""
    return escape_markdown(value) if isinstance(value, str) else value


def render_html(view: ReportView, dirs: list[Path]) -> str:
    """``index.html`` of the report."""
    env = _environment(dirs, autoescape=True)
    env.filters["safe_html"] = SafeHtml
    return resolve_equations(env.get_template("html/index.html.j2").render(report=view), view.equations)


def render_markdown(view: ReportView, dirs: list[Path]) -> str:
    """``report.md`` of the report."""
    env = _environment(dirs, autoescape=False, finalize=_md_finalize)
    env.filters["raw"] = SafeHtml
    env.filters["cell"] = lambda v: SafeHtml(escape_markdown(v).replace("\n", " "))
    page = env.get_template("markdown/report.md.j2").render(report=view)
    return resolve_equations(page, view.equations, markdown=True)
