# expect: underscore.csv, line 3, column 2: '1_000' is not a number
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        loading: {type: table, file: underscore.csv}
        time: {end: 1, dt: 0.5}
