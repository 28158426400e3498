"""Markdown with LaTeX math, to HTML with MathML (offline) or kept as GitHub Markdown.

Markdown is parsed by markdown-it-py (CommonMark with tables; raw HTML in a study is
escaped, never passed through; links and images only to files beside the report or ``#``
anchors, so the report fetches nothing), ``$...$`` and ``$$...$$`` by its dollarmath plugin, and
the math converted to MathML at build time by latex2mathml, so the HTML needs neither
JavaScript nor a network. Display equations are numbered ``(chapter.n)``.

Cross-references ``@fig:case-id``, ``@fig:case-id:n``, ``@sec:case-id`` and
``@tab:case-id`` become links to the numbered figure, section or table. A display equation
labelled ``$$ ... $$ (name)`` is cited as ``@eq:name``, "Equation (2.1)"; since an equation may be
cited before it is numbered, the citation is a marker until the whole page is rendered and
:func:`resolve_equations` writes the numbers in.
"""

from __future__ import annotations

import html
import re
from collections.abc import Mapping
from dataclasses import dataclass, field

from latex2mathml.converter import convert as latex_to_mathml
from markdown_it import MarkdownIt
from mdit_py_plugins.dollarmath import dollarmath_plugin

REFERENCE = re.compile(r"@(fig|sec|tab):([a-z0-9]+(?:-[a-z0-9]+)*)(?::(\d+))?")
EQUATION_REFERENCE = re.compile(r"@eq:([a-z0-9]+(?:-[a-z0-9]+)*)")
_LABEL = re.compile(r"[a-z0-9]+(?:-[a-z0-9]+)*")
_LABEL_SUFFIX = re.compile(r"\$\$[ \t]*\([a-z0-9-]+\)")
_EQUATION_MARK = re.compile("\u2063eq:([a-z0-9-]+)\u2063")
"""An equation citation until the page is rendered (U+2063, invisible separator, around the label)."""
# a URL that names a scheme (https:, javascript:, data:) or a host (//host): not allowed in an offline report
_REMOTE = re.compile(r"\s*<?\s*([a-zA-Z][a-zA-Z0-9+.\-]*:|[\\/]{2})")
_URL_ATTRIBUTE = re.compile(r"""\s(?:href|xlink:href|src|action|on[a-z]+)\s*=\s*("[^"]*"|'[^']*')""", re.IGNORECASE)
_HREF_MACRO = re.compile(r"\\href\s*\{[^{}]*\}")
# pieces of Markdown left as written: fenced code, inline code, display and inline math
_VERBATIM = re.compile(r"(^(`{3,}|~{3,})[^\n]*\n.*?^\2[ \t]*$|`+[^`]*`+|\$\$.*?\$\$|\$[^$\n]+\$)", re.M | re.S)
_TAG_START = re.compile(r"<(?=[a-zA-Z/!?])")
_REMOTE_LINK = re.compile(r"(\]\()(?=" + _REMOTE.pattern + ")")
_REMOTE_DEFINITION = re.compile(r"^(\s{0,3})\[(?=[^\]]+\]:" + _REMOTE.pattern + ")", re.M)


def local_url(url: str) -> bool:
    """Whether ``url`` stays inside the report: a relative path or a ``#`` anchor."""
    return _REMOTE.match(url) is None


def safe_mathml(mathml: str) -> str:
    """MathML without the attributes that carry a URL or a script (``\\href`` makes ``href``)."""
    return _URL_ATTRIBUTE.sub("", mathml)


def _neutralise(text: str) -> str:
    """Prose of Markdown made inert: raw HTML escaped, links and images to other hosts left as text."""
    text = _TAG_START.sub("&lt;", text)
    text = _REMOTE_LINK.sub(r"]\\(", text)
    return _REMOTE_DEFINITION.sub(r"\1\\[", text)


def safe_markdown(text: str) -> str:
    """Markdown for report.md that no renderer turns into a script or a network fetch.

    Code and math are kept as written (``\\href`` removed from math); elsewhere an HTML tag is
    escaped and a link or image that leaves the report is shown as its text.
    """
    out, last = [], 0
    for match in _VERBATIM.finditer(text):
        out.append(_neutralise(text[last : match.start()]))
        piece = match.group(0)
        out.append(_HREF_MACRO.sub("", piece) if piece.startswith("$") else piece)
        last = match.end()
    out.append(_neutralise(text[last:]))
    return "".join(out)


class MarkupError(ValueError):
    """Math that cannot be converted, or a cross-reference to nothing."""


@dataclass(frozen=True)
class Target:
    """Where a cross-reference points: its label (``Figure 2.3``) and anchor (``fig-2-3``)."""

    label: str
    anchor: str


