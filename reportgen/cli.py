"""The ``reportgen`` command line.

Exit status: 0 success; 1 the study is invalid or a case cannot be computed (one message
on stderr, no traceback); 2 wrong usage (argparse).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import traceback
from pathlib import Path

from reportgen import __version__
from reportgen.cache import Cache, NoCache, default_cache_dir
from reportgen.engine import Engine
from reportgen.errors import StudyError
from reportgen.limits import DEFAULT, Limits


def _jobs(value: str) -> int:
    """``--jobs``: a whole number of at least 1, or ``auto`` for the CPUs this process may use."""
    if value == "auto":
        return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)
    try:
        jobs = int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number or auto, got {value!r}") from None
    if jobs < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {jobs}")
    return jobs


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="reportgen", description="Structural-dynamics reports from YAML studies.")
    parser.add_argument("--version", action="version", version=f"reportgen {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="{build,validate,schema,cache}")
    b = sub.add_parser("build", help="compute every case and write the report")
    b.add_argument("study", type=Path, help="the study file (YAML)")
    b.add_argument("-o", "--out", type=Path, default=None, help="output folder (default build/<study stem>/)")
    b.add_argument(
        "--jobs", type=_jobs, default=1, metavar="N|auto", help="compute and draw in N processes (auto: one per CPU)"
    )
    b.add_argument("--quiet", action="store_true", help="print nothing on success")
    b.add_argument(
        "--strict", action="store_true", help="exit 1 when a check of the study fails (the report is still written)"
    )
    b.add_argument(
        "--cache", type=Path, default=None, metavar="DIR", help="cache of runs and figures (default: the user cache)"
    )
    b.add_argument("--no-cache", action="store_true", help="compute and draw everything; read and write no cache")
    b.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDR",
        help="compute on a Dask distributed cluster (pip install 'reportgen[distributed]')",
    )
    b.add_argument("--pdf", action="store_true", help="also write report.pdf (as output.formats: [pdf])")
    b.add_argument(
        "--watch", action="store_true", help="build, then build again whenever the study or a file it reads changes"
    )
    c = sub.add_parser("cache", help="show or clear the cache of runs and figures")
    c.add_argument("action", choices=["info", "clear"])
    c.add_argument("--cache", type=Path, default=None, metavar="DIR", help="the cache folder (default: the user cache)")
    v = sub.add_parser("validate", help="check a study file without computing")
    v.add_argument("study", type=Path)
    for p in (b, v):
        p.add_argument(
            "--templates",
            type=Path,
            default=None,
            metavar="DIR",
            help="templates that override the shipped ones (same layout: html/, markdown/, theory/)",
        )
        p.add_argument(
            "--limit",
            action="append",
            default=[],
            metavar="NAME=VALUE",
            help=f"raise a bound on the input ({', '.join(Limits.names())}); repeatable",
        )
    sub.add_parser("schema", help="print the JSON Schema of the study format")
    return parser


class _Progress:
    """One status line on a terminal's stderr, rewritten in place."""

    def __init__(self, enabled: bool):
        self.enabled = enabled
        self.shown = False

    def __call__(self, what: str, done: int, total: int) -> None:
        if self.enabled:
            sys.stderr.write(f"\r\x1b[2K{what}: {done}/{total}")
            sys.stderr.flush()
            self.shown = True

    def close(self) -> None:
        if self.shown:
            sys.stderr.write("\r\x1b[2K")
            sys.stderr.flush()


def _os_error(exc: OSError) -> str:
    where = exc.filename or ""
    what = exc.strerror or str(exc)
    return f"error: {where}: {what}" if where else f"error: {what}"


def _limits(parser: argparse.ArgumentParser, args: argparse.Namespace) -> Limits:
    try:
        return DEFAULT.with_settings(args.limit)
    except ValueError as exc:
        parser.error(str(exc))
        raise


def _schema() -> int:
    from pydantic import TypeAdapter

    from reportgen.study import Study

    schema = TypeAdapter(Study).json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "reportgen study"
    print(json.dumps(schema, indent=2, ensure_ascii=False))
    return 0


