# expect: chapters[0].cases[0].loading.expr: the formula is not finite at t = 0 s
title: Hostile
chapters:
  - title: C
    cases:
      - id: a
        title: A
        system: {type: sdof, m: 1, k: 1}
        loading: {type: expression, expr: "1/t"}
        time: {end: 1, dt: 0.5}