@dataclass
class MarkdownRenderer:
    """Renders the report's Markdown to HTML and GitHub Markdown; numbers display equations per chapter.

    Attributes
    ----------
    targets : mapping of (kind, case id, n) -> Target
        Resolvable cross-references (``n`` from 1).
    chapter : str
        Number prefix of the next display equations.
    """

    targets: Mapping[tuple[str, str, int], Target] = field(default_factory=dict)
    chapter: str = ""
    equations: dict[str, str] = field(default_factory=dict)
    """Labelled display equations rendered so far: label -> number (``2.1``)."""
    _equations: dict[str, int] = field(default_factory=dict)
    _last: str = ""

    def __post_init__(self) -> None:
        self._md = (
            MarkdownIt("commonmark", {"html": False, "typographer": False})
            .enable("table")
            .use(
                dollarmath_plugin,
                renderer=self._math,
                allow_digits=False,
                allow_labels=True,
                label_normalizer=self._anchor,
                label_renderer=self._label,
            )
        )
        self._md.validateLink = local_url

    @staticmethod
    def _anchor(label: str) -> str:
        """The HTML id of a labelled equation, ``eq-<label>``; a label is a slug [a-z0-9-]."""
        label = label.strip()
        if not _LABEL.fullmatch(label):
            raise MarkupError(f"equation label ({label}) must be lowercase letters, digits and hyphens")
        return f"eq-{label}"

    def _label(self, anchor: str) -> str:
        """Record the number of the equation just rendered under its label (nothing is shown)."""
        label = anchor.removeprefix("eq-")
        if label in self.equations:
            raise MarkupError(f"equation label ({label}) is used twice")
        self.equations[label] = self._last
        return ""

    def _math(self, latex: str, options: dict[str, object]) -> str:
        display = bool(options.get("display_mode"))
        try:
            mathml = safe_mathml(latex_to_mathml(latex.strip(), display="block" if display else "inline"))
        except Exception as exc:  # latex2mathml raises several types for bad input
            raise MarkupError(f"math ${latex.strip()}$ cannot be converted to MathML ({exc})") from None
        if not display:
            return mathml
        n = self._equations.get(self.chapter, 0) + 1
        self._equations[self.chapter] = n
        number = f"{self.chapter}.{n}" if self.chapter else str(n)
        self._last = number
        return f'{mathml}<span class="eqno">({number})</span>'

    def resolve(self, text: str, link: str = "md") -> str:
        """Replace cross-references by Markdown links ``[Figure 2.3](#fig-2-3)``."""

        def sub(match: re.Match[str]) -> str:
            kind, case_id, n = match.group(1), match.group(2), int(match.group(3) or 1)
            target = self.targets.get((kind, case_id, n))
            if target is None:
                what = {"fig": "figure", "sec": "section", "tab": "table"}[kind]
                raise MarkupError(f"cross-reference {match.group(0)} names no {what} of the report")
            return f"[{target.label}](#{target.anchor})"

        return EQUATION_REFERENCE.sub(lambda m: f"\u2063eq:{m.group(1)}\u2063", REFERENCE.sub(sub, text))

    def to_html(self, text: str | None) -> str:
        """Markdown (with math and cross-references) as an HTML fragment."""
        if not text:
            return ""
        return self._md.render(self.resolve(text))

    def to_markdown(self, text: str | None) -> str:
        """Markdown with cross-references resolved (math stays ``$...$`` for GitHub)."""
        if not text:
            return ""
        return _LABEL_SUFFIX.sub("$$", safe_markdown(self.resolve(text))).strip() + "\n"

    @staticmethod
    def latex_html(latex: str, display: bool = True) -> str:
        """One LaTeX formula as MathML."""
        return safe_mathml(latex_to_mathml(latex, display="block" if display else "inline"))


def cited_equations(text: str | None) -> list[str]:
    """The equation labels a text cites with ``@eq:``."""
    return EQUATION_REFERENCE.findall(text or "")


def resolve_equations(page: str, equations: Mapping[str, str], markdown: bool = False) -> str:
    """Write the numbers of cited equations into a rendered page: "Equation (2.1)", a link in HTML."""

    def sub(match: re.Match[str]) -> str:
        label = match.group(1)
        text = f"Equation ({equations[label]})"
        return text if markdown else f'<a href="#eq-{label}">{text}</a>'

    return _EQUATION_MARK.sub(sub, page)


def escape_markdown(text: object) -> str:
    """Plain text for Markdown: HTML-escaped, with Markdown's own specials and table pipes escaped."""
    value = html.escape(str(text), quote=False)
    return re.sub(r"([\\`*_\[\]|#])", r"\\\1", value)
