# expect: huge.csv: lines is 10,000,001, beyond the limit rows = 2,000,000
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        loading: {type: table, file: huge.csv}
        time: {end: 1, dt: 0.5}
