title: Tabulated load cases from a workbook
subtitle: Twenty-four measured load histories on one oscillator, from a case table
authors: [reportgen]
date: "2026"
abstract: |
  A load campaign delivered as a workbook (`data/loads.xlsx`, sheet `Loads`: a time column and 24
  load columns of 12,001 rows at 0.005 s) and a case table (`data/cases.xlsx`, sheet `Cases`: one row
  per load case with its damping ratio and stiffness). Each row is one run, solved exactly for loads
  linear between samples. Regenerate both workbooks with `python configs/data/make_tabulated.py`.
units: {mass: kg, length: m, time: s, force: N}
chapters:
  - title: Load cases
    intro: |
      The oscillator of mass $m = 1000$ kg takes each load case's stiffness $k$ and damping ratio
      $\zeta$ from the case table. With 24 runs the figures show the peak of every run, the envelope of
      all responses and the runs of largest and smallest peak; the table lists every run.
    cases:
      - id: campaign
        title: Response to every load case
        system: {type: sdof, m: 1000, k: 400000, zeta: 0.05}
        loading: {type: table, file: data/loads.xlsx, sheet: Loads}
        method: exact
        time: {end: 60, dt: 0.005}
        sweep:
          rows: {file: data/cases.xlsx, sheet: Cases}
        plots: [displacement, acceleration]
conclusions: |
  The peak displacements of all load cases are listed in @tab:campaign:2 and drawn in @fig:campaign.
