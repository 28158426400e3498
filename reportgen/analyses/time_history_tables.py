"""Result tables of time-history runs: oscillator properties and peaks (one DoF), modes and peaks per DoF."""

from __future__ import annotations

from reportgen.analyses.base import RunResult
from reportgen.analyses.modal import frequencies_table
from reportgen.present import ReportTable
from reportgen.present.numbers import times_ten
from reportgen.study import TimeHistoryCase
from reportgen.study.document import Units

_SDOF_EXTRA = ("u_st", "ratio", "steady_amplitude", "steady_phase")


def sdof_tables(case: TimeHistoryCase, results: list[RunResult], units: Units) -> list[ReportTable]:
    L, T = units.length, units.time
    many = len(results) > 1
    first = results[0].detail.sdof
    props_header = (["Run"] if many else []) + [f"ωn [rad/{T}]", "fn [Hz]", f"Tn [{T}]", "ζ", f"ωD [rad/{T}]"]
    extra = [k for k in _SDOF_EXTRA if getattr(first, k) is not None]
    names = {
        "u_st": f"u_st = F0/k [{L}]",
        "ratio": "ω/ωn",
        "steady_amplitude": f"steady amplitude [{L}]",
        "steady_phase": "phase lag [deg]",
    }
    props_header += [names[k] for k in extra]
    props = []
    for r in results:
        s = r.detail.sdof
        props.append(
            ([r.label] if many else [])
            + [getattr(s, k) for k in ("wn", "fn", "Tn", "zeta", "wD")]
            + [getattr(s, k) for k in extra]
        )
    peak_keys = [k for k in ("u", "v", "a", "a_total") if k in results[0].peaks]
    units_of = {"u": L, "v": f"{L}/{T}", "a": f"{L}/{T}²", "a_total": f"{L}/{T}²"}
    peaks_header = (["Run"] if many else []) + [
        h for k in peak_keys for h in (f"max |{k}| [{units_of[k]}]", f"at t [{T}]")
    ]
    if first.Rd_peak is not None:
        peaks_header.append("max |u| / u_st")
    peaks_header.append("energy balance error")
    peaks = []
    for r in results:
        row = ([r.label] if many else []) + [
            x for k in peak_keys for x in (float(r.peaks[k].value), float(r.peaks[k].at))
        ]
        if r.detail.sdof.Rd_peak is not None:
            row.append(float(r.detail.sdof.Rd_peak))
        row.append(times_ten(f"{r.detail.energy_error:.1e}"))
        peaks.append(row)
    return [
        ReportTable(f"{case.title}: oscillator properties", props_header, props),
        ReportTable(f"{case.title}: peak responses", peaks_header, peaks),
    ]


def mdof_tables(case: TimeHistoryCase, results: list[RunResult], units: Units) -> list[ReportTable]:
    first = results[0]
    system = first.detail.system
    title = f"{case.title}: natural frequencies and modal damping (damping: {system.damping})"
    tables = [frequencies_table(title, system, units, False)]
    many = len(results) > 1
    keys = ["u", "v", "a"] + (["a_total"] if "a_total1" in first.peaks else [])
    header = (["Run"] if many else []) + ["DoF"] + [h for k in keys for h in (f"max |{k}|", "at t")]
    rows = []
    for r in results:
        for i in range(system.n):
            rows.append(
                ([r.label] if many else [])
                + [str(i + 1)]
                + [x for k in keys for x in (float(r.peaks[f"{k}{i + 1}"].value), float(r.peaks[f"{k}{i + 1}"].at))]
            )
    caption = (
        f"{case.title}: peak responses per DoF (u [{units.length}], v [{units.length}/{units.time}], "
        f"a [{units.length}/{units.time}²], t [{units.time}])"
    )
    tables.append(ReportTable(caption, header, rows))
    return tables
