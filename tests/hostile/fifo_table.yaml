# expect: fifo.csv: not a regular file
# expect: chapters[0].cases[0].loading.file
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        loading: {type: table, file: fifo.csv}
        time: {end: 1, dt: 0.5}