def _cache_command(args: argparse.Namespace) -> int:
    cache = Cache(args.cache or default_cache_dir())
    if args.action == "clear":
        before = cache.info()
        cache.clear()
        print(f"{cache.folder}: removed {before.runs} runs and {before.figures} figures ({before.size / 1e6:.1f} MB)")
    else:
        info = cache.info()
        print(f"{info.folder}: {info.runs} runs, {info.figures} figures, {info.size / 1e6:.1f} MB")
    return 0


def _build(args: argparse.Namespace, limits: Limits, progress: _Progress) -> int:
    from reportgen.engine import open_engine

    with open_engine(args.jobs, args.scheduler) as engine:  # workers start while the rest is imported
        if not args.watch:
            return _build_once(args, limits, progress, engine)
        from reportgen.watch import watch, watched_files

        def rebuild() -> None:
            try:
                _build_once(args, limits, progress, engine)
            except StudyError as exc:  # reported, and the watch goes on: the next save may fix it
                progress.close()
                print(exc.report(), file=sys.stderr)
            except OSError as exc:
                progress.close()
                print(_os_error(exc), file=sys.stderr)
            print(f"watching {args.study} and the files it reads (Ctrl-C stops)", file=sys.stderr)

        try:
            watch(rebuild, lambda: watched_files(args.study, limits))
        except KeyboardInterrupt:
            progress.close()
            print("stopped watching", file=sys.stderr)
            return 130
    return 0


def _build_once(args: argparse.Namespace, limits: Limits, progress: _Progress, engine: Engine) -> int:
    """One build on a started engine; prints what it wrote and any failed checks; the exit status."""
    from reportgen.build import build

    cache = NoCache() if args.no_cache else Cache(args.cache or default_cache_dir())
    result = build(
        args.study,
        args.out,
        templates=args.templates,
        progress=progress,
        limits=limits,
        cache=cache,
        pdf=args.pdf,
        engine=engine,
    )
    progress.close()
    if not args.quiet:
        runs, figures = result.runs - result.computed_runs, result.figures - result.drawn_figures
        reused = f"; {runs} runs and {figures} figures from the cache"
        print(
            f"wrote {result.out / 'index.html'} ({result.runs} runs, {result.figures} figures"
            + (reused if cache.hits else "")
            + ")"
        )
    if result.failed_checks:
        print(f"{'error' if args.strict else 'warning'}: {len(result.failed_checks)} check(s) failed:", file=sys.stderr)
        for line in result.failed_checks:
            print(f"  {line}", file=sys.stderr)
        return 1 if args.strict else 0
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command == "schema":
        return _schema()
    if args.command == "cache":
        return _cache_command(args)
    limits = _limits(parser, args)
    if args.templates is not None and not args.templates.is_dir():
        parser.error(f"--templates {args.templates}: no such folder")
    progress = _Progress(args.command == "build" and not args.quiet and sys.stderr.isatty())
    try:
        if args.command == "validate":
            from reportgen.build import validate

            loaded = validate(args.study, limits, args.templates)
            print(f"{args.study}: valid ({len(loaded.runs)} runs in {len(loaded.study.chapters)} chapters)")
            return 0
        return _build(args, limits, progress)
    except StudyError as exc:
        progress.close()
        print(exc.report(), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        progress.close()
        print("interrupted: no report written (an earlier one is as it was)", file=sys.stderr)
        return 130
    except OSError as exc:
        progress.close()
        print(_os_error(exc), file=sys.stderr)
        return 1
    except Exception as exc:  # a bug: say so in one line; the traceback on request
        progress.close()
        if os.environ.get("REPORTGEN_DEBUG"):
            traceback.print_exc()
        print(
            f"internal error: {type(exc).__name__}: {exc} (set REPORTGEN_DEBUG=1 for the traceback; please report it)",
            file=sys.stderr,
        )
        return 1
